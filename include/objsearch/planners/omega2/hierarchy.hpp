#pragma once
// Omega^2's decomposition (Cho et al. Sec. IV): containers with their own
// removal plans, and open volume ("navigation groups") seen on arrival at
// key-places. Valid when containers are independent; check_assumptions()
// says which assumption a problem breaks.
#include <cstdint>
#include <string>
#include <vector>

#include "objsearch/planners/dogar/astar.hpp"
#include "objsearch/problem/compiled.hpp"
#include "objsearch/search/termination.hpp"

namespace objsearch::omega2 {

inline constexpr int kMaxKeyplaces = 64;
inline constexpr int kMaxContainers = 22;

/// The assumptions under which the hierarchy is exact.
struct Assumptions {
  std::vector<std::string> broken;  ///< one line each: which rule, where
  bool hold() const { return broken.empty(); }
  std::string summary() const;
};

/// - every cell hidden behind objects is seen only from one container's
///   key-place, behind objects of that container ("cell seen from two
///   key-places", "occluder from another container");
/// - views at viewpoints (and the start) have no occluders ("occluded
///   viewpoint view"); a cell seen openly somewhere is seen openly
///   everywhere it is seen ("cell both open and occluded");
/// - no object is blocked by an object of another container
///   ("blocking across containers").
Assumptions check_assumptions(const CompiledProblem& problem);

struct ContainerPlan {
  int keyplace = -1;
  std::vector<int> objects;  ///< global object indices, in plan order
  std::vector<double> time;  ///< pick time of each step
  std::vector<double> gain;  ///< container weight revealed by each step
  double weight = 0.0;       ///< container weight (cells behind its objects)
  bool optimal = true;       ///< the container's A* finished
  /// Searched object by object instead of along `objects` (alternative
  /// grasps or views make the best order depend on what else waits;
  /// docs/omega2.md).
  bool by_object = false;
  dogar::SubProblem sub;  ///< the container's objects and groups (local bits)
};

struct NavGroup {
  double weight = 0.0;
  std::uint64_t keyplaces = 0;  ///< revealed on arrival at any of these
};

struct Hierarchy {
  int num_keyplaces = 0;
  int start = 0;
  std::vector<std::vector<double>> travel;
  std::vector<ContainerPlan> containers;  ///< those with cells to reveal
  std::vector<NavGroup> nav;
  double total_weight = 0.0;
  long long intra_expansions = 0;
};

/// At most this many objects in a container searched object by object (the
/// search state keeps its removed set in a byte).
inline constexpr int kMaxByObjectContainer = 8;

/// Which containers are searched object by object (the setting
/// exact_containers).
enum class ExactContainers {
  none,          ///< the paper's hierarchy: every container along its own plan
  alternatives,  ///< those with alternative grasps or views
  all,           ///< every one: then the search is over the whole space
};

/// Whether a container's own optimal order may not be the best inside a
/// whole plan: an object with two grasps or a cell with two views.
bool has_alternatives(const dogar::SubProblem& sub);

/// Requires the assumptions to hold; each container's plan is optimal for
/// that container alone (Dogar's astar). Containers of at most
/// kMaxByObjectContainer objects are marked `by_object` as `exact` says.
Hierarchy build_hierarchy(const CompiledProblem& problem, const dogar::AStarOptions& options,
                          const Termination& termination, ExactContainers exact = ExactContainers::none);

}  // namespace objsearch::omega2
