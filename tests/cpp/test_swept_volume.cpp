// The swept-volume check (motion/swept_volume.hpp) against a dense brute
// force written here (interpolate at <= 0.5 mm of link displacement, FK,
// shapes_meet), and hand cases whose answer is known from the geometry.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>
#include <set>

#include <catch2/catch.hpp>

#include "objsearch/error.hpp"
#include "objsearch/geometry/collision.hpp"
#include "objsearch/geometry/scene.hpp"
#include "objsearch/motion/static_world.hpp"
#include "objsearch/motion/swept_volume.hpp"
#include "objsearch/robot/robot_model.hpp"

using namespace objsearch;
using geometry::CollisionShape;
using geometry::Pose;
using geometry::Shape;
using geometry::Vec3;
using motion::Carried;
using motion::JointPath;
using motion::SweptObstacle;
using robot::RobotModel;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDenseStep = 0.0005;  // m of link displacement between brute-force samples

/// One link of 0.5 x 0.02 x 0.02 m turning about z at the origin; its far
/// corners are at radius hypot(0.5, 0.01) from the axis.
const char* const kOneLinkUrdf = R"(<?xml version="1.0"?>
<robot name="one_link">
  <link name="base"/>
  <link name="arm">
    <collision><origin xyz="0.25 0 0"/><geometry><box size="0.5 0.02 0.02"/></geometry></collision>
  </link>
  <joint name="turn" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="1" velocity="1"/>
  </joint>
</robot>)";

RobotModel one_link_robot() {
  robot::RobotOptions options;
  options.tool_frame = "arm";
  return RobotModel::from_string(kOneLinkUrdf, ".", options);
}

Eigen::VectorXd vec1(double v) { return Eigen::VectorXd::Constant(1, v); }

Pose pose_at(const Vec3& p, double yaw = 0.0) {
  Pose out = Pose::Identity();
  out.translate(p);
  out.rotate(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  return out;
}

/// A moving body of the brute force: a link shape, or the carried shape.
struct DenseBody {
  int link;
  const CollisionShape* shape;
  Pose in_link;
  double extra;
};

std::vector<DenseBody> dense_bodies(const RobotModel& robot, const std::vector<CollisionShape>& link_shapes,
                                    const std::optional<Carried>& carried, double carried_extra) {
  std::vector<DenseBody> out;
  std::size_t next = 0;
  for (int l : robot.arm_links())
    for (std::size_t s = 0; s < robot.links()[l].shapes.size(); ++s)
      out.push_back({l, &link_shapes[next++], robot.links()[l].shape_poses[s], 0.0});
  if (carried) out.push_back({robot.tool_link(), carried->shape, carried->in_tool, carried_extra});
  return out;
}

std::vector<CollisionShape> arm_link_shapes(const RobotModel& robot) {
  std::vector<CollisionShape> out;
  for (int l : robot.arm_links())
    for (const auto& s : robot.links()[l].shapes) out.emplace_back(s);
  return out;
}

double ball_about_origin(const CollisionShape& shape, const Pose& in_tool) {
  const auto& b = shape.local_bounds();
  double r = 0.0;
  for (int i = 0; i < 8; ++i)
    r = std::max(r, (in_tool * Vec3((i & 1) ? b.hi.x() : b.lo.x(), (i & 2) ? b.hi.y() : b.lo.y(),
                                    (i & 4) ? b.hi.z() : b.lo.z()))
                        .norm());
  return r;
}

/// Dense brute force: tags met at some sample (step <= kDenseStep of any
/// body's displacement), and for each obstacle the smallest distance seen
/// at a sample (only computed for obstacles in `distance_for`).
struct DenseResult {
  std::set<int> met;
  std::vector<double> min_distance;
};

DenseResult dense_check(const RobotModel& robot, const Eigen::Vector3d& base, const JointPath& path,
                        const std::vector<DenseBody>& bodies, const std::vector<SweptObstacle>& obstacles,
                        const std::vector<char>& distance_for) {
  DenseResult out;
  out.min_distance.assign(obstacles.size(), 1e300);
  std::vector<geometry::Aabb> boxes;
  for (const auto& o : obstacles) boxes.push_back(geometry::transformed_bounds(o.shape->local_bounds(), o.pose));
  std::vector<Pose> poses;
  auto check_at = [&](const Eigen::VectorXd& q) {
    robot.link_poses(base, q, poses);
    for (const auto& b : bodies) {
      const Pose world = poses[b.link] * b.in_link;
      const auto box = geometry::transformed_bounds(b.shape->local_bounds(), world);
      for (std::size_t o = 0; o < obstacles.size(); ++o) {
        if (box.overlaps(boxes[o]) && !out.met.count(obstacles[o].tag) &&
            geometry::shapes_meet(*b.shape, world, *obstacles[o].shape, obstacles[o].pose))
          out.met.insert(obstacles[o].tag);
        if (distance_for[o]) {
          const Vec3 gap = (box.lo - boxes[o].hi).cwiseMax(boxes[o].lo - box.hi).cwiseMax(0.0);
          if (gap.norm() < out.min_distance[o])
            out.min_distance[o] = std::min(
                out.min_distance[o], geometry::shapes_distance(*b.shape, world, *obstacles[o].shape, obstacles[o].pose));
        }
      }
    }
  };
  if (path.size() == 1) check_at(path[0]);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::VectorXd dq = path[i + 1] - path[i];
    double reach = 0.0;
    for (const auto& b : bodies) reach = std::max(reach, robot.displacement_bound(b.link, dq, b.extra));
    const int steps = std::max(1, static_cast<int>(std::ceil(reach / kDenseStep)));
    for (int s = 0; s <= steps; ++s) check_at(path[i] + dq * (static_cast<double>(s) / steps));
  }
  return out;
}

