// The robot model: URDF robots, forward and inverse kinematics (numpy in,
// numpy out; poses as 4x4 arrays, configurations as 1-D arrays).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/typing.h>

#include <optional>
#include <string>

#include "objsearch/error.hpp"
#include "objsearch/robot/inverse_kinematics.hpp"
#include "objsearch/robot/robot_file.hpp"
#include "objsearch/robot/robot_model.hpp"
#include "objsearch/robot/srdf.hpp"
#include "paths.hpp"
#include "mesh_arrays.hpp"

namespace py = pybind11;
using namespace objsearch;
using robot::RobotModel;

namespace {

using F64 = py::array_t<double, py::array::c_style | py::array::forcecast>;
using AnyDict = py::typing::Dict<py::str, py::object>;
using Paths = std::vector<bindings::PathLike>;

std::vector<std::string> path_strings(const Paths& paths) {
  std::vector<std::string> out;
  for (const bindings::PathLike& p : paths) out.push_back(bindings::path_of(p));
  return out;
}

Eigen::VectorXd configuration(const RobotModel& r, const F64& q, const std::string& what) {
  if (q.ndim() != 1 || q.shape(0) != r.dof())
    throw Error(what + ": expected " + std::to_string(r.dof()) + " joint values for robot '" + r.name() + "'");
  return Eigen::Map<const Eigen::VectorXd>(q.data(), r.dof());
}

Eigen::Vector3d base_of(const F64& b) {
  if (b.ndim() != 1 || b.shape(0) != 3) throw Error("base: expected (x, y, yaw)");
  return Eigen::Vector3d(b.data()[0], b.data()[1], b.data()[2]);
}

geometry::Pose pose_of(const F64& m, const std::string& what) {
  if (m.ndim() != 2 || m.shape(0) != 4 || m.shape(1) != 4) throw Error(what + ": expected a 4x4 array");
  Eigen::Matrix4d mat;
  auto r = m.unchecked<2>();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) mat(i, j) = r(i, j);
  geometry::Pose p = geometry::Pose::Identity();
  p.linear() = mat.topLeftCorner<3, 3>();
  p.translation() = mat.topRightCorner<3, 1>();
  // Re-orthonormalise so that a pose typed with a few digits still works.
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(p.linear(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  if ((p.linear() - svd.matrixU() * svd.matrixV().transpose()).norm() > 1e-3 || p.linear().determinant() <= 0)
    throw Error(what + ": the top-left 3x3 block is not a rotation");
  p.linear() = svd.matrixU() * svd.matrixV().transpose();
  return p;
}

Eigen::Matrix4d matrix(const geometry::Pose& p) { return p.matrix(); }

const char* kind_name(robot::JointType t) {
  switch (t) {
    case robot::JointType::Fixed: return "fixed";
    case robot::JointType::Revolute: return "revolute";
    case robot::JointType::Continuous: return "continuous";
    case robot::JointType::Prismatic: return "prismatic";
    case robot::JointType::Planar: return "planar";
    case robot::JointType::Floating: return "floating";
  }
  return "?";
}

std::optional<std::string> link_name_or_none(const RobotModel& r, int l) {
  if (l < 0) return std::nullopt;
  return r.links()[l].name;
}

int link_of(const RobotModel& r, const std::string& name) {
  const int l = r.link_index(name);
  if (l < 0) throw Error("robot '" + r.name() + "': no link '" + name + "'");
  return l;
}

/// The keyword arguments of load and from_string as RobotOptions.
robot::RobotOptions robot_options(const std::string& base_link, const std::string& tool_frame,
                                  const std::string& camera_link, const std::vector<std::string>& search_paths,
                                  bool load_meshes, const std::string& srdf = "", const std::string& group = "",
                                  const std::string& rest_state = "", int hull_vertices = 0) {
  robot::RobotOptions o;
  o.convex_meshes = hull_vertices > 0;
  o.hull_vertices = hull_vertices;
  o.base_link = base_link;
  o.tool_frame = tool_frame;
  o.camera_link = camera_link;
  o.search_paths = search_paths;
  o.load_meshes = load_meshes;
  o.srdf = srdf;
  o.group = group;
  o.rest_state = rest_state;
  return o;
}

std::optional<std::string> joint_name_or_none(const RobotModel& r, int j) {
  if (j < 0) return std::nullopt;
  return r.joints()[j].name;
}

}  // namespace

AnyDict srdf_dict(const robot::Srdf& s) {
  py::list groups, states, effectors, virtuals, pairs;
  for (const auto& g : s.groups)
    groups.append(py::dict(py::arg("name") = g.name, py::arg("base_link") = g.base_link, py::arg("tip_link") = g.tip_link,
                           py::arg("joints") = g.joints, py::arg("links") = g.links, py::arg("subgroups") = g.subgroups));
  for (const auto& st : s.group_states)
    states.append(py::dict(py::arg("name") = st.name, py::arg("group") = st.group, py::arg("values") = st.values));
  for (const auto& e : s.end_effectors)
    effectors.append(py::dict(py::arg("name") = e.name, py::arg("parent_link") = e.parent_link, py::arg("group") = e.group,
                              py::arg("parent_group") = e.parent_group));
  for (const auto& v : s.virtual_joints)
    virtuals.append(py::dict(py::arg("name") = v.name, py::arg("type") = v.type, py::arg("parent_frame") = v.parent_frame,
                             py::arg("child_link") = v.child_link));
  for (const auto& d : s.disabled_collisions)
    pairs.append(py::make_tuple(d.link1, d.link2, d.reason));
  return AnyDict(py::arg("robot") = s.robot_name, py::arg("groups") = groups, py::arg("group_states") = states,
                  py::arg("end_effectors") = effectors, py::arg("virtual_joints") = virtuals,
                  py::arg("disabled_collisions") = pairs);
}

void init_robot(py::module_& m) {
  m.def("read_srdf", [](const bindings::PathLike& path) { return srdf_dict(robot::read_srdf(bindings::path_of(path))); },
        py::arg("path"),
        "What objsearch reads from an SRDF: groups, group_states, end_effectors, virtual_joints, disabled_collisions "
        "(link1, link2, reason), in file order");
  py::class_<RobotModel>(m, "RobotModel",
                         "A robot from URDF: links with collision geometry, a mobile base (x, y, yaw), an arm chain")
      .def_static("load", [](const bindings::PathLike& file, const std::string& base_link, const std::string& tool_frame,
                             const std::string& camera_link, const Paths& search_path_args,
                             bool load_meshes, const bindings::PathLike& srdf_file, const std::string& group,
                             const std::string& rest_state, int hull_vertices) {
        const std::string path = bindings::path_of(file), srdf = bindings::path_of(srdf_file);
        const std::vector<std::string> search_paths = path_strings(search_path_args);
        if (robot::is_robot_file(path)) {
          if (!base_link.empty() || !tool_frame.empty() || !camera_link.empty() || !srdf.empty() || !group.empty() ||
              !rest_state.empty() || hull_vertices != 0)
            throw Error(path + ": a robot file says its links, SRDF, group, rest and hulls itself; edit the file instead");
          return robot::load_robot(robot::read_robot_file(path, search_paths));
        }
        return RobotModel::load(path, robot_options(base_link, tool_frame, camera_link, search_paths, load_meshes, srdf,
                                                    group, rest_state, hull_vertices));
      }, py::arg("path"), py::arg("base_link") = "", py::arg("tool_frame") = "", py::arg("camera_link") = "",
         py::arg("search_paths") = Paths{}, py::arg("load_meshes") = true, py::arg("srdf") = "",
         py::arg("group") = "", py::arg("rest_state") = "", py::arg("hull_vertices") = 0,
         "Reads a URDF file (with an optional SRDF: its group's chain and end effector, a group_state as the rest, its "
         "disabled collision pairs) or a robot file (objsearch.robot/1, .yaml); package:// URIs resolve against "
         "search_paths, ROS_PACKAGE_PATH and AMENT_PREFIX_PATH. hull_vertices > 0: each collision mesh collides as a "
         "convex polytope of at most that many vertices that contains it (docs/robot-format.md, \"Bounded hulls\")")
      .def_static("from_string", [](const std::string& urdf, const bindings::PathLike& base_dir,
                                    const std::string& base_link, const std::string& tool_frame,
                                    const std::string& camera_link, const Paths& search_paths, bool load_meshes) {
        return RobotModel::from_string(urdf, bindings::path_of(base_dir),
                                       robot_options(base_link, tool_frame, camera_link, path_strings(search_paths),
                                                     load_meshes));
      }, py::arg("urdf"), py::arg("base_dir") = "", py::arg("base_link") = "", py::arg("tool_frame") = "",
         py::arg("camera_link") = "", py::arg("search_paths") = Paths{},
         py::arg("load_meshes") = true)
      .def_static("default_robot", &RobotModel::default_robot, "objsearch's mobile manipulator (built in)")
      .def_property_readonly("name", &RobotModel::name)
      .def_property_readonly("head_pan_joint", [](const RobotModel& r) { return joint_name_or_none(r, r.head_pan_joint()); })
      .def_property_readonly("head_tilt_joint", [](const RobotModel& r) { return joint_name_or_none(r, r.head_tilt_joint()); })
      .def_property_readonly("torso_joint", [](const RobotModel& r) { return joint_name_or_none(r, r.torso_joint()); })
      .def_property_readonly("gripper_opening", &RobotModel::gripper_opening, "m between the open fingers (0: not known)")
      .def_property_readonly("approach_axis", &RobotModel::approach_axis, "the grasp's approach in the tool frame")
      .def_property_readonly("closing_axis", &RobotModel::closing_axis, "the fingers' closing direction in the tool frame")
      .def_property_readonly("has_srdf", &RobotModel::has_srdf)
      .def_property_readonly("files", &RobotModel::files, "every file read to make it: robot file, URDFs, SRDF, meshes")
      .def_property_readonly("self_collision_rule", &RobotModel::self_collision_rule,
                             "which self pairs are checked: the SRDF's, or guessed")
      .def_property_readonly("disabled_collisions", [](const RobotModel& r) {
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& [a, b] : r.disabled_collisions()) out.emplace_back(r.links()[a].name, r.links()[b].name);
        return out;
      }, "the SRDF's disabled pairs (link names, sorted by link index)")
      .def_property_readonly("speeds", [](const RobotModel& r) {
        const robot::RobotSpeeds& s = r.speeds();
        return py::typing::Dict<py::str, py::object>(
            py::dict(py::arg("given") = s.given, py::arg("joint") = s.joint, py::arg("prismatic") = s.prismatic,
                     py::arg("base") = s.base, py::arg("head") = s.head, py::arg("torso") = s.torso));
      }, "the robot file's speeds (given: it names them; they then replace the build's defaults): "
         "joint rad/s, prismatic m/s, base m/s, head rad/s, torso m/s")
      .def_property_readonly("dof", &RobotModel::dof)
      .def_property_readonly("link_names", &RobotModel::link_names)
      .def_property_readonly("joint_names", &RobotModel::arm_joint_names, "the arm joints, in the order of q")
      .def_property_readonly("lower", &RobotModel::lower)
      .def_property_readonly("upper", &RobotModel::upper)
      .def_property_readonly("velocity_limits", &RobotModel::velocity_limits)
      .def_property("rest", &RobotModel::rest, [](RobotModel& r, const F64& q) { r.set_rest(configuration(r, q, "rest")); })
      .def_property_readonly("has_base_joint", &RobotModel::has_base_joint)
      .def_property_readonly("arm_base_link", [](const RobotModel& r) { return link_name_or_none(r, r.arm_base_link()); })
      .def_property_readonly("tool_link", [](const RobotModel& r) { return link_name_or_none(r, r.tool_link()); })
      .def_property_readonly("camera_link", [](const RobotModel& r) { return link_name_or_none(r, r.camera_link()); })
      .def_property_readonly("arm_links", [](const RobotModel& r) {
        std::vector<std::string> out;
        for (int l : r.arm_links()) out.push_back(r.links()[l].name);
        return out;
      }, "links that the arm joints move")
      .def("link_geometry", [](const RobotModel& r, const std::string& name) {
        const robot::RobotLink& link = r.links()[link_of(r, name)];
        py::typing::List<AnyDict> out;
        for (size_t i = 0; i < link.shapes.size(); ++i) {
          const geometry::Shape& s = link.shapes[i];
          AnyDict d;
          d["kind"] = geometry::to_string(s.kind);
          d["pose"] = matrix(link.shape_poses[i]);
          d["triangles"] = s.kind == geometry::Shape::Kind::Mesh ? s.mesh.triangles.size() : s.triangles().triangles.size();
          d["mesh_path"] = s.mesh_path;
          const py::tuple vf = bindings::mesh_arrays(s.kind == geometry::Shape::Kind::Mesh ? s.mesh : s.triangles());
          d["vertices"] = vf[0];  // in the shape's frame (pose puts it in the link's)
          d["faces"] = vf[1];
          out.append(d);
        }
        return out;
      }, py::arg("link"), "collision shapes of a link: kind, pose in the link frame, triangles, mesh_path, vertices (n, 3), faces (m, 3)")
      .def("link_radius", [](const RobotModel& r, const std::string& name) { return r.links()[link_of(r, name)].radius; },
           py::arg("link"))
      .def("joint_types", [](const RobotModel& r) {
        py::typing::Dict<py::str, py::str> d;
        for (const auto& j : r.joints()) d[py::str(j.name)] = kind_name(j.type);
        return d;
      })
      .def("link_poses", [](const RobotModel& r, const F64& base, const F64& q) {
        std::vector<geometry::Pose> poses;
        r.link_poses(base_of(base), configuration(r, q, "link_poses"), poses);
        py::typing::Dict<py::str, py::array_t<double>> d;
        for (size_t i = 0; i < poses.size(); ++i) d[py::str(r.links()[i].name)] = matrix(poses[i]);
        return d;
      }, py::arg("base"), py::arg("q"), "{link name: 4x4 world pose} with the base at (x, y, yaw)")
      .def("arm_base_pose", [](const RobotModel& r, const F64& base) { return matrix(r.arm_base_pose(base_of(base))); },
           py::arg("base"))
      .def("arm_fk", [](const RobotModel& r, const F64& q) { return matrix(r.arm_fk(configuration(r, q, "arm_fk"))); },
           py::arg("q"), "the tool frame in the arm base link frame (4x4)")
      .def("tool_pose", [](const RobotModel& r, const F64& base, const F64& q) {
        return matrix(r.tool_pose(base_of(base), configuration(r, q, "tool_pose")));
      }, py::arg("base"), py::arg("q"), "the tool frame in the world (4x4)")
      .def("arm_jacobian", [](const RobotModel& r, const F64& q) {
        return Eigen::MatrixXd(r.arm_jacobian(configuration(r, q, "arm_jacobian")));
      }, py::arg("q"), "(6, dof): linear then angular velocity of the tool, arm base frame")
      .def("displacement_bound", [](const RobotModel& r, const std::string& link, const F64& dq, double extra) {
        return r.displacement_bound(link_of(r, link), configuration(r, dq, "displacement_bound"), extra);
      }, py::arg("link"), py::arg("dq"), py::arg("extra_radius") = 0.0)
      .def("solve_ik", [](const RobotModel& r, const F64& target, const py::typing::Optional<F64>& seed_q,
                          std::uint64_t seed, int restarts) -> std::optional<Eigen::VectorXd> {
        const geometry::Pose t = pose_of(target, "solve_ik target");
        const Eigen::VectorXd start = seed_q.is_none() ? r.rest() : configuration(r, seed_q.cast<F64>(), "solve_ik seed_q");
        robot::IkOptions o;
        o.restarts = restarts;
        std::optional<Eigen::VectorXd> q;
        {
          py::gil_scoped_release release;
          q = robot::solve_ik(r, t, start, o, seed);
        }
        return q;
      }, py::arg("target"), py::arg("seed_q") = py::none(), py::arg("seed") = 1, py::arg("restarts") = 30,
         "q reaching the 4x4 tool pose `target` (in the arm base frame), or None");
}
