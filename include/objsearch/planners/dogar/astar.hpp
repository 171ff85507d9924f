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
#include "objsearch/planners/planner.hpp"
#include "objsearch/search/stats.hpp"

namespace objsearch::dogar {

enum class Heuristic { dogar, smith };

struct AStarOptions {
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

Arrangement solve_subproblem(const SubProblem& sub, const AStarOptions& options, const Termination& termination);

/// The heuristic value at a removed set (exposed for the admissibility and
/// consistency tests).
double heuristic_value(const SubProblem& sub, Heuristic heuristic, Mask removed);

/// The heuristic and pruning parameters, shared with connected-components
/// (which runs this A* on each component). `access` maps the planner's
/// options to its AStarOptions.
template <class Options, class Access>
void declare_astar_parameters(ParameterSet<Options>& params, Access access) {
  params
      .choice(
          "heuristic", [access](Options& o) -> Heuristic& { return access(o).heuristic; },
          std::vector<std::pair<std::string, Heuristic>>{{"smith", Heuristic::smith}, {"dogar", Heuristic::dogar}},
          "'smith' (tighter, consistent) or 'dogar' (Sec. 4.2)")
      .boolean(
          "prune_irrelevant", [access](Options& o) -> bool& { return access(o).prune_irrelevant; },
          "never pick objects that hide and block nothing still needed");
}

Plan astar(const CompiledProblem& problem, const AStarOptions& options, const RunContext& ctx);
const Planner& astar_planner();

}  // namespace objsearch::dogar
