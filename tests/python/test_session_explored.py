"""Re-use of explored space when picking (docs/execution.md, "Re-use of
explored space") from Python: the session's places chosen in explored
space, never slower than the surface places the plan was made with; the
simulator's times per target cell, each no longer than with the surface
places, and their prior-weighted mean the exact expected time it reports;
the state through save/load; bad input refused."""
import subprocess
import sys

import numpy as np
import pytest

import objsearch
from objsearch import _core

from docs_snippets import ROOT

CLI = [sys.executable, "-m", "objsearch"]


def test_each_pick_gets_a_place_no_slower_than_planned(scene_with_counter, tmp_path):
    search = objsearch.Search(scene_with_counter, placement="explored", planner="connected-components")
    planned = {search.problem.object_ids[p["object"]]: p for p in search.report.placements}
    assert set(planned) == set(search.problem.object_ids)  # the plan's times: every object's surface place
    chosen = 0
    saved = False
    charged = planned_total = 0.0
    while True:
        a = search.next_step()
        if a.kind == "done":
            break
        if a.kind == "pick":
            assert a.placement_chosen
            bound = planned[a.target]["seconds"][a.grasp]
            assert a.placement_bound == pytest.approx(bound, rel=1e-12)
            assert a.placement_time <= bound + 1e-12
            if a.placement_surface == "":  # in the table's explored space
                chosen += 1
                assert a.placement_time < bound
            if not saved:  # a robot restarts: the loaded session chooses places again
                path = tmp_path / "state.json"
                search.save(path)
                loaded = objsearch.Search.load(scene_with_counter, path, placement="explored")
                again = loaded.next_step()
                assert (again.target, again.placement_pose, again.duration) == \
                    (a.target, a.placement_pose, a.duration)
                saved = True
        charged += a.duration
        planned_total += a.duration + (a.placement_bound - a.placement_time if a.kind == "pick" else 0.0)
        search.observe()
    assert chosen >= 3
    # The clock: the problem's times less what each chosen place saved.
    assert search.elapsed == pytest.approx(charged, rel=1e-12)
    assert charged < planned_total - 1.0


def test_the_simulator_times_are_shorter_and_their_mean_is_the_exact_expected_time(scene_with_counter):
    options = objsearch.BuildOptions()
    options.placement.strategy = "explored"
    builder = objsearch.ProblemBuilder(objsearch.load_scene(scene_with_counter), options=options)
    problem, _ = builder.problem()
    plan = objsearch.plan(problem, "connected-components")
    cells = list(range(len(problem.cell_weights)))  # every cell once: the exact mean
    chosen = _core.simulate_searches(plan, cells, explored=builder)
    fixed = _core.simulate_searches(plan, cells)
    w = np.asarray(problem.cell_weights)
    t, t0 = np.asarray(chosen["time_to_find"]), np.asarray(fixed["time_to_find"])
    assert np.all(t <= t0 + 1e-9) and np.any(t < t0 - 1.0)
    assert float((w * t).sum() / w.sum()) == pytest.approx(chosen["expected_time"], rel=1e-9)
    assert float((w * t0).sum() / w.sum()) == pytest.approx(plan.expected_time, rel=1e-9)
    assert fixed["expected_time"] == pytest.approx(plan.expected_time, rel=1e-12)
    # simulate() sums it up the same way.
    r = objsearch.simulate(scene_with_counter, samples=200, placement="explored")
    assert r["places_chosen"] and r["expected_time"] == pytest.approx(chosen["expected_time"], rel=1e-9)
    assert r["planned_expected_time"] == pytest.approx(plan.expected_time, rel=1e-12)


def test_placement_needs_a_scene_and_the_cli_says_what_it_did(scene_with_counter, tmp_path):
    problem, _ = objsearch.build_problem(scene_with_counter, robot="simple")
    with pytest.raises(objsearch.Error, match="applies to a scene"):
        objsearch.Search(problem, placement="explored")
    with pytest.raises(objsearch.Error, match="applies to a scene"):
        objsearch.simulate(problem, samples=10, placement="explored")
    with pytest.raises(objsearch.Error, match="surfaces or explored"):
        objsearch.Search(scene_with_counter, placement="anywhere")
    search = objsearch.Search(scene_with_counter, placement="explored")
    with pytest.raises(objsearch.Error, match="lays the surface places out again"):
        search.missing(["box0"])
    r = subprocess.run(CLI + ["simulate", str(scene_with_counter), "--placement", "explored", "--samples", "100"],
                       capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "places chosen in explored space" in r.stdout and "planned with the surfaces' times" in r.stdout
    # Without surfaces and with blocks: refused, naming the relation and the file once.
    shelf = ROOT / "data" / "scenes" / "shelf.yaml"
    r = subprocess.run(CLI + ["simulate", str(shelf), "--placement", "explored", "--samples", "10"],
                       capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode != 0 and "accessibility relation" in r.stderr
    assert r.stderr.count(f"{shelf}:") == 1, r.stderr