Shape random_shape(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  switch (rng() % 3) {
    case 0: return Shape::box(Vec3(0.005 + 0.1 * u(rng), 0.005 + 0.1 * u(rng), 0.005 + 0.1 * u(rng)));
    case 1: return Shape::cylinder(0.005 + 0.05 * u(rng), 0.01 + 0.1 * u(rng));
    default: return Shape::sphere(0.005 + 0.05 * u(rng));
  }
}

Pose random_pose_near(const Vec3& centre, double spread, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Pose p = Pose::Identity();
  p.translate(centre + spread * Vec3(n(rng), n(rng), n(rng)));
  p.rotate(Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized());
  return p;
}

}  // namespace

TEST_CASE("swept: never misses what a dense brute force meets, reports only what is near the swept volume",
          "[swept]") {
  const RobotModel robot = RobotModel::default_robot();
  const motion::SweptRobot prepared(robot);
  const auto link_shapes = arm_link_shapes(robot);
  REQUIRE(robot.dof() > 0);
  REQUIRE(!prepared.bodies().empty());
  const Eigen::VectorXd lo = robot.lower().cwiseMax(-kPi), hi = robot.upper().cwiseMin(kPi);
  const CollisionShape carried_shape(Shape::box(Vec3(0.06, 0.05, 0.12)));

  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  motion::SweptOptions options;
  std::size_t motions = 0, obstacles_total = 0, brute_hits = 0, reported = 0, extra = 0;
  motion::SweptStats stats;
  for (int trial = 0; trial < 240; ++trial) {
    // A random polyline of 1 to 3 segments, each joint moving up to 0.3 rad a segment.
    JointPath path;
    Eigen::VectorXd q(robot.dof());
    for (int j = 0; j < robot.dof(); ++j) q[j] = lo[j] + (hi[j] - lo[j]) * u(rng);
    path.push_back(q);
    const int segments = 1 + static_cast<int>(rng() % 3);
    for (int s = 0; s < segments; ++s) {
      for (int j = 0; j < robot.dof(); ++j) q[j] = std::clamp(q[j] + 0.6 * (u(rng) - 0.5), lo[j], hi[j]);
      path.push_back(q);
    }
    const Eigen::Vector3d base(2.0 * u(rng) - 1.0, 2.0 * u(rng) - 1.0, kPi * (2.0 * u(rng) - 1.0));
    std::optional<Carried> carried;
    if (trial % 2 == 1)
      carried = Carried{&carried_shape, pose_at(Vec3(0.0, 0.0, 0.08), u(rng))};

    // Obstacles around the arm somewhere along the motion: hits, near misses, misses.
    std::vector<Shape> shapes;
    std::vector<Pose> poses;
    std::vector<Pose> link_world;
    for (int o = 0; o < 15; ++o) {
      const std::size_t seg = rng() % (path.size() - 1);
      robot.link_poses(base, path[seg] + (path[seg + 1] - path[seg]) * u(rng), link_world);
      const auto& body = prepared.bodies()[rng() % prepared.bodies().size()];
      const Vec3 centre = (link_world[body.link] * body.in_link).translation();
      shapes.push_back(random_shape(rng));
      poses.push_back(random_pose_near(centre, 0.1, rng));
    }
    std::vector<CollisionShape> collision_shapes;
    for (const auto& s : shapes) collision_shapes.emplace_back(s);
    std::vector<SweptObstacle> obstacles;
    for (std::size_t o = 0; o < shapes.size(); ++o)
      obstacles.push_back({&collision_shapes[o], poses[o], static_cast<int>(o)});

    const auto hits = motion::swept_hits(prepared, base, path, obstacles, carried, options, &stats);
    REQUIRE(std::is_sorted(hits.begin(), hits.end()));
    const std::set<int> hit_set(hits.begin(), hits.end());
    const auto bodies =
        dense_bodies(robot, link_shapes, carried, carried ? ball_about_origin(carried_shape, carried->in_tool) : 0.0);
    // Pass 1: what the dense samples meet. Pass 2: how close the samples
    // come to what was reported but not met.
    std::vector<char> distance_for(obstacles.size(), 0);
    DenseResult dense = dense_check(robot, base, path, bodies, obstacles, distance_for);
    bool any_extra = false;
    for (std::size_t o = 0; o < obstacles.size(); ++o) {
      const int tag = static_cast<int>(o);
      if (dense.met.count(tag)) dense.min_distance[o] = 0.0;
      distance_for[o] = hit_set.count(tag) && !dense.met.count(tag) ? 1 : 0;
      any_extra = any_extra || distance_for[o];
    }
    if (any_extra) {
      const DenseResult near = dense_check(robot, base, path, bodies, obstacles, distance_for);
      for (std::size_t o = 0; o < obstacles.size(); ++o)
        if (distance_for[o]) dense.min_distance[o] = near.min_distance[o];
    }

    for (int tag : dense.met) {
      INFO("trial " << trial << ": obstacle " << tag << " met by the brute force");
      CHECK(hit_set.count(tag) == 1);  // no miss, ever
    }
    for (int tag : hits) {
      INFO("trial " << trial << ": obstacle " << tag << " reported, nearest dense sample at "
                    << dense.min_distance[tag] << " m");
      CHECK(dense.min_distance[tag] <= options.tolerance + options.distance_slack + kDenseStep);
      if (!dense.met.count(tag)) ++extra;
    }
    ++motions;
    obstacles_total += obstacles.size();
    brute_hits += dense.met.size();
    reported += hits.size();
  }
  std::cout << "[swept] random: " << motions << " motions, " << obstacles_total << " obstacles, " << brute_hits
            << " met by the dense brute force, " << reported << " reported (" << extra
            << " only within tolerance); " << stats.distance_queries << " distance queries, " << stats.subdivisions
            << " subdivisions, " << stats.tolerance_reports << " tolerance reports\n";
  CHECK(brute_hits > obstacles_total / 10);  // the scenes do exercise contacts
  CHECK(brute_hits < obstacles_total);       // ... and misses
}

