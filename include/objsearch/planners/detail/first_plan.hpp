#pragma once
// The first plan of a search planner, before its tables and its search
// (docs/omega2.md, "The first plan"): a greedy descent by revealed weight
// per second, improved by the pilot method (search/descent.hpp). For
// domains whose states carry `unrevealed` (the weight still unseen) and
// whose step cost is that weight times the step's seconds.
#include <algorithm>
#include <limits>
#include <utility>

#include "objsearch/run_context.hpp"
#include "objsearch/search/descent.hpp"

namespace objsearch::detail {

/// Dogar's utility (Smith's rule): the step that reveals the most weight
/// per second first; the step's cost is the unrevealed weight times its
/// seconds, the same factor for every step from one state. Steps that
/// reveal nothing come after every step that does, the quickest first.
struct RevealedPerSecond {
  template <class State>
  double operator()(const State& from, const State& to, double edge) const {
    const double gain = from.unrevealed - to.unrevealed;
    if (gain > 0) return edge > 0 ? -gain / edge : -std::numeric_limits<double>::infinity();
    return edge;
  }
};

/// The pilot over that descent for at most `pilot_expansions` expansions of
/// its descents (<= 0: the descent alone), with its own expansion budget
/// (the run's max_expansions counts the search's); the rest of
/// `termination` (time, memory, cancel) applies. `on_plan` gets each
/// cheaper plan.
template <class Domain, class OnPlan>
SearchResult<typename Domain::Action> first_plan(const Domain& domain, long long pilot_expansions,
                                                 const Termination& termination, OnPlan&& on_plan) {
  Termination budget = termination;
  budget.max_expansions = pilot_expansions > 0 ? pilot_expansions : -1;
  if (pilot_expansions > 0) return pilot(domain, budget, RevealedPerSecond{}, on_plan);
  SearchResult<typename Domain::Action> r = descend(domain, budget, RevealedPerSecond{});
  if (r.solution.found) on_plan(r.solution);
  return r;
}

/// For an anytime planner: `sol`, a first plan, reported through
/// ctx.improved when cheaper than `reported` (then updated) beyond rounding
/// (the pilot's completions sum the same plan in another order than the
/// descent did), with the bound cost / `lower` (a lower bound on the
/// optimum; <= 0: none) and epsilon infinite (no inflated search found it).
template <class Action>
void report_first_plan(const RunContext& ctx, const SearchSolution<Action>& sol, double lower, double& reported) {
  if (!(sol.cost < reported * (1 - 1e-12))) return;
  reported = sol.cost;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  ctx.improved(Improvement{ctx.termination.elapsed_s(), sol.cost, lower > 0 ? std::max(1.0, sol.cost / lower) : kInf,
                           kInf, 0});
}

/// `first` (a first plan with its lower bound) against what the search
/// returned in `r`: the cheaper of the two, with the better of their proven
/// lower bounds, and the bound cost / lower bound.
template <class Action>
void keep_cheaper(SearchSolution<Action> first, SearchResult<Action>& r) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (!first.found) return;
  if (!r.solution.found || first.cost < r.solution.cost) {
    first.lower_bound = std::max(first.lower_bound, std::min(first.cost, r.solution.lower_bound));
    first.bound = kInf;
    if (r.solution.found) {
      // The search's proof carries over (optimum >= its cost / its bound):
      // the same plan summed in another order may differ in the last bit.
      first.lower_bound = std::max(first.lower_bound, std::min(first.cost, r.solution.cost / r.solution.bound));
      first.bound = std::max(1.0, r.solution.bound * first.cost / r.solution.cost);
    }
    r.solution = std::move(first);
  } else {
    r.solution.lower_bound = std::max(r.solution.lower_bound, std::min(first.lower_bound, r.solution.cost));
  }
  if (r.solution.lower_bound > 0)
    r.solution.bound = std::min(r.solution.bound, std::max(1.0, r.solution.cost / r.solution.lower_bound));
}

}  // namespace objsearch::detail
