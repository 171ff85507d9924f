"""From a 3D scene to a plan: build the bundled shelf, plan, save both.

Run from the repository's root:

    python examples/plan_a_shelf.py [SCENE.yaml]

It writes the problem (SCENE-NAME.json) and the plan (SCENE-NAME-plan.json)
into the current folder, where `objsearch evaluate` can check them again.
"""
import sys
from pathlib import Path

import objsearch


def main(scene: str) -> None:
    # Cells by ray casting, the container's key-place, occluders, and the
    # scene's robot (the shelf names Dogar's straight-line gripper).
    problem, report = objsearch.build_problem(scene)
    print(f"built '{problem.name}': {len(problem.object_ids)} objects, {problem.num_cells} cells "
          f"in {problem.num_groups} groups")
    print(f"lost: {report.loss_summary()}")

    # No planner named: connected-components for one key-place, else omega2-arastar.
    plan = objsearch.plan(problem, time_limit=10.0)
    print(f"{plan.planner}: {plan.status}, {len(plan.steps)} steps")
    for step in plan.steps:
        print(f"  {step}")
    print(f"expected time to find the target: {plan.expected_time:.6g} s (cost {plan.cost:.6g})")

    name = Path(scene).stem
    objsearch.save_problem(problem, f"{name}.json")
    Path(f"{name}-plan.json").write_text(plan.to_json())
    print(f"wrote {name}.json and {name}-plan.json")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "data/scenes/shelf.yaml")
