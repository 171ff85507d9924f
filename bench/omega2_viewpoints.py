"""How the number of viewpoints drives planning time on a 3D home.

The viewpoint set cover stops at the first viewpoint that adds less than
``open_space.viewpoint_min_gain`` of the open voxels (docs/perception.md,
"How many viewpoints"; default 1%). This script builds one home with
several values (a scene copy with the field set), then plans each problem
with Omega^2-A* (every container object by object: a proof), the paper's
hierarchy (``exact_containers=none``) and flat-astar, and prints viewpoints,
open space left unseen, planning time, expansions and status.

    python bench/omega2_viewpoints.py [--home pomaria2] [--seeds 1 2 3] [--time-limit 30] [--gains 0.01 0.001 ...]

Writes bench/out/omega2_viewpoints.md.
"""
import argparse
import os
import pathlib
import re
import signal
import sys
import tempfile

import objsearch
from report_tools import write_report

ROOT = pathlib.Path(__file__).resolve().parent.parent
GAINS = (0.02, 0.01, 0.005, 0.0025, 0.001, 0.0)
PLANNERS = (("omega2-astar", {}), ("omega2-astar", {"exact_containers": "none"}), ("flat-astar", {}))


def scene_with_gain(path: pathlib.Path, gain: float) -> str:
    """A copy of the scene with open_space.viewpoint_min_gain set (written
    next to the original so relative paths still resolve; the caller
    deletes it)."""
    text = path.read_text()
    if "viewpoint_min_gain" in text:
        text = re.sub(r"viewpoint_min_gain: [0-9.eE+-]+", f"viewpoint_min_gain: {gain!r}", text)
    else:
        text, n = re.subn(r"(\nopen_space:\n(?:  .*\n)*?  prior: [^\n]*\n)", rf"\1  viewpoint_min_gain: {gain!r}\n", text)
        if n != 1:
            raise ValueError(f"{path}: could not find open_space.prior to add viewpoint_min_gain after")
    fd, tmp = tempfile.mkstemp(suffix=".yaml", prefix=f".{path.stem}-gain-", dir=path.parent)
    with os.fdopen(fd, "w") as f:
        f.write(text)
    return tmp


def main():
    # A kill (SIGTERM) runs the finally clauses too, so no scene copy is left
    # in data/scenes (it would show as a bundled scene).
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--home", default="pomaria2")
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--time-limit", type=float, default=30.0)
    ap.add_argument("--gains", type=float, nargs="+", default=list(GAINS),
                    help="values of open_space.viewpoint_min_gain (default: %(default)s)")
    ap.add_argument("--out", default=str(ROOT / "bench" / "out" / "omega2_viewpoints.md"))
    args = ap.parse_args()
    scene = ROOT / "data" / "scenes" / f"home-{args.home}.yaml"
    lines = [f"home-{args.home}, seeds {args.seeds}, time limit {args.time_limit:g} s per plan", "",
             "| min gain | seed | viewpoints | open space unseen | omega2-astar s (expanded, status) | "
             "paper hierarchy s (expanded, cost / optimum, else status) | flat-astar s (expanded, status) |",
             "|---|---|---|---|---|---|---|"]
    for gain in args.gains:
        for seed in args.seeds:
            tmp = scene_with_gain(scene, gain)
            try:
                problem, report = objsearch.build_problem(tmp, seed=seed)
            finally:
                os.unlink(tmp)
            kinds = [k for _, k in problem.keyplaces]
            plans = []
            for name, settings in PLANNERS:
                try:
                    plans.append(objsearch.plan(problem, name, time_limit=args.time_limit, memory_limit_mb=6000,
                                                **settings))
                except objsearch.Error as e:  # e.g. flat-astar's limit on cell groups
                    plans.append(str(e).split(": ", 1)[-1])
            proofs = [p.cost for p in plans if not isinstance(p, str) and p.status == "optimal"]
            best = min(proofs) if proofs else float("nan")
            cells = []
            for (name, settings), p in zip(PLANNERS, plans):
                if isinstance(p, str):
                    cells.append(f"refused: {p}")
                    continue
                extra = p.status if not settings else (f"{p.cost / best:.6f}" if best == best else p.status)
                cells.append(f"{p.stats.planning_time_s:.3f} ({p.stats.expanded}, {extra})")
            lines.append(f"| {gain:g} | {seed} | {kinds.count('viewpoint')} | "
                         f"{problem.meta.get('open_space_uncovered', float('nan')):.3f} | " + " | ".join(cells) + " |")
            print(lines[-1], flush=True)
    write_report(args.out, lines)


if __name__ == "__main__":
    main()
