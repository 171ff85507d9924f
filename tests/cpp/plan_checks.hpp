#pragma once
// Checks shared by the planner tests.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "objsearch/objsearch.hpp"

namespace objsearch::testing {

inline bool rel_equal(double a, double b, double tol = 1e-9) {
  return std::fabs(a - b) <= tol * std::max({1.0, std::fabs(a), std::fabs(b)});
}

/// The plan is legal, complete (its last step completes it) and evaluates,
/// from the cells, to the cost and expected time it reports.
inline void check_plan(const Problem& p, const Plan& plan) {
  INFO(p.name << " " << plan.planner);
  REQUIRE(!plan.steps.empty());
  Evaluation ev = evaluate(p, plan.steps);
  REQUIRE(rel_equal(ev.cost, plan.cost));
  REQUIRE(rel_equal(ev.expected_time, plan.expected_time));
  REQUIRE(ev.complete_after == static_cast<int>(plan.steps.size()) - 1);
}

/// The exact planner's optimal expected time (it must prove it).
inline double exact_optimum(const Problem& p) {
  const Plan q = objsearch::plan(p, "exact");
  REQUIRE(q.status == Status::optimal);
  return q.expected_time;
}

/// Ids joined by spaces: an order as the tests write it.
inline std::string joined(const std::vector<std::string>& ids) {
  std::string out;
  for (const auto& id : ids) out += (out.empty() ? "" : " ") + id;
  return out;
}

}  // namespace objsearch::testing
