// The robot model: the default robot's structure, forward kinematics against
// poses composed by hand from the URDF's numbers, the Jacobian against
// finite differences, IK round trips, the displacement bound against
// sampled motions, special URDFs (planar base, prismatic, mimic, meshes) and
// the errors.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <set>

#include "objsearch/error.hpp"
#include "objsearch/geometry/collision.hpp"
#include "objsearch/robot/inverse_kinematics.hpp"
#include "objsearch/robot/robot_model.hpp"

using namespace objsearch;
using namespace objsearch::robot;
using geometry::Pose;
using geometry::Vec3;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

Eigen::VectorXd vec(std::initializer_list<double> v) {
  Eigen::VectorXd out(static_cast<int>(v.size()));
  int i = 0;
  for (double x : v) out[i++] = x;
  return out;
}

Pose pose_from(const Eigen::Matrix<double, 3, 4>& m) {
  Pose p = Pose::Identity();
  p.linear() = m.leftCols<3>();
  p.translation() = m.col(3);
  return p;
}

void check_pose(const Pose& actual, const Pose& expected, double tol = 1e-6) {
  INFO("actual\n" << actual.matrix() << "\nexpected\n" << expected.matrix());
  CHECK((actual.matrix() - expected.matrix()).cwiseAbs().maxCoeff() < tol);
}

Eigen::VectorXd random_q(const RobotModel& r, std::mt19937_64& rng) {
  Eigen::VectorXd q(r.dof());
  for (int i = 0; i < r.dof(); ++i) q[i] = std::uniform_real_distribution<double>(r.lower()[i], r.upper()[i])(rng);
  return q;
}

/// Points of a link's geometry in its frame (the tessellation's vertices, on
/// the true surfaces).
std::vector<Vec3> link_points(const RobotLink& link) {
  std::vector<Vec3> pts;
  for (size_t i = 0; i < link.shapes.size(); ++i)
    for (const Vec3& v : link.shapes[i].triangles().vertices) pts.push_back(link.shape_poses[i] * v);
  return pts;
}

/// Largest path length of any sampled point of any arm link over the
/// linear motion q -> q + dq, minus the bound: must be <= 0. `extra` puts
/// a point that far from the link frame origin (a carried object).
double worst_bound_excess(const RobotModel& r, const Eigen::VectorXd& q, const Eigen::VectorXd& dq, double extra) {
  const int steps = 200;
  const Vec3 base(0.3, -0.2, 0.7);
  double worst = -1e9;
  std::vector<Pose> prev, cur;
  r.link_poses(base, q, prev);
  std::vector<std::vector<Vec3>> points(r.links().size());
  for (int l : r.arm_links()) {
    points[l] = link_points(r.links()[l]);
    if (extra > 0) {
      points[l].push_back(Vec3(extra, 0, 0));
      points[l].push_back(Vec3(0, -extra, 0));
      points[l].push_back(Vec3(0, 0, extra));
    }
  }
  std::vector<std::vector<double>> travelled(r.links().size());
  for (int l : r.arm_links()) travelled[l].assign(points[l].size(), 0.0);
  for (int s = 1; s <= steps; ++s) {
    r.link_poses(base, q + dq * (double(s) / steps), cur);
    for (int l : r.arm_links())
      for (size_t i = 0; i < points[l].size(); ++i)
        travelled[l][i] += (cur[l] * points[l][i] - prev[l] * points[l][i]).norm();
    prev.swap(cur);
  }
  for (int l : r.arm_links()) {
    const double bound = r.displacement_bound(l, dq, extra);
    for (double t : travelled[l]) worst = std::max(worst, t - bound);
  }
  return worst;
}

std::string temp_file(const std::string& name, const std::string& text) {
  const std::string path = std::string("/tmp/objsearch_test_robot_") + name;
  std::ofstream(path) << text;
  return path;
}

// A planar base, a prismatic lift, a revolute arm joint and a mimic finger.
const char* kPlanarPrismatic = R"(<?xml version="1.0"?>
<robot name="lift_bot">
  <link name="world"/>
  <joint name="base_planar" type="planar">
    <parent link="world"/><child link="base"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
  </joint>
  <link name="base"><collision><geometry><box size="0.4 0.4 0.2"/></geometry></collision></link>
  <joint name="lift" type="prismatic">
    <parent link="base"/><child link="carriage"/>
    <origin xyz="0.1 0 0.2"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.5" effort="10" velocity="0.2"/>
  </joint>
  <link name="carriage"><collision><origin xyz="0 0 0.05"/><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="swing" type="revolute">
    <parent link="carriage"/><child link="arm"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" effort="10" velocity="1"/>
  </joint>
  <link name="arm"><collision><origin xyz="0.2 0 0" rpy="0 1.5707963267948966 0"/><geometry><cylinder radius="0.03" length="0.4"/></geometry></collision></link>
  <joint name="finger_a" type="revolute">
    <parent link="arm"/><child link="finger_a_link"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="finger_a_link"><collision><origin xyz="0.05 0 0"/><geometry><box size="0.1 0.01 0.01"/></geometry></collision></link>
  <joint name="finger_b" type="revolute">
    <parent link="arm"/><child link="finger_b_link"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
    <mimic joint="swing" multiplier="-2" offset="0.1"/>
  </joint>
  <link name="finger_b_link"><collision><origin xyz="0.05 0 0"/><geometry><box size="0.1 0.01 0.01"/></geometry></collision></link>
  <joint name="tip_joint" type="fixed">
    <parent link="finger_a_link"/><child link="tip"/><origin xyz="0.1 0 0"/>
  </joint>
  <link name="tip"/>
