// Pick motions with the default robot: every returned motion checked by an
// independent dense walk (1 mrad joint steps, FK, shapes_meet against each
// static part and against the robot's other links: pick_checks.hpp), its ends (rest; the
// tool at the object's centre, approach horizontal or down), its time;
// nothing for an object in a closed box; determinism; path_time by hand;
// arm_motion_valid against a post the arm sweeps through.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "objsearch/error.hpp"
#include "objsearch/geometry/collision.hpp"
#include "objsearch/motion/arm_motion.hpp"
#include "objsearch/motion/static_world.hpp"
#include "pick_checks.hpp"

using namespace objsearch;
using geometry::Pose;
using geometry::Vec3;
using namespace objsearch::test;

namespace {

/// A table top (z 0.70 .. 0.75) in front of a robot at the origin facing +x.
geometry::Scene table_scene() {
  geometry::Scene s;
  s.statics.push_back(slab("floor", Vec3(-2, -2, -0.02), Vec3(2, 2, 0)));
  s.statics.push_back(slab("table", Vec3(0.45, -0.4, 0.70), Vec3(1.05, 0.4, 0.75)));
  return s;
}

/// A shelf cell open toward the robot: board z 0.80 .. 0.82, top 1.10 ..
/// 1.12, back at x 0.95, sides at y +-0.25.
geometry::Scene shelf_scene(bool closed = false) {
  geometry::Scene s;
  s.statics.push_back(slab("floor", Vec3(-2, -2, -0.02), Vec3(2, 2, 0)));
  s.statics.push_back(slab("board", Vec3(0.55, -0.27, 0.78), Vec3(0.97, 0.27, 0.80)));
  s.statics.push_back(slab("top", Vec3(0.55, -0.27, 1.10), Vec3(0.97, 0.27, 1.12)));
  s.statics.push_back(slab("back", Vec3(0.95, -0.27, 0.80), Vec3(0.97, 0.27, 1.10)));
  s.statics.push_back(slab("left", Vec3(0.55, 0.25, 0.80), Vec3(0.95, 0.27, 1.10)));
  s.statics.push_back(slab("right", Vec3(0.55, -0.27, 0.80), Vec3(0.95, -0.25, 1.10)));
  if (closed) s.statics.push_back(slab("door", Vec3(0.53, -0.27, 0.78), Vec3(0.55, 0.27, 1.12)));
  return s;
}

/// The bottom of a cabinet 0.5 m ahead: base board (top z 0.08), a board
/// above it (z 0.38 .. 0.40) and the top (0.70 .. 0.72), 0.4 m deep, sides
/// at y +-0.3. The hand goes in under the board.
geometry::Scene cabinet_scene() {
  geometry::Scene s;
  s.statics.push_back(slab("floor", Vec3(-2, -2, -0.02), Vec3(2, 2, 0)));
  s.statics.push_back(slab("base", Vec3(0.5, -0.3, 0.0), Vec3(0.9, 0.3, 0.08)));
  s.statics.push_back(slab("board", Vec3(0.5, -0.3, 0.38), Vec3(0.9, 0.3, 0.40)));
  s.statics.push_back(slab("top", Vec3(0.5, -0.3, 0.70), Vec3(0.9, 0.3, 0.72)));
  s.statics.push_back(slab("back", Vec3(0.88, -0.3, 0.08), Vec3(0.9, 0.3, 0.70)));
  s.statics.push_back(slab("left", Vec3(0.5, 0.28, 0.08), Vec3(0.88, 0.3, 0.70)));
  s.statics.push_back(slab("right", Vec3(0.5, -0.3, 0.08), Vec3(0.88, -0.28, 0.70)));
  return s;
}

}  // namespace

