"""The benchmark runner: rows per (scene, planner), resume, a killed worker,
an interrupted run, and the same rows whatever the worker count."""
import math
import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest

from objsearch import bench

ROOT = pathlib.Path(__file__).resolve().parents[2]

KW = dict(ns=(4,), seeds=4, planners=("greedy", "astar"), time_limit=5.0, progress=False)


def stable(rows):
    """Rows without the measured seconds."""
    return [{k: v for k, v in r.items() if k not in bench.TIMING} for r in rows]


def test_rows_resume_and_worker_count(tmp_path):
    a = str(tmp_path / "a.csv")
    counts = bench.run("dogar-sec6", a, workers=2, **KW)
    assert counts == {"tasks": 4, "run": 4, "skipped": 0, "rows": 8}
    rows = bench.read_rows(a)
    assert [(r["seed"], r["planner"]) for r in rows] == [(str(s), p) for s in range(1, 5) for p in ("astar", "greedy")]
    # astar is optimal: greedy is never cheaper.
    for s in range(4):
        assert float(rows[2 * s + 1]["cost"]) >= float(rows[2 * s]["cost"]) - 1e-9
    # Again: nothing to do, nothing written.
    assert bench.run("dogar-sec6", a, workers=2, **KW) == {"tasks": 4, "run": 0, "skipped": 4, "rows": 0}
    assert bench.read_rows(a) == rows
    # One worker gives the same rows.
    b = str(tmp_path / "b.csv")
    bench.run("dogar-sec6", b, workers=1, **KW)
    assert stable(bench.read_rows(b)) == stable(rows)


def test_a_killed_worker_is_survived(tmp_path, monkeypatch):
    clean = str(tmp_path / "clean.csv")
    bench.run("dogar-sec6", clean, workers=2, **KW)
    out = str(tmp_path / "killed.csv")
    monkeypatch.setenv("OBJSEARCH_BENCH_KILL_SEED", "2")
    monkeypatch.setenv("OBJSEARCH_BENCH_KILL_MARKER", str(tmp_path / "died-once"))
    counts = bench.run("dogar-sec6", out, workers=2, **KW)
    assert os.path.exists(tmp_path / "died-once")  # the worker did die
    assert counts["run"] == 4 and counts["rows"] == 8
    assert stable(bench.read_rows(out)) == stable(bench.read_rows(clean))