</robot>)";

}  // namespace

TEST_CASE("the default robot has the documented structure", "[robot]") {
  const RobotModel r = RobotModel::default_robot();
  CHECK(r.name() == "objsearch_mm");
  // The chain from the floor: the torso lift, then the 6R arm.
  REQUIRE(r.dof() == 7);
  CHECK(r.arm_joint_names() == std::vector<std::string>{"torso_lift_joint", "shoulder_pan_joint",
                                                        "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                                                        "wrist_2_joint", "wrist_3_joint"});
  CHECK_FALSE(r.has_base_joint());
  CHECK(r.links()[r.root_link()].name == "base_footprint");
  CHECK(r.links()[r.arm_base_link()].name == "base_footprint");
  CHECK(r.links()[r.tool_link()].name == "tool");
  REQUIRE(r.camera_link() >= 0);
  CHECK(r.links()[r.camera_link()].name == "head_camera");
  REQUIRE(r.head_pan_joint() >= 0);
  REQUIRE(r.head_tilt_joint() >= 0);
  REQUIRE(r.torso_joint() >= 0);
  CHECK(r.joints()[r.head_pan_joint()].name == "head_pan_joint");
  CHECK(r.joints()[r.head_tilt_joint()].name == "head_tilt_joint");
  CHECK(r.joints()[r.torso_joint()].name == "torso_lift_joint");
  CHECK(r.lower()[0] == 0.0);
  CHECK(r.upper()[0] == Approx(0.85));
  CHECK(r.lower()[1] == Approx(-170 * kDeg).epsilon(1e-6));
  CHECK(r.upper()[3] == Approx(170 * kDeg).epsilon(1e-6));
  CHECK(r.velocity_limits()[0] == Approx(0.15));
  CHECK(r.velocity_limits()[1] == 2.0);
  CHECK(r.velocity_limits()[6] == 3.0);
  // Rest: torso up, the arm tucked; the head held 20 deg down.
  CHECK(r.rest()[0] == Approx(0.85));
  CHECK(r.rest()[2] == Approx(-95 * kDeg));
  CHECK(r.joint_value_at(r.head_tilt_joint(), r.rest()) == Approx(20 * kDeg));
  // The arm links: everything the torso lift carries (the head too).
  std::set<std::string> arm;
  for (int l : r.arm_links()) arm.insert(r.links()[l].name);
  CHECK(arm == std::set<std::string>{"torso_link", "head_pan_link", "head_tilt_link", "head_camera",
                                     "arm_base_link", "shoulder_link", "upper_arm_link", "forearm_link",
                                     "wrist_1_link", "wrist_2_link", "wrist_3_link", "tool"});
  // The base cylinder: radius 0.25 m, 2 cm above the floor, 0.22 m tall.
  const RobotLink& base = r.links()[r.link_index("base_link")];
  REQUIRE(base.shapes.size() == 1);
  CHECK(base.shapes[0].kind == geometry::Shape::Kind::Cylinder);
  CHECK(base.shapes[0].radius == 0.25);
  // Ball about the frame: the farthest rim point at z = 0.22.
  CHECK(base.radius == Approx(std::hypot(0.25, 0.22)));
  // The gripper: two fingers open 0.18 m, and the robot knows it.
  const RobotLink& hand = r.links()[r.link_index("wrist_3_link")];
  REQUIRE(hand.shapes.size() == 4);
  CHECK(hand.shape_poses[2].translation().y() - 0.5 * hand.shapes[2].size.y() == Approx(0.09));
  CHECK(hand.shape_poses[3].translation().y() + 0.5 * hand.shapes[3].size.y() == Approx(-0.09));
  CHECK(r.gripper_opening() == Approx(0.18));
  // The arm alone: the same six joints from the pedestal.
  const RobotModel arm6 = RobotModel::default_arm();
  REQUIRE(arm6.dof() == 6);
  CHECK(arm6.links()[arm6.arm_base_link()].name == "arm_base_link");
  CHECK(arm6.arm_joint_names().front() == "shoulder_pan_joint");
}

TEST_CASE("default robot forward kinematics matches poses composed by hand", "[robot]") {
  const RobotModel r = RobotModel::default_arm();
  // Chain (URDF): pan T(0,0,.25)Rz, lift T(0,.14,0)Ry, elbow T(.40,-.14,0)Ry,
  // wrist_1 T(.48,0,0)Ry, wrist_2 T(.07,0,0)Rz, wrist_3 T(.05,0,0)Rx,
  // tool T(.08,0,0)Ry(pi/2). Ry(pi/2) = [0 0 1; 0 1 0; -1 0 0].
  Eigen::Matrix<double, 3, 4> m;
  // q = 0: stretched along x (0.40 + 0.48 + 0.07 + 0.05 + 0.08); the
  // lateral offsets cancel.
  m << 0, 0, 1, 1.08,  //
      0, 1, 0, 0,      //
      -1, 0, 0, 0.25;
  check_pose(r.arm_fk(vec({0, 0, 0, 0, 0, 0})), pose_from(m));
  // Pan 90 deg: everything turned onto +y; R = Rz(90) Ry(90).
  m << 0, -1, 0, 0,  //
      0, 0, 1, 1.08,  //
      -1, 0, 0, 0.25;
  check_pose(r.arm_fk(vec({kPi / 2, 0, 0, 0, 0, 0})), pose_from(m));
  // Lift 90 (upper arm down to z = 0.25 - 0.40), elbow -90 (forearm back to
  // +x): tool at x = 0.48 + 0.07 + 0.05 + 0.08.
  m << 0, 0, 1, 0.68,  //
      0, 1, 0, 0,      //
      -1, 0, 0, -0.15;
  check_pose(r.arm_fk(vec({0, kPi / 2, -kPi / 2, 0, 0, 0})), pose_from(m));
  // Wrist_2 90: the hand turns to +y from wrist_2 at x = 0.40 + 0.48 +
  // 0.07; wrist_3 90 rolls it: R = Rz(90) Rx(90) Ry(90).
  m << -1, 0, 0, 0.95,  //
      0, 0, 1, 0.13,    //
      0, 1, 0, 0.25;
  check_pose(r.arm_fk(vec({0, 0, 0, 0, kPi / 2, kPi / 2})), pose_from(m));

  // The whole robot in the world with the base at (1, 2, 90 deg) and the
  // torso at 0.3: the pedestal is at (0.05, 0, 0.22 + 0.3) in the base
  // frame, so 0.05 along world +y; the tool at arm q = 0 is 0.05 + 1.08 out
  // along world +y and 0.52 + 0.25 up.
  const RobotModel full = RobotModel::default_robot();
  const Eigen::Vector3d base(1.0, 2.0, kPi / 2);
  const Eigen::VectorXd q = vec({0.3, 0, 0, 0, 0, 0, 0});
  std::vector<Pose> poses;
  full.link_poses(base, q, poses);
  m << 0, -1, 0, 1,  //
      1, 0, 0, 2.05,  //
      0, 0, 1, 0.52;
  check_pose(poses[full.link_index("arm_base_link")], pose_from(m));
  m << 0, -1, 0, 1,  //
      0, 0, 1, 3.13,  //
      -1, 0, 0, 0.77;
  check_pose(full.tool_pose(base, q), pose_from(m));
  check_pose(poses[full.tool_link()], pose_from(m));
  // The camera: the head at (-0.10, -0.12, 0.52 + 0.07) in the base frame,
  // tilted down by its held 20 deg (Ry(20)), the lens 0.05 along the
  // tilted x; in the world base x is +y and base y is -x.
  const double c = std::cos(20 * kDeg), s = std::sin(20 * kDeg);
  m << 0, -1, 0, 1 + 0.12,            //
      c, 0, s, 2 - 0.10 + 0.05 * c,   //
      -s, 0, c, 0.59 - 0.05 * s;
  check_pose(poses[full.camera_link()], pose_from(m));
}

TEST_CASE("the Jacobian matches finite differences of forward kinematics", "[robot]") {
  const RobotModel r = RobotModel::default_robot();
  std::mt19937_64 rng(7);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_q(r, rng);
    const auto jac = r.arm_jacobian(q);
    const Pose p0 = r.arm_fk(q);
    for (int i = 0; i < r.dof(); ++i) {
      Eigen::VectorXd qh = q;
      qh[i] += h;
      const Pose p1 = r.arm_fk(qh);
      const Vec3 v = (p1.translation() - p0.translation()) / h;
      const Eigen::AngleAxisd aa(p1.linear() * p0.linear().transpose());
      const Vec3 w = aa.angle() * aa.axis() / h;
      CHECK((jac.col(i).head<3>() - v).norm() < 1e-5);
      CHECK((jac.col(i).tail<3>() - w).norm() < 1e-5);
    }
  }
}

TEST_CASE("IK recovers random reachable poses within the limits", "[robot]") {
  const RobotModel r = RobotModel::default_robot();
  std::mt19937_64 rng(11);
  int solved = 0;
  const int trials = 200;
  const IkOptions options;
  for (int t = 0; t < trials; ++t) {
    const Eigen::VectorXd q = random_q(r, rng);
    const Pose target = r.arm_fk(q);
    const auto sol = solve_ik(r, target, r.rest(), options);
    if (!sol) continue;
    ++solved;
    REQUIRE(sol->size() == r.dof());
    CHECK(((sol->array() >= r.lower().array()) && (sol->array() <= r.upper().array())).all());
    const Pose got = r.arm_fk(*sol);
    CHECK((got.translation() - target.translation()).norm() <= options.position_tolerance * 1.0001);
    CHECK(Eigen::AngleAxisd(got.linear() * target.linear().transpose()).angle() <= options.orientation_tolerance * 1.0001);
  }
  INFO("solved " << solved << " of " << trials);
  CHECK(solved >= trials - 2);
}

TEST_CASE("IK finds nothing for a pose out of reach and is deterministic", "[robot]") {
  const RobotModel r = RobotModel::default_robot();
  Pose far = r.arm_fk(r.rest());
  far.translation() += Vec3(2.0, 0, 0);
  CHECK_FALSE(solve_ik(r, far, r.rest()).has_value());
  // The same seed gives the same answer.
  const Pose target = r.arm_fk(vec({0.4, 0.3, -0.5, 1.0, 0.2, -0.7, 0.4}));
  const auto a = solve_ik(r, target, vec({0.0, 2.5, 2.0, -2.0, 0, 0, 0}), {}, 5);
  const auto b = solve_ik(r, target, vec({0.0, 2.5, 2.0, -2.0, 0, 0, 0}), {}, 5);
  REQUIRE(a.has_value());
  REQUIRE(b.has_value());
  CHECK(*a == *b);
}

TEST_CASE("the displacement bound holds along sampled motions", "[robot]") {
  const RobotModel r = RobotModel::default_robot();
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 30; ++trial) {
    const Eigen::VectorXd q = random_q(r, rng);
    Eigen::VectorXd dq = random_q(r, rng) - q;
    dq *= std::uniform_real_distribution<double>(0.01, 1.0)(rng);  // short and long motions
    const double extra = trial % 3 == 0 ? 0.15 : 0.0;
    CHECK(worst_bound_excess(r, q, dq, extra) <= 1e-9);
  }
  // One joint alone: the bound is the lever arm times the angle and not
  // much more (the test must be able to fail: shrink it and it does).
  const int tool = r.tool_link();
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(r.dof());
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(r.dof());
  dq[1] = 0.1;  // shoulder pan
  // Stretched out, the tool point is 1.08 m from the pan axis.
  CHECK(r.displacement_bound(tool, dq) >= 0.1 * 1.08);
  CHECK(r.displacement_bound(tool, dq) <= 0.1 * 1.6);
  CHECK(r.displacement_bound(r.link_index("base_link"), dq) == 0.0);
  CHECK(r.displacement_bound(tool, dq, 0.2) == Approx(r.displacement_bound(tool, dq) + 0.1 * 0.2));
}

