#include "objsearch/motion/arm_motion.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "objsearch/error.hpp"
#include "ompl_support.hpp"

namespace objsearch::motion {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using geometry::Pose;
using geometry::Vec3;
using Clock = std::chrono::steady_clock;

constexpr double kHalfPi = 1.57079632679489661923;
/// RRTConnect's step in joint space (rad, Euclidean). OMPL's default (a
/// fifth of the space's diagonal, 2.9 rad for this arm) makes most steps
/// fail near a table after long certified checks; shorter steps are cheaper
/// to check and fail less.
constexpr double kArmRange = 0.6;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Collision checks of arm configurations for one base pose: each arm link
/// against the static world, against the robot's links the arm does not
/// move (fixed for this base), and against the other arm links. A "check"
/// is one of those pairs with its own clearance and displacement bound.
class ArmChecker {
 public:
  /// With `carried`: the object held in the tool frame at `carried_in_tool`
  /// is one more arm body, checked against the static world only.
  ArmChecker(const robot::RobotModel& robot, const StaticWorld& world, const Eigen::Vector3d& base,
             double resolution, const geometry::Shape* carried = nullptr,
             const Pose& carried_in_tool = Pose::Identity())
      : robot_(robot), world_(world), base_(base), resolution_(resolution) {
    const auto& links = robot.links();
    std::vector<char> moves(links.size(), 0);
    for (int l : robot.arm_links()) moves[l] = 1;
    for (int l : robot.arm_links())
      if (!links[l].shapes.empty()) arm_.push_back(make_body(l));
    for (int l = 0; l < static_cast<int>(links.size()); ++l)
      if (!moves[l] && !links[l].shapes.empty()) fixed_.push_back(make_body(l));
    // Fixed links stay where the rest configuration puts them.
    robot.link_poses(base, robot.rest(), poses_);
    for (auto& f : fixed_)
      for (std::size_t s = 0; s < f.shapes.size(); ++s) f.world.push_back(poses_[f.link] * f.in_link[s]);

    // Self pairs worth checking: not joined by a joint, not touching at
    // rest nor at zero (those touch by design: a mount, a wrist's parts).
    std::vector<std::vector<Pose>> at;
    for (const Eigen::VectorXd& q : {robot.rest(), robot.clamp(Eigen::VectorXd::Zero(robot.dof()))}) {
      std::vector<Pose> p;
      robot.link_poses(Eigen::Vector3d::Zero(), q, p);
      at.push_back(std::move(p));
    }
    auto touching = [&](const Body& a, const Body& b) {
      for (const auto& p : at)
        for (std::size_t i = 0; i < a.shapes.size(); ++i)
          for (std::size_t j = 0; j < b.shapes.size(); ++j)
            if (geometry::shapes_meet(a.shapes[i], p[a.link] * a.in_link[i], b.shapes[j], p[b.link] * b.in_link[j]))
              return true;
      return false;
    };
    auto parent = [&](int l) {
      const int j = l < 0 ? -1 : links[l].parent_joint;
      return j < 0 ? -1 : robot.joints()[j].parent_link;
    };
    auto joined = [&](int a, int b) { return parent(a) == b || parent(b) == a; };
    // Two arm links one link apart overlap near the joint between them as
    // the joint turns (the forearm's end and the second wrist link: the
    // links of a real arm are modelled with that overlap too), so they are
    // skipped like joined ones; the joint limits keep them apart.
    auto near = [&](int a, int b) { return joined(a, b) || parent(parent(a)) == b || parent(parent(b)) == a; };
    // Where the SRDF decides (both links are ones it describes), exactly
    // its disabled pairs are skipped; elsewhere the guess above decides.
    const auto& disabled = robot.disabled_collisions();
    auto srdf_skips = [&](int a, int b) {
      return std::binary_search(disabled.begin(), disabled.end(), std::make_pair(std::min(a, b), std::max(a, b)));
    };
    for (int i = 0; i < static_cast<int>(arm_.size()); ++i) {
      checks_.push_back({Check::World, i, -1});
      for (int f = 0; f < static_cast<int>(fixed_.size()); ++f) {
        const int a = arm_[i].link, b = fixed_[f].link;
        if (robot.srdf_decides(a, b) ? !srdf_skips(a, b) : !joined(a, b) && !touching(arm_[i], fixed_[f]))
          checks_.push_back({Check::Fixed, i, f});
      }
      for (int j = i + 1; j < static_cast<int>(arm_.size()); ++j) {
        const int a = arm_[i].link, b = arm_[j].link;
        // Carried together (a torso lifting an arm and the head): their
        // distance never changes, so nothing to check.
        if (!robot.moves_relative(a, b)) continue;
        if (robot.srdf_decides(a, b) ? !srdf_skips(a, b) : !near(a, b) && !touching(arm_[i], arm_[j]))
          checks_.push_back({Check::Arm, i, j});
      }
    }
    if (carried) {
      Body b;
      b.link = robot.tool_link();
      b.add(*carried, carried_in_tool);
      // Its farthest point from the tool frame's origin widens the tool's ball.
      const geometry::Aabb box = carried->local_bounds();
      b.extra_radius = carried_in_tool.translation().norm() + 0.5 * (box.hi - box.lo).norm();
      checks_.push_back({Check::World, static_cast<int>(arm_.size()), -1});
      arm_.push_back(std::move(b));
    }
  }

  std::size_t states_checked = 0;

