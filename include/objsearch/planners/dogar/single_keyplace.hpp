#pragma once
// Dogar et al.'s problem: one key-place, objects removed one at a time.
// A SubProblem is a set of at most 64 objects (local indices, bit masks) and
// the cell groups that only they occlude: the whole scene, or one connected
// component of its constraint graph.
#include <cstdint>
#include <string>
#include <vector>

#include "objsearch/problem/compiled.hpp"
#include "objsearch/problem/plan.hpp"
#include "objsearch/problem/problem.hpp"
#include "objsearch/run_context.hpp"

namespace objsearch::dogar {

using Mask = std::uint64_t;
inline Mask bit(int i) { return Mask{1} << i; }

struct LocalGrasp {
  double time = 0.0;
  Mask blocked_by = 0;
};

struct LocalGroup {
  double weight = 0.0;
  std::vector<Mask> views;  ///< revealed once the removed set covers any of them
  Mask objects = 0;         ///< union of the views
};

struct SubProblem {
  std::vector<int> objects;                     ///< local -> global object index
  std::vector<std::vector<LocalGrasp>> grasps;  ///< per object, shortest first
  std::vector<double> min_time;
  std::vector<LocalGroup> groups;
  std::vector<std::vector<int>> groups_of;  ///< per object: groups whose views name it
  double weight = 0.0;

  int size() const { return static_cast<int>(objects.size()); }
  Mask all() const { return size() == 64 ? ~Mask{0} : bit(size()) - 1; }
  /// Shortest free grasp once `removed` are gone; negative when blocked.
  double pick_time(int o, Mask removed) const;
  bool revealed(int group, Mask removed) const;
  /// Weight newly revealed by removing `o` after `removed`.
  double gain(int o, Mask removed) const;
  /// Objects still worth picking: occluders of unrevealed groups and,
  /// transitively, objects blocking any grasp of one. Picking any other
  /// object only adds cost, so no optimal plan does.
  Mask relevant(Mask removed) const;
};

/// Throws Error unless the problem has one key-place. (plan() checks it
/// first, with the list of planners that take the problem.)
void require_single_keyplace(const CompiledProblem& problem, const std::string& planner);

/// For planners that build a removal order one pick at a time: true, with
/// the plan emptied and its status and stop reason set, once the run's
/// termination says stop.
bool stop_requested(Plan& plan, const RunContext& ctx);

/// The given global objects and groups (every occluder and blocker of them
/// among the objects); throws Error past 64 objects.
SubProblem make_subproblem(const CompiledProblem& cp, const std::vector<int>& objects,
                           const std::vector<int>& groups, const std::string& planner);

/// All objects and groups; throws Error past 64 objects.
SubProblem whole_problem(const CompiledProblem& cp, const std::string& planner);

/// The constraint graph links two objects when one blocks a grasp of the
/// other or both appear in the views of one cell group (a joint occlusion,
/// or alternative views). Its connected components, each with its groups,
/// in order of their smallest object index; objects that occlude nothing and
/// block nothing relevant are left out. Throws Error past 64 objects in one.
std::vector<SubProblem> connected_components(const CompiledProblem& cp, const std::string& planner);

}  // namespace objsearch::dogar
