#pragma once
// The baselines of Cho et al. Table I that use the hierarchy.
//  - dogar-greedy: Dogar's greedy merge of the intra-container plans, with
//    travel time added: at each step the container prefix (or viewpoint
//    visit) of largest revealed weight / (travel + pick time) goes next.
//  - dogar-tsp: the least-time tour of the key-places that show something,
//    each container's plan finished on arrival (a container at the start
//    first); the tour is exact (Held-Karp) up to kExactTourKeyplaces
//    key-places, nearest neighbour + 2-opt above.
#include "objsearch/planners/omega2/hierarchy.hpp"
#include "objsearch/planners/planner.hpp"

namespace objsearch::omega2 {

inline constexpr int kExactTourKeyplaces = 16;

Plan dogar_greedy(const CompiledProblem& problem, const NoOptions& options, const RunContext& ctx);
Plan dogar_tsp(const CompiledProblem& problem, const NoOptions& options, const RunContext& ctx);

const Planner& dogar_greedy_planner();
const Planner& dogar_tsp_planner();

}  // namespace objsearch::omega2