TEST_CASE("the rest pose is clear of the robot itself and inside the footprint", "[robot]") {
  const RobotModel r = RobotModel::default_robot();
  std::vector<Pose> poses;
  r.link_poses(Eigen::Vector3d::Zero(), r.rest(), poses);
  const auto& links = r.links();
  std::vector<std::vector<geometry::CollisionShape>> shapes(links.size());
  for (size_t l = 0; l < links.size(); ++l)
    for (const auto& s : links[l].shapes) shapes[l].emplace_back(s);
  auto adjacent = [&](int a, int b) {
    auto parent = [&](int l) { return links[l].parent_joint < 0 ? -1 : r.joints()[links[l].parent_joint].parent_link; };
    return parent(a) == b || parent(b) == a;
  };
  const std::vector<int>& arm = r.arm_links();
  for (int a : arm)
    for (size_t b = 0; b < links.size(); ++b) {
      if (int(b) == a || adjacent(a, int(b))) continue;
      for (size_t i = 0; i < shapes[a].size(); ++i)
        for (size_t j = 0; j < shapes[b].size(); ++j) {
          INFO(links[a].name << " shape " << i << " vs " << links[b].name << " shape " << j);
          // Clear by a margin, not merely apart: the arm planner skips
          // self pairs that touch at rest.
          CHECK(geometry::shapes_distance(shapes[a][i], poses[a] * links[a].shape_poses[i], shapes[b][j],
                                          poses[b] * links[b].shape_poses[j]) > 0.005);
        }
    }
  double widest = 0.0, lowest = 1e9;
  for (int a : arm)
    for (const Vec3& p : link_points(links[a])) {
      const Vec3 w = poses[a] * p;
      widest = std::max(widest, std::hypot(w.x(), w.y()));
      lowest = std::min(lowest, w.z());
    }
  CHECK(widest <= 0.25);
  CHECK(lowest > 0.22);  // above the base top
  // The check can fail: with the arm straight down the forearm goes into
  // the base.
  const int forearm = r.link_index("forearm_link"), base_link = r.link_index("base_link");
  r.link_poses(Eigen::Vector3d::Zero(), vec({0, 0, kPi / 2, 0, 0, 0, 0}), poses);
  bool hit = false;
  for (size_t i = 0; i < shapes[forearm].size(); ++i)
    hit = hit || geometry::shapes_meet(shapes[forearm][i], poses[forearm] * links[forearm].shape_poses[i],
                                       shapes[base_link][0], poses[base_link] * links[base_link].shape_poses[0]);
  CHECK(hit);
}

