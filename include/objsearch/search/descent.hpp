#pragma once
// First solutions at once, for an anytime search to start from. They prove
// nothing; their cost is an upper bound the searches can prune with
// (BestFirstSearch::set_upper_bound).
//
// descend: from the start, always the successor with the least score (one
// step of look-ahead) until a goal.
// pilot: Duin and Voss's pilot method: at each step, every successor is
// completed by descend and the step whose completion is cheapest is taken;
// the cheapest completion seen is the solution (never dearer than descend's).
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "objsearch/search/astar.hpp"

namespace objsearch {
namespace detail {

/// Whether `t` (with `hash`) is one of the states of `path`.
template <class State>
bool on_path(const std::vector<std::pair<std::uint64_t, State>>& path, std::uint64_t hash, const State& t) {
  for (const auto& p : path)
    if (p.first == hash && p.second == t) return true;
  return false;
}

}  // namespace detail

/// descend from `from` (g = 0 there). `score(from, to, edge)` ranks a step
/// (the least is taken; infinite or NaN: never). Each state stepped from is
/// an expansion, counted into `stats` and checked against `termination`. A
/// state already on this descent's path is never stepped to again; a state
/// with no step left (nor a goal) ends it with nothing found, as does the
/// termination (then `stop` says why).
template <class Domain, class Score>
SearchSolution<typename Domain::Action> descend_from(const Domain& domain, const typename Domain::State& from,
                                                     const Termination& termination, Score& score,
                                                     SearchStats& stats, StopReason& stop) {
  using State = typename Domain::State;
  using Action = typename Domain::Action;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  SearchSolution<Action> sol;
  std::vector<std::pair<std::uint64_t, State>> path;
  State s = from;
  double cost = 0.0;
  stop = StopReason::none;
  for (;;) {
    if (domain.is_goal(s)) {
      sol.found = true;
      sol.cost = cost;
      return sol;
    }
    stop = termination.check(stats.expanded, path.capacity() * sizeof(path[0]));
    if (stop != StopReason::none) break;
    path.emplace_back(domain.hash(s), s);
    ++stats.expanded;
    bool any = false;
    State best_state = s;
    Action best_action{};
    double best_edge = 0.0, best_score = kInf;
    domain.successors(s, [&](const State& t, const Action& a, double edge) {
      ++stats.generated;
      if (detail::on_path(path, domain.hash(t), t)) return;
      const double v = score(s, t, edge);
      ++stats.evaluated;
      if (!(v < best_score)) return;
      any = true;
      best_score = v;
      best_state = t;
      best_action = a;
      best_edge = edge;
    });
    if (!any) break;
    sol.actions.push_back(best_action);
    cost += best_edge;
    s = best_state;
  }
  sol.actions.clear();
  return sol;
}

template <class Domain, class Score>
SearchResult<typename Domain::Action> descend(const Domain& domain, const Termination& termination,
                                              Score&& score) {
  SearchResult<typename Domain::Action> r;
  r.solution = descend_from(domain, domain.start(), termination, score, r.stats, r.stop);
  r.stats.time_s = termination.elapsed_s();
  return r;
}

/// The one-step look-ahead: edge + weight * h.
template <class Domain>
SearchResult<typename Domain::Action> descend(const Domain& domain, const Termination& termination,
                                              double weight = 1.0) {
  using State = typename Domain::State;
  return descend(domain, termination, [&](const State&, const State& t, double edge) {
    return edge + weight * (domain.is_goal(t) ? 0.0 : domain.heuristic(t));
  });
}

/// The pilot method over descend with `score`. `on_solution(const
/// SearchSolution&)` is called with each cheaper complete solution as it is
/// found (the first is descend's own). Its own path, like a descent's, never
/// steps to a state it went through (a completion may: it is still a walk
/// the domain allows, costed as such). Stopped by `termination`: the
/// cheapest solution so far (found unless none was complete yet).
template <class Domain, class Score, class OnSolution>
SearchResult<typename Domain::Action> pilot(const Domain& domain, const Termination& termination, Score&& score,
                                            OnSolution&& on_solution) {
  using State = typename Domain::State;
  using Action = typename Domain::Action;
  SearchResult<Action> r;
  SearchSolution<Action>& best = r.solution;
  best = descend_from(domain, domain.start(), termination, score, r.stats, r.stop);
  if (!best.found) return r;
  on_solution(best);
  std::vector<Action> prefix;
  std::vector<std::pair<std::uint64_t, State>> path;  // states the prefix went through
  State s = domain.start();
  double g = 0.0;
  while (!domain.is_goal(s)) {
    path.emplace_back(domain.hash(s), s);
    bool any = false;
    double step_total = std::numeric_limits<double>::infinity();
    State next = s;
    Action next_action{};
    double next_edge = 0.0;
    domain.successors(s, [&](const State& t, const Action& a, double edge) {
      if (r.stop != StopReason::none) return;
      if (detail::on_path(path, domain.hash(t), t)) return;
      StopReason stop = StopReason::none;
      SearchSolution<Action> tail = descend_from(domain, t, termination, score, r.stats, stop);
      if (stop != StopReason::none) r.stop = stop;
      if (!tail.found) return;
      const double total = g + edge + tail.cost;
      if (total < best.cost) {
        best.cost = total;
        best.actions = prefix;
        best.actions.push_back(a);
        best.actions.insert(best.actions.end(), tail.actions.begin(), tail.actions.end());
        on_solution(best);
      }
      if (total < step_total) {
        any = true;
        step_total = total;
        next = t;
        next_action = a;
        next_edge = edge;
      }
    });
    if (r.stop != StopReason::none || !any) break;
    prefix.push_back(next_action);
    g += next_edge;
    s = next;
  }
  r.stats.time_s = termination.elapsed_s();
  return r;
}

}  // namespace objsearch
