#pragma once
// Dogar et al. Section 4: A* over the sets of removed objects.
//
// Edge cost (per-step form of the paper's): removing o from S costs
// (unrevealed weight at S) x (pick time of o at S). Two admissible
// heuristics:
//  - dogar: Section 4.2, unrevealed weight x the shortest pick time among
//    the remaining objects;
//  - smith (default): each unrevealed single-view group's weight is put on
//    one of its remaining occluders (the first in a fixed rank order); the
//    objects, as jobs with their shortest grasp time and that weight, are
//    ordered by Smith's rule, the optimal order for the relaxed problem
//    without blocking and joint occlusion; groups with several views add
//    weight x the shortest pick among their objects. It dominates dogar and
//    is consistent (docs/planners.md has the proof; tests check it).
#include <vector>

#include "objsearch/planners/dogar/single_keyplace.hpp"
#include "objsearch/problem/plan.hpp"
#include "objsearch/search/stats.hpp"
#include "objsearch/search/termination.hpp"

namespace objsearch::dogar {

enum class Heuristic { dogar, smith };
Heuristic heuristic_from_string(const std::string& name);  ///< throws Error

struct AStarSettings {
  Heuristic heuristic = Heuristic::smith;
  /// Skip picks of objects that neither occlude an unrevealed cell nor block
  /// such an object (never part of an optimal plan). Off for a faithful port.
  bool prune_irrelevant = true;
  double weight = 1.0;  ///< > 1: weighted A*, cost within weight x optimum
};

/// An optimal (or, on a stop, best found) removal order of a sub-problem.
struct Arrangement {
  std::vector<int> order;  ///< local object indices
  double cost = 0.0;
  double lower_bound = 0.0;
  bool found = false;
  StopReason stop = StopReason::none;
  SearchStats stats;
};

Arrangement solve_subproblem(const SubProblem& sub, const AStarSettings& settings,
                             const Termination& termination);

/// The heuristic value at a removed set (exposed for the admissibility and
/// consistency tests).
double heuristic_value(const SubProblem& sub, Heuristic heuristic, Mask removed);

Plan astar(const Problem& problem, const CompiledProblem& cp, const AStarSettings& settings,
           const Termination& termination);

}  // namespace objsearch::dogar
