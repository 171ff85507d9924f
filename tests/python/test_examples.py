"""The scripts of examples/ run as their docstrings say, and what they print
and write agrees with an independent reckoning: the plan files re-evaluated
from the format's definition (bench.reveal_times), the optimum from the
problem file's hand-checked meta."""
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from objsearch.bench import cells_of, reveal_times

from docs_snippets import ROOT, environment, workdir


def run_example(name: str, tmp_path: Path) -> str:
    cwd = workdir(tmp_path)
    r = subprocess.run([sys.executable, f"examples/{name}"], cwd=cwd, env=environment(cwd), capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 0, f"examples/{name} exited {r.returncode}:\n{r.stdout}\n{r.stderr}"
    return r.stdout


def cost_from_the_format(problem_file: Path, plan_file: Path) -> float:
    """Sum over cells of weight x reveal time, straight from problem-format.md."""
    problem = json.loads(problem_file.read_text())
    plan = json.loads(plan_file.read_text())
    steps = [(s["action"], s.get("keyplace") or s["object"]) for s in plan["steps"]]
    times = reveal_times(problem, steps)
    return sum(c["weight"] * t for c, t in zip(cells_of(problem), times))


def printed(pattern: str, text: str) -> float:
    m = re.search(pattern, text)
    assert m, f"not printed: {pattern}\n{text}"
    return float(m.group(1))


def test_every_example_is_tested():  # robot_loop.py, hidden_objects.py: tests/python/test_session*.py
    assert {p.name for p in (ROOT / "examples").glob("*.py")} == {"plan_a_shelf.py", "compare_planners.py",
                                                                  "own_robot.py", "robot_loop.py",
                                                                  "hidden_objects.py"}


def test_plan_a_shelf(tmp_path):
    out = run_example("plan_a_shelf.py", tmp_path)
    cost = cost_from_the_format(tmp_path / "shelf.json", tmp_path / "shelf-plan.json")
    assert cost > 0
    assert printed(r"\(cost ([0-9.e+-]+)\)", out) == pytest.approx(cost, rel=1e-5)  # printed with 6 digits
    assert json.loads((tmp_path / "shelf-plan.json").read_text())["cost"] == pytest.approx(cost, rel=1e-9)
    total = sum(c["weight"] for c in cells_of(json.loads((tmp_path / "shelf.json").read_text())))
    assert printed(r"target: ([0-9.e+-]+) s", out) == pytest.approx(cost / total, rel=1e-5)


def test_compare_planners(tmp_path):
    out = run_example("compare_planners.py", tmp_path)
    meta = json.loads((ROOT / "data/problems/mobile-small.json").read_text())["meta"]
    optimum = printed(r"optimum \(exact, optimal\): expected time ([0-9.e+-]+) s", out)
    assert optimum == pytest.approx(meta["optimal_expected_time"], rel=1e-8)
    rows = re.findall(r"^(\S+)\s+(\w+)\s+([0-9.]+)\s+([0-9.]+)\s+[0-9.]+$", out, re.M)
    planners = {name: (status, float(expected)) for name, status, _, expected in rows}
    assert {"exact", "flat-astar", "omega2-arastar"} <= set(planners)
    assert "connected-components" not in planners  # one key-place only; this problem has five
    for name, (status, expected) in planners.items():
        assert expected >= optimum * (1 - 1e-6), name  # printed with 6 decimals
        if status == "optimal":
            assert expected == pytest.approx(optimum, abs=1e-6), name


def test_own_robot(tmp_path):
    out = run_example("own_robot.py", tmp_path)
    assert printed(r"reached within ([0-9.e+-]+) m", out) < 1e-3
    problem = json.loads((tmp_path / "tabletop-own-robot.json").read_text())
    assert "objsearch_mm" in json.dumps(problem["meta"])  # built with the URDF's robot, not the scene's gripper
    cost = cost_from_the_format(tmp_path / "tabletop-own-robot.json", tmp_path / "tabletop-own-robot-plan.json")
    total = sum(c["weight"] for c in cells_of(problem))
    assert printed(r"astar: optimal, expected time ([0-9.e+-]+) s", out) == pytest.approx(cost / total, rel=1e-5)
