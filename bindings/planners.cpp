// Planning from Python: the GIL is released while C++ plans, and Ctrl-C
// stops the search through the termination condition's cancel flag.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <future>
#include <thread>

#include "objsearch/error.hpp"
#include "objsearch/planners/planner.hpp"
#include "objsearch/problem/json.hpp"

namespace py = pybind11;
using namespace objsearch;

py::list steps_to_python(const Problem& p, const std::vector<Step>& steps);

namespace {

Settings settings_from_python(const py::dict& d) {
  Settings s;
  for (auto [k, v] : d) {
    std::string key = py::str(k);
    if (py::isinstance<py::bool_>(v)) s[key] = v.cast<bool>() ? 1.0 : 0.0;
    else if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) s[key] = v.cast<double>();
    else if (py::isinstance<py::str>(v)) s[key] = v.cast<std::string>();
    else throw Error("setting '" + key + "' must be a number, a bool or a string");
  }
  return s;
}

py::dict improvement_dict(const Improvement& i) {
  py::dict d;
  d["time_s"] = i.time_s;
  d["cost"] = i.cost;
  d["bound"] = i.bound;
  d["epsilon"] = i.epsilon;
  d["expanded"] = i.expanded;
  return d;
}

py::dict plan_to_python(const Problem& p, const Plan& plan) {
  py::dict d;
  d["planner"] = plan.planner;
  d["status"] = to_string(plan.status);
  d["steps"] = steps_to_python(p, plan.steps);
  d["cost"] = plan.cost;
  d["expected_time"] = plan.expected_time;
  py::dict stats;
  stats["planning_time_s"] = plan.stats.planning_time_s;
  stats["expanded"] = plan.stats.expanded;
  stats["generated"] = plan.stats.generated;
  if (plan.stats.lower_bound >= 0) stats["lower_bound"] = plan.stats.lower_bound;
  for (const auto& [k, v] : plan.stats.extra) stats[k.c_str()] = v;
  d["stats"] = stats;
  d["message"] = plan.message;
  py::list improvements;
  for (const Improvement& i : plan.improvements) improvements.append(improvement_dict(i));
  d["improvements"] = improvements;
  d["json"] = plan_to_json(p, plan);
  return d;
}

}  // namespace

void init_planners(py::module_& m) {
  m.def("planners", [] {
    py::list out;
    for (const PlannerInfo& info : planner_list()) {
      py::dict d;
      d["name"] = info.name;
      d["description"] = info.description;
      d["single_keyplace_only"] = info.single_keyplace_only;
      d["proves_optimality"] = info.proves_optimality;
      py::list settings;
      for (const PlannerSetting& s : info.settings) {
        py::dict sd;
        sd["name"] = s.name;
        sd["default"] = s.default_value;
        sd["description"] = s.description;
        settings.append(sd);
      }
      d["settings"] = settings;
      out.append(d);
    }
    return out;
  });

  m.def("plan", [](const Problem& problem, const std::string& planner, const py::dict& settings_dict,
                   py::object time_limit, long long max_expansions, double memory_limit_mb,
                   py::object on_improvement) {
    Settings settings = settings_from_python(settings_dict);
    std::atomic<bool> cancel{false};
    Termination term;
    if (!time_limit.is_none()) {
      term.time_limit_s = time_limit.cast<double>();
      if (!(term.time_limit_s >= 0)) throw Error("time_limit must be a non-negative number of seconds");
    }
    term.max_expansions = max_expansions;
    if (memory_limit_mb > 0) term.memory_limit_bytes = static_cast<std::size_t>(memory_limit_mb * 1048576.0);
    term.cancel = &cancel;

    // Plan on a worker thread; this thread keeps the GIL only to look for
    // signals every 20 ms, and on Ctrl-C sets the cancel flag and waits.
    // An anytime planner's reports go to the Python callback, under the GIL;
    // an exception there cancels the search and is raised afterwards.
    py::object callback_error;
    ImprovementCallback report;
    if (!on_improvement.is_none())
      report = [&](const Improvement& i) {
        py::gil_scoped_acquire gil;
        if (callback_error) return;
        try {
          on_improvement(improvement_dict(i));
        } catch (py::error_already_set& e) {
          callback_error = py::reinterpret_borrow<py::object>(e.value());
          cancel = true;
        }
      };
    std::promise<Plan> promise;
    std::future<Plan> result = promise.get_future();
    std::thread worker([&] {
      try {
        promise.set_value(objsearch::plan(problem, planner, settings, term, report));
      } catch (...) {
        promise.set_exception(std::current_exception());
      }
    });
    bool interrupted = false;
    for (;;) {
      bool ready;
      {
        py::gil_scoped_release release;
        ready = result.wait_for(std::chrono::milliseconds(20)) == std::future_status::ready;
      }
      if (ready) break;
      if (PyErr_CheckSignals() != 0) {
        interrupted = true;
        cancel = true;
        py::gil_scoped_release release;
        result.wait();
        break;
      }
    }
    worker.join();
    if (interrupted) throw py::error_already_set();
    if (callback_error) {
      PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(callback_error.ptr())), callback_error.ptr());
      throw py::error_already_set();
    }
    Plan plan = result.get();  // rethrows the planner's Error
    return plan_to_python(problem, plan);
  }, py::arg("problem"), py::arg("planner"), py::arg("settings") = py::dict(), py::arg("time_limit") = py::none(),
     py::arg("max_expansions") = -1, py::arg("memory_limit_mb") = 0.0,
     py::arg("on_improvement") = py::none());

  m.def("load_plan_steps", [](const Problem& problem, const std::string& path) {
    Plan plan = read_plan_file(problem, path);
    std::vector<std::pair<std::string, std::string>> out;
    for (const Step& s : plan.steps)
      out.emplace_back(s.action == Step::Action::Move ? "move" : "pick",
                       s.action == Step::Action::Move ? problem.keyplaces.at(s.target).id : problem.objects.at(s.target).id);
    return out;
  }, py::arg("problem"), py::arg("path"), "The steps of an objsearch.plan/1 file, as (action, id)");
}
