#pragma once
// Search over the flat action space of any problem of the format: visit a
// key-place whose arrival reveals something, or pick an object (driving to
// its key-place first when elsewhere). The state is the robot's key-place,
// the removed objects and the revealed cell groups, so no assumption about
// containers is needed.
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
#include <functional>

#include "objsearch/planners/omega2/hierarchical.hpp"
#include "objsearch/problem/compiled.hpp"
#include "objsearch/problem/plan.hpp"
#include "objsearch/search/arastar.hpp"

namespace objsearch::flat {

inline constexpr int kMaxObjects = 128;
inline constexpr int kMaxGroups = 64 * 30;

enum class FlatHeuristic { general, manip };

struct FlatSettings {
  bool anytime = false;  ///< ARA* instead of A*
  AraStarSettings arastar;
  FlatHeuristic heuristic = FlatHeuristic::general;
  std::string planner = "flat-astar";  ///< for messages
};

Plan flat_plan(const Problem& problem, const CompiledProblem& cp, const FlatSettings& settings,
               const Termination& termination, const omega2::ImprovementCallback& on_improvement);

/// The heuristic at a state given by the removed objects, the revealed cell
/// groups (CompiledProblem order) and the key-place (the tests, and a lower
/// bound for other planners' results).
double flat_heuristic(const Problem& problem, FlatHeuristic heuristic, int at, const std::vector<int>& removed,
                      const std::vector<int>& revealed_groups);
/// The same on an already compiled problem (compiling a home's cells again
/// costs as much as the search).
double flat_heuristic(const CompiledProblem& cp, FlatHeuristic heuristic, int at, const std::vector<int>& removed,
                      const std::vector<int>& revealed_groups);

}  // namespace objsearch::flat
