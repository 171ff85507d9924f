"""The Python API mirrors the C++ core's key scenarios."""
import math
import threading
import time

import numpy as np
import pytest

import objsearch


def test_version_is_the_cmake_version():
    text = (objsearch_root() / "CMakeLists.txt").read_text()
    assert f"VERSION {objsearch.__version__}" in text


def objsearch_root():
    import pathlib
    return pathlib.Path(__file__).resolve().parents[2]


def test_load_plan_and_evaluate(problems_dir):
    p = objsearch.load_problem(str(problems_dir / "two-shelves.json"))
    plan = objsearch.plan(p, planner="exact")
    assert plan.status == "optimal"
    assert [str(s) for s in plan.steps] == ["move shelf_a", "pick bottle", "pick box"]
    assert plan.cost == pytest.approx(6.75)
    assert plan.expected_time == pytest.approx(18.75)
    assert plan.lower_bound == pytest.approx(6.75)
    ev = objsearch.evaluate(p, plan)
    assert ev["cost"] == pytest.approx(plan.cost)
    assert list(ev["reveal_time"]) == [19.0, 19.0, 10.0]
    assert plan.to_dict()["format"] == "objsearch.plan/1"


def test_dict_round_trip_keeps_meta(problems_dir):
    p = objsearch.load_problem(str(problems_dir / "dogar-fig3-accessibility.json"))
    d = p.to_dict()
    assert d["meta"]["optimal_cost"] == 30.0
    q = objsearch.Problem.from_dict(d)
    assert q.to_dict() == d
    d["cells"][0]["weight"] = -1
    with pytest.raises(objsearch.Error, match=r"cells\[0\]\.weight: must be positive"):
        objsearch.Problem.from_dict(d)


def test_cell_weights_are_a_read_only_view(problems_dir):
    p = objsearch.load_problem(str(problems_dir / "mobile-small.json"))
    w = p.cell_weights
    assert isinstance(w, np.ndarray) and w.dtype == np.float64
    assert w.shape == (p.num_cells,)
    assert not w.flags.writeable
    assert not w.flags.owndata  # a view into the C++ cells, not a copy
    assert w.sum() == pytest.approx(p.total_weight)
    with pytest.raises(ValueError):
        w[0] = 1.0
    # A semantic prior: a new, validated problem.
    q = p.with_cell_weights(np.ones(p.num_cells))
    assert q.total_weight == pytest.approx(p.num_cells)
    with pytest.raises(objsearch.Error):
        p.with_cell_weights(np.zeros(p.num_cells))


def test_planners_agree_with_exact_on_generated_problems():
    for seed in range(60):
        n = 2 + seed % 9
        p = (objsearch.generators.tabletop(seed, n) if seed % 2
             else objsearch.generators.random_structured(seed, n, connected=True))
        best = objsearch.plan(p, "exact").cost
        assert objsearch.plan(p, "astar").cost == pytest.approx(best, rel=1e-9)
        for name in ("greedy", "random", "connected-components"):
            plan = objsearch.plan(p, name)
            assert plan.cost >= best * (1 - 1e-9)
            assert objsearch.evaluate(p, plan)["cost"] == pytest.approx(plan.cost, rel=1e-9)


def test_planner_list_and_errors(problems_dir):
    names = [info.name for info in objsearch.planners()]
    assert names[:5] == ["random", "greedy", "astar", "connected-components", "exact"]
    assert {"omega2-astar", "omega2-arastar", "flat-omega2", "lin", "dogar-greedy", "dogar-tsp", "flat-astar"} <= set(names)
    p = objsearch.load_problem(str(problems_dir / "two-shelves.json"))
    with pytest.raises(objsearch.Error, match="takes problems with one key-place.*use one of exact"):
        objsearch.plan(p, "greedy")
    with pytest.raises(objsearch.Error, match="unknown planner 'dijkstra'"):
        objsearch.plan(p, "dijkstra")
    q = objsearch.load_problem(str(problems_dir / "default.json"))
    with pytest.raises(objsearch.Error, match="has no setting 'depth'"):
        objsearch.plan(q, "astar", depth=3)
    with pytest.raises(objsearch.Error, match="setting 'heuristic' must be one of smith, dogar"):
        objsearch.plan(q, "astar", heuristic="manhattan")
    assert objsearch.plan(q, "random", seed=5).steps == objsearch.plan(q, "random", seed=5).steps


