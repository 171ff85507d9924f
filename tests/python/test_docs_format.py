"""docs/problem-format.md's examples are what it says: the problem is
data/problems/two-shelves.json and valid, and the plan is legal, complete and
costs what the page works out by hand (checked by evaluate and, independently,
from the format's definition)."""
import json
import re

import pytest

import objsearch
from objsearch.bench import reveal_times

from docs_snippets import ROOT, blocks

PAGE = ROOT / "docs" / "problem-format.md"


def examples():
    problem, _, plan = [json.loads(b.code) for b in blocks(PAGE) if b.lang == "json"]
    return problem, plan


def test_the_compact_example_is_the_plain_one_with_its_third_cell_twice():
    problem, compact, _ = [json.loads(b.code) for b in blocks(PAGE) if b.lang == "json"]
    assert "cells" not in compact and "cell_runs" in compact
    # Expanded by the page's own rule (here, not by the reader) ...
    expanded = [{"weight": w, "views": compact["cell_views"][i]} for i, w, n in compact["cell_runs"] for _ in range(n)]
    assert expanded == problem["cells"] + problem["cells"][-1:]
    # ... and read by objsearch to that same problem.
    plain = dict(problem, cells=expanded)
    assert objsearch.Problem.from_dict(compact).to_dict() == objsearch.Problem.from_dict(plain).to_dict()


def test_the_problem_example_is_the_bundled_file_and_valid():
    problem, _ = examples()
    bundled = json.loads((ROOT / "data/problems/two-shelves.json").read_text())
    bundled.pop("meta")
    # The same problem once read (the page leaves out an empty blocked_by), and valid.
    assert objsearch.Problem.from_dict(problem).to_dict() == objsearch.Problem.from_dict(bundled).to_dict()
    assert {k: v for k, v in problem.items() if k != "objects"} == {k: v for k, v in bundled.items() if k != "objects"}


def test_the_plan_example_costs_what_the_page_says(tmp_path):
    problem_dict, plan_dict = examples()
    text = PAGE.read_text()
    m = re.search(r"= ([0-9.]+),\s+and ([0-9.]+) / ([0-9.]+) = ([0-9.]+) s", text)
    assert m, "the page's worked cost"
    cost, expected = float(m.group(1)), float(m.group(4))
    assert plan_dict["cost"] == cost and plan_dict["expected_time"] == expected

    steps = [(s["action"], s.get("keyplace") or s["object"]) for s in plan_dict["steps"]]
    times = reveal_times(problem_dict, steps)
    assert sum(c["weight"] * t for c, t in zip(problem_dict["cells"], times)) == pytest.approx(cost, rel=1e-12)

    problem = objsearch.Problem.from_json(json.dumps(problem_dict))
    path = tmp_path / "plan.json"
    path.write_text(json.dumps(plan_dict))
    ev = objsearch.evaluate(problem, objsearch.load_plan(problem, str(path)))
    assert ev["cost"] == pytest.approx(cost, rel=1e-12)
    assert ev["expected_time"] == pytest.approx(expected, rel=1e-12)
    assert objsearch.plan(problem, "exact").cost == pytest.approx(cost, rel=1e-12)  # and it is the optimum
