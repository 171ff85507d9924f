"""Replanning for hidden objects against executing the first plan (Dogar et
al. Sec. 9; issue 14; docs/execution.md, "Hidden objects").

For Dogar's shelf, cabinet and fridge with K hidden objects added (and the
hand-made Fig. 13 scene; with --scenes home-pomaria2, a home with its default
robot), the same simulated searches twice: replanning at
each reveal, and executing the first plan unchanged (its rest, then a plan
for what is left when it runs out; replan=False). Printed per scene: the
mean time to find with its 95% interval both ways, the paired difference
with its interval, the wall time per replan (the planner's own clock) and
the CPU seconds of each whole simulation, the rebuilds; and the exact
expectation of both (every truth cell, weighted by the prior), with the
check that replanning is never worse in expectation (exit 1 if it is, or if a search ends without the target).
A home's 660,000 cells are too many for one simulated search per cell;
there the exact expectation comes from one search run to its end (the path
does not depend on where the target is until it is found), checked against
every draw's simulated time.
One key-place planners (connected-components, greedy) give way to
omega2-astar (optimal over several key-places) on a home.

The hidden objects are 4 x 4 x 8 cm boxes (they fit in the 5 x 5 x 10 cm
target, as Sec. 9 requires), each placed right behind a visible object as
seen from the key-place it is picked at, on its support; a place is kept
when it stays inside the container's region, meets no other object's
footprint, and the camera cannot see the box from the start
(HiddenWorld.revealed_at_start) but sees it entirely from that key-place
once every other object is gone (HiddenWorld.visible).
Objects are tried in an order drawn from --seed.

Usage: python bench/hidden_replan.py [--samples 1000] [--hidden 2 3 4] [--seed 1] [--scenes shelf cabinet fridge home-pomaria2]
"""
from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple

import numpy as np
import yaml

import objsearch
from objsearch import _core, bench

ROOT = Path(__file__).resolve().parents[1]
HIDDEN = (0.04, 0.04, 0.08)
ONE_KEYPLACE = ("connected-components", "greedy")
MULTI_KEYPLACE = "omega2-astar"


def footprint_radius(shape: Dict[str, Any]) -> float:
    if "box" in shape:
        return 0.5 * math.hypot(shape["box"][0], shape["box"][1])
    if "cylinder" in shape:
        return float(shape["cylinder"]["radius"])
    if "sphere" in shape:
        return float(shape["sphere"])
    raise SystemExit(f"no footprint for {shape}")


def half_height(shape: Dict[str, Any]) -> float:
    if "box" in shape:
        return shape["box"][2] / 2
    if "cylinder" in shape:
        return shape["cylinder"]["length"] / 2
    return float(shape["sphere"])


def inside(regions: List[Dict[str, Any]], p: np.ndarray, margin: float) -> bool:
    """In an axis-aligned region (the bundled scenes' are), `margin` from its sides."""
    for r in regions:
        c = np.asarray(r.get("pose", {}).get("xyz", [0, 0, 0]), dtype=float)
        h = np.asarray(r["size"], dtype=float) / 2
        if np.all(np.abs(p[:2] - c[:2]) <= h[:2] - margin) and abs(p[2] - c[2]) <= h[2]:
            return True
    return False


def with_hidden(scene_path: Path, k: int, seed: int, out: Path) -> Tuple[Path, List[str]]:
    """The scene with up to k hidden boxes, each behind a visible object."""
    doc = yaml.safe_load(scene_path.read_text())
    problem, report = objsearch.build_problem(scene_path)
    # "Behind" as seen from the key-place the object is picked at (Dogar's
    # scenes: the one key-place; a home: its container's).
    picked_at = _picked_at(problem)
    ids = [k for k, _ in problem.keyplaces]
    last = (ids[-1], np.asarray(report.keyplace_positions[-1], dtype=float))
    regions = {c["id"]: c.get("regions", []) for c in doc["containers"]}
    r_h = 0.5 * math.hypot(HIDDEN[0], HIDDEN[1])
    order = np.random.default_rng(seed).permutation(len(doc["objects"]))
    placed: List[str] = []
    for i in order:
        if len(placed) == k:
            break
        o = doc["objects"][int(i)]
        if o.get("hidden"):
            continue
        kp_id, kp = last
        if o["id"] in picked_at:
            kp_id = picked_at[o["id"]]
            kp = np.asarray(report.keyplace_positions[ids.index(kp_id)], dtype=float)
        c = np.asarray(o["pose"]["xyz"], dtype=float)
        d = c[:2] - kp
        d /= np.linalg.norm(d)
        r_o = footprint_radius(o["shape"])
        xy = c[:2] + d * (r_o + r_h + 0.005)
        p = np.array([xy[0], xy[1], c[2] - half_height(o["shape"]) + HIDDEN[2] / 2])
        if not inside(regions[o["container"]], p, r_h):
            continue
        others = [q for q in doc["objects"] if q is not o]
        if any(np.linalg.norm(np.asarray(q["pose"]["xyz"][:2]) - xy) < footprint_radius(q["shape"]) + r_h + 0.002
               and abs(q["pose"]["xyz"][2] - p[2]) < half_height(q["shape"]) + HIDDEN[2] / 2 for q in others):
            continue
        trial = dict(doc, objects=doc["objects"] + [{"id": f"hidden{len(placed)}", "shape": {"box": list(HIDDEN)},
                                                     "pose": {"xyz": [float(v) for v in p]},
                                                     "container": o["container"], "hidden": True}])
        out.write_text(yaml.safe_dump(trial, sort_keys=False))
        world = objsearch.HiddenWorld(objsearch.load_scene(out))
        new = f"hidden{len(placed)}"
        if any(world.revealed_at_start()):
            continue
        # It must come into view once what is in front of it is gone (not,
        # say, behind a frame, or never entirely in view).
        everything = [i for i in world.truth.object_ids if i != new]
        if not world.visible(new, kp_id, everything):
            continue
        doc = trial
        placed.append(f"hidden{len(placed)} behind {o['id']}")
    out.write_text(yaml.safe_dump(doc, sort_keys=False))
    return out, placed