def test_an_interrupted_run_resumes_without_redoing_rows(tmp_path):
    out = tmp_path / "r.csv"
    cmd = [sys.executable, "-m", "objsearch", "bench", "dogar-sec6", "-o", str(out), "--n", "4", "--seeds", "8",
           "--planner", "greedy", "--workers", "1", "--quiet"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = time.time() + 60
    while time.time() < deadline and (not out.exists() or out.read_text().count("\n") < 3):
        time.sleep(0.02)
    os.killpg(proc.pid, signal.SIGKILL)  # the runner and its workers, mid-run
    proc.wait()
    before = bench.read_rows(str(out))
    assert 2 <= len(before) < 8
    with open(out, "a") as f:  # and a row torn by the kill
        f.write("dogar-sec6,dogar-sec6/n4/s9")
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert f"{len(before)} already there" in r.stdout
    after = bench.read_rows(str(out))
    assert len(after) == 8
    # The finished rows are kept as they were (their seconds too): not redone.
    assert {tuple(x.items()) for x in before} <= {tuple(x.items()) for x in after}
    clean = tmp_path / "clean.csv"
    bench.run("dogar-sec6", str(clean), workers=2, ns=(4,), seeds=8, planners=("greedy",), progress=False)
    assert stable(after) == stable(bench.read_rows(str(clean)))


def test_the_ray_executor_gives_the_same_rows_and_survives_a_killed_worker(tmp_path, monkeypatch):
    # A local Ray instance (Ray is a test requirement here, an optional extra
    # for users: pip install 'objsearch[ray]').
    local = str(tmp_path / "local.csv")
    bench.run("dogar-sec6", local, workers=2, **KW)
    out = str(tmp_path / "ray.csv")
    monkeypatch.setenv("OBJSEARCH_BENCH_KILL_SEED", "3")
    monkeypatch.setenv("OBJSEARCH_BENCH_KILL_MARKER", str(tmp_path / "ray-died-once"))
    counts = bench.run("dogar-sec6", out, workers=2, executor="ray", **KW)
    assert os.path.exists(tmp_path / "ray-died-once")
    assert counts["run"] == 4 and counts["rows"] == 8
    assert stable(bench.read_rows(out)) == stable(bench.read_rows(local))


# dogar-sec62: plan once, then simulate execution over hidden targets.

def _two_shelf_problem():
    """Three key-places; cup has two grasps (2 s once bottle is gone, else 5 s)."""
    return {
        "format": "objsearch.problem/1", "name": "reveal-times",
        "keyplaces": [{"id": "start", "kind": "start"}, {"id": "shelf", "kind": "container"},
                      {"id": "door", "kind": "viewpoint"}],
        "start": "start", "travel_time": [[0, 4.0, 6.5], [4.0, 0, 3.0], [6.5, 3.0, 0]],
        "objects": [{"id": "box", "keyplace": "shelf", "pick_time": 9.0, "blocked_by": ["bottle"]},
                    {"id": "bottle", "keyplace": "shelf", "pick_time": 6.0, "blocked_by": []},
                    {"id": "cup", "keyplace": "shelf",
                     "grasps": [{"time": 2.0, "blocked_by": ["bottle"]}, {"time": 5.0, "blocked_by": []}]}],
        "cells": [{"weight": 0.30, "views": [{"keyplace": "shelf", "occluders": ["box"]}]},
                  {"weight": 0.05, "views": [{"keyplace": "shelf", "occluders": ["box", "bottle"]}]},
                  {"weight": 0.01, "views": [{"keyplace": "door", "occluders": []},
                                             {"keyplace": "shelf", "occluders": ["bottle"]}]},
                  {"weight": 0.20, "views": [{"keyplace": "shelf", "occluders": []}]},
                  {"weight": 0.10, "views": [{"keyplace": "shelf", "occluders": ["cup"]}]}],
    }


def test_reveal_times_by_hand_and_against_evaluate():
    import objsearch

    data = _two_shelf_problem()
    problem = objsearch.Problem.from_dict(data)
    plans = {  # hand-computed: the end of the step that first shows each cell
        (("move", "shelf"), ("pick", "cup"), ("pick", "bottle"), ("pick", "box")): [24, 24, 15, 4, 9],
        (("move", "shelf"), ("pick", "bottle"), ("pick", "cup"), ("pick", "box")): [21, 21, 10, 4, 12],
        (("move", "door"), ("move", "shelf"), ("pick", "bottle"), ("pick", "box"), ("pick", "cup")):
            [24.5, 24.5, 6.5, 9.5, 26.5],  # cup: the 2 s grasp, bottle is gone
    }
    weights = [c["weight"] for c in data["cells"]]
    for steps, hand in plans.items():
        times = bench.reveal_times(data, steps)
        assert times == pytest.approx(hand, abs=1e-12)
        ev = objsearch.evaluate(problem, list(steps))
        assert list(ev["reveal_time"]) == pytest.approx(hand, abs=1e-9)
        assert sum(w * t for w, t in zip(weights, times)) / sum(weights) == pytest.approx(ev["expected_time"], rel=1e-12)
    with pytest.raises(ValueError, match="blocked"):
        bench.reveal_times(data, [("move", "shelf"), ("pick", "box")])
    with pytest.raises(ValueError, match="unrevealed"):
        bench.reveal_times(data, [("move", "shelf"), ("pick", "bottle")])


def test_simulate_execution_quantiles_are_exact():
    # Weights 1, 2, 7 on times 3, 5, 8: P(T <= 3) = .1, P(T <= 5) = .3.
    sim = bench.simulate_execution([1, 2, 7], [3.0, 5.0, 8.0], 4000, 7)
    assert sim["median"] == 8.0 and sim["p95"] == 8.0 and sim["max"] == 8.0
    assert bench.simulate_execution([6, 2, 2], [3.0, 5.0, 8.0], 10, 1)["median"] == 3.0
    mean = (1 * 3 + 2 * 5 + 7 * 8) / 10
    assert abs(sim["mean"] - mean) <= 4 * sim["sd"] / math.sqrt(sim["draws"])


def test_dogar_sec62_rows_and_simulated_execution(tmp_path):
    import objsearch

    out = str(tmp_path / "sec62.csv")
    counts = bench.run("dogar-sec62", out, workers=1, ns=(0,), seeds=1, progress=False)
    assert counts == {"tasks": 1, "run": 1, "skipped": 0, "rows": 4}
    rows = bench.read_rows(out)
    assert [(r["scene"], r["n"], r["planner"]) for r in rows] == [
        ("dogar-sec62/shelf/s1", "0", p) for p in ("astar", "connected-components", "greedy", "random")]
    assert set(bench.COLUMNS + list(bench.SEC62_COLUMNS)) <= set(rows[0])
    for r in rows:
        assert r["status"] in ("optimal", "feasible") and int(r["sim_draws"]) == bench.SEC62_DRAWS
        et, mean, sd = float(r["expected_time"]), float(r["sim_mean"]), float(r["sim_sd"])
        assert 0 < float(r["exec_median"]) <= float(r["exec_p95"]) <= float(r["exec_max"])
        # The sample mean of the simulated runs is the plan's expected time
        # (computed by evaluate in C++) within four standard errors.
        assert sd > 0 and abs(mean - et) <= 4 * sd / math.sqrt(int(r["sim_draws"]))
    astar = rows[0]
    assert all(float(r["expected_time"]) >= float(astar["expected_time"]) - 1e-9 for r in rows)
    # The exact mean of reveal_times over the prior is the expected time.
    problem, _ = objsearch.build_problem(str(ROOT / "data" / "scenes" / "shelf.yaml"), threads=1, seed=1, robot="simple")
    data = problem.to_dict()
    plan = objsearch.plan(problem, "connected-components")
    times = bench.reveal_times(data, plan.step_pairs())
    w = [c["weight"] for c in data["cells"]]
    assert sum(a * b for a, b in zip(w, times)) / sum(w) == pytest.approx(plan.expected_time, rel=1e-9)
    assert float(rows[1]["expected_time"]) == pytest.approx(plan.expected_time, rel=1e-12)
    # Resume: nothing to redo; a file of another experiment's header is refused.
    assert bench.run("dogar-sec62", out, workers=1, ns=(0,), seeds=1, progress=False)["run"] == 0
    sec6 = tmp_path / "sec6.csv"
    sec6.write_text(",".join(bench.COLUMNS) + "\n")
    with pytest.raises(ValueError, match="no column sim_draws"):
        bench.run("dogar-sec62", str(sec6), workers=1, ns=(0,), seeds=1, progress=False)
    with pytest.raises(ValueError, match="scene index"):
        bench.run("dogar-sec62", out, workers=1, ns=(3,), seeds=1, progress=False)


def test_omega2_homes_rows_and_the_optimum(tmp_path):
    # One home, one seed, the hierarchical planner and the flat proof: the
    # rows say which key-places the build made, and Omega^2-A*'s cost is the
    # optimum flat-astar proves (an independent search of the flat space).
    out = str(tmp_path / "homes.csv")
    counts = bench.run("omega2-homes", out, workers=1, ns=(0,), seeds=1,
                       planners=("omega2-astar", "omega2-astar-proof", "flat-astar"), progress=False)
    assert counts == {"tasks": 1, "run": 1, "skipped": 0, "rows": 3}
    rows = {r["planner"]: r for r in bench.read_rows(out)}
    assert set(bench.COLUMNS + list(bench.HOMES_COLUMNS)) <= set(rows["flat-astar"])
    flat, omega = rows["flat-astar"], rows["omega2-astar"]
    assert flat["scene"] == "omega2-homes/pomaria2/s1" and flat["status"] == "optimal"
    # Container key-places: one or two for each of Pomaria2's 3 containers
    # (the scene allows two each).
    assert 3 <= int(flat["containers"]) <= 6 and 1 <= int(flat["viewpoints"]) <= 12
    assert int(flat["keyplaces"]) == int(flat["containers"]) + int(flat["viewpoints"]) + 1  # and the start
    assert float(omega["hierarchy_bound"]) == 1.0
    assert float(omega["cost"]) == pytest.approx(float(flat["cost"]), rel=1e-9)
    # Every container searched object by object: a finished search is a proof.
    proof = rows["omega2-astar-proof"]
    assert proof["status"] == "optimal" and float(proof["cost"]) == pytest.approx(float(flat["cost"]), rel=1e-9)
    assert float(omega["lower_bound"]) <= float(flat["cost"]) * (1 + 1e-12)


def _children(pid):
    out = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                out.append(int(entry))
    return out


def _alive(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="PR_SET_PDEATHSIG is Linux's")
def test_workers_die_with_a_killed_main_process(tmp_path):
    out = tmp_path / "r.csv"
    cmd = [sys.executable, "-m", "objsearch", "bench", "dogar-sec6", "-o", str(out), "--n", "4", "--seeds", "200",
           "--planner", "greedy", "--workers", "2", "--quiet"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.time() + 60
        while time.time() < deadline and (not out.exists() or out.read_text().count("\n") < 3):
            time.sleep(0.02)
        workers = _children(proc.pid)
        assert workers, "no pool workers found"
        proc.send_signal(signal.SIGKILL)  # the main process only: no clean-up runs
        proc.wait()
        deadline = time.time() + 10
        while time.time() < deadline and any(_alive(w) for w in workers):
            time.sleep(0.05)
        assert not any(_alive(w) for w in workers), "workers outlived the main process"
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
