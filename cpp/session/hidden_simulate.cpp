// The simulator for scenes with hidden objects.
#include "objsearch/session/hidden_simulate.hpp"

#include <algorithm>
#include <chrono>

#include "objsearch/error.hpp"
#include "objsearch/random.hpp"

namespace objsearch::session {
namespace {

std::vector<std::string> rest_of_plan(const SearchSession& s) {
  std::vector<std::string> out;
  const Problem& p = s.problem();
  for (std::size_t i = s.plan_position(); i < s.plan().steps.size(); ++i) {
    const Step& st = s.plan().steps[i];
    out.push_back(st.action == Step::Action::Move ? p.keyplaces[st.target].id : p.objects[st.target].id);
  }
  return out;
}

std::vector<std::string> removed_ids(const SearchSession& s) {
  std::vector<std::string> out;
  for (std::size_t o = 0; o < s.removed().size(); ++o)
    if (s.removed()[o]) out.push_back(s.problem().objects[o].id);
  return out;
}

/// What the robot has reported of the world's corrections: per entry 0
/// nothing, 1 its mapped place empty (a moved object, reported missing),
/// 2 all of it; the reports, one per object, in the order first made.
struct Reports {
  std::vector<int> level;
  std::vector<geometry::ObjectCorrection> list;
  explicit Reports(const HiddenWorld& w) : level(w.world().size(), 0) {}
};

/// Reports what the camera shows at `at` with `gone` removed; `tried`: the
/// entry whose object a pick just failed to find (its place is empty).
/// Adds the ids to `event`; whether anything changed.
bool look(const HiddenWorld& world, int at, const std::vector<std::string>& gone, int tried, Reports& reports,
          Reveal* event) {
  bool changed = false;
  for (std::size_t c = 0; c < world.world().size(); ++c) {
    HiddenWorld::Sight sight = world.sight(c, at, gone);
    if (static_cast<int>(c) == tried && sight == HiddenWorld::kNothing) sight = HiddenWorld::kEmpty;
    if (sight == HiddenWorld::kNothing) continue;
    const int level = sight == HiddenWorld::kSeen || world.world()[c].missing ? 2 : 1;
    if (level <= reports.level[c]) continue;
    reports.level[c] = level;
    const geometry::ObjectCorrection report = world.correction(c, sight);
    auto same = std::find_if(reports.list.begin(), reports.list.end(),
                             [&](const geometry::ObjectCorrection& r) { return r.id == report.id; });
    if (same != reports.list.end()) *same = report;
    else reports.list.push_back(report);
    if (event) (report.missing ? event->missing : event->moved).push_back(report.id);
    changed = true;
    if (sight != HiddenWorld::kSeen) continue;
    // Seen where the map has others: they are not there.
    for (std::size_t d : world.displaces(c)) {
      if (reports.level[d] > 0) continue;
      const geometry::ObjectCorrection absent = world.correction(d, HiddenWorld::kEmpty);
      reports.level[d] = world.world()[d].missing ? 2 : 1;
      reports.list.push_back(absent);
      if (event) event->missing.push_back(absent.id);
    }
  }
  return changed;
}

/// What the camera reports where the robot starts.
Reports reports_at_start(const HiddenWorld& world) {
  Reports reports(world);
  look(world, world.truth().start, {}, -1, reports, nullptr);
  return reports;
}

/// The world entry of an object the map still has where the world does
/// not (-1: none): a pick of it finds nothing.
int unreported(const HiddenWorld& world, const Reports& reports, const std::string& id) {
  for (std::size_t c = 0; c < world.world().size(); ++c)
    if (world.world()[c].id == id && reports.level[c] == 0) return static_cast<int>(c);
  return -1;
}

}  // namespace

std::vector<geometry::ObjectCorrection> start_corrections(const HiddenWorld& world) {
  return reports_at_start(world).list;
}

const Problem& start_problem(HiddenWorld& world) {
  return world.known(world.revealed_at_start(), start_corrections(world));
}

HiddenSearch simulate_hidden_search(HiddenWorld& world, const Plan& initial, int target_cell,
                                    const SessionOptions& session_options, const SimulationOptions& options,
                                    std::uint64_t sample, const std::atomic<bool>* cancel) {
  const Problem& truth = world.truth();
  if (target_cell < 0 || target_cell >= static_cast<int>(truth.cells.size()))
    throw Error("simulate: target cell " + std::to_string(target_cell) + " is not one of the " +
                std::to_string(truth.cells.size()) + " cells of the scene with every object");
  if (!(options.pick_failure >= 0.0 && options.pick_failure < 1.0))
    throw Error("simulate: pick_failure must be in [0, 1), not " + std::to_string(options.pick_failure));
  std::vector<bool> revealed = world.revealed_at_start();
  Reports reports = reports_at_start(world);
  SearchSession s(world.known(revealed, reports.list), initial, session_options);
  const double planning_before = s.planning_time_s();
  SplitMix64 rng(stream_seed(options.seed, sample));
  HiddenSearch out;
  out.target_cell = target_cell;
  out.first_plan = rest_of_plan(s);
  bool after_reveal = false;
  while (true) {
    const double planned = s.planning_time_s();
    const Action a = s.next_step(cancel);
    if (after_reveal) {  // the plan the reveal led to
      out.reveals.back().plan_after = rest_of_plan(s);
      out.reveals.back().planning_s = s.planning_time_s() - planned;
      after_reveal = false;
    }
    if (a.kind == Action::Kind::done) break;
    if (out.steps >= options.max_steps)
      throw Error("simulate: still searching after " + std::to_string(options.max_steps) + " steps (target cell " +
                  std::to_string(target_cell) + ")");
    // What the sensors report, from the world: where the robot is, what is
    // gone, and every object in place, hidden or not.
    int at = s.keyplace();
    std::vector<std::string> gone = removed_ids(s);
    Observation obs;
    int tried = -1;
    if (a.kind == Action::Kind::move) {
      at = a.target;
    } else if ((tried = unreported(world, reports, a.target_id)) >= 0) {
      obs.pick_failed = true;  // not where the map has it: the gripper closes on nothing
      ++out.pick_failures;
    } else if (options.pick_failure > 0.0 && rng.uniform() < options.pick_failure) {
      obs.pick_failed = true;
      ++out.pick_failures;
    } else {
      gone.push_back(a.target_id);
    }
    obs.target_found = world.target_seen(target_cell, at, gone);
    s.observe(obs);
    ++out.steps;
    if (s.finished()) break;
    Reveal r;
    for (std::size_t h = 0; h < world.hidden(); ++h)
      if (!revealed[h] && world.visible(h, at, gone)) {
        revealed[h] = true;
        r.objects.push_back(world.hidden_id(h));
      }
    const bool corrected = look(world, at, gone, tried, reports, &r);
    if (r.objects.empty() && !corrected) continue;
    r.step = out.steps;
    r.plan_before = rest_of_plan(s);
    const int builds = world.builds();
    const double built = world.build_seconds();
    const Problem& updated = world.known(revealed, reports.list);
    if (world.builds() > builds) r.rebuild_s = world.build_seconds() - built;
    s.update_problem(updated);
    out.reveals.push_back(std::move(r));
    after_reveal = true;
  }
  out.found = s.found();
  out.time_to_find = s.elapsed();
  out.replans = s.replans();
  out.planning_time_s = s.planning_time_s() - planning_before;
  return out;
}

}  // namespace objsearch::session
