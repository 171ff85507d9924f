#pragma once
// Planners by name, for the CLI, Python and the benchmarks.
#include <functional>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "objsearch/problem/plan.hpp"
#include "objsearch/problem/problem.hpp"
#include "objsearch/search/termination.hpp"

namespace objsearch {

struct PlannerSetting {
  std::string name;
  std::string default_value;
  std::string description;
};

struct PlannerInfo {
  std::string name;
  std::string description;
  bool single_keyplace_only = true;
  bool proves_optimality = false;  ///< status optimal when it finishes
  std::vector<PlannerSetting> settings;
};

/// Every registered planner, in a fixed order.
const std::vector<PlannerInfo>& planner_list();

using SettingValue = std::variant<double, std::string>;
using Settings = std::map<std::string, SettingValue>;

/// Plans with the named planner. Unknown planners and settings, and problems
/// a planner cannot take, throw Error. The returned steps carry their
/// durations and revealed weights (from evaluate()); cost is the planner's
/// own figure, which the tests compare with evaluate().
///
/// Anytime planners call `on_improvement` (on the planning thread) with
/// every improved solution; the plan also lists them in `improvements`.
using ImprovementCallback = std::function<void(const Improvement&)>;
Plan plan(const Problem& problem, const std::string& planner = "connected-components",
          const Settings& settings = {}, const Termination& termination = {},
          const ImprovementCallback& on_improvement = {});

}  // namespace objsearch
