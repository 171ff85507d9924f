"""A problem as the dict of its saved file, to compare two builds."""
import json

import objsearch


def as_dict(problem, tmp_path, name):
    path = tmp_path / name
    objsearch.save_problem(problem, path)
    d = json.loads(path.read_text())
    del d["meta"]["built_from"]  # the scene file's path: the fresh build's is another
    return d
