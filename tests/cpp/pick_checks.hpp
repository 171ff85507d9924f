// Checks of pick motions shared by the arm-motion tests: an independent
// dense walk of each path, the grasp point, the carried object, the time.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "objsearch/geometry/collision.hpp"
#include "objsearch/motion/arm_motion.hpp"
#include "objsearch/geometry/scene.hpp"
#include "objsearch/robot/robot_model.hpp"

namespace objsearch::test {

using geometry::Pose;
using geometry::Vec3;

/// An axis-aligned box from corner lo to corner hi.
inline geometry::StaticPart slab(const std::string& name, const Vec3& lo, const Vec3& hi) {
  geometry::StaticPart p;
  p.name = name;
  p.shape = geometry::Shape::box(hi - lo);
  p.pose = Pose::Identity();
  p.pose.translation() = 0.5 * (lo + hi);
  return p;
}

inline Pose at(const Vec3& t) {
  Pose p = Pose::Identity();
  p.translation() = t;
  return p;
}

/// plan_picks' counters, for a failed check's message.
inline std::string describe(const motion::PickStats& s) {
  std::ostringstream out;
  out << "grasps " << s.grasps << " ik found " << s.ik_found << " ik solved " << s.ik_solved << " straight "
      << s.straight << " planned " << s.planned << " failed " << s.plan_failed << " pruned " << s.pruned
      << " carry blocked " << s.carry_blocked << " pulled out " << s.pulled_out << " states " << s.states_checked << " reason " << to_string(s.failure)
      << " ik s " << s.seconds_ik << " ompl s " << s.seconds_ompl << " total s " << s.seconds_total;
  return out.str();
}

/// Independent dense check: every joint moves at most `step` rad between
/// checked configurations (FK, then FCL's shapes_meet, no bounds); every
/// link the arm moves against every static part and against every link it
/// moves relative to, except pairs joined by a joint or one link apart,
/// pairs the SRDF disables, and pairs already touching at the path's first
/// configuration (a mount, a wrist's parts).
inline bool dense_free(const robot::RobotModel& robot, const geometry::Scene& scene, const Eigen::Vector3d& base,
                       const motion::JointPath& path, double step) {
  std::vector<geometry::CollisionShape> statics;
  for (const auto& p : scene.statics) statics.emplace_back(p.shape);
  const auto& links = robot.links();
  std::vector<std::vector<geometry::CollisionShape>> shapes(links.size());
  for (std::size_t l = 0; l < links.size(); ++l)
    for (const auto& s : links[l].shapes) shapes[l].emplace_back(s);
  auto parent = [&](int l) {
    const int j = l < 0 ? -1 : links[l].parent_joint;
    return j < 0 ? -1 : robot.joints()[j].parent_link;
  };
  auto meet = [&](int a, int b, const std::vector<Pose>& poses) {
    for (std::size_t i = 0; i < shapes[a].size(); ++i)
      for (std::size_t j = 0; j < shapes[b].size(); ++j)
        if (geometry::shapes_meet(shapes[a][i], poses[a] * links[a].shape_poses[i], shapes[b][j],
                                  poses[b] * links[b].shape_poses[j]))
          return true;
    return false;
  };
  std::vector<Pose> poses;
  robot.link_poses(base, path.front(), poses);
  const auto& disabled = robot.disabled_collisions();
  std::vector<std::pair<int, int>> pairs;
  for (int a : robot.arm_links())
    for (int b = 0; b < static_cast<int>(links.size()); ++b) {
      if (a == b || shapes[a].empty() || shapes[b].empty() || !robot.moves_relative(a, b)) continue;
      if (robot.arm_links().end() != std::find(robot.arm_links().begin(), robot.arm_links().end(), b) && b < a)
        continue;  // each arm pair once
      if (parent(a) == b || parent(b) == a || parent(parent(a)) == b || parent(parent(b)) == a) continue;
      if (robot.srdf_decides(a, b) &&
          std::binary_search(disabled.begin(), disabled.end(), std::make_pair(std::min(a, b), std::max(a, b))))
        continue;
      if (meet(a, b, poses)) continue;
      pairs.emplace_back(a, b);
    }
  // A one-configuration path is that configuration.
  for (std::size_t i = std::min<std::size_t>(1, path.size() - 1); i < path.size(); ++i) {
    const Eigen::VectorXd& from = path[i == 0 ? 0 : i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil((path[i] - from).cwiseAbs().maxCoeff() / step)));
    for (int k = 0; k <= n; ++k) {
      const Eigen::VectorXd q = from + (path[i] - from) * (static_cast<double>(k) / n);
      robot.link_poses(base, q, poses);
      for (int l : robot.arm_links())
        for (std::size_t s = 0; s < shapes[l].size(); ++s)
          for (std::size_t j = 0; j < statics.size(); ++j)
            if (geometry::shapes_meet(shapes[l][s], poses[l] * links[l].shape_poses[s], statics[j],
                                      scene.statics[j].pose))
              return false;
      for (const auto& [a, b] : pairs)
        if (meet(a, b, poses)) return false;
    }
  }
  return true;
}

