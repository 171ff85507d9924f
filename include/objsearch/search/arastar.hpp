#pragma once
// ARA* (Likhachev, Gordon, Thrun 2003): repeated ImprovePath with a falling
// epsilon, reusing the search; every improved solution is reported with its
// proven bound.
#include <algorithm>
#include <vector>

#include "objsearch/search/astar.hpp"

namespace objsearch {

struct AraStarOptions {
  double initial_epsilon = 4.0;
  double epsilon_step = 0.2;
};

template <class Action>
struct AraStarIteration {
  double epsilon = 1.0;      ///< the inflation of this iteration
  double cost = 0.0;         ///< the incumbent's cost after it
  double bound = 1.0;        ///< proven: cost <= bound * optimum
  double lower_bound = 0.0;  ///< proven lower bound on the optimum
  double time_s = 0.0;
  long long expanded = 0;
  std::vector<Action> actions;
};

/// `on_solution(const AraStarIteration<Action>&)` is called after every
/// iteration that ends with a cheaper solution than the last one reported,
/// and after the final one. Stops at epsilon 1 or at the termination. The
/// bounds are proven for any admissible heuristic (lb = min over OPEN and
/// INCONS of g + h); with a consistent one the epsilon-1 solution is optimal.
template <class Domain, class OnSolution>
SearchResult<typename Domain::Action> arastar(const Domain& domain, const AraStarOptions& settings,
                                              const Termination& termination, OnSolution&& on_solution) {
  using Action = typename Domain::Action;
  BestFirstSearch<Domain> search(domain, termination);
  SearchResult<Action> r;
  double eps = std::max(1.0, settings.initial_epsilon);
  double reported = std::numeric_limits<double>::infinity();
  SearchSolution<Action> best;  // the cheapest path found so far
  for (;;) {
    r.stop = search.improve(eps, /*reopen=*/false);
    SearchSolution<Action> sol = search.solution();
    const bool finished = r.stop == StopReason::none;
    if (finished && sol.found) sol.bound = std::min(sol.bound, eps);
    if (sol.found && (!best.found || sol.cost < best.cost)) {
      best = sol;
    } else if (sol.found) {
      // A path no cheaper than the incumbent; the proof still tightens.
      best.lower_bound = std::max(best.lower_bound, sol.lower_bound);
      best.bound = std::min(best.bound, best.lower_bound > 0 ? best.cost / best.lower_bound : best.bound);
      // opt >= sol.cost / sol.bound, so best.cost / opt <= best.cost * sol.bound / sol.cost.
      if (finished) best.bound = std::min(best.bound, best.cost * sol.bound / sol.cost);
    }
    // Report every cheaper solution, and the final epsilon-1 proof.
    if (best.found && (best.cost < reported || (finished && eps == 1.0))) {
      AraStarIteration<Action> it;
      it.epsilon = eps;
      it.cost = best.cost;
      it.bound = std::max(1.0, best.bound);
      it.lower_bound = best.lower_bound;
      it.time_s = termination.elapsed_s();
      it.expanded = search.stats().expanded;
      it.actions = best.actions;
      on_solution(it);
      reported = best.cost;
    }
    r.solution = best;
    if (!finished) break;
    if (eps <= 1.0) {
      // At epsilon 1 an inconsistent heuristic can leave improved nodes in
      // INCONS; repeat until the bound is proven 1 (or nothing is left).
      if (search.has_incons() && best.bound > 1.0) {
        search.next_iteration();
        continue;
      }
      break;
    }
    eps = std::max(1.0, eps - settings.epsilon_step);
    if (eps - 1.0 < 1e-12) eps = 1.0;
    search.next_iteration();
  }
  r.stats = search.stats();
  return r;
}

}  // namespace objsearch
