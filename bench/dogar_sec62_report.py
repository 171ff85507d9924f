"""Dogar et al. Sec. 6.2, Table 1 (planning and execution times on the shelf,
cabinet and fridge) from the rows of

    objsearch bench dogar-sec62 -o bench/out/dogar_sec62.csv

Prints (and writes to bench/out/dogar_sec62.md) a Table-1-like table for
connected-components (the paper's planner) and one comparing all planners.

- planning: the planner's own time (median over the seeds' plans);
- build: scene -> problem (cells, occluder sets, key-places, pick motions;
  median), the analogue of the paper's OpenRAVE motion planning, which its
  "planning" includes; reported separately;
- execution: the simulated runs pooled over seeds (each seed hides the
  target in SEC62_DRAWS cells drawn from the prior, the same cells for every
  planner), mean with its 95% CI (1.96 standard errors of the pooled
  sample), next to the plan's expected time (exact); and one run's exact
  median, 95th percentile and maximum (the whole plan), since the paper's
  number is one run.

    python bench/dogar_sec62_report.py [--csv bench/out/dogar_sec62.csv]
"""
import argparse
import collections
import math
import pathlib

from objsearch import bench
from report_tools import median, write_report

ROOT = pathlib.Path(__file__).resolve().parent.parent
PAPER = {"shelf": (132.7, 16.1, 116.6), "cabinet": (94.6, 26.1, 68.5), "fridge": (242.0, 16.7, 225.3)}  # total, plan, exec


def pooled(rows):
    """Mean, 95% CI half-width and size of the union of the rows' samples,
    from each row's size, mean and standard deviation."""
    ns = [int(r["sim_draws"]) for r in rows]
    ms = [float(r["sim_mean"]) for r in rows]
    sds = [float(r["sim_sd"]) for r in rows]
    n = sum(ns)
    mean = sum(k * m for k, m in zip(ns, ms)) / n
    ss = sum((k - 1) * s * s + k * (m - mean) ** 2 for k, m, s in zip(ns, ms, sds))
    return mean, 1.96 * math.sqrt(ss / (n - 1)) / math.sqrt(n), n


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--csv", default=str(ROOT / "bench" / "out" / "dogar_sec62.csv"))
    ap.add_argument("--out", default=str(ROOT / "bench" / "out" / "dogar_sec62.md"))
    args = ap.parse_args()
    rows = [r for r in bench.read_rows(args.csv) if r["status"] != "worker_died" and r.get("sim_draws")]
    by = collections.defaultdict(list)
    for r in rows:
        by[(int(r["n"]), r["planner"])].append(r)
    scenes = sorted({n for n, _ in by})
    planners = [p for p in bench.EXPERIMENTS["dogar-sec62"].planners if any(q == p for _, q in by)]
    seeds = len({r["seed"] for r in rows})
    lines = [f"{len(rows)} rows: {len(scenes)} scenes x {len(planners)} planners x {seeds} seeds "
             f"(each seed: {rows[0]['sim_draws']} hidden targets drawn from the prior)", "",
             "connected-components (the paper's planner), seconds:", "",
             "| scene | objects | hidden cells (groups) | build (median) | planning ms (median) | execution: E[T] | "
             "simulated mean (95% CI) | one run: median / p95 / max | total = planning + execution | "
             "total with build | paper: total = planning + execution |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for n in scenes:
        name = bench.SEC62_SCENES[n]
        rs = by[(n, "connected-components")]
        if not rs:
            continue
        build, plan = median(float(r["build_s"]) for r in rs), median(float(r["planning_s"]) for r in rs)
        mean, ci, _ = pooled(rs)
        et = sum(float(r["expected_time"]) for r in rs) / len(rs)
        r0 = rs[0]
        paper = PAPER[name]
        lines.append(f"| {name} | {r0['objects']} | {r0['cells']} ({r0['groups']}) | {build:.2f} | {1e3 * plan:.3f} | "
                     f"{et:.2f} | {mean:.2f} ({ci:.2f}) | {float(r0['exec_median']):.1f} / {float(r0['exec_p95']):.1f}"
                     f" / {float(r0['exec_max']):.1f} | {plan + mean:.2f} | {build + plan + mean:.2f} | "
                     f"{paper[0]} = {paper[1]} + {paper[2]} |")
    lines += ["", "Every planner: expected time E[T] (mean over seeds: random's plan depends on the seed), simulated "
              "mean execution (95% CI), median planning ms:", "",
              "| scene | " + " | ".join(f"{p} E[T] | sim. mean (CI) | plan ms" for p in planners) + " |",
              "|---|" + "---|---|---|" * len(planners)]
    for n in scenes:
        cells = []
        for p in planners:
            rs = by[(n, p)]
            mean, ci, _ = pooled(rs)
            et = sum(float(r["expected_time"]) for r in rs) / len(rs)
            cells.append(f"{et:.2f} | {mean:.2f} ({ci:.2f}) | {1e3 * median(float(r['planning_s']) for r in rs):.3f}")
        lines.append(f"| {bench.SEC62_SCENES[n]} | " + " | ".join(cells) + " |")
    write_report(args.out, lines)


if __name__ == "__main__":
    main()
