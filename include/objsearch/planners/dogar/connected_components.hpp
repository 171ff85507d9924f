#pragma once
// Dogar et al. Section 5, Algorithm 1: split the constraint graph into
// connected components, solve each optimally with A*, and merge the
// components' orders by repeatedly taking the prefix of largest collective
// utility V/T (Definition 6) among all components' remaining prefixes.
//
// Ties (footnote 2: "the sequence with the maximum utility prefix
// recursively"): among prefixes of equal utility, the one whose best proper
// prefix has the larger utility wins, recursively; a prefix of one object
// has none and loses that comparison; then the shorter, then the component
// with the smaller first object. (Equal-utility blocks of different
// components can be swapped without changing the cost, so the rule only
// picks among equally good plans.)
#include "objsearch/planners/dogar/astar.hpp"

namespace objsearch::dogar {

struct ComponentsOptions {
  AStarOptions astar;  ///< for each component
};

Plan connected_components_plan(const CompiledProblem& problem, const ComponentsOptions& options, const RunContext& ctx);
const Planner& connected_components_planner();

}  // namespace objsearch::dogar
