"""Dogar et al. Sec. 6 from 3D scenes: tables and plots from the rows of

    objsearch bench dogar-sec6 -o bench/out/dogar_sec6_3d.csv

Prints (and writes to bench/out/dogar_sec6_3d.md) the counts the paper
reports: scenes where greedy is optimal, greedy's worst cost ratio, scenes
where connected-components is optimal, each against A* (optimal on every
scene it finishes); and, per n, the mean expected time per planner with a
95% confidence interval and the median planning time. Plots like Figure 6
go to docs/img/dogar_sec6_3d.png.

Figure 7a ("95th percentile of expected time to find the target": the 5% of
scenes where greedy performed worst) goes to docs/img/dogar_fig7a_3d.png
and a table. Per n, a scene's ratio is greedy's expected time over A*'s
(A* is optimal); the worst 5% are the ceil(0.05 N) scenes of highest ratio
(ties: lower seed first); on those, each planner's mean expected time with
its 95% CI (1.96 standard errors). Also per n: the ratio's 95th percentile
(nearest rank: the ceil(0.95 N)-th smallest), its maximum and that scene's
seed, and each planner's 95th percentile of expected time over all N scenes
(the caption's other reading).

    python bench/dogar_sec6_report.py [--csv bench/out/dogar_sec6_3d.csv]
"""
import argparse
import collections
import math
import os
import pathlib

from objsearch import bench
from report_tools import mean_ci, write_report

ROOT = pathlib.Path(__file__).resolve().parent.parent


def _nearest_rank(xs, q):
    xs = sorted(xs)
    return xs[max(0, math.ceil(q * len(xs)) - 1)]


def _fig7a(scenes, planners, ns, lines):
    """Figure 7a's data per n (appends its table to lines): the scenes where
    greedy did worst against A*, and the planners' expected times on them."""
    lines += ["", "Figure 7a: the 5% of scenes where greedy did worst (ratio = greedy E[T] / A* E[T])", "",
              "| n | scenes | worst 5% | ratio p95 | ratio max (seed) | " +
              " | ".join(f"{p} E[T] s on worst 5% (95% CI)" for p in planners) + " | " +
              " | ".join(f"{p} E[T] p95 s" for p in planners) + " |"]
    lines.append("|" + "---|" * (lines[-1].count("|") - 1))
    out = {}
    everywhere = []
    for n in ns:
        vs = {seed: v for (m, seed), v in scenes.items() if m == n and v.get("astar", {}).get("status") == "optimal"}
        ratio = {seed: float(v["greedy"]["expected_time"]) / float(v["astar"]["expected_time"]) for seed, v in vs.items()}
        ranked = sorted(ratio, key=lambda seed: (-ratio[seed], seed))
        worst = ranked[:math.ceil(0.05 * len(ranked))]
        et = {p: mean_ci([float(vs[seed][p]["expected_time"]) for seed in worst]) for p in planners}
        p95 = {p: _nearest_rank([float(v[p]["expected_time"]) for v in vs.values()], 0.95) for p in planners}
        out[n] = dict(et=et, p95=p95, ratio_p95=_nearest_rank(ratio.values(), 0.95), ratio_max=ratio[ranked[0]])
        everywhere += [(ratio[seed], n, seed) for seed in ranked[:2]]
        lines.append(f"| {n} | {len(vs)} | {len(worst)} | {out[n]['ratio_p95']:.3f} | {ratio[ranked[0]]:.3f} "
                     f"(s{ranked[0]}) | " + " | ".join(f"{et[p][0]:.2f} ({et[p][1]:.2f})" for p in planners) +
                     " | " + " | ".join(f"{p95[p]:.2f}" for p in planners) + " |")
    top = sorted(everywhere, reverse=True)[:2]
    lines += ["", "The two worst ratios: " + "; ".join(
        f"n = {n}, seed {seed}: {r:.3f} (greedy {float(scenes[(n, seed)]['greedy']['expected_time']):.2f} s, "
        f"A* {float(scenes[(n, seed)]['astar']['expected_time']):.2f} s)" for r, n, seed in top)]
    return out


