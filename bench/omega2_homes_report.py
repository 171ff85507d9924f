"""Omega^2 (Cho et al.) Sec. V from 3D homes: Table II and Figure 4 from the rows of

    objsearch bench omega2-homes -o bench/out/omega2_homes_3d.csv

Prints (and writes to bench/out/omega2_homes_3d.md):

- per home, the problem each seed built (containers, viewpoints, objects
  kept) next to the paper's;
- the optimum: the cost of a planner that proved optimality (status
  optimal: flat-astar, omega2-astar-proof, or omega2-astar when no chain
  container had a choice); two proofs that disagree are reported; a seed
  without one is left out of the ratios (counted in the table);
- Table II: per planner and home, cost / optimum (mean over seeds, 95% CI
  = 1.96 standard errors) and T(best), the time at which the planner found
  the plan it ended with (anytime planners: the first improvement reaching
  that cost; the others: their planning time);
- whether Omega^2-A* matched the optimum on every seed, and its median
  planning time (the issue's target: optimal on every home in < 2 s median);
- Figure 4 (docs/img/omega2_fig4_3d.png): best cost so far / optimum
  against time (log) for the anytime planners, mean over the seeds that
  have a solution by then with a 95% CI, and the share of seeds with one.

    python bench/omega2_homes_report.py [--csv bench/out/omega2_homes_3d.csv]
"""
import argparse
import collections
import math
import pathlib

from objsearch import bench
from report_tools import mean_ci, median, write_report

ROOT = pathlib.Path(__file__).resolve().parent.parent
#: Cho et al. Sec. V-A: containers, viewpoints, objects; Table II
PAPER = {
    "pomaria2": dict(containers=3, viewpoints=7, objects=24,
                     table={"omega2-astar": (1.00, 0.00), "dogar-greedy": (1.67, 0.00), "dogar-tsp": (2.89, 0.01)}),
    "merom0": dict(containers=4, viewpoints=11, objects=32,
                   table={"omega2-astar": (1.00, 0.83), "dogar-greedy": (1.18, 0.00), "dogar-tsp": (1.35, 0.01)}),
    "benevolence2": dict(containers=3, viewpoints=19, objects=21,
                         table={"omega2-astar": (1.00, 100.30), "dogar-greedy": (1.20, 0.00), "dogar-tsp": (1.49, 0.02)}),
    "merom1": dict(containers=10, viewpoints=18, objects=75,
                   table={"omega2-astar": (1.00, 214.77), "dogar-greedy": (1.75, 0.01), "dogar-tsp": (2.93, 0.03)}),
}
ANYTIME = ("omega2-arastar", "flat-omega2", "lin")
TOL = 1e-9  # relative: a cost equal to the optimum up to float summation


def trace(row):
    """[(time_s, cost)] of an anytime row's improvements."""
    out = []
    for item in filter(None, row.get("trace", "").split(";")):
        t, c, _ = item.split(":")
        out.append((float(t), float(c)))
    return out


def time_to_best(row):
    cost = float(row["cost"])
    for t, c in trace(row):
        if c <= cost * (1 + TOL):
            return t
    return float(row["planning_s"])


