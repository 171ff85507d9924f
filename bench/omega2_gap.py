"""How far below the optimum do the searches start (issue 13)?

For problems whose optimum is proven here (by flat-astar, which agrees
with `exact` on the harness's 1,200), the admissible bound each search
starts from, h(start) (the plan's `start_bound` counter), against the
optimal cost: the gap h(start) / optimum (1 = a perfect bound). Problems:
the generated Omega^2 domains (bench/omega2_domains.py's generator) at the
seeds whose optimum is proven within --limit, and small seeded problems
(multi_container, the agreement harness's kind). flat-astar's start bound
is the general flat heuristic; omega2-astar's the hierarchical one
(docs/omega2.md), with the first-arrival bound (the default) and without it
(`arrival_bound` 0: the bound of before, run in the same process), and
without the pattern bound (`pattern_bound` 0).
Where no optimum is proven (Merom1), h(start) over the best plan
omega2-arastar finds within the limit is reported instead: the best plan
costs at least the optimum, so that ratio is at most the gap.

    python bench/omega2_gap.py [--seeds 10] [--limit 30] [--out bench/out/omega2_gap.md]
"""
from __future__ import annotations

import argparse
import pathlib
import statistics

import objsearch

from report_tools import write_report

ROOT = pathlib.Path(__file__).resolve().parents[1]


def optimum(problem, limit: float):
    """The optimal cost, when flat-astar proves it within the limit (it agrees
    with `exact` on the 1,200 harness problems); else None."""
    plan = objsearch.plan(problem, "flat-astar", time_limit=limit)
    return plan.cost if plan.status == "optimal" and plan.cost > 0 else None


BOUNDS = [  # (row name, planner, settings)
    ("omega2-astar", "omega2-astar", {}),
    ("omega2-astar without P's first outside arrival (pattern_outside 0)", "omega2-astar", {"pattern_outside": False}),
    ("omega2-astar without the pattern bound (pattern_bound 0)", "omega2-astar", {"pattern_bound": 0}),
    ("omega2-astar before (arrival_bound 0)", "omega2-astar", {"arrival_bound": False}),
    ("flat-astar", "flat-astar", {}),
]


START_LIMIT = 5.0  # seconds: enough to build every tour table here (a stopped table would only lower the bound)


def start_bound(problem, planner: str, settings) -> float:
    """h(start) of the planner's search (recorded before it searches)."""
    plan = objsearch.plan(problem, planner, time_limit=START_LIMIT, **settings)
    return plan.stats.counters["start_bound"]


def best_found(problem, limit: float):
    """The cheapest plan omega2-arastar finds within the limit (at least the optimum)."""
    plan = objsearch.plan(problem, "omega2-arastar", time_limit=limit, memory_limit_mb=3000)
    return plan.cost if plan.steps else None


def row(name: str, ratios, total: int) -> str:
    if not ratios:
        return f"| {name} | 0 / {total} | | | |"
    return (f"| {name} | {len(ratios)} / {total} | {statistics.median(ratios):.3f} | {min(ratios):.3f} | "
            f"{max(ratios):.3f} |")


def rows(name: str, problems, limit: float, best_only: bool = False):
    known = [] if best_only else [(p, c) for p, c in ((p, optimum(p, limit)) for p in problems) if c is not None]
    reference = "optimum"
    if not known:  # none proven: the best plan found, a ratio at most the gap
        known = [(p, c) for p, c in ((p, best_found(p, limit)) for p in problems) if c is not None]
        reference = "best plan found"
        print(f"{name}: best plans found " + ", ".join(f"{c:.6g}" for _, c in known), flush=True)
    out = []
    for label, planner, settings in BOUNDS:
        ratios = [start_bound(p, planner, settings) / c for p, c in known]
        out.append(row(f"{name}, {label} (over the {reference})", ratios, len(problems)))
        print(out[-1], flush=True)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=10, help="seeds per generated domain and per random size")
    ap.add_argument("--limit", type=float, default=30.0, help="seconds per plan; unproven runs are left out")
    ap.add_argument("--out", default=str(ROOT / "bench/out/omega2_gap.md"), help="report file")
    ap.add_argument("--domains", default=",".join(objsearch.generators.omega2_domains()),
                    help="generated domains (comma-separated)")
    ap.add_argument("--no-small", action="store_true", help="leave out the small multi_container problems")
    ap.add_argument("--best-found", default="",
                    help="domains (comma-separated) whose reference is the best plan found, without trying "
                         "flat-astar's proof first (Merom1: it proves none)")
    args = ap.parse_args()
    lines = [f"# Start bound against the optimum (objsearch {objsearch.__version__})", "",
             f"h(start) / optimal cost, over the problems whose optimum flat-astar proves within "
             f"{args.limit:g} s ({args.seeds} seeds each); 1 would be a perfect bound.", "",
             "| problems, start bound of (over) | reference known | median | min | max |", "|---|---|---:|---:|---:|"]
    for domain in args.domains.split(","):
        problems = [objsearch.generators.omega2_domain(domain, seed) for seed in range(args.seeds)]
        lines += rows(domain, problems, args.limit, domain in args.best_found.split(","))
    for containers, objects, viewpoints in () if args.no_small else ((2, 6, 2), (3, 9, 3), (3, 12, 4)):
        problems = [objsearch.generators.multi_container(seed, num_containers=containers, num_objects=objects,
                                                         num_viewpoints=viewpoints) for seed in range(args.seeds)]
        lines += rows(f"multi_container {containers} x {objects} objects, {viewpoints} viewpoints", problems,
                      args.limit)
    write_report(args.out, lines)


if __name__ == "__main__":
    main()