TEST_CASE("path_time: the joint that moves most sets the pace", "[arm_motion]") {
  Eigen::VectorXd a(3), b(3), c(3);
  a << 0, 0, 0;
  b << 0.5, -0.2, 0.1;   // 0.5 rad on joint 0
  c << 0.5, 0.4, 0.1;    // 0.6 rad on joint 1
  CHECK(motion::path_time({a, b, c}, 0.5) == Approx((0.5 + 0.6) / 0.5));
  CHECK(motion::path_time({a}, 0.5) == 0.0);
  CHECK(motion::path_time({}, 0.5) == 0.0);
  CHECK_THROWS_AS(motion::path_time({a, b}, 0.0), Error);
}

TEST_CASE("arm_motion_valid: a sweep through a post is caught, the same sweep without it passes", "[arm_motion]") {
  const auto robot = robot::RobotModel::default_robot();
  const Eigen::Vector3d base = Eigen::Vector3d::Zero();
  // Torso at 0.3, the arm at 0 stretched along +x at 0.77 m height, the
  // forearm on the pan axis' line; panning from -1.2 to 0.2 rad sweeps it
  // across the direction -0.5 rad. (Panning further toward +y would put
  // the upper arm, offset to the left, into the mast.)
  Eigen::VectorXd a = Eigen::VectorXd::Zero(robot.dof()), b = a;
  a[0] = b[0] = 0.3;
  a[1] = -1.2;
  b[1] = 0.2;
  geometry::Scene open;
  geometry::Scene post;
  const Vec3 c(0.8 * std::cos(-0.5), 0.8 * std::sin(-0.5), 1.0);
  post.statics.push_back(slab("post", c - Vec3(0.02, 0.02, 0.5), c + Vec3(0.02, 0.02, 0.5)));
  const motion::StaticWorld open_world(open), post_world(post);
  // The pedestal does not move here and its ball overlaps the base's: the
  // check must still clear it (a zero clearance bound once counted as a
  // contact, so every motion without the torso failed).
  CHECK(dense_free(robot, post, base, {a}, 1e-3));  // both ends clear of the post ...
  CHECK(dense_free(robot, post, base, {b}, 1e-3));
  CHECK_FALSE(dense_free(robot, post, base, {a, b}, 1e-3));  // ... the middle is not
  CHECK_FALSE(motion::arm_motion_valid(robot, post_world, base, a, b, 0.005));
  CHECK(motion::arm_motion_valid(robot, open_world, base, a, b, 0.005));
  CHECK(dense_free(robot, open, base, {a, b}, 1e-3));
}

TEST_CASE("bounds_gap: at most the boxes' distance, exact across a face, 0 when they overlap", "[arm_motion]") {
  // Truth: FCL's distance between the two boxes themselves.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto random_pose = [&] {
    Pose p = Pose::Identity();
    p.linear() = Eigen::Quaterniond(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized().toRotationMatrix();
    p.translation() = Vec3(u(rng), u(rng), u(rng));
    return p;
  };
  auto random_bounds = [&] {
    geometry::Aabb box;
    box.lo = Vec3(-0.3 * u(rng), -0.3 * u(rng), -0.3 * u(rng)) - Vec3::Constant(0.01);
    box.hi = Vec3(0.3 * u(rng), 0.3 * u(rng), 0.3 * u(rng)) + Vec3::Constant(0.01);
    return box;
  };
  int apart = 0, tight = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const geometry::Aabb a = random_bounds(), b = random_bounds();
    const Pose pa = random_pose(), pb = random_pose();
    // A box of these bounds: centred at the bounds' centre in its frame.
    auto solid = [](const geometry::Aabb& box, const Pose& p, Pose& at) {
      at = p;
      at.translation() = p * (0.5 * (box.lo + box.hi));
      return geometry::CollisionShape(geometry::Shape::box(box.hi - box.lo));
    };
    Pose at_a, at_b;
    const auto sa = solid(a, pa, at_a), sb = solid(b, pb, at_b);
    const double truth = geometry::shapes_distance(sa, at_a, sb, at_b);
    const double gap = geometry::bounds_gap(a, pa, b, pb);
    CHECK(gap >= 0.0);
    CHECK(gap <= truth + 1e-6);
    if (truth > 0) ++apart;
    if (truth > 0 && gap > 0.5 * truth) ++tight;
    if (truth == 0) CHECK(gap == 0.0);
  }
  CHECK(apart > 1000);
  CHECK(tight > apart / 2);  // a useful bound, not only a valid one
  // Two unit boxes side by side along x, 0.25 apart, one turned about x:
  // the gap is exact.
  geometry::Aabb unit;
  unit.lo = Vec3::Constant(-0.5);
  unit.hi = Vec3::Constant(0.5);
  Pose turned = Pose::Identity();
  turned.linear() = Eigen::AngleAxisd(0.3, Vec3::UnitX()).toRotationMatrix();
  turned.translation() = Vec3(1.25, 0, 0);
  CHECK(geometry::bounds_gap(unit, Pose::Identity(), unit, turned) == Approx(0.25));
}

