"""Benchmark of Dogar et al.'s planners (issue 2).

Prints, for the tabletop generator and for single-component generators,
median planning time and expansions per planner against n, greedy's
optimality over 2,000 tabletop scenes, and the issue's targets. Every
speed figure of ours is printed beside a baseline run in this same process:
`astar-dogar` is the faithful port (Sec. 4.2's heuristic, no pruning).

    .venv/bin/python bench/dogar_planners.py            # full run
    .venv/bin/python bench/dogar_planners.py --quick    # fewer seeds
"""
from __future__ import annotations

import argparse
import platform
import statistics
import sys
import time

import objsearch
from objsearch import generators as gen

BASELINE = dict(heuristic="dogar", prune_irrelevant=False)
PLANNERS = {
    "greedy": ("greedy", {}),
    "cc": ("connected-components", {}),
    "astar": ("astar", {}),
    "astar-dogar": ("astar", BASELINE),
    "exact": ("exact", {}),
}


def make(family: str, seed: int, n: int):
    if family == "tabletop":
        return gen.tabletop(seed, n)
    if family == "one-component":
        return gen.random_structured(seed, n, connected=True)
    if family == "one-component-dense":
        return gen.random_structured(seed, n, connected=True, p_block=0.05, joint_cells=2.0,
                                     min_time=4.0, max_time=6.0)
    raise ValueError(family)


def run(problem, key, time_limit):
    name, settings = PLANNERS[key]
    plan = objsearch.plan(problem, name, time_limit=time_limit, **settings)
    # The C++ clock: compile + plan + evaluate, without Python's call overhead.
    return plan, plan.stats.planning_time_s


def fmt_time(s: float) -> str:
    if s != s:
        return "-"
    return f"{s * 1e3:8.2f}ms" if s < 1 else f"{s:8.2f}s "


def scaling_table(family, ns, seeds, time_limit, out):
    print(f"\n## {family}: median planning time (median expansions) over {seeds} seeds; "
          f"time limit {time_limit:g} s per run; '>' = some runs hit it", file=out)
    keys = ["greedy", "cc", "astar", "astar-dogar", "exact"]
    print(f"| n | " + " | ".join(keys) + " | astar-dogar / astar (time) |", file=out)
    print("|---|" + "---|" * (len(keys) + 1), file=out)
    for n in ns:
        cells = []
        med = {}
        for key in keys:
            if key == "exact" and n > 12:
                cells.append("-")
                continue
            times, exps, capped = [], [], False
            for seed in range(seeds):
                p = make(family, seed, n)
                plan, wall = run(p, key, time_limit)
                capped |= plan.status in ("timeout", "out_of_memory") or (key == "astar-dogar" and plan.status == "bounded")
                times.append(wall)
                exps.append(plan.stats.expanded)
            med[key] = statistics.median(times)
            cells.append(f"{'>' if capped else ''}{fmt_time(med[key]).strip()} ({int(statistics.median(exps))})")
        ratio = med["astar-dogar"] / med["astar"] if med.get("astar") else float("nan")
        print(f"| {n} | " + " | ".join(cells) + f" | {ratio:.1f}x |", file=out, flush=True)


def greedy_table(per_n, out):
    print(f"\n## greedy against the optimum (astar) on {per_n * 5} tabletop scenes, n = 4..12", file=out)
    print("| n | scenes | greedy optimal | worst ratio | mean ratio | cc optimal |", file=out)
    print("|---|---|---|---|---|---|", file=out)
    total = opt_total = cc_total = 0
    worst_all = 1.0
    for n in (4, 6, 8, 10, 12):
        ratios, cc_opt = [], 0
        for seed in range(per_n):
            p = gen.tabletop(10_000 + seed, n)
            best = objsearch.plan(p, "astar").cost
            g = objsearch.plan(p, "greedy").cost
            c = objsearch.plan(p, "connected-components").cost
            ratios.append(g / best)
            cc_opt += abs(c - best) <= 1e-9 * best
        opt = sum(r <= 1 + 1e-9 for r in ratios)
        total += len(ratios)
        opt_total += opt
        cc_total += cc_opt
        worst_all = max(worst_all, max(ratios))
        print(f"| {n} | {len(ratios)} | {opt / len(ratios):.0%} | {max(ratios):.3f} | {statistics.mean(ratios):.3f} | "
              f"{cc_opt}/{len(ratios)} |", file=out, flush=True)
    print(f"| all | {total} | {opt_total / total:.0%} | {worst_all:.3f} | | {cc_total}/{total} |", file=out)
    print("(paper, 2,000 scenes: greedy optimal in 50%, worst ratio 2.04; connected-components optimal in all)", file=out)