TEST_CASE("swept: a link turning past a box just outside its arc misses it, just inside meets it", "[swept]") {
  const RobotModel robot = one_link_robot();
  REQUIRE(robot.dof() == 1);
  const double arc = std::hypot(0.5, 0.01);  // the far corners' radius
  const CollisionShape cube(Shape::box(Vec3(0.02, 0.02, 0.02)));
  const JointPath path{vec1(0.0), vec1(kPi / 2)};  // the box at 45 deg: clear at both ends
  auto hits_with_gap = [&](double gap) {
    // The cube's inner face, square to the radius at 45 deg, `gap` beyond the arc.
    const double centre = arc + gap + 0.01;
    const std::vector<SweptObstacle> obstacles{
        {&cube, pose_at(Vec3(centre * std::cos(kPi / 4), centre * std::sin(kPi / 4), 0.0), kPi / 4), 7}};
    return motion::swept_hits(robot, Eigen::Vector3d::Zero(), path, obstacles);
  };
  const motion::SweptOptions defaults;
  CHECK(hits_with_gap(defaults.tolerance + 0.001).empty());  // 3 mm out: beyond the tolerance
  CHECK(hits_with_gap(0.01).empty());
  CHECK(hits_with_gap(-0.001) == std::vector<int>{7});  // 1 mm in
  CHECK(hits_with_gap(-0.015) == std::vector<int>{7});
  // Within the tolerance but outside: may be reported (conservative), never required.

  // Endpoints really are clear (so only the sweep can meet it).
  const CollisionShape link_shape(robot.links()[robot.tool_link()].shapes.at(0));
  std::vector<Pose> poses;
  const double centre = arc - 0.001 + 0.01;
  const Pose cube_pose = pose_at(Vec3(centre * std::cos(kPi / 4), centre * std::sin(kPi / 4), 0.0), kPi / 4);
  for (const auto& q : path) {
    robot.link_poses(Eigen::Vector3d::Zero(), q, poses);
    CHECK(!geometry::shapes_meet(link_shape, poses[robot.tool_link()] * robot.links()[robot.tool_link()].shape_poses[0],
                                 cube, cube_pose));
  }
  // The turn stopping short of the box (0 .. 40 deg) misses it.
  CHECK(motion::swept_hits(robot, Eigen::Vector3d::Zero(), JointPath{vec1(0.0), vec1(40.0 * kPi / 180.0)},
                           {{&cube, cube_pose, 7}})
            .empty());
}

