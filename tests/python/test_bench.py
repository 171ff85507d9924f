"""The benchmark runner: rows per (scene, planner), resume, a killed worker,
an interrupted run, and the same rows whatever the worker count."""
import os
import signal
import subprocess
import sys
import time

from objsearch import bench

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
