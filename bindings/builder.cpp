// The scene -> problem builder: its options and report as classes, and
// build_problem with the GIL released and Ctrl-C stopping the build.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <type_traits>

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/typing.h>

#include "interruptible.hpp"
#include "mesh_arrays.hpp"
#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/error.hpp"
#include "objsearch/geometry/scene_io.hpp"
#include "paths.hpp"

namespace py = pybind11;
using namespace objsearch;
using builder::BuildOptions;
using builder::BuildReport;

namespace {

using AnyDict = py::typing::Dict<py::str, py::object>;
using Seconds = py::typing::Dict<py::str, py::float_>;

void bind_stage_options(py::module_& m) {
  py::class_<perception::CellOptions>(m, "CellOptions", "Cells: where the target may be")
      .def(py::init<>())
      .def_readwrite("support_clearance", &perception::CellOptions::support_clearance);
  py::class_<keyplaces::KeyplaceOptions>(m, "KeyplaceOptions", "Container key-places and viewpoints")
      .def(py::init<>())
      .def_readwrite("reach", &keyplaces::KeyplaceOptions::reach)
      .def_readwrite("reach_tests", &keyplaces::KeyplaceOptions::reach_tests)
      .def_readwrite("reach_climb", &keyplaces::KeyplaceOptions::reach_climb)
      .def_readwrite("grid_step", &keyplaces::KeyplaceOptions::grid_step)
      .def_readwrite("score_samples", &keyplaces::KeyplaceOptions::score_samples)
      .def_readwrite("container_coverage", &keyplaces::KeyplaceOptions::container_coverage)
      .def_readwrite("container_min_gain", &keyplaces::KeyplaceOptions::container_min_gain)
      .def_readwrite("max_per_container", &keyplaces::KeyplaceOptions::max_per_container)
      .def_readwrite("candidates_per_voxel", &keyplaces::KeyplaceOptions::candidates_per_voxel)
      .def_readwrite("max_rounds", &keyplaces::KeyplaceOptions::max_rounds)
      .def_readwrite("open_coverage", &keyplaces::KeyplaceOptions::open_coverage);
  py::class_<perception::OcclusionOptions>(m, "OcclusionOptions", "Occluder sets")
      .def(py::init<>())
      .def_property(
          "trace_method",
          [](const perception::OcclusionOptions& o) {
            return std::string(o.trace.method == perception::TraceMethod::Plain ? "plain" : "coherent");
          },
          [](perception::OcclusionOptions& o, const std::string& method) {
            if (method == "plain") o.trace.method = perception::TraceMethod::Plain;
            else if (method == "coherent") o.trace.method = perception::TraceMethod::Coherent;
            else throw Error("trace_method must be 'coherent' or 'plain', not '" + method + "'");
          },
          "'coherent' (packets, the default) or 'plain' (one ray at a time: the baseline); same results")
      .def_readwrite("container_cells_from_own_keyplaces",
                     &perception::OcclusionOptions::container_cells_from_own_keyplaces)
      .def_readwrite("open_cells_unoccluded_only", &perception::OcclusionOptions::open_cells_unoccluded_only);
  py::class_<motion::PickOptions>(m, "PickOptions", "Pick motions of a robot arm")
      .def(py::init<>())
      .def_readwrite("joint_speed", &motion::PickOptions::joint_speed)
      .def_readwrite("prismatic_speed", &motion::PickOptions::prismatic_speed)
      .def_readwrite("grasp_and_place_time", &motion::PickOptions::grasp_and_place_time)
      .def_readwrite("grasp_yaws", &motion::PickOptions::grasp_yaws)
      .def_readwrite("grasp_yaw_spread", &motion::PickOptions::grasp_yaw_spread)
      .def_readwrite("top_grasps", &motion::PickOptions::top_grasps)
      .def_readwrite("pregrasp_distance", &motion::PickOptions::pregrasp_distance)
      .def_readwrite("grasp_top_margin", &motion::PickOptions::grasp_top_margin)
      .def_readwrite("finger_clearance", &motion::PickOptions::finger_clearance)
      .def_readwrite("support_clearance", &motion::PickOptions::support_clearance)
      .def_readwrite("edge_grasp_max_height", &motion::PickOptions::edge_grasp_max_height)
      .def_readwrite("edge_depth", &motion::PickOptions::edge_depth)
      .def_readwrite("edge_pitches", &motion::PickOptions::edge_pitches)
      .def_readwrite("carry_lift", &motion::PickOptions::carry_lift)
      .def_readwrite("max_grasps", &motion::PickOptions::max_grasps)
      .def_readwrite("retry_grasps", &motion::PickOptions::retry_grasps)
      .def_readwrite("plan_iterations", &motion::PickOptions::plan_iterations)
      .def_readwrite("plan_safety_time", &motion::PickOptions::plan_safety_time)
      .def_readwrite("check_resolution", &motion::PickOptions::check_resolution);
  py::class_<motion::SweptOptions>(m, "SweptOptions", "Swept-volume accessibility")
      .def(py::init<>())
      .def_readwrite("tolerance", &motion::SweptOptions::tolerance)
      .def_readwrite("distance_slack", &motion::SweptOptions::distance_slack);
  py::class_<motion::BaseOptions>(m, "BaseOptions", "Base motions between key-places")
      .def(py::init<>())
      .def_readwrite("speed", &motion::BaseOptions::speed)
      .def_readwrite("plan_iterations", &motion::BaseOptions::plan_iterations)
      .def_readwrite("plan_safety_time", &motion::BaseOptions::plan_safety_time)
      .def_readwrite("check_resolution", &motion::BaseOptions::check_resolution);
  py::class_<builder::SimpleManipulatorOptions>(m, "SimpleManipulatorOptions", "Dogar Sec. 6's straight gripper")
      .def(py::init<>())
      .def_readwrite("gripper_speed", &builder::SimpleManipulatorOptions::gripper_speed)
      .def_readwrite("grasp_time", &builder::SimpleManipulatorOptions::grasp_time)
      .def_readwrite("gripper_margin", &builder::SimpleManipulatorOptions::gripper_margin);
  py::class_<builder::PlacementOptions>(m, "PlacementOptions",
                                        "Where each picked object is put down (Dogar Sec. 7; docs/execution.md)")
      .def(py::init<>())
      .def_property("strategy",
                    [](const builder::PlacementOptions& o) { return std::string(builder::to_string(o.strategy)); },
                    [](builder::PlacementOptions& o, const std::string& v) { o.strategy = builder::placement_strategy(v); },
                    "'surfaces' (fixed poses on the scene's placement_surfaces) or 'explored' (put back where it "
                    "was, after looking: scenes without accessibility relations or joint occlusions)")
      .def_readwrite("speed", &builder::PlacementOptions::speed, "m/s carrying to the surface and back")
      .def_readwrite("place_time", &builder::PlacementOptions::place_time, "s to set the object down")
      .def_readwrite("grid_step", &builder::PlacementOptions::grid_step, "m between candidate positions on a surface")
      .def_readwrite("clearance", &builder::PlacementOptions::clearance, "m between placed objects, and above the surface");
  py::class_<BuildOptions>(m, "BuildOptions", "What to build from a scene: each stage's parameters")
      .def(py::init<>())
      .def_readwrite("cells", &BuildOptions::cells)
      .def_readwrite("keyplaces", &BuildOptions::keyplaces)
      .def_readwrite("occlusion", &BuildOptions::occlusion)
      .def_readwrite("simple", &BuildOptions::simple)
      .def_readwrite("picks", &BuildOptions::picks)
      .def_readwrite("swept", &BuildOptions::swept)
      .def_readwrite("base", &BuildOptions::base)
      .def_readwrite("placement", &BuildOptions::placement);
}

py::array_t<double> points_array(const std::vector<geometry::Vec3>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) v(static_cast<py::ssize_t>(i), k) = points[i][k];
  return a;
}

