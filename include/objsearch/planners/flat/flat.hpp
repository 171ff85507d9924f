#pragma once
// The flat search: over the action space of any problem of the format,
// with no hierarchy: visit a key-place whose arrival reveals something, or
// pick an object (driving to its key-place first when elsewhere). The
// state is the robot's key-place, the removed objects and the revealed cell
// groups, so no assumption about containers is needed. Cho et al.'s FLAT
// baseline (flat-omega2), Lin et al.'s planner (lin) and flat-astar are
// this search with another heuristic or A* instead of ARA*.
//
// Heuristics (both admissible and consistent; docs/omega2.md):
//  - general = h_pick + L: h_pick is the Smith-rule bound of Dogar's astar
//    over every remaining object (travel free); L bounds each unrevealed
//    group's travel before its reveal: the joint travel tour (minimum
//    latency over the key-places, tour_bound.hpp) for the open groups whose
//    key-places are all still to visit, the legs into the arrivals still due
//    plus the pick-arrival pairs X for the groups behind objects, direct
//    travel for the rest. Manipulation and travel shares are sums over
//    different steps.
//  - manip = h_pick alone (Lin et al.'s heuristic ignores navigation).
#include <vector>

#include "objsearch/planners/planner.hpp"
#include "objsearch/search/arastar.hpp"

namespace objsearch::flat {

inline constexpr int kMaxObjects = 128;
inline constexpr int kMaxGroups = 64 * 30;

enum class FlatHeuristic { general, manip };

struct FlatOptions {
  bool anytime = false;  ///< ARA* instead of A*
  AraStarOptions arastar;
  FlatHeuristic heuristic = FlatHeuristic::general;
  /// The first plan's pilot budget, as omega2's (HierarchicalOptions).
  long long pilot_expansions = 200000;
};

Plan flat_search(const CompiledProblem& problem, const FlatOptions& options, const RunContext& ctx);

/// The heuristic at a state given by the removed objects, the revealed cell
/// groups (CompiledProblem order) and the key-place (the tests, and a lower
/// bound other planners report). With `stop`, its tour table fits the
/// memory limit and is left out (a weaker bound) once it says stop;
/// `threads` fill that table (the same table).
double heuristic_at(const CompiledProblem& problem, FlatHeuristic heuristic, int at, const std::vector<int>& removed,
                    const std::vector<int>& revealed_groups, const Termination* stop = nullptr, int threads = 1);

const Planner& flat_astar_planner();   ///< A*, general heuristic: optimal for every problem
const Planner& flat_omega2_planner();  ///< Cho et al.'s FLAT baseline: ARA*, general heuristic
const Planner& lin_planner();          ///< Lin et al. as in Cho et al.: ARA*, manipulation-only heuristic

}  // namespace objsearch::flat