TEST_CASE("StaticWorld::distance below a bound: exact under it, between it and the distance over it", "[arm_motion]") {
  // Random boxes, cylinders and spheres against a world of random parts;
  // the truth is the smallest pairwise FCL distance, part by part, without
  // the broad phase.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto random_shape = [&](int kind) {
    if (kind == 0) return geometry::Shape::box(Vec3(0.02 + 0.2 * u(rng), 0.02 + 0.2 * u(rng), 0.02 + 0.2 * u(rng)));
    if (kind == 1) return geometry::Shape::cylinder(0.01 + 0.08 * u(rng), 0.02 + 0.3 * u(rng));
    return geometry::Shape::sphere(0.01 + 0.1 * u(rng));
  };
  auto random_pose = [&](double spread) {
    Pose p = Pose::Identity();
    p.linear() = Eigen::Quaterniond(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized().toRotationMatrix();
    p.translation() = Vec3(spread * u(rng), spread * u(rng), spread * u(rng));
    return p;
  };
  int exact = 0, capped = 0;
  for (int trial = 0; trial < 40; ++trial) {
    geometry::Scene scene;
    for (int k = 0; k < 8; ++k) {
      geometry::StaticPart part;
      part.name = "part" + std::to_string(k);
      part.shape = random_shape(k % 3);
      part.pose = random_pose(1.2);
      scene.statics.push_back(part);
    }
    const motion::StaticWorld world(scene);
    std::vector<geometry::CollisionShape> parts;
    for (const auto& part : scene.statics) parts.emplace_back(part.shape);
    for (int q = 0; q < 10; ++q) {
      const geometry::CollisionShape shape(random_shape(q % 3));
      const Pose pose = random_pose(1.2);
      double truth = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < parts.size(); ++k)
        truth = std::min(truth, geometry::shapes_distance(shape, pose, parts[k], scene.statics[k].pose));
      CHECK(world.distance(shape, pose) == Approx(truth).margin(1e-9));
      for (double below : {0.0, 0.01, 0.05, 0.1, 0.2, 0.4}) {
        const double d = world.distance(shape, pose, below);
        if (truth < below) {
          CHECK(d == Approx(truth).margin(1e-9));
          ++exact;
        } else {
          CHECK(d >= below);
          CHECK(d <= truth + 1e-9);
          ++capped;
        }
      }
    }
  }
  CHECK(exact > 100);  // both sides of the bound are exercised
  CHECK(capped > 100);
}

TEST_CASE("plan_picks: an object on a table", "[arm_motion]") {
  const auto robot = robot::RobotModel::default_robot();
  const geometry::Scene scene = table_scene();
  const motion::StaticWorld world(scene);
  const Eigen::Vector3d base(0, 0, 0);
  const geometry::Shape object = geometry::Shape::box(Vec3(0.05, 0.05, 0.12));
  const Pose object_pose = at(Vec3(0.65, 0.1, 0.75 + 0.06));
  motion::PickOptions options;
  options.max_grasps = 3;
  motion::PickStats stats;
  const auto motions = motion::plan_picks(robot, world, base, object, object_pose, options, {}, &stats);
  INFO(describe(stats));
  REQUIRE(!motions.empty());
  CHECK(motions.size() <= 3);
  for (std::size_t i = 1; i < motions.size(); ++i) CHECK(motions[i - 1].time <= motions[i].time);
  check_motions(robot, scene, base, object, object_pose, motions, options);
  // 7 side grasps at the centre's height and 7 under the top; square to
  // the box's faces, the one face within the spread (8.7 deg off facing),
  // at both heights; 4 top grasps (fingers across and along facing, and
  // along the box's two axes). The fingers open 0.18 m: all fit.
  CHECK(stats.grasps == 20);
}

