"""Dogar et al. Fig. 13 from a 3D scene: replanning as hidden objects appear.

Run from the repository's root:

    python examples/hidden_objects.py [SCENE.yaml] [--planner P]

The default scene, data/scenes/hidden-fig13.yaml, has six objects on a
table; two of them (h1, h2) are hidden behind the others at the start, so
the robot's first plan knows four. The target hides where it is found last
(the search that lasts longest over every cell of the scene), so that the
robot goes through every reveal. The simulator's camera is perfect
perception from the scene (Embree): after each step it says whether the
target was seen and which hidden objects came into view; each one revealed
rebuilds the problem (only the stages that read the objects) and the
session plans again from where it stands and what it has seen. It prints
the first plan and, at each reveal, the rest of the plan being executed
and the plan the robot went on with.
"""
import argparse

import numpy as np

import objsearch
from objsearch import _core


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", default="data/scenes/hidden-fig13.yaml")
    parser.add_argument("--planner", default="connected-components")
    args = parser.parse_args()

    world = objsearch.HiddenWorld(objsearch.load_scene(args.scene))
    start = world.start_problem()
    plan = objsearch.plan(start, args.planner)
    print(f"'{start.name}': {len(start.object_ids)} objects known, hidden: {', '.join(world.hidden_ids)}")
    every = _core.simulate_hidden_searches(world, plan, list(range(world.truth.num_cells)), planner=args.planner)
    cell = int(np.argmax(every["time_to_find"]))
    run = _core.simulate_hidden_searches(world, plan, [cell], planner=args.planner)
    print(f"first plan ({args.planner}): {' '.join(run['first_plan'])}")
    for event in run["reveals"][0]:
        before, after = event["plan_before"], event["plan_after"]
        new = event["objects"]
        how = "appended" if after == before + new else "order changed"
        print(f"after step {event['step']}: revealed {', '.join(new)}; replanned in {event['planning_s'] * 1e3:.3f} ms")
        print(f"  plan was:  {' '.join(before)}")
        print(f"  plan now:  {' '.join(after)}  ({how})")
    print(f"target found after {run['steps'][0]} steps, {run['time_to_find'][0]:.6g} s "
          f"({run['replans'][0]} replans)")
    stages = " ".join(world.build_stages[-1])
    print(f"{world.builds} problems built, one per set of objects known, {world.build_seconds / world.builds * 1e3:.1f} ms "
          f"each; a reveal reran: {stages}")


if __name__ == "__main__":
    main()