def solved(row):
    return row["status"] in ("optimal", "feasible", "bounded") and math.isfinite(float(row["cost"] or "inf"))


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--csv", default=str(ROOT / "bench" / "out" / "omega2_homes_3d.csv"))
    ap.add_argument("--out", default=str(ROOT / "bench" / "out" / "omega2_homes_3d.md"))
    ap.add_argument("--img", default=str(ROOT / "docs" / "img"))
    args = ap.parse_args()
    rows = [r for r in bench.read_rows(args.csv) if r["status"] != "worker_died"]
    by = {(int(r["n"]), int(r["seed"]), r["planner"]): r for r in rows}
    homes = sorted({int(r["n"]) for r in rows})
    seeds = sorted({int(r["seed"]) for r in rows})
    planners = [p for p in bench.HOMES_PLANNERS if any(r["planner"] == p for r in rows)]
    optimum, disagreements = {}, []
    for n in homes:
        for s in seeds:
            proofs = [float(by[(n, s, p)]["cost"]) for p in ("flat-astar", "omega2-astar-proof", "omega2-astar")
                      if (n, s, p) in by and by[(n, s, p)]["status"] == "optimal"]
            if proofs:
                optimum[(n, s)] = min(proofs)
                if max(proofs) > min(proofs) * (1 + TOL):
                    disagreements.append(f"{bench.HOMES[n]} seed {s}: {proofs}")
    lines = [f"{len(rows)} rows: {len(homes)} homes x {len(seeds)} seeds x {len(planners)} planners", ""]
    if disagreements:
        lines += ["PROOFS DISAGREE: " + "; ".join(disagreements), ""]

    lines += ["Problems built (median over seeds; paper's in brackets):", "",
              "| home | containers | viewpoints | objects kept (of the scene's) | build s | seeds with a proven optimum |",
              "|---|---|---|---|---|---|"]
    for n in homes:
        home = bench.HOMES[n]
        rs = [by[(n, s, "flat-astar")] for s in seeds if (n, s, "flat-astar") in by]
        if not rs:
            continue
        p = PAPER[home]
        vps = sorted(int(r["viewpoints"]) for r in rs)
        lines.append(f"| {home} | {rs[0]['containers']} [{p['containers']}] | {median(vps):g} ({vps[0]}-{vps[-1]}) "
                     f"[{p['viewpoints']}] | {median(int(r['objects']) for r in rs):g} [{p['objects']}] | "
                     f"{median(float(r['build_s']) for r in rs):.1f} | {sum((n, s) in optimum for s in seeds)}/{len(rs)} |")

    lines += ["", "Table II (cost / optimum and T(best) s: mean with 95% CI over the seeds with a proven optimum; "
              "paper's in brackets):", "",
              "| planner | " + " | ".join(f"{bench.HOMES[n]} V/V* | T s" for n in homes) + " |",
              "|---|" + "---|---|" * len(homes)]
    for pl in planners:
        cells = []
        for n in homes:
            ratios, times = [], []
            for s in seeds:
                r = by.get((n, s, pl))
                if r is None or (n, s) not in optimum or not solved(r):
                    continue
                ratios.append(float(r["cost"]) / optimum[(n, s)])
                times.append(time_to_best(r))
            m, ci = mean_ci(ratios)
            tm, tci = mean_ci(times)
            paper = PAPER[bench.HOMES[n]]["table"].get(pl)
            pr = f" [{paper[0]:.2f}]" if paper else ""
            pt = f" [{paper[1]:.2f}]" if paper else ""
            unsolved = sum(1 for s in seeds if (n, s) in optimum and (n, s, pl) in by and not solved(by[(n, s, pl)]))
            note = f" ({unsolved} unsolved)" if unsolved else ""
            cells.append(f"{m:.3f} ± {ci:.3f}{pr}{note} | {tm:.3f} ± {tci:.3f}{pt}")
        lines.append(f"| {pl} | " + " | ".join(cells) + " |")

    lines += ["", "Omega^2-A* against the proven optimum (the issue's target: optimal on every home, median < 2 s):", "",
              "| planner | home | equal to the optimum | median planning s | max s | flat-astar median s | statuses |",
              "|---|---|---|---|---|---|---|"]
    for pl in ("omega2-astar", "omega2-astar-proof"):
        for n in homes:
            rs = [(s, by.get((n, s, pl))) for s in seeds]
            rs = [(s, r) for s, r in rs if r is not None]
            if not rs:
                continue
            hits = sum(1 for s, r in rs if (n, s) in optimum and solved(r)
                       and float(r["cost"]) <= optimum[(n, s)] * (1 + TOL))
            ref = sum(1 for s, _ in rs if (n, s) in optimum)
            ts = [float(r["planning_s"]) for _, r in rs]
            fa = [float(by[(n, s, "flat-astar")]["planning_s"]) for s, _ in rs if (n, s, "flat-astar") in by]
            statuses = collections.Counter(r["status"] for _, r in rs)
            lines.append(f"| {pl} | {bench.HOMES[n]} | {hits}/{ref} | {median(ts):.3f} | {max(ts):.3f} | "
                         f"{median(fa):.3f} | {dict(statuses)} |")

    write_report(args.out, lines)
    figure4(by, homes, seeds, optimum, pathlib.Path(args.img) / "omega2_fig4_3d.png")


def figure4(by, homes, seeds, optimum, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(homes), figsize=(4.2 * len(homes), 3.6), squeeze=False)
    grid = [10 ** (k / 20) for k in range(-60, 36)]  # 1 ms .. 56 s
    colours = {"omega2-arastar": "tab:blue", "flat-omega2": "tab:orange", "lin": "tab:green"}
    for ax, n in zip(axes[0], homes):
        for pl in ANYTIME:
            xs, ms, lo, hi = [], [], [], []
            for t in grid:
                vals = []
                for s in seeds:
                    r = by.get((n, s, pl))
                    if r is None or (n, s) not in optimum:
                        continue
                    best = min((c for tt, c in trace(r) if tt <= t), default=None)
                    if best is not None:
                        vals.append(best / optimum[(n, s)])
                have = sum(1 for s in seeds if (n, s) in optimum)
                if have and len(vals) == have:  # every seed has a solution by t
                    m, ci = mean_ci(vals)
                    xs.append(t), ms.append(m), lo.append(m - ci), hi.append(m + ci)
            if xs:
                ax.step(xs, ms, where="post", color=colours[pl], label=pl)
                ax.fill_between(xs, lo, hi, step="post", color=colours[pl], alpha=0.2)
        ax.axhline(1.0, ls=":", color="k", lw=1)
        ax.set_xscale("log")
        ax.set_title(bench.HOMES[n])
        ax.set_xlabel("planning time (s, log)")
        ax.set_ylabel("best cost / optimum")
        ax.legend(fontsize=7)
    fig.suptitle("Figure 4 from 3D homes: anytime planners, mean and 95% CI over seeds (curves start once every seed has a plan)",
                 fontsize=9)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
