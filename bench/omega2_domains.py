"""Benchmark of Omega^2 and its baselines on the four domains (issue 3).

For each of Cho et al.'s domains (Pomaria2, Merom0, Benevolence2, Merom1),
seeded problems of the same shape: cost ratio to the best plan found and
time to the best solution for every planner, like Table II, and anytime
curves (cost against time, log axis) as PNG plots like Figure 4. The
`omega2-astar-paper` row is the straightforward port (Sec. IV-B's h_nav,
one object per step), run in this same process as the baseline; the
speed-up of omega2-astar over it is printed per domain. The
`omega2-astar-before` row is omega2-astar without the first-arrival bound
(`arrival_bound` 0, the bound of before issue 13), in the same process:
per domain its expansions and times against omega2-astar's; the
`omega2-astar-no-pattern` row the same without the pattern bound
(`pattern_bound` 0); the `omega2-astar-every-term` row evaluates every
term of the bound and builds the joint tour (`term_probe` 0, `joint_tour`
on: the heuristic of before the term probe). Times are wall seconds of
`objsearch.plan` and, per seed, its CPU seconds (the machine is shared).
The `omega2-astar-no-outside` row leaves out P's coupling with the first
arrival at the containers outside it (`pattern_outside` 0); the
`omega2-astar-no-later` row the tables without P's heaviest containers and
the second pattern Q (`pattern_later` 0, `pattern_second` 0: the bound of
before them). The `omega2-astar-eager` row computes the whole bound at every
generated state (`lazy_heuristic` 0: the search of before lazy
evaluation; the same expansions). The `omega2-astar-one-thread` row is
omega2-astar on one thread (`threads` 1: its tables and A* without the
parallel rounds, docs/omega2.md "Two threads"), in the same process: the
wall time of the default over it per seed.

    .venv/bin/python bench/omega2_domains.py --seeds 10 --out bench/out
"""
from __future__ import annotations

import argparse
import math
import os
import platform
import resource
import statistics
import sys
import time

import objsearch

PLANNERS = [
    # (row name, planner, settings, time-limit key)
    ("omega2-astar", "omega2-astar", {}, "search"),
    ("omega2-astar-before", "omega2-astar", {"arrival_bound": False}, "search"),
    ("omega2-astar-no-pattern", "omega2-astar", {"pattern_bound": 0}, "search"),
    ("omega2-astar-every-term", "omega2-astar", {"term_probe": 0, "joint_tour": "on"}, "search"),
    ("omega2-astar-no-outside", "omega2-astar", {"pattern_outside": False}, "search"),
    ("omega2-astar-no-later", "omega2-astar", {"pattern_later": 0, "pattern_second": False}, "search"),
    ("omega2-astar-eager", "omega2-astar", {"lazy_heuristic": False}, "search"),
    ("omega2-astar-one-thread", "omega2-astar", {"threads": 1}, "search"),
    ("omega2-arastar", "omega2-arastar", {}, "search"),
    ("omega2-astar-paper", "omega2-astar", {"nav_bound": "paper", "whole_blocks": False, "exact_containers": "none"}, "search"),
    ("flat-omega2", "flat-omega2", {}, "flat"),
    ("lin", "lin", {}, "flat"),
    ("dogar-greedy", "dogar-greedy", {}, "search"),
    ("dogar-tsp", "dogar-tsp", {}, "search"),
]
MEMORY_MB = 3000  # per run: the search stops with out_of_memory past it
PAPER = {  # Table II: cost ratio, time to best (s)
    "omega2-astar": [(1.00, 0.00), (1.00, 0.83), (1.00, 100.30), (1.00, 214.77)],
    "dogar-greedy": [(1.67, 0.00), (1.18, 0.00), (1.20, 0.00), (1.75, 0.01)],
    "dogar-tsp": [(2.89, 0.01), (1.35, 0.01), (1.49, 0.02), (2.93, 0.03)],
}


def ci95(values):
    if len(values) < 2:
        return 0.0
    return 1.96 * statistics.stdev(values) / math.sqrt(len(values))


