// Problem, Plan, Step and evaluation.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/typing.h>

#include "objsearch/error.hpp"
#include "objsearch/problem/compiled.hpp"
#include "objsearch/problem/evaluate.hpp"
#include "objsearch/problem/id_index.hpp"
#include "objsearch/problem/json.hpp"
#include "objsearch/problem/validate.hpp"
#include "interruptible.hpp"
#include "paths.hpp"
#include "plan_types.hpp"

namespace py = pybind11;
using namespace objsearch;

namespace objsearch::bindings {

std::vector<Step> steps_from_pairs(const Problem& p, const std::vector<std::pair<std::string, std::string>>& items) {
  const IdIndex ids(p);
  std::vector<Step> steps;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto& [action, id] = items[i];
    std::string at = "steps[" + std::to_string(i) + "]";
    if (action == "move") {
      int k = ids.keyplace(id);
      if (k < 0) throw Error(at + ": names no key-place ('" + id + "')");
      steps.push_back(Step::move(k));
    } else if (action == "pick") {
      int o = ids.object(id);
      if (o < 0) throw Error(at + ": names no object ('" + id + "')");
      steps.push_back(Step::pick(o));
    } else {
      throw Error(at + ": action must be 'move' or 'pick', not '" + action + "'");
    }
  }
  return steps;
}

std::vector<StepView> step_views(const Problem& p, const std::vector<Step>& steps) {
  std::vector<StepView> out;
  for (const Step& s : steps) {
    const bool move = s.action == Step::Action::Move;
    out.push_back({move ? "move" : "pick", move ? p.keyplaces.at(s.target).id : p.objects.at(s.target).id,
                   s.duration, s.revealed});
  }
  return out;
}

}  // namespace objsearch::bindings

namespace {

using AnyDict = py::typing::Dict<py::str, py::object>;

AnyDict evaluation_dict(const Problem& p, const Evaluation& ev) {
  AnyDict d;
  d["cost"] = ev.cost;
  d["expected_time"] = ev.expected_time;
  d["total_weight"] = ev.total_weight;
  d["steps"] = bindings::step_views(p, ev.steps);
  d["reveal_time"] = py::array_t<double>(ev.reveal_time.size(), ev.reveal_time.data());
  d["complete_after"] = ev.complete_after;
  return d;
}

py::object json_module() { return py::module_::import("json"); }

CellEncoding cell_encoding(const std::string& name) {
  if (name == "list") return CellEncoding::List;
  if (name == "runs") return CellEncoding::Runs;
  throw Error("cells: must be 'list' or 'runs', not '" + name + "'");
}

}  // namespace