def hard_problem():
    # One component of 30 objects, two joint occlusions per object: A* with
    # Dogar's heuristic runs for many seconds (measured: > 590,000 expansions
    # in 3 s without an answer).
    return objsearch.generators.random_structured(1, 30, connected=True, p_block=0.0, joint_cells=2.0,
                                                  p_multiview=0.0)


def test_time_limit_is_honoured():
    p = hard_problem()
    start = time.monotonic()
    plan = objsearch.plan(p, "astar", time_limit=0.3, heuristic="dogar", prune_irrelevant=False)
    elapsed = time.monotonic() - start
    assert plan.status in ("timeout", "bounded")
    assert elapsed < 3.0


def test_planning_releases_the_gil():
    p = hard_problem()
    ticks = 0
    done = threading.Event()

    def run():
        objsearch.plan(p, "astar", time_limit=0.5, heuristic="dogar", prune_irrelevant=False)
        done.set()

    t = threading.Thread(target=run)
    t.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    t.join()
    assert ticks > 50  # the main thread ran while C++ planned


def test_memory_limit_stops_cleanly():
    plan = objsearch.plan(hard_problem(), "astar", memory_limit_mb=1, heuristic="dogar", prune_irrelevant=False)
    assert plan.status in ("out_of_memory", "bounded")
    assert not math.isnan(plan.stats.planning_time_s)


def test_threads_one_or_two_the_same_omega2_plan():
    p = objsearch.generators.omega2_domain("merom0", 1)
    one = objsearch.plan(p, "omega2-astar", threads=1, parallel_after=0)
    two = objsearch.plan(p, "omega2-astar", threads=2, parallel_after=0)
    assert one.stats.counters["parallel_rounds"] == 0 and one.stats.counters["search_threads"] == 1
    assert two.stats.counters["parallel_rounds"] > 0 and two.stats.counters["search_threads"] == 2
    assert two.cost == pytest.approx(one.cost, rel=1e-12) and two.space_bound == one.space_bound == 1.0
    again = objsearch.plan(p, "omega2-astar", threads=2, parallel_after=0)
    assert again.stats.expanded == two.stats.expanded and list(again.steps) == list(two.steps)
    with pytest.raises(objsearch.Error, match="threads must be >= 0"):
        objsearch.plan(p, "omega2-astar", threads=-1)


def test_omega2_from_python_with_improvements():
    p = objsearch.generators.omega2_domain("pomaria2", 1)
    seen = []
    plan = objsearch.plan(p, "omega2-arastar", on_improvement=seen.append)
    assert seen and seen == plan.improvements
    costs = [i.cost for i in seen]
    assert costs == sorted(costs, reverse=True)
    assert seen[-1].epsilon == 1.0 and seen[-1].bound == pytest.approx(1.0)
    best = objsearch.plan(p, "omega2-astar")
    assert plan.cost == pytest.approx(best.cost, rel=1e-9)
    assert objsearch.evaluate(p, plan)["cost"] == pytest.approx(plan.cost, rel=1e-9)
    for name in ("dogar-greedy", "dogar-tsp"):
        assert objsearch.plan(p, name).cost >= best.cost * (1 - 1e-9)


def test_an_exception_in_the_callback_stops_planning():
    p = objsearch.generators.omega2_domain("merom0", 2)

    def fail(_):
        raise RuntimeError("enough")

    with pytest.raises(RuntimeError, match="enough"):
        objsearch.plan(p, "omega2-arastar", on_improvement=fail)


