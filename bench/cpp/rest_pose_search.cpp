// A rest pose for a robot file's arm: random restarts and hill-climbing on
// the arm joints (the torso held at the robot file's rest value) minimising
// how far the pairs the arm checker tests (the SRDF's, else all but links
// joined by a joint or touching at zero: an arm link and a link it moves
// against) fall short of 5 cm apart, with every arm link's origin within
// --radius of the base's axis and under --height, and the tool ahead of the
// base (x >= 0.1 m, |y| <= 0.15 m). A rest in a narrow passage makes
// RRTConnect fail from it (docs/robot-format.md). Prints the given rest's
// score and nearest pair, then the best found as robot-file lines.
//
//   rest_pose_search ROBOT.yaml SHARE [--restarts 300] [--radius 0.3] [--height 1.65] [--seed 1]
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "objsearch/geometry/collision.hpp"
#include "objsearch/robot/robot_file.hpp"

using namespace objsearch;
using geometry::Pose;

namespace {

struct Pair {
  int a, b;
};

struct Search {
  const robot::RobotModel& robot;
  std::vector<std::vector<geometry::CollisionShape>> shapes;
  std::vector<Pair> pairs;
  double radius, height;
  mutable std::vector<Pose> poses;

  explicit Search(const robot::RobotModel& r, double radius_, double height_)
      : robot(r), radius(radius_), height(height_) {
    const auto& links = robot.links();
    for (const auto& l : links) {
      std::vector<geometry::CollisionShape> s;
      for (const auto& shape : l.shapes) s.emplace_back(shape);
      shapes.push_back(std::move(s));
    }
    std::vector<char> arm(links.size(), 0);
    for (int l : robot.arm_links()) arm[l] = 1;
    auto parent = [&](int l) {
      const int j = links[l].parent_joint;
      return j < 0 ? -1 : robot.joints()[j].parent_link;
    };
    std::vector<Pose> zero;
    robot.link_poses(Eigen::Vector3d::Zero(), robot.clamp(Eigen::VectorXd::Zero(robot.dof())), zero);
    const auto& disabled = robot.disabled_collisions();
    for (int a : robot.arm_links())
      for (int b = 0; b < static_cast<int>(links.size()); ++b) {
        if (a == b || shapes[a].empty() || shapes[b].empty() || (arm[b] && b < a)) continue;
        if (!robot.moves_relative(a, b)) continue;
        if (robot.srdf_decides(a, b)) {
          if (std::binary_search(disabled.begin(), disabled.end(), std::make_pair(std::min(a, b), std::max(a, b))))
            continue;
        } else if (parent(a) == b || parent(b) == a || distance(a, b, zero) <= 0.0) {
          continue;
        }
        pairs.push_back({a, b});
      }
  }

  double distance(int a, int b, const std::vector<Pose>& p) const {
    const auto& la = robot.links()[a];
    const auto& lb = robot.links()[b];
    double d = 1e9;
    for (std::size_t i = 0; i < shapes[a].size(); ++i)
      for (std::size_t j = 0; j < shapes[b].size(); ++j)
        d = std::min(d, geometry::shapes_distance(shapes[a][i], p[a] * la.shape_poses[i], shapes[b][j],
                                                  p[b] * lb.shape_poses[j]));
    return d;
  }

  /// The nearest pair and how far each arm link is outside the box.
  void report(const Eigen::VectorXd& q) const {
    robot.link_poses(Eigen::Vector3d::Zero(), q, poses);
    double d = 1e9;
    Pair worst{-1, -1};
    for (const Pair& p : pairs) {
      const double e = distance(p.a, p.b, poses);
      if (e < d) d = e, worst = p;
    }
    if (worst.a >= 0)
      std::printf("  nearest pair: %s - %s, %.4f m\n", robot.links()[worst.a].name.c_str(),
                  robot.links()[worst.b].name.c_str(), d);
    for (int l : robot.arm_links()) {
      const auto t = poses[l].translation();
      if (t.head<2>().norm() > radius || t.z() > height)
        std::printf("  %s outside the box: r %.3f m, z %.3f m\n", robot.links()[l].name.c_str(), t.head<2>().norm(),
                    t.z());
    }
    const auto tool = poses[robot.tool_link()].translation();
    std::printf("  tool at (%.3f, %.3f, %.3f)\n", tool.x(), tool.y(), tool.z());
  }

