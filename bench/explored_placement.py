"""Placement in explored space, chosen when picking, against the fixed
surface places the plan is made with (Dogar et al. Sec. 7; issue 14;
docs/execution.md, "Re-use of explored space").

For Dogar's tabletop and shelf, each with a counter in front (the surfaces
of tests/python/test_session_explored.py and tests/cpp/test_placement.cpp),
with the simple manipulator and, for the shelf, the default robot: one plan
(the problem with the surface places' times), then 1,000 simulated
searches with the places chosen in explored space. Printed per row: the
plan's expected time (surface places), its exact expected time with the
chosen places (objsearch.simulate's expected_time), the simulated mean with
its 95% interval, how many picks went to explored space, and the wall time
of each choice (one search run to its end through objsearch.Search).

Usage: python bench/explored_placement.py [--samples 1000] [--seed 1]
"""
import argparse
import pathlib
import statistics
import sys
import tempfile
import time

import objsearch

ROOT = pathlib.Path(__file__).resolve().parents[1]
COUNTERS = {
    "tabletop": "placement_surfaces:\n  - id: counter\n    pose: {xyz: [0.7, -0.3, 0.75]}\n    size: [2.6, 0.3]\n",
    "shelf": "placement_surfaces:\n  - id: counter\n    pose: {xyz: [0.0, -0.35, 0.5]}\n    size: [2.4, 0.3]\n",
}
ROWS = (("tabletop", "simple"), ("shelf", "simple"), ("shelf", "default"))


def picks_of_one_search(scene: pathlib.Path, robot: str):
    """(picks, picks in explored space, choice wall times): one search run
    to its end with the target nowhere."""
    search = objsearch.Search(scene, placement="explored", robot=robot)
    picks = inside = 0
    walls = []
    while True:
        t = time.perf_counter()
        a = search.next_step()
        wall = time.perf_counter() - t
        if a.kind == "done":
            return picks, inside, walls
        if a.kind == "pick":
            picks += 1
            inside += a.placement_surface == ""
            walls.append(wall)
        search.observe(target_found=False)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--samples", type=int, default=1000)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args(argv)
    print(f"# Placement in explored space, chosen when picking (objsearch {objsearch.__version__}, "
          f"{args.samples} simulated searches, seed {args.seed})\n")
    print("| scene, robot | planned (surface places) s | with places chosen, exact s | simulated mean [95% CI] s "
          "| picks in explored space | choice per pick, median / max ms |")
    print("|---|---:|---:|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for name, robot in ROWS:
            scene = pathlib.Path(tmp) / f"{name}-counter.yaml"
            scene.write_text((ROOT / "data" / "scenes" / f"{name}.yaml").read_text() + COUNTERS[name])
            r = objsearch.simulate(scene, samples=args.samples, seed=args.seed, robot=robot, placement="explored")
            if not r["expected_time"] <= r["planned_expected_time"] + 1e-9:
                print(f"{name}: the chosen places take longer than planned", file=sys.stderr)
                return 1
            picks, inside, walls = picks_of_one_search(scene, robot)
            lo, hi = r["ci95"]
            print(f"| {name}, {robot} | {r['planned_expected_time']:.2f} | {r['expected_time']:.2f} | "
                  f"{r['mean']:.2f} [{lo:.2f}, {hi:.2f}] | {inside} of {picks} | "
                  f"{statistics.median(walls) * 1e3:.0f} / {max(walls) * 1e3:.0f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
