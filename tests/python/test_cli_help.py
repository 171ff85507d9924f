"""The command line explains itself: help on every argument, `planners
--json`, and missing optional extras named by their pip extra."""
import argparse
import json
import os
import pathlib
import subprocess
import sys
import tomllib

import objsearch
from objsearch import cli

CLI = [sys.executable, "-m", "objsearch"]
ROOT = pathlib.Path(__file__).resolve().parents[2]


def parsers(parser, path="objsearch"):
    yield path, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for name, sub in action.choices.items():
                yield from parsers(sub, f"{path} {name}")


def test_every_argument_and_command_has_help():
    missing = []
    for path, parser in parsers(cli.build_parser()):
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                helped = {a.dest for a in action._choices_actions if a.help}
                missing += [f"{path} {name}" for name in action.choices if name not in helped]
            elif not action.help or action.help == argparse.SUPPRESS:
                missing.append(f"{path} {'/'.join(action.option_strings) or action.dest}")
    assert not missing, missing


def test_planners_json_is_the_registry():
    r = subprocess.run(CLI + ["planners", "--json"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    listed = json.loads(r.stdout)
    assert listed == [info.to_dict() for info in objsearch.planners()]
    assert [p["name"] for p in listed] == [info.name for info in objsearch.planners()]
    for p in listed:
        assert {"name", "description", "single_keyplace_only", "proves_optimality", "anytime", "parameters"} <= set(p)


def test_extras_named_in_errors_exist_in_pyproject():
    extras = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["optional-dependencies"]
    assert set(cli.EXTRAS) <= set(extras)
    assert "matplotlib" in extras["picture"] and any(d.startswith("ray") for d in extras["ray"])


def unimportable(tmp_path, module):
    """An environment whose first path entry has a `module` that cannot be imported."""
    fake = tmp_path / "fake"
    (fake / module).mkdir(parents=True)
    (fake / module / "__init__.py").write_text(f"raise ImportError('no {module} here')\n")
    return dict(os.environ, PYTHONPATH=os.pathsep.join([str(fake)] + [p for p in sys.path if p]))


def test_bench_on_ray_without_ray_is_one_line_naming_the_extra(tmp_path):
    r = subprocess.run(CLI + ["bench", "dogar-sec6", "-o", str(tmp_path / "r.csv"), "--n", "4", "--seeds", "1",
                              "--executor", "ray", "--quiet"], capture_output=True, text=True,
                       env=unimportable(tmp_path, "ray"), cwd=ROOT)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert r.stderr.strip().splitlines() == [
        f"objsearch: error: objsearch bench: --executor ray needs Ray: {cli.EXTRAS['ray']}"]