// No ';' in test names: CMake's list separator cut this one in two for
// ctest, which then ran a filter matching nothing (and passed) until the
// expectations below went stale unnoticed (max_grasps became 3).
TEST_CASE("plan_picks: inside a shelf, nothing inside a closed box", "[arm_motion]") {
  const auto robot = robot::RobotModel::default_robot();
  const Eigen::Vector3d base(0, 0, 0);
  const geometry::Shape object = geometry::Shape::box(Vec3(0.05, 0.05, 0.12));
  const Pose object_pose = at(Vec3(0.70, 0.0, 0.80 + 0.06));  // 15 cm inside: deeper, the forearm meets the board
  motion::PickOptions options;
  const geometry::Scene shelf = shelf_scene();
  motion::PickStats stats;
  const auto motions =
      motion::plan_picks(robot, motion::StaticWorld(shelf), base, object, object_pose, options, {}, &stats);
  INFO(describe(stats));
  REQUIRE(!motions.empty());
  CHECK(motions.size() <= static_cast<std::size_t>(options.max_grasps));
  check_motions(robot, shelf, base, object, object_pose, motions, options);
  // Every grasp is a side grasp: there is no room above the object for a top one.
  for (const auto& m : motions) CHECK(std::abs(robot.tool_pose(base, m.approach.back()).linear().col(2).z()) < 1e-3);

  const geometry::Scene closed = shelf_scene(true);
  CHECK(motion::plan_picks(robot, motion::StaticWorld(closed), base, object, object_pose, options).empty());
}

TEST_CASE("plan_picks: under a cabinet's board, the torso down", "[arm_motion]") {
  const auto robot = robot::RobotModel::default_robot();
  const geometry::Scene scene = cabinet_scene();
  const motion::StaticWorld world(scene);
  const Eigen::Vector3d base(0, 0, 0);
  const geometry::Shape object = geometry::Shape::box(Vec3(0.05, 0.05, 0.12));
  const Pose object_pose = at(Vec3(0.62, 0.0, 0.08 + 0.06));
  motion::PickOptions options;
  motion::PickStats stats;
  const auto motions = motion::plan_picks(robot, world, base, object, object_pose, options, {}, &stats);
  INFO(describe(stats));
  REQUIRE(!motions.empty());
  check_motions(robot, scene, base, object, object_pose, motions, options);
  // The torso came down from the rest's 0.85 m (at rest height the
  // shoulder is 1.32 m up: 1.18 m above the object, more than the arm's
  // 1.08 m reach).
  for (const auto& m : motions) CHECK(m.approach.back()[0] < robot.rest()[0] - 0.2);
}

