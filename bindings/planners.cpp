// Planning from Python: typed plans, the planners' typed parameters, and
// plan() with the GIL released and Ctrl-C stopping the search.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/typing.h>

#include <cmath>
#include <optional>

#include "interruptible.hpp"
#include "objsearch/error.hpp"
#include "objsearch/planners/planner.hpp"
#include "objsearch/problem/json.hpp"
#include "paths.hpp"
#include "plan_types.hpp"

namespace py = pybind11;
using namespace objsearch;
using objsearch::bindings::PlanView;
using objsearch::bindings::StepView;

namespace {

/// A comparison's result: a bool, or NotImplemented for other types (as
/// Python's own object.__eq__, whose stub says bool).
class Comparison : public py::object {
  PYBIND11_OBJECT_DEFAULT(Comparison, object, bindings::any_object)
  using object::object;
};

}  // namespace

namespace pybind11::detail {
template <>
struct handle_type_name<Comparison> {
  static constexpr auto name = const_name("bool");
};
}  // namespace pybind11::detail

namespace {

/// An enum whose members print as their names and compare equal to them,
/// so that `plan.status == "optimal"` reads as it should. (Assigned, not
/// def'd: def would add overloads to pybind11's own __eq__, not replace it.)
template <class E>
void named_like_strings(py::enum_<E>& e) {
  e.attr("__str__") =
      py::cpp_function([](E v) { return std::string(to_string(v)); }, py::name("__str__"), py::is_method(e));
  e.attr("__eq__") = py::cpp_function(
      [](E v, const py::object& other) -> Comparison {
        if (py::isinstance<py::str>(other)) return py::bool_(other.cast<std::string>() == to_string(v));
        if (py::isinstance<E>(other)) return py::bool_(other.cast<E>() == v);
        return py::reinterpret_borrow<py::object>(Py_NotImplemented);
      },
      py::name("__eq__"), py::is_method(e), py::arg("other"));
  e.attr("__ne__") = py::cpp_function(
      [](const py::object& self, const py::object& other) -> Comparison {
        py::object eq = self.attr("__eq__")(other);
        if (eq.is(py::reinterpret_borrow<py::object>(Py_NotImplemented))) return eq;
        return py::bool_(!eq.cast<bool>());
      },
      py::name("__ne__"), py::is_method(e), py::arg("other"));
  e.attr("__hash__") = py::cpp_function([](E v) { return py::hash(py::str(to_string(v))); }, py::name("__hash__"),
                                        py::is_method(e));
}

ParameterValues values_from_python(const py::dict& d) {
  ParameterValues s;
  for (auto [k, v] : d) {
    std::string key = py::str(k);
    if (py::isinstance<py::bool_>(v)) s[key] = v.cast<bool>() ? 1.0 : 0.0;
    else if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) s[key] = v.cast<double>();
    else if (py::isinstance<py::str>(v)) s[key] = v.cast<std::string>();
    else throw Error("setting '" + key + "' must be a number, a bool or a string");
  }
  return s;
}

using AnyDict = py::typing::Dict<py::str, py::object>;

std::optional<double> optional_number(double v, bool present) {
  return present ? std::optional<double>(v) : std::nullopt;
}

void bind_enums(py::module_& m) {
  py::enum_<Status> status(m, "Status", "What a plan is: proven optimal, bounded, feasible, or why there is none");
  for (Status s : {Status::optimal, Status::bounded, Status::feasible, Status::timeout, Status::infeasible,
                   Status::out_of_memory, Status::cancelled})
    status.value(to_string(s), s);
  named_like_strings(status);
  py::enum_<StopReason> stop(m, "StopReason", "Why a planner stopped before it finished (none: it finished)");
  for (StopReason r : {StopReason::none, StopReason::time, StopReason::expansions, StopReason::memory,
                       StopReason::cancelled})
    stop.value(to_string(r), r);
  named_like_strings(stop);
}