  /// Minus the pairs' summed shortfall from `cap` and the box's penalties.
  double score(const Eigen::VectorXd& q, double cap = 0.05) const {
    robot.link_poses(Eigen::Vector3d::Zero(), q, poses);
    double penalty = 0.0;
    for (int l : robot.arm_links()) {
      const auto t = poses[l].translation();
      penalty += std::max(0.0, t.head<2>().norm() - radius) + std::max(0.0, t.z() - height);
    }
    const auto tool = poses[robot.tool_link()].translation();
    penalty += std::max(0.0, 0.1 - tool.x()) + std::max(0.0, std::abs(tool.y()) - 0.15);
    // Every pair's shortfall from cap, not only the nearest: a pair a
    // joint holds close (a wrist's parts) would tie every pose at its distance.
    double shortfall = 0.0;
    for (const Pair& p : pairs) shortfall += std::max(0.0, cap - distance(p.a, p.b, poses));
    return -shortfall - 10.0 * penalty;
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s ROBOT.yaml SHARE [--restarts N] [--radius R] [--height H] [--seed S]\n", argv[0]);
    return 2;
  }
  int restarts = 300;
  double radius = 0.3, height = 1.65;
  unsigned seed = 1;
  for (int i = 3; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--restarts")) restarts = std::stoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--radius")) radius = std::stod(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--height")) height = std::stod(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--seed")) seed = static_cast<unsigned>(std::stoul(argv[i + 1]));
  }
  const robot::RobotModel robot = robot::load_robot(robot::read_robot_file(argv[1], {argv[2]}));
  const Search search(robot, radius, height);
  const Eigen::VectorXd lo = robot.lower(), hi = robot.upper(), rest = robot.rest();
  // Joints held at rest: the torso (prismatic) and any outside the window.
  std::vector<int> free_joints;
  for (int i = 0; i < robot.dof(); ++i)
    if (robot.joints()[robot.arm_joints()[i]].type != robot::JointType::Prismatic) free_joints.push_back(i);
  std::printf("%zu checked pairs; given rest: score %.4f m\n", search.pairs.size(), search.score(rest));
  search.report(rest);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd best = rest;
  double best_score = search.score(rest);
  for (int r = 0; r < restarts; ++r) {
    Eigen::VectorXd q = rest;
    // Within one turn of zero: every pose of a joint that turns past a circle.
    for (int i : free_joints) q[i] = std::max(lo[i], -M_PI) + u(rng) * (std::min(hi[i], M_PI) - std::max(lo[i], -M_PI));
    double s = search.score(q);
    for (double step = 0.4; step > 0.005; step *= 0.5)
      for (int round = 0; round < 40; ++round) {
        bool better = false;
        for (int i : free_joints)
          for (double sign : {1.0, -1.0}) {
            Eigen::VectorXd c = q;
            c[i] = std::min(hi[i], std::max(lo[i], c[i] + sign * step));
            const double cs = search.score(c);
            if (cs > s) q = c, s = cs, better = true;
          }
        if (!better) break;
      }
    if (s > best_score) {
      best = q, best_score = s;
      std::printf("restart %d: score %.4f\n", r, s);
      std::fflush(stdout);
    }
  }
  std::vector<Pose> p;
  robot.link_poses(Eigen::Vector3d::Zero(), best, p);
  const auto tool = p[robot.tool_link()].translation();
  std::printf("best: score %.4f m (again %.4f), tool at (%.3f, %.3f, %.3f)\n", best_score, search.score(best),
              tool.x(), tool.y(), tool.z());
  search.report(best);
  for (int i = 0; i < robot.dof(); ++i)
    std::printf("    %s: %.4f\n", robot.joints()[robot.arm_joints()[i]].name.c_str(), best[i]);
  return 0;
}