py::array_t<double> positions_array(const std::vector<Eigen::Vector2d>& points) {
  py::array_t<double> a({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 2; ++k) v(static_cast<py::ssize_t>(i), k) = points[i][k];
  return a;
}

/// Ragged lists of rows as one (N, cols) array and offsets (M + 1): the
/// motions' form in the report's dict (numpy arrays the cache stores as they are).
template <class Row>
py::tuple packed(const std::vector<std::vector<Row>>& lists, py::ssize_t cols) {
  std::size_t total = 0;
  for (const auto& l : lists) total += l.size();
  py::array_t<double> rows({static_cast<py::ssize_t>(total), cols});
  py::array_t<std::int64_t> offsets(static_cast<py::ssize_t>(lists.size() + 1));
  auto r = rows.mutable_unchecked<2>();
  auto o = offsets.mutable_unchecked<1>();
  py::ssize_t at = 0;
  o(0) = 0;
  for (std::size_t i = 0; i < lists.size(); ++i) {
    for (const auto& row : lists[i]) {
      for (py::ssize_t k = 0; k < cols; ++k) r(at, k) = row[k];
      ++at;
    }
    o(static_cast<py::ssize_t>(i + 1)) = at;
  }
  return py::make_tuple(rows, offsets);
}

template <class Row>
std::vector<std::vector<Row>> unpacked(const py::handle& rows_obj, const py::handle& offsets_obj, const char* what) {
  auto rows = rows_obj.cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
  auto offsets = offsets_obj.cast<py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>>();
  if (rows.ndim() != 2 || offsets.ndim() != 1 || offsets.shape(0) < 1)
    throw Error(std::string("BuildReport.from_dict: ") + what + " is not (rows, offsets)");
  std::vector<std::vector<Row>> out(static_cast<std::size_t>(offsets.shape(0) - 1));
  for (std::size_t i = 0; i < out.size(); ++i) {
    const std::int64_t b = offsets.at(i), e = offsets.at(i + 1);
    if (b < 0 || e < b || e > rows.shape(0))
      throw Error(std::string("BuildReport.from_dict: ") + what + " offsets out of range");
    for (std::int64_t j = b; j < e; ++j) {
      Row row;
      if constexpr (std::is_same_v<Row, Eigen::VectorXd>) row.resize(rows.shape(1));
      else if (rows.shape(1) != row.size())
        throw Error(std::string("BuildReport.from_dict: ") + what + " rows are not points (x, y)");
      for (py::ssize_t k = 0; k < rows.shape(1); ++k) row[k] = rows.at(j, k);
      out[i].push_back(row);
    }
  }
  return out;
}

py::array_t<double> path_array(const std::vector<Eigen::Vector2d>& path) { return positions_array(path); }

py::array_t<double> joint_path_array(const motion::JointPath& path, py::ssize_t dof) {
  py::array_t<double> a({static_cast<py::ssize_t>(path.size()), dof});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < path.size(); ++i)
    for (py::ssize_t k = 0; k < dof; ++k) v(static_cast<py::ssize_t>(i), k) = path[i][k];
  return a;
}

