// The robot's structure once read (finish: tree order, base, arm chain,
// camera, reach tables) and its kinematics (Eigen). The URDF reader is
// urdf_robot.cpp.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>

#include "objsearch/error.hpp"
#include "objsearch/geometry/collision.hpp"
#include "objsearch/robot/robot_model.hpp"
#include "objsearch/robot/srdf.hpp"

namespace objsearch::robot {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool contains_camera(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower.find("camera") != std::string::npos;
}

/// Radius of a ball about the link frame's origin holding the shape at
/// `pose`: exact for boxes, cylinders, spheres and meshes (the farthest
/// vertex bounds the farthest point of their convex hull).
double shape_reach(const geometry::Shape& s, const Pose& pose) {
  const Vec3 c = pose.translation();
  switch (s.kind) {
    case geometry::Shape::Kind::Sphere: return c.norm() + s.radius;
    case geometry::Shape::Kind::Box: {
      double r = 0.0;
      for (int i = 0; i < 8; ++i) {
        const Vec3 corner(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
        r = std::max(r, (pose * corner.cwiseProduct(s.size)).norm());
      }
      return r;
    }
    case geometry::Shape::Kind::Cylinder: {
      // The farthest point is on one end circle: centre e, axis a; the circle
      // point farthest from the origin is e + radius * (unit part of e
      // across a).
      const Vec3 a = pose.linear().col(2);
      double r = 0.0;
      for (double h : {-0.5 * s.length, 0.5 * s.length}) {
        const Vec3 e = c + h * a;
        const double along = e.dot(a);
        const double across = (e - along * a).norm();
        r = std::max(r, std::hypot(along, across + s.radius));
      }
      return r;
    }
    case geometry::Shape::Kind::Mesh: {
      double r = 0.0;
      for (const Vec3& v : s.mesh.vertices) r = std::max(r, (pose * v).norm());
      return r;
    }
  }
  return 0.0;
}

}  // namespace

int RobotModel::link_index(const std::string& name) const {
  for (size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

int RobotModel::joint_index(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<std::string> RobotModel::link_names() const {
  std::vector<std::string> out;
  for (const RobotLink& l : links_) out.push_back(l.name);
  return out;
}

std::vector<std::string> RobotModel::arm_joint_names() const {
  std::vector<std::string> out;
  for (int j : arm_joints_) out.push_back(joints_[j].name);
  return out;
}

Eigen::VectorXd RobotModel::lower() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[arm_joints_[i]].lower;
  return v;
}

Eigen::VectorXd RobotModel::upper() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[arm_joints_[i]].upper;
  return v;
}

Eigen::VectorXd RobotModel::velocity_limits() const {
  Eigen::VectorXd v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = joints_[arm_joints_[i]].velocity;
  return v;
}

Eigen::VectorXd RobotModel::clamp(const Eigen::VectorXd& q) const {
  if (q.size() != dof())
    throw Error("robot '" + name_ + "': configuration has " + std::to_string(q.size()) + " values, the arm has " +
                std::to_string(dof()) + " joints");
  Eigen::VectorXd out = q;
  clamp_in_place(out);
  return out;
}

bool RobotModel::turns_past_circle(int i) const {
  const RobotJoint& j = joints_[arm_joints_[i]];
  // Past a circle by more than a URDF's rounding of pi (a UR5's elbow: +-3.14159265359).
  return j.type == JointType::Revolute && j.upper - j.lower > 2.0 * kPi + 1e-6;
}

Eigen::VectorXd RobotModel::nearest_turn(const Eigen::VectorXd& q, const Eigen::VectorXd& ref) const {
  if (q.size() != dof() || ref.size() != dof())
    throw Error("robot '" + name_ + "': nearest_turn needs configurations of " + std::to_string(dof()) + " values");
  Eigen::VectorXd out = q;
  for (int i = 0; i < dof(); ++i) {
    if (!turns_past_circle(i)) continue;
    const RobotJoint& j = joints_[arm_joints_[i]];
    const double turns = std::round((ref[i] - q[i]) / (2.0 * kPi));
    // The nearest whole turn, or the next one back inside the limits.
    for (double k : {turns, turns - 1.0, turns + 1.0}) {
      const double v = q[i] + 2.0 * kPi * k;
      if (v >= j.lower && v <= j.upper && std::abs(v - ref[i]) < std::abs(out[i] - ref[i])) out[i] = v;
    }
  }
  return out;
}

void RobotModel::clamp_in_place(Eigen::Ref<Eigen::VectorXd> q) const {
  if (q.size() != dof())
    throw Error("robot '" + name_ + "': configuration has " + std::to_string(q.size()) + " values, the arm has " +
                std::to_string(dof()) + " joints");
  for (int i = 0; i < dof(); ++i) {
    const RobotJoint& j = joints_[arm_joints_[i]];
    if (j.type == JointType::Continuous) q[i] = std::remainder(q[i], 2.0 * kPi);
    q[i] = std::min(std::max(q[i], j.lower), j.upper);
  }
}

void RobotModel::set_rest(const Eigen::VectorXd& q) {
  if (q.size() != dof())
    throw Error("robot '" + name_ + "': rest has " + std::to_string(q.size()) + " values, the arm has " +
                std::to_string(dof()) + " joints");
  for (int i = 0; i < dof(); ++i) {
    const RobotJoint& j = joints_[arm_joints_[i]];
    if (!(q[i] >= j.lower - 1e-12 && q[i] <= j.upper + 1e-12))
      throw Error("robot '" + name_ + "': rest value " + std::to_string(q[i]) + " of joint '" + j.name +
                  "' is outside its limits [" + std::to_string(j.lower) + ", " + std::to_string(j.upper) + "]");
  }
  rest_ = q;
}

// ---- structure --------------------------------------------------------------

namespace {

/// The options with what the SRDF says filled in where the caller said
/// nothing: the group's chain, the end effector as the tool frame, the
/// rest state's joint values.
RobotOptions with_srdf(const RobotOptions& options, const Srdf& srdf) {
  RobotOptions o = options;
  if (!o.group.empty()) {
    const Srdf::Group* g = srdf.group(o.group);
    if (!g) {
      std::vector<std::string> names;
      for (const auto& x : srdf.groups) names.push_back(x.name);
      throw Error(srdf.source + ": no group '" + o.group + "' (groups: " + (names.empty() ? "none" : join(names)) + ")");
    }
    if (o.base_link.empty()) o.base_link = g->base_link;
    if (o.tool_frame.empty()) {
      for (const auto& ee : srdf.end_effectors)
        if (ee.group == o.group || ee.parent_group == o.group) o.tool_frame = ee.parent_link;
      if (o.tool_frame.empty()) o.tool_frame = g->tip_link;
    }
  }
  if (!o.rest_state.empty()) {
    const Srdf::GroupState* st = srdf.state(o.rest_state);
    if (!st) {
      std::vector<std::string> names;
      for (const auto& x : srdf.group_states) names.push_back(x.name);
      throw Error(srdf.source + ": no group_state '" + o.rest_state + "' (states: " +
                  (names.empty() ? "none" : join(names)) + ")");
    }
    for (const auto& [joint, value] : st->values) o.joint_values.emplace(joint, value);  // explicit values win
  }
  return o;
}

}  // namespace

void RobotModel::finish(const RobotOptions& options_in, const std::string& source) {
  RobotOptions options = options_in;
  Srdf srdf;
  if (!options.srdf.empty()) {
    srdf = read_srdf(options.srdf);
    options = with_srdf(options, srdf);
    srdf_source_ = options.srdf;
  } else if (!options.group.empty() || !options.rest_state.empty()) {
    throw Error(source + ": a group or rest state needs an SRDF");
  }
  if (!options.tool_offset.isApprox(Pose::Identity())) add_tool_offset(options, source);
  const std::vector<std::vector<int>> children = order_tree(source);
  for (RobotLink& link : links_) {
    link.radius = 0.0;
    for (size_t i = 0; i < link.shapes.size(); ++i)
      link.radius = std::max(link.radius, shape_reach(link.shapes[i], link.shape_poses[i]));
  }
  // The base: the first planar or floating joint from the root, if any.
  base_joint_ = -1;
  for (int j : order_)
    if (joints_[j].type == JointType::Planar || joints_[j].type == JointType::Floating) {
      base_joint_ = j;
      break;
    }
  choose_frames(options, children, source);
  build_chain(source);
  resolve_joint_values(options.joint_values, source);
  build_reach_tables();
  rest_ = clamp(Eigen::VectorXd::Zero(dof()));
  for (int i = 0; i < dof(); ++i) {
    auto it = options.joint_values.find(joints_[arm_joints_[i]].name);
    if (it != options.joint_values.end()) rest_[i] = it->second;
  }
  set_rest(rest_);  // checks the limits
  apply_description(options, source);
  if (!srdf_source_.empty()) apply_srdf(srdf, options.srdf_links, source);
  measure_hand();
  compile_chain();
}

void RobotModel::measure_hand() {
  hand_reach_ = 0.0;
  if (dof() == 0) return;
  std::vector<Pose> poses;
  link_poses(Eigen::Vector3d::Zero(), rest_, poses);
  const Pose to_tool = poses[tool_link_].inverse();
  for (int l = 0; l < static_cast<int>(links_.size()); ++l) {
    if (moves_relative(l, tool_link_)) continue;
    for (std::size_t s = 0; s < links_[l].shapes.size(); ++s) {
      const geometry::Aabb b = geometry::transformed_bounds(links_[l].shapes[s].local_bounds(),
                                                            to_tool * poses[l] * links_[l].shape_poses[s]);
      for (int corner = 0; corner < 8; ++corner) {
        const Vec3 c((corner & 1) ? b.hi.x() : b.lo.x(), (corner & 2) ? b.hi.y() : b.lo.y(),
                     (corner & 4) ? b.hi.z() : b.lo.z());
        hand_reach_ = std::max(hand_reach_, c.dot(approach_axis_));
      }
    }
  }
}

void RobotModel::add_tool_offset(RobotOptions& options, const std::string& source) {
  const int parent = link_index(options.tool_frame);
  if (parent < 0)
    throw Error(source + ": tool frame '" + options.tool_frame + "' (for the tool offset) is not a link of the URDF");
  RobotLink tcp;
  tcp.name = options.tool_frame + "_objsearch_tool";
  RobotJoint joint;
  joint.name = tcp.name + "_joint";
  joint.type = JointType::Fixed;
  joint.parent_link = parent;
  joint.child_link = static_cast<int>(links_.size());
  joint.origin = options.tool_offset;
  tcp.parent_joint = static_cast<int>(joints_.size());
  links_.push_back(tcp);
  joints_.push_back(joint);
  options.tool_frame = tcp.name;
}

void RobotModel::apply_description(const RobotOptions& options, const std::string& source) {
  auto joint_named = [&](const std::string& name, const std::string& what, bool prismatic) {
    if (name.empty()) return -1;
    const int j = joint_index(name);
    if (j < 0) throw Error(source + ": " + what + " '" + name + "' is not a joint of the URDF");
    const JointType t = joints_[j].type;
    if (prismatic ? t != JointType::Prismatic : (t != JointType::Revolute && t != JointType::Continuous))
      throw Error(source + ": " + what + " '" + name + "' must be a " + (prismatic ? "prismatic" : "revolute") +
                  " joint");
    return j;
  };
  head_pan_joint_ = joint_named(options.head_pan_joint, "head pan joint", false);
  head_tilt_joint_ = joint_named(options.head_tilt_joint, "head tilt joint", false);
  torso_joint_ = joint_named(options.torso_joint, "torso joint", true);
  auto unit = [&](const Vec3& v, const std::string& what) {
    if (!(v.norm() > 1e-9) || !v.allFinite()) throw Error(source + ": " + what + " must be a non-zero vector");
    return Vec3(v.normalized());
  };
  camera_axis_ = unit(options.camera_axis, "camera axis");
  approach_axis_ = unit(options.approach_axis, "approach axis");
  closing_axis_ = unit(options.closing_axis, "closing axis");
  if (std::abs(approach_axis_.dot(closing_axis_)) > 1e-6)
    throw Error(source + ": the approach and closing axes must be at right angles");
  if (!(options.gripper_opening >= 0) || !std::isfinite(options.gripper_opening))
    throw Error(source + ": gripper opening must be a non-negative number of metres");
  gripper_opening_ = options.gripper_opening;
  const RobotSpeeds& v = options.speeds;
  for (double x : {v.joint, v.prismatic, v.base, v.head, v.torso})
    if (!(x > 0) || !std::isfinite(x)) throw Error(source + ": every speed must be a positive number");
  speeds_ = v;
}

void RobotModel::apply_srdf(const Srdf& srdf, const std::vector<std::string>& scope, const std::string& source) {
  srdf_scope_.clear();
  if (!scope.empty()) {
    srdf_scope_.assign(links_.size(), 0);
    for (const std::string& name : scope) {
      const int l = link_index(name);
      if (l < 0) throw Error(source + ": the SRDF's link '" + name + "' is not a link of the robot");
      srdf_scope_[l] = 1;
    }
  }
  for (const auto& v : srdf.virtual_joints) {
    if (!scope.empty()) break;  // a mounted arm: the mount is its base
    if (v.type == "fixed") {
      fixed_base_ = true;
    } else if (link_index(v.child_link) != root_link_) {
      throw Error(srdf.source + ": virtual joint '" + v.name + "' moves '" + v.child_link +
                  "', not the root link '" + links_[root_link_].name + "' (the base must be the root)");
    }
  }
  disabled_collisions_.clear();
  for (const auto& d : srdf.disabled_collisions) {
    const int a = link_index(d.link1), b = link_index(d.link2);
    if (a < 0 || b < 0)
      throw Error(srdf.source + ": disable_collisions names link '" + (a < 0 ? d.link1 : d.link2) +
                  "', which the URDF does not have");
    disabled_collisions_.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(disabled_collisions_.begin(), disabled_collisions_.end());
  disabled_collisions_.erase(std::unique(disabled_collisions_.begin(), disabled_collisions_.end()),
                             disabled_collisions_.end());
}

bool RobotModel::moves_relative(int a, int b) const {
  // Joints from each link up to the root; the path between the two is the
  // joints one of them has and the other does not.
  auto up = [&](int l) {
    std::vector<int> joints;
    for (; links_[l].parent_joint >= 0; l = joints_[links_[l].parent_joint].parent_link) joints.push_back(links_[l].parent_joint);
    return joints;
  };
  const std::vector<int> ja = up(a), jb = up(b);
  for (int j : ja)
    if (driven(j) && std::find(jb.begin(), jb.end(), j) == jb.end()) return true;
  for (int j : jb)
    if (driven(j) && std::find(ja.begin(), ja.end(), j) == ja.end()) return true;
  return false;
}

std::string RobotModel::self_collision_rule() const {
  if (has_srdf())
    return "SRDF " + srdf_source_ + ": " + std::to_string(disabled_collisions_.size()) + " disabled pairs" +
           (srdf_scope_.empty() ? "" : " among its own links; pairs with the others guessed");
  return "guessed (no SRDF): pairs joined by a joint, arm links one link apart, and pairs touching at rest or at "
         "zero are skipped";
}

std::vector<std::vector<int>> RobotModel::order_tree(const std::string& source) {
  const int nl = static_cast<int>(links_.size()), nj = static_cast<int>(joints_.size());
  root_link_ = -1;
  for (int l = 0; l < nl; ++l)
    if (links_[l].parent_joint < 0) {
      if (root_link_ >= 0)
        throw Error(source + ": more than one root link ('" + links_[root_link_].name + "', '" + links_[l].name + "')");
      root_link_ = l;
    }
  if (root_link_ < 0) throw Error(source + ": no root link");
  std::vector<std::vector<int>> children(nl);
  for (int j = 0; j < nj; ++j) children[joints_[j].parent_link].push_back(j);
  order_.clear();
  std::vector<int> frontier{root_link_};  // breadth first: parents before children
  for (size_t next = 0; next < frontier.size(); ++next)
    for (int j : children[frontier[next]]) {
      order_.push_back(j);
      frontier.push_back(joints_[j].child_link);
    }
  if (static_cast<int>(order_.size()) != nj) throw Error(source + ": the joints do not form one tree");
  return children;
}

bool RobotModel::is_ancestor(int above, int link) const {
  for (int cur = link;; cur = joints_[links_[cur].parent_joint].parent_link) {
    if (cur == above) return true;
    if (links_[cur].parent_joint < 0) return false;
  }
}

void RobotModel::choose_frames(const RobotOptions& options, const std::vector<std::vector<int>>& children,
                               const std::string& source) {
  auto fail = [&](const std::string& what) { throw Error(source + ": " + what); };
  auto find_link = [&](const std::string& name, const std::string& what) {
    const int l = link_index(name);
    if (l < 0) fail(what + " '" + name + "' is not a link of the URDF; its links: " + join(link_names()));
    return l;
  };
  if (!options.base_link.empty())
    arm_base_link_ = find_link(options.base_link, "base link");
  else
    arm_base_link_ = base_joint_ >= 0 ? joints_[base_joint_].child_link : root_link_;
  if (base_joint_ >= 0 && !is_ancestor(joints_[base_joint_].child_link, arm_base_link_))
    fail("base link '" + links_[arm_base_link_].name + "' is above the base joint '" + joints_[base_joint_].name +
         "'; pick a link at or below '" + links_[joints_[base_joint_].child_link].name + "'");
  if (!options.tool_frame.empty()) {
    tool_link_ = find_link(options.tool_frame, "tool frame");
  } else {
    std::vector<std::string> leaves;
    for (int l = 0; l < static_cast<int>(links_.size()); ++l)
      if (children[l].empty() && is_ancestor(arm_base_link_, l)) leaves.push_back(links_[l].name);
    if (leaves.size() != 1)
      fail("no tool frame given and the links below '" + links_[arm_base_link_].name + "' end in " +
           std::to_string(leaves.size()) + " leaves (" + join(leaves) + "): name one as the tool frame");
    tool_link_ = link_index(leaves.front());
  }
  if (!is_ancestor(arm_base_link_, tool_link_))
    fail("tool frame '" + links_[tool_link_].name + "' is not below the base link '" + links_[arm_base_link_].name + "'");
  if (!options.camera_link.empty()) {
    camera_link_ = find_link(options.camera_link, "camera link");
  } else {
    // The one link with "camera" in its name, if exactly one has.
    camera_link_ = -1;
    int found = 0;
    for (int l = 0; l < static_cast<int>(links_.size()); ++l)
      if (contains_camera(links_[l].name)) {
        camera_link_ = l;
        ++found;
      }
    if (found != 1) camera_link_ = -1;
  }
}

void RobotModel::build_chain(const std::string& source) {
  const int nj = static_cast<int>(joints_.size());
  // Mimic joints: resolve to their master (in chains too), reject cycles.
  for (int j = 0; j < nj; ++j) {
    int cur = j, steps = 0;
    while (joints_[cur].mimic_joint >= 0) {
      cur = joints_[cur].mimic_joint;
      if (++steps > nj) throw Error(source + ": joint '" + joints_[j].name + "': mimic joints form a cycle");
    }
  }
  // The arm chain: every joint from the arm base to the tool; its movable
  // joints that mimic no other are the arm's degrees of freedom.
  chain_.clear();
  for (int l = tool_link_; l != arm_base_link_; l = joints_[links_[l].parent_joint].parent_link)
    chain_.push_back(links_[l].parent_joint);
  std::reverse(chain_.begin(), chain_.end());
  for (int j : chain_)
    if (joints_[j].type == JointType::Planar || joints_[j].type == JointType::Floating)
      throw Error(source + ": joint '" + joints_[j].name + "' on the arm chain is " +
                  (joints_[j].type == JointType::Planar ? "planar" : "floating") + ": only the base may be");
  arm_joints_.clear();
  arm_index_.assign(nj, -1);
  for (int j : chain_)
    if (joints_[j].movable() && joints_[j].mimic_joint < 0) {
      arm_index_[j] = static_cast<int>(arm_joints_.size());
      arm_joints_.push_back(j);
    }
}

void RobotModel::resolve_joint_values(const std::map<std::string, double>& values, const std::string& source) {
  const int nl = static_cast<int>(links_.size()), nj = static_cast<int>(joints_.size());
  // Arm joints come from q; other movable joints stay at their given value,
  // else at 0 clamped into their limits; mimic joints follow their master.
  fixed_value_.assign(nj, 0.0);
  for (int j = 0; j < nj; ++j) {
    const RobotJoint& jt = joints_[j];
    if (jt.movable() && jt.lower <= jt.upper) fixed_value_[j] = std::min(std::max(0.0, jt.lower), jt.upper);
  }
  for (const auto& [name, value] : values) {
    const int j = joint_index(name);
    if (j < 0) throw Error(source + ": joint value for '" + name + "', which is not a joint of the URDF");
    const RobotJoint& jt = joints_[j];
    if (!jt.movable()) throw Error(source + ": joint value for '" + name + "', which is fixed");
    if (!std::isfinite(value) || value < jt.lower - 1e-9 || value > jt.upper + 1e-9)
      throw Error(source + ": joint value " + std::to_string(value) + " of '" + name + "' is outside its limits [" +
                  std::to_string(jt.lower) + ", " + std::to_string(jt.upper) + "]");
    if (arm_index_[j] < 0) fixed_value_[j] = std::min(std::max(value, jt.lower), jt.upper);
  }
  driver_.assign(nj, -1);
  drive_factor_.assign(nj, 0.0);
  for (int j = 0; j < nj; ++j) {
    double factor = 1.0;
    int cur = j;
    while (joints_[cur].mimic_joint >= 0) {
      factor *= joints_[cur].mimic_multiplier;
      cur = joints_[cur].mimic_joint;
    }
    if (arm_index_[cur] >= 0 && joints_[j].movable()) {
      driver_[j] = arm_index_[cur];
      drive_factor_[j] = factor;
    }
  }
  // Mimic joints of a master no arm joint drives hold the mimicked value.
  std::function<double(int)> held = [&](int j) -> double {
    const RobotJoint& jt = joints_[j];
    return jt.mimic_joint < 0 ? fixed_value_[j] : jt.mimic_multiplier * held(jt.mimic_joint) + jt.mimic_offset;
  };
  std::vector<double> held_values(nj);
  for (int j = 0; j < nj; ++j) held_values[j] = held(j);
  for (int j = 0; j < nj; ++j)
    if (driver_[j] < 0) fixed_value_[j] = held_values[j];
  // Arm links: links below a joint some arm joint drives.
  arm_links_.clear();
  for (int l = 0; l < nl; ++l) {
    bool moved = false;
    for (int cur = l; links_[cur].parent_joint >= 0 && !moved; cur = joints_[links_[cur].parent_joint].parent_link)
      moved = driver_[links_[cur].parent_joint] >= 0;
    if (moved) arm_links_.push_back(l);
  }
}

double RobotModel::joint_travel(int k) const {
  const RobotJoint& jt = joints_[k];
  if (jt.type != JointType::Prismatic) return 0.0;
  if (driver_[k] < 0) return std::abs(fixed_value_[k]);
  const RobotJoint& master = joints_[arm_joints_[driver_[k]]];
  const double lo = master.lower, hi = master.upper;
  if (jt.mimic_joint >= 0) {
    // An affine function of the master: extreme at the ends of its range.
    Eigen::VectorXd q_lo = Eigen::VectorXd::Zero(dof()), q_hi = q_lo;
    q_lo[driver_[k]] = lo;
    q_hi[driver_[k]] = hi;
    return std::max(std::abs(joint_value(k, q_lo)), std::abs(joint_value(k, q_hi)));
  }
  return std::max(std::abs(lo), std::abs(hi));
}

void RobotModel::build_reach_tables() {
  // For a driven joint d and a link l below it, the distance from d's
  // origin (on its axis) to any point of l is at most the sum of the
  // joint-origin translations from d's child down to l, plus the travel of
  // prismatic joints on the way, plus l's ball.
  const int nl = static_cast<int>(links_.size());
  chain_reach_.assign(dof(), std::vector<double>(nl, 0.0));
  ball_weight_.assign(dof(), std::vector<double>(nl, 0.0));
  slide_weight_.assign(dof(), std::vector<double>(nl, 0.0));
  for (int l : arm_links_) {
    // Walk up from l: `lever` is the chain length from the current joint's
    // child down to l.
    double lever = 0.0;
    for (int cur = l; links_[cur].parent_joint >= 0;) {
      const int k = links_[cur].parent_joint;
      const int a = driver_[k];
      if (a >= 0) {
        const double f = std::abs(drive_factor_[k]);
        if (joints_[k].type == JointType::Prismatic) {
          slide_weight_[a][l] += f;
        } else {
          chain_reach_[a][l] += f * lever;
          ball_weight_[a][l] += f;
        }
      }
      lever += joints_[k].origin.translation().norm() + joint_travel(k);
      cur = joints_[k].parent_link;
    }
  }
}

// ---- kinematics ---------------------------------------------------------------

double RobotModel::joint_value(int joint, const Eigen::VectorXd& q) const {
  const RobotJoint& j = joints_[joint];
  if (arm_index_[joint] >= 0) return q[arm_index_[joint]];
  if (j.mimic_joint >= 0 && driver_[joint] >= 0)
    return j.mimic_multiplier * joint_value(j.mimic_joint, q) + j.mimic_offset;
  return fixed_value_[joint];
}

Pose RobotModel::joint_motion(int joint, double value) const {
  const RobotJoint& j = joints_[joint];
  Pose m = Pose::Identity();
  switch (j.type) {
    case JointType::Revolute:
    case JointType::Continuous: m.linear() = Eigen::AngleAxisd(value, j.axis).toRotationMatrix(); break;
    case JointType::Prismatic: m.translation() = value * j.axis; break;
    default: break;  // fixed; planar and floating off the base stay at identity
  }
  return m;
}

Pose RobotModel::base_motion(const Eigen::Vector3d& base) const {
  Pose planar = Pose::Identity();
  planar.translation() = Vec3(base[0], base[1], 0.0);
  planar.linear() = Eigen::AngleAxisd(base[2], Vec3::UnitZ()).toRotationMatrix();
  if (base_joint_ < 0 || joints_[base_joint_].type == JointType::Floating) return planar;
  // A planar joint moves in the plane normal to its axis: the same motion
  // in a frame whose z is the axis.
  Pose frame = Pose::Identity();
  frame.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), joints_[base_joint_].axis).toRotationMatrix();
  return frame * planar * frame.inverse();
}

void RobotModel::link_poses(const Eigen::Vector3d& base, const Eigen::VectorXd& q, std::vector<Pose>& out) const {
  if (q.size() != dof())
    throw Error("robot '" + name_ + "': configuration has " + std::to_string(q.size()) + " values, the arm has " +
                std::to_string(dof()) + " joints");
  out.resize(links_.size());
  out[root_link_] = base_joint_ >= 0 ? Pose::Identity() : base_motion(base);
  for (int j : order_) {
    const RobotJoint& jt = joints_[j];
    const Pose motion = j == base_joint_ ? base_motion(base) : joint_motion(j, joint_value(j, q));
    out[jt.child_link] = out[jt.parent_link] * jt.origin * motion;
  }
}

Pose RobotModel::arm_base_pose(const Eigen::Vector3d& base) const {
  // Walk up from the arm base link; no arm joint lies on this path.
  Pose above_base = Pose::Identity();
  int l = arm_base_link_;
  Pose p = Pose::Identity();
  while (links_[l].parent_joint >= 0) {
    const int j = links_[l].parent_joint;
    const Pose motion = j == base_joint_ ? base_motion(base) : joint_motion(j, fixed_value_[j]);
    p = joints_[j].origin * motion * p;
    l = joints_[j].parent_link;
  }
  if (base_joint_ < 0) above_base = base_motion(base);
  return above_base * p;
}

void RobotModel::compile_chain() {
  arm_steps_.clear();
  Pose fixed = Pose::Identity();  // everything since the last driven joint
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dof());
  for (int j : chain_) {
    const RobotJoint& jt = joints_[j];
    fixed = fixed * jt.origin;
    if (driver_[j] < 0) {
      fixed = fixed * joint_motion(j, fixed_value_[j]);
      continue;
    }
    ArmStep st;
    st.rot = fixed.linear();
    st.trans = fixed.translation();
    st.axis = jt.axis;
    st.rot_axis = st.rot * jt.axis;
    Eigen::Matrix3d cross;
    cross << 0, -jt.axis.z(), jt.axis.y(), jt.axis.z(), 0, -jt.axis.x(), -jt.axis.y(), jt.axis.x(), 0;
    st.rot_cross = st.rot * cross;
    st.column = driver_[j];
    st.factor = drive_factor_[j];
    st.offset = joint_value(j, zero);
    st.prismatic = jt.type == JointType::Prismatic;
    arm_steps_.push_back(st);
    fixed = Pose::Identity();
  }
  arm_tail_ = fixed;
  arm_reach_ = 0.0;
  for (int j : chain_) arm_reach_ += joints_[j].origin.translation().norm() + joint_travel(j);
}