TEST_CASE("plan_picks: a carried retreat backs out of the shelf before it turns home", "[arm_motion]") {
  // A tall object (25 cm in the 30 cm cell): the approach reversed swings
  // it into the top board, so the retreat backs out along the approach line
  // first. The dense check walks every piece with the object (it caught the
  // checker clearing the held object by the tool link's ball alone).
  const auto robot = robot::RobotModel::default_robot();
  const geometry::Scene scene = shelf_scene();
  const Eigen::Vector3d base(0, 0, 0);
  const geometry::Shape object = geometry::Shape::box(Vec3(0.05, 0.05, 0.25));
  const Pose object_pose = at(Vec3(0.70, 0.0, 0.80 + 0.125));
  motion::PickOptions options;
  motion::PickStats stats;
  const auto motions = motion::plan_picks(robot, motion::StaticWorld(scene), base, object, object_pose, options, {}, &stats);
  INFO(describe(stats));
  REQUIRE(!motions.empty());
  CHECK(stats.pulled_out > 0);
  check_motions(robot, scene, base, object, object_pose, motions, options);
  // A backed-out retreat: grasp, pre-grasp, then waypoints on the approach
  // line, each (diagonal + 5 cm) / steps further, steps of at most 4 cm.
  const double length = std::sqrt(0.05 * 0.05 * 2 + 0.25 * 0.25) + 0.05;
  const double step = length / std::ceil(length / 0.04);
  int backed = 0;
  for (const auto& m : motions) {
    if (m.retreat.size() < 4 || m.retreat[1] != m.approach[m.approach.size() - 2]) continue;
    const Vec3 grasp = robot.tool_pose(base, m.retreat[0]).translation();
    const Vec3 pre = robot.tool_pose(base, m.retreat[1]).translation();
    const Vec3 back = (pre - grasp).normalized();
    const Vec3 first = robot.tool_pose(base, m.retreat[2]).translation();
    if ((first - pre).norm() < 1e-3 || (first - pre).normalized().dot(back) < 0.999) continue;
    ++backed;
    for (std::size_t k = 2; k + 1 < m.retreat.size(); ++k) {
      const Vec3 p = robot.tool_pose(base, m.retreat[k]).translation();
      if ((p - pre).normalized().dot(back) < 0.999) break;  // the way home has begun
      CHECK((p - pre).norm() == Approx(step * (k - 1)).margin(2e-4));
    }
  }
  CHECK(backed > 0);
}

TEST_CASE("plan_picks is deterministic: repeated, with other calls in between", "[arm_motion]") {
  const auto robot = robot::RobotModel::default_robot();
  const geometry::Scene scene = cabinet_scene();  // here the approaches need RRTConnect
  const motion::StaticWorld world(scene);
  const Eigen::Vector3d base(0, 0, 0);
  const geometry::Shape object = geometry::Shape::box(Vec3(0.05, 0.05, 0.12));
  motion::PickOptions options;
  options.max_grasps = 2;
  RunContext ctx;
  ctx.seed = 9;
  const Pose pose = at(Vec3(0.62, 0.0, 0.14));
  motion::PickStats stats;
  const auto first = motion::plan_picks(robot, world, base, object, pose, options, ctx, &stats);
  CHECK(stats.planned > 0);
  (void)motion::plan_picks(robot, world, base, object, at(Vec3(0.6, -0.1, 0.14)), options, ctx.with_seed(3));
  const auto second = motion::plan_picks(robot, world, base, object, pose, options, ctx);
  REQUIRE(!first.empty());
  REQUIRE(first.size() == second.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    CHECK(first[i].time == second[i].time);
    CHECK(first[i].approach == second[i].approach);  // bit for bit
    CHECK(first[i].retreat == second[i].retreat);
  }
}

