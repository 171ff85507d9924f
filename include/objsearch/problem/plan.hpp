#pragma once
// A plan (objsearch.plan/1): the steps a planner chose, what they cost and
// what the planner proved about them.
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "objsearch/search/termination.hpp"

namespace objsearch {

enum class Status {
  optimal,        ///< proven minimum cost
  bounded,        ///< cost within a proven factor (Plan::bound) of the optimum
  feasible,       ///< a complete plan without an optimality claim
  timeout,        ///< stopped by the time or expansion limit; plan may be empty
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

/// What the search spent (informational: no claim rests on these).
struct PlanStats {
  double planning_time_s = 0.0;
  long long expanded = 0;
  long long generated = 0;
  std::size_t nodes = 0;         ///< search states stored
  std::size_t memory_bytes = 0;  ///< the searches' estimate of their pools, tables and heaps
  /// Planner-specific counts (components, containers, tour_length_s, ...).
  std::map<std::string, double> counters;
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
  static constexpr double kNoBound = std::numeric_limits<double>::infinity();

  std::string planner;
  Status status = Status::feasible;
  std::vector<Step> steps;
  double cost = 0.0;
  double expected_time = 0.0;
  /// Proven lower bound on the optimal cost over every plan; negative: none.
  double lower_bound = -1.0;
  /// Proven: cost <= bound x the optimum over every plan (1 when optimal);
  /// kNoBound when nothing is proven.
  double bound = kNoBound;
  /// For a planner whose search covers a narrower set of plans (Omega^2's
  /// hierarchy: plans taking each chain container in its own order): cost
  /// <= space_bound x the best plan of that set. kNoBound for the others.
  double space_bound = kNoBound;
  /// Why the planner stopped before it finished (none: it finished).
  StopReason stop_reason = StopReason::none;
  /// A planner that handed the problem to another names it here, and why.
  std::string fallback;
  std::string fallback_reason;
  PlanStats stats;
  std::string message;  ///< for people: what was assumed, why a plan is missing
  std::vector<Improvement> improvements;  ///< anytime planners: every improved solution, in order
};

}  // namespace objsearch
