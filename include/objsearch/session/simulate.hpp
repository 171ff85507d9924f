#pragma once
// A simulator at the problem level (docs/execution.md): the target hides in
// a given cell, a SearchSession runs with perfect perception from the
// problem's views (a cell is seen the moment the robot stands at one of its
// views' key-places with that view's occluders removed), and picks may fail
// at random. What it reports is what a robot's run would: the time until
// the target was seen, the steps, the replans and the planning time.
#include <atomic>
#include <cstdint>

#include "objsearch/problem/plan.hpp"
#include "objsearch/problem/problem.hpp"
#include "objsearch/session/search_session.hpp"

namespace objsearch::session {

struct SimulationOptions {
  /// Probability that a pick fails (the object stays, the time is spent).
  double pick_failure = 0.0;
  /// Seeds the pick failures: run `sample` draws from stream_seed(seed, sample).
  std::uint64_t seed = 1;
  /// A run still searching after this many steps is an error (a planner
  /// that never finishes, or failures with probability near 1).
  int max_steps = 1000000;
};

/// One simulated search.
struct SimulatedSearch {
  int target_cell = -1;
  bool found = false;         ///< false only for a target cell no plan can see
  double time_to_find = 0.0;  ///< seconds until the target was seen (elapsed at the end when not found)
  int steps = 0;              ///< steps done, failed picks included
  int pick_failures = 0;
  int replans = 0;            ///< plans made after the initial one
  double planning_time_s = 0.0;  ///< of the replans (the initial plan is the caller's)
};

/// Runs a session on `problem` from `initial` (a plan of it) with the target
/// in `target_cell`. With `motions` (a build's) and a `placer`, each pick
/// with a planned placement gets the placer's place and its time
/// (explored_placer: a place creates no relation, so the problem's views
/// stay the world's). Error for a cell index out of range or a bad option.
SimulatedSearch simulate_search(const Problem& problem, const Plan& initial, int target_cell,
                                const SessionOptions& session, const SimulationOptions& options = {},
                                std::uint64_t sample = 0, const std::atomic<bool>* cancel = nullptr,
                                const StepMotions& motions = {}, const Placer& placer = {});

/// The expected time of `initial` when `placer` chooses the places (each
/// pick's time less its planned placement's, plus the chosen one's): a
/// session runs the plan to its end with the target nowhere (no pick
/// fails, so no run departs from it), and the plan is evaluated on the
/// problem with those pick times. Without a placer: the plan's own.
double expected_time_with_placer(const Problem& problem, const Plan& initial, const StepMotions& motions,
                                 const Placer& placer);

/// Is `cell` visible from key-place `at` with `removed` gone (perfect
/// perception from the problem's views)?
bool cell_visible(const Problem& problem, int cell, int at, const std::vector<bool>& removed);

}  // namespace objsearch::session