TEST_CASE("grasp_poses: side grasps face the object from the base's side, top grasps point down", "[arm_motion]") {
  motion::PickOptions options;
  const Pose pose = at(Vec3(1.0, 1.0, 0.8));
  const geometry::Shape box = geometry::Shape::box(Vec3(0.04, 0.04, 0.1));
  const auto grasps = motion::grasp_poses(Eigen::Vector3d(0, 0, 0.3), box, pose, options);
  // Facing the box is 45 deg. 7 side grasps at its centre's height (0.80)
  // and 7 at 0.85 - 0.02; square to its faces (0 and 90 deg, both 45 deg
  // off facing, within the 60 deg spread) at both heights: 4; top grasps
  // with the fingers across and along facing and along the box's axes: 4.
  REQUIRE(grasps.size() == 22);
  const Vec3 facing = Vec3(1, 1, 0).normalized();
  int top = 0, high = 0, square = 0;
  for (const auto& g : grasps) {
    CHECK(g.tool.translation().head<2>().isApprox(pose.translation().head<2>()));
    const double z = g.tool.translation().z();
    CHECK((z == Approx(0.80) || z == Approx(0.83)));
    high += z > 0.81;
    CHECK(g.tool.linear().isUnitary(1e-12));
    CHECK(g.tool.linear().determinant() == Approx(1.0));
    CHECK(std::abs(g.tool.linear().col(1).z()) < 1e-12);  // fingers close horizontally
    const Vec3 approach = g.tool.linear().col(2);
    CHECK((g.pregrasp.translation() - (g.tool.translation() - options.pregrasp_distance * approach)).norm() < 1e-12);
    if (g.top) {
      ++top;
      CHECK(approach.isApprox(Vec3(0, 0, -1)));
      CHECK(z == Approx(0.83));
    } else {
      CHECK(std::abs(approach.z()) < 1e-12);
      CHECK(std::acos(std::min(1.0, approach.dot(facing))) <= options.grasp_yaw_spread + 1e-9);
      square += std::abs(approach.x()) > 1 - 1e-9 || std::abs(approach.y()) > 1 - 1e-9;
    }
  }
  CHECK(top == 4);
  CHECK(square == 4);
  CHECK(high == 7 + 2 + 4);
  CHECK(grasps[0].tool.linear().col(2).isApprox(facing));  // facing first

  // A robot's tool axes: approach along its x, closing along its z (as some
  // grippers' frames are); the fingers' opening drops grasps across a wide
  // side.
  const Vec3 ax = Vec3::UnitX(), cl = Vec3::UnitZ();
  const auto turned = motion::grasp_poses(Eigen::Vector3d(0, 0, 0.3), box, pose, options, ax, cl);
  REQUIRE(turned.size() == grasps.size());
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    CHECK((turned[i].tool.linear() * ax).isApprox(grasps[i].tool.linear().col(2)));
    CHECK((turned[i].tool.linear() * cl).isApprox(grasps[i].tool.linear().col(1)));
  }
}

TEST_CASE("grasp_poses with a robot: the fingers must open wider than the object across them", "[arm_motion]") {
  const auto robot = robot::RobotModel::default_robot();  // open 0.18 m
  motion::PickOptions options;                            // clearance 0.01 m
  const Pose pose = at(Vec3(0.7, 0.0, 0.8));
  // 0.16 x 0.30 x 0.2, facing along x: across the fingers (y) a facing
  // grasp meets 0.30 m; square to the faces, approaching along y is 90 deg
  // off facing (outside the spread); within +-60 deg of facing a side
  // grasp's width is 0.16 |sin| + 0.30 |cos| >= 0.289. Only the top grasps
  // with the fingers across x (0.16) fit.
  const geometry::Shape wide = geometry::Shape::box(Vec3(0.16, 0.30, 0.2));
  const auto narrow = motion::grasp_poses(robot, Eigen::Vector3d::Zero(), wide, pose, options);
  REQUIRE(!narrow.empty());
  for (const auto& g : narrow) {
    CHECK(g.top);
    CHECK(std::abs(g.tool.linear().col(1).x()) == Approx(1.0));
  }
  // The same box turned 90 deg fits facing grasps (0.16 across) and top grasps.
  Pose turned = pose;
  turned.linear() = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  const auto fits = motion::grasp_poses(robot, Eigen::Vector3d::Zero(), wide, turned, options);
  REQUIRE(!fits.empty());
  CHECK(fits[0].tool.linear().col(2).isApprox(Vec3::UnitX()));
  // 0.2 m wide every way: nothing fits.
  CHECK(motion::grasp_poses(robot, Eigen::Vector3d::Zero(), geometry::Shape::box(Vec3(0.2, 0.2, 0.2)), pose, options)
            .empty());
}

