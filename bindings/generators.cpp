// Seeded problem generators for tests and benchmarks.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "objsearch/generators/random_structured.hpp"
#include "objsearch/generators/tabletop.hpp"

namespace py = pybind11;
using namespace objsearch;

void init_generators(py::module_& m) {
  py::module_ g = m.def_submodule("generators", "seeded problem generators");
  g.def("random_structured", [](std::uint64_t seed, int num_objects, bool connected, double p_block,
                                double joint_cells, double p_multiview, double p_grasps, double min_time,
                                double max_time) {
    generators::RandomStructuredOptions o;
    o.num_objects = num_objects;
    o.connected = connected;
    o.p_block = p_block;
    o.joint_cells = joint_cells;
    o.p_multiview = p_multiview;
    o.p_grasps = p_grasps;
    o.min_time = min_time;
    o.max_time = max_time;
    return generators::random_structured(seed, o);
  }, py::arg("seed"), py::arg("num_objects"), py::arg("connected") = false, py::arg("p_block") = 0.15,
     py::arg("joint_cells") = 1.0, py::arg("p_multiview") = 0.1, py::arg("p_grasps") = 0.1,
     py::arg("min_time") = 1.0, py::arg("max_time") = 10.0);
  g.def("tabletop", [](std::uint64_t seed, int num_objects) {
    generators::TabletopOptions o;
    o.num_objects = num_objects;
    return generators::tabletop(seed, o);
  }, py::arg("seed"), py::arg("num_objects"));
  g.def("side_by_side", &generators::side_by_side, py::arg("parts"), py::arg("name"));
}
