#pragma once
// Omega^2-A* and Omega^2-ARA* (Cho et al. Sec. IV): a search whose actions
// are key-places (visit a viewpoint; go to a container and take the next
// object of its plan) with h = h_nav + h_manip.
#include <functional>
#include <memory>

#include "objsearch/planners/omega2/model.hpp"
#include "objsearch/problem/plan.hpp"
#include "objsearch/search/arastar.hpp"

namespace objsearch::omega2 {

using objsearch::Improvement;
using ImprovementCallback = std::function<void(const Improvement&)>;

enum class NavBound {
  paper,  ///< Sec. IV-B: each unrevealed weight x direct travel to its nearest revealing key-place
  tight,  ///< also a lower bound on the latency of the tour (see docs/omega2.md); never below paper
};

struct HierarchicalSettings {
  bool anytime = false;  ///< ARA* instead of A*
  AraStarSettings arastar;
  NavBound nav = NavBound::tight;
  /// Take a container's plan a whole Sidney block at a time (a dominance:
  /// an optimal plan never leaves a container inside a block).
  bool whole_blocks = true;
  /// At a container whose next block is at least as fast (revealed weight
  /// per second) as anything a detour could achieve, take it (a dominance).
  bool stay_dominance = true;
  /// Largest tour table (2^n x n entries): above it the tables keep the
  /// heaviest n key-places and leave the rest to direct travel.
  int max_tour_keyplaces = 20;
  /// Which containers (of up to kMaxFlatObjects objects) are searched
  /// object by object instead of along their own plan (docs/omega2.md).
  /// `alternatives` (the default): those whose own best order may not be
  /// the best inside a whole plan (an object with alternative grasps, a cell
  /// with alternative views). `all`: every one; then the search covers
  /// every plan and a finished A* is optimal (status optimal), at a price
  /// where containers are big and alternative-free. `none`: the paper's
  /// hierarchy.
  FlatContainers exact_containers = FlatContainers::alternatives;
  dogar::AStarSettings intra;  ///< for each container's plan
};

/// The heuristic at the start state and along a path: exposed for the tests.
struct HierarchicalProbe {
  struct State {
    int at;
    std::uint64_t done;             ///< key-places with all open volume seen
    std::vector<int> progress;      ///< per container: steps taken
  };
  double heuristic(const State& s) const;
  /// Successors with their edge costs (same order as the search).
  std::vector<std::pair<State, double>> successors(const State& s) const;
  State start() const;
  bool is_goal(const State& s) const;
  std::shared_ptr<void> impl;
};
HierarchicalProbe make_probe(const Problem& problem, const HierarchicalSettings& settings);

Plan hierarchical_plan(const Problem& problem, const CompiledProblem& cp, const HierarchicalSettings& settings,
                       const Termination& termination, const ImprovementCallback& on_improvement);

}  // namespace objsearch::omega2
