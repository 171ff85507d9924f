// The problem-level simulator.
#include "objsearch/session/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "objsearch/error.hpp"
#include "objsearch/problem/evaluate.hpp"
#include "objsearch/random.hpp"

namespace objsearch::session {

bool cell_visible(const Problem& problem, int cell, int at, const std::vector<bool>& removed) {
  for (const View& v : problem.cells[cell].views)
    if (v.keyplace == at &&
        std::all_of(v.occluders.begin(), v.occluders.end(), [&](int o) { return removed[o]; }))
      return true;
  return false;
}

double expected_time_with_placer(const Problem& problem, const Plan& initial, const StepMotions& motions,
                                 const Placer& placer) {
  Problem actual = problem;
  if (placer) {
    SessionOptions o;
    o.planner = initial.planner;
    SearchSession s(problem, initial, o, motions);
    s.set_placer(placer);
    for (Action a = s.next_step(); a.kind != Action::Kind::done; a = s.next_step()) {
      if (a.placement_chosen)
        for (Grasp& g : actual.objects[a.target].grasps) g.time -= a.placement_bound - a.placement_time;
      s.observe({});
    }
  }
  return evaluate(actual, initial.steps).expected_time;
}

SimulatedSearch simulate_search(const Problem& problem, const Plan& initial, int target_cell,
                                const SessionOptions& session_options, const SimulationOptions& options,
                                std::uint64_t sample, const std::atomic<bool>* cancel, const StepMotions& motions,
                                const Placer& placer) {
  if (target_cell < 0 || target_cell >= static_cast<int>(problem.cells.size()))
    throw Error("simulate: target cell " + std::to_string(target_cell) + " is not one of the problem's " +
                std::to_string(problem.cells.size()) + " cells");
  if (!(options.pick_failure >= 0.0 && options.pick_failure < 1.0))
    throw Error("simulate: pick_failure must be in [0, 1), not " + std::to_string(options.pick_failure));
  if (options.max_steps < 1) throw Error("simulate: max_steps must be >= 1");
  SearchSession s(problem, initial, session_options, motions);
  if (placer) s.set_placer(placer);
  const double planning_before = s.planning_time_s();
  SplitMix64 rng(stream_seed(options.seed, sample));
  SimulatedSearch out;
  out.target_cell = target_cell;
  while (true) {
    const Action a = s.next_step(cancel);
    if (a.kind == Action::Kind::done) break;
    if (out.steps >= options.max_steps)
      throw Error("simulate: still searching after " + std::to_string(options.max_steps) + " steps (target cell " +
                  std::to_string(target_cell) + ")");
    Observation obs;
    // What the robot's sensors report, from the world (the problem and
    // where the target is), not from the session's bookkeeping.
    int at = s.keyplace();
    std::vector<bool> removed = s.removed();
    if (a.kind == Action::Kind::move) {
      at = a.target;
    } else if (options.pick_failure > 0.0 && rng.uniform() < options.pick_failure) {
      obs.pick_failed = true;
      ++out.pick_failures;
    } else {
      removed[a.target] = true;
    }
    obs.target_found = cell_visible(problem, target_cell, at, removed);
    s.observe(obs);
    ++out.steps;
  }
  out.found = s.found();
  out.time_to_find = s.elapsed();
  out.replans = s.replans();
  out.planning_time_s = s.planning_time_s() - planning_before;
  return out;
}

}  // namespace objsearch::session