py::ssize_t dof_of(const BuildReport& r) {
  return r.pick_motions.empty() || r.pick_motions[0].motion.approach.empty()
             ? 0 : static_cast<py::ssize_t>(r.pick_motions[0].motion.approach[0].size());
}

py::dict pick_motion_dict(const BuildReport::ObjectMotion& m, py::ssize_t dof) {
  return py::dict(py::arg("object") = m.object, py::arg("grasp") = m.grasp,
                  py::arg("base") = std::vector<double>{m.base.x(), m.base.y(), m.base.z()},
                  py::arg("approach") = joint_path_array(m.motion.approach, dof),
                  py::arg("retreat") = joint_path_array(m.motion.retreat, dof),
                  py::arg("object_in_tool") = bindings::pose_matrix(m.motion.object_in_tool), py::arg("time") = m.motion.time);
}

/// A placement as plain lists (the build cache stores it as JSON).
py::dict placement_dict(const BuildReport::ObjectPlacement& pl) {
  const Eigen::Matrix4d t = pl.pose.matrix();
  return py::dict(py::arg("object") = pl.object, py::arg("surface") = pl.surface,
                  py::arg("pose") = std::vector<double>(t.data(), t.data() + 16), py::arg("seconds") = pl.seconds);
}

BuildReport::ObjectPlacement placement_from(const py::handle& h) {
  const py::dict d = h.cast<py::dict>();
  BuildReport::ObjectPlacement pl;
  pl.object = d["object"].cast<int>();
  pl.surface = d["surface"].cast<std::string>();
  const auto v = d["pose"].cast<std::vector<double>>();
  if (v.size() != 16) throw Error("BuildReport.from_dict: a placement's pose is not 16 numbers (4x4, column-major)");
  Eigen::Matrix4d t;
  for (int k = 0; k < 16; ++k) t.data()[k] = v[k];
  pl.pose.matrix() = t;
  pl.seconds = d["seconds"].cast<std::vector<double>>();
  return pl;
}