TEST_CASE("swept: a thin plate crossed between two far-apart waypoints is met", "[swept]") {
  const RobotModel robot = RobotModel::default_robot();
  const motion::SweptRobot prepared(robot);
  const auto link_shapes = arm_link_shapes(robot);
  REQUIRE(robot.dof() > 0);
  // The stretched-out arm (q = 0) swings its first joint 1.6 rad; a 2 mm
  // plate stands square to the tool's path at its middle, where only the
  // hand passes (the folded rest pose would put the wrist in it at the ends).
  Eigen::VectorXd a = Eigen::VectorXd::Zero(robot.dof()), b = a;
  a[0] = std::clamp(-0.8, robot.lower()[0], robot.upper()[0]);
  b[0] = std::clamp(0.8, robot.lower()[0], robot.upper()[0]);
  const Eigen::Vector3d base = Eigen::Vector3d::Zero();
  std::vector<Pose> poses;
  robot.link_poses(base, 0.5 * (a + b), poses);
  const Vec3 mid = poses[robot.tool_link()].translation();
  robot.link_poses(base, 0.5 * (a + b) + 1e-3 * (b - a), poses);
  const Vec3 ahead = poses[robot.tool_link()].translation();
  REQUIRE((ahead - mid).norm() > 1e-6);
  const Vec3 normal = (ahead - mid).normalized();
  Pose plate_pose = Pose::Identity();
  plate_pose.translate(mid);
  plate_pose.rotate(Eigen::Quaterniond::FromTwoVectors(Vec3::UnitX(), normal));
  const CollisionShape plate(Shape::box(Vec3(0.002, 0.1, 0.1)));
  const std::vector<SweptObstacle> obstacles{{&plate, plate_pose, 3}};

  // Neither end touches the plate.
  const auto bodies = dense_bodies(robot, link_shapes, {}, 0.0);
  for (const auto& q : {a, b}) {
    robot.link_poses(base, q, poses);
    for (const auto& body : bodies)
      REQUIRE(!geometry::shapes_meet(*body.shape, poses[body.link] * body.in_link, plate, plate_pose));
  }
  CHECK(motion::swept_hits(prepared, base, JointPath{a, b}, obstacles) == std::vector<int>{3});
  // Standing still at `a` (a one-waypoint path), the arm does not meet it.
  motion::SweptStats stats;
  CHECK(motion::swept_hits(prepared, base, JointPath{a}, obstacles, {}, {}, &stats).empty());
  CHECK(stats.segments_tested == 1);
}