  /// Is the configuration free (touching counts as a collision)?
  bool state_free(const Eigen::VectorXd& q) {
    place(q);
    for (const Check& c : checks_)
      if (meets(c)) return false;
    return true;
  }

  /// Certified straight move a -> b (see arm_motion_valid).
  bool segment_free(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    const Eigen::VectorXd dq = b - a;
    // Standing still: the state itself (the certified rule below needs a
    // positive bound to clear anything).
    if (dq.cwiseAbs().maxCoeff() == 0.0) return state_free(a);
    std::vector<double> bound(arm_.size());
    for (std::size_t i = 0; i < arm_.size(); ++i) bound[i] = robot_.displacement_bound(arm_[i].link, dq, arm_[i].extra_radius);
    std::vector<double> full(checks_.size());
    std::vector<int> active(checks_.size());
    for (std::size_t k = 0; k < checks_.size(); ++k) {
      const Check& c = checks_[k];
      full[k] = bound[c.a] + (c.kind == Check::Arm ? bound[c.b] : 0.0);
      active[k] = static_cast<int>(k);
    }
    // A quick rejection first: plain collision tests, coarse to fine, at
    // points where no link moves more than kCoarse between them. Most
    // motions RRTConnect tries near obstacles fail here, at a fraction of
    // the certified test's cost.
    constexpr double kCoarse = 0.03;  // m
    const double worst = *std::max_element(bound.begin(), bound.end());
    const auto n = static_cast<std::size_t>(std::ceil(worst / kCoarse));
    if (!state_free(b)) return false;
    if (n >= 2) {
      std::size_t top = 1;
      while (top * 2 < n) top *= 2;
      for (std::size_t stride = top; stride >= 1; stride /= 2)
        for (std::size_t i = stride; i < n; i += stride) {
          if (stride != top && (i / stride) % 2 == 0) continue;  // checked at a coarser stride
          if (!state_free(a + dq * (static_cast<double>(i) / static_cast<double>(n)))) return false;
        }
    }
    std::vector<double> ca(checks_.size()), cb(checks_.size());
    if (!clearances(a, active, full, ca) || !clearances(b, active, full, cb)) return false;
    return piece_free(a, dq, 0.0, 1.0, ca, cb, full, active);
  }

 private:
  struct Body {
    int link = -1;
    double extra_radius = 0.0;  ///< a carried object: its farthest point from the link's origin
    std::vector<geometry::CollisionShape> shapes;
    std::vector<Pose> in_link, world;  // world: for fixed links; for arm links, refreshed by place()
    std::vector<Vec3> centre;          // each shape's ball: centre in the shape's frame, radius
    std::vector<double> radius;
    void add(const geometry::Shape& shape, const Pose& pose) {
      shapes.emplace_back(shape);
      in_link.push_back(pose);
      const geometry::Aabb box = shape.local_bounds();
      centre.push_back(0.5 * (box.lo + box.hi));
      radius.push_back(0.5 * (box.hi - box.lo).norm());
    }
  };
  static constexpr double kMinBelow = 1e-4;  // m
  static constexpr double kAnyGap = std::numeric_limits<double>::min();  // bounds_gap: stop at any separation
  struct Check {
    enum Kind { World, Fixed, Arm } kind;
    int a, b;  // arm body; fixed body or second arm body
  };

  Body make_body(int l) const {
    Body b;
    b.link = l;
    const auto& link = robot_.links()[l];
    for (std::size_t s = 0; s < link.shapes.size(); ++s) b.add(link.shapes[s], link.shape_poses[s]);
    return b;
  }

  void place(const Eigen::VectorXd& q) {
    ++states_checked;
    robot_.link_poses(base_, q, poses_);
    for (auto& a : arm_) {
      a.world.resize(a.shapes.size());
      for (std::size_t s = 0; s < a.shapes.size(); ++s) a.world[s] = poses_[a.link] * a.in_link[s];
    }
  }

  bool meets(const Check& c) const {
    // Balls apart (each holds its link's geometry): nothing to test.
    if (c.kind != Check::World && clearance_bound(c) > 0.0) return false;
    const Body& a = arm_[c.a];
    for (std::size_t i = 0; i < a.shapes.size(); ++i) {
      if (c.kind == Check::World) {
        if (world_.collides(a.shapes[i], a.world[i])) return true;
        continue;
      }
      const Body& b = c.kind == Check::Fixed ? fixed_[c.b] : arm_[c.b];
      const Vec3 ca = a.world[i] * a.centre[i];
      for (std::size_t j = 0; j < b.shapes.size(); ++j) {
        // Cheapest first: the shapes' balls, their turned boxes, then FCL.
        if ((b.world[j] * b.centre[j] - ca).norm() > a.radius[i] + b.radius[j]) continue;
        if (geometry::bounds_gap(a.shapes[i].local_bounds(), a.world[i], b.shapes[j].local_bounds(), b.world[j],
                                 kAnyGap) > 0.0)
          continue;
        if (geometry::shapes_meet(a.shapes[i], a.world[i], b.shapes[j], b.world[j])) return true;
      }
    }
    return false;
  }