/// The motions' flat arrays in the report's dict (see packed).
void motions_to_dict(const BuildReport& r, py::dict& d) {
  const py::tuple base = packed(r.base_paths, 2);
  d["base_path_points"] = base[0];
  d["base_path_offsets"] = base[1];
  const py::ssize_t dof = dof_of(r);
  std::vector<motion::JointPath> approach, retreat;
  std::vector<std::vector<double>> index, pose;
  for (const auto& m : r.pick_motions) {
    approach.push_back(m.motion.approach);
    retreat.push_back(m.motion.retreat);
    std::vector<double> row{double(m.object), double(m.grasp), m.base.x(), m.base.y(), m.base.z(), m.motion.time};
    index.push_back(row);
    const Eigen::Matrix4d t = m.motion.object_in_tool.matrix();
    pose.emplace_back(t.data(), t.data() + 16);  // column-major
  }
  const py::tuple a = packed(approach, dof), b = packed(retreat, dof);
  d["pick_approach_points"] = a[0];
  d["pick_approach_offsets"] = a[1];
  d["pick_retreat_points"] = b[0];
  d["pick_retreat_offsets"] = b[1];
  d["pick_rows"] = packed(std::vector<std::vector<std::vector<double>>>{index}, 6)[0];
  d["pick_object_in_tool"] = packed(std::vector<std::vector<std::vector<double>>>{pose}, 16)[0];
}

void motions_from_dict(const py::dict& d, BuildReport& r) {
  r.base_paths = unpacked<Eigen::Vector2d>(d["base_path_points"], d["base_path_offsets"], "base_path_points");
  const auto approach = unpacked<Eigen::VectorXd>(d["pick_approach_points"], d["pick_approach_offsets"], "pick_approach_points");
  const auto retreat = unpacked<Eigen::VectorXd>(d["pick_retreat_points"], d["pick_retreat_offsets"], "pick_retreat_points");
  auto rows = d["pick_rows"].cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
  auto poses = d["pick_object_in_tool"].cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
  const std::size_t m = approach.size();
  if (retreat.size() != m || static_cast<std::size_t>(rows.shape(0)) != m || static_cast<std::size_t>(poses.shape(0)) != m ||
      rows.shape(1) != 6 || poses.shape(1) != 16)
    throw Error("BuildReport.from_dict: the pick motions' arrays differ in length");
  r.pick_motions.clear();
  for (std::size_t i = 0; i < m; ++i) {
    BuildReport::ObjectMotion om;
    om.object = static_cast<int>(rows.at(i, 0));
    om.grasp = static_cast<int>(rows.at(i, 1));
    om.base = {rows.at(i, 2), rows.at(i, 3), rows.at(i, 4)};
    om.motion.time = rows.at(i, 5);
    om.motion.approach = approach[i];
    om.motion.retreat = retreat[i];
    Eigen::Matrix4d t;
    for (int k = 0; k < 16; ++k) t.data()[k] = poses.at(i, k);
    om.motion.object_in_tool.matrix() = t;
    r.pick_motions.push_back(std::move(om));
  }
}

