#pragma once
// A* and weighted A* on the best-first engine.
#include "objsearch/search/best_first.hpp"

namespace objsearch {

template <class Action>
struct SearchResult {
  StopReason stop = StopReason::none;  ///< none: the search finished
  SearchSolution<Action> solution;
  SearchStats stats;
};

/// weight 1: A* (optimal for an admissible heuristic; closed nodes are
/// reopened, so consistency is not needed). weight w > 1: weighted A*, whose
/// solution costs at most w times the optimum; solution.bound is tighter.
/// `upper_bound`: the cost of a solution known from elsewhere; only cheaper
/// ones are looked for (none found: solution.found is false, and
/// solution.lower_bound still bounds the optimum). `threads`: A*'s parallel
/// rounds (best_first.hpp), for a Domain that allows them.
template <class Domain>
SearchResult<typename Domain::Action> astar(const Domain& domain, const Termination& termination,
                                            double weight = 1.0,
                                            double upper_bound = std::numeric_limits<double>::infinity(),
                                            int threads = 1, long long parallel_after = 2000) {
  BestFirstSearch<Domain> search(domain, termination);
  search.set_upper_bound(upper_bound);
  search.set_threads(threads, parallel_after);
  SearchResult<typename Domain::Action> r;
  r.stop = search.improve(weight, /*reopen=*/true);
  r.solution = search.solution();
  if (r.stop == StopReason::none && r.solution.found && weight == 1.0) {
    r.solution.bound = 1.0;
    r.solution.lower_bound = r.solution.cost;
  }
  r.stats = search.stats();
  return r;
}

}  // namespace objsearch