void RobotModel::arm_fk_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Pose& tool,
                                 Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> jac) const {
  // Walk the folded steps with (R, p); each step's world axis and origin go
  // into its Jacobian column, the lever arm is taken once the tip is known.
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Vec3 p = Vec3::Zero();
  constexpr std::size_t kOnStack = 24;
  Vec3 axes_stack[kOnStack], origins_stack[kOnStack];
  std::vector<Vec3> axes_heap, origins_heap;
  Vec3* axes = axes_stack;
  Vec3* origins = origins_stack;
  if (arm_steps_.size() > kOnStack) {
    axes_heap.resize(arm_steps_.size());
    origins_heap.resize(arm_steps_.size());
    axes = axes_heap.data();
    origins = origins_heap.data();
  }
  for (std::size_t k = 0; k < arm_steps_.size(); ++k) {
    const ArmStep& st = arm_steps_[k];
    const double v = st.factor * q[st.column] + st.offset;
    p += r * st.trans;
    axes[k] = r * st.rot_axis;
    origins[k] = p;
    if (st.prismatic) {
      p += v * axes[k];
      r = r * st.rot;
    } else {
      const double s = std::sin(v), c = std::cos(v);
      const Eigen::Matrix3d m = c * st.rot + s * st.rot_cross + (1.0 - c) * st.rot_axis * st.axis.transpose();
      r = r * m;
    }
  }
  p += r * arm_tail_.translation();
  r = r * arm_tail_.linear();
  tool = Pose::Identity();
  tool.linear() = r;
  tool.translation() = p;
  if (jac.cols() == 0) return;
  jac.setZero();
  for (std::size_t k = 0; k < arm_steps_.size(); ++k) {
    const ArmStep& st = arm_steps_[k];
    if (st.prismatic) {
      jac.col(st.column).head<3>() += st.factor * axes[k];
    } else {
      jac.col(st.column).head<3>() += st.factor * axes[k].cross(p - origins[k]);
      jac.col(st.column).tail<3>() += st.factor * axes[k];
    }
  }
}