def _picked_at(problem: Any) -> Dict[str, str]:
    """Object id -> the key-place it is picked at (the problem's)."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "p.json"
        objsearch.save_problem(problem, path)
        doc = json.loads(path.read_text())
    return {o["id"]: o["keyplace"] for o in doc["objects"]}


def interval(x: np.ndarray) -> Tuple[float, float, float]:
    m = float(x.mean())
    half = 1.959963984540054 * float(x.std(ddof=1)) / math.sqrt(len(x))
    return m, m - half, m + half


def by_one_search(world: Any, plan: Any, planner: str, seed: int, replan: bool) -> Tuple[np.ndarray, np.ndarray]:
    """Per truth cell, its time to find, from one search run to its end with
    the target nowhere: until the target is seen, what the robot does
    depends on what it has revealed, never on where the target is, so each
    cell's time is the end of the first step after which the truth's views
    show it (the simulator's rule, simulate_hidden_search, driven here
    through a Search: the same first plan, planner, seed and reveals).
    Returns (times, cell weights), in truth cell order; NaN: never seen."""
    revealed = list(world.revealed_at_start())
    ids = world.hidden_ids
    search = objsearch.Search(world.known(revealed), planner=planner, initial_plan=plan, seed=seed, replan=replan)
    states: List[Tuple[str, frozenset, float]] = []
    while True:
        a = search.next_step()
        if a.kind == "done":
            break
        at, gone = search.keyplace, list(search.removed)
        if a.kind == "move":
            at = a.target
        else:
            gone.append(a.target)
        search.observe(target_found=False)
        states.append((at, frozenset(gone), search.elapsed))
        if search.finished:
            break
        new = [h for h in range(len(ids)) if not revealed[h] and world.visible(ids[h], at, gone)]
        for h in new:
            revealed[h] = True
        if new:
            search.update_problem(world.known(revealed))
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "truth.json"
        objsearch.save_problem(world.truth, path)
        doc = json.loads(path.read_text())
    if "cell_runs" not in doc:  # the listed form: one view list per cell
        doc["cell_views"] = [c["views"] for c in doc["cells"]]
        doc["cell_runs"] = [[i, c["weight"], 1] for i, c in enumerate(doc["cells"])]
    per_list = np.full(len(doc["cell_views"]), np.nan)
    for i, views in enumerate(doc["cell_views"]):
        for at, gone, t in states:
            if any(v["keyplace"] == at and gone.issuperset(v["occluders"]) for v in views):
                per_list[i] = t
                break
    runs = np.asarray([(i, n) for i, _, n in doc["cell_runs"]], dtype=np.int64)
    weights = np.repeat(np.asarray([w for _, w, _ in doc["cell_runs"]], dtype=float), runs[:, 1])
    return per_list[np.repeat(runs[:, 0], runs[:, 1])], weights


def measure(scene: Path, samples: int, seed: int, planner: str, max_every: int = 100_000) -> Dict[str, Any]:
    """Both policies on the same draws, and the exact expectation over every
    truth cell: one simulated search per cell when there are at most
    `max_every`, else (a home's 660,000) from one search to the end
    (by_one_search), checked against every draw's simulated time."""
    world = objsearch.HiddenWorld(objsearch.load_scene(scene))
    start = world.start_problem()
    if len(start.keyplaces) > 1 and planner in ONE_KEYPLACE:
        planner = MULTI_KEYPLACE  # a home: the optimal planner of several key-places
    plan = objsearch.plan(start, planner)
    truth = world.truth
    cells = [int(c) for c in bench.draw_cells(truth.cell_weights, samples, seed)]
    out: Dict[str, Any] = {"hidden": len(world.hidden_ids), "cells": truth.num_cells, "planner": planner,
                           "first_plan_s": plan.stats.planning_time_s}
    for replan in (True, False):
        cpu = time.process_time()
        r = _core.simulate_hidden_searches(world, plan, cells, planner=planner, seed=seed, replan=replan)
        cpu = time.process_time() - cpu
        replans = int(np.sum(r["replans"]))
        out[replan] = {"t": np.asarray(r["time_to_find"], dtype=float), "cpu": cpu, "replans": replans,
                       "per_replan": float(np.sum(r["planning_time_s"])) / replans if replans else 0.0,
                       "reveals": sum(len(e) for e in r["reveals"]),
                       "found": int(np.count_nonzero(r["found"])), "exact": float("nan"), "every_found": 0,
                       "every": 0}
        if truth.num_cells <= max_every:
            every = _core.simulate_hidden_searches(world, plan, list(range(truth.num_cells)), planner=planner,
                                                   seed=seed, replan=replan)
            w = np.asarray(truth.cell_weights, dtype=float)
            out[replan].update(exact=float(np.dot(w, every["time_to_find"]) / w.sum()),
                               every_found=int(np.count_nonzero(every["found"])), every=truth.num_cells)
        else:
            t, w = by_one_search(world, plan, planner, seed, replan)
            seen = ~np.isnan(t)
            drawn = t[np.asarray(cells)]
            out[replan].update(exact=float(np.dot(w[seen], t[seen]) / w.sum()), every_found=int(seen.sum()),
                               every=truth.num_cells, by_path=True,
                               # every draw's simulated time must be its cell's time on the path
                               path_mismatch=int(np.count_nonzero(~np.isclose(drawn, out[replan]["t"], rtol=1e-12,
                                                                              atol=1e-9))))
    out["builds"], out["build_s"] = world.builds, world.build_seconds
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=1000)
    parser.add_argument("--hidden", type=int, nargs="+", default=[2, 3, 4])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--scenes", nargs="+", default=["shelf", "cabinet", "fridge"])
    parser.add_argument("--planner", default="connected-components")
    args = parser.parse_args()
    worse = []
    print("| scene | hidden | replanning: mean [95% CI] (s) | first plan: mean [95% CI] (s) | paired difference "
          "[95% CI] (s) | exact E, replanning / first plan (s) | reveals | replans | per replan (ms, wall) | "
          "CPU s (replanning / first plan) | rebuilds (ms each) | found |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        runs: List[Tuple[str, Path, str]] = [("hidden-fig13", ROOT / "data/scenes/hidden-fig13.yaml", "2 (by hand)")]
        for name in args.scenes:
            for k in args.hidden:
                path, placed = with_hidden(ROOT / f"data/scenes/{name}.yaml", k, args.seed,
                                           Path(tmp) / f"{name}-{k}.yaml")
                runs.append((name, path, f"{len(placed)} of {k}: " + ", ".join(placed)))
        for name, path, what in runs:
            m = measure(path, args.samples, args.seed, args.planner)
            a, b = m[True], m[False]
            d = interval(b["t"] - a["t"])
            fmt = lambda x: f"{x[0]:.4g} [{x[1]:.4g}, {x[2]:.4g}]"  # noqa: E731
            exact = f"{a['exact']:.6g} / {b['exact']:.6g}" + (" (one search to the end)" if a.get("by_path") else "")
            if m["planner"] != args.planner:
                what += f" ({m['planner']})"
            print(f"| {name} | {what} | {fmt(interval(a['t']))} | {fmt(interval(b['t']))} | {fmt(d)} | "
                  f"{exact} | {a['reveals']} | {a['replans']} / {b['replans']} | "
                  f"{a['per_replan'] * 1e3:.3f} | {a['cpu']:.2f} / {b['cpu']:.2f} | "
                  f"{m['builds']} ({m['build_s'] / max(1, m['builds']) * 1e3:.1f}) | {a['found']} / {b['found']} |", flush=True)
            for policy, runs_of in (("replanning", a), ("first plan", b)):
                if runs_of["found"] < args.samples or runs_of["every_found"] < runs_of["every"]:
                    worse.append(f"{name} ({what}): {policy} ended without the target in "
                                 f"{args.samples - runs_of['found']} of {args.samples} draws and "
                                 f"{runs_of['every'] - runs_of['every_found']} of {runs_of['every']} cells")
            if a["every"] and a["exact"] > b["exact"] * (1 + 1e-9):
                worse.append(f"{name} ({what}): replanning {a['exact']:.6g} s > first plan {b['exact']:.6g} s")
            for policy, runs_of in (("replanning", a), ("first plan", b)):
                if runs_of.get("path_mismatch"):
                    worse.append(f"{name} ({what}): {policy}: {runs_of['path_mismatch']} draws' simulated times "
                                 "differ from the one search to the end")
    for line in worse:
        print("FAILED:", line, file=sys.stderr)
    return 1 if worse else 0


if __name__ == "__main__":
    sys.exit(main())
