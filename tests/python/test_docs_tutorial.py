"""docs/tutorial.md runs as written and prints what it says it prints: its
Python blocks in one session, then its shell blocks, in one temporary folder
(tests/python/docs_snippets.py); each run block's stdout must equal the
```output block after it."""
import json
import re

import pytest

from objsearch.bench import cells_of, reveal_times

from docs_snippets import ROOT, blocks, run_page, workdir

TUTORIAL = ROOT / "docs" / "tutorial.md"


@pytest.fixture(scope="module")
def ran(tmp_path_factory):
    cwd = workdir(tmp_path_factory.mktemp("tutorial"))
    return cwd, run_page(TUTORIAL, cwd)


def lines(text):
    return [line.rstrip() for line in text.rstrip().splitlines()]


def test_every_block_runs_and_states_its_output():
    page = blocks(TUTORIAL)
    runnable = [b for b in page if b.runs]
    assert {b.lang for b in runnable} >= {"python", "sh"}
    assert not [b for b in page if b.skip], "the tutorial leaves nothing out"
    unstated = [str(b) for b in runnable if b.expected is None]
    assert not unstated, f"run blocks with no output block after them: {unstated}"


def test_each_block_prints_what_the_page_says(ran):
    _, results = ran
    wrong = [f"{b}:\n  page says: {lines(b.expected)}\n  printed:   {lines(out)}"
             for b, out in results if lines(out) != lines(b.expected)]
    assert not wrong, "\n".join(wrong)


def test_the_saved_plan_costs_what_the_page_says(ran):
    """The plan file the tutorial writes, costed from the format's definition."""
    cwd, _ = ran
    problem = json.loads((cwd / "shelf.json").read_text())
    plan = json.loads((cwd / "shelf-plan.json").read_text())
    times = reveal_times(problem, [(s["action"], s.get("keyplace") or s["object"]) for s in plan["steps"]])
    cost = sum(c["weight"] * t for c, t in zip(cells_of(problem), times))
    stated = re.search(r"^shelf-plan\.json: legal and complete.*\n.*\(cost ([0-9.]+)\)$", TUTORIAL.read_text(), re.M)
    assert stated and f"{cost:.6g}" == stated.group(1)
    assert (cwd / "shelf.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
