"""Perception stage per scene: cells, key-places, occluder sets, seconds per
stage, with the coherent caster and (as the baseline, in the same process)
the plain one-ray-at-a-time caster. Prints a markdown table and writes it to
bench/out/perception_homes.md.

    python bench/perception_homes.py [--scenes home-merom1 tabletop ...] [--repeat 3]
"""
import argparse
import os
import pathlib
import time

import objsearch
from report_tools import write_report

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEFAULT = ["tabletop", "shelf", "cabinet", "fridge", "home-pomaria2", "home-merom0", "home-benevolence2", "home-merom1"]


def run(scene, method, repeat):
    best = None
    for _ in range(repeat):
        t0 = time.perf_counter()
        problem, report = objsearch.build_problem(scene, method=method, robot="simple")  # perception only: no arm planning
        total = time.perf_counter() - t0
        if best is None or total < best[0]:
            best = (total, problem, report)
    return best


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--scenes", nargs="*", default=DEFAULT)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--out", default=str(ROOT / "bench" / "out" / "perception_homes.md"))
    args = ap.parse_args()
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    lines = [f"machine: {cpu}, {os.cpu_count()} cores; objsearch {objsearch.__version__}", "",
             "| scene | cells | unseen | key-places (containers + viewpoints) | segments | cells s | key-places s | views s (trace) | total s | plain total s | x plain |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name in args.scenes:
        scene = objsearch.load_scene(str(ROOT / "data" / "scenes" / f"{name}.yaml"))
        total, problem, r = run(scene, "coherent", args.repeat)
        ptotal, pproblem, pr = run(scene, "plain", 1)
        same = problem.to_json() == pproblem.to_json()
        s = r.seconds
        lines.append(f"| {name} | {r.cells} | {r.cells_unseen} | {len(problem.keyplaces)} ({r.container_keyplaces} + {r.viewpoints}) "
                     f"| {r.segments:,} | {s['cells']:.2f} | {s['keyplaces']:.2f} | {s['views']:.2f} ({s['trace']:.2f}) "
                     f"| {total:.2f} | {ptotal:.2f} | {ptotal / total:.2f}{'' if same else ' (PROBLEMS DIFFER)'} |")
        print(lines[-1], flush=True)
    write_report(args.out, lines)


if __name__ == "__main__":
    main()
