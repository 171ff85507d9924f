#pragma once
// Plan evaluation straight from the problem's cells (not from the merged
// groups planners use), so it is an independent check of every planner.
#include <vector>

#include "objsearch/problem/plan.hpp"
#include "objsearch/problem/problem.hpp"

namespace objsearch {

struct Evaluation {
  double cost = 0.0;            ///< sum over steps of unrevealed weight x duration
  double expected_time = 0.0;   ///< cost / total weight
  double total_weight = 0.0;
  std::vector<Step> steps;      ///< the steps with duration and revealed filled in
  std::vector<double> reveal_time;  ///< per cell
  int complete_after = -1;      ///< index of the step after which every cell is revealed
};

/// Throws Error naming the step for an illegal step (moving to where the robot
/// stands, picking an absent or blocked object or away from its key-place)
/// and for a plan that leaves cells unrevealed. Steps after completion are
/// legal and cost nothing.
Evaluation evaluate(const Problem& problem, const std::vector<Step>& steps);

}  // namespace objsearch