def targets(seeds, out):
    print("\n## targets", file=out)
    # (a) astar, 20 objects, one component.
    for family in ("one-component", "one-component-dense"):
        ours, base, mem, base_exp, our_exp = [], [], [], [], []
        for seed in range(seeds):
            p = make(family, seed, 20)
            plan, wall = run(p, "astar", 60)
            assert plan.status == "optimal", plan.status
            ours.append(wall)
            mem.append(plan.stats.memory_bytes)
            our_exp.append(plan.stats.expanded)
            bplan, bwall = run(p, "astar-dogar", 60)
            base.append(bwall)
            base_exp.append(bplan.stats.expanded)
            assert abs(bplan.cost - plan.cost) <= 1e-9 * plan.cost
        print(f"- astar, 20 objects, {family}, {seeds} seeds: median {fmt_time(statistics.median(ours)).strip()}, "
              f"max {fmt_time(max(ours)).strip()}, peak search memory {max(mem) / 2**20:.1f} MiB "
              f"(target < 2 s and 2 GB); faithful port median {fmt_time(statistics.median(base)).strip()}, "
              f"max {fmt_time(max(base)).strip()}: {statistics.median(base) / statistics.median(ours):.1f}x slower, "
              f"{statistics.median(base_exp) / statistics.median(our_exp):.1f}x the expansions", file=out, flush=True)
    # (b) six independent shelves of ten objects, one key-place.
    cc_t, base_t, comps = [], [], []
    for seed in range(seeds):
        shelves = [gen.tabletop(100 * seed + s, 10) for s in range(6)]
        p = gen.side_by_side(shelves, f"six-shelves-{seed}")
        plan, wall = run(p, "cc", 60)
        cc_t.append(wall)
        comps.append(plan.stats.counters["largest_component"])
        bplan = objsearch.plan(p, "connected-components", time_limit=60, **BASELINE)
        base_t.append(bplan.stats.planning_time_s)
        assert abs(bplan.cost - plan.cost) <= 1e-9 * plan.cost
    print(f"- connected-components, six shelves x 10 objects (60), {seeds} seeds: median "
          f"{fmt_time(statistics.median(cc_t)).strip()}, max {fmt_time(max(cc_t)).strip()} (target < 100 ms); "
          f"largest component median {statistics.median(comps):.0f}; with the faithful A* per component: median "
          f"{fmt_time(statistics.median(base_t)).strip()} ({statistics.median(base_t) / statistics.median(cc_t):.1f}x)",
          file=out, flush=True)
    # (c) dense single tables: how large within 10 s.
    print("- dense single table (1.4 x 0.8 m), connected-components:", file=out)
    for n in (20, 28, 36, 44, 48, 52):
        ts, largest, fails = [], [], 0
        for seed in range(seeds):
            try:
                p = gen.tabletop(seed, n)
            except objsearch.Error:
                fails += 1
                continue
            plan, wall = run(p, "cc", 10)
            ts.append(wall if plan.status == "feasible" else float("inf"))
            largest.append(plan.stats.counters.get("largest_component", 0))
        if ts:
            print(f"  - n = {n}: {len(ts)} scenes (no room for {fails} more), median {fmt_time(statistics.median(ts)).strip()}, "
                  f"max {fmt_time(max(ts)).strip()}, largest component median {statistics.median(largest):.0f}",
                  file=out, flush=True)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="fewer seeds (a smoke run)")
    args = ap.parse_args(argv)
    seeds = 3 if args.quick else 10
    out = sys.stdout
    print(f"# Dogar planners benchmark (objsearch {objsearch.__version__}, {platform.processor() or platform.machine()}, "
          f"Python {platform.python_version()})", file=out)
    t0 = time.perf_counter()
    ns = list(range(4, 21, 2))
    scaling_table("tabletop", ns, seeds, 10.0, out)
    scaling_table("one-component", ns, seeds, 10.0, out)
    scaling_table("one-component-dense", ns + [24, 28, 32], seeds, 10.0, out)
    greedy_table(40 if args.quick else 400, out)
    targets(seeds if args.quick else 20, out)
    print(f"\n(total benchmark time {time.perf_counter() - t0:.0f} s)", file=out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