def _plot_fig7a(worst5, planners, ns, path, plt):
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(15, 4.2))
    for p in planners:
        a.errorbar(ns, [worst5[n]["et"][p][0] for n in ns], yerr=[worst5[n]["et"][p][1] for n in ns], label=p,
                   capsize=3, marker="o")
        c.plot(ns, [worst5[n]["p95"][p] for n in ns], label=p, marker="o")
    a.set(xlabel="objects n", ylabel="expected time to find the target (s)",
          title="on the 5% of scenes where greedy did worst (95% CI)")
    b.plot(ns, [worst5[n]["ratio_p95"] for n in ns], marker="o", label="95th percentile")
    b.plot(ns, [worst5[n]["ratio_max"] for n in ns], marker="s", label="maximum")
    b.set(xlabel="objects n", ylabel="greedy E[T] / optimal E[T]", title="greedy's ratio to the optimum")
    c.set(xlabel="objects n", ylabel="expected time (s)", title="95th percentile over all scenes")
    a.legend(fontsize=8)
    b.legend(fontsize=8)
    fig.suptitle("Dogar et al. Fig. 7a from 3D tabletop scenes (objsearch bench dogar-sec6)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--csv", default=str(ROOT / "bench" / "out" / "dogar_sec6_3d.csv"))
    ap.add_argument("--out", default=str(ROOT / "bench" / "out" / "dogar_sec6_3d.md"))
    ap.add_argument("--img", default=str(ROOT / "docs" / "img"))
    args = ap.parse_args()
    rows = bench.read_rows(args.csv)
    scenes = collections.defaultdict(dict)
    for r in rows:
        scenes[(int(r["n"]), int(r["seed"]))][r["planner"]] = r
    planners = sorted({r["planner"] for r in rows})
    solved = {k: v for k, v in scenes.items() if v.get("astar", {}).get("status") == "optimal"}
    lines = [f"{len(scenes)} scenes, {len(rows)} rows; A* optimal on {len(solved)}", ""]
    rel = lambda a, b: abs(a - b) <= 1e-9 * max(1.0, abs(b))
    greedy_opt = sum(rel(float(v["greedy"]["cost"]), float(v["astar"]["cost"])) for v in solved.values())
    cc_opt = sum(rel(float(v["connected-components"]["cost"]), float(v["astar"]["cost"])) for v in solved.values())
    worst = max(float(v["greedy"]["cost"]) / float(v["astar"]["cost"]) for v in solved.values())
    lines += ["| count | here (3D) | paper |", "|---|---|---|",
              f"| scenes where greedy is optimal | {greedy_opt} of {len(solved)} ({100 * greedy_opt / len(solved):.1f}%) | 50% |",
              f"| greedy's worst cost ratio | {worst:.3f} | 2.04 |",
              f"| scenes where connected-components is optimal | {cc_opt} of {len(solved)} | all 2,000 |", ""]
    ns = sorted({n for n, _ in scenes})
    head = "| n | scenes | " + " | ".join(f"{p} E[T] s (95% CI)" for p in planners) + " | " + \
           " | ".join(f"{p} median plan ms" for p in planners) + " | median largest component |"
    lines += [head, "|" + "---|" * (head.count("|") - 1)]
    stats = {}
    for n in ns:
        vs = [v for (m, _), v in scenes.items() if m == n]
        cells = []
        for p in planners:
            xs = [float(v[p]["expected_time"]) for v in vs if p in v and v[p]["status"] != "worker_died"]
            mean = sum(xs) / len(xs)
            sd = math.sqrt(sum((x - mean) ** 2 for x in xs) / max(1, len(xs) - 1))
            ci = 1.96 * sd / math.sqrt(len(xs))
            ts = sorted(1e3 * float(v[p]["planning_s"]) for v in vs if p in v)
            stats[(n, p)] = (mean, ci, ts[len(ts) // 2])
            cells.append(f"{mean:.2f} ({ci:.2f})")
        med = " | ".join(f"{stats[(n, p)][2]:.3f}" for p in planners)
        comp = sorted(int(v["connected-components"]["largest_component"]) for v in vs)
        lines.append(f"| {n} | {len(vs)} | " + " | ".join(cells) + f" | {med} | {comp[len(comp) // 2]} |")
    worst5 = _fig7a(scenes, planners, ns, lines)
    write_report(args.out, lines)
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return
    os.makedirs(args.img, exist_ok=True)
    fig, (a, b, c) = plt.subplots(1, 3, figsize=(15, 4.2))
    for p in planners:
        a.errorbar(ns, [stats[(n, p)][0] for n in ns], yerr=[stats[(n, p)][1] for n in ns], label=p, capsize=3, marker="o")
        b.plot(ns, [stats[(n, p)][2] for n in ns], label=p, marker="o")
    a.set(xlabel="objects n", ylabel="expected time to find the target (s)", title="expected time, 95% CI")
    b.set(xlabel="objects n", ylabel="median planning time (ms)", yscale="log", title="planning time")
    sizes = [(n, int(v["connected-components"]["largest_component"])) for (n, _), v in scenes.items()]
    c.scatter([s for s, _ in sizes], [l for _, l in sizes], alpha=0.15, s=12)
    c.set(xlabel="objects n", ylabel="largest connected component", title="scene size vs largest component")
    a.legend(fontsize=8)
    fig.suptitle("Dogar et al. Sec. 6 from 3D tabletop scenes (objsearch bench dogar-sec6)")
    fig.tight_layout()
    fig.savefig(os.path.join(args.img, "dogar_sec6_3d.png"), dpi=110)
    _plot_fig7a(worst5, planners, ns, os.path.join(args.img, "dogar_fig7a_3d.png"), plt)


if __name__ == "__main__":
    main()