/// The report's plain fields, by name: one list for the class's attributes
/// and its dict form (the build cache stores that).
template <class F>
void for_each_count(F&& f) {
  f("cells", &BuildReport::cells);
  f("cells_dropped_colliding", &BuildReport::cells_dropped_colliding);
  f("cells_unseen", &BuildReport::cells_unseen);
  f("cells_seen_at_start", &BuildReport::cells_seen_at_start);
  f("cells_unreachable", &BuildReport::cells_unreachable);
  f("container_keyplaces", &BuildReport::container_keyplaces);
  f("viewpoints", &BuildReport::viewpoints);
  f("viewpoint_samples", &BuildReport::viewpoint_samples);
  f("segments", &BuildReport::segments);
  f("grasps", &BuildReport::grasps);
  f("base_closures", &BuildReport::base_closures);
  f("objects_replanned", &BuildReport::objects_replanned);
  f("objects", &BuildReport::objects);
}
template <class F>
void for_each_weight(F&& f) {
  f("weight_total", &BuildReport::weight_total);
  f("weight_unseen", &BuildReport::weight_unseen);
  f("weight_seen_at_start", &BuildReport::weight_seen_at_start);
  f("weight_unreachable", &BuildReport::weight_unreachable);
  f("open_uncovered", &BuildReport::open_uncovered);
}
template <class F>
void for_each_second(F&& f) {
  f("cells", &BuildReport::seconds_cells);
  f("ray_scene", &BuildReport::seconds_rays);
  f("keyplaces", &BuildReport::seconds_keyplaces);
  f("views", &BuildReport::seconds_views);
  f("trace", &BuildReport::seconds_trace);
  f("picks", &BuildReport::seconds_picks);
  f("swept", &BuildReport::seconds_swept);
  f("pick_ik", &BuildReport::seconds_pick_ik);
  f("pick_ompl", &BuildReport::seconds_pick_ompl);
  f("base", &BuildReport::seconds_base);
  f("assemble", &BuildReport::seconds_assemble);
}

py::typing::List<AnyDict> containers_list(const BuildReport& r) {
  py::typing::List<AnyDict> out;
  for (const auto& c : r.containers)
    out.append(py::dict(py::arg("id") = c.id, py::arg("total") = c.total, py::arg("unseen") = c.unseen,
                        py::arg("unreachable") = c.unreachable));
  return out;
}

AnyDict report_dict(const BuildReport& r) {
  AnyDict d;
  for_each_count([&](const char* name, std::size_t BuildReport::*f) { d[name] = r.*f; });
  for_each_weight([&](const char* name, double BuildReport::*f) { d[name] = r.*f; });
  Seconds seconds;
  for_each_second([&](const char* name, double BuildReport::*f) { seconds[name] = r.*f; });
  d["seconds"] = seconds;
  d["objects_unpickable"] = r.objects_unpickable;
  d["unpickable_reasons"] = r.unpickable_reasons;
  d["cell_centres"] = points_array(r.cell_centres);
  d["cell_occluded"] = py::array_t<bool>(py::cast(r.cell_occluded));
  d["keyplace_positions"] = positions_array(r.keyplace_positions);
  d["scan_seconds"] = r.scan_seconds;
  d["containers"] = containers_list(r);
  py::list placements;
  for (const auto& pl : r.placements) placements.append(placement_dict(pl));
  d["placements"] = placements;
  d["seconds_placement"] = r.seconds_placement;
  motions_to_dict(r, d);
  return d;
}

BuildReport report_from_dict(const AnyDict& d) {
  BuildReport r;
  for_each_count([&](const char* name, std::size_t BuildReport::*f) { r.*f = d[name].cast<std::size_t>(); });
  for_each_weight([&](const char* name, double BuildReport::*f) { r.*f = d[name].cast<double>(); });
  py::dict seconds = d["seconds"];
  for_each_second([&](const char* name, double BuildReport::*f) { r.*f = seconds[name].cast<double>(); });
  r.objects_unpickable = d["objects_unpickable"].cast<std::vector<std::string>>();
  r.unpickable_reasons = d["unpickable_reasons"].cast<std::vector<std::string>>();
  auto centres = d["cell_centres"].cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
  for (py::ssize_t i = 0; i < centres.shape(0); ++i) r.cell_centres.emplace_back(centres.at(i, 0), centres.at(i, 1), centres.at(i, 2));
  for (py::handle b : d["cell_occluded"]) r.cell_occluded.push_back(b.cast<bool>());
  auto kp = d["keyplace_positions"].cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
  for (py::ssize_t i = 0; i < kp.shape(0); ++i) r.keyplace_positions.emplace_back(kp.at(i, 0), kp.at(i, 1));
  r.scan_seconds = d["scan_seconds"].cast<std::vector<double>>();
  for (py::handle h : d["containers"]) {
    const py::dict c = h.cast<py::dict>();
    r.containers.push_back({c["id"].cast<std::string>(), c["total"].cast<double>(), c["unseen"].cast<double>(),
                            c["unreachable"].cast<double>()});
  }
  // Entries cached before placement existed have none (and needed none).
  if (d.contains("placements"))
    for (py::handle h : d["placements"]) r.placements.push_back(placement_from(h));
  if (d.contains("seconds_placement")) r.seconds_placement = d["seconds_placement"].cast<double>();
  motions_from_dict(d, r);
  return r;
}

