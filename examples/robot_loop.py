"""A robot's control loop around a search session, without a robot.

Run from the repository's root:

    python examples/robot_loop.py [SCENE.yaml] [--robot ROBOT] [--planner P] [--seed N]

The default is the bundled tabletop with our mobile manipulator (a build of
some 10 s): its actions carry the arm's joint waypoints. A scene with
several key-places (a home: minutes to build; give --time-limit) adds
drives along the base paths.

It does what a ROS node driving objsearch would: poll ``next_step()``,
execute the action (here a stand-in robot that "drives" the base path and
"runs" the arm's joint waypoints), and send ``observe()`` with what the
camera saw. The stand-in's camera is perfect perception from the problem's
views: the target hides in a cell drawn from the prior (``--seed``) and is
seen once the robot stands at one of that cell's views' key-places with the
view's occluders removed. Its first pick fails once, so the session plans
again. After the third step the robot "restarts": the session is saved
(robot-loop-session.json, with the problem in robot-loop-problem.json) and
loaded again, and the loop goes on from the file.
"""
import argparse
import math
from typing import Any, Dict, List, Set

import objsearch
from objsearch.bench import cells_of, draw_cells


class StandInRobot:
    """Executes actions on nothing; sees with the problem's views."""

    def __init__(self, problem: objsearch.Problem, target_cell: int) -> None:
        self.views: List[Dict[str, Any]] = cells_of(problem.to_dict())[target_cell]["views"]
        self.at = problem.start
        self.removed: Set[str] = set()
        self.failed_once = False

    def execute(self, action: objsearch.Action) -> Dict[str, Any]:
        """Does the action; returns what to observe()."""
        pick_failed = False
        if action.kind == "move":
            path = action.base_path
            length = sum(math.dist(path[i], path[i + 1]) for i in range(len(path) - 1))
            motion = f"base path of {len(path)} points, {length:.2f} m" if action.has_motion else "no motion kept"
            print(f"  drive to {action.target} ({action.duration:.2f} s; {motion})")
            self.at = action.target
        else:
            arm = (f"grasp {action.grasp}, arm {len(action.approach)} + {len(action.retreat)} waypoints "
                   f"from base pose {[round(float(v), 2) for v in action.base_pose]}"
                   if action.has_motion and len(action.approach) else f"grasp {action.grasp}")
            if not self.failed_once:
                self.failed_once = pick_failed = True
                print(f"  pick {action.target} ({action.duration:.2f} s; {arm}): the object slipped")
            else:
                print(f"  pick {action.target} ({action.duration:.2f} s; {arm})")
                self.removed.add(action.target)
        seen = any(v["keyplace"] == self.at and self.removed.issuperset(v["occluders"]) for v in self.views)
        return {"target_found": seen, "pick_failed": pick_failed}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", default="data/scenes/tabletop.yaml")
    parser.add_argument("--robot", default="default", help="as objsearch.build_problem's robot (default: default)")
    parser.add_argument("--planner", default=None, help="default: as objsearch.default_planner")
    parser.add_argument("--time-limit", type=float, default=None, help="seconds per planning call")
    parser.add_argument("--seed", type=int, default=3, help="where the target hides")
    args = parser.parse_args()

    problem, report = objsearch.build_problem(args.scene, robot=args.robot)
    target_cell = int(draw_cells(problem.cell_weights, 1, args.seed)[0])
    robot = StandInRobot(problem, target_cell)
    search = objsearch.Search(problem, report=report, planner=args.planner, time_limit=args.time_limit)
    print(f"searching '{problem.name}' ({len(problem.object_ids)} objects, {problem.num_cells} cells) with "
          f"{search.session.planner}: expected time {search.session.plan_expected_time:.6g} s")

    while True:
        action = search.next_step()
        if action.kind == "done":
            break
        print(f"step {action.step + 1}: {action.kind} {action.target}"
              + (" (after planning again)" if search.replans and search.session.plan_position == 0 else ""))
        search.observe(**robot.execute(action))
        if len(search.history) == 3 and not search.finished:  # the robot restarts
            search.save("robot-loop-session.json")
            objsearch.save_problem(problem, "robot-loop-problem.json")
            search = objsearch.Search.load(objsearch.load_problem("robot-loop-problem.json"),
                                           "robot-loop-session.json", report)
            print("  (restarted from robot-loop-session.json)")
    search.save("robot-loop-session.json")
    objsearch.save_problem(problem, "robot-loop-problem.json")
    outcome = "found the target" if search.found else "saw every cell without the target"
    print(f"{outcome} in cell {target_cell} after {len(search.history)} steps: {search.elapsed:.6g} s, "
          f"{search.replans} replans")


if __name__ == "__main__":
    main()