TEST_CASE("swept: the carried shape meets what the links do not", "[swept]") {
  const RobotModel robot = one_link_robot();
  const CollisionShape held(Shape::sphere(0.05));
  // Held 0.2 m beyond the link's tip: its ball reaches 0.75 m from the axis.
  const Carried carried{&held, pose_at(Vec3(0.7, 0.0, 0.0))};
  const CollisionShape cube(Shape::box(Vec3(0.02, 0.02, 0.02)));
  const JointPath path{vec1(0.0), vec1(kPi / 2)};
  const double c = 0.7 / std::sqrt(2.0);
  const std::vector<SweptObstacle> on_arc{{&cube, pose_at(Vec3(c, c, 0.0), kPi / 4), 1}};
  const std::vector<SweptObstacle> beyond{{&cube, pose_at(Vec3(c, c, 0.0) * (0.765 / 0.7), kPi / 4), 2}};
  CHECK(motion::swept_hits(robot, Eigen::Vector3d::Zero(), path, on_arc).empty());
  CHECK(motion::swept_hits(robot, Eigen::Vector3d::Zero(), path, on_arc, carried) == std::vector<int>{1});
  // 0.755 m .. 0.775 m from the axis: 5 mm beyond the sphere's sweep.
  CHECK(motion::swept_hits(robot, Eigen::Vector3d::Zero(), path, beyond, carried).empty());
}

TEST_CASE("swept: tags are merged, and bad input is refused", "[swept]") {
  const RobotModel robot = one_link_robot();
  const CollisionShape cube(Shape::box(Vec3(0.02, 0.02, 0.02)));
  const JointPath path{vec1(0.0), vec1(kPi / 2)};
  const std::vector<SweptObstacle> obstacles{{&cube, pose_at(Vec3(0.2, 0.2, 0.0)), 5},
                                             {&cube, pose_at(Vec3(0.3, 0.3, 0.0)), 5},
                                             {&cube, pose_at(Vec3(-0.3, 0.3, 0.0)), 9},
                                             {&cube, pose_at(Vec3(0.3, 0.05, 0.0)), -2}};
  CHECK(motion::swept_hits(robot, Eigen::Vector3d::Zero(), path, obstacles) == std::vector<int>{-2, 5});
  CHECK_THROWS_AS(motion::swept_hits(robot, Eigen::Vector3d::Zero(), JointPath{Eigen::VectorXd::Zero(2)}, obstacles),
                  Error);
  motion::SweptOptions bad;
  bad.tolerance = 0.0;
  CHECK_THROWS_AS(motion::swept_hits(robot, Eigen::Vector3d::Zero(), path, obstacles, {}, bad), Error);
  CHECK(motion::swept_hits(robot, Eigen::Vector3d::Zero(), JointPath{}, obstacles).empty());
}

