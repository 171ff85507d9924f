// Scenes (YAML files, generators) and the scene -> problem builder.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/error.hpp"
#include "objsearch/generators/scenes.hpp"
#include "objsearch/geometry/scene_io.hpp"

namespace py = pybind11;
using namespace objsearch;

namespace {

py::dict report_dict(const builder::BuildReport& r) {
  py::dict d;
  d["cells"] = r.cells;
  d["cells_dropped_colliding"] = r.cells_dropped_colliding;
  d["cells_unseen"] = r.cells_unseen;
  d["cells_seen_at_start"] = r.cells_seen_at_start;
  d["weight_total"] = r.weight_total;
  d["weight_unseen"] = r.weight_unseen;
  d["weight_seen_at_start"] = r.weight_seen_at_start;
  d["container_keyplaces"] = r.container_keyplaces;
  d["viewpoints"] = r.viewpoints;
  d["viewpoint_samples"] = r.viewpoint_samples;
  d["open_uncovered"] = r.open_uncovered;
  d["segments"] = r.segments;
  d["seconds"] = py::dict(py::arg("cells") = r.seconds_cells, py::arg("ray_scene") = r.seconds_rays,
                          py::arg("keyplaces") = r.seconds_keyplaces, py::arg("views") = r.seconds_views,
                          py::arg("trace") = r.seconds_trace, py::arg("motion") = r.seconds_motion);
  return d;
}

}  // namespace

void init_scene(py::module_& m) {
  py::class_<geometry::Scene>(m, "Scene", "A 3D scene (docs/scene-format.md)")
      .def_readonly("name", &geometry::Scene::name)
      .def_readonly("source", &geometry::Scene::source)
      .def_property_readonly("num_objects", [](const geometry::Scene& s) { return s.objects.size(); })
      .def_property_readonly("num_containers", [](const geometry::Scene& s) { return s.containers.size(); })
      .def_property_readonly("object_ids", [](const geometry::Scene& s) {
        std::vector<std::string> ids;
        for (const auto& o : s.objects) ids.push_back(o.id);
        return ids;
      })
      .def_property_readonly("container_ids", [](const geometry::Scene& s) {
        std::vector<std::string> ids;
        for (const auto& c : s.containers) ids.push_back(c.id);
        return ids;
      });
  m.def("load_scene", [](const std::string& path, const std::vector<std::string>& search_paths) {
    geometry::SceneLoadOptions o;
    o.search_paths = search_paths;
    return geometry::load_scene(path, o);
  }, py::arg("path"), py::arg("search_paths") = std::vector<std::string>{});
  m.def("save_scene", &geometry::save_scene, py::arg("scene"), py::arg("path"));
  m.def("build_problem", [](const geometry::Scene& scene, int threads, std::uint64_t seed,
                            std::function<void(const std::string&, double)> progress, const std::string& method) {
    builder::BuildOptions o;
    o.threads = threads;
    if (method == "plain") o.occlusion.trace.method = perception::TraceMethod::Plain;
    else if (method != "coherent") throw Error("build_problem: method '" + method + "' is not one of coherent, plain");
    o.keyplaces.seed = seed;
    builder::BuildReport report;
    Problem p;
    if (progress) {
      // Progress comes from the building thread (the GIL is released): take
      // the GIL for the call; a raised exception (Ctrl-C) aborts the build.
      o.progress = [&](const std::string& stage, double f) {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        progress(stage, f);
      };
    }
    {
      py::gil_scoped_release release;
      p = builder::build_problem(scene, o, &report);
    }
    return py::make_tuple(p, report_dict(report));
  }, py::arg("scene"), py::arg("threads") = 0, py::arg("seed") = 1, py::arg("progress") = nullptr,
     py::arg("method") = "coherent",
     "Scene -> (Problem, report): cells, key-places, occluder sets, motion times");
  py::module_ g = m.attr("generators").cast<py::module_>();
  g.def("tabletop_scene", [](std::uint64_t seed, int num_objects) {
    generators::TabletopSceneOptions o;
    o.num_objects = num_objects;
    return generators::tabletop_scene(seed, o);
  }, py::arg("seed"), py::arg("num_objects") = 6);
  g.def("shelf_scene", &generators::shelf_scene);
  g.def("cabinet_scene", &generators::cabinet_scene);
  g.def("fridge_scene", &generators::fridge_scene);
  g.def("home_scene", [](const std::string& domain, std::uint64_t seed) { return generators::home_scene(domain, seed); },
        py::arg("domain"), py::arg("seed") = 1);
}
