#pragma once
// Triangle meshes and poses as numpy arrays, for viewers: the scene's parts
// and the robot's links share this form.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "objsearch/geometry/mesh.hpp"

namespace objsearch::bindings {

/// (vertices (n, 3), faces (m, 3) int32), counter-clockwise seen from outside.
inline pybind11::tuple mesh_arrays(const geometry::TriangleMesh& mesh) {
  namespace py = pybind11;
  py::array_t<double> v({static_cast<py::ssize_t>(mesh.vertices.size()), py::ssize_t{3}});
  py::array_t<std::int32_t> f({static_cast<py::ssize_t>(mesh.triangles.size()), py::ssize_t{3}});
  auto vv = v.mutable_unchecked<2>();
  auto ff = f.mutable_unchecked<2>();
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vv(static_cast<py::ssize_t>(i), k) = mesh.vertices[i][k];
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) ff(static_cast<py::ssize_t>(i), k) = mesh.triangles[i][k];
  return py::make_tuple(v, f);
}

/// A pose as a 4x4 array.
inline pybind11::array_t<double> pose_matrix(const geometry::Pose& pose) {
  namespace py = pybind11;
  py::array_t<double> a({py::ssize_t{4}, py::ssize_t{4}});
  auto v = a.mutable_unchecked<2>();
  const Eigen::Matrix4d m = pose.matrix();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) v(i, j) = m(i, j);
  return a;
}

}  // namespace objsearch::bindings