def run_one(problem, planner, settings, limit):
    t0, c0 = time.perf_counter(), time.process_time()
    plan = objsearch.plan(problem, planner, time_limit=limit, memory_limit_mb=MEMORY_MB, **settings)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    if plan.improvements:
        curve = [(i.time_s, i.cost) for i in plan.improvements]
        best_time = next(t for t, c in curve if c <= plan.cost * (1 + 1e-12))
    else:
        curve = [(plan.stats.planning_time_s, plan.cost)] if plan.steps else []
        best_time = plan.stats.planning_time_s
    return {"plan": plan, "wall": wall, "cpu": cpu, "curve": curve, "best_time": best_time,
            "finished": bool(plan.steps) and plan.stop_reason == "none" and plan.status != "timeout"
                        and (plan.space_bound if plan.space_bound is not None else (plan.bound or 1.0)) <= 1.0}


def plot(domain, results, best, out_dir):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    fig, ax = plt.subplots(figsize=(6, 4))
    colors = {"omega2-arastar": "tab:blue", "flat-omega2": "tab:orange", "lin": "tab:green"}
    for name, color in colors.items():
        for i, (seed, runs) in enumerate(sorted(results.items())):
            r = runs.get(name)
            if not r or not r["curve"]:
                continue
            xs = [max(t, 1e-4) for t, _ in r["curve"]]
            ys = [c / best[seed] for _, c in r["curve"]]
            ax.step(xs + [r["wall"]], ys + [ys[-1]], where="post", color=color, alpha=0.6,
                    label=name if i == 0 else None)
    ax.axhline(1.0, color="k", ls=":", lw=1)
    ax.set_xscale("log")
    ax.set_xlabel("planning time (s, log)")
    ax.set_ylabel("cost / best cost found")
    ax.set_title(f"{domain}: anytime planners ({len(results)} seeds)")
    ax.legend()
    path = os.path.join(out_dir, f"anytime_{domain}.png")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def first_solution(args) -> int:
    print(f"# omega2-arastar: time to the first solution (objsearch {objsearch.__version__}, {args.seeds} seeds)\n")
    print("| domain | median first solution | max | its cost / final cost within 1 s |")
    print("|---|---|---|---|")
    for domain in args.domains.split(","):
        firsts, ratios = [], []
        for seed in range(args.seeds):
            p = objsearch.generators.omega2_domain(domain, seed)
            plan = objsearch.plan(p, "omega2-arastar", time_limit=1.0, memory_limit_mb=MEMORY_MB)
            firsts.append(plan.improvements[0].time_s)
            ratios.append(plan.improvements[0].cost / plan.cost)
        print(f"| {domain} | {statistics.median(firsts) * 1e3:.2f} ms | {max(firsts) * 1e3:.2f} ms | "
              f"{statistics.median(ratios):.3f} |", flush=True)
    return 0


