#pragma once
// Dogar et al. Section 3: repeatedly remove the accessible object of largest
// utility U = V/T (Definition 5): V the weight its removal reveals now, T its
// pick time now. Ties: larger V, then lower index. Only relevant objects are
// considered (the others have V = 0 and are never needed).
#include "objsearch/planners/dogar/single_keyplace.hpp"
#include "objsearch/planners/planner.hpp"

namespace objsearch::dogar {

Plan greedy(const CompiledProblem& problem, const NoOptions& options, const RunContext& ctx);
const Planner& greedy_planner();

}  // namespace objsearch::dogar