namespace {

/// A side grasp of an object centred `d` m from the base centre at bearing
/// `bearing` and height z, in the base frame: tool z horizontal along the
/// bearing turned by `yaw`, tool y horizontal (flipped: the other way), so
/// tool x is vertical.
Pose side_grasp(double d, double bearing, double z, double yaw = 0.0, bool flipped = false) {
  const double a = bearing + yaw;
  const Vec3 approach(std::cos(a), std::sin(a), 0), across = (flipped ? -1.0 : 1.0) * Vec3(-std::sin(a), std::cos(a), 0);
  Pose t = Pose::Identity();
  t.linear().col(0) = across.cross(approach);
  t.linear().col(1) = across;
  t.linear().col(2) = approach;
  t.translation() = Vec3(d * std::cos(bearing), d * std::sin(bearing), z);
  return t;
}

/// The robot's links' collision shapes, prepared once.
struct RobotShapes {
  const RobotModel& robot;
  std::vector<std::vector<geometry::CollisionShape>> shapes;
  explicit RobotShapes(const RobotModel& r) : robot(r), shapes(r.links().size()) {
    for (size_t l = 0; l < r.links().size(); ++l)
      for (const auto& s : r.links()[l].shapes) shapes[l].emplace_back(s);
  }
  bool joined(int a, int b) const {
    auto parent = [&](int l) { return robot.links()[l].parent_joint < 0 ? -1 : robot.joints()[robot.links()[l].parent_joint].parent_link; };
    return parent(a) == b || parent(b) == a;
  }
  /// Does an arm link meet another link not joined to it (base on the floor)?
  bool self_collides(const Eigen::VectorXd& q) const {
    std::vector<Pose> p;
    robot.link_poses(Eigen::Vector3d::Zero(), q, p);
    for (int a : robot.arm_links())
      for (size_t b = 0; b < shapes.size(); ++b) {
        if (int(b) == a || joined(a, int(b))) continue;
        for (size_t i = 0; i < shapes[a].size(); ++i)
          for (size_t j = 0; j < shapes[b].size(); ++j)
            if (geometry::shapes_meet(shapes[a][i], p[a] * robot.links()[a].shape_poses[i], shapes[b][j],
                                      p[b] * robot.links()[b].shape_poses[j]))
              return true;
      }
    return false;
  }
  /// Does an arm link meet one of these boxes (base-frame poses)?
  bool hits(const Eigen::VectorXd& q, const std::vector<geometry::CollisionShape>& boxes, const std::vector<Pose>& at) const {
    std::vector<Pose> p;
    robot.link_poses(Eigen::Vector3d::Zero(), q, p);
    for (int a : robot.arm_links())
      for (size_t i = 0; i < shapes[a].size(); ++i)
        for (size_t k = 0; k < boxes.size(); ++k)
          if (geometry::shapes_meet(shapes[a][i], p[a] * robot.links()[a].shape_poses[i], boxes[k], at[k])) return true;
    return false;
  }
};

/// The bottom of a cabinet (data/scenes/cabinet.yaml's layout) whose front
/// is `front` m ahead of the base centre: the base board (top z = 0.08), the
/// front rail under the first board (z 0.34 .. 0.38), the board (z 0.38 ..
/// 0.40) and the top (z 0.70 .. 0.72); 0.8 m wide, 0.4 m deep. The opening
/// the hand goes through is z 0.08 .. 0.34.
struct CabinetBottom {
  std::vector<geometry::CollisionShape> boxes;
  std::vector<Pose> poses;
  explicit CabinetBottom(double front) {
    auto add = [&](double x0, double x1, double z0, double z1) {
      boxes.emplace_back(geometry::Shape::box(Vec3(x1 - x0, 0.8, z1 - z0)));
      Pose p = Pose::Identity();
      p.translation() = Vec3(0.5 * (x0 + x1), 0, 0.5 * (z0 + z1));
      poses.push_back(p);
    };
    add(front, front + 0.4, 0.0, 0.08);
    add(front, front + 0.02, 0.34, 0.38);
    add(front, front + 0.4, 0.38, 0.40);
    add(front, front + 0.4, 0.70, 0.72);
  }
};

/// Collision-free side grasps of an object at (d, 0, z) in the cabinet
/// bottom: IK from rest over grasp yaws -30..30 deg, both finger sides and
/// several IK seeds. Returns how many of the tries found one.
int free_low_shelf_grasps(const RobotModel& r, const RobotShapes& shapes, const CabinetBottom& cabinet, double d,
                          double z, int seeds) {
  const Pose to_arm = r.arm_base_pose(Eigen::Vector3d::Zero()).inverse();
  int found = 0;
  for (int yaw = -30; yaw <= 30; yaw += 10)
    for (int flipped = 0; flipped < 2; ++flipped)
      for (int seed = 1; seed <= seeds; ++seed) {
        const auto q = solve_ik(r, to_arm * side_grasp(d, 0.0, z, yaw * kDeg, flipped != 0), r.rest(), {},
                                static_cast<std::uint64_t>(seed),
                                [&](const Eigen::VectorXd& c) { return !shapes.self_collides(c); });
        if (q && !shapes.self_collides(*q) && !shapes.hits(*q, cabinet.boxes, cabinet.poses)) ++found;
      }
  return found;
}

}  // namespace

