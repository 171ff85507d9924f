// The search session and the problem-level simulator from Python
// (docs/execution.md). Planning calls run with the GIL released and Ctrl-C
// stops them (KeyboardInterrupt, the session's state unchanged).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/typing.h>

#include <cmath>
#include <optional>

#include "interruptible.hpp"
#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/error.hpp"
#include "objsearch/geometry/scene_io.hpp"
#include "objsearch/session/build_motions.hpp"
#include "objsearch/session/corrections.hpp"
#include "objsearch/session/explored_placer.hpp"
#include "objsearch/session/hidden_simulate.hpp"
#include "objsearch/session/search_session.hpp"
#include "objsearch/session/simulate.hpp"
#include "paths.hpp"
#include "plan_types.hpp"

namespace py = pybind11;
using namespace objsearch;
using namespace objsearch::session;
using objsearch::bindings::PlanView;

namespace {

using AnyDict = py::typing::Dict<py::str, py::object>;

ParameterValues settings_from_python(const py::dict& d) {
  ParameterValues s;
  for (auto [k, v] : d) {
    const std::string key = py::str(k);
    if (py::isinstance<py::bool_>(v)) s[key] = v.cast<bool>() ? 1.0 : 0.0;
    else if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) s[key] = v.cast<double>();
    else if (py::isinstance<py::str>(v)) s[key] = v.cast<std::string>();
    else throw Error("setting '" + key + "' must be a number, a bool or a string");
  }
  return s;
}

SessionOptions options_from(const std::string& planner, const AnyDict& settings,
                            const py::typing::Optional<py::float_>& time_limit, long long max_expansions,
                            std::uint64_t seed, bool replan) {
  SessionOptions o;
  o.planner = planner;
  o.settings = settings_from_python(settings);
  const double t = bindings::time_limit_seconds(time_limit);
  o.time_limit = std::isfinite(t) ? t : 0.0;
  if (std::isfinite(t) && t == 0.0)
    throw Error("time_limit must be a positive number of seconds, or None for no limit");
  o.max_expansions = max_expansions;
  o.seed = seed;
  o.replan = replan;
  return o;
}

StepMotions motions_of(const py::typing::Optional<builder::BuildReport>& report) {
  if (report.is_none()) return {};
  return motions_from_report(report.cast<const builder::BuildReport&>());
}

py::array_t<double> rows(const std::vector<std::vector<double>>& points, py::ssize_t width) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), width});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (py::ssize_t k = 0; k < width; ++k)
      v(static_cast<py::ssize_t>(i), k) = k < static_cast<py::ssize_t>(points[i].size()) ? points[i][k] : 0.0;
  return a;
}

py::array_t<double> path_rows(const std::vector<std::array<double, 2>>& path) {
  std::vector<std::vector<double>> p;
  for (const auto& q : path) p.push_back({q[0], q[1]});
  return rows(p, 2);
}

py::ssize_t dof(const PickMotionData& m) {
  return m.approach.empty() ? (m.retreat.empty() ? 0 : static_cast<py::ssize_t>(m.retreat[0].size()))
                            : static_cast<py::ssize_t>(m.approach[0].size());
}

}  // namespace

/// The per-run arrays of simulate_searches (and of the hidden-object
/// simulator, whose runs extend SimulatedSearch).
template <class Run>
AnyDict run_arrays(const std::vector<Run>& runs) {
  const py::ssize_t n = static_cast<py::ssize_t>(runs.size());
  py::array_t<double> time(n), planning(n);
  py::array_t<bool> found(n);
  py::array_t<int> steps(n), replans(n), failures(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const SimulatedSearch& r = runs[i];
    time.mutable_at(i) = r.time_to_find;
    planning.mutable_at(i) = r.planning_time_s;
    found.mutable_at(i) = r.found;
    steps.mutable_at(i) = r.steps;
    replans.mutable_at(i) = r.replans;
    failures.mutable_at(i) = r.pick_failures;
  }
  AnyDict d;
  d["time_to_find"] = time;
  d["found"] = found;
  d["steps"] = steps;
  d["replans"] = replans;
  d["pick_failures"] = failures;
  d["planning_time_s"] = planning;
  return d;
}

