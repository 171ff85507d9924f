"""Every planner that takes a problem, side by side, against the optimum.

Run from the repository's root:

    python examples/compare_planners.py [PROBLEM.json]

One line per planner (status, cost, expected time, planning time, or why it
refuses the problem), then the optimum that the exhaustive `exact` planner
proves.
"""
import sys

import objsearch


def main(path: str) -> None:
    problem = objsearch.load_problem(path)
    print(f"{problem.name}: {len(problem.keyplaces)} key-places, {len(problem.object_ids)} objects, "
          f"{problem.num_cells} cells")
    print(f"{'planner':22s} {'status':10s} {'cost':>12s} {'expected s':>12s} {'ms':>8s}")
    for info in objsearch.planners():
        if info.single_keyplace_only and not problem.single_keyplace:
            continue  # Dogar's planners take one key-place only
        try:
            plan = objsearch.plan(problem, info.name, time_limit=5.0)
        except objsearch.Error as e:  # a planner whose assumptions the problem breaks says which
            print(f"{info.name:22s} refuses: {e}")
            continue
        print(f"{info.name:22s} {str(plan.status):10s} {plan.cost:12.6f} {plan.expected_time:12.6f} "
              f"{plan.stats.planning_time_s * 1e3:8.2f}")
    best = objsearch.plan(problem, "exact")
    print(f"optimum (exact, {best.status}): expected time {best.expected_time:.9g} s, cost {best.cost:.9g}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "data/problems/mobile-small.json")