void bind_report(py::module_& m) {
  py::class_<BuildReport> c(m, "BuildReport", "What a build made and what it left out, and its seconds per stage");
  for_each_count([&](const char* name, std::size_t BuildReport::*f) { c.def_readonly(name, f); });
  for_each_weight([&](const char* name, double BuildReport::*f) { c.def_readonly(name, f); });
  c.def_readonly("objects_unpickable", &BuildReport::objects_unpickable)
      .def_readonly("unpickable_reasons", &BuildReport::unpickable_reasons, "why, for each of objects_unpickable")
      .def_property_readonly("seconds", [](const BuildReport& r) {
        Seconds s;
        for_each_second([&](const char* name, double BuildReport::*f) { s[name] = r.*f; });
        return s;
      }, "seconds per stage (trace is inside views, swept inside picks)")
      .def_property_readonly("cell_centres", [](const BuildReport& r) { return points_array(r.cell_centres); },
                             "(n, 3): each problem cell's centre, in problem order")
      .def_property_readonly("cell_occluded", [](const BuildReport& r) {
        return py::array_t<bool>(py::cast(r.cell_occluded));
      }, "(n,): is the cell behind objects in every view")
      .def_readonly("scan_seconds", &BuildReport::scan_seconds, "seconds each key-place's scan takes (in its travel times)")
      .def_property_readonly("containers", &containers_list, "per container (then the open space): weight total, unseen, behind objects that cannot be picked")
      .def_property_readonly("keyplace_positions", [](const BuildReport& r) { return positions_array(r.keyplace_positions); },
                             "(K, 2): where the base stands at each key-place, in problem order")
      .def("base_path", [](const BuildReport& r, std::size_t a, std::size_t b) {
        const std::size_t k = r.keyplace_positions.size();
        if (a >= k || b >= k)
          throw Error("base_path: key-place " + std::to_string(std::max(a, b)) + " is not one of the problem's " +
                      std::to_string(k));
        std::vector<Eigen::Vector2d> path = r.base_paths.at(std::min(a, b) * k + std::max(a, b));
        if (a > b) std::reverse(path.begin(), path.end());
        return path_array(path);
      }, py::arg("a"), py::arg("b"),
           "(m, 2): the polyline the base drives from key-place a to b (problem indices); its length is the drive's")
      .def_property_readonly("pick_motions", [](const BuildReport& r) {
        py::typing::List<AnyDict> out;
        const py::ssize_t dof = dof_of(r);
        for (const auto& m : r.pick_motions) out.append(pick_motion_dict(m, dof));
        return out;
      }, "with a robot, per problem object and grasp: {object, grasp, base (x, y, yaw), approach (m, dof) and "
         "retreat joint waypoints, object_in_tool 4x4, time}")
      .def_property_readonly("placements", [](const BuildReport& r) {
        py::typing::List<AnyDict> out;
        for (const auto& pl : r.placements)
          out.append(py::dict(py::arg("object") = pl.object, py::arg("surface") = pl.surface,
                              py::arg("pose") = bindings::pose_matrix(pl.pose), py::arg("seconds") = pl.seconds));
        return out;
      }, "per placed problem object: {object, surface ('' : put back where it was), pose 4x4, seconds per grasp "
         "(inside the grasp's time)}; [] when no placement is modelled")
      .def_property_readonly("share_lost", &BuildReport::share_lost,
                             "share of the prior's weight no plan can find (unseen or behind unpickable objects)")
      .def("loss_summary", &BuildReport::loss_summary, "one line: the share lost and the objects that cannot be picked")
      .def("loss_warning", &BuildReport::loss_warning, py::arg("threshold") = 0.25,
           "'' unless share_lost > threshold or no object can be picked; else a line naming the main reason")
      .def("to_dict", &report_dict, "the dict form the build cache stores (from_dict reads it)")
      .def_static("from_dict", &report_from_dict, py::arg("data"));
}

