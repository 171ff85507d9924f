"""Hidden objects (docs/execution.md, "Hidden objects"): the example's
replans of Dogar et al. Fig. 13 checked through a session driven here
against the exact planner, and objsearch simulate on a scene with hidden
objects."""
import json
import re
import subprocess
import sys

import numpy as np
import pytest
import yaml

import objsearch

from docs_snippets import ROOT, environment, workdir

CLI = [sys.executable, "-m", "objsearch"]
FIG13 = ROOT / "data/scenes/hidden-fig13.yaml"


def picks(search):
    return [i for _, i in search.session.plan_steps[search.session.plan_position:]]


def test_the_hidden_objects_example_replans_as_fig13(tmp_path):
    cwd = workdir(tmp_path)
    r = subprocess.run([sys.executable, "examples/hidden_objects.py"], cwd=cwd, env=environment(cwd),
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr
    first = re.search(r"first plan \(connected-components\): (.*)", r.stdout).group(1).split()
    events = re.findall(r"after step (\d+): revealed (\S+); .*\n  plan was:  (.*)\n  plan now:  (.*)  \((.*)\)",
                        r.stdout)
    assert [(int(e[0]), e[1], e[4]) for e in events] == [(2, "h1", "appended"), (3, "h2", "order changed")], r.stdout

    # Independently of the example and of the simulator's loop: a session
    # driven here through the printed steps, the problems rebuilt by the
    # world, each replan against the exact planner on what is left.
    world = objsearch.HiddenWorld(objsearch.load_scene(FIG13))
    search = objsearch.Search(world.start_problem(), planner="connected-components")
    assert picks(search) == first
    revealed = [False] * len(world.hidden_ids)
    done = 0
    for step, new, before, after, how in events:
        while done < int(step):
            search.next_step()
            search.observe(target_found=False)
            done += 1
        assert picks(search) == before.split()
        revealed[world.hidden_ids.index(new)] = True
        search.update_problem(world.known(revealed))
        residual = search.residual_problem()
        search.next_step()  # plans again
        assert picks(search) == after.split()
        optimum = objsearch.plan(residual, "exact")
        assert optimum.status == "optimal"
        ours = objsearch.evaluate(residual, [("pick", i) for i in after.split()])["expected_time"]
        assert ours == pytest.approx(optimum.expected_time, rel=1e-9)
        going_on = objsearch.evaluate(residual, [("pick", i) for i in before.split() + [new]])["expected_time"]
        if how == "appended":
            assert going_on == pytest.approx(optimum.expected_time, rel=1e-9)
        else:
            assert going_on > optimum.expected_time * (1 + 1e-6)
        search.observe(target_found=False)
        done += 1


def test_objsearch_simulate_on_a_scene_with_hidden_objects():
    args = ["simulate", str(FIG13), "--samples", "300", "--planner", "connected-components", "--json"]
    runs = {}
    for flag in ([], ["--no-replan"]):
        r = subprocess.run(CLI + args + flag, capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        runs[bool(flag)] = json.loads(r.stdout)
    with_replan, without = runs[False], runs[True]
    assert with_replan["hidden"] == ["h1", "h2"] and with_replan["found"] == 300 == without["found"]
    assert with_replan["reveals"] == without["reveals"] > 0  # the same draws reveal the same objects first
    # The first plan is of the four objects known at the start.
    world = objsearch.HiddenWorld(objsearch.load_scene(FIG13))
    first = objsearch.plan(world.start_problem(), "exact")
    assert with_replan["expected_time"] == pytest.approx(first.expected_time, rel=1e-9)
    assert with_replan["mean"] <= without["mean"] + 1e-9


def test_a_larger_hidden_object_is_refused_naming_the_file(tmp_path):
    bad = tmp_path / "big.yaml"
    bad.write_text(FIG13.read_text().replace("shape: {box: [0.05, 0.05, 0.1]}", "shape: {box: [0.05, 0.05, 0.2]}", 1))
    r = subprocess.run(CLI + ["simulate", str(bad), "--samples", "10"], capture_output=True, text=True)
    assert r.returncode == 2 and r.stderr.count("\n") == 1, r.stderr
    assert f"{bad}:" in r.stderr and "'h1' is hidden but not smaller than the target" in r.stderr
    assert "0.05 x 0.05 x 0.2 m" in r.stderr and "0.06 x 0.06 x 0.12 m" in r.stderr


def facing_samples(centre, size, camera, per_edge=2):
    """A box's surface samples (bottom face left out: it rests on the table)
    that face the camera, as perception's target rule places them."""
    out = []
    for axis in range(3):
        for sign in (-1, 1):
            if axis == 2 and sign < 0:
                continue
            normal = np.zeros(3)
            normal[axis] = sign
            u, v = (axis + 1) % 3, (axis + 2) % 3
            for i in range(per_edge):
                for j in range(per_edge):
                    p = np.array(centre, dtype=float) + normal * np.array(size) / 2
                    p[u] += size[u] * ((i + 0.5) / per_edge - 0.5)
                    p[v] += size[v] * ((j + 0.5) / per_edge - 0.5)
                    if normal.dot(camera - p) > 0:
                        out.append(p)
    return out


def segment_meets_box(p, q, lo, hi):
    """Slab test: does the open segment p -> q pass through the box?"""
    t0, t1 = 1e-9, 1 - 1e-9
    d = q - p
    for k in range(3):
        if abs(d[k]) < 1e-15:
            if not lo[k] < p[k] < hi[k]:
                return False
            continue
        a, b = sorted(((lo[k] - p[k]) / d[k], (hi[k] - p[k]) / d[k]))
        t0, t1 = max(t0, a), min(t1, b)
        if t0 >= t1:
            return False
    return True


def test_reveals_agree_with_brute_force_rays():
    # Independently of Embree and of the occluder-set code: a hidden object
    # is revealed when no segment from the camera to its facing samples
    # meets a box still in place (Fig. 13's objects are upright boxes).
    doc = yaml.safe_load(FIG13.read_text())
    boxes = {o["id"]: (np.array(o["pose"]["xyz"]), np.array(o["shape"]["box"])) for o in doc["objects"]}
    _, report = objsearch.build_problem(FIG13)
    x, y = np.asarray(report.keyplace_positions)[0]
    camera = np.array([x, y, doc["camera"]["height"]])
    world = objsearch.HiddenWorld(objsearch.load_scene(FIG13))
    visible = ["a", "b", "c", "d"]
    checked = 0
    for h in world.hidden_ids:
        samples = facing_samples(*boxes[h], camera)
        assert samples
        for mask in range(16):
            removed = [o for i, o in enumerate(visible) if mask >> i & 1]
            present = [o for o in boxes if o != h and o not in removed]
            seen = not any(segment_meets_box(camera, s, c - e / 2, c + e / 2) for s in samples
                           for c, e in (boxes[o] for o in present))
            assert world.visible(h, world.truth.start, removed) == seen, (h, removed)
            checked += 1
    assert checked == 32


def test_the_bench_exact_expectation_from_one_search_equals_one_search_per_cell():
    """bench/hidden_replan.py's exact expectation for a home comes from one
    search run to its end; on Fig. 13 (both policies) its per-cell times are
    the simulator's, one search per cell."""
    import importlib.util

    from objsearch import _core

    spec = importlib.util.spec_from_file_location("hidden_replan", ROOT / "bench" / "hidden_replan.py")
    hr = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(hr)
    world = objsearch.HiddenWorld(objsearch.load_scene(FIG13))
    plan = objsearch.plan(world.start_problem(), "connected-components")
    for replan in (True, False):
        every = _core.simulate_hidden_searches(world, plan, list(range(world.truth.num_cells)),
                                               planner="connected-components", seed=1, replan=replan)
        times, weights = hr.by_one_search(world, plan, "connected-components", 1, replan)
        assert np.array_equal(times, np.asarray(every["time_to_find"], dtype=float))
        assert np.array_equal(weights, np.asarray(world.truth.cell_weights, dtype=float))
