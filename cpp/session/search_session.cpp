// The search session: state, the residual problem, replanning, save/load.
#include "objsearch/session/search_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include <nlohmann/json.hpp>

#include "objsearch/atomic_file.hpp"
#include "objsearch/error.hpp"
#include "objsearch/planners/planner.hpp"
#include "objsearch/problem/evaluate.hpp"
#include "objsearch/problem/json.hpp"
#include "objsearch/problem/validate.hpp"
#include "objsearch/run_context.hpp"

namespace objsearch::session {

using nlohmann::json;

namespace {

/// What is wrong with a pose a robot reports ("" : nothing): it must be
/// finite, its quaternion of unit length (1e-6).
std::string pose_problem(const PoseArray& p) {
  for (double v : p)
    if (!std::isfinite(v)) return "every entry must be finite";
  const double n = std::sqrt(p[3] * p[3] + p[4] * p[4] + p[5] * p[5] + p[6] * p[6]);
  if (std::abs(n - 1.0) > 1e-6)
    return "the quaternion (w, x, y, z) must have unit length, it has " + std::to_string(n);
  return "";
}

}  // namespace

const char* to_string(Action::Kind kind) {
  switch (kind) {
    case Action::Kind::move: return "move";
    case Action::Kind::pick: return "pick";
    case Action::Kind::done: return "done";
  }
  return "?";
}

namespace {

bool view_open(const View& v, int at, const std::vector<bool>& removed) {
  if (v.keyplace != at) return false;
  return std::all_of(v.occluders.begin(), v.occluders.end(), [&](int o) { return removed[o]; });
}

/// The shortest grasp whose blockers are all removed (lowest index on a
/// tie), or -1.
int free_grasp(const Object& o, const std::vector<bool>& removed) {
  int best = -1;
  for (std::size_t g = 0; g < o.grasps.size(); ++g) {
    const auto& b = o.grasps[g].blocked_by;
    if (!std::all_of(b.begin(), b.end(), [&](int x) { return removed[x]; })) continue;
    if (best < 0 || o.grasps[g].time < o.grasps[best].time) best = static_cast<int>(g);
  }
  return best;
}

/// The first of steps[from..] that cannot be done from (at, removed), or -1.
long first_illegal_step(const Problem& p, int at, std::vector<bool> removed, const std::vector<Step>& steps,
                        std::size_t from) {
  for (std::size_t i = from; i < steps.size(); ++i) {
    const Step& st = steps[i];
    if (st.action == Step::Action::Move) {
      if (st.target == at) return static_cast<long>(i);
      at = st.target;
    } else {
      const Object& ob = p.objects[st.target];
      if (removed[st.target] || ob.keyplace != at || free_grasp(ob, removed) < 0) return static_cast<long>(i);
      removed[st.target] = true;
    }
  }
  return -1;
}

std::string state_text(const Problem& p, int at, const std::vector<bool>& removed) {
  std::size_t n = 0;
  for (bool r : removed) n += r;
  return "at '" + p.keyplaces[at].id + "' with " + std::to_string(n) + " of " + std::to_string(removed.size()) +
         " objects removed";
}

}  // namespace

std::vector<int> visible_cells(const Problem& problem, int at, const std::vector<bool>& removed) {
  std::vector<int> out;
  for (std::size_t c = 0; c < problem.cells.size(); ++c)
    for (const View& v : problem.cells[c].views)
      if (view_open(v, at, removed)) {
        out.push_back(static_cast<int>(c));
        break;
      }
  return out;
}

Residual residual_problem(const Problem& problem, int at, const std::vector<bool>& removed,
                          const std::vector<bool>& seen) {
  if (at < 0 || at >= static_cast<int>(problem.keyplaces.size()))
    throw Error("residual problem: key-place index " + std::to_string(at) + " is not one of the problem's " +
                std::to_string(problem.keyplaces.size()));
  if (removed.size() != problem.objects.size() || seen.size() != problem.cells.size())
    throw Error("residual problem: the state has " + std::to_string(removed.size()) + " objects and " +
                std::to_string(seen.size()) + " cells, the problem " + std::to_string(problem.objects.size()) +
                " and " + std::to_string(problem.cells.size()));
  Residual r;
  Problem& q = r.problem;
  q.name = problem.name;
  q.keyplaces = problem.keyplaces;
  q.travel_time = problem.travel_time;
  q.start = at;
  q.extra_json = problem.extra_json;
  std::vector<int> index(problem.objects.size(), -1);
  for (std::size_t o = 0; o < problem.objects.size(); ++o)
    if (!removed[o]) {
      index[o] = static_cast<int>(r.object_of.size());
      r.object_of.push_back(static_cast<int>(o));
    }
  auto kept = [&](const std::vector<int>& objects) {
    std::vector<int> out;
    for (int o : objects)
      if (!removed[o]) out.push_back(index[o]);
    return out;
  };
  for (int o : r.object_of) {
    Object obj = problem.objects[o];
    for (Grasp& g : obj.grasps) g.blocked_by = kept(g.blocked_by);
    q.objects.push_back(std::move(obj));
  }
  for (std::size_t c = 0; c < problem.cells.size(); ++c) {
    if (seen[c]) continue;
    Cell cell;
    cell.weight = problem.cells[c].weight;
    for (const View& v : problem.cells[c].views) cell.views.push_back(View{v.keyplace, kept(v.occluders)});
    q.cells.push_back(std::move(cell));
    r.cell_of.push_back(static_cast<int>(c));
  }
  if (q.cells.empty())
    throw Error("residual problem of '" + problem.name + "' " + state_text(problem, at, removed) +
                ": every cell has been seen, nothing is left to search");
  validate(q, "residual problem of '" + problem.name + "' " + state_text(problem, at, removed));
  return r;
}

std::string default_planner(const Problem& problem) {
  return problem.single_keyplace() ? "connected-components" : "omega2-arastar";
}

std::string problem_fingerprint(const Problem& problem) {
  const std::string text = problem_to_json(problem, -1, CellEncoding::Runs);
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

// ---- the session ----

SearchSession::SearchSession(Problem problem, SessionOptions options, StepMotions motions, int)
    : problem_(std::move(problem)), options_(std::move(options)), motions_(std::move(motions)) {
  validate(problem_, problem_.name.empty() ? "problem" : "problem '" + problem_.name + "'");
  if (options_.planner.empty()) options_.planner = default_planner(problem_);
  find_planner(options_.planner).check(options_.settings);
  check_motions(problem_, motions_);
  at_ = problem_.start;
  removed_.assign(problem_.objects.size(), false);
  seen_.assign(problem_.cells.size(), false);
}

SearchSession::SearchSession(Problem problem, SessionOptions options, StepMotions motions)
    : SearchSession(std::move(problem), std::move(options), std::move(motions), 0) {
  plan_residual(nullptr);
}

SearchSession::SearchSession(Problem problem, const Plan& initial, SessionOptions options, StepMotions motions)
    : SearchSession(std::move(problem), std::move(options), std::move(motions), 0) {
  if (initial.steps.empty())
    throw Error("SearchSession: the initial plan has no steps (status " + std::string(objsearch::to_string(initial.status)) +
                ")");
  Plan p = initial;
  p.steps = evaluate(problem_, initial.steps).steps;  // Error when illegal or incomplete
  std::vector<int> identity(problem_.objects.size());
  for (std::size_t i = 0; i < identity.size(); ++i) identity[i] = static_cast<int>(i);
  set_plan(std::move(p), identity);
}

void SearchSession::check_motions(const Problem& problem, const StepMotions& motions) {
  const std::size_t k = problem.keyplaces.size();
  if (!motions.base_paths.empty() && (motions.keyplaces != k || motions.base_paths.size() != k * k))
    throw Error("SearchSession: the motions are for " + std::to_string(motions.keyplaces) +
                " key-places, the problem '" + problem.name + "' has " + std::to_string(k) +
                " (pass the BuildReport of the build that made this problem)");
  for (std::size_t i = 0; i < motions.picks.size(); ++i) {
    const PickMotionData& m = motions.picks[i];
    if (m.object < 0 || m.object >= static_cast<int>(problem.objects.size()) || m.grasp < 0 ||
        m.grasp >= static_cast<int>(problem.objects[m.object].grasps.size()))
      throw Error("SearchSession: pick motion " + std::to_string(i) + " is for object " + std::to_string(m.object) +
                  " grasp " + std::to_string(m.grasp) + ", which the problem '" + problem.name +
                  "' does not have (pass the BuildReport of the build that made this problem)");
  }
  for (std::size_t i = 0; i < motions.placements.size(); ++i) {
    const PlacementData& m = motions.placements[i];
    if (m.object < 0 || m.object >= static_cast<int>(problem.objects.size()) ||
        m.seconds.size() != problem.objects[m.object].grasps.size())
      throw Error("SearchSession: placement " + std::to_string(i) + " is for object " + std::to_string(m.object) +
                  " with " + std::to_string(m.seconds.size()) + " grasp times, which does not fit the problem '" +
                  problem.name + "' (pass the BuildReport of the build that made this problem)");
  }
}

double SearchSession::remaining_share() const {
  double left = 0.0;
  for (std::size_t c = 0; c < seen_.size(); ++c)
    if (!seen_[c]) left += problem_.cells[c].weight;
  return left / problem_.total_weight();
}

Residual SearchSession::residual() const { return residual_problem(problem_, at_, removed_, seen_); }

void SearchSession::set_plan(Plan plan, const std::vector<int>& object_of) {
  for (Step& s : plan.steps)
    if (s.action == Step::Action::Pick) s.target = object_of[s.target];
  plan_ = std::move(plan);
  cursor_ = 0;
  needs_replan_ = false;
  if (plans_ > 0) ++replans_;
  ++plans_;
  planning_time_s_ += plan_.stats.planning_time_s;
}

void SearchSession::plan_residual(const std::atomic<bool>* cancel) {
  Residual r = residual();
  RunContext ctx;
  ctx.seed = options_.seed + static_cast<std::uint64_t>(plans_);  // each planning call its own stream
  if (options_.time_limit > 0) ctx.termination.time_limit_s = options_.time_limit;
  ctx.termination.max_expansions = options_.max_expansions;
  ctx.termination.cancel = cancel;
  Plan p = objsearch::plan(r.problem, options_.planner, options_.settings, ctx);
  if (p.steps.empty()) {
    const std::string why = "planner '" + options_.planner + "' found no plan for the residual problem (" +
                            state_text(problem_, at_, removed_) + "): status " + objsearch::to_string(p.status) +
                            (p.message.empty() ? "" : ", " + p.message);
    if (p.status == Status::cancelled) throw Stopped(p.stop_reason, why);
    throw Error(why + (p.status == Status::timeout ? " (a longer time_limit may help)" : ""));
  }
  set_plan(std::move(p), r.object_of);
}

Action SearchSession::make_action(const Step& step) const {
  Action a;
  a.step = static_cast<int>(history_.size());
  a.target = step.target;
  if (step.action == Step::Action::Move) {
    a.kind = Action::Kind::move;
    a.target_id = problem_.keyplaces[step.target].id;
    a.duration = problem_.travel_time[at_][step.target];
    if (!motions_.base_paths.empty()) {
      const std::size_t lo = std::min(at_, step.target), hi = std::max(at_, step.target);
      a.base_path = motions_.base_paths[lo * motions_.keyplaces + hi];
      if (at_ > step.target) std::reverse(a.base_path.begin(), a.base_path.end());
      a.has_motion = true;
    }
  } else {
    a.kind = Action::Kind::pick;
    const Object& o = problem_.objects[step.target];
    a.target_id = o.id;
    a.grasp = free_grasp(o, removed_);
    a.duration = o.grasps[a.grasp].time;
    for (const PickMotionData& m : motions_.picks)
      if (m.object == step.target && m.grasp == a.grasp) {
        a.pick_motion = m;
        a.has_motion = true;
      }
    for (const PlacementData& m : motions_.placements)
      if (m.object == step.target) {
        a.has_placement = true;
        a.placement_surface = m.surface;
        a.placement_pose = m.pose;
        a.placement_time = m.seconds[a.grasp];
      }
  }
  return a;
}

void SearchSession::set_placer(Placer placer) {
  placer_ = std::move(placer);  // a step handed out already keeps its place
}

Action SearchSession::chosen_action(const Step& step) const {
  Action a = make_action(step);
  if (!placer_ || a.kind != Action::Kind::pick || !a.has_placement) return a;
  const PlacementChoice c = placer_(*this, a);
  if (!(c.seconds >= 0) || c.seconds > a.placement_time + 1e-9)
    throw Error("SearchSession: the placer put '" + a.target_id + "' where it takes " + std::to_string(c.seconds) +
                " s, the plan's bound is " + std::to_string(a.placement_time) + " s");
  if (const std::string why = pose_problem(c.pose); !why.empty())
    throw Error("SearchSession: the placer's pose for '" + a.target_id + "': " + why);
  a.placement_chosen = true;
  a.placement_bound = a.placement_time;
  a.duration -= a.placement_time - c.seconds;
  a.placement_surface = c.surface;
  a.placement_pose = c.pose;
  a.placement_time = c.seconds;
  return a;
}

Action SearchSession::next_step(const std::atomic<bool>* cancel) {
  if (finished_) {
    Action a;
    a.kind = Action::Kind::done;
    a.step = static_cast<int>(history_.size());
    a.done_reason = found_ ? "found" : "exhausted";
    return a;
  }
  if (needs_replan_ || cursor_ >= plan_.steps.size()) plan_residual(cancel);
  const Step& s = plan_.steps[cursor_];
  // The plan is legal from the state it was made for and nothing outside
  // the plan changed the state since; checked, not assumed.
  if (s.action == Step::Action::Move ? s.target == at_
                                     : (removed_[s.target] || problem_.objects[s.target].keyplace != at_ ||
                                        free_grasp(problem_.objects[s.target], removed_) < 0))
    throw Error("SearchSession: internal: plan step " + std::to_string(cursor_) + " is illegal " +
                state_text(problem_, at_, removed_));
  if (!pending_ || !pending_action_) pending_action_ = chosen_action(s);
  pending_ = true;
  return *pending_action_;
}

std::size_t SearchSession::see_here() {
  std::size_t newly = 0;
  for (std::size_t c = 0; c < problem_.cells.size(); ++c) {
    if (seen_[c]) continue;
    for (const View& v : problem_.cells[c].views)
      if (view_open(v, at_, removed_)) {
        seen_[c] = true;
        ++newly;
        break;
      }
  }
  return newly;
}

void SearchSession::observe(const Observation& obs) {
  if (!pending_)
    throw Error(finished_ ? "observe: the search is over (" + std::string(found_ ? "target found" : "every cell seen") +
                                "): nothing to observe"
                          : "observe: no step is pending: call next_step() first");
  if (!(obs.duration < 0) && !std::isfinite(obs.duration))
    throw Error("observe: duration must be a finite number of seconds (negative: the problem's), not " +
                std::to_string(obs.duration));
  const Step& s = plan_.steps[cursor_];
  const Action a = pending_action_ ? *pending_action_ : chosen_action(s);
  if (obs.pick_failed && s.action != Step::Action::Pick)
    throw Error("observe: pick_failed for step " + std::to_string(a.step) + ", a move to '" + a.target_id +
                "', not a pick");
  if (obs.placed && (s.action != Step::Action::Pick || obs.pick_failed))
    throw Error("observe: placed_pose for step " + std::to_string(a.step) + " ('" + a.target_id + "'), " +
                (obs.pick_failed ? "a pick that failed: nothing was put down" : "a move: nothing was picked"));
  if (obs.placed)
    if (const std::string why = pose_problem(obs.placed_pose); !why.empty()) throw Error("observe: placed_pose: " + why);
  DoneStep d;
  d.kind = a.kind;
  d.target = s.target;
  d.duration = obs.duration < 0 ? a.duration : obs.duration;
  if (obs.placed) {
    d.placed = true;
    d.placed_pose = obs.placed_pose;
  } else if (a.has_placement && !obs.pick_failed) {
    d.placed = true;
    d.placed_pose = a.placement_pose;
  }
  d.pick_failed = obs.pick_failed;
  d.target_found = obs.target_found;
  if (s.action == Step::Action::Move) at_ = s.target;
  else if (!obs.pick_failed) removed_[s.target] = true;
  elapsed_ += d.duration;
  d.cells_seen = see_here();
  pending_ = false;
  pending_action_.reset();
  if (obs.pick_failed) {
    // The world is not what the plan assumed after this step.
    if (options_.replan) needs_replan_ = true;  // else: the same pick again (cursor stays)
  } else {
    ++cursor_;
  }
  history_.push_back(d);
  if (obs.target_found) {
    finished_ = found_ = true;
  } else if (std::all_of(seen_.begin(), seen_.end(), [](bool b) { return b; })) {
    finished_ = exhausted_ = true;
  }
}

void SearchSession::update_problem(Problem updated, StepMotions motions) {
  update(std::move(updated), std::move(motions), nullptr);
}

void SearchSession::update_problem_moved(Problem updated, const std::vector<int>& cell_of_old, StepMotions motions) {
  update(std::move(updated), std::move(motions), &cell_of_old);
}

namespace {

using ViewSet = std::vector<std::pair<int, std::vector<int>>>;

/// A cell's views as (key-place, sorted occluders), indices mapped through
/// `kp` and `obj` when given (an occluder mapped to -1: the set cannot match).
ViewSet view_set(const Problem& p, int c, const std::vector<int>* kp = nullptr,
                 const std::vector<int>* obj = nullptr) {
  ViewSet out;
  for (const View& v : p.cells[c].views) {
    std::vector<int> o;
    for (int b : v.occluders) o.push_back(obj ? (*obj)[b] : b);
    std::sort(o.begin(), o.end());
    out.emplace_back(kp ? (*kp)[v.keyplace] : v.keyplace, std::move(o));
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

void SearchSession::update(Problem updated, StepMotions motions, const std::vector<int>* cell_of_old) {
  const std::string name = cell_of_old ? "update_problem_moved" : "update_problem";
  if (finished_) throw Error(name + ": the search is over: nothing to update");
  if (pending_) throw Error(name + ": a step is pending: observe it first");
  validate(updated, updated.name.empty() ? "updated problem" : "updated problem '" + updated.name + "'");
  auto keyplace = [&](int k) {
    const int j = updated.keyplace_index(problem_.keyplaces[k].id);
    if (j < 0) throw Error(name + ": key-place '" + problem_.keyplaces[k].id + "' is not in the updated problem");
    return j;
  };
  auto object = [&](int o, const char* what) {
    const int j = updated.object_index(problem_.objects[o].id);
    if (j < 0)
      throw Error(name + ": object '" + problem_.objects[o].id + "' (" + what + ") is not in the updated problem");
    return j;
  };
  if (updated.keyplaces.size() != problem_.keyplaces.size())
    throw Error(name + ": the updated problem has " + std::to_string(updated.keyplaces.size()) +
                " key-places, the session's " + std::to_string(problem_.keyplaces.size()));
  for (std::size_t k = 0; k < problem_.keyplaces.size(); ++k) keyplace(static_cast<int>(k));
  if (updated.keyplace_index(problem_.keyplaces[problem_.start].id) != updated.start)
    throw Error(name + ": the updated problem starts at '" + updated.keyplaces[updated.start].id +
                "', the session's at '" + problem_.keyplaces[problem_.start].id + "'");
  // The history in the updated problem's indices, and the states it went
  // through: each step's end sees what the updated problem says it sees.
  std::vector<DoneStep> history = history_;
  std::vector<bool> removed(updated.objects.size(), false), seen(updated.cells.size(), false);
  int at = updated.start;
  // After an object moved during the search, the states before that
  // correction may have had it elsewhere: only the later ones are replayed.
  int state = 0;
  auto look = [&] {  // (update_problem_moved sets `seen` its own way below)
    if (!cell_of_old && state >= moved_since_)
      for (int c : visible_cells(updated, at, removed)) seen[c] = true;
  };
  look();
  for (DoneStep& d : history) {
    ++state;
    if (d.kind == Action::Kind::move) {
      d.target = at = keyplace(d.target);
    } else if (d.target >= 0) {
      // A failed pick of an object found missing since removed nothing:
      // kept by id. One that took it away: the object must still be there.
      const std::string& id = problem_.objects[d.target].id;
      if (d.pick_failed && updated.object_index(id) < 0) {
        d.gone_id = id;
        d.target = -1;
      } else {
        d.target = object(d.target, "picked");
        if (!d.pick_failed) removed[d.target] = true;
      }
    } else if (const int j = updated.object_index(d.gone_id); j >= 0) {
      d.target = j;  // found again
      d.gone_id.clear();
    }
    look();
  }
  Plan plan = plan_;
  bool plan_fits = true;
  for (Step& st : plan.steps) {
    if (st.action == Step::Action::Move) {
      st.target = keyplace(st.target);
    } else {
      const int j = updated.object_index(problem_.objects[st.target].id);
      plan_fits = plan_fits && j >= 0;
      st.target = std::max(j, 0);
    }
  }
  if (!plan_fits) plan.steps.clear();
  // Checked, not assumed: the state replayed is the session's.
  for (std::size_t o = 0; o < problem_.objects.size(); ++o)
    if (removed_[o] && !removed[object(static_cast<int>(o), "removed")])
      throw Error(name + ": internal: the history does not remove '" + problem_.objects[o].id + "'");

  if (cell_of_old) {
    // Moved at an unknown moment: only what the move cannot have changed
    // keeps its state; the rest is seen if it is in view now.
    if (cell_of_old->size() != updated.cells.size())
      throw Error(name + ": cell_of_old has " + std::to_string(cell_of_old->size()) + " entries, the updated problem " +
                  std::to_string(updated.cells.size()) + " cells");
    std::vector<bool> taken(problem_.cells.size(), false);
    std::vector<int> kp_new(problem_.keyplaces.size()), obj_new(problem_.objects.size());
    for (std::size_t k = 0; k < kp_new.size(); ++k) kp_new[k] = keyplace(static_cast<int>(k));
    for (std::size_t o = 0; o < obj_new.size(); ++o) obj_new[o] = updated.object_index(problem_.objects[o].id);
    std::fill(seen.begin(), seen.end(), false);
    for (int c : visible_cells(updated, at, removed)) seen[c] = true;
    for (std::size_t c = 0; c < updated.cells.size(); ++c) {
      const int i = (*cell_of_old)[c];
      if (i < -1 || i >= static_cast<int>(problem_.cells.size()) || (i >= 0 && taken[i]))
        throw Error(name + ": cell_of_old[" + std::to_string(c) + "] = " + std::to_string(i) +
                    " is not a cell of the session's problem, or one given twice");
      if (i < 0) continue;
      taken[i] = true;
      if (seen_[i] && view_set(updated, static_cast<int>(c)) == view_set(problem_, i, &kp_new, &obj_new))
        seen[c] = true;
    }
  }
  check_motions(updated, motions);  // before anything changes: a misfit leaves the session as it was
  if (cell_of_old) moved_since_ = static_cast<int>(history_.size());
  const bool changed = problem_to_json(updated) != problem_to_json(problem_);
  problem_ = std::move(updated);
  motions_ = std::move(motions);
  at_ = at;
  removed_ = std::move(removed);
  seen_ = std::move(seen);
  history_ = std::move(history);
  plan_ = std::move(plan);
  if (plan_.steps.empty()) cursor_ = 0;
  ++updates_;
  // Replanning is what Sec. 9 does; the baseline keeps the old plan while it can.
  // A problem that did not change leaves the plan as good as it was.
  needs_replan_ = needs_replan_ || (options_.replan && changed) || plan_.steps.empty() ||
                  first_illegal_step(problem_, at_, removed_, plan_.steps, cursor_) >= 0;
  if (std::all_of(seen_.begin(), seen_.end(), [](bool b) { return b; })) finished_ = exhausted_ = true;
}

// ---- save and load ----

namespace {

json settings_json(const ParameterValues& values) {
  json out = json::object();
  for (const auto& [name, v] : values) {
    if (std::holds_alternative<double>(v)) out[name] = std::get<double>(v);
    else out[name] = std::get<std::string>(v);
  }
  return out;
}

json steps_json(const Problem& p, const std::vector<Step>& steps) {
  json out = json::array();
  for (const Step& s : steps)
    out.push_back(s.action == Step::Action::Move ? json{{"move", p.keyplaces[s.target].id}}
                                                 : json{{"pick", p.objects[s.target].id}});
  return out;
}

/// Reads the session file's fields, each error naming its field.
class Reader {
 public:
  Reader(std::string source) : source_(std::move(source)) {}
  [[noreturn]] void fail(const std::string& field, const std::string& rule) const {
    throw Error(source_ + ": " + field + ": " + rule);
  }
  const json& at(const json& j, const std::string& key, const std::string& field) const {
    if (!j.is_object()) fail(field.empty() ? "(top level)" : field, "must be an object");
    auto it = j.find(key);
    if (it == j.end()) fail(field.empty() ? key : field + "." + key, "missing");
    return *it;
  }
  double number(const json& j, const std::string& field) const {
    if (!j.is_number()) fail(field, "must be a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(field, "must be finite");
    return v;
  }
  long long integer(const json& j, const std::string& field, long long lo, long long hi) const {
    if (!j.is_number_integer()) fail(field, "must be a whole number");
    const long long v = j.get<long long>();
    if (v < lo || v > hi) fail(field, "must be in " + std::to_string(lo) + ".." + std::to_string(hi));
    return v;
  }
  bool boolean(const json& j, const std::string& field) const {
    if (!j.is_boolean()) fail(field, "must be true or false");
    return j.get<bool>();
  }
  std::string string(const json& j, const std::string& field) const {
    if (!j.is_string()) fail(field, "must be a string");
    return j.get<std::string>();
  }
  int keyplace(const Problem& p, const json& j, const std::string& field) const {
    const std::string id = string(j, field);
    const int k = p.keyplace_index(id);
    if (k < 0) fail(field, "names no key-place of the problem ('" + id + "')");
    return k;
  }
  int object(const Problem& p, const json& j, const std::string& field) const {
    const std::string id = string(j, field);
    const int o = p.object_index(id);
    if (o < 0) fail(field, "names no object of the problem ('" + id + "')");
    return o;
  }
  const json& array(const json& j, const std::string& field) const {
    if (!j.is_array()) fail(field, "must be a list");
    return j;
  }
  std::vector<Step> steps(const Problem& p, const json& j, const std::string& field) const {
    std::vector<Step> out;
    array(j, field);
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string f = field + "[" + std::to_string(i) + "]";
      if (!j[i].is_object() || j[i].size() != 1) fail(f, "must be {\"move\": key-place} or {\"pick\": object}");
      if (j[i].contains("move")) out.push_back(Step::move(keyplace(p, j[i]["move"], f + ".move")));
      else if (j[i].contains("pick")) out.push_back(Step::pick(object(p, j[i]["pick"], f + ".pick")));
      else fail(f, "must be {\"move\": key-place} or {\"pick\": object}");
    }
    return out;
  }

 private:
  std::string source_;
};

}  // namespace

std::string SearchSession::to_json(int indent) const {
  json j;
  j["format"] = kSessionFormat;
  j["problem"] = {{"name", problem_.name}, {"fingerprint", problem_fingerprint(problem_)},
                  {"objects", problem_.objects.size()}, {"cells", problem_.cells.size()}};
  j["options"] = {{"planner", options_.planner},
                  {"settings", settings_json(options_.settings)},
                  {"time_limit", options_.time_limit},
                  {"max_expansions", options_.max_expansions},
                  {"seed", options_.seed},
                  {"replan", options_.replan}};
  j["keyplace"] = problem_.keyplaces[at_].id;
  json removed = json::array();
  for (std::size_t o = 0; o < removed_.size(); ++o)
    if (removed_[o]) removed.push_back(problem_.objects[o].id);
  j["removed"] = removed;
  // Seen cells as [begin, end) runs of cell indices: cells seen together
  // are mostly neighbours in the problem's order.
  json seen = json::array();
  for (std::size_t c = 0; c < seen_.size();) {
    if (!seen_[c]) {
      ++c;
      continue;
    }
    std::size_t e = c;
    while (e < seen_.size() && seen_[e]) ++e;
    seen.push_back({c, e});
    c = e;
  }
  j["seen"] = seen;
  j["elapsed"] = elapsed_;
  j["finished"] = finished_;
  j["found"] = found_;
  j["pending"] = pending_;
  j["replan_pending"] = needs_replan_;
  j["plan"] = {{"planner", plan_.planner},
               {"status", objsearch::to_string(plan_.status)},
               {"expected_time", plan_.expected_time},
               {"steps", steps_json(problem_, plan_.steps)},
               {"position", cursor_}};
  j["plans"] = plans_;
  j["replans"] = replans_;
  j["planning_time_s"] = planning_time_s_;
  json hist = json::array();
  for (const DoneStep& d : history_)
    hist.push_back({{"action", to_string(d.kind)},
                    {"target", d.kind == Action::Kind::move ? problem_.keyplaces[d.target].id
                               : d.target < 0                   ? d.gone_id
                                                                : problem_.objects[d.target].id},
                    {"duration", d.duration},
                    {"pick_failed", d.pick_failed},
                    {"target_found", d.target_found},
                    {"cells_seen", d.cells_seen}});
  // Only where something was put down: older files read the same.
  for (std::size_t i = 0; i < history_.size(); ++i)
    if (history_[i].placed) hist[i]["placed_pose"] = history_[i].placed_pose;
  j["history"] = hist;
  // Only after a reveal: older files read the same.
  if (!revealed_.empty()) j["revealed"] = json::parse(revealed_);
  if (!corrected_.empty()) j["corrected"] = json::parse(corrected_);  // likewise
  if (moved_since_ > 0) j["moved_since"] = moved_since_;                // likewise
  return j.dump(indent);
}

void SearchSession::save(const std::string& path) const { write_text_file_atomic(path, to_json()); }

namespace {

/// A JSON list as compact text ("" for none or an empty list); Error otherwise.
std::string revealed_list(const json& j, const std::string& where) {
  if (!j.is_array()) throw Error(where + ": must be a list of objects (the scene format's entries)");
  for (std::size_t i = 0; i < j.size(); ++i)
    if (!j[i].is_object() || !j[i].contains("id") || !j[i]["id"].is_string())
      throw Error(where + "[" + std::to_string(i) + "]: must be an object entry with an id");
  return j.empty() ? std::string() : j.dump();
}

std::string read_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw Error(path + ": cannot open the session file");
  std::string text;
  char buf[65536];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  std::fclose(f);
  return text;
}

/// A list given by the scene layer, as compact text ("" : none).
std::string given_list(const std::string& json_list, const std::string& where) {
  if (json_list.empty()) return "";
  json j;
  try {
    j = json::parse(json_list);
  } catch (const json::exception& e) {
    throw Error(where + ": not JSON: " + e.what());
  }
  return revealed_list(j, where);
}

/// The list under `key` of a saved session file ("" : none).
std::string saved_list(const std::string& path, const char* key) {
  json j;
  try {
    j = json::parse(read_file(path));
  } catch (const json::exception& e) {
    throw Error(path + ": not JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains(key)) return "";
  return revealed_list(j[key], path + ": " + key);
}

}  // namespace

void SearchSession::set_revealed_objects(const std::string& json_list) {
  revealed_ = given_list(json_list, "set_revealed_objects");
}

std::string SearchSession::saved_revealed_objects(const std::string& path) { return saved_list(path, "revealed"); }

void SearchSession::set_corrected_objects(const std::string& json_list) {
  corrected_ = given_list(json_list, "set_corrected_objects");
}

std::string SearchSession::saved_corrected_objects(const std::string& path) { return saved_list(path, "corrected"); }

SearchSession SearchSession::from_json(Problem problem, const std::string& text, StepMotions motions,
                                       const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw Error(source + ": not JSON: " + e.what());
  }
  const Reader r(source);
  if (!j.is_object()) r.fail("(top level)", "must be an object");
  const std::string format = r.string(r.at(j, "format", ""), "format");
  if (format != kSessionFormat) r.fail("format", "must be '" + std::string(kSessionFormat) + "', not '" + format + "'");
  const json& pj = r.at(j, "problem", "");
  const std::string want = r.string(r.at(pj, "fingerprint", "problem"), "problem.fingerprint");
  const std::string name = r.string(r.at(pj, "name", "problem"), "problem.name");
  const std::string have = problem_fingerprint(problem);
  if (want != have)
    r.fail("problem.fingerprint", "the session was saved for problem '" + name + "' (" + want +
                                      "), not for the problem given, '" + problem.name + "' (" + have + ")");
  const json& oj = r.at(j, "options", "");
  SessionOptions o;
  o.planner = r.string(r.at(oj, "planner", "options"), "options.planner");
  const json& sj = r.at(oj, "settings", "options");
  if (!sj.is_object()) r.fail("options.settings", "must be an object");
  for (auto it = sj.begin(); it != sj.end(); ++it) {
    if (it->is_number()) o.settings[it.key()] = r.number(*it, "options.settings." + it.key());
    else o.settings[it.key()] = r.string(*it, "options.settings." + it.key());
  }
  o.time_limit = r.number(r.at(oj, "time_limit", "options"), "options.time_limit");
  o.max_expansions = r.integer(r.at(oj, "max_expansions", "options"), "options.max_expansions", -1,
                               std::numeric_limits<long long>::max());
  const json& seed = r.at(oj, "seed", "options");
  if (!seed.is_number_unsigned()) r.fail("options.seed", "must be a whole number >= 0");
  o.seed = seed.get<std::uint64_t>();
  o.replan = r.boolean(r.at(oj, "replan", "options"), "options.replan");

  SearchSession s(std::move(problem), std::move(o), std::move(motions), 0);
  const Problem& p = s.problem_;
  s.at_ = r.keyplace(p, r.at(j, "keyplace", ""), "keyplace");
  const json& rem = r.array(r.at(j, "removed", ""), "removed");
  for (std::size_t i = 0; i < rem.size(); ++i)
    s.removed_[r.object(p, rem[i], "removed[" + std::to_string(i) + "]")] = true;
  const json& seen = r.array(r.at(j, "seen", ""), "seen");
  const long long cells = static_cast<long long>(p.cells.size());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    const std::string f = "seen[" + std::to_string(i) + "]";
    if (!seen[i].is_array() || seen[i].size() != 2) r.fail(f, "must be a run [begin, end) of cell indices");
    const long long b = r.integer(seen[i][0], f + "[0]", 0, cells), e = r.integer(seen[i][1], f + "[1]", b, cells);
    for (long long c = b; c < e; ++c) s.seen_[c] = true;
  }
  // What was seen must be what the state shows: every cell visible from
  // here now (an independent check that the file is consistent).
  for (int c : visible_cells(p, s.at_, s.removed_))
    if (!s.seen_[c])
      r.fail("seen", "cell " + std::to_string(c) + " is visible from '" + p.keyplaces[s.at_].id +
                         "' with the objects removed but is not marked seen");
  s.elapsed_ = r.number(r.at(j, "elapsed", ""), "elapsed");
  s.finished_ = r.boolean(r.at(j, "finished", ""), "finished");
  s.found_ = r.boolean(r.at(j, "found", ""), "found");
  if (s.found_ && !s.finished_) r.fail("found", "true for a search that is not finished");
  s.exhausted_ = s.finished_ && !s.found_;
  if (s.exhausted_ && !std::all_of(s.seen_.begin(), s.seen_.end(), [](bool b) { return b; }))
    r.fail("finished", "true without the target found while cells are left unseen");
  s.pending_ = r.boolean(r.at(j, "pending", ""), "pending");
  s.needs_replan_ = r.boolean(r.at(j, "replan_pending", ""), "replan_pending");
  const json& plj = r.at(j, "plan", "");
  s.plan_.planner = r.string(r.at(plj, "planner", "plan"), "plan.planner");
  try {
    s.plan_.status = status_from_string(r.string(r.at(plj, "status", "plan"), "plan.status"));
  } catch (const Error& e) {
    r.fail("plan.status", e.what());
  }
  s.plan_.expected_time = r.number(r.at(plj, "expected_time", "plan"), "plan.expected_time");
  s.plan_.steps = r.steps(p, r.at(plj, "steps", "plan"), "plan.steps");
  s.cursor_ = static_cast<std::size_t>(r.integer(r.at(plj, "position", "plan"), "plan.position", 0,
                                                 static_cast<long long>(s.plan_.steps.size())));
  if (s.pending_ && (s.finished_ || s.cursor_ >= s.plan_.steps.size()))
    r.fail("pending", "true with no plan step left to observe");
  s.plans_ = static_cast<int>(r.integer(r.at(j, "plans", ""), "plans", 0, 1 << 30));
  s.replans_ = static_cast<int>(r.integer(r.at(j, "replans", ""), "replans", 0, s.plans_));
  s.planning_time_s_ = r.number(r.at(j, "planning_time_s", ""), "planning_time_s");
  const json& hist = r.array(r.at(j, "history", ""), "history");
  for (std::size_t i = 0; i < hist.size(); ++i) {
    const std::string f = "history[" + std::to_string(i) + "]";
    const json& h = hist[i];
    DoneStep d;
    const std::string kind = r.string(r.at(h, "action", f), f + ".action");
    if (kind == "move") {
      d.kind = Action::Kind::move;
      d.target = r.keyplace(p, r.at(h, "target", f), f + ".target");
    } else if (kind == "pick") {
      d.kind = Action::Kind::pick;
      // A failed pick of an object found missing since names an object
      // the problem no longer has (checked below: only a failed one).
      const json& t = r.at(h, "target", f);
      if (t.is_string() && !t.get<std::string>().empty() && p.object_index(t.get<std::string>()) < 0)
        d.gone_id = t.get<std::string>();
      else d.target = r.object(p, t, f + ".target");
    } else {
      r.fail(f + ".action", "must be move or pick, not '" + kind + "'");
    }
    d.duration = r.number(r.at(h, "duration", f), f + ".duration");
    d.pick_failed = r.boolean(r.at(h, "pick_failed", f), f + ".pick_failed");
    if (!d.gone_id.empty() && !d.pick_failed)
      r.fail(f + ".target", "names no object of the problem ('" + d.gone_id + "'; only a failed pick may)");
    d.target_found = r.boolean(r.at(h, "target_found", f), f + ".target_found");
    d.cells_seen = static_cast<std::size_t>(r.integer(r.at(h, "cells_seen", f), f + ".cells_seen", 0, cells));
    if (h.is_object() && h.contains("placed_pose")) {
      const std::string g = f + ".placed_pose";
      const json& pp = h["placed_pose"];
      if (!pp.is_array() || pp.size() != 7) r.fail(g, "must be [x, y, z, qw, qx, qy, qz]");
      for (int k = 0; k < 7; ++k) d.placed_pose[k] = r.number(pp[k], g + "[" + std::to_string(k) + "]");
      if (d.kind != Action::Kind::pick || d.pick_failed) r.fail(g, "only a pick that did not fail puts an object down");
      if (const std::string why = pose_problem(d.placed_pose); !why.empty()) r.fail(g, why);
      d.placed = true;
    }
    s.history_.push_back(d);
  }
  if (j.contains("revealed")) s.revealed_ = revealed_list(j["revealed"], source + ": revealed");
  if (j.contains("corrected")) s.corrected_ = revealed_list(j["corrected"], source + ": corrected");
  if (j.contains("moved_since"))
    s.moved_since_ = static_cast<int>(
        r.integer(j["moved_since"], "moved_since", 1, static_cast<long long>(s.history_.size())));
  // The rest of the plan must be legal from the saved state (it is
  // evaluated from there, as the residual problem would).
  if (!s.finished_ && !s.needs_replan_ && s.cursor_ < s.plan_.steps.size()) {
    const long i = first_illegal_step(p, s.at_, s.removed_, s.plan_.steps, s.cursor_);
    if (i >= 0) {
      const Step& st = s.plan_.steps[i];
      const std::string f = "plan.steps[" + std::to_string(i) + "]";
      if (st.action == Step::Action::Move) r.fail(f, "moves to where the robot already stands");
      r.fail(f, "cannot pick '" + p.objects[st.target].id + "' from the saved state");
    }
  }
  return s;
}

SearchSession SearchSession::load(Problem problem, const std::string& path, StepMotions motions) {
  return from_json(std::move(problem), read_file(path), std::move(motions), path);
}

}  // namespace objsearch::session