TEST_CASE("grasp_poses with a robot: a cylinder is 2r across every side grasp, not its bounding box", "[arm_motion]") {
  const auto robot = robot::RobotModel::default_robot();  // open 0.18 m, clearance 0.01
  motion::PickOptions options;                            // 7 side yaws over +-60 deg
  const Pose pose = at(Vec3(0.7, 0.0, 0.8));
  // r 0.07: 0.14 across, under 0.17, from any side; its bounding box is
  // 0.14 (|cos| + |sin|) across, over 0.17 past 12.6 deg off its axes, so
  // the box rule kept the facing yaws only (3 of the 7 fit by hand: 0 and
  // square to the faces; +-20, +-40, +-60 deg do not).
  const auto side = [](const std::vector<motion::GraspPose>& gs) {
    int n = 0;
    for (const auto& g : gs) n += g.top ? 0 : 1;
    return n;
  };
  const auto pitcher = motion::grasp_poses(robot, Eigen::Vector3d::Zero(), geometry::Shape::cylinder(0.07, 0.24), pose, options);
  // Every offset at the centre and high (7 + 7), none dropped.
  CHECK(side(pitcher) == 2 * options.grasp_yaws);
  // r 0.09: 0.18 across, wider than 0.17 from every side.
  CHECK(side(motion::grasp_poses(robot, Eigen::Vector3d::Zero(), geometry::Shape::cylinder(0.09, 0.24), pose, options)) == 0);
}

TEST_CASE("Shape::width_along: a box, cylinder and sphere against their tessellated triangles", "[arm_motion]") {
  using geometry::Shape;
  const std::vector<Shape> shapes{Shape::box(Vec3(0.16, 0.06, 0.21)), Shape::cylinder(0.07, 0.24), Shape::sphere(0.05)};
  std::mt19937 rng(5);
  std::normal_distribution<double> n01;
  for (const Shape& shape : shapes) {
    const geometry::TriangleMesh mesh = shape.triangles();
    Shape as_mesh;
    as_mesh.kind = Shape::Kind::Mesh;
    as_mesh.mesh = mesh;
    for (int t = 0; t < 200; ++t) {
      const Vec3 d = Vec3(n01(rng), n01(rng), n01(rng)).normalized();
      double lo = 1e9, hi = -1e9;
      for (const Vec3& v : mesh.vertices) lo = std::min(lo, v.dot(d)), hi = std::max(hi, v.dot(d));
      const double w = shape.width_along(d);
      CHECK(as_mesh.width_along(d) == Approx(hi - lo).margin(1e-12));
      // A tessellation is inside the true shape and close to it.
      CHECK(w >= hi - lo - 1e-12);
      CHECK(w <= (hi - lo) * 1.02 + 1e-12);
      if (shape.kind == Shape::Kind::Box) CHECK(w == Approx(hi - lo).margin(1e-12));
    }
  }
}

TEST_CASE("hand_reach: the default gripper's fingertips 2 cm past the tool point", "[arm_motion]") {
  // data/robots/objsearch_mm.urdf: finger boxes 0.05 long centred 0.075 along
  // wrist_3's x, the tool at 0.08 with its z along that x.
  CHECK(robot::RobotModel::default_robot().hand_reach() == Approx(0.02).margin(1e-9));
  CHECK(robot::RobotModel::default_arm().hand_reach() == Approx(0.02).margin(1e-9));
}

TEST_CASE("plan_picks: a flat box on a table is taken from above with the fingertips over the table", "[arm_motion]") {
  const auto robot = robot::RobotModel::default_robot();
  const geometry::Scene scene = table_scene();
  const Eigen::Vector3d base(0, 0, 0);
  // 3.5 cm high: the tool at its centre would put the fingertips (2 cm past
  // it) 0.25 cm into the table.
  const geometry::Shape object = geometry::Shape::box(Vec3(0.11, 0.09, 0.035));
  const Pose object_pose = at(Vec3(0.65, 0.1, 0.75 + 0.0175));
  motion::PickOptions options;
  options.grasp_yaws = 0;  // no side grasps (but those square to the box's faces)
  int top = 0;
  for (const auto& g : motion::grasp_poses(robot, base, object, object_pose, options))
    if (g.top) {
      ++top;
      CHECK(g.tool.translation().z() == Approx(0.75 + 0.02 + options.support_clearance));
    }
  CHECK(top == 4);
  motion::PickStats stats;
  const auto motions =
      motion::plan_picks(robot, motion::StaticWorld(scene), base, object, object_pose, options, {}, &stats);
  INFO(describe(stats));
  REQUIRE(!motions.empty());
  check_motions(robot, scene, base, object, object_pose, motions, options);
  for (const auto& m : motions) CHECK(robot.tool_pose(base, m.approach.back()).linear().col(2).z() < -1 + 1e-3);
}

