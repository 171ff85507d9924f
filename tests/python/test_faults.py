"""Faults (issue 17): Ctrl-C at seeded moments of loading and validating a
large problem stops the command with exit 130 and one line, and a
--time-limit counts loading. How fast they stop is measured in
bench/limits.py; the bounds here only separate "stops" from "runs to the
end" (validation of this problem alone takes seconds)."""
import json
import math
import random
import signal
import subprocess
import sys
import time

import pytest

import objsearch

CLI = [sys.executable, "-m", "objsearch"]


@pytest.fixture(scope="module")
def big_problem(tmp_path_factory):
    """1,600 viewpoints in a plane (travel times: distances rounded up, plus
    1, so the triangle inequality holds): validation's triangle check is
    cubic, about 8 s here (1,200 took 3 s until validation stopped building
    a string per entry; then under 2.1 s, too short to interrupt reliably)."""
    k = 1600
    rng = random.Random(1)
    pts = [(rng.random() * 100, rng.random() * 100) for _ in range(k)]
    travel = [[0 if i == j else math.ceil(math.dist(pts[i], pts[j]) * 1000) / 1000 + 1 for j in range(k)]
              for i in range(k)]
    problem = {
        "format": "objsearch.problem/1", "name": "big", "start": "start",
        "keyplaces": [{"id": "start", "kind": "start"}] + [{"id": f"v{i}", "kind": "viewpoint"} for i in range(1, k)],
        "travel_time": travel, "objects": [],
        "cells": [{"weight": 1.0, "views": [{"keyplace": f"v{i}", "occluders": []}]} for i in range(1, k)],
    }
    f = tmp_path_factory.mktemp("big") / "big.json"
    f.write_text(json.dumps(problem))
    return f


def _interrupt(args, delay):
    proc = subprocess.Popen(CLI + [str(a) for a in args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    time.sleep(delay)
    running = proc.poll() is None
    sent = time.monotonic()
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    return running, time.monotonic() - sent, proc.returncode, out, err


@pytest.mark.parametrize("command", ["validate", "plan"])
def test_ctrl_c_while_loading_or_validating_stops_it(big_problem, command):
    # Seeded moments after the interpreter and the package are up (about
    # 0.3-1 s here) and before validation ends (seconds later).
    for delay in random.Random(17 if command == "validate" else 18).sample([1.2, 1.5, 1.8, 2.1], 2):
        running, took, code, out, err = _interrupt([command, big_problem], delay)
        assert running, f"{command} ended within {delay} s: the problem is too small to test this"
        assert code == 130, (code, err)
        assert err.strip() == "objsearch: interrupted", err
        assert took < 2.0, f"{command}: {took:.2f} s from SIGINT to exit (before the fix: the whole validation)"


def test_load_problem_ctrl_c_in_python_is_keyboard_interrupt(big_problem):
    code = ("import objsearch, os, signal, threading, time\n"
            "threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT)).start()\n"
            "t = time.monotonic()\n"
            "try:\n"
            f"    objsearch.load_problem({str(big_problem)!r})\n"
            "    print('loaded')\n"
            "except KeyboardInterrupt:\n"
            "    print('interrupted', time.monotonic() - t)\n")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.stdout.startswith("interrupted"), (r.stdout, r.stderr)
    assert float(r.stdout.split()[1]) < 3.0


def test_time_limit_counts_loading(big_problem):
    start = time.monotonic()
    r = subprocess.run(CLI + ["plan", str(big_problem), "--time-limit", "1"], capture_output=True, text=True,
                       timeout=60)
    took = time.monotonic() - start
    assert r.returncode == 1, r.stderr
    assert r.stderr.startswith("objsearch: no plan: ") and "--time-limit of 1 s passed" in r.stderr, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and "Traceback" not in r.stderr
    assert took < 4.0, f"{took:.2f} s: the limit did not count loading (validation alone takes seconds)"
    # In the API, the same limit on load_problem alone raises Stopped.
    with pytest.raises(objsearch.Stopped, match="time limit"):
        objsearch.load_problem(big_problem, time_limit=0.2)


def test_ctrl_c_while_the_package_loads_is_one_line(problems_dir):
    # SIGINT at seeded moments of the first 150 ms: while Python itself
    # starts (site, runpy, importing _quiet_start, the package's first
    # statement) the traceback is the interpreter's; from _quiet_start's
    # first line on it is one line and 130 (a traceback through objsearch's
    # imports before the fix, up to about 50 ms in).
    ours = 0
    for delay in random.Random(5).sample([i * 0.005 for i in range(30)], 30):
        running, _, code, out, err = _interrupt(["validate", problems_dir / "default.json"], delay)
        if "Traceback" in err:
            lines = err.split("KeyboardInterrupt")[0].replace("-m objsearch", "").splitlines()
            handover = [i for i, line in enumerate(lines) if "from . import _quiet_start" in line]
            kept = [line for i, line in enumerate(lines) if not any(i in (h - 1, h) for h in handover)]
            assert not any("objsearch" in line for line in kept), err
            continue
        assert code in (0, 130, -signal.SIGINT), (delay, code, err)  # -SIGINT: before Python's handler
        if code == 130:
            assert err.strip() == "objsearch: interrupted", err
            ours += 1
    assert ours >= 3, "no SIGINT landed while objsearch ran: the moments are off for this machine"
