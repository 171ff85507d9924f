// A pick by the real arms of data/robots/ (example-robot-data's UR5 and
// Panda on objsearch's mobile base, the TIAGo Pro on its own) from a table
// in front of them: every
// motion passes the independent dense walk of pick_checks.hpp (1 mrad joint
// steps, FCL on the links' own shapes), starts and ends at the robot file's
// rest pose, and closes the gripper around the object at a grasp point.
#include <catch2/catch.hpp>

#include <filesystem>
#include <random>
#include <string>

#include "objsearch/error.hpp"
#include "objsearch/motion/arm_motion.hpp"
#include "objsearch/motion/static_world.hpp"
#include "objsearch/robot/robot_file.hpp"
#include "pick_checks.hpp"

using namespace objsearch;
using namespace objsearch::test;

namespace {

/// The robot file's robot, its package:// URIs found in example-robot-data.
robot::RobotModel real_robot(const std::string& file) {
  const std::string share = OBJSEARCH_ROBOT_DATA_DIR;
  if (share.empty() || !std::filesystem::is_directory(share + "/example-robot-data/robots"))
    FAIL("example-robot-data is not installed (pip install example-robot-data, then reconfigure; or "
         "-DOBJSEARCH_ROBOT_DATA_DIR=<its cmeel.prefix/share>)");
  return robot::load_robot(robot::read_robot_file(std::string(OBJSEARCH_DATA_DIR) + "/robots/" + file, {share}));
}

}  // namespace

TEST_CASE("a pick from a table by the UR5, the Panda and the TIAGo Pro passes the dense check", "[arm_motion]") {
  // A table top (z 0.70 .. 0.75) 0.35 m ahead of the base, a can on it.
  geometry::Scene scene;
  scene.statics.push_back(slab("floor", Vec3(-2, -2, -0.02), Vec3(2, 2, 0)));
  scene.statics.push_back(slab("table", Vec3(0.35, -0.4, 0.70), Vec3(0.95, 0.4, 0.75)));
  const motion::StaticWorld world(scene);
  const Eigen::Vector3d base(0, 0, 0);
  const geometry::Shape object = geometry::Shape::cylinder(0.03, 0.12);  // 6 cm: inside every gripper
  Pose object_pose = Pose::Identity();
  object_pose.translation() = Vec3(0.55, 0.0, 0.75 + 0.06);
  motion::PickOptions options;
  for (const char* file : {"ur5_mobile.yaml", "panda_mobile.yaml", "tiago_pro.yaml"}) {
    INFO(file);
    const robot::RobotModel robot = real_robot(file);
    motion::PickStats stats;
    const auto motions = motion::plan_picks(robot, world, base, object, object_pose, options, {}, &stats);
    INFO(describe(stats));
    REQUIRE(!motions.empty());
    check_motions(robot, scene, base, object, object_pose, motions, options);
  }
}

TEST_CASE("nearest_turn: the UR5's +-2 pi joints move by whole turns to the in-limit value nearest the reference",
          "[arm_motion]") {
  const robot::RobotModel ur5 = real_robot("ur5_mobile.yaml");
  const robot::RobotModel panda = real_robot("panda_mobile.yaml");
  const Eigen::VectorXd lo = ur5.lower(), hi = ur5.upper();
  int wide = 0;
  for (int i = 0; i < ur5.dof(); ++i) wide += ur5.turns_past_circle(i);
  CHECK(wide == 5);  // all but the elbow (+-pi) and the torso lift
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Pose> pq, pout;
  for (int trial = 0; trial < 500; ++trial) {
    Eigen::VectorXd q(ur5.dof()), ref(ur5.dof());
    for (int i = 0; i < ur5.dof(); ++i) {
      q[i] = lo[i] + u(rng) * (hi[i] - lo[i]);
      ref[i] = lo[i] + u(rng) * (hi[i] - lo[i]);
    }
    const Eigen::VectorXd out = ur5.nearest_turn(q, ref);
    for (int i = 0; i < ur5.dof(); ++i) {
      INFO("trial " << trial << " joint " << i);
      REQUIRE(out[i] >= lo[i]);
      REQUIRE(out[i] <= hi[i]);
      if (!ur5.turns_past_circle(i)) {
        REQUIRE(out[i] == q[i]);
        continue;
      }
      const double k = (out[i] - q[i]) / (2 * M_PI);
      REQUIRE(std::abs(k - std::round(k)) < 1e-9);
      // Brute force: no in-limit whole-turn copy of q[i] is nearer ref[i].
      for (int t = -3; t <= 3; ++t) {
        const double v = q[i] + 2 * M_PI * t;
        if (v >= lo[i] && v <= hi[i]) REQUIRE(std::abs(out[i] - ref[i]) <= std::abs(v - ref[i]) + 1e-12);
      }
    }
    // The same pose of every link.
    ur5.link_poses(Eigen::Vector3d(0.3, -0.2, 0.7), q, pq);
    ur5.link_poses(Eigen::Vector3d(0.3, -0.2, 0.7), out, pout);
    for (std::size_t l = 0; l < pq.size(); ++l) REQUIRE((pq[l].matrix() - pout[l].matrix()).cwiseAbs().maxCoeff() < 1e-9);
  }
  // The Panda's joints turn less than a circle: nothing moves.
  for (int i = 0; i < panda.dof(); ++i) CHECK_FALSE(panda.turns_past_circle(i));
  const Eigen::VectorXd qp = 0.5 * (panda.lower() + panda.upper());
  CHECK(panda.nearest_turn(qp, panda.lower()) == qp);
}