TEST_CASE("plan_picks: a flat box on a shelf board needs an edge grasp", "[arm_motion]") {
  const auto robot = robot::RobotModel::default_robot();
  const geometry::Scene shelf = shelf_scene();
  const Eigen::Vector3d base(0, 0, 0);
  // A pudding box lying on the board, 10 cm in: the wrist under a level
  // side grasp meets the board, and the top board (30 cm up) leaves no room
  // for a grasp from above.
  const geometry::Shape object = geometry::Shape::box(Vec3(0.11, 0.09, 0.035));
  const Pose object_pose = at(Vec3(0.65, 0.0, 0.80 + 0.0175));
  motion::PickOptions level = motion::PickOptions();
  level.edge_pitches.clear();
  motion::PickStats none;
  CHECK(motion::plan_picks(robot, motion::StaticWorld(shelf), base, object, object_pose, level, {}, &none).empty());
  CHECK(none.failure == motion::PickFailure::no_free_grasp);
  CHECK(none.ik_found > 0);

  const motion::PickOptions options;
  motion::PickStats stats;
  const auto motions =
      motion::plan_picks(robot, motion::StaticWorld(shelf), base, object, object_pose, options, {}, &stats);
  INFO(describe(stats));
  REQUIRE(!motions.empty());
  check_motions(robot, shelf, base, object, object_pose, motions, options);
  for (const auto& m : motions) {
    const Pose tool = robot.tool_pose(base, m.approach.back());
    CHECK(tool.translation().z() == Approx(0.80 + 0.035 - options.edge_depth).margin(1e-3));  // IK tolerance
  }
  // Edge grasps are not tried for an object taller than edge_grasp_max_height.
  const geometry::Shape tall = geometry::Shape::box(Vec3(0.11, 0.09, 0.09));
  CHECK(motion::edge_grasp_poses(robot, base, tall, at(Vec3(0.65, 0.0, 0.845)), options).empty());
  CHECK(!motion::edge_grasp_poses(robot, base, object, object_pose, options).empty());
}

TEST_CASE("plan_picks around a neighbour: the motions miss it (the dense check with it as furniture)", "[arm_motion]") {
  const auto robot = robot::RobotModel::default_robot();
  geometry::Scene scene = table_scene();
  const Eigen::Vector3d base(0, 0, 0);
  const geometry::Shape object = geometry::Shape::box(Vec3(0.05, 0.05, 0.12));
  const Pose object_pose = at(Vec3(0.65, 0.1, 0.75 + 0.06));
  // A tall box 4 cm to the object's right, where the likeliest grasps pass.
  scene.objects.push_back({"neighbour", geometry::Shape::box(Vec3(0.06, 0.06, 0.30)), at(Vec3(0.65, 0.03, 0.90)), ""});
  const motion::StaticWorld world(scene, {0});
  motion::PickOptions options;
  motion::PickStats stats;
  const auto motions = motion::plan_picks(robot, world, base, object, object_pose, options, {}, &stats);
  INFO(describe(stats));
  REQUIRE(!motions.empty());
  geometry::Scene furnished = scene;
  furnished.statics.push_back({"neighbour", scene.objects[0].shape, scene.objects[0].pose});
  check_motions(robot, furnished, base, object, object_pose, motions, options);
  // Without it, at least one of the fastest motions goes through it.
  const auto free = motion::plan_picks(robot, motion::StaticWorld(scene), base, object, object_pose, options);
  REQUIRE(!free.empty());
  bool through = false;
  for (const auto& m : free) through = through || !dense_free(robot, furnished, base, m.approach, 1e-3);
  CHECK(through);
}