// Speed, not run by default: build/.../objsearch_tests "[swept-bench]".
TEST_CASE("swept: speed on a voxel field", "[.][swept-bench]") {
  const RobotModel robot = RobotModel::default_robot();
  const motion::SweptRobot prepared(robot);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::VectorXd lo = robot.lower().cwiseMax(-kPi), hi = robot.upper().cwiseMin(kPi);
  std::vector<Pose> poses;
  // Waypoints whose tool is in front of the robot, in the voxel region.
  const Vec3 region_lo(0.35, -0.5, 0.5), region_size(0.4, 1.0, 0.4);
  auto sample_in_front = [&]() {
    Eigen::VectorXd q(robot.dof());
    for (int tries = 0; tries < 100000; ++tries) {
      for (int j = 0; j < robot.dof(); ++j) q[j] = lo[j] + (hi[j] - lo[j]) * u(rng);
      robot.link_poses(Eigen::Vector3d::Zero(), q, poses);
      const Vec3 t = poses[robot.tool_link()].translation() - region_lo;
      if ((t.array() >= -0.1).all() && (t.array() <= region_size.array() + 0.1).all()) return q;
    }
    return q;
  };
  const CollisionShape voxel(Shape::box(Vec3(0.02, 0.02, 0.02)));
  const CollisionShape object(Shape::box(Vec3(0.06, 0.06, 0.15)));
  for (int tag_groups : {0, 10}) {
    std::vector<SweptObstacle> obstacles;
    for (int v = 0; v < 2000; ++v) {
      const Vec3 cell(std::floor(u(rng) * 20) * 0.02, std::floor(u(rng) * 50) * 0.02, std::floor(u(rng) * 20) * 0.02);
      obstacles.push_back({&voxel, pose_at(region_lo + cell + Vec3::Constant(0.01)),
                           tag_groups ? 100 + v % tag_groups : 100 + v});
    }
    for (int o = 0; o < 10; ++o)
      obstacles.push_back({&object, pose_at(region_lo + Vec3(u(rng) * 0.4, u(rng) * 1.0, 0.075)), o});
    const int paths = 20;
    double total = 0.0;
    std::size_t hits = 0;
    motion::SweptStats stats;
    for (int p = 0; p < paths; ++p) {
      JointPath path{robot.rest()};
      for (int w = 0; w < 9; ++w) path.push_back(sample_in_front());
      const auto t0 = std::chrono::steady_clock::now();
      hits += motion::swept_hits(prepared, Eigen::Vector3d::Zero(), path, obstacles, {}, {}, &stats).size();
      total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    std::cout << "[swept-bench] " << (tag_groups ? "10 voxel tags" : "one tag per voxel") << ": "
              << 1e3 * total / paths << " ms per 10-waypoint path, " << double(hits) / paths << " tags hit, "
              << stats.distance_queries / paths << " distance queries, " << stats.subdivisions / paths
              << " subdivisions per path\n";
  }
}

TEST_CASE("swept: shapes_distance against the analytic sphere-box distance", "[swept]") {
  // The check clears a pair only on a distance less the slack, so FCL must
  // never overstate a distance by more than the slack.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const motion::SweptOptions options;
  double worst_over = 0.0, worst_under = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 size(0.01 + 0.3 * u(rng), 0.01 + 0.3 * u(rng), 0.01 + 0.3 * u(rng));
    const double r = 0.005 + 0.1 * u(rng);
    const CollisionShape box(Shape::box(size)), ball(Shape::sphere(r));
    const Pose box_pose = random_pose_near(Vec3::Zero(), 0.1, rng);
    const Vec3 centre = box_pose * Vec3(size.x() * (2.0 * u(rng) - 1.0), size.y() * (2.0 * u(rng) - 1.0),
                                        size.z() * (2.0 * u(rng) - 1.0));
    const Vec3 local = box_pose.inverse() * centre;
    const double to_box = (local.cwiseAbs() - size / 2).cwiseMax(0.0).norm();
    const double expected = std::max(0.0, to_box - r);
    const double d = geometry::shapes_distance(ball, pose_at(centre), box, box_pose);
    INFO("trial " << trial << ": expected " << expected << ", FCL " << d);
    REQUIRE(d >= 0.0);
    CHECK(d <= expected + options.distance_slack);
    CHECK(d >= expected - 1e-6);
    if (expected == 0.0) CHECK(d == 0.0);
    worst_over = std::max(worst_over, d - expected);
    worst_under = std::max(worst_under, expected - d);
  }
  std::cout << "[swept] shapes_distance vs analytic sphere-box: worst over " << worst_over << " m, worst under "
            << worst_under << " m\n";
}

