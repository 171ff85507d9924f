#pragma once
// Omega^2-A* and Omega^2-ARA* (Cho et al. Sec. IV): a search whose actions
// are key-places (visit a viewpoint; go to a container and take the next
// object of its plan) with h = h_nav + h_manip. Containers spread over
// several key-places are planned as container groups (hierarchy.hpp). When
// the problem breaks the hierarchy's other assumptions (check_assumptions),
// the planner hands it to the flat search (flat-astar, or flat-omega2 when
// anytime) and says so in Plan::fallback.
#include "objsearch/planners/omega2/hierarchy.hpp"
#include "objsearch/planners/planner.hpp"
#include "objsearch/search/arastar.hpp"

namespace objsearch::omega2 {

enum class NavBound {
  paper,  ///< Sec. IV-B: each unrevealed weight x direct travel to its nearest revealing key-place
  tight,  ///< also a lower bound on the latency of the tour (see docs/omega2.md); never below paper
};

/// Whether the tight bound builds its joint tour table (docs/omega2.md,
/// "Which terms the search evaluates").
enum class JointTour {
  automatic,  ///< when the open weight seen from containers' key-places is at least 1% of all the weight
  on,
  off,
};

struct HierarchicalOptions {
  bool anytime = false;  ///< ARA* instead of A*
  AraStarOptions arastar;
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
  /// With the tight bound, also the first-arrival bound (docs/omega2.md,
  /// "A"): container weight waits for the travel to its key-place's first
  /// arrival, bounded over every order of arrivals. False: the bound of
  /// before (kept to measure the difference in the same process).
  bool arrival_bound = true;
  /// With the first-arrival bound, also the pattern bound (docs/omega2.md,
  /// "P"): the heaviest chain containers solved exactly, travel and
  /// manipulation together, in a table of at most 2^pattern_bound values
  /// (8 bytes each) built once per problem. 0: off.
  int pattern_bound = 24;
  /// The joint tour's table (2^n x n entries, n up to max_tour_keyplaces):
  /// `automatic` builds it only where open weight at the containers'
  /// key-places is worth it (docs/omega2.md).
  JointTour joint_tour = JointTour::automatic;
  /// With the pattern bound, also its coupling with the first arrival at
  /// the containers outside P (docs/omega2.md, "P with the first outside
  /// arrival"): a second table as large as P's. Off by default for
  /// omega2-arastar (its preset), whose users want a plan within a second.
  bool pattern_outside = true;
  /// With the pattern bound, also a second pattern Q over the chain
  /// containers P leaves out, added to P's (docs/omega2.md, "P and Q"): a
  /// table of at most a quarter of P's size.
  bool pattern_second = true;
  /// With the pattern bound, also this many tables without P's 1, 2, ...
  /// heaviest containers (docs/omega2.md, "P after its heaviest
  /// containers"); 0: none.
  int pattern_later = 3;
  /// Lazy evaluation of the tight bound (best_first.hpp, docs/omega2.md):
  /// a generated state is keyed by the cheap part of the bound (h_manip +
  /// A and P's first variant) and the rest is computed once it reaches the
  /// top of OPEN. The same expansions, fewer evaluations. Off in
  /// omega2-arastar's preset: its proven bound is read off OPEN, where the
  /// cheap keys are lower.
  bool lazy_heuristic = true;
  /// omega2-astar: before A*, ARA* on the same tables for at most this many
  /// expansions, for an incumbent cheaper than the first plan; A* then
  /// stores only states that can beat it (docs/omega2.md, "The incumbent").
  /// 0: the first plan alone.
  long long incumbent_expansions = 1000;
  /// omega2-astar: A*'s threads (best_first.hpp's parallel rounds, at most
  /// 2): 0 the run context's (every core by default), 1 one thread. The
  /// same cost and proof; the rounds start after `parallel_after`
  /// expansions (small searches stay on one thread).
  int search_threads = 0;
  long long parallel_after = 2000;
  /// Before the search, a probe of this many A* expansions evaluates every
  /// term of the tight bound; the search then leaves out the two
  /// relaxations R + L + M + X where the probe found them above the other
  /// terms nowhere (any subset of the terms is admissible and consistent;
  /// docs/omega2.md). 0: every term.
  int term_probe = 100;
  /// The first plan: a greedy descent by revealed weight per second, made
  /// better by the pilot method (descent.hpp) for at most this many
  /// expansions of its descents; 0: the descent alone. The searches look
  /// only for plans cheaper than it, and it is the plan returned when they
  /// find none before they stop.
  long long pilot_expansions = 200000;
  /// Which containers (of up to kMaxByObjectContainer objects) are searched
  /// object by object instead of along their own plan (docs/omega2.md).
  /// `alternatives` (the default): those whose own best order may not be
  /// the best inside a whole plan (an object with alternative grasps, a cell
  /// with alternative views). `all`: every one; then the search covers
  /// every plan and a finished A* is optimal (status optimal), at a price
  /// where containers are big and alternative-free. `none`: the paper's
  /// hierarchy. A container group over several key-places is searched
  /// object by object whatever this says (it has no order of its own).
  ExactContainers exact_containers = ExactContainers::alternatives;
  dogar::AStarOptions intra;  ///< for each container's plan
};

Plan hierarchical_plan(const CompiledProblem& problem, const HierarchicalOptions& options, const RunContext& ctx);

const Planner& omega2_astar_planner();
const Planner& omega2_arastar_planner();

}  // namespace objsearch::omega2