void bind_plan(py::module_& m) {
  py::class_<Improvement>(m, "Improvement", "An improved solution of an anytime planner")
      .def_readonly("time_s", &Improvement::time_s)
      .def_readonly("cost", &Improvement::cost)
      .def_readonly("bound", &Improvement::bound, "proven: cost <= bound x the optimum of the searched space")
      .def_readonly("epsilon", &Improvement::epsilon, "ARA*'s inflation when it was found")
      .def_readonly("expanded", &Improvement::expanded)
      .def("__eq__", [](const Improvement& a, const py::object& other) -> Comparison {
        if (!py::isinstance<Improvement>(other)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        const Improvement& b = other.cast<const Improvement&>();
        return py::bool_(a.time_s == b.time_s && a.cost == b.cost && a.bound == b.bound && a.epsilon == b.epsilon &&
                         a.expanded == b.expanded);
      }, py::arg("other"))
      .def("__repr__", [](const Improvement& i) {
        return "Improvement(time_s=" + std::to_string(i.time_s) + ", cost=" + std::to_string(i.cost) +
               ", bound=" + std::to_string(i.bound) + ", epsilon=" + std::to_string(i.epsilon) + ")";
      });
  py::class_<StepView>(m, "Step", "One step of a plan")
      .def_readonly("action", &StepView::action, "'move' or 'pick'")
      .def_readonly("target", &StepView::target, "key-place id for a move, object id for a pick")
      .def_readonly("duration", &StepView::duration, "seconds")
      .def_readonly("revealed", &StepView::revealed, "weight revealed at the end of the step")
      .def("__str__", [](const StepView& s) { return s.action + " " + s.target; })
      .def("__repr__", [](const StepView& s) { return "Step('" + s.action + "', '" + s.target + "')"; })
      .def("__eq__", [](const StepView& a, const py::object& other) -> Comparison {
        if (!py::isinstance<StepView>(other)) return py::reinterpret_borrow<py::object>(Py_NotImplemented);
        const StepView& b = other.cast<const StepView&>();
        return py::bool_(a.action == b.action && a.target == b.target && a.duration == b.duration &&
                         a.revealed == b.revealed);
      }, py::arg("other"));
  py::class_<PlanStats>(m, "PlanStats", "What the search spent (no claim rests on these)")
      .def_readonly("planning_time_s", &PlanStats::planning_time_s)
      .def_readonly("expanded", &PlanStats::expanded)
      .def_readonly("generated", &PlanStats::generated)
      .def_readonly("nodes", &PlanStats::nodes)
      .def_readonly("memory_bytes", &PlanStats::memory_bytes)
      .def_readonly("counters", &PlanStats::counters, "planner-specific counts (components, containers, ...)");
  py::class_<PlanView>(m, "Plan", "A plan: its steps, cost, and what the planner proved")
      .def_property_readonly("planner", [](const PlanView& v) { return v.plan.planner; })
      .def_property_readonly("status", [](const PlanView& v) { return v.plan.status; })
      .def_property_readonly("steps", [](const PlanView& v) { return bindings::step_views(v.source(), v.plan.steps); })
      .def_property_readonly("cost", [](const PlanView& v) { return v.plan.cost; })
      .def_property_readonly("expected_time", [](const PlanView& v) { return v.plan.expected_time; },
                             "expected time to find the target (cost / total weight)")
      .def_property_readonly("lower_bound", [](const PlanView& v) {
        return optional_number(v.plan.lower_bound, v.plan.lower_bound >= 0);
      }, "proven lower bound on the optimal cost, or None")
      .def_property_readonly("bound", [](const PlanView& v) {
        return optional_number(v.plan.bound, std::isfinite(v.plan.bound));
      }, "proven: cost <= bound x the optimum (1 when optimal), or None")
      .def_property_readonly("space_bound", [](const PlanView& v) {
        return optional_number(v.plan.space_bound, std::isfinite(v.plan.space_bound));
      }, "Omega^2: the proven factor within the plans its hierarchy searches, or None")
      .def_property_readonly("stop_reason", [](const PlanView& v) { return v.plan.stop_reason; })
      .def_property_readonly("fallback", [](const PlanView& v) -> std::optional<std::string> {
        return v.plan.fallback.empty() ? std::nullopt : std::optional<std::string>(v.plan.fallback);
      }, "the planner this one handed the problem to, or None")
      .def_property_readonly("fallback_reason", [](const PlanView& v) { return v.plan.fallback_reason; })
      .def_property_readonly("stats", [](const PlanView& v) { return v.plan.stats; })
      .def_property_readonly("message", [](const PlanView& v) { return v.plan.message; })
      .def_property_readonly("improvements", [](const PlanView& v) { return v.plan.improvements; },
                             "anytime planners: every improved solution, in order")
      .def("step_pairs", [](const PlanView& v) {
        std::vector<std::pair<std::string, std::string>> out;
        for (const StepView& s : bindings::step_views(v.source(), v.plan.steps)) out.emplace_back(s.action, s.target);
        return out;
      }, "the steps as (action, id) pairs")
      .def("to_json", [](const PlanView& v, int indent) { return plan_to_json(v.source(), v.plan, indent); },
           py::arg("indent") = 1, "objsearch.plan/1 text")
      .def("to_dict", [](const PlanView& v) {
        return AnyDict(py::module_::import("json").attr("loads")(plan_to_json(v.source(), v.plan, -1)));
      }, "the dict form of the objsearch.plan/1 JSON")
      .def("__repr__", [](const PlanView& v) {
        return "<objsearch.Plan by " + v.plan.planner + ": " + to_string(v.plan.status) + ", " +
               std::to_string(v.plan.steps.size()) + " steps, expected time " + std::to_string(v.plan.expected_time) +
               " s>";
      });
}

void bind_planner_info(py::module_& m) {
  py::class_<ParameterInfo>(m, "ParameterInfo", "A planner's setting")
      .def_readonly("name", &ParameterInfo::name)
      .def_property_readonly("type", [](const ParameterInfo& p) { return std::string(to_string(p.type)); })
      .def_readonly("default", &ParameterInfo::default_value)
      .def_readonly("choices", &ParameterInfo::choices)
      .def_readonly("doc", &ParameterInfo::doc)
      .def_property_readonly("range", &ParameterInfo::range, "the rule a value must meet, in words")
      .def("to_dict", [](const ParameterInfo& p) {
        AnyDict d;
        d["name"] = p.name;
        d["type"] = to_string(p.type);
        d["default"] = p.default_value;
        d["range"] = p.range();
        d["doc"] = p.doc;
        if (p.type == ParameterType::choice) d["choices"] = p.choices;
        return d;
      });
  py::class_<PlannerInfo>(m, "PlannerInfo", "A registered planner")
      .def_readonly("name", &PlannerInfo::name)
      .def_readonly("description", &PlannerInfo::description)
      .def_readonly("single_keyplace_only", &PlannerInfo::single_keyplace_only)
      .def_readonly("proves_optimality", &PlannerInfo::proves_optimality)
      .def_readonly("anytime", &PlannerInfo::anytime)
      .def_readonly("parameters", &PlannerInfo::parameters)
      .def("to_dict", [](const py::object& self) {
        const PlannerInfo& i = self.cast<const PlannerInfo&>();
        AnyDict d;
        d["name"] = i.name;
        d["description"] = i.description;
        d["single_keyplace_only"] = i.single_keyplace_only;
        d["proves_optimality"] = i.proves_optimality;
        d["anytime"] = i.anytime;
        py::typing::List<AnyDict> params;
        for (py::handle p : self.attr("parameters")) params.append(p.attr("to_dict")());
        d["parameters"] = params;
        return d;
      });
}

}  // namespace