TEST_CASE("the default robot reaches side grasps from the bottom shelf to the top shelves", "[robot]") {
  const RobotModel r = RobotModel::default_robot();
  const RobotShapes shapes(r);
  const Pose to_arm = r.arm_base_pose(Eigen::Vector3d::Zero()).inverse();
  // A few points of the design range (z 0.08 .. 1.15, 0.45 .. 0.85 m out,
  // +-45 deg): IK from rest that refuses self-collisions (as the pick
  // planner's does) finds a side grasp, and it is clear of the robot itself.
  const auto clear = [&](const Eigen::VectorXd& q) { return !shapes.self_collides(q); };
  for (const Eigen::Vector3d& c : {Eigen::Vector3d(0.6, 0.0, 0.15), Eigen::Vector3d(0.85, 45.0, 0.3),
                                   Eigen::Vector3d(0.7, -30.0, 0.75), Eigen::Vector3d(0.8, 20.0, 1.15),
                                   Eigen::Vector3d(0.55, 0.0, 1.15)}) {
    INFO("object " << c.x() << " m out at " << c.y() << " deg, z " << c.z());
    const auto q = solve_ik(r, to_arm * side_grasp(c.x(), c.y() * kDeg, c.z()), r.rest(), {}, 1, clear);
    REQUIRE(q.has_value());
    const Pose tool = r.tool_pose(Eigen::Vector3d::Zero(), *q);
    CHECK(std::abs(tool.linear().col(2).z()) < 1e-3);  // horizontal approach
    CHECK(tool.translation().z() == Approx(c.z()).margin(1e-4));
    CHECK_FALSE(shapes.self_collides(*q));
  }
  // The bottom shelf of a cabinet 0.5 m ahead, an object 0.1 m in at
  // z = 0.15: some grasp passes under the board (forearm hanging in front
  // of the rail). It can fail: with the front at 0.3 m the forearm cannot
  // hang in front of the rail.
  CHECK(free_low_shelf_grasps(r, shapes, CabinetBottom(0.5), 0.6, 0.15, 2) > 0);
  CHECK(free_low_shelf_grasps(r, shapes, CabinetBottom(0.3), 0.4, 0.15, 2) == 0);
}

