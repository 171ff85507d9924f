#pragma once
// One simulated search in a scene with hidden objects or a map the world
// differs from (Dogar et al. Sec. 9, docs/execution.md): the target hides
// in a cell of the truth, a session runs on the robot's problem, and after
// each step perfect perception (HiddenWorld) says whether the target was
// seen, which hidden objects came into view and which known objects were
// seen elsewhere or not where the map has them (a pick of one fails and
// finds its place empty); each of those rebuilds the robot's problem and
// the session plans again from its state (or, with replan=false, keeps its
// plan while it is legal). In objsearch::scene.
#include <atomic>
#include <string>
#include <vector>

#include "objsearch/session/hidden_world.hpp"
#include "objsearch/session/simulate.hpp"

namespace objsearch::session {

/// One reveal or correction and the replan it caused.
struct Reveal {
  int step = 0;                      ///< steps done when it came into view
  std::vector<std::string> objects;  ///< hidden objects revealed then (ids)
  /// Known objects seen where the world has them, and known objects whose
  /// mapped place was seen empty (a moved one not yet seen is reported
  /// missing until it is).
  std::vector<std::string> moved, missing;
  /// The rest of the plan being executed (object ids, moves as key-place
  /// ids), and the plan the session went on with.
  std::vector<std::string> plan_before, plan_after;
  double rebuild_s = 0.0;   ///< the problem's rebuild (0 when an earlier run built that set)
  double planning_s = 0.0;  ///< the replan
};

struct HiddenSearch : SimulatedSearch {
  std::vector<std::string> first_plan;  ///< the initial plan, as ids
  std::vector<Reveal> reveals;
};

/// The corrections of the map the camera makes where the robot starts
/// (world entries in view there), in the world's order.
std::vector<geometry::ObjectCorrection> start_corrections(const HiddenWorld& world);
/// The initial plan's problem: world.known() of the objects in view at the
/// start and start_corrections().
const Problem& start_problem(HiddenWorld& world);

/// Runs a session from `initial` (a plan of start_problem(world)) with the
/// target in truth cell `target_cell`. Error for a cell out of range.
HiddenSearch simulate_hidden_search(HiddenWorld& world, const Plan& initial, int target_cell,
                                    const SessionOptions& session, const SimulationOptions& options = {},
                                    std::uint64_t sample = 0, const std::atomic<bool>* cancel = nullptr);

}  // namespace objsearch::session
