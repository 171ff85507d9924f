"""How big and how fast are problem files in each form (issue 15)?

A built home's problem written and loaded, in one process: the plain cell
list (the baseline), the compact form (cell_views + cell_runs), and each
gzip-compressed. Write is `objsearch.save_problem` (serialise + atomic
write + fsync); load is `objsearch.load_problem` (read, inflate, parse,
validate). Each timing is the best of --repeat runs; every loaded problem
is checked to be the one written.

    python bench/problem_files.py [--scene data/scenes/home-merom0.yaml]
                                  [--problem FILE] [--repeat 3] [--out bench/out/problem_files.md]
"""
from __future__ import annotations

import argparse
import pathlib
import tempfile
import time

import objsearch
from objsearch._build import build_cached

from report_tools import write_report

ROOT = pathlib.Path(__file__).resolve().parents[1]
FORMS = [("list", ".json"), ("list", ".json.gz"), ("runs", ".json"), ("runs", ".json.gz")]


def best_of(repeat: int, fn) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", default=str(ROOT / "data/scenes/home-merom0.yaml"),
                    help="scene to build (through the build cache) when --problem is not given")
    ap.add_argument("--problem", help="a problem file to use instead of building --scene")
    ap.add_argument("--repeat", type=int, default=3, help="runs per timing; the best is reported")
    ap.add_argument("--out", default=str(ROOT / "bench/out/problem_files.md"), help="report file")
    args = ap.parse_args()
    if args.problem:
        problem, source = objsearch.load_problem(args.problem), args.problem
    else:
        problem, _, _ = build_cached(args.scene)
        source = args.scene
    reference = problem.to_json(cells="list")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for cells, suffix in FORMS:
            path = pathlib.Path(tmp) / f"p-{cells}{suffix}"
            write_s = best_of(args.repeat, lambda: objsearch.save_problem(problem, path, cells=cells))
            loaded = []
            load_s = best_of(args.repeat, lambda: loaded.append(objsearch.load_problem(path)))
            assert loaded[-1].to_json(cells="list") == reference, f"{path.name} did not read back the same problem"
            rows.append((cells, suffix, path.stat().st_size, write_s, load_s))
    base = rows[0]
    lines = [f"# Problem files: {pathlib.Path(source).name}", "",
             f"{problem.num_cells:,} cells in {problem.num_groups:,} groups; best of {args.repeat}; "
             "ratios against the plain list (.json) in the same run.", "",
             "| cells | file | size | write | load | size ratio | write ratio | load ratio |",
             "|---|---|---:|---:|---:|---:|---:|---:|"]
    for cells, suffix, size, w, l in rows:
        lines.append(f"| {cells} | {suffix} | {size / 1e6:.2f} MB | {w:.3f} s | {l:.3f} s | "
                     f"{size / base[2]:.4f} | {w / base[3]:.3f} | {l / base[4]:.3f} |")
    write_report(args.out, lines)


if __name__ == "__main__":
    main()
