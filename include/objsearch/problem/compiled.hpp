#pragma once
// The problem as planners see it: cells with the same views merged into
// weighted groups once, at load, and occluder and blocker sets as bitsets.
#include <vector>

#include "objsearch/problem/bitset.hpp"
#include "objsearch/problem/problem.hpp"

namespace objsearch {

struct GroupView {
  int keyplace = -1;
  Bitset occluders;
};

/// Cells that are revealed at exactly the same moments in every plan.
struct CellGroup {
  double weight = 0.0;
  /// Normalised: occluders sorted, duplicate views dropped, and a view dropped
  /// when another view at the same key-place needs a subset of its occluders
  /// (that view is always revealed no later).
  std::vector<GroupView> views;
  std::vector<int> cells;  ///< the merged cells, in file order
};

struct CompiledGrasp {
  double time = 0.0;
  Bitset blocked_by;
};

struct CompiledObject {
  int keyplace = -1;
  std::vector<CompiledGrasp> grasps;  ///< sorted by time, so the first free one is the shortest
  double min_time = 0.0;
};

/// Refers to the Problem it was compiled from, which must outlive it.
struct CompiledProblem {
  int num_objects = 0;
  int num_keyplaces = 0;
  int start = 0;
  double total_weight = 0.0;
  std::vector<std::vector<double>> travel_time;
  std::vector<CompiledObject> objects;
  std::vector<CellGroup> groups;  ///< in order of their first cell

  /// The duration of picking `o` once `removed` are gone: the shortest free
  /// grasp, or a negative number when every grasp is blocked.
  double pick_time(int o, const Bitset& removed) const;
  /// The problem as written: ids for messages, raw cells for the referee.
  const Problem& problem() const { return *source; }

  const Problem* source = nullptr;
};

/// Expects a valid problem (see validate()).
CompiledProblem compile(const Problem& problem);

}  // namespace objsearch