void init_problem(py::module_& m) {
  py::class_<Problem>(m, "Problem", "A search problem (objsearch.problem/1), validated")
      .def_static("from_json", [](const std::string& text, const std::string& source) {
        return bindings::run_polled([&] { return problem_from_json(text, source); });
      }, py::arg("text"), py::arg("source") = "<problem>",
                  "Parse and validate a problem from JSON text (Ctrl-C stops it)")
      .def("to_json", [](const Problem& p, int indent, const std::string& cells) {
        return problem_to_json(p, indent, cell_encoding(cells));
      }, py::arg("indent") = 1, py::arg("cells") = "list",
           "The problem's JSON text; cells='runs' writes the compact form (cell_views + cell_runs)")
      .def_static("from_dict", [](const py::object& data) {
        const std::string text = json_module().attr("dumps")(data).cast<std::string>();
        return bindings::run_polled([&] { return problem_from_json(text, "<dict>"); });
      }, py::arg("data"), "A problem from the dict form of its JSON (validated)")
      .def("to_dict", [](const Problem& p) { return AnyDict(json_module().attr("loads")(problem_to_json(p, -1))); },
           "The dict form of the problem's JSON (objsearch.problem/1)")
      .def_property_readonly("meta", [](const Problem& p) -> py::object {
        py::dict extra = json_module().attr("loads")(p.extra_json);
        return extra.contains("meta") ? py::object(extra["meta"]) : py::object(py::dict());
      }, "The file's `meta` object (what the builder recorded), {} when absent")
      .def_readonly("name", &Problem::name)
      .def_readonly("extra_json", &Problem::extra_json,
                    "The file's unknown top-level keys (meta, ...) as JSON object text")
      .def_property_readonly("keyplaces", [](const Problem& p) {
        py::typing::List<py::typing::Tuple<py::str, py::str>> out;
        for (const Keyplace& k : p.keyplaces) out.append(py::make_tuple(k.id, to_string(k.kind)));
        return out;
      }, "(id, kind) of each key-place")
      .def_property_readonly("start", [](const Problem& p) { return p.keyplaces.at(p.start).id; })
      .def_property_readonly("object_ids", [](const Problem& p) {
        std::vector<std::string> ids;
        for (const Object& o : p.objects) ids.push_back(o.id);
        return ids;
      })
      .def_property_readonly("num_cells", [](const Problem& p) { return p.cells.size(); })
      .def_property_readonly("num_groups", [](const Problem& p) { return compile(p).groups.size(); },
                             "cells merged by identical views")
      .def_property_readonly("total_weight", &Problem::total_weight)
      .def_property_readonly("single_keyplace", &Problem::single_keyplace)
      .def_property_readonly("travel_time", [](py::object self) {
        const Problem& p = self.cast<const Problem&>();
        const std::size_t K = p.keyplaces.size();
        py::array_t<double> a({K, K});
        auto v = a.mutable_unchecked<2>();
        for (std::size_t i = 0; i < K; ++i)
          for (std::size_t j = 0; j < K; ++j) v(i, j) = p.travel_time[i][j];
        return a;
      }, "travel times as a new (K, K) array")
      .def_property_readonly("cell_weights", [](py::object self) {
        // A read-only view into the cells (strided: one double per Cell),
        // kept alive by the problem; no copy.
        const Problem& p = self.cast<const Problem&>();
        if (p.cells.empty()) return py::array_t<double>(0);
        py::array_t<double> a({p.cells.size()}, {sizeof(Cell)}, &p.cells[0].weight, self);
        py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
        return a;
      }, "cell weights as a read-only numpy view (no copy)")
      .def("with_cell_weights", [](const Problem& p, py::array_t<double, py::array::c_style | py::array::forcecast> w) {
        if (w.ndim() != 1 || static_cast<std::size_t>(w.shape(0)) != p.cells.size())
          throw Error("with_cell_weights: need one weight per cell (" + std::to_string(p.cells.size()) + ")");
        Problem q = p;
        auto v = w.unchecked<1>();
        for (std::size_t c = 0; c < q.cells.size(); ++c) q.cells[c].weight = v(c);
        validate(q, "with_cell_weights");
        return q;
      }, py::arg("weights"), "a copy with new cell weights (e.g. a semantic prior), validated")
      .def("__repr__", [](const Problem& p) {
        return "<objsearch.Problem '" + p.name + "': " + std::to_string(p.keyplaces.size()) + " key-places, " +
               std::to_string(p.objects.size()) + " objects, " + std::to_string(p.cells.size()) + " cells>";
      });

  m.def("load_problem", [](const bindings::PathLike& path, const py::typing::Optional<py::float_>& time_limit) {
    const std::string file = bindings::path_of(path);
    return bindings::run_polled([&] { return read_problem_file(file); }, bindings::time_limit_seconds(time_limit));
  }, py::arg("path"), py::kw_only(), py::arg("time_limit") = py::none(),
        "Read and validate a problem file; Ctrl-C stops it (KeyboardInterrupt), and so does time_limit "
        "(seconds: objsearch.Stopped)");
  m.def("save_problem", [](const Problem& p, const bindings::PathLike& path, const std::string& cells) {
    write_problem_file(p, bindings::path_of(path), cell_encoding(cells));
  }, py::arg("problem"), py::arg("path"), py::kw_only(), py::arg("cells") = "runs",
        "Write a problem file atomically (never half-written): cells='runs', the compact form, or 'list'; "
        "a name ending in .gz is written gzip-compressed");
}

// After init_planners: the signature names Plan, which must be bound first.
void init_evaluate(py::module_& m) {
  m.def("evaluate", [](const Problem& p, const bindings::PlanView& plan) {
    return evaluation_dict(p, evaluate(p, plan.plan.steps));
  }, py::arg("problem"), py::arg("plan"));
  m.def("evaluate", [](const Problem& p, const std::vector<std::pair<std::string, std::string>>& items) {
    return evaluation_dict(p, evaluate(p, bindings::steps_from_pairs(p, items)));
  }, py::arg("problem"), py::arg("steps"),
     "Cost, expected time, per-step durations and per-cell reveal times (numpy) of a Plan or of (action, id) "
     "steps; illegal or incomplete plans raise Error");
}