void init_session(py::module_& m) {
  py::class_<Action> action(m, "Action",
                            "What the robot is to do next (SearchSession.next_step): a move, a pick, or done");
  action
      .def_property_readonly("kind", [](const Action& a) { return std::string(to_string(a.kind)); },
                             "'move' (drive to a key-place and look), 'pick' (take an object away) or 'done'")
      .def_readonly("target", &Action::target_id, "the key-place id (move) or the object id (pick); '' when done")
      .def_readonly("target_index", &Action::target, "the key-place or object index in the problem; -1 when done")
      .def_readonly("duration", &Action::duration,
                    "seconds in the problem: the travel time, or the shortest grasp free now")
      .def_readonly("grasp", &Action::grasp, "pick: the grasp the duration is for (index into the object's grasps)")
      .def_readonly("step", &Action::step, "how many steps were done before this one")
      .def_readonly("done_reason", &Action::done_reason,
                    "'found' or 'exhausted' (every cell seen, no target) when done; else ''")
      .def_readonly("has_motion", &Action::has_motion, "the session was given the build's motions for this step")
      .def_property_readonly("base_path", [](const Action& a) { return path_rows(a.base_path); },
                             "(m, 2): move: the (x, y) polyline the base drives from here; (0, 2) without motions")
      .def_property_readonly("base_pose", [](const Action& a) {
        return a.kind == Action::Kind::pick && a.has_motion
                   ? std::vector<double>(a.pick_motion.base.begin(), a.pick_motion.base.end())
                   : std::vector<double>{};
      }, "pick with motions: the base pose (x, y, yaw) at the object's key-place; else []")
      .def_property_readonly("approach", [](const Action& a) { return rows(a.pick_motion.approach, dof(a.pick_motion)); },
                             "(m, dof): pick with a robot: the arm's joint waypoints from rest to the grasp")
      .def_property_readonly("retreat", [](const Action& a) { return rows(a.pick_motion.retreat, dof(a.pick_motion)); },
                             "(m, dof): pick with a robot: the joint waypoints from the grasp back to rest, carrying")
      .def_property_readonly("object_in_tool", [](const Action& a) {
        py::array_t<double> t({4, 4});
        auto v = t.mutable_unchecked<2>();
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r) v(r, c) = a.pick_motion.object_in_tool[c * 4 + r];
        return t;
      }, "4x4: pick with a robot: the carried object in the tool frame (identity otherwise)")
      .def_readonly("has_placement", &Action::has_placement,
                    "pick: the session was given the build's placement of this object")
      .def_readonly("placement_surface", &Action::placement_surface,
                    "pick with a placement: the placement surface's id; '' when in its container (put back, or "
                    "explored space)")
      .def_property_readonly("placement_pose", [](const Action& a) {
        return a.has_placement ? std::vector<double>(a.placement_pose.begin(), a.placement_pose.end())
                               : std::vector<double>{};
      }, "pick with a placement: where to put the object down, [x, y, z, qw, qx, qy, qz]; else []")
      .def_readonly("placement_time", &Action::placement_time,
                    "pick with a placement: the seconds of duration that carry, set down and come back")
      .def_readonly("placement_chosen", &Action::placement_chosen,
                    "pick: the place was chosen now, in explored space (use_explored_placement); duration is the "
                    "problem's less placement_bound - placement_time")
      .def_readonly("placement_bound", &Action::placement_bound,
                    "pick with a chosen place: the planned place's seconds (the problem's, a bound)")
      .def("__repr__", [](const Action& a) {
        if (a.kind == Action::Kind::done) return "<Action done (" + a.done_reason + ")>";
        return "<Action " + std::string(to_string(a.kind)) + " " + a.target_id + " (" + std::to_string(a.duration) +
               " s)>";
      });

  py::class_<SearchSession> s(m, "SearchSession",
                              "A search executed step by step (docs/execution.md); objsearch.Search builds one");
  s.def(py::init([](const Problem& problem, const std::string& planner, const AnyDict& settings,
                    const py::typing::Optional<py::float_>& time_limit, long long max_expansions, std::uint64_t seed,
                    bool replan, const py::typing::Optional<builder::BuildReport>& report,
                    const std::optional<PlanView>& initial_plan) {
          SessionOptions o = options_from(planner, settings, time_limit, max_expansions, seed, replan);
          StepMotions motions = motions_of(report);
          if (initial_plan) {
            // A plan names objects by index: it must be this problem's.
            if (&initial_plan->source() != &problem &&
                problem_fingerprint(initial_plan->source()) != problem_fingerprint(problem))
              throw Error("SearchSession: initial_plan was made for problem '" + initial_plan->source().name +
                          "', not for this one ('" + problem.name + "')");
            return std::make_unique<SearchSession>(problem, initial_plan->plan, o, std::move(motions));
          }
          bindings::Interruptible run;
          return run.run([&] {
            // The first plan: a cancel stops it (planning is in the constructor).
            SearchSession session(problem, o, motions);
            return std::make_unique<SearchSession>(std::move(session));
          });
        }),
        py::arg("problem"), py::kw_only(), py::arg("planner") = "", py::arg("settings") = AnyDict(),
        py::arg("time_limit") = py::none(), py::arg("max_expansions") = -1, py::arg("seed") = 1,
        py::arg("replan") = true, py::arg("report") = py::none(), py::arg("initial_plan") = py::none(),
        "Plans `problem` ('' planner: the default); `report`: the BuildReport of the build that made it "
        "(motions with every action); `initial_plan`: start from this plan of `problem` instead")
      .def("next_step", [](SearchSession& self) {
        bindings::Interruptible run;
        return run.run([&] { return self.next_step(&run.cancel()); });
      }, "The next action (planning again first when an observation asked for it); twice without observe: the same")
      .def("observe", [](SearchSession& self, bool target_found, bool pick_failed,
                         const std::optional<double>& duration, const std::optional<std::vector<double>>& placed_pose) {
        Observation o;
        o.target_found = target_found;
        o.pick_failed = pick_failed;
        if (placed_pose) {
          if (placed_pose->size() != 7)
            throw Error("observe: placed_pose must be [x, y, z, qw, qx, qy, qz], got " +
                        std::to_string(placed_pose->size()) + " numbers");
          o.placed = true;
          std::copy(placed_pose->begin(), placed_pose->end(), o.placed_pose.begin());
        }
        if (duration) {
          if (!(*duration >= 0) || !std::isfinite(*duration))
            throw Error("observe: duration must be a finite number of seconds >= 0, or None for the problem's");
          o.duration = *duration;
        }
        self.observe(o);
      }, py::kw_only(), py::arg("target_found") = false, py::arg("pick_failed") = false,
         py::arg("duration") = py::none(), py::arg("placed_pose") = py::none(),
         "What happened in the step next_step returned; placed_pose: where a pick's object was really put down "
         "([x, y, z, qw, qx, qy, qz]; None: the action's placement_pose)")
      .def("update_problem", [](SearchSession& self, const Problem& updated,
                                const py::typing::Optional<builder::BuildReport>& report) {
        self.update_problem(updated, motions_of(report));
      }, py::arg("updated"), py::arg("report") = py::none(),
         "The world as now known (an object revealed: the problem rebuilt with it): the state carries over by id, "
         "the cells seen are replayed, and next_step plans again")
      .def("update_problem_moved", [](SearchSession& self, const Problem& updated, const std::vector<int>& cell_of_old,
                                      const py::typing::Optional<builder::BuildReport>& report) {
        self.update_problem_moved(updated, cell_of_old, motions_of(report));
      }, py::arg("updated"), py::arg("cell_of_old"), py::arg("report") = py::none(),
         "As update_problem, for objects that may have moved at any moment of the search: cell_of_old[c] is the "
         "session's cell that cell c of `updated` is (-1: none); a cell keeps its state when its views are the same "
         "in both, else it is seen only if in view now")
      .def_property_readonly("problem_updates", &SearchSession::problem_updates, "update_problem calls so far")
      .def("use_explored_placement", [](SearchSession& self, builder::ProblemBuilder& b) {
        // The session keeps the builder alive (keep_alive), so a non-owning pointer will do.
        self.set_placer(explored_placer(std::shared_ptr<builder::ProblemBuilder>(&b, [](builder::ProblemBuilder*) {})));
      }, py::arg("builder"), py::keep_alive<1, 2>(),
         "Each pick's place chosen when handed out, in explored space (placement strategy 'explored' with "
         "placement surfaces; docs/execution.md): `builder` is the ProblemBuilder whose problem the session plans "
         "(rebuilt with it on a reveal or correction). Not saved: call again after load")
      .def_property("revealed_objects", &SearchSession::revealed_objects, &SearchSession::set_revealed_objects,
                    "The objects revealed so far as a JSON list of the scene format's object entries, as given to "
                    "the builder ('': none); saved and loaded with the state, not read by the session")
      .def_static("saved_revealed_objects", [](const bindings::PathLike& path) {
        return SearchSession::saved_revealed_objects(bindings::path_of(path));
      }, py::arg("path"), "The revealed_objects of a saved session file ('': none), to rebuild its problem before load")
      .def_property("corrected_objects", &SearchSession::corrected_objects, &SearchSession::set_corrected_objects,
                    "The known objects corrected so far (moved, missing) as a JSON list of correction entries, as "
                    "given to the builder ('': none); saved and loaded with the state, not read by the session")
      .def_static("saved_corrected_objects", [](const bindings::PathLike& path) {
        return SearchSession::saved_corrected_objects(bindings::path_of(path));
      }, py::arg("path"), "The corrected_objects of a saved session file ('': none), to rebuild its problem before load")
      .def_property_readonly("problem", &SearchSession::problem, "the problem searched")
      .def_property_readonly("planner", [](const SearchSession& self) { return self.options().planner; })
      .def_property_readonly("finished", &SearchSession::finished)
      .def_property_readonly("found", &SearchSession::found)
      .def_property_readonly("keyplace", [](const SearchSession& self) {
        return self.problem().keyplaces[self.keyplace()].id;
      }, "the key-place the robot stands at")
      .def_property_readonly("removed", [](const SearchSession& self) {
        std::vector<std::string> out;
        for (std::size_t o = 0; o < self.removed().size(); ++o)
          if (self.removed()[o]) out.push_back(self.problem().objects[o].id);
        return out;
      }, "the ids of the objects removed, in problem order")
      .def_property_readonly("seen", [](const SearchSession& self) {
        return py::array_t<bool>(py::cast(self.seen()));
      }, "(n,): per cell, has it been seen (the target is not there)")
      .def_property_readonly("elapsed", &SearchSession::elapsed, "seconds of the steps done")
      .def_property_readonly("remaining_share", &SearchSession::remaining_share,
                             "the prior's weight not seen yet, over its total")
      .def_property_readonly("replans", &SearchSession::replans, "plans made after the first")
      .def_property_readonly("planning_time_s", &SearchSession::planning_time_s, "seconds of every planning call")
      .def_property_readonly("replan_pending", &SearchSession::replan_pending,
                             "will next_step plan again first")
      .def_property_readonly("plan_steps", [](const SearchSession& self) {
        std::vector<std::pair<std::string, std::string>> out;
        for (const Step& st : self.plan().steps)
          out.emplace_back(st.action == Step::Action::Move ? "move" : "pick",
                           st.action == Step::Action::Move ? self.problem().keyplaces[st.target].id
                                                           : self.problem().objects[st.target].id);
        return out;
      }, "the plan being executed, as (action, id) pairs")
      .def_property_readonly("plan_position", &SearchSession::plan_position, "how many of plan_steps are done")
      .def_property_readonly("plan_expected_time", [](const SearchSession& self) { return self.plan().expected_time; },
                             "the current plan's expected time, from the state it was made in")
      .def_property_readonly("history", [](const SearchSession& self) {
        py::typing::List<AnyDict> out;
        for (const DoneStep& d : self.history()) {
          py::dict e(py::arg("action") = to_string(d.kind),
                     py::arg("target") = d.kind == Action::Kind::move ? self.problem().keyplaces[d.target].id
                                         : d.target < 0                   ? d.gone_id
                                                                          : self.problem().objects[d.target].id,
                     py::arg("duration") = d.duration, py::arg("pick_failed") = d.pick_failed,
                     py::arg("target_found") = d.target_found, py::arg("cells_seen") = d.cells_seen);
          // Only where something was put down, as in the saved state.
          if (d.placed) e["placed_pose"] = std::vector<double>(d.placed_pose.begin(), d.placed_pose.end());
          out.append(e);
        }
        return out;
      }, "the steps done: {action, target, duration, pick_failed, target_found, cells_seen}, and placed_pose "
         "([x, y, z, qw, qx, qy, qz]) for a pick whose object was put down")
      .def("residual_problem", [](const SearchSession& self) { return self.residual().problem; },
           "The problem left: objects not removed, cells not seen, starting where the robot stands")
      .def("to_json", &SearchSession::to_json, py::arg("indent") = 1, "The state as objsearch.session/1 JSON")
      .def("save", [](const SearchSession& self, const bindings::PathLike& path) { self.save(bindings::path_of(path)); },
           py::arg("path"), "Writes the state atomically (a temporary file, then a rename)")
      .def_static("from_json", [](const Problem& problem, const std::string& text,
                                  const py::typing::Optional<builder::BuildReport>& report) {
        return SearchSession::from_json(problem, text, motions_of(report));
      }, py::arg("problem"), py::arg("text"), py::arg("report") = py::none(),
         "A session from to_json text, for the same problem")
      .def_static("load", [](const Problem& problem, const bindings::PathLike& path,
                             const py::typing::Optional<builder::BuildReport>& report) {
        return SearchSession::load(problem, bindings::path_of(path), motions_of(report));
      }, py::arg("problem"), py::arg("path"), py::arg("report") = py::none(),
         "A session saved with save, for the same problem");

  py::class_<HiddenWorld>(m, "HiddenWorld",
                          "A scene with hidden objects, or a map the world differs from, as the simulator sees it "
                          "(docs/execution.md): the robot's problems per revealed set and reports, the truth, "
                          "perfect perception")
      .def(py::init([](const geometry::Scene& scene, const bindings::PathLike& robot, std::uint64_t seed,
                       int threads, const std::string& world, const std::string& world_source) {
        builder::BuildOptions o;
        o.robot = builder::robot_named(bindings::path_of(robot), scene);
        RunContext ctx;
        ctx.seed = seed;
        ctx.threads = threads;
        std::vector<geometry::ObjectCorrection> corrections;
        if (!world.empty()) corrections = geometry::corrections_from_yaml(world, world_source);
        py::gil_scoped_release release;
        return std::make_unique<HiddenWorld>(scene, o, ctx, std::move(corrections));
      }), py::arg("scene"), py::kw_only(), py::arg("robot") = "scene", py::arg("seed") = 1, py::arg("threads") = 0,
         py::arg("world") = "", py::arg("world_source") = "world",
         "Builds the truth (every object, the known ones where `world` puts them: a YAML or JSON list of "
         "corrections, {id, pose, container?} or {id, missing: true}, read as from `world_source`) and where "
         "each hidden or moved object, and each mapped place the world empties, is seen from")
      .def_property_readonly("world_ids", [](const HiddenWorld& w) {
        std::vector<std::string> out;
        for (const geometry::ObjectCorrection& c : w.world()) out.push_back(c.id);
        return out;
      }, "the objects the world has elsewhere than the map, or not at all, as given")
      .def_property_readonly("hidden_ids", [](const HiddenWorld& w) {
        std::vector<std::string> out;
        for (std::size_t h = 0; h < w.hidden(); ++h) out.push_back(w.hidden_id(h));
        return out;
      }, "the hidden objects, in the scene's order")
      .def_property_readonly("truth", &HiddenWorld::truth, "the problem with every object: where the target may be")
      .def("known", [](HiddenWorld& w, const std::vector<bool>& revealed) { return w.known(revealed); },
           py::arg("revealed"), "The robot's problem with the hidden objects flagged revealed")
      .def("start_problem", [](HiddenWorld& w) { return start_problem(w); },
           "The robot's problem at the start (the hidden objects in view there revealed)")
      .def("start_corrections", [](const HiddenWorld& w) {
        std::vector<AnyDict> out;
        for (const geometry::ObjectCorrection& c : start_corrections(w))
          out.push_back(py::dict(py::arg("id") = c.id, py::arg("missing") = c.missing));
        return out;
      }, "The map's corrections the camera makes where the robot starts, {id, missing} (moved: missing False), "
         "in the world's order; start_problem() has them")
      .def("revealed_at_start", &HiddenWorld::revealed_at_start,
           "Per hidden object: in plain view from where the robot starts (revealed before the first plan)")
      .def("visible", [](const HiddenWorld& w, const std::string& id, const std::string& keyplace,
                         const std::vector<std::string>& removed) {
        std::size_t h = 0;
        while (h < w.hidden() && w.hidden_id(h) != id) ++h;
        if (h == w.hidden()) throw Error("HiddenWorld.visible: '" + id + "' is not a hidden object");
        const int k = w.truth().keyplace_index(keyplace);
        if (k < 0) throw Error("HiddenWorld.visible: '" + keyplace + "' is not a key-place");
        return w.visible(h, k, removed);
      }, py::arg("id"), py::arg("keyplace"), py::arg("removed"),
         "Is hidden object `id` entirely in view from `keyplace` with the objects `removed` (ids) gone?")
      .def_property_readonly("builds", &HiddenWorld::builds, "problems built so far (one per revealed set)")
      .def_property_readonly("build_seconds", &HiddenWorld::build_seconds, "their seconds")
      .def_property_readonly("build_stages", &HiddenWorld::build_stages, "the stages each build ran");

  m.def("apply_corrections", [](SearchSession& session, builder::ProblemBuilder& builder, const std::string& entries,
                                bool moved_during_search) {
    session::apply_corrections(session, builder, entries, moved_during_search);
  }, py::arg("session"), py::arg("builder"), py::arg("entries"), py::kw_only(), py::arg("moved_during_search") = false,
        "Known objects found elsewhere or missing (a JSON list of {id, pose, container?} / {id, missing: true}), "
        "after observe(): merged by id into the session's corrections, the builder rebuilt with them and its "
        "problem handed to update_problem (C++ session::apply_corrections); moved_during_search: they may have "
        "moved at any moment, so a cell whose views they change counts as seen only if in view now");
  m.def("simulate_hidden_searches", [](HiddenWorld& world, const PlanView& plan, const std::vector<int>& target_cells,
                                       const std::string& planner, const AnyDict& settings,
                                       const py::typing::Optional<py::float_>& time_limit, std::uint64_t seed,
                                       bool replan, double pick_failure) {
    const SessionOptions o = options_from(planner.empty() ? plan.plan.planner : planner, settings, time_limit, -1,
                                          seed, replan);
    SimulationOptions so;
    so.pick_failure = pick_failure;
    so.seed = seed;
    bindings::Interruptible run;
    const std::vector<HiddenSearch> runs = run.run([&] {
      std::vector<HiddenSearch> out;
      for (std::size_t i = 0; i < target_cells.size(); ++i) {
        if (run.cancel()) throw Stopped(StopReason::cancelled, "simulate: cancelled");
        out.push_back(simulate_hidden_search(world, plan.plan, target_cells[i], o, so, i, &run.cancel()));
      }
      return out;
    });
    AnyDict d = run_arrays(runs);
    py::list reveals;
    for (const HiddenSearch& r : runs) {
      py::list events;
      for (const Reveal& v : r.reveals)
        events.append(py::dict(py::arg("step") = v.step, py::arg("objects") = v.objects, py::arg("moved") = v.moved,
                               py::arg("missing") = v.missing,
                               py::arg("plan_before") = v.plan_before, py::arg("plan_after") = v.plan_after,
                               py::arg("rebuild_s") = v.rebuild_s, py::arg("planning_s") = v.planning_s));
      reveals.append(events);
    }
    d["first_plan"] = runs.empty() ? std::vector<std::string>{} : runs[0].first_plan;
    d["reveals"] = reveals;
    return d;
  }, py::arg("world"), py::arg("plan"), py::arg("target_cells"), py::kw_only(), py::arg("planner") = "",
     py::arg("settings") = AnyDict(), py::arg("time_limit") = py::none(), py::arg("seed") = 1,
     py::arg("replan") = true, py::arg("pick_failure") = 0.0,
     "One simulated search per target cell (of world.truth), each a session from `plan` (of "
     "world.start_problem()) with perfect perception from the scene: the simulate_searches arrays, first_plan, "
     "and per run the reveals and corrections {step, objects, moved, missing, plan_before, plan_after, "
     "rebuild_s, planning_s}");

  m.def("simulate_searches", [](const PlanView& plan, const std::vector<int>& target_cells,
                                const std::string& planner, const AnyDict& settings,
                                const py::typing::Optional<py::float_>& time_limit, std::uint64_t seed, bool replan,
                                double pick_failure, const py::typing::Optional<builder::ProblemBuilder>& explored_arg) {
    builder::ProblemBuilder* explored = explored_arg.is_none() ? nullptr : explored_arg.cast<builder::ProblemBuilder*>();
    const Problem& problem = plan.source();
    const SessionOptions o = options_from(planner.empty() ? plan.plan.planner : planner, settings, time_limit, -1,
                                          seed, replan);
    SimulationOptions so;
    so.pick_failure = pick_failure;
    so.seed = seed;
    StepMotions motions;
    Placer placer;
    if (explored) {
      motions = motions_from_report(explored->report());
      placer = explored_placer(std::shared_ptr<builder::ProblemBuilder>(explored, [](builder::ProblemBuilder*) {}));
    }
    bindings::Interruptible run;
    std::vector<SimulatedSearch> runs;
    double expected = 0;
    run.run([&] {
      runs.reserve(target_cells.size());
      for (std::size_t i = 0; i < target_cells.size(); ++i) {
        if (run.cancel()) throw Stopped(StopReason::cancelled, "simulate: cancelled");
        runs.push_back(simulate_search(problem, plan.plan, target_cells[i], o, so, i, &run.cancel(), motions, placer));
      }
      expected = expected_time_with_placer(problem, plan.plan, motions, placer);
      return 0;
    });
    AnyDict d = run_arrays(runs);
    d["expected_time"] = py::float_(expected);
    return d;
  }, py::arg("plan"), py::arg("target_cells"), py::kw_only(), py::arg("planner") = "",
     py::arg("settings") = AnyDict(), py::arg("time_limit") = py::none(), py::arg("seed") = 1,
     py::arg("replan") = true, py::arg("pick_failure") = 0.0, py::arg("explored") = py::none(),
     "One simulated search per target cell, each a session from `plan` with perfect perception from the "
     "problem's views: arrays time_to_find, found, steps, replans, pick_failures, planning_time_s, and "
     "expected_time, the plan's with the places chosen (objsearch.simulate draws the cells and sums up). "
     "`explored`: the ProblemBuilder that made the plan's problem (strategy 'explored' with placement "
     "surfaces): each pick's place is chosen in explored space, with its time");
}
