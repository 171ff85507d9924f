"""Compact problem files from Python and the command line: the cell_runs
form and gzip read back to the problem that was written."""
import gzip
import json
import subprocess
import sys

import pytest

import objsearch
import objsearch.bench

CLI = [sys.executable, "-m", "objsearch"]


def test_runs_and_gzip_read_back_the_same_problem(tmp_path, problems_dir):
    p = objsearch.load_problem(problems_dir / "mobile-small.json")
    plain = p.to_json()
    for name, cells in [("a.json", "runs"), ("b.json.gz", "runs"), ("c.json.gz", "list"), ("d.json", "list")]:
        objsearch.save_problem(p, tmp_path / name, cells=cells)
        raw = (tmp_path / name).read_bytes()
        text = gzip.decompress(raw).decode() if name.endswith(".gz") else raw.decode()
        assert ("cell_runs" in json.loads(text)) == (cells == "runs"), name
        assert objsearch.load_problem(tmp_path / name).to_json() == plain, name
    # The runs expand to the plain list's cells, one for one (checked here from
    # the JSON alone, not through the reader).
    compact = json.loads(p.to_json(cells="runs"))
    expanded = [{"weight": w, "views": compact["cell_views"][i]} for i, w, n in compact["cell_runs"] for _ in range(n)]
    assert expanded == json.loads(plain)["cells"]
    assert objsearch.bench.cells_of(compact) == expanded  # the format's rule in Python, for tools and tests
    assert p.num_cells == sum(n for _, _, n in compact["cell_runs"]) > len(compact["cell_runs"])


def test_a_bad_encoding_name_or_a_damaged_file_is_one_line(tmp_path, problems_dir):
    p = objsearch.load_problem(problems_dir / "two-shelves.json")
    with pytest.raises(objsearch.Error, match=r"cells: must be 'list' or 'runs', not 'rle'"):
        objsearch.save_problem(p, tmp_path / "x.json", cells="rle")
    assert not list(tmp_path.iterdir())
    objsearch.save_problem(p, tmp_path / "p.json.gz")
    (tmp_path / "cut.json.gz").write_bytes((tmp_path / "p.json.gz").read_bytes()[:40])
    with pytest.raises(objsearch.Error) as e:
        objsearch.load_problem(tmp_path / "cut.json.gz")
    assert str(e.value).startswith(str(tmp_path / "cut.json.gz") + ": not a whole gzip stream") and "\n" not in str(e.value)


def test_build_writes_the_compact_form_and_validate_reads_gzip(tmp_path, data_dir):
    out = tmp_path / "shelf.json.gz"
    r = subprocess.run(CLI + ["build", str(data_dir / "scenes/shelf.yaml"), "-o", str(out), "--quiet"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    doc = json.loads(gzip.decompress(out.read_bytes()))
    assert "cell_runs" in doc and "cells" not in doc
    v = subprocess.run(CLI + ["validate", str(out)], capture_output=True, text=True)
    assert v.returncode == 0, v.stderr
    plain = tmp_path / "shelf.json"
    r = subprocess.run(CLI + ["build", str(data_dir / "scenes/shelf.yaml"), "-o", str(plain), "--cells", "list",
                              "--quiet"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "cells" in json.loads(plain.read_text())
    assert objsearch.load_problem(plain).to_json() == objsearch.load_problem(out).to_json()
