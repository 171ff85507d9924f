"""The search session and the simulator from Python (docs/execution.md),
checked against bench.reveal_times (the format's rules read independently
of the C++ evaluate), the exact planner, and the build's own motions."""
import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import objsearch
from objsearch import bench
from objsearch.bench import cells_of, reveal_times

from docs_snippets import ROOT, environment, workdir

CLI = [sys.executable, "-m", "objsearch"]


def run_session(search, found_at=None):
    """Polls and observes until done; the target is 'found' after step found_at."""
    actions = []
    while True:
        a = search.next_step()
        assert search.next_step().target == a.target  # polled twice: the same
        if a.kind == "done":
            return actions, a
        actions.append(a)
        search.observe(target_found=found_at is not None and len(actions) == found_at + 1)


@pytest.mark.parametrize("name", ["two-shelves", "mobile-small", "dogar-fig4-joint-occlusion", "grasp-alternatives"])
def test_a_session_without_surprises_executes_the_plan(problems_dir, name):
    problem = objsearch.load_problem(problems_dir / f"{name}.json")
    plan = objsearch.plan(problem, "exact")
    search = objsearch.Search(problem, planner="exact")
    actions, done = run_session(search)
    assert done.done_reason == "exhausted"
    assert [(a.kind, a.target) for a in actions] == plan.step_pairs()
    assert [a.duration for a in actions] == pytest.approx([s.duration for s in plan.steps], rel=1e-12)
    assert search.replans == 0 and search.finished and not search.found
    assert search.elapsed == pytest.approx(sum(s.duration for s in plan.steps), rel=1e-12)
    with pytest.raises(objsearch.Error, match="the search is over"):
        search.observe()


def test_the_residual_optimum_is_the_conditional_remaining_time(problems_dir):
    # Independent: reveal times from bench.reveal_times (the format's rules
    # in Python), the optimum from the exact planner on the residual problem.
    for name in ["two-shelves", "mobile-small", "dogar-fig3-accessibility", "cc-counterexample"]:
        problem = objsearch.load_problem(problems_dir / f"{name}.json")
        data = problem.to_dict()
        cells = cells_of(data)
        w = np.array([c["weight"] for c in cells])
        search = objsearch.Search(problem, planner="exact")
        reveal = np.array(reveal_times(data, search.session.plan_steps))
        now = 0.0
        while True:
            a = search.next_step()
            if a.kind == "done":
                break
            search.observe()
            now += a.duration
            if search.finished:
                break
            unseen = ~search.session.seen
            assert np.array_equal(unseen, reveal > now + 1e-9 * max(1.0, now))
            expected = float((w[unseen] * (reveal[unseen] - now)).sum() / w[unseen].sum())
            residual = search.residual_problem()
            assert residual.start == search.keyplace
            assert residual.num_cells == int(unseen.sum())
            assert objsearch.plan(residual, "exact").expected_time == pytest.approx(expected, rel=1e-9)


def test_a_failed_pick_is_planned_again(problems_dir):
    problem = objsearch.load_problem(problems_dir / "two-shelves.json")
    search = objsearch.Search(problem, planner="exact")
    a = search.next_step()
    while a.kind != "pick":
        search.observe()
        a = search.next_step()
    removed = list(search.removed)
    search.observe(pick_failed=True, duration=3.5)
    assert search.session.replan_pending and search.removed == removed
    b = search.next_step()
    assert search.replans == 1 and search.session.plan_position == 0
    assert b.kind == "pick"
    assert search.history[-1] == {"action": "pick", "target": a.target, "duration": 3.5, "pick_failed": True,
                                  "target_found": False, "cells_seen": 0}
    retry = objsearch.Search(problem, planner="exact", replan=False)
    a = retry.next_step()
    while a.kind != "pick":
        retry.observe()
        a = retry.next_step()
    retry.observe(pick_failed=True)
    assert retry.next_step().target == a.target and retry.replans == 0


