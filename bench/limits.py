"""Do the command line's limits hold (issue 17)? Measured, not asserted.

- Ctrl-C: SIGINT at seeded moments of `validate` and `plan` on a problem
  with 1,200 key-places (its cubic validation takes seconds): seconds from
  the signal to the exit, and the exit status (130 expected).
- --time-limit 1: the command's wall time on that problem (loading and
  validating count), on connected-components with 20,000 independent
  objects, and on omega2-arastar with a generated Merom1.
- memory limits: what planning adds to the process (the peak resident set
  during `objsearch.plan` minus the resident set before it, in a fresh
  process) against the limit, for the searching planners on a generated
  Merom1 and `exact` on a problem of its size; and the command line's
  `--memory-limit 50` (its peak RSS includes Python and the problem).

    python bench/limits.py [--out bench/out/limits.md]
"""
from __future__ import annotations

import argparse
import json
import math
import os
import pathlib
import random
import signal
import subprocess
import sys
import tempfile
import time

from report_tools import write_report

CLI = [sys.executable, "-m", "objsearch"]


def big_keyplaces(path: pathlib.Path, k: int = 1200) -> None:
    rng = random.Random(1)
    pts = [(rng.random() * 100, rng.random() * 100) for _ in range(k)]
    travel = [[0 if i == j else math.ceil(math.dist(pts[i], pts[j]) * 1000) / 1000 + 1 for j in range(k)]
              for i in range(k)]
    path.write_text(json.dumps({
        "format": "objsearch.problem/1", "name": f"{k}-keyplaces", "start": "start",
        "keyplaces": [{"id": "start", "kind": "start"}] + [{"id": f"v{i}", "kind": "viewpoint"} for i in range(1, k)],
        "travel_time": travel, "objects": [],
        "cells": [{"weight": 1.0, "views": [{"keyplace": f"v{i}", "occluders": []}]} for i in range(1, k)]}))


def independent_objects(path: pathlib.Path, n: int = 20000) -> None:
    rng = random.Random(2)
    path.write_text(json.dumps({
        "format": "objsearch.problem/1", "name": f"{n}-independent", "start": "shelf",
        "keyplaces": [{"id": "shelf", "kind": "container"}], "travel_time": [[0]],
        "objects": [{"id": f"o{i}", "keyplace": "shelf", "pick_time": round(rng.uniform(1, 10), 3)} for i in range(n)],
        "cells": [{"weight": round(rng.uniform(0.1, 1), 4), "views": [{"keyplace": "shelf", "occluders": [f"o{i}"]}]}
                  for i in range(n)]}))


def run(args: list, sigint_after: float | None = None):
    """(wall s, seconds from SIGINT to exit or None, exit status, peak RSS MB)."""
    start = time.monotonic()
    proc = subprocess.Popen(CLI + [str(a) for a in args], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    sent = None
    if sigint_after is not None:
        time.sleep(sigint_after)
        if proc.poll() is None:
            sent = time.monotonic()
            proc.send_signal(signal.SIGINT)
    _, status, usage = os.wait4(proc.pid, 0)
    end = time.monotonic()
    proc.returncode = os.waitstatus_to_exitcode(status)
    proc.stderr.close()
    return end - start, (end - sent) if sent else None, proc.returncode, usage.ru_maxrss / 1024.0


GROWTH = r"""
import json, sys, objsearch
def status(key):
    for line in open("/proc/self/status"):
        if line.startswith(key):
            return int(line.split()[1]) / 1024.0
problem = objsearch.load_problem(sys.argv[1])
open("/proc/self/clear_refs", "w").write("5")  # peak RSS from here
before = status("VmRSS:")
plan = objsearch.plan(problem, sys.argv[2], memory_limit_mb=float(sys.argv[3]), time_limit=60)
print(json.dumps({"status": str(plan.status), "growth": status("VmHWM:") - before, "s": plan.stats.planning_time_s}))
"""


def planning_growth(problem: pathlib.Path, planner: str, mb: float) -> dict:
    out = subprocess.run([sys.executable, "-c", GROWTH, str(problem), planner, str(mb)], capture_output=True,
                         text=True, check=True)
    return json.loads(out.stdout)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="bench/out/limits.md")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        big = pathlib.Path(tmp) / "big.json"
        big_keyplaces(big)
        many = pathlib.Path(tmp) / "many.json"
        independent_objects(many)
        merom1 = pathlib.Path(tmp) / "merom1.json"
        import objsearch

        objsearch.save_problem(objsearch.generators.omega2_domain("merom1", 0), merom1)
        small = pathlib.Path(tmp) / "exact-sized.json"  # 18 objects, 9 key-places: exact's size
        objsearch.save_problem(objsearch.generators.multi_container(3, num_containers=3, num_objects=18,
                                                                    num_viewpoints=6), small)
        moments = random.Random(17).sample([0.8, 1.0, 1.2, 1.5, 1.8, 2.1, 2.4], 4)
        for command in ("validate", "plan"):
            for m in sorted(moments):
                wall, stop, code, rss = run([command, big], sigint_after=m)
                rows.append(["Ctrl-C", f"{command} 1,200 key-places, SIGINT at {m:.1f} s",
                             f"{stop:.3f}" if stop is not None else "ended first", code, f"{wall:.2f}", f"{rss:.0f}"])
        for label, args in [("plan 1,200 key-places (loading counts)", ["plan", big]),
                            ("connected-components, 20,000 independent objects",
                             ["plan", many, "--planner", "connected-components"]),
                            ("omega2-arastar, generated Merom1", ["plan", merom1, "--planner", "omega2-arastar"])]:
            wall, _, code, rss = run(args + ["--time-limit", "1"])
            rows.append(["--time-limit 1", label, "", code, f"{wall:.2f}", f"{rss:.0f}"])
        for planner in ("flat-astar", "omega2-arastar"):
            wall, _, code, rss = run(["plan", merom1, "--planner", planner, "--memory-limit", "50", "--time-limit", "60"])
            rows.append(["--memory-limit 50", f"{planner}, generated Merom1", "", code, f"{wall:.2f}", f"{rss:.0f}"])
        memory_rows = []
        for path, label, planner, mb in [(merom1, "generated Merom1", p, mb)
                                         for p in ("flat-astar", "omega2-astar", "omega2-arastar")
                                         for mb in (50, 300)] + [(small, "18 objects, 9 key-places", "exact", mb)
                                                                  for mb in (20, 100)]:
            g = planning_growth(path, planner, mb)
            memory_rows.append([planner, label, mb, g["status"], f"{g['s']:.2f}", f"{g['growth']:.0f}",
                                "yes" if g["growth"] <= 1.1 * mb else "no"])
    header = ["limit", "case", "s from SIGINT to exit", "exit", "wall s", "peak RSS MB"]
    lines = ["# Limits of the command line (bench/limits.py)", "",
             "Targets (issue 17): Ctrl-C stops within 0.5 s with exit 130; a time limit holds within 10% or "
             "100 ms for the whole command (Python's start included); peak RSS stays near a memory limit.", "",
             "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    header = ["planner", "problem", "limit MB", "status", "planning s", "added to peak RSS MB", "within 10%"]
    lines += ["", "What planning adds to the process (peak RSS during `objsearch.plan` minus RSS before):", "",
              "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in memory_rows]
    write_report(a.out, lines)
    return 0


if __name__ == "__main__":
    sys.exit(main())
