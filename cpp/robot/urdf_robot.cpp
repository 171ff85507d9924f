// RobotModel from URDF (urdfdom): links with their collision geometry (the
// same reading as static furniture: urdf_common.hpp), joints with limits
// and mimic, then RobotModel::finish for the structure.
#include <algorithm>
#include <cmath>
#include <map>

#include "../geometry/urdf_common.hpp"
#include "urdf_mount.hpp"
#include "objsearch/error.hpp"
#include "objsearch/robot/robot_model.hpp"
#include "objsearch/robot/srdf.hpp"
#include "objsearch/geometry/convex_hull.hpp"

namespace objsearch::robot {

namespace detail {
extern const char* const default_robot_urdf;  // generated from data/robots/objsearch_mm.urdf
}

namespace {

using geometry::urdf_detail::to_pose;

constexpr double kPi = 3.14159265358979323846;

JointType joint_type(const urdf::Joint& j, const std::string& source) {
  switch (j.type) {
    case urdf::Joint::REVOLUTE: return JointType::Revolute;
    case urdf::Joint::CONTINUOUS: return JointType::Continuous;
    case urdf::Joint::PRISMATIC: return JointType::Prismatic;
    case urdf::Joint::FLOATING: return JointType::Floating;
    case urdf::Joint::PLANAR: return JointType::Planar;
    case urdf::Joint::FIXED: return JointType::Fixed;
    default: break;
  }
  throw Error(source + ": joint '" + j.name + "' has an unknown type");
}

}  // namespace

RobotModel RobotModel::from_string(const std::string& urdf_xml, const std::string& base_dir,
                                   const RobotOptions& options, const std::string& source) {
  if (options.hull_vertices < 0 || (options.hull_vertices > 0 && options.hull_vertices < 8))
    throw Error(source + ": hull_vertices " + std::to_string(options.hull_vertices) +
                ": 0 (meshes as given) or at least 8 (each mesh as a hull of at most that many vertices)");
  const urdf::ModelInterfaceSharedPtr model = geometry::urdf_detail::parse_urdf(urdf_xml, source);

  RobotModel robot;
  robot.name_ = model->getName();
  // Links depth first from the root, so that names come in tree order.
  std::map<std::string, int> link_of;
  std::vector<urdf::LinkConstSharedPtr> stack{model->getRoot()};
  std::vector<urdf::LinkConstSharedPtr> urdf_links;
  while (!stack.empty()) {
    urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    link_of[link->name] = static_cast<int>(urdf_links.size());
    urdf_links.push_back(link);
    for (auto it = link->child_links.rbegin(); it != link->child_links.rend(); ++it) stack.push_back(*it);
  }
  const std::string dir = base_dir.empty() ? std::string(".") : base_dir;
  for (const auto& ul : urdf_links) {
    RobotLink link;
    link.name = ul->name;
    for (const auto& element : geometry::urdf_detail::collision_geometry(*ul)) {
      if (!options.load_meshes && element.geometry->type == urdf::Geometry::MESH) continue;
      geometry::Shape shape = geometry::urdf_detail::to_shape(*element.geometry, source, ul->name, dir, options.search_paths);
      if (options.convex_meshes && shape.kind == geometry::Shape::Kind::Mesh) {
        const std::string what = source + ": link '" + ul->name + "' mesh " + shape.mesh_path;
        shape.mesh = options.hull_vertices > 0 ? geometry::bounded_hull(shape.mesh, options.hull_vertices, what)
                                               : geometry::convex_hull(shape.mesh, what);
        shape.convex = true;
      }
      link.shapes.push_back(std::move(shape));
      link.shape_poses.push_back(to_pose(element.origin));
    }
    robot.links_.push_back(std::move(link));
  }

  // Joints in the order of their child links (so parents come first).
  std::map<std::string, int> joint_of;
  std::vector<urdf::JointConstSharedPtr> urdf_joints;
  for (const auto& ul : urdf_links) {
    if (!ul->parent_joint) continue;
    const urdf::Joint& uj = *ul->parent_joint;
    RobotJoint joint;
    joint.name = uj.name;
    joint.type = joint_type(uj, source);
    joint.parent_link = link_of.at(uj.parent_link_name);
    joint.child_link = link_of.at(uj.child_link_name);
    joint.origin = to_pose(uj.parent_to_joint_origin_transform);
    const Vec3 axis(uj.axis.x, uj.axis.y, uj.axis.z);
    if (joint.type != JointType::Fixed && joint.type != JointType::Floating) {
      if (!(axis.norm() > 1e-9)) throw Error(source + ": joint '" + uj.name + "' has a zero axis");
      joint.axis = axis.normalized();
    }
    if (joint.type == JointType::Continuous) {
      joint.lower = -kPi;
      joint.upper = kPi;
    } else if (uj.limits && (joint.type == JointType::Revolute || joint.type == JointType::Prismatic)) {
      joint.lower = uj.limits->lower;
      joint.upper = uj.limits->upper;
      if (joint.lower > joint.upper)
        throw Error(source + ": joint '" + uj.name + "': lower limit " + std::to_string(joint.lower) +
                    " above upper limit " + std::to_string(joint.upper));
    }
    if (uj.limits) {
      // 0 is "not given" (CAD exporters write velocity="0"); speeds come from
      // the robot file or PickOptions.
      if (!(uj.limits->velocity >= 0) || !std::isfinite(uj.limits->velocity))
        throw Error(source + ": joint '" + uj.name + "': velocity limit " + std::to_string(uj.limits->velocity) +
                    " (must be finite and >= 0; 0: not given)");
      joint.velocity = uj.limits->velocity;
    }
    robot.links_[joint.child_link].parent_joint = static_cast<int>(robot.joints_.size());
    joint_of[uj.name] = static_cast<int>(robot.joints_.size());
    robot.joints_.push_back(joint);
    urdf_joints.push_back(ul->parent_joint);
  }
  for (size_t j = 0; j < urdf_joints.size(); ++j) {
    const auto& mimic = urdf_joints[j]->mimic;
    if (!mimic) continue;
    auto it = joint_of.find(mimic->joint_name);
    if (it == joint_of.end())
      throw Error(source + ": joint '" + urdf_joints[j]->name + "' mimics unknown joint '" + mimic->joint_name + "'");
    robot.joints_[j].mimic_joint = it->second;
    robot.joints_[j].mimic_multiplier = mimic->multiplier;
    robot.joints_[j].mimic_offset = mimic->offset;
  }

  robot.finish(options, source);
  return robot;
}

RobotModel RobotModel::load(const std::string& urdf_path, const RobotOptions& options) {
  const detail::UrdfText text = detail::read_urdf_text(urdf_path);
  RobotModel robot = from_string(text.xml, text.dir, options, text.source);
  robot.add_source_files({urdf_path});
  return robot;
}

void RobotModel::add_source_files(const std::vector<std::string>& files) {
  source_files_.insert(source_files_.end(), files.begin(), files.end());
}

std::vector<std::string> RobotModel::files() const {
  std::vector<std::string> out = source_files_;
  if (!srdf_source_.empty()) out.push_back(srdf_source_);
  for (const RobotLink& link : links_)
    for (const auto& shape : link.shapes)
      if (shape.kind == geometry::Shape::Kind::Mesh) out.push_back(shape.mesh_path);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

namespace {

/// What data/robots/objsearch_mm.yaml says, for the built-in copy.
RobotOptions default_robot_options() {
  const double deg = kPi / 180.0;
  RobotOptions o;
  o.tool_frame = "tool";
  o.camera_link = "head_camera";
  o.head_pan_joint = "head_pan_joint";
  o.head_tilt_joint = "head_tilt_joint";
  o.torso_joint = "torso_lift_joint";
  // Torso up, head 20 deg down; the arm tucked: upper arm up, forearm
  // folded down in front of it, the hand turned sideways to the right;
  // clear of the base, mast and head by 1 cm or more, inside the footprint
  // radius. The elbow-up fold makes IK from rest prefer elbow-up solutions
  // (forearm hanging down in front of a shelf).
  o.joint_values = {{"torso_lift_joint", 0.85},        {"head_pan_joint", 0.0},
                    {"head_tilt_joint", 20.0 * deg},   {"shoulder_pan_joint", 0.0},
                    {"shoulder_lift_joint", -95.0 * deg}, {"elbow_joint", 165.0 * deg},
                    {"wrist_1_joint", 20.0 * deg},     {"wrist_2_joint", -90.0 * deg},
                    {"wrist_3_joint", 0.0}};
  o.gripper_opening = 0.18;
  o.speeds.given = true;
  o.speeds.joint = 30.0 * deg;
  o.speeds.prismatic = 0.15;
  o.speeds.torso = 0.15;
  o.speeds.head = 1.0;
  o.speeds.base = 0.2;
  return o;
}

}  // namespace

RobotModel RobotModel::default_robot() {
  return from_string(detail::default_robot_urdf, "", default_robot_options(), "objsearch_mm.urdf (built in)");
}

RobotModel RobotModel::default_arm() {
  RobotOptions o = default_robot_options();
  o.base_link = "arm_base_link";
  return from_string(detail::default_robot_urdf, "", o, "objsearch_mm.urdf (built in)");
}

}  // namespace objsearch::robot