def test_general_planner_on_a_problem_breaking_the_assumptions():
    p = objsearch.generators.multi_container(4, num_containers=2, num_objects=5, num_viewpoints=2,
                                             occluded_viewpoint_views=True)
    exact = objsearch.plan(p, "exact")
    flat = objsearch.plan(p, "flat-astar")
    assert flat.status == "optimal" and flat.cost == pytest.approx(exact.cost, rel=1e-9)
    omega = objsearch.plan(p, "omega2-astar")
    assert "occluded viewpoint view" in omega.message
    assert omega.fallback == "flat-astar" and "occluded viewpoint view" in omega.fallback_reason
    with pytest.raises(objsearch.Error, match="needs independent containers"):
        objsearch.plan(p, "dogar-tsp")


def test_blocking_across_containers_is_planned_as_one_container_group():
    p = objsearch.generators.multi_container(5, num_containers=2, num_objects=5, num_viewpoints=2,
                                             cross_container_blocking=True)
    exact = objsearch.plan(p, "exact")
    omega = objsearch.plan(p, "omega2-astar")
    assert omega.fallback is None and omega.cost == pytest.approx(exact.cost, rel=1e-9)
    with pytest.raises(objsearch.Error, match="needs independent containers.*blocking across containers"):
        objsearch.plan(p, "dogar-tsp")


def test_an_error_quoting_a_newline_or_nul_is_still_one_line(problems_dir):
    # Found by test_fuzz.py: an id with a newline made the message two lines
    # (and a NUL cut it short); control characters are written as escapes.
    import json

    data = json.loads((problems_dir / "two-shelves.json").read_text())
    data["objects"][0]["blocked_by"] = ["a\nb"]
    with pytest.raises(objsearch.Error) as e:
        objsearch.Problem.from_json(json.dumps(data), "F.json")
    assert str(e.value) == "F.json: objects[0].blocked_by[0]: names no object ('a\\nb')"
    data["objects"][0]["blocked_by"] = ["a\u0000b\tc"]
    with pytest.raises(objsearch.Error) as e:
        objsearch.Problem.from_json(json.dumps(data), "F.json")
    assert str(e.value) == "F.json: objects[0].blocked_by[0]: names no object ('a\\x00b\\tc')"


def test_weights_times_the_total_time_past_a_double_is_an_error(problems_dir):
    # Found by test_fuzz.py: a pick of 1e308 s with weights adding up to 17.5
    # validated (each sum finite), then planned and evaluated to cost inf.
    import json

    data = json.loads((problems_dir / "dogar-fig4-joint-occlusion.json").read_text())
    data["objects"][2]["pick_time"] = 1e308
    with pytest.raises(objsearch.Error, match=r"^F.json: cells: the weights times a plan's total time \(its cost\) "
                                              r"would pass the range of a double"):
        objsearch.Problem.from_json(json.dumps(data), "F.json")
    data["objects"][2]["pick_time"] = 1e306  # 17.5 x ~1e306 is still a double
    p = objsearch.Problem.from_json(json.dumps(data), "F.json")
    assert math.isfinite(objsearch.plan(p, "astar").cost)


def test_omega2_arastar_stopped_at_any_moment_is_a_plan_or_a_timeout():
    # Stops while compiling, planning containers, building the tour tables
    # (a stop there once left a half-built table in use: a crash) or
    # searching: a plan with its true cost, or a timeout; never an error.
    p = objsearch.generators.omega2_domain("merom1", 0)
    for limit in (0.0005, 0.002, 0.005, 0.01, 0.02, 0.04, 0.08):
        plan = objsearch.plan(p, "omega2-arastar", time_limit=limit)
        assert plan.status in ("timeout", "feasible", "bounded", "optimal"), (limit, plan.status, plan.message)
        if plan.steps:
            assert objsearch.evaluate(p, plan)["cost"] == pytest.approx(plan.cost, rel=1e-9)
        else:
            assert plan.status == "timeout" and plan.stop_reason == "time"
