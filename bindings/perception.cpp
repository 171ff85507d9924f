// Perception: the Embree all-hits ray caster (numpy in, numpy out).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/typing.h>

#include <string>

#include "objsearch/error.hpp"
#include "objsearch/perception/ray_scene.hpp"

namespace py = pybind11;
using namespace objsearch;
using geometry::Vec3;

namespace {

using F64 = py::array_t<double, py::array::c_style | py::array::forcecast>;
using I32 = py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>;
/// (vertices (V, 3), triangles (T, 3)) as Python passes a mesh.
using MeshArg = py::typing::Tuple<F64, I32>;
using Hits = py::typing::Tuple<py::array_t<std::int64_t>, py::array_t<std::int32_t>, py::array_t<bool>>;

void require_points(const F64& a, const std::string& what) {
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw Error(what + ": expected an (N, 3) array, got shape with " + std::to_string(a.ndim()) + " dimensions");
}

std::vector<Vec3> points(const F64& a, const std::string& what) {
  require_points(a, what);
  std::vector<Vec3> out(a.shape(0));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out[i] = Vec3(r(i, 0), r(i, 1), r(i, 2));
  return out;
}

geometry::TriangleMesh mesh(const py::tuple& t, const std::string& what) {
  if (t.size() != 2) throw Error(what + ": expected a (vertices, triangles) pair");
  geometry::TriangleMesh m;
  m.vertices = points(t[0].cast<F64>(), what + " vertices");
  I32 tri = t[1].cast<I32>();
  if (tri.ndim() != 2 || tri.shape(1) != 3) throw Error(what + " triangles: expected an (T, 3) integer array");
  auto r = tri.unchecked<2>();
  m.triangles.resize(tri.shape(0));
  for (py::ssize_t i = 0; i < tri.shape(0); ++i) m.triangles[i] = {r(i, 0), r(i, 1), r(i, 2)};
  return m;
}

perception::TraceMethod method_from(const std::string& name) {
  if (name == "coherent") return perception::TraceMethod::Coherent;
  if (name == "plain") return perception::TraceMethod::Plain;
  throw Error("all_hits: method '" + name + "' is not one of coherent, plain");
}

}  // namespace

void init_perception(py::module_& m) {
  py::class_<perception::RayScene>(m, "RayScene",
                                   "Embree scene: one geometry per movable object plus the static world")
      .def(py::init([](const py::typing::List<MeshArg>& objects, const py::typing::Optional<MeshArg>& statics) {
             std::vector<geometry::TriangleMesh> meshes;
             for (std::size_t i = 0; i < objects.size(); ++i)
               meshes.push_back(mesh(objects[i].cast<py::tuple>(), "objects[" + std::to_string(i) + "]"));
             geometry::TriangleMesh st;
             if (!statics.is_none()) st = mesh(statics.cast<py::tuple>(), "static");
             return perception::RayScene(meshes, st);
           }),
           py::arg("objects"), py::arg("static") = py::none())
      .def_property_readonly("num_objects", &perception::RayScene::num_objects)
      .def("all_hits", [](const perception::RayScene& scene, const F64& origins, const F64& ends,
                          const std::string& method, int threads) -> Hits {
        // Eigen's Vector3d is three packed doubles (8-byte aligned), so a
        // C-contiguous (N, 3) float64 array is read in place, not copied.
        static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles");
        require_points(origins, "origins");
        require_points(ends, "ends");
        const Vec3* o = reinterpret_cast<const Vec3*>(origins.data());
        const Vec3* e = reinterpret_cast<const Vec3*>(ends.data());
        const std::size_t no = static_cast<std::size_t>(origins.shape(0)), ne = static_cast<std::size_t>(ends.shape(0));
        perception::TraceResult r;
        perception::TraceOptions opt;
        opt.method = method_from(method);
        {
          py::gil_scoped_release release;
          scene.trace(o, no, e, ne, r, opt, threads);
        }
        const std::size_t n = r.size();
        py::array_t<std::int64_t> offsets(n + 1);
        py::array_t<bool> blocked(n);
        auto off = offsets.mutable_unchecked<1>();
        auto bl = blocked.mutable_unchecked<1>();
        std::vector<std::int32_t> ids;
        off(0) = 0;
        for (std::size_t i = 0; i < n; ++i) {
          bl(i) = r.blocked[i] != 0;
          const std::uint64_t* mk = r.mask(i);
          for (int w = 0; w < r.words; ++w)
            for (std::uint64_t bits = mk[w]; bits; bits &= bits - 1)
              ids.push_back(w * 64 + __builtin_ctzll(bits));
          off(i + 1) = static_cast<std::int64_t>(ids.size());
        }
        py::array_t<std::int32_t> id_array(ids.size());
        std::copy(ids.begin(), ids.end(), id_array.mutable_data());
        return Hits(py::make_tuple(offsets, id_array, blocked));
      }, py::arg("origins"), py::arg("ends"), py::arg("method") = "coherent", py::arg("threads") = 0,
      "Per segment origins[i] -> ends[i] (one origin or one per end): CSR (offsets, ids) of the distinct "
      "objects hit before the end, and whether static geometry is hit. 'coherent' ends a segment at a static "
      "hit (its ids are then empty); 'plain' is the one-ray-at-a-time baseline.");
}
