#pragma once
// A walk over Omega^2's search space for the heuristic tests: states in a
// plain form (key-place, done set, progress per container), successors with
// their edge costs, the heuristic. Built on the planner's own internal
// domain (cpp/planners/omega2/domain.hpp), so it checks what the search uses.
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "objsearch/planners/omega2/hierarchical.hpp"
#include "planners/omega2/domain.hpp"

namespace objsearch::testing {

class HierarchicalProbe {
 public:
  struct State {
    int at;
    std::uint64_t done;         ///< key-places with all open volume seen
    std::vector<int> progress;  ///< per container: steps taken, or its by-object state
  };

  /// The bound as the planner sets it up (its joint tour, the terms its
  /// probe keeps), or with `terms` (bits of HierarchyBounds::terms) when
  /// not 0: those terms alone.
  HierarchicalProbe(const Problem& problem, const omega2::HierarchicalOptions& o, std::uint32_t terms = 0)
      : problem_(problem), cp_(compile(problem_)) {
    const omega2::Assumptions a = omega2::check_assumptions(cp_);
    if (!a.hold()) throw Error("Omega^2 probe: assumptions broken: " + a.summary());
    h_ = omega2::build_hierarchy(cp_, o.intra, Termination{}, o.exact_containers);
    bounds_ = std::make_unique<omega2::detail::HierarchyBounds>(h_, o.nav, o.max_tour_keyplaces, nullptr, o.arrival_bound,
                                                                 o.whole_blocks ? o.pattern_bound : 0, o.joint_tour,
                                                                 o.pattern_outside);
    domain_ = std::make_unique<omega2::detail::HierarchicalDomain>(*bounds_, o.whole_blocks, o.stay_dominance);
    if (terms) bounds_->set_terms(terms);
    else if (o.nav == omega2::NavBound::tight && o.term_probe > 0)
      bounds_->set_terms(omega2::detail::select_terms(*bounds_, *domain_, o.term_probe, Termination{}));
  }
  const omega2::detail::HierarchyBounds& bounds() const { return *bounds_; }

  double heuristic(const State& s) const { return domain_->heuristic(packed(s)); }
  /// The cheap part lazy evaluation keys new states by.
  double cheap_heuristic(const State& s) const { return domain_->cheap_heuristic(packed(s)); }
  bool is_goal(const State& s) const { return domain_->is_goal(packed(s)); }
  State start() const { return plain(domain_->start()); }
  /// Successors with their edge costs, in the search's order.
  std::vector<std::pair<State, double>> successors(const State& s) const {
    std::vector<std::pair<State, double>> out;
    domain_->successors(packed(s), [&](const omega2::detail::HState& t, const omega2::detail::HAction&, double cost) {
      out.emplace_back(plain(t), cost);
    });
    return out;
  }

 private:
  omega2::detail::HState packed(const State& s) const {
    omega2::detail::HState t;
    std::memset(&t, 0, sizeof t);
    t.at = static_cast<std::uint8_t>(s.at);
    t.done = s.done;
    for (std::size_t c = 0; c < s.progress.size(); ++c) domain_->set_progress(t, c, s.progress[c]);
    t.unrevealed = domain_->unrevealed(t);
    return t;
  }
  State plain(const omega2::detail::HState& s) const {
    State t{s.at, s.done, {}};
    for (std::size_t c = 0; c < h_.containers.size(); ++c) t.progress.push_back(domain_->progress(s, c));
    return t;
  }

  Problem problem_;
  CompiledProblem cp_;
  omega2::Hierarchy h_;
  std::unique_ptr<omega2::detail::HierarchyBounds> bounds_;
  std::unique_ptr<omega2::detail::HierarchicalDomain> domain_;
};

/// What check_heuristic_everywhere walked.
struct HeuristicWalk {
  long long states = 0, edges = 0;
  double optimum = 0;  ///< exact cost-to-go of the space at its start
};

/// The heuristic is admissible at every reachable state (against the exact
/// cost-to-go of the space, by memoised recursion) and consistent along
/// every edge; REQUIREs both.
inline HeuristicWalk check_heuristic_everywhere(const Problem& p, const omega2::HierarchicalOptions& o,
                                                std::uint32_t terms = 0) {
  const HierarchicalProbe probe(p, o, terms);
  using State = HierarchicalProbe::State;
  auto key = [](const State& st) {
    std::string k = std::to_string(st.at) + ":" + std::to_string(st.done);
    for (int x : st.progress) k += "," + std::to_string(x);
    return k;
  };
  std::map<std::string, double> memo;
  std::function<double(const State&)> solve = [&](const State& st) -> double {
    if (probe.is_goal(st)) return 0.0;
    auto it = memo.find(key(st));
    if (it != memo.end()) return it->second;
    double best = INFINITY;
    for (const auto& [t, c] : probe.successors(st)) best = std::min(best, c + solve(t));
    memo[key(st)] = best;
    return best;
  };
  HeuristicWalk walk;
  walk.optimum = solve(probe.start());
  std::vector<State> stack = {probe.start()};
  std::map<std::string, bool> seen;
  while (!stack.empty()) {
    State st = stack.back();
    stack.pop_back();
    if (seen[key(st)]) continue;
    seen[key(st)] = true;
    const double h = probe.heuristic(st), hstar = solve(st);
    ++walk.states;
    // (Messages built only on a failure: the walk passes millions of edges.)
    if (!(h <= hstar * (1 + 1e-9) + 1e-9)) FAIL("inadmissible at " << key(st) << ": h " << h << " > h* " << hstar);
    // Lazy evaluation's key: never above the bound it stands in for.
    if (const double cheap = probe.cheap_heuristic(st); !(cheap <= h * (1 + 1e-12) + 1e-12))
      FAIL("the cheap bound above the bound at " << key(st) << ": " << cheap << " > " << h);
    if (probe.is_goal(st)) continue;
    for (const auto& [t, c] : probe.successors(st)) {
      ++walk.edges;
      const double ht = probe.heuristic(t);
      if (!(h <= c + ht + 1e-9 * (1 + h)))
        FAIL("inconsistent from " << key(st) << " (h " << h << ") to " << key(t) << " (cost " << c << ", h " << ht << ")");
      stack.push_back(t);
    }
  }
  return walk;
}

}  // namespace objsearch::testing
