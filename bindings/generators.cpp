// Seeded problem generators for tests and benchmarks.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "objsearch/generators/multi_container.hpp"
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
     py::arg("min_time") = 1.0, py::arg("max_time") = 10.0,
     "A seeded single-key-place problem with structure: cells hidden by one object, joint occlusions "
     "(joint_cells per object on average), cells with a second view (p_multiview), blocking chains (p_block per "
     "earlier object; connected links every object to an earlier one), alternative grasps (p_grasps), pick times "
     "uniform in [min_time, max_time)");
  g.def("tabletop", [](std::uint64_t seed, int num_objects) {
    generators::TabletopOptions o;
    o.num_objects = num_objects;
    return generators::tabletop(seed, o);
  }, py::arg("seed"), py::arg("num_objects"),
     "Dogar et al. Sec. 6's 2D tabletop as a problem: a 1.4 x 0.8 m table, half bottles and half boxes placed "
     "without overlap, a straight-in gripper; exact 2D occlusion and sweeping (redrawn when no plan can finish)");
  g.def("side_by_side", &generators::side_by_side, py::arg("parts"), py::arg("name"),
        "One single-key-place problem holding the given ones side by side (objects renamed 's<i>_...')");
  g.def("multi_container", [](std::uint64_t seed, int num_containers, int num_objects, int num_viewpoints,
                              std::vector<double> container_weights, bool tabletop_containers,
                              bool cross_container_blocking, bool occluded_viewpoint_views,
                              bool shared_container_cells) {
    generators::MultiContainerOptions o;
    o.num_containers = num_containers;
    o.num_objects = num_objects;
    o.num_viewpoints = num_viewpoints;
    o.container_weights = std::move(container_weights);
    o.tabletop_containers = tabletop_containers;
    o.cross_container_blocking = cross_container_blocking;
    o.occluded_viewpoint_views = occluded_viewpoint_views;
    o.shared_container_cells = shared_container_cells;
    return generators::multi_container(seed, o);
  }, py::arg("seed"), py::arg("num_containers") = 2, py::arg("num_objects") = 6, py::arg("num_viewpoints") = 2,
     py::arg("container_weights") = std::vector<double>{}, py::arg("tabletop_containers") = false,
     py::arg("cross_container_blocking") = false, py::arg("occluded_viewpoint_views") = false,
     py::arg("shared_container_cells") = false,
     "A seeded problem with several containers (a key-place each, objects spread over them) and viewpoints "
     "seeing open volume; container_weights is the prior per container (default 1). The last four flags break "
     "Omega^2's assumptions on purpose, for the general planners' tests");
  g.def("omega2_domain", [](const std::string& domain, std::uint64_t seed) {
    Problem p = generators::multi_container(seed, generators::omega2_domain_options(domain));
    p.name = domain + "-" + std::to_string(seed);
    return p;
  }, py::arg("domain"), py::arg("seed"), "A problem shaped like one of Cho et al.'s four domains");
  g.def("omega2_domains", &generators::omega2_domains,
        "The names omega2_domain knows: Cho et al. Sec. V-A's pomaria2, merom0, benevolence2, merom1");
}