def test_misuse_is_a_clear_error(problems_dir):
    problem = objsearch.load_problem(problems_dir / "two-shelves.json")
    with pytest.raises(objsearch.Error, match="unknown planner 'nope'"):
        objsearch.Search(problem, planner="nope")
    with pytest.raises(objsearch.Error, match="takes problems with one key-place"):
        objsearch.Search(problem, planner="astar")
    search = objsearch.Search(problem, planner="exact")
    with pytest.raises(objsearch.Error, match="no step is pending"):
        search.observe()
    assert search.next_step().kind == "move"
    with pytest.raises(objsearch.Error, match="not a pick"):
        search.observe(pick_failed=True)
    with pytest.raises(objsearch.Error, match="duration must be"):
        search.observe(duration=-1.0)
    with pytest.raises(objsearch.Error, match="time_limit"):
        objsearch.Search(problem, time_limit=-1)
    other = objsearch.load_problem(problems_dir / "mobile-small.json")
    with pytest.raises(objsearch.Error, match="initial_plan was made for problem 'mobile-small'"):
        objsearch.Search(problem, initial_plan=objsearch.plan(other, "exact"))
    given = objsearch.plan(problem, "greedy" if problem.single_keyplace else "flat-astar")
    assert objsearch.Search(problem, initial_plan=given).session.plan_steps == given.step_pairs()


def test_a_saved_session_continues_after_a_restart(problems_dir, tmp_path):
    problem = objsearch.load_problem(problems_dir / "mobile-small.json")
    a = objsearch.Search(problem, planner="exact")
    for _ in range(2):
        a.next_step()
        a.observe()
    pending = a.next_step()  # saved in the middle of a step
    path = tmp_path / "state.json"
    a.save(path)
    state = json.loads(path.read_text())
    assert state["format"] == "objsearch.session/1" and state["pending"] is True
    assert state["keyplace"] == a.keyplace and state["removed"] == a.removed
    b = objsearch.Search.load(problem, path)
    assert b.next_step().target == pending.target
    actions_a, _ = run_session(a)
    actions_b, _ = run_session(b)
    assert [(x.kind, x.target) for x in actions_a] == [(x.kind, x.target) for x in actions_b]
    assert a.elapsed == b.elapsed and a.history == b.history
    # For another problem: refused, naming both.
    other = objsearch.load_problem(problems_dir / "two-shelves.json")
    with pytest.raises(objsearch.Error, match="not for the problem given"):
        objsearch.Search.load(other, path)
    # A failed save leaves nothing, and the old file stays whole.
    with pytest.raises(objsearch.Error):
        a.save(tmp_path / "missing" / "state.json")
    assert not (tmp_path / "missing").exists()
    assert json.loads(path.read_text()) == state


def test_simulated_times_are_the_plans_reveal_times(problems_dir):
    problem = objsearch.load_problem(problems_dir / "mobile-small.json")
    r = objsearch.simulate(problem, samples=3000, planner="exact", seed=5)
    data = problem.to_dict()
    weights = [c["weight"] for c in cells_of(data)]
    plan = objsearch.plan(problem, "exact")
    reveal = np.array(reveal_times(data, plan.step_pairs()))
    # Each run's time is the reveal time of the cell its target hid in
    # (bench.reveal_times, independent of the C++), on bench's draws.
    assert np.array_equal(r["target_cells"], bench.draw_cells(weights, 3000, 5))
    np.testing.assert_allclose(r["time_to_find"], reveal[r["target_cells"]], rtol=1e-12)
    assert r["mean"] == pytest.approx(bench.simulate_execution(weights, reveal, 3000, 5)["mean"], rel=1e-12)
    assert r["found"] == 3000 and r["replans"] == 0
    lo, hi = r["ci95"]
    assert lo <= plan.expected_time <= hi
    assert r["expected_time"] == pytest.approx(plan.expected_time, rel=1e-12)


def test_simulated_mean_on_the_dogar_shelf_is_in_the_interval(data_dir):
    # Dogar's Table 1 setting: the shelf with the simple manipulator.
    problem, _ = objsearch.build_problem(data_dir / "scenes" / "shelf.yaml", robot="simple", threads=1)
    for planner in ("connected-components", "greedy"):
        r = objsearch.simulate(problem, samples=1000, planner=planner, seed=2)
        lo, hi = r["ci95"]
        assert lo <= r["expected_time"] <= hi, (planner, r["expected_time"], r["ci95"])
        assert r["found"] == 1000