  /// The check's clearance when it is under `below`, else some value in
  /// [below, clearance]: shapes whose balls or turned boxes (bounds_gap)
  /// are farther apart than the answer so far are not measured.
  double clearance(const Check& c, double below) const {
    const Body& a = arm_[c.a];
    double d = below;
    for (std::size_t i = 0; i < a.shapes.size() && d > 0; ++i) {
      if (c.kind == Check::World) {
        d = std::min(d, world_.distance(a.shapes[i], a.world[i], d));
        continue;
      }
      const Body& b = c.kind == Check::Fixed ? fixed_[c.b] : arm_[c.b];
      const Vec3 ca = a.world[i] * a.centre[i];
      for (std::size_t j = 0; j < b.shapes.size() && d > 0; ++j) {
        if ((b.world[j] * b.centre[j] - ca).norm() - a.radius[i] - b.radius[j] >= d) continue;
        if (geometry::bounds_gap(a.shapes[i].local_bounds(), a.world[i], b.shapes[j].local_bounds(), b.world[j], d) >= d)
          continue;
        d = std::min(d, geometry::shapes_distance(a.shapes[i], a.world[i], b.shapes[j], b.world[j]));
      }
    }
    return d;
  }

  /// A cheap lower bound on a check's clearance: between the links' balls
  /// (RobotLink::radius about the link origin), or from the arm link's
  /// ball's bounds to the static parts' bounds.
  double clearance_bound(const Check& c) const {
    const Body& a = arm_[c.a];
    // A carried object's body is the object: its ball reaches extra_radius.
    const double ra = robot_.links()[a.link].radius + a.extra_radius;
    const Vec3 pa = poses_[a.link].translation();
    if (c.kind == Check::World) {
      geometry::Aabb box;
      box.lo = pa - Vec3::Constant(ra);
      box.hi = pa + Vec3::Constant(ra);
      return world_.distance_bound(box);
    }
    const Body& b = c.kind == Check::Fixed ? fixed_[c.b] : arm_[c.b];
    return std::max(0.0, (poses_[b.link].translation() - pa).norm() - ra - robot_.links()[b.link].radius);
  }

  /// Clearances of the active checks at q into out[k]; false when one is 0.
  /// A check whose cheap bound already reaches needed[k] (enough to clear
  /// the pieces this configuration ends, whatever the other end) keeps the
  /// bound; the others get the exact distance.
  bool clearances(const Eigen::VectorXd& q, const std::vector<int>& active, const std::vector<double>& needed,
                  std::vector<double>& out) {
    place(q);
    for (int k : active) {
      // A zero bound proves nothing, even where nothing moves (needed 0):
      // the configuration itself must still be clear.
      const double bound = clearance_bound(checks_[k]);
      // Only `needed` is wanted of a clearance (kMinBelow: a configuration
      // with nothing moving must still be shown clear, by a margin above
      // FCL's error).
      out[k] = bound > 0.0 && bound >= needed[k] ? bound : clearance(checks_[k], std::max(needed[k], kMinBelow));
      if (out[k] <= 0.0) return false;
    }
    return true;
  }

  /// The piece t in [t0, t1] of a + t dq, with clearances ca at t0 and cb at
  /// t1 of the checks in `active`. A check is cleared on the piece when
  /// ca + cb covers its bound over the piece (every point of the piece is
  /// within reach of one end's clearance ball); the rest are halved.
  bool piece_free(const Eigen::VectorXd& a, const Eigen::VectorXd& dq, double t0, double t1,
                  const std::vector<double>& ca, const std::vector<double>& cb, const std::vector<double>& full,
                  const std::vector<int>& active) {
    // FCL's distances are good to about 1e-6 m; keep a margin above that.
    constexpr double kDistanceSlack = 1e-5;
    std::vector<int> left;
    double worst = 0.0;
    for (int k : active) {
      const double b = full[k] * (t1 - t0);
      if (ca[k] + cb[k] - 2 * kDistanceSlack >= b) continue;
      left.push_back(k);
      worst = std::max(worst, b);
    }
    if (left.empty()) return true;
    if (worst <= resolution_) return false;  // closer than the resolution: a contact
    const double tm = 0.5 * (t0 + t1);
    std::vector<double> cm(full.size()), needed(full.size());
    for (int k : left) needed[k] = full[k] * (tm - t0);  // a half's bound
    if (!clearances(a + tm * dq, left, needed, cm)) return false;
    return piece_free(a, dq, t0, tm, ca, cm, full, left) && piece_free(a, dq, tm, t1, cm, cb, full, left);
  }

  const robot::RobotModel& robot_;
  const StaticWorld& world_;
  Eigen::Vector3d base_;
  double resolution_;
  std::vector<Body> arm_, fixed_;
  std::vector<Check> checks_;
  std::vector<Pose> poses_;
};

Eigen::VectorXd to_vector(const ob::State* s, int n) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return Eigen::Map<const Eigen::VectorXd>(v->values, n);
}

class ArmMotionValidator : public ob::MotionValidator {
 public:
  ArmMotionValidator(const ob::SpaceInformationPtr& si, ArmChecker& checker, int dof)
      : MotionValidator(si), checker_(checker), dof_(dof) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = checker_.segment_free(to_vector(s1, dof_), to_vector(s2, dof_));
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  // Not used by RRTConnect nor by the simplifier steps we run: answers with
  // the start only, which is always a valid (if poor) "last valid state".
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last) const override {
    if (checkMotion(s1, s2)) return true;
    if (last.first) si_->copyState(last.first, s1);
    last.second = 0.0;
    return false;
  }

 private:
  ArmChecker& checker_;
  int dof_;
};

