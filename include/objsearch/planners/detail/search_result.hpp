#pragma once
// What every search-based planner does with its search's outcome.
#include "objsearch/problem/plan.hpp"
#include "objsearch/search/stats.hpp"
#include "objsearch/search/termination.hpp"

namespace objsearch::detail {

/// The status of a search that ended without a solution.
inline Status status_without_solution(StopReason stop) {
  switch (stop) {
    case StopReason::memory: return Status::out_of_memory;
    case StopReason::cancelled: return Status::cancelled;
    case StopReason::none: return Status::infeasible;
    case StopReason::time:
    case StopReason::expansions: return Status::timeout;
  }
  return Status::timeout;
}

/// Expansions, generated nodes, stored nodes and memory into the plan.
inline void record_search_stats(Plan& plan, const SearchStats& stats) {
  plan.stats.expanded += stats.expanded;
  plan.stats.generated += stats.generated;
  plan.stats.nodes += stats.nodes;
  plan.stats.memory_bytes += stats.memory_bytes;
}

}  // namespace objsearch::detail
