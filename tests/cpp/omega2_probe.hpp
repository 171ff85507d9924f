#pragma once
// A walk over Omega^2's search space for the heuristic tests: states in a
// plain form (key-place, done set, progress per container), successors with
// their edge costs, the heuristic. Built on the planner's own internal
// domain (cpp/planners/omega2/domain.hpp), so it checks what the search uses.
#include <memory>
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
    std::vector<int> progress;  ///< per container: steps taken
  };

  HierarchicalProbe(const Problem& problem, const omega2::HierarchicalOptions& o)
      : problem_(problem), cp_(compile(problem_)) {
    const omega2::Assumptions a = omega2::check_assumptions(cp_);
    if (!a.hold()) throw Error("Omega^2 probe: assumptions broken: " + a.summary());
    h_ = omega2::build_hierarchy(cp_, o.intra, Termination{}, o.exact_containers);
    bounds_ = std::make_unique<omega2::detail::HierarchyBounds>(h_, o.nav, o.max_tour_keyplaces);
    domain_ = std::make_unique<omega2::detail::HierarchicalDomain>(*bounds_, o.whole_blocks, o.stay_dominance);
  }

  double heuristic(const State& s) const { return domain_->heuristic(packed(s)); }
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
    for (std::size_t c = 0; c < s.progress.size(); ++c) t.progress[c] = static_cast<std::uint8_t>(s.progress[c]);
    t.unrevealed = domain_->unrevealed(t);
    return t;
  }
  State plain(const omega2::detail::HState& s) const {
    State t{s.at, s.done, {}};
    for (std::size_t c = 0; c < h_.containers.size(); ++c) t.progress.push_back(s.progress[c]);
    return t;
  }

  Problem problem_;
  CompiledProblem cp_;
  omega2::Hierarchy h_;
  std::unique_ptr<omega2::detail::HierarchyBounds> bounds_;
  std::unique_ptr<omega2::detail::HierarchicalDomain> domain_;
};

}  // namespace objsearch::testing