TEST_CASE("swept: shapes_distance never overstates box-box and cylinder-box distances, aligned ones included; "
          "shapes_meet decides aligned boxes at contact",
          "[swept]") {
  // Axis-aligned pairs, whose distance is the norm of the per-axis gaps:
  // random sizes and offsets, and the degenerate placements (offset along
  // one axis only, centres on a line) where FCL 0.7's libccd distance
  // gave two unit cubes 3 m apart 3.162.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const motion::SweptOptions options;
  double worst_over = 0.0;
  auto check = [&](const Shape& a, const Vec3& ha, const Shape& b, const Vec3& hb, const Vec3& offset) {
    const double expected = (offset.cwiseAbs() - ha - hb).cwiseMax(0.0).norm();
    const double d = geometry::shapes_distance(CollisionShape(a), Pose::Identity(), CollisionShape(b), pose_at(offset));
    INFO("offset " << offset.transpose() << ": expected " << expected << ", FCL " << d);
    CHECK(d <= expected + options.distance_slack);
    CHECK(d >= expected - 1e-6);
    worst_over = std::max(worst_over, d - expected);
  };
  const Shape cube = Shape::box(Vec3::Ones());
  for (double y : {1.5, 2.0, 2.5, 3.0, 4.0, 6.0}) check(cube, Vec3::Constant(0.5), cube, Vec3::Constant(0.5), Vec3(0, y, 0));
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec3 sa(0.02 + 0.6 * u(rng), 0.02 + 0.6 * u(rng), 0.02 + 0.6 * u(rng));
    const Vec3 sb(0.02 + 0.6 * u(rng), 0.02 + 0.6 * u(rng), 0.02 + 0.6 * u(rng));
    Vec3 offset(4 * u(rng) - 2, 4 * u(rng) - 2, 4 * u(rng) - 2);
    if (trial % 3 == 0) offset = Vec3::Unit(trial % 9 / 3) * offset.x();  // on one axis only
    check(Shape::box(sa), sa / 2, Shape::box(sb), sb / 2, offset);
    // A cylinder (axis z) beside the box across a face: the distance is the
    // gap along that face's normal less nothing (the radius is in hb).
    const double r = 0.01 + 0.1 * u(rng), length = 0.02 + 0.5 * u(rng);
    const int axis = trial % 2;  // x or y: the cylinder's side faces the box
    Vec3 side = Vec3::Zero();
    side[axis] = (trial % 4 < 2 ? 1 : -1) * (sa[axis] / 2 + r + 2 * u(rng));
    side[2] = (trial % 5 == 0) ? 0.0 : (sa.z() / 2 + length / 2) * (2 * u(rng) - 1);
    check(Shape::box(sa), sa / 2, Shape::cylinder(r, length), Vec3(r, r, length / 2), side);
  }
  std::cout << "[swept] shapes_distance vs exact aligned box-box and cylinder-box: worst over " << worst_over
            << " m\n";
  // shapes_meet (libccd) on aligned boxes within 1 mm of touching, either side.
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec3 sa(0.02 + 0.6 * u(rng), 0.02 + 0.6 * u(rng), 0.02 + 0.6 * u(rng));
    const Vec3 sb(0.02 + 0.6 * u(rng), 0.02 + 0.6 * u(rng), 0.02 + 0.6 * u(rng));
    const int axis = trial % 3;
    Vec3 offset = (Vec3(u(rng), u(rng), u(rng)) - Vec3::Constant(0.5)).cwiseProduct(sa + sb) * 0.9;
    if (trial % 2) offset = Vec3::Zero();  // centres on a line
    offset[axis] = (trial % 4 < 2 ? 1 : -1) * ((sa[axis] + sb[axis]) / 2 + (u(rng) - 0.5) * 2e-3);
    const bool overlap = ((offset.cwiseAbs() - (sa + sb) / 2).array() <= 0).all();
    INFO("offset " << offset.transpose());
    CHECK(geometry::shapes_meet(CollisionShape(Shape::box(sa)), Pose::Identity(), CollisionShape(Shape::box(sb)),
                                pose_at(offset)) == overlap);
  }
}