/// build_problem's and ProblemBuilder's `robot`: a RobotModel, or a name
/// (scene, default, simple, a robot file or URDF) found through search_paths.
std::shared_ptr<const robot::RobotModel> robot_arg(const py::typing::Union<bindings::PathLike, robot::RobotModel>& robot,
                                                   const geometry::Scene& scene,
                                                   const std::vector<bindings::PathLike>& search_paths) {
  if (py::isinstance<robot::RobotModel>(robot))
    return std::make_shared<const robot::RobotModel>(robot.cast<const robot::RobotModel&>());
  std::vector<std::string> paths;
  for (const bindings::PathLike& p : search_paths) paths.push_back(bindings::path_of(p));
  return builder::robot_named(bindings::path_of(robot), scene, paths);
}

}  // namespace

void init_builder(py::module_& m) {
  bind_stage_options(m);
  bind_report(m);
  m.def("robot_named", [](const std::string& name, const geometry::Scene& scene,
                          const std::vector<bindings::PathLike>& search_paths) -> std::optional<robot::RobotModel> {
    std::vector<std::string> paths;
    for (const bindings::PathLike& p : search_paths) paths.push_back(bindings::path_of(p));
    const auto robot = builder::robot_named(name, scene, paths);
    if (!robot) return std::nullopt;
    return *robot;
  }, py::arg("name"), py::arg("scene"), py::arg("search_paths") = std::vector<bindings::PathLike>{},
        "The robot build_problem uses for `name` (scene, default, simple, a robot file or URDF); None: Dogar's simple manipulator");
  py::class_<builder::ProblemBuilder>(
      m, "ProblemBuilder",
      "A scene's build kept stage by stage (C++ ProblemBuilder), for the objects a robot finds: set_revealed, then "
      "problem() rebuilds only what reads the objects (docs/execution.md, \"Hidden objects\")")
      .def(py::init([](const geometry::Scene& scene, const py::typing::Optional<BuildOptions>& options,
                       const py::typing::Union<bindings::PathLike, robot::RobotModel>& robot, std::uint64_t seed,
                       int threads, const std::vector<bindings::PathLike>& search_paths) {
        BuildOptions o = options.is_none() ? BuildOptions{} : options.cast<BuildOptions>();
        o.robot = robot_arg(robot, scene, search_paths);
        RunContext ctx;
        ctx.seed = seed;
        ctx.threads = threads;
        return std::make_unique<builder::ProblemBuilder>(scene, o, ctx);
      }), py::arg("scene"), py::kw_only(), py::arg("options") = py::none(), py::arg("robot") = "scene",
         py::arg("seed") = 1, py::arg("threads") = 0, py::arg("search_paths") = std::vector<bindings::PathLike>{},
         "The builder of `scene` (nothing is built until problem()); options, robot, seed and threads as "
         "build_problem's, so its first problem() is build_problem's")
      .def("problem", [](builder::ProblemBuilder& b) -> std::pair<Problem, BuildReport> {
        bindings::Interruptible run;
        const Termination before = b.context().termination;
        Termination t = before;
        t.cancel = &run.cancel();
        b.set_termination(t);
        try {
          Problem p = run.run([&] { return b.problem(); });
          b.set_termination(before);
          return {std::move(p), b.report()};
        } catch (...) {
          b.set_termination(before);
          throw;
        }
      }, "(Problem, BuildReport) of the scene as now known; after set_revealed, the stages that read the objects "
         "are run again (with a robot, only the new objects' pick motions and the sweeps against what is new)")
      .def("set_revealed", [](builder::ProblemBuilder& b, const py::object& objects) {
        const std::string text = py::isinstance<py::str>(objects)
                                     ? objects.cast<std::string>()
                                     : py::module_::import("json").attr("dumps")(objects).cast<std::string>();
        geometry::SceneLoadOptions lo;
        // Relative mesh paths as in the scene file.
        if (!b.scene().source.empty()) lo.search_paths.push_back(std::filesystem::path(b.scene().source).parent_path().string());
        b.set_revealed(geometry::objects_from_yaml(text, "revealed objects", lo));
      }, py::arg("objects"),
         "The objects found beyond the known ones, replacing those given before: a list of the scene format's object "
         "entries (dicts, or their YAML/JSON text), e.g. {'id': 'can', 'shape': {'box': [0.04, 0.04, 0.08]}, "
         "'pose': {'xyz': [x, y, z]}, 'container': 'shelf'}. Each must fit in the target (Dogar Sec. 9) and stand "
         "over a static part; problem() then rebuilds")
      .def("set_corrections", [](builder::ProblemBuilder& b, const py::object& corrections) {
        const std::string text = py::isinstance<py::str>(corrections)
                                     ? corrections.cast<std::string>()
                                     : py::module_::import("json").attr("dumps")(corrections).cast<std::string>();
        b.set_corrections(geometry::corrections_from_yaml(text, "corrections"));
      }, py::arg("corrections"),
         "Known objects found elsewhere or not there, replacing those given before: a list of {'id': ..., 'pose': "
         "{'xyz': [x, y, z], 'quat': [w, x, y, z]}, 'container': ...} (container optional) or {'id': ..., "
         "'missing': True} (dicts, or their YAML/JSON text); problem() then rebuilds what reads the objects")
      .def_property_readonly("corrected_ids", [](const builder::ProblemBuilder& b) {
        std::vector<std::string> out;
        for (const auto& c : b.corrections()) out.push_back(c.id);
        return out;
      }, "the objects set_corrections gave, in its order")
      .def_property_readonly("revealed_ids", [](const builder::ProblemBuilder& b) {
        std::vector<std::string> out;
        for (const auto& o : b.revealed()) out.push_back(o.id);
        return out;
      }, "the objects set_revealed gave, in its order")
      .def_property_readonly("hidden_ids", [](const builder::ProblemBuilder& b) {
        std::vector<std::string> out;
        for (const auto& o : b.hidden_objects()) out.push_back(o.id);
        return out;
      }, "the scene's hidden objects (set aside until revealed), in file order")
      .def_property_readonly("stages_run", &builder::ProblemBuilder::stages_run,
                             "the stages computed so far, in order");
  m.def("build_problem", [](const geometry::Scene& scene, const py::typing::Optional<BuildOptions>& options,
                            const py::typing::Union<bindings::PathLike, robot::RobotModel>& robot, std::uint64_t seed,
                            int threads,
                            const py::typing::Optional<
                                py::typing::Callable<void(std::string, std::size_t, std::size_t)>>& progress,
                            const std::vector<bindings::PathLike>& search_paths,
                            const std::string& method) -> std::pair<Problem, BuildReport> {
    BuildOptions o = options.is_none() ? BuildOptions{} : options.cast<BuildOptions>();  // a copy
    if (method == "plain") o.occlusion.trace.method = perception::TraceMethod::Plain;
    else if (method != "coherent") throw Error("build_problem: method '" + method + "' is not one of coherent, plain");
    o.robot = robot_arg(robot, scene, search_paths);
    bindings::Interruptible run;
    RunContext ctx;
    ctx.seed = seed;
    ctx.threads = threads;
    ctx.termination.cancel = &run.cancel();
    ctx.progress = run.callback<const std::string&, std::size_t, std::size_t>(progress);
    BuildReport report;
    Problem p = run.run([&] { return builder::build_problem(scene, o, ctx, &report); });
    return {std::move(p), std::move(report)};
  }, py::arg("scene"), py::kw_only(), py::arg("options") = py::none(), py::arg("robot") = "scene",
     py::arg("seed") = 1, py::arg("threads") = 0, py::arg("progress") = py::none(),
     py::arg("search_paths") = std::vector<bindings::PathLike>{}, py::arg("method") = "coherent",
     "Scene -> (Problem, BuildReport): cells, key-places, occluder sets, pick and base motions. robot: 'scene', "
     "'default', 'simple', a URDF file or a RobotModel; progress(stage, done, total)");
}