/// rest -> goal: straight when valid, else RRTConnect and simplification.
/// Empty when no path is found within plan_iterations.
JointPath plan_arm(const robot::RobotModel& robot, ArmChecker& checker, const Eigen::VectorXd& start,
                   const Eigen::VectorXd& goal, const PickOptions& options, std::uint64_t seed,
                   const RunContext& ctx, PickStats& stats) {
  if (checker.segment_free(start, goal)) {
    ++stats.straight;
    return {start, goal};
  }
  ++stats.planned;
  const auto t0 = Clock::now();
  const int n = robot.dof();
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  Eigen::VectorXd lo = robot.lower(), hi = robot.upper();
  // A joint that turns past a circle: one turn either side of the way from
  // start to goal holds every pose of it once, and RRTConnect's samples do
  // not spread over the copies (a UR5's +-2 pi joints: 2^5 the volume).
  for (int i = 0; i < n; ++i)
    if (robot.turns_past_circle(i)) {
      lo[i] = std::max(lo[i], std::min(start[i], goal[i]) - M_PI);
      hi[i] = std::min(hi[i], std::max(start[i], goal[i]) + M_PI);
    }
  for (int i = 0; i < n; ++i) bounds.setLow(i, lo[i]), bounds.setHigh(i, hi[i]);
  space->setBounds(bounds);
  detail::seed_samplers(*space, stream_seed(seed, 0));
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&checker, n](const ob::State* s) { return checker.state_free(to_vector(s, n)); });
  si->setMotionValidator(std::make_shared<ArmMotionValidator>(si, checker, n));
  si->setup();
  ob::ScopedState<ob::RealVectorStateSpace> s(space), g(space);
  for (int i = 0; i < n; ++i) s[i] = start[i], g[i] = goal[i];
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g);
  og::RRTConnect planner(si);
  planner.setProblemDefinition(pdef);
  planner.setNearestNeighbors<ompl::NearestNeighborsLinear>();  // see ompl_support.hpp
  planner.setRange(kArmRange);
  JointPath out;
  detail::BoundedQuery query(options.plan_iterations, options.plan_safety_time, ctx);
  const bool solved = planner.solve(query.condition()) == ob::PlannerStatus::EXACT_SOLUTION;
  if (query.safety_tripped())
    throw Error("plan_picks: an OMPL arm query ran past the safety limit of " + std::to_string(options.plan_safety_time) +
                " s before its " + std::to_string(options.plan_iterations) +
                " iterations (a result cut by the clock would depend on the machine): raise plan_safety_time");
  if (solved) {
    og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
    detail::SeededSimplifier simplifier(si, stream_seed(seed, 1));
    // Short-cuts are certified motion checks, the bulk of a query's cost:
    // 10 tries a round, 2 rounds (100 x 5 rounds took 5x longer for paths
    // within a few percent of the same time).
    detail::simplify_fixed(simplifier, path, 10, 5, 2);
    for (const ob::State* st : path.getStates()) out.push_back(to_vector(st, n));
    out.front() = start;  // exact ends (the simplifier keeps them; no round trip through doubles' copies)
    out.back() = goal;
  } else {
    ctx.throw_if_stopped("pick motions");
    ++stats.plan_failed;
  }
  stats.seconds_ompl += seconds_since(t0);
  return out;
}

/// The rest configuration with a torso lift in the arm chain moved so that
/// the next joint above it (the shoulder) stands kShoulderAbove over the
/// grasp height: a seed from which IK reaches low and high shelves with the
/// forearm near horizontal. Without such a torso: rest.
Eigen::VectorXd torso_seed(const robot::RobotModel& robot, const Eigen::VectorXd& rest, double grasp_z) {
  constexpr double kShoulderAbove = 0.3;  // m
  const int torso = robot.torso_joint();
  Eigen::VectorXd q = rest;
  const auto& arm = robot.arm_joints();
  const auto it = std::find(arm.begin(), arm.end(), torso);
  if (torso < 0 || it == arm.end() || it + 1 == arm.end()) return q;
  const int index = static_cast<int>(it - arm.begin());
  std::vector<Pose> poses;
  robot.link_poses(Eigen::Vector3d::Zero(), rest, poses);
  const robot::RobotJoint& shoulder = robot.joints()[*(it + 1)];
  const double shoulder_z = (poses[shoulder.parent_link] * shoulder.origin).translation().z();
  const robot::RobotJoint& t = robot.joints()[torso];
  const double up = ((poses[t.parent_link] * t.origin).linear() * t.axis).z();
  if (std::abs(up) < 1e-6) return q;
  q[index] = std::clamp(rest[index] + (grasp_z + kShoulderAbove - shoulder_z) / up, t.lower, t.upper);
  return q;
}

void check_options(const PickOptions& o) {
  if (!(o.joint_speed > 0) || !(o.prismatic_speed > 0)) throw Error("plan_picks: joint speeds must be positive");
  if (o.grasp_yaws < 0) throw Error("plan_picks: grasp_yaws must be >= 0");
  if (!(o.grasp_yaw_spread >= 0)) throw Error("plan_picks: grasp_yaw_spread must be >= 0");
  if (!(o.pregrasp_distance >= 0)) throw Error("plan_picks: pregrasp_distance must be >= 0");
  if (o.max_grasps < 1) throw Error("plan_picks: max_grasps must be >= 1");
  if (o.plan_iterations < 1) throw Error("plan_picks: plan_iterations must be >= 1");
  if (!(o.plan_safety_time > 0)) throw Error("plan_picks: plan_safety_time must be positive");
  if (!(o.check_resolution > 0)) throw Error("plan_picks: check_resolution must be positive");
  if (!(o.support_clearance >= 0) || !(o.edge_depth >= 0) || !(o.edge_grasp_max_height >= 0))
    throw Error("plan_picks: support_clearance, edge_depth and edge_grasp_max_height must be >= 0");
  for (double p : o.edge_pitches)
    if (!(p >= 0 && p < kHalfPi)) throw Error("plan_picks: edge_pitches must be in [0, pi/2)");
}

}  // namespace