TEST_CASE("side-grasp reachability of the default robot over the design grid", "[.robot_reach]") {
  const RobotModel r = RobotModel::default_robot();
  const RobotShapes shapes(r);
  const Pose to_arm = r.arm_base_pose(Eigen::Vector3d::Zero()).inverse();
  int points = 0, reached = 0, reached_one_side = 0, clear = 0;
  for (int iz = 0; iz <= 20; ++iz)
    for (int id = 0; id <= 8; ++id)
      for (int ia = 0; ia <= 6; ++ia) {
        const double z = 0.08 + (1.15 - 0.08) * iz / 20, d = 0.45 + 0.40 * id / 8, bearing = (-45.0 + 15.0 * ia) * kDeg;
        ++points;
        bool any = false, self_clear = false;
        for (int flipped = 0; flipped < 2; ++flipped) {
          const auto q = solve_ik(r, to_arm * side_grasp(d, bearing, z, 0.0, flipped != 0), r.rest());
          if (!q) continue;
          if (flipped == 0) ++reached_one_side;
          any = true;
          self_clear = self_clear || !shapes.self_collides(*q);
        }
        reached += any;
        clear += self_clear;
      }
  const double fraction = double(reached) / points;
  WARN("side grasps over z 0.08..1.15 x 0.45..0.85 m x -45..45 deg (" << points << " points): IK "
       << 100.0 * fraction << "% (one finger side only: " << 100.0 * reached_one_side / points
       << "%), clear of the robot itself: " << 100.0 * clear / points << "%");
  CHECK(fraction > 0.95);
  // The low shelf (front 0.5 m, board at 0.39 m, object 0.6 m out at z = 0.15)
  // and deeper objects.
  for (const double d : {0.6, 0.65, 0.7}) {
    const int found = free_low_shelf_grasps(r, shapes, CabinetBottom(0.5), d, 0.15, 8);
    WARN("low shelf, front 0.5 m, object " << d << " m out at z 0.15: " << found << " of 112 IK tries collision-free");
  }
}