void init_planners(py::module_& m) {
  bind_enums(m);
  bind_plan(m);
  bind_planner_info(m);
  m.def("planners", &planner_list, "Every planner, in a fixed order");

  m.def("plan", [](const bindings::ProblemObject& problem, const std::string& planner, const AnyDict& settings,
                   const py::typing::Optional<py::float_>& time_limit, long long max_expansions, double memory_limit_mb,
                   std::uint64_t seed, int threads,
                   const py::typing::Optional<py::typing::Callable<void(Improvement)>>& on_improvement) {
    const Problem& p = problem.cast<const Problem&>();
    const ParameterValues values = values_from_python(settings);
    bindings::Interruptible run;
    RunContext ctx;
    ctx.seed = seed;
    if (threads < 0) throw Error("threads must be >= 0 (0: every core)");
    ctx.threads = threads;
    ctx.termination.time_limit_s = bindings::time_limit_seconds(time_limit);
    ctx.termination.max_expansions = max_expansions;
    if (memory_limit_mb < 0) throw Error("memory_limit_mb must be >= 0 (0: no limit)");
    if (memory_limit_mb > 0)
      ctx.termination.memory_limit_bytes = std::max<std::size_t>(1, static_cast<std::size_t>(memory_limit_mb * 1048576.0));
    ctx.termination.cancel = &run.cancel();
    ctx.on_improvement = run.callback<const Improvement&>(on_improvement);
    Plan plan = run.run([&] { return objsearch::plan(p, planner, values, ctx); });
    return PlanView{std::move(plan), problem};
  }, py::arg("problem"), py::arg("planner"), py::kw_only(), py::arg("settings") = AnyDict(),
     py::arg("time_limit") = py::none(), py::arg("max_expansions") = -1, py::arg("memory_limit_mb") = 0.0,
     py::arg("seed") = 1, py::arg("threads") = 0, py::arg("on_improvement") = py::none(),
     "Plan with the named planner; the GIL is released and Ctrl-C stops it (KeyboardInterrupt)");

  m.def("load_plan", [](const bindings::ProblemObject& problem, const bindings::PathLike& path) {
    return PlanView{read_plan_file(problem.cast<const Problem&>(), bindings::path_of(path)), problem};
  }, py::arg("problem"), py::arg("path"), "An objsearch.plan/1 file, its steps resolved against the problem");
}
