// Scenes (YAML files, generators) and the scene -> problem builder.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/error.hpp"
#include "objsearch/geometry/collision.hpp"
#include "objsearch/robot/robot_model.hpp"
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
  d["cells_unreachable"] = r.cells_unreachable;
  d["weight_unreachable"] = r.weight_unreachable;
  d["objects_unpickable"] = r.objects_unpickable;
  d["grasps"] = r.grasps;
  d["base_closures"] = r.base_closures;
  py::array_t<double> centres({static_cast<py::ssize_t>(r.cell_centres.size()), py::ssize_t{3}});
  auto c = centres.mutable_unchecked<2>();
  for (std::size_t i = 0; i < r.cell_centres.size(); ++i)
    for (int k = 0; k < 3; ++k) c(static_cast<py::ssize_t>(i), k) = r.cell_centres[i][k];
  d["cell_centres"] = centres;
  py::array_t<bool> occluded(static_cast<py::ssize_t>(r.cell_occluded.size()));
  auto o = occluded.mutable_unchecked<1>();
  for (std::size_t i = 0; i < r.cell_occluded.size(); ++i) o(static_cast<py::ssize_t>(i)) = r.cell_occluded[i];
  d["cell_occluded"] = occluded;
  d["seconds"] = py::dict(py::arg("cells") = r.seconds_cells, py::arg("ray_scene") = r.seconds_rays,
                          py::arg("keyplaces") = r.seconds_keyplaces, py::arg("views") = r.seconds_views,
                          py::arg("trace") = r.seconds_trace, py::arg("picks") = r.seconds_picks,
                          py::arg("swept") = r.seconds_swept, py::arg("base") = r.seconds_base,
                          py::arg("assemble") = r.seconds_assemble);
  return d;
}

/// The outline of a local box under a pose, seen from above: the corners
/// of its bottom face in x-y (exact for upright boxes), and its z range.
py::tuple outline(const std::string& id, const geometry::Aabb& local, const geometry::Pose& pose) {
  py::array_t<double> corners({py::ssize_t{4}, py::ssize_t{2}});
  auto c = corners.mutable_unchecked<2>();
  const double xs[4] = {local.lo.x(), local.hi.x(), local.hi.x(), local.lo.x()};
  const double ys[4] = {local.lo.y(), local.lo.y(), local.hi.y(), local.hi.y()};
  for (int k = 0; k < 4; ++k) {
    const geometry::Vec3 w = pose * geometry::Vec3(xs[k], ys[k], local.lo.z());
    c(k, 0) = w.x();
    c(k, 1) = w.y();
  }
  const geometry::Aabb world = geometry::transformed_bounds(local, pose);
  return py::make_tuple(id, corners, world.lo.z(), world.hi.z());
}

py::dict footprints(const geometry::Scene& s) {
  py::list statics, regions, objects, floor;
  for (const auto& p : s.statics) statics.append(outline(p.name, p.shape.local_bounds(), p.pose));
  for (const auto& c : s.containers)
    for (const auto& r : c.regions) {
      const geometry::Aabb local{-r.size / 2, r.size / 2};
      regions.append(outline(c.id, local, r.pose));
    }
  for (const auto& o : s.objects) objects.append(outline(o.id, o.shape.local_bounds(), o.pose));
  for (const auto& a : s.floor.areas) floor.append(outline("floor", geometry::Aabb{-a.size / 2, a.size / 2}, a.pose));
  py::dict d;
  d["statics"] = statics;
  d["regions"] = regions;
  d["objects"] = objects;
  d["floor"] = floor;
  return d;
}

}  // namespace

void init_scene(py::module_& m) {
  py::class_<geometry::Scene>(m, "Scene", "A 3D scene (docs/scene-format.md)")
      .def_readonly("name", &geometry::Scene::name)
      .def_readonly("source", &geometry::Scene::source)
      .def("footprints", &footprints,
           "Top-down outlines for pictures: dict of lists of (id, (4, 2) corners, z_low, z_high) for "
           "'statics', 'regions' (id: container), 'objects', 'floor'")
      .def_property_readonly("start", [](const geometry::Scene& s) { return std::vector<double>{s.start.x(), s.start.y(), s.start.z()}; })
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
                            std::function<void(const std::string&, double)> progress, const std::string& method,
                            const std::string& robot, py::object robot_model, std::vector<std::string> search_paths) {
    builder::BuildOptions o;
    o.threads = threads;
    if (method == "plain") o.occlusion.trace.method = perception::TraceMethod::Plain;
    else if (method != "coherent") throw Error("build_problem: method '" + method + "' is not one of coherent, plain");
    o.seed = seed;
    if (!robot_model.is_none()) {
      o.robot = std::make_shared<const robot::RobotModel>(robot_model.cast<const robot::RobotModel&>());
    } else {
      geometry::RobotSpec spec = scene.robot;
      if (robot == "simple") spec.kind = geometry::RobotSpec::Kind::Simple;
      else if (robot == "default") spec.kind = geometry::RobotSpec::Kind::Default;
      else if (robot != "scene") spec = {geometry::RobotSpec::Kind::Urdf, robot, "", "", ""};
      o.robot = builder::robot_for(spec, search_paths);
    }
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
     py::arg("method") = "coherent", py::arg("robot") = "scene", py::arg("robot_model") = py::none(),
     py::arg("search_paths") = std::vector<std::string>{},
     "Scene -> (Problem, report): cells, key-places, occluder sets, pick and base motions");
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