// Speed on pick motions planned by plan_picks: objects on a table, the
// cells behind them (their occluded volume), each pick checked out (links)
// and back (carrying the object).
TEST_CASE("swept: speed on planned picks", "[.][swept-bench]") {
  const RobotModel robot = RobotModel::default_robot();
  const motion::SweptRobot prepared(robot);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  geometry::Scene scene;
  scene.statics.push_back({"table", Shape::box(Vec3(0.4, 1.2, 0.5)), pose_at(Vec3(0.65, 0.0, 0.25))});
  const motion::StaticWorld world(scene);
  const Shape object_shape = Shape::box(Vec3(0.06, 0.06, 0.15));
  const CollisionShape object(object_shape), voxel(Shape::box(Vec3(0.02, 0.02, 0.02)));
  std::vector<Vec3> objects;
  while (objects.size() < 10) {
    const Vec3 p(0.48 + 0.22 * u(rng), -0.4 + 0.8 * u(rng), 0.5 + 0.075 + 0.001);
    bool apart = true;
    for (const auto& q : objects) apart = apart && (p - q).head<2>().norm() > 0.12;
    if (apart) objects.push_back(p);
  }
  // Cells behind each object (seen from the robot at the origin): its tag.
  std::vector<std::pair<Vec3, int>> cells;
  for (int ix = 0; ix < 20; ++ix)
    for (int iy = 0; iy < 50; ++iy)
      for (int iz = 0; iz < 20; ++iz) {
        const Vec3 c(0.45 + 0.02 * ix + 0.01, -0.5 + 0.02 * iy + 0.01, 0.5 + 0.02 * iz + 0.01);
        for (std::size_t o = 0; o < objects.size(); ++o) {
          const Vec3 d = c - objects[o];
          const double along = d.head<2>().dot(objects[o].head<2>().normalized());
          if (along > 0.04 && std::abs(d.y()) < 0.04 + 0.2 * along && c.z() < 0.66 + 0.3 * along) {
            cells.push_back({c, 100 + static_cast<int>(o)});
            break;
          }
        }
      }
  std::shuffle(cells.begin(), cells.end(), rng);
  if (cells.size() > 2000) cells.resize(2000);
  motion::PickOptions pick;
  double total = 0.0;
  int picks = 0;
  std::size_t hits = 0, waypoints = 0;
  motion::SweptStats stats;
  for (std::size_t target = 0; target < objects.size(); ++target) {
    motion::PickStats pick_stats;
    const auto motions = motion::plan_picks(robot, world, Eigen::Vector3d::Zero(), object_shape,
                                            pose_at(objects[target]), pick, {}, &pick_stats);
    if (motions.empty()) {
      std::cout << "[swept-bench] no pick for object " << target << ": " << pick_stats.grasps << " grasps, "
                << pick_stats.ik_solved << " IK solved\n";
      continue;
    }
    std::vector<SweptObstacle> obstacles;
    for (std::size_t o = 0; o < objects.size(); ++o)
      if (o != target) obstacles.push_back({&object, pose_at(objects[o]), static_cast<int>(o)});
    for (const auto& c : cells)
      if (c.second != 100 + static_cast<int>(target)) obstacles.push_back({&voxel, pose_at(c.first), c.second});
    const auto& path = motions.front().approach;
    JointPath back(path.rbegin(), path.rend());
    const auto t0 = std::chrono::steady_clock::now();
    auto h = motion::swept_hits(prepared, Eigen::Vector3d::Zero(), path, obstacles, {}, {}, &stats);
    auto h2 = motion::swept_hits(prepared, Eigen::Vector3d::Zero(), back, obstacles,
                                 Carried{&object, motions.front().object_in_tool}, {}, &stats);
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    hits += h.size() + h2.size();
    waypoints += path.size();
    ++picks;
  }
  std::cout << "[swept-bench] planned picks: " << picks << " picks, " << cells.size() << " cells + 9 objects, "
            << double(waypoints) / std::max(picks, 1) << " waypoints a path, " << 1e3 * total / std::max(picks, 1)
            << " ms per pick (out + back), " << double(hits) / std::max(picks, 1) << " tags hit, "
            << stats.distance_queries / std::max(picks, 1) << " distance queries, "
            << stats.subdivisions / std::max(picks, 1) << " subdivisions per pick\n";
}
