"""A robot of your own from a plain URDF: kinematics, then a plan with it.

Run from the repository's root:

    python examples/own_robot.py

The URDF is objsearch's own mobile manipulator (data/robots/objsearch_mm.urdf),
read as any URDF would be: the tool and camera links are named here, and the
rest pose is set by hand. A robot file (docs/robot-format.md) says all this
once, with the head's tilt too: without it the camera looks straight ahead
and misses part of the table, which the build's LossWarning says.
"""
from pathlib import Path

import numpy as np

import objsearch


def main() -> None:
    robot = objsearch.RobotModel.load("data/robots/objsearch_mm.urdf", tool_frame="tool", camera_link="head_camera")
    print(f"{robot.name}: {robot.dof} joints in the arm chain: {', '.join(robot.joint_names)}")
    # Torso up, arm folded beside the body: the pose every pick starts and ends in.
    robot.rest = np.array([0.85, 0.0, -1.6580627894, 2.8797932658, 0.3490658504, -1.5707963268, 0.0])

    # Forward kinematics at rest, then inverse kinematics to a point 10 cm ahead.
    base = [0.0, 0.0, 0.0]  # x, y, yaw of the mobile base
    rest_tool = robot.tool_pose(base, robot.rest)
    target = rest_tool.copy()
    target[0, 3] += 0.10
    q = robot.solve_ik(target, robot.rest)
    if q is None:
        raise SystemExit("no IK solution 10 cm ahead of the rest pose")
    reached = robot.tool_pose(base, q)
    print(f"tool at rest: {np.round(rest_tool[:3, 3], 4).tolist()}")
    print(f"IK to {np.round(target[:3, 3], 4).tolist()}: reached within "
          f"{np.linalg.norm(reached[:3, 3] - target[:3, 3]):.2e} m")

    # The tabletop scene with this robot instead of the scene's gripper.
    problem, report = objsearch.build_problem("data/scenes/tabletop.yaml", robot=robot)
    print(f"built '{problem.name}' with {robot.name}: {len(problem.object_ids)} objects, {report.grasps} grasps")
    plan = objsearch.plan(problem, "astar")
    print(f"astar: {plan.status}, expected time {plan.expected_time:.6g} s")
    objsearch.save_problem(problem, "tabletop-own-robot.json")
    Path("tabletop-own-robot-plan.json").write_text(plan.to_json())
    print("wrote tabletop-own-robot.json and tabletop-own-robot-plan.json")


if __name__ == "__main__":
    main()
