"""Planning speed of this build against another build of objsearch, in one run.

For a refactor that must not change what planners do or how fast: each task
(a generated problem and a planner) is planned by both builds, alternately,
in fresh processes, ``--repeat`` times; the table gives the median planning
time of each, their ratio, and whether both found the same cost and
expansions. The other build is any folder holding an installed ``objsearch``
package (``--baseline DIR``, put first on ``sys.path``), e.g. made with
``pip install --target DIR .`` from an older checkout.

    python bench/planner_speed.py --baseline /tmp/baseline_pkg [--repeat 5] [--out bench/out/planner_speed.md]
"""
from __future__ import annotations

import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys

from report_tools import write_report

ROOT = pathlib.Path(__file__).resolve().parent.parent

#: (label, generator call, planner, settings): Dogar's single key-place and
#: Cho et al.'s generated homes, every planner family.
TASKS = [
    ("random-structured 24, connected", "random_structured(7, 24, connected=True)", "astar", {}),
    ("random-structured 40", "random_structured(3, 40)", "connected-components", {}),
    ("random-structured 16, connected", "random_structured(5, 16, connected=True)", "exact", {}),
    ("omega2 pomaria2 s1", "omega2_domain('pomaria2', 1)", "omega2-astar", {}),
    ("omega2 merom0 s1", "omega2_domain('merom0', 1)", "omega2-astar", {}),
    ("omega2 benevolence2 s1", "omega2_domain('benevolence2', 1)", "omega2-astar", {}),
    ("omega2 benevolence2 s1", "omega2_domain('benevolence2', 1)", "omega2-arastar", {}),
    ("omega2 merom0 s1", "omega2_domain('merom0', 1)", "flat-astar", {}),
    ("omega2 pomaria2 s2", "omega2_domain('pomaria2', 2)", "lin", {}),
]

CHILD = r"""
import json, sys, time
import objsearch
g = objsearch.generators
problem = eval("g." + sys.argv[1])
settings = json.loads(sys.argv[3])
t0 = time.perf_counter()
plan = objsearch.plan(problem, sys.argv[2], **settings)
wall = time.perf_counter() - t0
stats = plan.stats
planning = stats.planning_time_s if hasattr(stats, "planning_time_s") else stats["planning_time_s"]
expanded = stats.expanded if hasattr(stats, "expanded") else stats["expanded"]
print(json.dumps({"planning_s": planning, "wall_s": wall, "cost": plan.cost, "expanded": expanded}))
"""


def run(pythonpath: str, call: str, planner: str, settings: dict) -> dict:
    env = dict(os.environ)
    if pythonpath:
        env["PYTHONPATH"] = pythonpath
    else:
        env.pop("PYTHONPATH", None)
    out = subprocess.run([sys.executable, "-c", CHILD, call, planner, json.dumps(settings)], env=env,
                         capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--baseline", required=True, help="folder with the other build's objsearch package")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--out", default=str(ROOT / "bench" / "out" / "planner_speed.md"))
    args = ap.parse_args()
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    lines = [f"machine: {cpu}, {os.cpu_count()} cores; baseline {args.baseline}; {args.repeat} runs each, alternating",
             "", "| problem | planner | baseline median s | this build median s | this / baseline | same cost and expansions |",
             "|---|---|---|---|---|---|"]
    ratios = []
    for label, call, planner, settings in TASKS:
        old, new = [], []
        for _ in range(args.repeat):
            old.append(run(args.baseline, call, planner, settings))
            new.append(run("", call, planner, settings))
        same = all(o["cost"] == n["cost"] and o["expanded"] == n["expanded"] for o, n in zip(old, new))
        mo = statistics.median(r["planning_s"] for r in old)
        mn = statistics.median(r["planning_s"] for r in new)
        ratios.append(mn / mo)
        lines.append(f"| {label} | {planner} | {mo:.4f} | {mn:.4f} | {mn / mo:.3f} | {'yes' if same else 'NO'} |")
        print(lines[-1], flush=True)
    lines += ["", f"geometric mean of the ratios: {statistics.geometric_mean(ratios):.3f}"]
    print(lines[-1])
    write_report(args.out, lines)


if __name__ == "__main__":
    main()