const char* to_string(PickFailure failure) {
  switch (failure) {
    case PickFailure::none: return "none";
    case PickFailure::rest_collides: return "rest pose collides";
    case PickFailure::too_wide: return "wider than the gripper opens";
    case PickFailure::no_ik: return "no IK solution";
    case PickFailure::no_free_grasp: return "no collision-free grasp";
    case PickFailure::no_motion: return "no motion found";
    case PickFailure::carried_collides: return "carried object meets the furniture";
  }
  return "?";
}

double path_time(const JointPath& path, const Eigen::VectorXd& speeds) {
  if (!((speeds.array() > 0).all())) throw Error("path_time: every joint speed must be positive");
  double t = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (path[i].size() != path[i - 1].size() || path[i].size() != speeds.size())
      throw Error("path_time: waypoint " + std::to_string(i) + " has " + std::to_string(path[i].size()) +
                  " joints, the one before " + std::to_string(path[i - 1].size()) + ", speeds " +
                  std::to_string(speeds.size()));
    t += ((path[i] - path[i - 1]).cwiseAbs().array() / speeds.array()).maxCoeff();
  }
  return t;
}

Eigen::VectorXd arm_speeds(const robot::RobotModel& robot, const PickOptions& options) {
  Eigen::VectorXd v(robot.dof());
  for (int i = 0; i < robot.dof(); ++i)
    v[i] = robot.joints()[robot.arm_joints()[i]].type == robot::JointType::Prismatic ? options.prismatic_speed
                                                                                      : options.joint_speed;
  return v;
}

double path_time(const JointPath& path, double joint_speed) {
  if (!(joint_speed > 0)) throw Error("path_time: joint_speed must be positive");
  return path_time(path, Eigen::VectorXd::Constant(path.empty() ? 0 : path.front().size(), joint_speed));
}

bool arm_motion_valid(const robot::RobotModel& robot, const StaticWorld& world, const Eigen::Vector3d& base,
                      const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution) {
  if (a.size() != robot.dof() || b.size() != robot.dof())
    throw Error("arm_motion_valid: configurations need " + std::to_string(robot.dof()) + " joints");
  if (!(resolution > 0)) throw Error("arm_motion_valid: resolution must be positive");
  ArmChecker checker(robot, world, base, resolution);
  return checker.segment_free(a, b);
}

namespace {

/// What every grasp of one object shares: where it is, which way the robot
/// faces it, the tool frame's axes, and the side grasps' yaw offsets.
struct GraspGeometry {
  Vec3 centre;
  double facing, top_z, bottom_z, object_yaw;
  Eigen::Matrix3d tool_axes;
  std::vector<double> offsets;  ///< evenly over the spread, facing first
  std::vector<double> square;   ///< square to the object's faces, within the spread