TEST_CASE("a planar base joint, a prismatic joint and a mimic joint", "[robot]") {
  RobotOptions o;
  o.tool_frame = "tip";
  const RobotModel r = RobotModel::from_string(kPlanarPrismatic, "", o, "lift_bot");
  CHECK(r.has_base_joint());
  CHECK(r.links()[r.arm_base_link()].name == "base");  // the planar joint's child
  CHECK(r.arm_joint_names() == std::vector<std::string>{"lift", "swing", "finger_a"});
  CHECK(r.camera_link() == -1);
  // World pose of the base: the planar joint at (x, y, yaw) above its origin.
  const Eigen::Vector3d base(1.0, -1.0, kPi / 2);
  Eigen::Matrix<double, 3, 4> m;
  m << 0, -1, 0, 1,  //
      1, 0, 0, -1,   //
      0, 0, 1, 0.1;
  check_pose(r.arm_base_pose(base), pose_from(m));
  std::vector<Pose> poses;
  // lift 0.3, swing 90 deg (x -> -z), finger_a 0.
  const Eigen::VectorXd q = vec({0.3, kPi / 2, 0.0});
  r.link_poses(base, q, poses);
  check_pose(poses[r.link_index("base")], pose_from(m));
  // Tip in the base frame: (0.1, 0, 0.2 + 0.3 + 0.1) then 0.5 down along -z.
  m << 0, 0, 1, 0.1,  //
      0, 1, 0, 0,     //
      -1, 0, 0, 0.1;
  check_pose(r.arm_fk(q), pose_from(m));
  // finger_b mimics swing: -2 * (pi/2) + 0.1 about the arm's z.
  const Pose fb = poses[r.link_index("arm")].inverse() * poses[r.link_index("finger_b_link")];
  CHECK(Eigen::AngleAxisd(fb.linear()).angle() == Approx(kPi - 0.1));
  // Prismatic column of the Jacobian: the lift axis, no rotation.
  const auto jac = r.arm_jacobian(q);
  CHECK((jac.col(0) - (Eigen::Matrix<double, 6, 1>() << 0, 0, 1, 0, 0, 0).finished()).norm() < 1e-12);
  // The bound holds with the prismatic lift and the mimic finger.
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q0 = random_q(r, rng);
    const Eigen::VectorXd dq = random_q(r, rng) - q0;
    CHECK(worst_bound_excess(r, q0, dq, 0.05) <= 1e-9);
  }
  // Pure lift moves everything by exactly |dq|: the bound is tight there.
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(3);
  dq[0] = 0.2;
  CHECK(r.displacement_bound(r.link_index("finger_b_link"), dq) == Approx(0.2));
  // IK on a 3-dof arm: a pose it reached.
  const Pose target = r.arm_fk(vec({0.2, 0.4, -0.3}));
  const auto sol = solve_ik(r, target, r.rest());
  REQUIRE(sol.has_value());
  CHECK((r.arm_fk(*sol).translation() - target.translation()).norm() < 1e-4);
}

TEST_CASE("package:// meshes resolve through search_paths and can be skipped", "[robot]") {
  const std::string urdf = R"(<?xml version="1.0"?>
<robot name="meshy">
  <link name="root"/>
  <joint name="j" type="continuous">
    <parent link="root"/><child link="body"/><axis xyz="0 0 1"/>
  </joint>
  <link name="body"><collision><origin xyz="1 0 0"/>
    <geometry><mesh filename="package://objsearch_data/meshes/cube.stl" scale="0.2 0.2 0.2"/></geometry>
  </collision></link>
</robot>)";
  RobotOptions o;
  o.search_paths = {OBJSEARCH_DATA_DIR};
  const RobotModel r = RobotModel::from_string(urdf, "/nonexistent", o);
  const RobotLink& body = r.links()[r.link_index("body")];
  REQUIRE(body.shapes.size() == 1);
  CHECK(body.shapes[0].kind == geometry::Shape::Kind::Mesh);
  CHECK(body.shapes[0].mesh.triangles.size() == 12);
  // A 0.2 m cube centred 1 m out: the farthest corner.
  CHECK(body.radius == Approx(std::sqrt(1.1 * 1.1 + 0.1 * 0.1 + 0.1 * 0.1)));
  CHECK(r.tool_link() == r.link_index("body"));  // the one leaf
  CHECK(r.lower()[0] == Approx(-kPi));
  CHECK(r.clamp(vec({4.0}))[0] == Approx(4.0 - 2 * kPi));
  o.load_meshes = false;
  o.search_paths.clear();
  const RobotModel bare = RobotModel::from_string(urdf, "/nonexistent", o);
  CHECK(bare.links()[bare.link_index("body")].shapes.empty());
}

TEST_CASE("robot errors name the file and what is wrong", "[robot]") {
  const std::string mesh_urdf = R"(<?xml version="1.0"?>
<robot name="m"><link name="a"><collision><geometry><mesh filename="package://nowhere/meshes/x.stl"/></geometry></collision></link></robot>)";
  RobotOptions o;
  o.search_paths = {"/tmp/search_here"};
  try {
    RobotModel::from_string(mesh_urdf, "/tmp/robot_dir", o, "m.urdf");
    FAIL("no error");
  } catch (const Error& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Catch::Contains("m.urdf") && Catch::Contains("link 'a'") &&
                        Catch::Contains("/tmp/robot_dir/nowhere/meshes/x.stl") &&
                        Catch::Contains("/tmp/search_here/nowhere/meshes/x.stl"));
  }
  // Unknown tool frame: the message lists the links.
  RobotOptions bad_tool;
  bad_tool.tool_frame = "gripper";
  try {
    RobotModel::from_string(kPlanarPrismatic, "", bad_tool, "lift_bot.urdf");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("lift_bot.urdf") && Catch::Contains("'gripper'") &&
                                          Catch::Contains("carriage") && Catch::Contains("finger_b_link"));
  }
  // No tool frame with several leaves: the leaves are listed.
  try {
    RobotModel::from_string(kPlanarPrismatic, "", RobotOptions{}, "lift_bot.urdf");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK_THAT(std::string(e.what()), Catch::Contains("tip") && Catch::Contains("finger_b_link"));
  }
  // A file urdfdom cannot parse, and one that is not there.
  const std::string bad = temp_file("bad.urdf", "<robot name='x'><link name='a'/><joint name='j' type='revolute'></robot>");
  CHECK_THROWS_WITH(RobotModel::load(bad), Catch::Contains(bad));
  CHECK_THROWS_WITH(RobotModel::load("/tmp/no_such_robot.urdf"), Catch::Contains("/tmp/no_such_robot.urdf"));
  std::remove(bad.c_str());
  // Nested past 256 elements: refused before urdfdom's parser recurses (100,000 overflowed its stack).
  std::string deep = "<robot name='x'><link name='a'/>";
  for (int i = 0; i < 100000; ++i) deep += "<x>";
  for (int i = 0; i < 100000; ++i) deep += "</x>";
  CHECK_THROWS_WITH(RobotModel::from_string(deep + "</robot>", "", RobotOptions{}, "deep.urdf"),
                    Catch::StartsWith("deep.urdf: line 1: nested deeper than 256 XML elements"));
  // A rest outside the limits.
  RobotModel r = RobotModel::default_robot();
  CHECK_THROWS_WITH(r.set_rest(vec({0.5, 0, 0, 3.0, 0, 0, 0})), Catch::Contains("elbow_joint"));
  CHECK_THROWS_WITH(r.set_rest(vec({0.9, 0, 0, 0, 0, 0, 0})), Catch::Contains("torso_lift_joint"));
}

