#pragma once
// A plan (objsearch.plan/1): the steps a planner chose and what they cost.
#include <map>
#include <string>
#include <vector>

namespace objsearch {

enum class Status {
  optimal,        ///< proven minimum cost
  bounded,        ///< cost within a proven factor (stats.bound) of the optimum
  feasible,       ///< a complete plan without an optimality claim
  timeout,        ///< stopped by the termination condition; plan may be empty
  infeasible,     ///< no complete plan exists
  out_of_memory,  ///< stopped by the memory budget
  cancelled,      ///< stopped by the cancel flag (Ctrl-C)
};
const char* to_string(Status status);
Status status_from_string(const std::string& text);  ///< throws Error

struct Step {
  enum class Action { Move, Pick };
  Action action = Action::Pick;
  int target = -1;        ///< key-place index for Move, object index for Pick
  double duration = 0.0;  ///< filled by evaluation
  double revealed = 0.0;  ///< weight revealed at the end of the step
  static Step move(int keyplace) { return Step{Action::Move, keyplace, 0.0, 0.0}; }
  static Step pick(int object) { return Step{Action::Pick, object, 0.0, 0.0}; }
};

struct PlanStats {
  double planning_time_s = 0.0;
  long long expanded = 0;
  long long generated = 0;
  double lower_bound = -1.0;  ///< negative when the planner proves none
  /// Further numbers a planner reports (peak_nodes, bound, components, ...).
  std::map<std::string, double> extra;
};

/// An improved solution reported by an anytime planner.
struct Improvement {
  double time_s = 0.0;
  double cost = 0.0;
  double bound = 1.0;    ///< proven: cost <= bound x optimum of the searched space
  double epsilon = 1.0;  ///< ARA*'s inflation when it was found
  long long expanded = 0;
};

struct Plan {
  std::string planner;
  Status status = Status::feasible;
  std::vector<Step> steps;
  double cost = 0.0;
  double expected_time = 0.0;
  PlanStats stats;
  std::string message;  ///< why a plan is missing or what was assumed
  std::vector<Improvement> improvements;  ///< anytime planners: every improved solution, in order
};

}  // namespace objsearch
