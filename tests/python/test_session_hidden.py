"""Hidden objects (docs/execution.md, "Hidden objects"): the example's
replans of Dogar et al. Fig. 13 checked through a session driven here
against the exact planner, and objsearch simulate on a scene with hidden
objects."""
import json
import re
import subprocess
import sys

import pytest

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