Pose RobotModel::arm_fk(const Eigen::VectorXd& q) const {
  if (q.size() != dof())
    throw Error("robot '" + name_ + "': configuration has " + std::to_string(q.size()) + " values, the arm has " +
                std::to_string(dof()) + " joints");
  Pose t;
  Eigen::Matrix<double, 6, Eigen::Dynamic> none(6, 0);
  arm_fk_jacobian(q, t, none);
  return t;
}

Pose RobotModel::tool_pose(const Eigen::Vector3d& base, const Eigen::VectorXd& q) const {
  return arm_base_pose(base) * arm_fk(q);
}

Eigen::Matrix<double, 6, Eigen::Dynamic> RobotModel::arm_jacobian(const Eigen::VectorXd& q) const {
  if (q.size() != dof())
    throw Error("robot '" + name_ + "': configuration has " + std::to_string(q.size()) + " values, the arm has " +
                std::to_string(dof()) + " joints");
  Pose t;
  Eigen::Matrix<double, 6, Eigen::Dynamic> jac(6, dof());
  arm_fk_jacobian(q, t, jac);
  return jac;
}

double RobotModel::displacement_bound(int link, const Eigen::VectorXd& dq, double extra_radius) const {
  if (link < 0 || link >= static_cast<int>(links_.size()))
    throw Error("robot '" + name_ + "': displacement_bound: no link " + std::to_string(link));
  if (dq.size() != dof())
    throw Error("robot '" + name_ + "': displacement_bound: dq has " + std::to_string(dq.size()) +
                " values, the arm has " + std::to_string(dof()) + " joints");
  const double ball = links_[link].radius + extra_radius;
  double bound = 0.0;
  for (int a = 0; a < dof(); ++a)
    bound += std::abs(dq[a]) * (chain_reach_[a][link] + ball_weight_[a][link] * ball + slide_weight_[a][link]);
  return bound;
}

}  // namespace objsearch::robot
