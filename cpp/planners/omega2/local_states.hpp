#pragma once
// The exact states of a container group of several key-places, searched
// object by object: which objects are gone and which of its cells are
// seen. With one key-place a cell is seen the moment its occluders are
// gone; with several, only once the robot also stands at that view's
// key-place, so the seen cells depend on where the robot has been and are
// kept beside the removed set. Internal to Omega^2.
#include <cstdint>
#include <vector>

#include "objsearch/planners/omega2/hierarchy.hpp"

namespace objsearch::omega2::detail {

struct LocalStates {
  std::vector<dogar::Mask> removed;      ///< per state: objects gone
  std::vector<std::uint64_t> seen;       ///< per state: local groups revealed
  /// [state * objects + o]: the state once o is picked (the robot at o's
  /// key-place); -1 when o is blocked or not worth picking.
  std::vector<std::int32_t> after_pick;
  /// [state * key-places + slot]: the state once the robot arrives at the
  /// group's key-place `slot` (an index into ContainerPlan::keyplaces).
  std::vector<std::int32_t> after_arrival;
  bool complete = true;  ///< false: more than the cap (then the tables are partial)
  int size() const { return static_cast<int>(removed.size()); }
};

/// The states reachable from nothing removed and nothing seen, at most
/// `cap` of them. Before a pick only a cell's open view (a view with no
/// occluders, at one of the group's key-places) is clear; the search's start
/// is the start key-place's arrival from state 0. Requires at most 64 local
/// groups.
LocalStates local_states(const ContainerPlan& plan, int cap);

/// Objects still worth picking with `removed` gone and the local groups in
/// `unseen` not revealed: the occluders of those groups' views and,
/// transitively, whatever blocks a grasp of one (SubProblem::relevant with
/// the seen cells given rather than derived from the removed set).
dogar::Mask worth_picking(const dogar::SubProblem& sub, dogar::Mask removed, std::uint64_t unseen);

}  // namespace objsearch::omega2::detail
