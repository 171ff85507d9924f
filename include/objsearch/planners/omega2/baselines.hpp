#pragma once
// The baselines of Cho et al. Table I that use the hierarchy.
//  - dogar-greedy: Dogar's greedy merge of the intra-container plans, with
//    travel time added: at each step the container prefix (or viewpoint
//    visit) of largest revealed weight / (travel + pick time) goes next.
//  - dogar-tsp: the least-time tour of the key-places that show something,
//    each container's plan finished on arrival; the tour is exact (Held-Karp)
//    up to kExactTourKeyplaces key-places, nearest neighbour + 2-opt above.
#include "objsearch/planners/omega2/model.hpp"
#include "objsearch/problem/plan.hpp"

namespace objsearch::omega2 {

inline constexpr int kExactTourKeyplaces = 16;

Plan dogar_greedy(const Problem& problem, const CompiledProblem& cp, const Termination& termination);
Plan dogar_tsp(const Problem& problem, const CompiledProblem& cp, const Termination& termination);

}  // namespace objsearch::omega2