/// A grasp's tool point: above the object's centre, inside its height, at
/// one of the heights the grasps use (the centre, grasp_top_margin or
/// edge_depth under the top, or the hand's reach plus support_clearance
/// over the bottom).
inline bool at_grasp_point(const Vec3& tool, const geometry::Shape& object, const Pose& object_pose,
                           const motion::PickOptions& options, double hand_reach) {
  const geometry::Aabb box = geometry::transformed_bounds(object.local_bounds(), object_pose);
  const Vec3 centre = 0.5 * (box.lo + box.hi);
  if ((tool - centre).head<2>().norm() > 1e-3) return false;
  if (!(tool.z() > box.lo.z() && tool.z() < box.hi.z())) return false;
  for (double z : {centre.z(), box.hi.z() - options.grasp_top_margin, box.hi.z() - options.edge_depth,
                   box.lo.z() + hand_reach + options.support_clearance})
    if (std::abs(tool.z() - z) < 1e-3) return true;
  return false;
}

/// The approach is horizontal, straight down, or pitched down by one of
/// edge_pitches.
inline bool approach_allowed(const Vec3& approach, const motion::PickOptions& options) {
  if (approach.z() < -1 + 1e-3) return true;
  if (std::abs(approach.z()) < 1e-3) return true;
  for (double p : options.edge_pitches)
    if (std::abs(approach.z() + std::sin(p)) < 1e-3) return true;
  return false;
}

/// Does the carried object, held where the retreat's first configuration
/// holds it and lifted carry_lift, stay clear of every static part at
/// every `step` rad along the retreat?
inline bool carried_free(const robot::RobotModel& robot, const geometry::Scene& scene, const Eigen::Vector3d& base,
                  const geometry::Shape& object, const Pose& object_pose, const motion::PickMotion& m,
                  const motion::PickOptions& options, double step) {
  Pose lifted = object_pose;
  lifted.translation().z() += options.carry_lift;
  const Pose in_tool = robot.tool_pose(base, m.retreat.front()).inverse() * lifted;
  const geometry::CollisionShape held(object);
  for (std::size_t i = 1; i < m.retreat.size(); ++i) {
    const Eigen::VectorXd& a = m.retreat[i - 1];
    const Eigen::VectorXd& b = m.retreat[i];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / step)));
    for (int k = 0; k <= n; ++k) {
      const Pose at_k = robot.tool_pose(base, a + (b - a) * (static_cast<double>(k) / n)) * in_tool;
      for (const auto& part : scene.statics)
        if (geometry::shapes_meet(held, at_k, geometry::CollisionShape(part.shape), part.pose)) return false;
    }
  }
  return true;
}

inline void check_motions(const robot::RobotModel& robot, const geometry::Scene& scene, const Eigen::Vector3d& base,
                   const geometry::Shape& object, const Pose& object_pose,
                   const std::vector<motion::PickMotion>& motions, const motion::PickOptions& options) {
  const Eigen::VectorXd speeds = motion::arm_speeds(robot, options);
  for (const auto& m : motions) {
    REQUIRE(m.approach.size() >= 2);
    REQUIRE(m.retreat.size() >= 2);
    CHECK(m.approach.front() == robot.rest());
    CHECK(m.retreat.front() == m.approach.back());
    CHECK(m.retreat.back() == robot.rest());
    const Pose tool = robot.tool_pose(base, m.approach.back());
    CHECK(at_grasp_point(tool.translation(), object, object_pose, options, robot.hand_reach()));
    CHECK(approach_allowed(tool.linear() * robot.approach_axis(), options));
    CHECK(m.time == Approx(motion::path_time(m.approach, speeds) + motion::path_time(m.retreat, speeds) +
                           options.grasp_and_place_time));
    // The carried object sits in the tool frame where it is now.
    CHECK((tool * m.object_in_tool).isApprox(object_pose, 1e-9));
    for (const motion::JointPath* path : {&m.approach, &m.retreat})
      for (const auto& q : *path) {
        CHECK((q.array() >= robot.lower().array() - 1e-12).all());
        CHECK((q.array() <= robot.upper().array() + 1e-12).all());
      }
    CHECK(dense_free(robot, scene, base, m.approach, 1e-3));
    CHECK(dense_free(robot, scene, base, m.retreat, 1e-3));
    CHECK(carried_free(robot, scene, base, object, object_pose, m, options, 1e-3));
  }
}

}  // namespace objsearch::test
