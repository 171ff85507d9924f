"""The builder's time per stage, scene + robot -> problem: cells, key-places
(with IK reachability when a robot is given), occluder sets, pick motions
(OMPL + the swept-volume check inside), base motions (OMPL, all pairs), and
assembly. Each scene is built with all cores and, as the baseline in the
same process, with one thread; the problems must be identical.

    python bench/builder_stages.py [--scenes tabletop:simple tabletop:default home-merom1:default]

Target (issue 5): the whole Merom1-sized home in under 60 s on this machine.
Writes bench/out/builder_stages.md.
"""
import argparse
import os
import pathlib
import time

import objsearch
from report_tools import write_report

ROOT = pathlib.Path(__file__).resolve().parent.parent
DEFAULT = ["tabletop:simple", "tabletop:default", "shelf:simple", "home-pomaria2:default", "home-merom0:default", "home-merom1:default"]
STAGES = ["cells", "keyplaces", "views", "picks", "swept", "base", "assemble"]


def build(scene, robot, threads):
    t0 = time.perf_counter()
    problem, report = objsearch.build_problem(scene, threads=threads, robot=robot)
    return time.perf_counter() - t0, problem, report


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--scenes", nargs="*", default=DEFAULT, help="NAME:ROBOT (robot: simple, default, scene)")
    ap.add_argument("--no-baseline", action="store_true", help="skip the one-thread build")
    ap.add_argument("--out", default=str(ROOT / "bench" / "out" / "builder_stages.md"))
    args = ap.parse_args()
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    head = "| scene | robot | cells | key-places | objects (grasps) | " + " | ".join(f"{s} s" for s in STAGES) + \
           " | total s | 1 thread s | x 1 thread | same |"
    lines = [f"machine: {cpu}, {os.cpu_count()} cores; objsearch {objsearch.__version__}", "", head,
             "|" + "---|" * (head.count("|") - 1)]
    for item in args.scenes:
        name, _, robot = item.partition(":")
        scene = objsearch.load_scene(str(ROOT / "data" / "scenes" / f"{name}.yaml"))
        total, problem, r = build(scene, robot or "scene", 0)
        if args.no_baseline:
            base_total, same = float("nan"), "-"
        else:
            base_total, base_problem, _ = build(scene, robot or "scene", 1)
            same = "yes" if base_problem.to_json() == problem.to_json() else "NO"
        s = r.seconds
        lines.append(f"| {name} | {robot} | {r.cells} | {len(problem.keyplaces)} | {len(problem.object_ids)} ({r.grasps}) | "
                     + " | ".join(f"{s[k]:.2f}" for k in STAGES)
                     + f" | {total:.2f} | {base_total:.2f} | {base_total / total:.2f} | {same} |")
        print(lines[-1], flush=True)
    write_report(args.out, lines)


if __name__ == "__main__":
    main()
