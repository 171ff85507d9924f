#pragma once
// An exhaustive solver for any problem of the format (every key-place, every
// rule), for checking the other planners. It shares no code with them: it
// reads the Problem's cells directly (CompiledProblem::problem()).
//
// Method: memoised recursion over states (key-place, removed objects,
// revealed cells) with two macro-actions: "visit k" (drive to k, whose
// arrival reveals at least one cell) and "pick o" (drive to o's key-place if
// the robot is elsewhere, then pick o). Both make progress, so the state
// graph is acyclic. No optimal plan is lost: a drive whose arrival reveals
// nothing and is not followed by a pick there can be cut out of any plan,
// because travel times obey the triangle inequality and every later step
// then starts no later.
//
// Size limit: at most kMaxObjects objects and kMaxKeyplaces key-places;
// larger problems are refused with an Error. A state budget (default 4
// million states) stops it with status out_of_memory.
#include <cstddef>

#include "objsearch/planners/planner.hpp"

namespace objsearch::exact {

inline constexpr int kMaxObjects = 20;
inline constexpr int kMaxKeyplaces = 16;

struct ExactOptions {
  std::size_t max_states = 4'000'000;  ///< memoised states; past it the status is out_of_memory
};

Plan solve(const CompiledProblem& problem, const ExactOptions& options, const RunContext& ctx);
const Planner& exact_planner();

}  // namespace objsearch::exact
