"""Dogar et al. Sec. 6 from 3D scenes: tables and plots from the rows of

    objsearch bench dogar-sec6 -o bench/out/dogar_sec6_3d.csv

Prints (and writes to bench/out/dogar_sec6_3d.md) the counts the paper
reports: scenes where greedy is optimal, greedy's worst cost ratio, scenes
where connected-components is optimal, each against A* (optimal on every
scene it finishes); and, per n, the mean expected time per planner with a
95% confidence interval and the median planning time. Plots like Figure 6
go to docs/img/dogar_sec6_3d_*.png.

    python bench/dogar_sec6_report.py [--csv bench/out/dogar_sec6_3d.csv]
"""
import argparse
import collections
import math
import os
import pathlib

from objsearch import bench

ROOT = pathlib.Path(__file__).resolve().parent.parent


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
    text = "\n".join(lines) + "\n"
    pathlib.Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    pathlib.Path(args.out).write_text(text)
    print(text)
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


if __name__ == "__main__":
    main()