def test_simulated_pick_failures_are_replanned(problems_dir):
    problem = objsearch.load_problem(problems_dir / "mobile-small.json")
    r = objsearch.simulate(problem, samples=300, planner="exact", seed=3, pick_failure=0.3)
    assert r["found"] == 300 and r["pick_failures"] > 0
    assert r["replans"] == r["pick_failures"]  # each failure leaves the target unseen: one replan
    base = objsearch.simulate(problem, samples=300, planner="exact", seed=3)
    # Failures only add time, run by run (the same cells drawn).
    assert np.all(r["time_to_find"] >= base["time_to_find"] - 1e-9)
    with pytest.raises(objsearch.Error, match="pick_failure must be in"):
        objsearch.simulate(problem, samples=10, pick_failure=1.0)
    with pytest.raises(objsearch.Error, match="samples must be"):
        objsearch.simulate(problem, samples=1)


def test_actions_carry_the_builds_motions(tmp_path):
    from motion_scenes import two_rooms_scene

    problem, report = objsearch.build_problem(two_rooms_scene(tmp_path), robot="default", threads=2)
    motions = {(m["object"], m["grasp"]): m for m in report.pick_motions}
    assert motions
    search = objsearch.Search(problem, report=report, planner="exact")
    kps = [k for k, _ in problem.keyplaces]
    at = problem.start
    picks = 0
    while True:
        a = search.next_step()
        if a.kind == "done":
            break
        assert a.has_motion
        if a.kind == "move":
            np.testing.assert_array_equal(a.base_path, report.base_path(kps.index(at), kps.index(a.target)))
            at = a.target
        else:
            m = motions[(a.target_index, a.grasp)]
            np.testing.assert_array_equal(a.approach, m["approach"])
            np.testing.assert_array_equal(a.retreat, m["retreat"])
            np.testing.assert_array_equal(a.object_in_tool, m["object_in_tool"])
            assert list(a.base_pose) == pytest.approx(m["base"])
            assert a.duration == pytest.approx(m["time"])
            picks += 1
        search.observe()
    assert picks > 0


def test_objsearch_simulate_on_the_command_line(tmp_path):
    r = subprocess.run(CLI + ["simulate", "--example", "two-shelves", "--samples", "800", "--planner", "exact",
                              "--json"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    lo, hi = out["ci95"]
    plan = objsearch.plan(objsearch.load_problem(ROOT / "data/problems/two-shelves.json"), "exact")
    assert out["expected_time"] == pytest.approx(plan.expected_time, rel=1e-12)
    assert lo <= out["expected_time"] <= hi and out["samples"] == 800 and out["found"] == 800
    text = subprocess.run(CLI + ["simulate", "--example", "two-shelves", "--samples", "200", "--pick-failure", "0.2"],
                          capture_output=True, text=True)
    assert text.returncode == 0, text.stderr
    assert re.search(r"95% CI \[[0-9.e+-]+, [0-9.e+-]+\]", text.stdout)
    assert "replans" in text.stdout
    bad = subprocess.run(CLI + ["simulate", "--example", "two-shelves", "--samples", "1"], capture_output=True,
                         text=True)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "samples must be" in bad.stderr


def test_the_robot_loop_example(tmp_path):
    cwd = workdir(tmp_path)
    r = subprocess.run([sys.executable, "examples/robot_loop.py"], cwd=cwd, env=environment(cwd),
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    m = re.search(r"found the target in cell (\d+) after (\d+) steps: ([0-9.e+-]+) s, (\d+) replans", r.stdout)
    assert m, r.stdout
    cell, steps, elapsed, replans = int(m.group(1)), int(m.group(2)), float(m.group(3)), int(m.group(4))
    assert "restarted from robot-loop-session.json" in r.stdout and "the object slipped" in r.stdout
    assert replans == 1
    # Independently of the session: replay the saved history with the
    # format's rule; the target's cell is seen after the last step and not before.
    problem = json.loads((tmp_path / "robot-loop-problem.json").read_text())
    state = json.loads((tmp_path / "robot-loop-session.json").read_text())
    history = state["history"]
    assert len(history) == steps and state["found"] is True
    assert elapsed == pytest.approx(sum(h["duration"] for h in history), rel=1e-5)
    views = cells_of(problem)[cell]["views"]
    at, removed, seen_after = problem["start"], set(), []
    for h in history:
        if h["action"] == "move":
            at = h["target"]
        elif not h["pick_failed"]:
            removed.add(h["target"])
        seen_after.append(any(v["keyplace"] == at and removed.issuperset(v["occluders"]) for v in views))
    assert seen_after[-1] and not any(seen_after[:-1])
    assert [h["target_found"] for h in history] == seen_after