  GraspGeometry(const Eigen::Vector3d& base, const geometry::Shape& object, const geometry::Pose& object_pose,
                const PickOptions& options, const Vec3& approach_axis, const Vec3& closing_axis) {
    const geometry::Aabb local = object.local_bounds();
    centre = object_pose * (0.5 * (local.lo + local.hi));
    facing = std::atan2(centre.y() - base.y(), centre.x() - base.x());
    const geometry::Aabb world = geometry::transformed_bounds(local, object_pose);
    top_z = world.hi.z();
    bottom_z = world.lo.z();
    // The grasp's rotation maps the tool's approach and closing axes onto
    // the world's.
    tool_axes.col(0) = closing_axis.cross(approach_axis);
    tool_axes.col(1) = closing_axis;
    tool_axes.col(2) = approach_axis;
    // The likeliest first: plan_picks keeps the earlier of two equally fast.
    for (int k = 0; k < options.grasp_yaws; ++k)
      offsets.push_back(options.grasp_yaws == 1 ? 0.0
                                                : options.grasp_yaw_spread * (2.0 * k / (options.grasp_yaws - 1) - 1.0));
    std::stable_sort(offsets.begin(), offsets.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
    // A long box fits the fingers only across its narrow side.
    const Vec3 ox = object_pose.linear().col(0);
    object_yaw = std::atan2(ox.y(), ox.x());
    for (int k = 0; k < 4; ++k) {
      const double off = std::remainder(object_yaw + k * kHalfPi - facing, 2 * M_PI);
      const bool repeated =
          std::any_of(offsets.begin(), offsets.end(), [&](double o) { return std::abs(o - off) < 1e-3; });
      if (std::abs(off) <= options.grasp_yaw_spread + 1e-9 && !repeated) square.push_back(off);
    }
    std::stable_sort(square.begin(), square.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  }

  GraspPose grasp(const Vec3& approach, const Vec3& across, bool top, double z, double pitch,
                  const PickOptions& options) const {
    GraspPose g;
    Eigen::Matrix3d world_axes;
    world_axes.col(0) = across.cross(approach);
    world_axes.col(1) = across;
    world_axes.col(2) = approach;
    g.tool.linear() = world_axes * tool_axes.transpose();
    g.tool.translation() = Vec3(centre.x(), centre.y(), z);
    g.pregrasp = g.tool;
    g.pregrasp.translation() -= options.pregrasp_distance * approach;
    g.top = top;
    g.pitch = pitch;
    return g;
  }

  /// A side grasp from `offset` off facing, its approach pitched down.
  GraspPose side(double offset, double z, double pitch, const PickOptions& options) const {
    const double yaw = facing + offset;
    const Vec3 approach(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch), -std::sin(pitch));
    return grasp(approach, Vec3(-std::sin(yaw), std::cos(yaw), 0), false, z, pitch, options);
  }
};

/// Those of `all` whose fingers open wider than the object across them.
std::vector<GraspPose> fitting(const robot::RobotModel& robot, std::vector<GraspPose> all,
                               const geometry::Shape& object, const geometry::Pose& object_pose,
                               const PickOptions& options) {
  const double opening = robot.gripper_opening();
  if (!(opening > 0)) return all;
  std::vector<GraspPose> out;
  for (const GraspPose& g : all) {
    const Vec3 across = g.tool.linear() * robot.closing_axis();
    const double width = object.width_along(object_pose.linear().transpose() * across);
    if (width <= opening - options.finger_clearance) out.push_back(g);
  }
  return out;
}

}  // namespace

std::vector<GraspPose> grasp_poses(const Eigen::Vector3d& base, const geometry::Shape& object,
                                   const geometry::Pose& object_pose, const PickOptions& options,
                                   const Vec3& approach_axis, const Vec3& closing_axis, double hand_reach) {
  const GraspGeometry at(base, object, object_pose, options, approach_axis, closing_axis);
  const Vec3& centre = at.centre;
  // A side grasp's height near the top: a low or flat object is grasped
  // high, where the wrist clears its support.
  const double high_z = at.top_z - options.grasp_top_margin;
  const bool high = high_z > centre.z() + 1e-3;
  std::vector<GraspPose> out;
  for (double offset : at.offsets) out.push_back(at.side(offset, centre.z(), 0.0, options));
  if (high)
    for (double offset : at.offsets) out.push_back(at.side(offset, high_z, 0.0, options));
  for (double offset : at.square) {
    out.push_back(at.side(offset, centre.z(), 0.0, options));
    if (high) out.push_back(at.side(offset, high_z, 0.0, options));
  }
  // From above: the fingertips stay over the support.
  const double top_z = std::max({centre.z(), high_z, at.bottom_z + hand_reach + options.support_clearance});
  if (options.top_grasps && top_z < at.top_z) {
    std::vector<double> yaws{at.facing, at.facing + kHalfPi};
    for (double yaw : {at.object_yaw, at.object_yaw + kHalfPi}) {
      const bool repeated = std::any_of(yaws.begin(), yaws.end(), [&](double y) {
        return std::abs(std::remainder(y - yaw, M_PI)) < 1e-3;
      });
      if (!repeated) yaws.push_back(yaw);
    }
    for (double yaw : yaws)
      out.push_back(at.grasp(Vec3(0, 0, -1), Vec3(-std::sin(yaw), std::cos(yaw), 0), true, top_z, 0.0, options));
  }
  return out;
}

std::vector<GraspPose> edge_grasp_poses(const Eigen::Vector3d& base, const geometry::Shape& object,
                                        const geometry::Pose& object_pose, const PickOptions& options,
                                        const Vec3& approach_axis, const Vec3& closing_axis) {
  const GraspGeometry at(base, object, object_pose, options, approach_axis, closing_axis);
  std::vector<GraspPose> out;
  const double z = at.top_z - options.edge_depth;
  if (at.top_z - at.bottom_z > options.edge_grasp_max_height || !(z > at.bottom_z)) return out;
  for (double pitch : options.edge_pitches) {
    for (double offset : at.offsets) out.push_back(at.side(offset, z, pitch, options));
    for (double offset : at.square) out.push_back(at.side(offset, z, pitch, options));
  }
  return out;
}

std::vector<GraspPose> grasp_poses(const robot::RobotModel& robot, const Eigen::Vector3d& base,
                                   const geometry::Shape& object, const geometry::Pose& object_pose,
                                   const PickOptions& options) {
  return fitting(robot,
                 grasp_poses(base, object, object_pose, options, robot.approach_axis(), robot.closing_axis(),
                             robot.hand_reach()),
                 object, object_pose, options);
}

std::vector<GraspPose> edge_grasp_poses(const robot::RobotModel& robot, const Eigen::Vector3d& base,
                                        const geometry::Shape& object, const geometry::Pose& object_pose,
                                        const PickOptions& options) {
  return fitting(robot,
                 edge_grasp_poses(base, object, object_pose, options, robot.approach_axis(), robot.closing_axis()),
                 object, object_pose, options);
}

namespace {

struct Candidate {
  std::size_t index;
  Eigen::VectorXd pre, grasp;
  double bound;  // time of the straight joint path rest -> pre -> grasp
};

/// The grasps with collision-free pre-grasp and grasp configurations and a
/// valid straight move between them, in grasp order; stops after
/// `max_found` (0: all). Collision-aware IK: a solution that meets the
/// world or the robot sends the solver to its next restart (another
/// branch), so a grasp fails only when no branch tried is free.
std::vector<Candidate> free_grasps(const robot::RobotModel& robot, ArmChecker& checker, const Eigen::Vector3d& base,
                                   const std::vector<GraspPose>& grasps, std::size_t first_index,
                                   const PickOptions& options, const Eigen::VectorXd& speeds, std::uint64_t seed,
                                   std::size_t max_found, PickStats& stats) {
  std::vector<Candidate> out;
  const Pose to_arm = robot.arm_base_pose(base).inverse();
  const Eigen::VectorXd& rest = robot.rest();
  const auto free = [&checker](const Eigen::VectorXd& q) { return checker.state_free(q); };
  if (!checker.state_free(rest)) return out;
  // Beyond the arm's reach IK cannot converge: such a grasp skips its restarts.
  const double reach = robot.arm_reach() + options.ik.position_tolerance;
  for (std::size_t k = 0; k < grasps.size() && (max_found == 0 || out.size() < max_found); ++k) {
    const std::size_t i = first_index + k;  // seeds and OMPL streams per grasp
    ++stats.grasps;
    if ((to_arm * grasps[k].pregrasp).translation().norm() > reach ||
        (to_arm * grasps[k].tool).translation().norm() > reach)
      continue;
    const auto t0 = Clock::now();
    robot::IkStats ik_pre, ik_at;
    const Eigen::VectorXd start = torso_seed(robot, rest, grasps[k].pregrasp.translation().z());
    // A restart may land a whole turn from rest on a joint that turns past
    // a circle (a UR5's): the same pose, taken the short way.
    auto pre =
        robot::solve_ik(robot, to_arm * grasps[k].pregrasp, start, options.ik, stream_seed(seed, 2 * i), free, &ik_pre);
    if (pre) pre = robot.nearest_turn(*pre, rest);
    std::optional<Eigen::VectorXd> at;
    if (pre)
      at = robot::solve_ik(robot, to_arm * grasps[k].tool, *pre, options.ik, stream_seed(seed, 2 * i + 1), free, &ik_at);
    if (at) at = robot.nearest_turn(*at, *pre);
    stats.seconds_ik += seconds_since(t0);
    if (ik_pre.converged > 0 && (!pre || ik_at.converged > 0)) ++stats.ik_found;
    if (!pre || !at || !checker.segment_free(*pre, *at)) continue;
    ++stats.ik_solved;
    out.push_back({i, *pre, *at, path_time({rest, *pre, *at}, speeds)});
  }
  return out;
}

/// The free ordinary grasps; when there are none, the free edge grasps
/// (a flat object whose support the wrist meets).
std::vector<Candidate> grasp_candidates(const robot::RobotModel& robot, ArmChecker& checker,
                                        const Eigen::Vector3d& base, const geometry::Shape& object,
                                        const geometry::Pose& object_pose, const PickOptions& options,
                                        const Eigen::VectorXd& speeds, std::uint64_t seed, std::size_t max_found,
                                        PickStats& stats) {
  const std::vector<GraspPose> ordinary = grasp_poses(robot, base, object, object_pose, options);
  std::vector<Candidate> out = free_grasps(robot, checker, base, ordinary, 0, options, speeds, seed, max_found, stats);
  if (out.empty())
    out = free_grasps(robot, checker, base, edge_grasp_poses(robot, base, object, object_pose, options),
                      ordinary.size(), options, speeds, seed, max_found, stats);
  return out;
}

/// A carried retreat without a search through the container's opening:
/// back out along the approach line (grasp, pre-grasp, then IK waypoints
/// kStep apart, up to as far again as the object is long plus kClearance)
/// until a straight move home is free; from the last waypoint reached,
/// else, home planned with a small budget. Every piece is checked with the
/// object; empty when none works (the caller then plans from the grasp).
JointPath pull_out(const robot::RobotModel& robot, ArmChecker& carrier, const Eigen::Vector3d& base,
                   const geometry::Shape& object, const Candidate& c, const PickOptions& options, std::uint64_t seed,
                   const RunContext& ctx, PickStats& stats) {
  constexpr double kClearance = 0.05;  // m beyond the object's own size
  constexpr double kStep = 0.04;       // m between waypoints on the line
  const Eigen::VectorXd& rest = robot.rest();
  const Pose at_pre = robot.tool_pose(base, c.pre);
  const Vec3 back = at_pre.translation() - robot.tool_pose(base, c.grasp).translation();
  if (back.norm() < 1e-9 || !carrier.segment_free(c.grasp, c.pre)) return {};
  const Vec3 out = back.normalized();
  const geometry::Aabb box = object.local_bounds();
  const double length = (box.hi - box.lo).norm() + kClearance;
  const int steps = static_cast<int>(std::ceil(length / kStep));
  const Pose to_arm = robot.arm_base_pose(base).inverse();
  const auto free = [&carrier](const Eigen::VectorXd& q) { return carrier.state_free(q); };
  // Each waypoint from the last one, without restarts: another IK branch
  // would swing the arm between them.
  robot::IkOptions local = options.ik;
  local.restarts = 0;
  JointPath path{c.grasp, c.pre};
  bool home = carrier.segment_free(c.pre, rest);
  const auto t0 = Clock::now();
  for (int k = 1; k <= steps && !home; ++k) {
    Pose target = at_pre;
    target.translation() += out * (length * k / steps);
    const auto q = robot::solve_ik(robot, to_arm * target, path.back(), local, stream_seed(seed, k), free);
    if (!q || !carrier.segment_free(path.back(), *q)) break;
    path.push_back(*q);
    home = carrier.segment_free(*q, rest);
  }
  stats.seconds_ik += seconds_since(t0);
  if (home) {
    path.push_back(rest);
  } else {
    // Out in the open the way home is short work; a search that needs more
    // is left to the caller's plan from the grasp.
    PickOptions open = options;
    open.plan_iterations = std::max<long long>(1, options.plan_iterations / 8);
    const JointPath planned = plan_arm(robot, carrier, path.back(), rest, open, stream_seed(seed, 0), ctx, stats);
    if (planned.empty()) return {};
    path.insert(path.end(), planned.begin() + 1, planned.end());
  }
  ++stats.pulled_out;
  return path;
}

}  // namespace

bool has_free_grasp(const robot::RobotModel& robot, const StaticWorld& world, const Eigen::Vector3d& base,
                    const geometry::Shape& object, const geometry::Pose& object_pose, const PickOptions& options) {
  check_options(options);
  ArmChecker checker(robot, world, base, options.check_resolution);
  PickStats stats;
  return !grasp_candidates(robot, checker, base, object, object_pose, options, arm_speeds(robot, options), 1, 1, stats)
              .empty();
}

std::vector<PickMotion> plan_picks(const robot::RobotModel& robot, const StaticWorld& world,
                                   const Eigen::Vector3d& base, const geometry::Shape& object,
                                   const geometry::Pose& object_pose, const PickOptions& options,
                                   const RunContext& ctx, PickStats* stats_out) {
  check_options(options);
  if (robot.dof() == 0) throw Error("plan_picks: robot '" + robot.name() + "' has no arm joints");
  const auto t_start = Clock::now();
  PickStats stats;
  const detail::QuietOmpl quiet;
  ArmChecker checker(robot, world, base, options.check_resolution);
  const Eigen::VectorXd& rest = robot.rest();
  const Eigen::VectorXd speeds = arm_speeds(robot, options);
  std::vector<PickMotion> out;
  std::vector<Candidate> candidates =
      grasp_candidates(robot, checker, base, object, object_pose, options, speeds, ctx.seed, 0, stats);
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.bound < b.bound; });

  for (const Candidate& c : candidates) {
    // A lower bound on this grasp's time: straight there through the
    // pre-grasp, and straight back (the retreat need not pass it).
    if (static_cast<int>(out.size()) >= options.max_grasps &&
        c.bound + path_time({c.grasp, rest}, speeds) + options.grasp_and_place_time >= out.back().time) {
      ++stats.pruned;
      continue;
    }
    JointPath path = plan_arm(robot, checker, rest, c.pre, options, stream_seed(ctx.seed, 1000 + c.index), ctx,
                              stats);
    if (path.empty()) continue;
    path.push_back(c.grasp);
    // Out again with the object, lifted off its support: the approach
    // reversed when the object clears the static world along it, else a
    // path of its own planned with the object as part of the arm.
    Pose lifted = object_pose;
    lifted.translation().z() += options.carry_lift;
    ArmChecker carrier(robot, world, base, options.check_resolution, &object,
                       robot.tool_pose(base, c.grasp).inverse() * lifted);
    JointPath retreat(path.rbegin(), path.rend());
    bool clear = true;
    for (std::size_t k = 1; k < retreat.size() && clear; ++k) clear = carrier.segment_free(retreat[k - 1], retreat[k]);
    if (!clear) {
      retreat.clear();
      if (carrier.state_free(c.grasp)) {
        retreat = pull_out(robot, carrier, base, object, c, options, stream_seed(ctx.seed, 3000 + c.index), ctx, stats);
        if (retreat.empty())
          retreat = plan_arm(robot, carrier, c.grasp, rest, options, stream_seed(ctx.seed, 2000 + c.index), ctx, stats);
      }
    }
    if (retreat.empty()) {
      ++stats.carry_blocked;
      continue;
    }
    PickMotion m;
    m.time = path_time(path, speeds) + path_time(retreat, speeds) + options.grasp_and_place_time;
    m.retreat = std::move(retreat);
    m.object_in_tool = robot.tool_pose(base, c.grasp).inverse() * object_pose;
    m.approach = std::move(path);
    // Keep the fastest, ties to the earlier grasp (stable insertion).
    auto pos = std::upper_bound(out.begin(), out.end(), m.time,
                                [](double t, const PickMotion& o) { return t < o.time; });
    out.insert(pos, std::move(m));
    if (static_cast<int>(out.size()) > options.max_grasps) out.pop_back();
  }
  stats.states_checked = checker.states_checked;
  stats.seconds_total = seconds_since(t_start);
  stats.failure = !out.empty()                ? PickFailure::none
                  : !checker.state_free(rest)  ? PickFailure::rest_collides
                  : stats.grasps == 0          ? PickFailure::too_wide
                  : stats.ik_found == 0        ? PickFailure::no_ik
                  : stats.ik_solved == 0       ? PickFailure::no_free_grasp
                  : stats.carry_blocked > 0    ? PickFailure::carried_collides
                                               : PickFailure::no_motion;
  if (stats_out) {
    stats_out->carry_blocked += stats.carry_blocked;
    stats_out->pulled_out += stats.pulled_out;
    stats_out->failure = stats.failure;
    stats_out->ik_found += stats.ik_found;
    stats_out->grasps += stats.grasps;
    stats_out->ik_solved += stats.ik_solved;
    stats_out->straight += stats.straight;
    stats_out->planned += stats.planned;
    stats_out->plan_failed += stats.plan_failed;
    stats_out->pruned += stats.pruned;
    stats_out->states_checked += stats.states_checked;
    stats_out->seconds_ik += stats.seconds_ik;
    stats_out->seconds_ompl += stats.seconds_ompl;
    stats_out->seconds_total += stats.seconds_total;
  }
  return out;
}

}  // namespace objsearch::motion