TEST_CASE("IK timing on the default robot", "[.robot_bench]") {
  const RobotModel r = RobotModel::default_robot();
  std::mt19937_64 rng(21);
  const int trials = 1000;
  std::vector<Pose> targets;
  for (int t = 0; t < trials; ++t) targets.push_back(r.arm_fk(random_q(r, rng)));
  int solved = 0;
  const auto start = std::chrono::steady_clock::now();
  for (const Pose& p : targets) solved += solve_ik(r, p, r.rest()).has_value();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Pose far = targets[0];
  far.translation() += Vec3(2, 0, 0);
  const auto start2 = std::chrono::steady_clock::now();
  for (int i = 0; i < 20; ++i) (void)solve_ik(r, far, r.rest());
  const double s2 = std::chrono::duration<double>(std::chrono::steady_clock::now() - start2).count();
  WARN("IK: solved " << solved << "/" << trials << ", " << 1e3 * s / trials << " ms per solve; unreachable: "
                     << 1e3 * s2 / 20 << " ms per failure");
}

TEST_CASE("options left empty pick the root, the one camera, and demand a tool among several leaves", "[robot]") {
  const std::string path = OBJSEARCH_DATA_DIR "/robots/objsearch_mm.urdf";
  RobotOptions o;
  o.tool_frame = "tool";
  const RobotModel r = RobotModel::load(path, o);
  CHECK(r.links()[r.arm_base_link()].name == "base_footprint");
  REQUIRE(r.camera_link() >= 0);
  CHECK(r.links()[r.camera_link()].name == "head_camera");
  // The same arm, now seen from the floor through the torso lift: the
  // pedestal at (0.05, 0, 0.22 + torso).
  const RobotModel d = RobotModel::default_arm();
  const Eigen::VectorXd q = vec({0.4, -0.3, 1.1, 0.2, -0.5, 0.9});
  Eigen::VectorXd with_torso(7);
  with_torso << 0.3, q;
  Pose up = Pose::Identity();
  up.translation() = Vec3(0.05, 0, 0.52);
  check_pose(r.arm_fk(with_torso), up * d.arm_fk(q));
  // Nothing described: no head or torso joints, no gripper opening.
  CHECK(r.head_pan_joint() == -1);
  CHECK(r.torso_joint() == -1);
  CHECK(r.gripper_opening() == 0.0);
  CHECK_THROWS_WITH(RobotModel::load(path), Catch::Contains(path) && Catch::Contains("head_camera") &&
                                                Catch::Contains("tool") && Catch::Contains("mast_link") &&
                                                Catch::Contains("3 leaves"));
  o.camera_link = "eye";
  CHECK_THROWS_WITH(RobotModel::load(path, o), Catch::Contains("camera link 'eye'") && Catch::Contains("mast_link"));
}

TEST_CASE("URDF shapes with a zero or negative size, or a zero mesh scale, are errors naming the link", "[robot]") {
  auto urdf = [](const std::string& geometry) {
    return "<robot name=\"r\"><link name=\"a\"><collision><geometry>" + geometry +
           "</geometry></collision></link></robot>";
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"<box size=\"0.1 0 0.1\"/>", "link 'a': box size y must be positive, got 0"},
      {"<cylinder radius=\"-0.1\" length=\"1\"/>", "link 'a': cylinder radius must be positive"},
      {"<sphere radius=\"0\"/>", "link 'a': sphere radius must be positive"},
      {"<mesh filename=\"cube.obj\" scale=\"1 0 1\"/>", "link 'a': mesh scale must be non-zero"},
  };
  for (const auto& [geometry, expect] : cases) {
    INFO(geometry);
    CHECK_THROWS_WITH(robot::RobotModel::from_string(urdf(geometry), std::string(OBJSEARCH_DATA_DIR) + "/meshes", {}, "r.urdf"),
                      Catch::Matchers::Contains("r.urdf: " + expect));
  }
  // A mirrored mesh (negative scale) is fine.
  CHECK_NOTHROW(robot::RobotModel::from_string(urdf("<mesh filename=\"cube.obj\" scale=\"1 -1 1\"/>"),
                                               std::string(OBJSEARCH_DATA_DIR) + "/meshes", {}, "r.urdf"));
}
