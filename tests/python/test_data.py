"""objsearch.data and --example: the bundled files by name (here from the
checkout's data/; test_wheel.py checks them inside an installed wheel)."""
import json
import subprocess
import sys

import pytest

import objsearch

CLI = [sys.executable, "-m", "objsearch"]


def test_names_are_the_bundled_files(data_dir):
    assert objsearch.data.names("scene") == sorted(p.stem for p in (data_dir / "scenes").glob("*.yaml"))
    assert objsearch.data.names("problem") == sorted(p.stem for p in (data_dir / "problems").glob("*.json"))
    assert objsearch.data.scene("shelf").read_bytes() == (data_dir / "scenes/shelf.yaml").read_bytes()
    assert objsearch.data.path("robots/objsearch_mm.urdf").is_file()
    p = objsearch.load_problem(objsearch.data.problem("two-shelves"))
    assert p.name == "two-shelves"


def test_unknown_names_are_one_line_listing_what_there_is():
    with pytest.raises(objsearch.Error, match=r"^kitchen: no bundled scene of that name \(there are: cabinet, "):
        objsearch.data.scene("kitchen")
    with pytest.raises(objsearch.Error, match=r"no such bundled file"):
        objsearch.data.path("scenes/kitchen.yaml")
    with pytest.raises(objsearch.Error, match=r"kind: must be one of scene, problem, robot"):
        objsearch.data.names("mesh")


def test_example_on_the_command_line(tmp_path):
    r = subprocess.run(CLI + ["plan", "--example", "two-shelves", "--planner", "exact", "--json"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    plan = json.loads(r.stdout)
    assert plan["status"] == "optimal" and plan["cost"] == pytest.approx(6.75)  # docs/problem-format.md's worked example
    out = tmp_path / "shelf.json"
    r = subprocess.run(CLI + ["build", "--example", "shelf", "-o", str(out), "--quiet"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert objsearch.load_problem(out).num_cells > 0
    for argv in (["plan", "x.json", "--example", "two-shelves"], ["plan"], ["build", "--example", "kitchen", "-o", "k.json"]):
        r = subprocess.run(CLI + argv, capture_output=True, text=True, cwd=tmp_path)
        assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr, r.stderr
    assert not (tmp_path / "k.json").exists()