def one_second(args) -> int:
    """omega2-arastar with 1 s: the proven bound of the plan it holds, by
    default, without the pattern bound, with P's outside table, without the
    later tables and Q, and with every term of the bound evaluated (the
    joint tour built), in the same process."""
    print(f"# omega2-arastar with time_limit 1 s (objsearch {objsearch.__version__}, {args.seeds} seeds)\n")
    print("| domain | setting | median | min | max | within 1% | first plan, median |")
    print("|---|---|---:|---:|---:|---|---:|")
    for domain in args.domains.split(","):
        for label, settings in (("default", {}), ("pattern_bound 0", {"pattern_bound": 0}),
                                ("pattern_outside 1 (omega2-astar's default)", {"pattern_outside": True}),
                                ("pattern_later 0, pattern_second 0 (the preset before the first plan)", {"pattern_later": 0, "pattern_second": False}),
                                ("term_probe 0, joint_tour on", {"term_probe": 0, "joint_tour": "on"})):
            bounds, firsts = [], []
            for seed in range(args.seeds):
                p = objsearch.generators.omega2_domain(domain, seed)
                plan = objsearch.plan(p, "omega2-arastar", time_limit=1.0, memory_limit_mb=MEMORY_MB, **settings)
                bounds.append(plan.space_bound)
                firsts.append(plan.improvements[0].time_s)
            print(f"| {domain} | {label} | {statistics.median(bounds):.3f} | {min(bounds):.3f} | {max(bounds):.3f} | "
                  f"{sum(b <= 1.01 for b in bounds)}/{len(bounds)} | {statistics.median(firsts) * 1e3:.1f} ms |",
                  flush=True)
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--search-limit", type=float, default=60.0, help="seconds for the hierarchical searches")
    ap.add_argument("--flat-limit", type=float, default=20.0, help="seconds for flat-omega2 and lin")
    ap.add_argument("--domains", default=",".join(objsearch.generators.omega2_domains()))
    ap.add_argument("--out", default="bench/out")
    ap.add_argument("--first-solution", action="store_true",
                    help="only time omega2-arastar's first solution (1 s budget per run)")
    ap.add_argument("--planners", default="", help="comma-separated row names to run (default: all)")
    ap.add_argument("--one-second", action="store_true",
                    help="only omega2-arastar's proven bound at 1 s: default, without the pattern bound, every term")
    args = ap.parse_args(argv)
    global PLANNERS
    if args.planners:
        wanted = args.planners.split(",")
        PLANNERS = [row for row in PLANNERS if row[0] in wanted]
        for needed in ("omega2-astar", "omega2-astar-paper"):
            if needed not in wanted:
                sys.exit(f"--planners must include {needed} (the summary compares them)")
    if args.first_solution:
        return first_solution(args)
    if args.one_second:
        return one_second(args)
    os.makedirs(args.out, exist_ok=True)
    limits = {"search": args.search_limit, "flat": args.flat_limit}
    domains = args.domains.split(",")
    print(f"# Omega^2 domains benchmark (objsearch {objsearch.__version__}, {platform.machine()}, "
          f"{os.cpu_count()} cores); {args.seeds} seeds per domain; time limits: hierarchical "
          f"{args.search_limit:g} s, flat {args.flat_limit:g} s\n")
    table = {}
    for di, domain in enumerate(domains):
        results = {}
        for seed in range(args.seeds):
            p = objsearch.generators.omega2_domain(domain, seed)
            runs = {}
            for name, planner, settings, key in PLANNERS:
                runs[name] = run_one(p, planner, settings, limits[key])
                print(f"  {domain} seed {seed} {name}: cost {runs[name]['plan'].cost:.6g} "
                      f"({runs[name]['plan'].status}) best at {runs[name]['best_time']:.3f} s, "
                      f"wall {runs[name]['wall']:.2f} s, CPU {runs[name]['cpu']:.2f} s, "
                      f"{runs[name]['plan'].stats.expanded} expansions", file=sys.stderr, flush=True)
            results[seed] = runs
        best = {seed: min((r["plan"].cost for r in runs.values() if r["plan"].steps), default=None)
                for seed, runs in results.items()}  # None: no planner of --planners found a plan
        png = plot(domain, results, best, args.out)
        table[domain] = {}
        for name, *_ in PLANNERS:
            ratios = [results[s][name]["plan"].cost / best[s] for s in results if results[s][name]["plan"].steps and best[s]]
            times = [results[s][name]["best_time"] for s in results if results[s][name]["plan"].steps]
            done = sum(results[s][name]["finished"] for s in results)
            table[domain][name] = (ratios, times, done)
        a = [results[s]["omega2-astar"] for s in results]
        print(f"- {domain}: omega2-astar finished {sum(r['finished'] for r in a)}/{len(a)}, median "
              f"{statistics.median(r['plan'].stats.planning_time_s for r in a):.3f} s, median expansions "
              f"{statistics.median(r['plan'].stats.expanded for r in a):.0f}; the straightforward port "
              f"(omega2-astar-paper): median "
              f"{statistics.median(results[s]['omega2-astar-paper']['plan'].stats.planning_time_s for s in results):.3f} s, "
              f"median expansions {statistics.median(results[s]['omega2-astar-paper']['plan'].stats.expanded for s in results):.0f}"
              + (f"; plot {png}" if png else ""), flush=True)
        # The same search without one bound, run in the same process.
        for key, what, expansions, bound, note in (
                ("omega2-astar-before", "before the first-arrival bound (arrival_bound 0)", "before / after",
                 "after / before", " (both stop at the time limit when unfinished)"),
                ("omega2-astar-no-pattern", "without the pattern bound (pattern_bound 0)", "without / with",
                 "with / without", ""),
                ("omega2-astar-every-term", "evaluating every term, joint tour built (term_probe 0, joint_tour on)",
                 "every term / chosen", "chosen / every term", ""),
                ("omega2-astar-no-outside", "without P's first outside arrival (pattern_outside 0)",
                 "without / with", "with / without", ""),
                ("omega2-astar-no-later", "without the later tables and Q (pattern_later 0, pattern_second 0)",
                 "without / with", "with / without", ""),
                ("omega2-astar-eager", "the whole bound at every generated state (lazy_heuristic 0)",
                 "eager / lazy", "lazy / eager", ""),
                ("omega2-astar-one-thread", "on one thread (threads 1: tables and A*)", "one / two", "two / one",
                 "")):
            if key not in results[0]:
                continue
            b = [results[s][key] for s in results]
            ratio = [x["plan"].stats.expanded / max(1, y["plan"].stats.expanded) for x, y in zip(b, a)]
            print(f"  - {what}: finished "
                  f"{sum(r['finished'] for r in b)}/{len(b)}, median "
                  f"{statistics.median(r['plan'].stats.planning_time_s for r in b):.3f} s, median expansions "
                  f"{statistics.median(r['plan'].stats.expanded for r in b):.0f}; expansions {expansions} per "
                  f"seed: median {statistics.median(ratio):.2f} (min {min(ratio):.2f}, max {max(ratio):.2f})"
                  f"{note}; start bound {bound}: median "
                  f"{statistics.median(x['plan'].stats.counters['start_bound'] / y['plan'].stats.counters['start_bound'] for x, y in zip(a, b)):.3f}"
                  f"; CPU s per expansion {expansions} per seed: median "
                  f"{statistics.median((x['cpu'] / max(1, x['plan'].stats.expanded)) / (y['cpu'] / max(1, y['plan'].stats.expanded)) for x, y in zip(b, a)):.2f}"
                  f"; median CPU {statistics.median(r['cpu'] for r in b):.3f} s against {statistics.median(r['cpu'] for r in a):.3f} s"
                  f"; wall {what.split(' (')[0]} over omega2-astar's per seed: median "
                  f"{statistics.median(x['wall'] / y['wall'] for x, y in zip(b, a)):.2f} (min "
                  f"{min(x['wall'] / y['wall'] for x, y in zip(b, a)):.2f}, max {max(x['wall'] / y['wall'] for x, y in zip(b, a)):.2f})",
                  flush=True)
        for s in results:
            r = results[s]["omega2-astar"]
            print(f"  - {domain} seed {s}: omega2-astar {r['plan'].status}/{r['plan'].stop_reason}, "
                  f"{r['plan'].stats.expanded} expansions, {r['plan'].stats.planning_time_s:.2f} s "
                  f"(CPU {r['cpu']:.2f} s), "
                  f"search memory {r['plan'].stats.memory_bytes / 1e6:.0f} MB, start bound "
                  f"{r['plan'].stats.counters['start_bound']:.6g}, lower bound at the stop "
                  f"{r['plan'].stats.counters.get('search_lower_bound', float('nan')):.6g}", flush=True)
        proven = [r["plan"].stats.planning_time_s for r in a if r["finished"]]
        print(f"  - omega2-astar: proofs {len(proven)}/{len(a)}"
              + (f", slowest proof {max(proven):.3f} s" if proven else "")
              + f"; median planning {statistics.median(r['plan'].stats.planning_time_s for r in a):.3f} s, median CPU "
              f"{statistics.median(r['cpu'] for r in a):.3f} s, median expansions per CPU second "
              f"{statistics.median(r['plan'].stats.expanded / max(1e-9, r['cpu']) for r in a):.0f}"
              + f"; largest search memory {max(r['plan'].stats.memory_bytes for r in a) / 1e6:.0f} MB "
              f"(the search's nodes and tables, not the tour tables); process peak RSS so far "
              f"{resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e6:.2f} GB", flush=True)
    print("\n| planner | " + " | ".join(f"{d}: cost ratio | {d}: time to best (s) | {d}: finished" for d in domains) + " |")
    print("|---|" + "---|---|---|" * len(domains))
    for name, *_ in PLANNERS:
        cells = []
        for d in domains:
            ratios, times, done = table[d][name]
            if ratios:
                cells.append(f"{statistics.mean(ratios):.2f} ± {ci95(ratios):.2f} | {statistics.median(times):.3f} | "
                             f"{done}/{args.seeds}")
            else:
                cells.append(f"- | - | 0/{args.seeds}")
        print(f"| {name} | " + " | ".join(cells) + " |")
    print("\nPaper (Table II; cost ratio, time to best):")
    for name, row in PAPER.items():
        print(f"- {name}: " + ", ".join(f"{d} {r:.2f} / {t:.2f} s" for d, (r, t) in zip(objsearch.generators.omega2_domains(), row)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
