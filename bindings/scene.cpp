// Scenes: YAML files, generators, outlines for pictures.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/typing.h>

#include "objsearch/error.hpp"
#include "objsearch/geometry/collision.hpp"
#include "objsearch/robot/robot_model.hpp"
#include "objsearch/generators/scenes.hpp"
#include "objsearch/geometry/scene_io.hpp"
#include "mesh_arrays.hpp"
#include "paths.hpp"

namespace py = pybind11;
using namespace objsearch;

namespace {

/// The outline of a local box under a pose, seen from above: the corners
/// of its bottom face in x-y (exact for upright boxes), and its z range.
using Outline = py::typing::Tuple<py::str, py::array_t<double>, py::float_, py::float_>;
using Outlines = py::typing::Dict<py::str, py::typing::List<Outline>>;

Outline outline(const std::string& id, const geometry::Aabb& local, const geometry::Pose& pose) {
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
  return Outline(py::make_tuple(id, corners, world.lo.z(), world.hi.z()));
}

Outlines footprints(const geometry::Scene& s) {
  py::typing::List<Outline> statics, regions, objects, floor;
  for (const auto& p : s.statics) statics.append(outline(p.name, p.shape.local_bounds(), p.pose));
  for (const auto& c : s.containers)
    for (const auto& r : c.regions) {
      const geometry::Aabb local{-r.size / 2, r.size / 2};
      regions.append(outline(c.id, local, r.pose));
    }
  for (const auto& o : s.objects) objects.append(outline(o.id, o.shape.local_bounds(), o.pose));
  for (const auto& a : s.floor.areas) floor.append(outline("floor", geometry::Aabb{-a.size / 2, a.size / 2}, a.pose));
  Outlines d;
  d["statics"] = statics;
  d["regions"] = regions;
  d["objects"] = objects;
  d["floor"] = floor;
  return d;
}

/// (id, vertices (n, 3) in the part's frame, faces (m, 3), 4x4 pose).
using PartMesh = py::typing::Tuple<py::str, py::array_t<double>, py::array_t<std::int32_t>, py::array_t<double>>;
using PartMeshes = py::typing::Dict<py::str, py::typing::List<PartMesh>>;

PartMesh part_mesh(const std::string& id, const geometry::TriangleMesh& mesh, const geometry::Pose& pose) {
  const py::tuple vf = bindings::mesh_arrays(mesh);
  return PartMesh(py::make_tuple(id, vf[0], vf[1], bindings::pose_matrix(pose)));
}

PartMeshes meshes(const geometry::Scene& s) {
  py::typing::List<PartMesh> statics, regions, objects;
  for (const auto& p : s.statics) statics.append(part_mesh(p.name, p.shape.triangles(), p.pose));
  for (const auto& c : s.containers)
    for (const auto& r : c.regions) regions.append(part_mesh(c.id, geometry::Shape::box(r.size).triangles(), r.pose));
  for (const auto& o : s.objects) objects.append(part_mesh(o.id, o.shape.triangles(), o.pose));
  PartMeshes d;
  d["statics"] = statics;
  d["regions"] = regions;
  d["objects"] = objects;
  return d;
}

}  // namespace

void init_scene(py::module_& m) {
  py::class_<geometry::Scene>(m, "Scene", "A 3D scene (docs/scene-format.md)")
      .def_readonly("name", &geometry::Scene::name)
      .def_readonly("source", &geometry::Scene::source)
      .def_readonly("files", &geometry::Scene::files, "every file read to make it: the scene, its URDFs, meshes")
      .def("footprints", &footprints,
           "Top-down outlines for pictures: dict of lists of (id, (4, 2) corners, z_low, z_high) for "
           "'statics', 'regions' (id: container), 'objects', 'floor'")
      .def("meshes", &meshes,
           "Triangle meshes for 3D viewers: dict of lists of (id, (n, 3) vertices in the part's frame, (m, 3) "
           "faces, 4x4 pose) for 'statics', 'regions' (id: container) and 'objects'")
      .def_property_readonly("start", [](const geometry::Scene& s) { return std::vector<double>{s.start.x(), s.start.y(), s.start.z()}; })
      .def_property_readonly("num_objects", [](const geometry::Scene& s) { return s.objects.size(); })
      .def_property_readonly("hidden_object_ids", [](const geometry::Scene& s) {
        std::vector<std::string> ids;
        for (const auto& o : s.objects)
          if (o.hidden) ids.push_back(o.id);
        return ids;
      }, "the objects hidden at the start (docs/scene-format.md), in file order")
      .def_property_readonly("placement_surface_ids", [](const geometry::Scene& s) {
        std::vector<std::string> ids;
        for (const auto& p : s.placement_surfaces) ids.push_back(p.id);
        return ids;
      }, "the placement surfaces (docs/scene-format.md), in file order")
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
  m.def("load_scene", [](const bindings::PathLike& path, const std::vector<bindings::PathLike>& search_paths) {
    geometry::SceneLoadOptions o;
    for (const bindings::PathLike& p : search_paths) o.search_paths.push_back(bindings::path_of(p));
    return geometry::load_scene(bindings::path_of(path), o);
  }, py::arg("path"), py::arg("search_paths") = std::vector<bindings::PathLike>{},
     "Read and check an objsearch.scene/1 YAML file; search_paths resolve package:// URIs");
  m.def("save_scene", [](const geometry::Scene& scene, const bindings::PathLike& path) {
    geometry::save_scene(scene, bindings::path_of(path));
  }, py::arg("scene"), py::arg("path"),
        "Write a scene as objsearch.scene/1 YAML, atomically; load_scene reads it back");
  py::module_ g = m.attr("generators").cast<py::module_>();
  g.def("tabletop_scene", [](std::uint64_t seed, int num_objects) {
    generators::TabletopSceneOptions o;
    o.num_objects = num_objects;
    return generators::tabletop_scene(seed, o);
  }, py::arg("seed"), py::arg("num_objects") = 6,
     "Dogar et al. Sec. 6's tabletop as a 3D scene (objects placed without overlap; redrawn when they cannot be)");
  g.def("shelf_scene", &generators::shelf_scene,
        "Dogar et al. Sec. 6.2's open bookshelf: 3 levels, 8 hand-placed objects, one key-place");
  g.def("cabinet_scene", &generators::cabinet_scene,
        "Dogar et al. Sec. 6.2's cabinet with a framed door opening: 2 levels, 7 objects, one key-place");
  g.def("fridge_scene", &generators::fridge_scene,
        "Dogar et al. Sec. 6.2's fridge: 3 shelves under a freezer, 9 objects, one key-place");
  g.def("home_scene", [](const std::string& domain, std::uint64_t seed) { return generators::home_scene(domain, seed); },
        py::arg("domain"), py::arg("seed") = 1,
        "A 3D home shaped like one of Cho et al.'s domains (omega2_domains()): fixed furniture, objects drawn from "
        "seed");
}
