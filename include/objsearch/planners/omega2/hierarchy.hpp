#pragma once
// Omega^2's decomposition (Cho et al. Sec. IV): containers with their own
// removal plans, and open volume ("navigation groups") seen on arrival at
// key-places. Valid when containers are independent, or tied together only
// within container groups (several container key-places whose objects,
// occluders and blockers interlock; docs/omega2.md); check_assumptions()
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
  /// One key-place per container broken in ways the hierarchy handles, by
  /// searching a container group object by object (same line format).
  std::vector<std::string> grouped;
  bool hold() const { return broken.empty(); }
  /// Also one key-place per container (Dogar's baselines need it).
  bool independent() const { return broken.empty() && grouped.empty(); }
  std::string summary() const;          ///< `broken`, one line after another
  std::string grouped_summary() const;  ///< `grouped`, likewise
};

/// Rules whose break the hierarchy handles (into `grouped`): they tie
/// container key-places into container groups, each searched as one
/// container object by object:
/// - every cell hidden behind objects is seen only from one container's
///   key-place, behind objects of that container ("cell seen from two
///   key-places", "occluder from another container");
/// - no object is blocked by an object of another container
///   ("blocking across containers");
/// - a cell seen openly somewhere is seen openly everywhere it is seen,
///   broken with every open view at a container ("cell open from one
///   container, occluded from another": the open view joins the group).
/// Rules whose break sends the problem to the flat search (into `broken`):
/// - views at viewpoints (and the start) have no occluders ("occluded
///   viewpoint view"); a cell seen openly from a viewpoint (or the start)
///   is not also seen behind objects ("cell both open and occluded");
/// - at most kMaxKeyplaces key-places ("too many key-places");
/// - a container group of several key-places has at most
///   kMaxGroupObjects objects and kMaxGroupStates states ("container group
///   too large").
Assumptions check_assumptions(const CompiledProblem& problem);

/// Container groups: the connected components of container key-places
/// linked by a cell hidden behind objects (its views' key-places, open
/// ones at containers included, and its occluders' key-places) or by
/// blocking. Per key-place, its group (-1:
/// no object and no hidden cell there); groups in order of their lowest
/// key-place, each listing its key-places in increasing order.
struct ContainerGroups {
  std::vector<int> of_keyplace;
  std::vector<std::vector<int>> keyplaces;
};
ContainerGroups container_groups(const CompiledProblem& problem);

struct ContainerPlan {
  int keyplace = -1;            ///< its (first) key-place
  std::vector<int> keyplaces;   ///< all of them: several for a container group
  std::vector<int> object_keyplace;              ///< per local object: where it is picked
  std::vector<std::vector<int>> view_keyplace;   ///< per local group, per view: where it is seen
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
  /// A container group over several key-places: always searched object by
  /// object, with no plan of its own (`objects` empty), and a cell is
  /// revealed only with the robot at one of its views' key-places.
  bool multi_keyplace() const { return keyplaces.size() > 1; }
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
/// A container group of several key-places: at most this many objects, and
/// at most this many exact local states (removed set and revealed cells,
/// which depend on where the robot stood; the search state keeps the index
/// in two bytes).
inline constexpr int kMaxGroupObjects = 12;
inline constexpr int kMaxGroupStates = 1 << 16;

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
/// kMaxByObjectContainer objects are marked `by_object` as `exact` says;
/// container groups of several key-places always are.
Hierarchy build_hierarchy(const CompiledProblem& problem, const dogar::AStarOptions& options,
                          const Termination& termination, ExactContainers exact = ExactContainers::none);

}  // namespace objsearch::omega2
