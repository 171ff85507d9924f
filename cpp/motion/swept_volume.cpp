#include "objsearch/motion/swept_volume.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "objsearch/error.hpp"

// The rule everything below rests on. Over a joint-space stretch q(t),
// t in [t0, t1], no point of a body moves farther than D = the robot's
// displacement bound for the stretch, and that bound is linear in the joint
// step, so from q(t0) to q(t) a point moves at most D (t - t0) / (t1 - t0)
// and from q(t) to q(t1) at most D (t1 - t) / (t1 - t0). A point of the body
// inside the obstacle at time t is therefore within those distances of the
// obstacle at both ends: contact anywhere in the stretch needs
// d(t0) + d(t1) <= D, with d the body-obstacle distance at an end. When the
// sum exceeds D the pair is cleared for the stretch; when it does not, the
// stretch is halved (one FK for all bodies). Any lower bound of d will do:
// bounding-volume distances clear most pairs for free, and an exact FCL
// distance is asked only where the bounding volumes meet (a contact is
// possible) or at the last level (so that a pair reported at the tolerance
// is truly that close): measured, halving once more costs less than asking
// FCL early.
namespace objsearch::motion {
namespace {

using geometry::Aabb;
using geometry::CollisionShape;
using geometry::Pose;
using geometry::Vec3;

/// Distance between two boxes (0 when they overlap): a lower bound of the
/// distance between any shapes they hold.
double box_distance(const Aabb& a, const Aabb& b) {
  const Vec3 gap = (a.lo - b.hi).cwiseMax(b.lo - a.hi).cwiseMax(0.0);
  return gap.norm();
}

/// Distance from a point to a box (0 inside).
double point_box_distance(const Aabb& box, const Vec3& p) { return (box.lo - p).cwiseMax(p - box.hi).cwiseMax(0.0).norm(); }

Vec3 centre_of(const Aabb& local) { return 0.5 * (local.lo + local.hi); }
double half_diagonal(const Aabb& local) { return local.empty() ? 0.0 : 0.5 * (local.hi - local.lo).norm(); }

/// A moving body of this call: an arm link shape or the carried shape.
struct MovingBody {
  int link = -1;
  const CollisionShape* shape = nullptr;
  Pose in_link = Pose::Identity();
  double extra_radius = 0.0;  ///< widens the link's ball (the carried shape)

  Pose world(const std::vector<Pose>& link_poses) const { return link_poses[link] * in_link; }
};

/// A (body, obstacle) pair undecided over a stretch, with lower bounds of
/// its clearances at the two ends: exact (FCL, less the slack) or from
/// bounding volumes.
struct Pair {
  int obstacle = 0;
  double d0 = 0.0, d1 = 0.0;
  bool exact0 = false, exact1 = false;
};

/// One configuration of the stretch being refined: the link poses, and each
/// body's world pose, box and a point inside it (its box's centre: the
/// shape's origin for primitives) there.
struct Sample {
  std::vector<Pose> links;
  std::vector<Pose> body_pose;
  std::vector<Aabb> body_box;
  std::vector<Vec3> body_centre;
  std::vector<Pose> body_inverse;
};

class SweepChecker {
 public:
  SweepChecker(const robot::RobotModel& robot, const Eigen::Vector3d& base, const std::vector<MovingBody>& bodies,
               const std::vector<SweptObstacle>& obstacles, const SweptOptions& options, SweptStats& stats)
      : robot_(robot), base_(base), bodies_(bodies), obstacles_(obstacles), options_(options), stats_(stats) {
    boxes_.reserve(obstacles.size());
    centres_.reserve(obstacles.size());
    for (const auto& o : obstacles) {
      boxes_.push_back(geometry::transformed_bounds(o.shape->local_bounds(), o.pose));
      centres_.push_back(o.pose * centre_of(o.shape->local_bounds()));
      radii_.push_back(half_diagonal(o.shape->local_bounds()));
      inverses_.push_back(o.pose.inverse());
    }
    for (const auto& b : bodies) body_radii_.push_back(half_diagonal(b.shape->local_bounds()));
    // Tags to dense indices, so "already hit" is one flag per tag.
    tags_.reserve(obstacles.size());
    for (const auto& o : obstacles) tags_.push_back(o.tag);
    std::sort(tags_.begin(), tags_.end());
    tags_.erase(std::unique(tags_.begin(), tags_.end()), tags_.end());
    tag_of_.reserve(obstacles.size());
    for (const auto& o : obstacles)
      tag_of_.push_back(static_cast<int>(std::lower_bound(tags_.begin(), tags_.end(), o.tag) - tags_.begin()));
    hit_.assign(tags_.size(), 0);
  }

  Sample sample(const Eigen::VectorXd& q) const {
    Sample s;
    robot_.link_poses(base_, q, s.links);
    s.body_pose.reserve(bodies_.size());
    s.body_box.reserve(bodies_.size());
    s.body_centre.reserve(bodies_.size());
    s.body_inverse.reserve(bodies_.size());
    for (const auto& b : bodies_) {
      s.body_pose.push_back(b.world(s.links));
      s.body_box.push_back(geometry::transformed_bounds(b.shape->local_bounds(), s.body_pose.back()));
      s.body_centre.push_back(s.body_pose.back() * centre_of(b.shape->local_bounds()));
      s.body_inverse.push_back(s.body_pose.back().inverse());
    }
    return s;
  }

  /// The segment a -> b (samples sa, sb at its ends).
  void segment(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Sample& sa, const Sample& sb) {
    ++stats_.segments_tested;
    const Eigen::VectorXd dq = b - a;
    std::vector<double> reach(bodies_.size());
    std::vector<std::vector<Pair>> pairs(bodies_.size());
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      reach[k] = robot_.displacement_bound(bodies_[k].link, dq, bodies_[k].extra_radius);
      // Broad phase: the box distances at both ends, against every obstacle
      // (a linear pass over flat boxes: no tree to build per call).
      Aabb around = sa.body_box[k];
      around.lo.array() -= reach[k];
      around.hi.array() += reach[k];
      for (std::size_t o = 0; o < obstacles_.size(); ++o) {
        if (hit_[tag_of_[o]] || !around.overlaps(boxes_[o])) continue;
        const double l0 = lower(k, sa, static_cast<int>(o));
        const double l1 = lower(k, sb, static_cast<int>(o));
        if (l0 + l1 > reach[k]) continue;
        ++stats_.pair_candidates;
        pairs[k].push_back({static_cast<int>(o), l0, l1, false, false});
      }
    }
    refine(a, b, sa, sb, reach, pairs);
  }

  std::vector<int> hit_tags() const {
    std::vector<int> out;
    for (std::size_t t = 0; t < tags_.size(); ++t)
      if (hit_[t]) out.push_back(tags_[t]);
    return out;
  }

 private:
  /// Exact clearance of body k at sample s to obstacle o, less the slack
  /// (never below 0; 0 means they meet).
  double exact(std::size_t k, const Sample& s, int o) {
    ++stats_.distance_queries;
    const SweptObstacle& ob = obstacles_[o];
    const double d = geometry::shapes_distance(*bodies_[k].shape, s.body_pose[k], *ob.shape, ob.pose);
    if (d == 0.0) return 0.0;
    return std::max(d - options_.distance_slack, 1e-300);  // keep "met" (0) apart from "very close"
  }

  /// Makes one end's clearance exact; false when the body meets the
  /// obstacle there (the tag is then hit).
  bool make_exact(std::size_t k, const Sample& s, int o, double& d, bool& is_exact) {
    const double e = exact(k, s, o);
    if (e == 0.0) {
      hit(o);
      return false;
    }
    d = std::max(d, e);  // both are lower bounds (the slack can take the exact one below the box's)
    is_exact = true;
    return true;
  }

  /// A lower bound of the clearance of body k at s to obstacle o, from
  /// bounding volumes only: the larger of the world boxes' distance, the
  /// obstacle's ball against the body's own (oriented) box, and the body's
  /// ball against the obstacle's own box. The balls make small obstacles
  /// (voxels) cheap to clear near long, slanted links.
  double lower(std::size_t k, const Sample& s, int o) const {
    double lb = box_distance(s.body_box[k], boxes_[o]);
    lb = std::max(lb, point_box_distance(bodies_[k].shape->local_bounds(), s.body_inverse[k] * centres_[o]) - radii_[o]);
    lb = std::max(lb, point_box_distance(obstacles_[o].shape->local_bounds(), inverses_[o] * s.body_centre[k]) -
                          body_radii_[k]);
    return lb;
  }

  void hit(int o) { hit_[tag_of_[o]] = 1; }

  /// The stretch a -> b, where body k moves at most reach[k] and pairs[k]
  /// are undecided, with clearance bounds at both ends.
  void refine(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Sample& sa, const Sample& sb,
              const std::vector<double>& reach, std::vector<std::vector<Pair>>& pairs) {
    bool any = false;
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      const double D = reach[k];
      const bool last = D <= options_.tolerance;
      auto& list = pairs[k];
      std::size_t kept = 0;
      for (Pair p : list) {
        const int o = p.obstacle;
        if (hit_[tag_of_[o]] || p.d0 + p.d1 > D) continue;
        // Exact clearances where the bounding volumes meet (a contact is
        // possible), and always at the last level (so that what is reported
        // is truly within the tolerance). Elsewhere halving is cheaper: an
        // FK and a few bound tests against about ten distance queries.
        if (!p.exact0 && (last || p.d0 == 0.0)) {
          if (!make_exact(k, sa, o, p.d0, p.exact0) || p.d0 + p.d1 > D) continue;
        }
        if (!p.exact1 && (last || p.d1 == 0.0)) {
          if (!make_exact(k, sb, o, p.d1, p.exact1) || p.d0 + p.d1 > D) continue;
        }
        if (last) {
          // Both ends within the tolerance of the obstacle: counted as met.
          ++stats_.tolerance_reports;
          hit(o);
          continue;
        }
        list[kept++] = p;
      }
      list.resize(kept);
      any = any || kept > 0;
    }
    if (!any) return;

    ++stats_.subdivisions;
    const Eigen::VectorXd m = 0.5 * (a + b);
    const Sample sm = sample(m);
    std::vector<double> half(reach.size());
    for (std::size_t k = 0; k < reach.size(); ++k) half[k] = 0.5 * reach[k];
    std::vector<std::vector<Pair>> left(bodies_.size()), right(bodies_.size());
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      for (const Pair& p : pairs[k]) {
        const int o = p.obstacle;
        if (hit_[tag_of_[o]]) continue;
        double dm = lower(k, sm, o);
        bool exact_m = false;
        if (dm == 0.0) {
          if (!make_exact(k, sm, o, dm, exact_m)) continue;
        }
        if (p.d0 + dm <= half[k]) left[k].push_back({o, p.d0, dm, p.exact0, exact_m});
        if (dm + p.d1 <= half[k]) right[k].push_back({o, dm, p.d1, exact_m, p.exact1});
      }
    }
    pairs.clear();  // the children hold what is left; free it before going deeper
    refine(a, m, sa, sm, half, left);
    refine(m, b, sm, sb, half, right);
  }

  const robot::RobotModel& robot_;
  Eigen::Vector3d base_;
  const std::vector<MovingBody>& bodies_;
  const std::vector<SweptObstacle>& obstacles_;
  const SweptOptions& options_;
  SweptStats& stats_;
  std::vector<Aabb> boxes_;
  std::vector<Vec3> centres_;
  std::vector<double> radii_, body_radii_;
  std::vector<Pose> inverses_;
  std::vector<int> tags_, tag_of_;
  std::vector<char> hit_;
};

/// Radius of a ball about the tool frame's origin holding the carried shape
/// (through its box's corners: a little more than needed, never less).
double carried_radius(const Carried& c) {
  const Aabb& local = c.shape->local_bounds();
  if (local.empty()) return 0.0;
  double r = 0.0;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) ? local.hi.x() : local.lo.x(), (i & 2) ? local.hi.y() : local.lo.y(),
                      (i & 4) ? local.hi.z() : local.lo.z());
    r = std::max(r, (c.in_tool * corner).norm());
  }
  return r;
}

}  // namespace

SweptRobot::SweptRobot(const robot::RobotModel& robot) : robot_(&robot) {
  for (int l : robot.arm_links()) {
    const auto& link = robot.links()[l];
    for (std::size_t s = 0; s < link.shapes.size(); ++s) {
      shapes_.emplace_back(link.shapes[s]);
      bodies_.push_back({l, shapes_.size() - 1, link.shape_poses[s]});
    }
  }
}

std::vector<int> swept_hits(const SweptRobot& prepared, const Eigen::Vector3d& base, const JointPath& path,
                            const std::vector<SweptObstacle>& obstacles, const std::optional<Carried>& carried,
                            const SweptOptions& options, SweptStats* stats) {
  const robot::RobotModel& robot = prepared.robot();
  if (!(options.tolerance > 0.0))
    throw Error("swept_hits: tolerance must be > 0 (got " + std::to_string(options.tolerance) + ")");
  if (!(options.distance_slack >= 0.0))
    throw Error("swept_hits: distance_slack must be >= 0 (got " + std::to_string(options.distance_slack) + ")");
  for (std::size_t i = 0; i < path.size(); ++i)
    if (path[i].size() != robot.dof())
      throw Error("swept_hits: waypoint " + std::to_string(i) + " has " + std::to_string(path[i].size()) +
                  " joints, robot '" + robot.name() + "' has " + std::to_string(robot.dof()));
  for (std::size_t i = 0; i < obstacles.size(); ++i)
    if (!obstacles[i].shape) throw Error("swept_hits: obstacle " + std::to_string(i) + " has no shape");
  if (carried && !carried->shape) throw Error("swept_hits: carried shape is null");

  SweptStats local_stats;
  SweptStats& st = stats ? *stats : local_stats;
  if (path.empty() || obstacles.empty()) return {};

  std::vector<MovingBody> bodies;
  for (const auto& b : prepared.bodies()) bodies.push_back({b.link, &prepared.shapes()[b.shape], b.in_link, 0.0});
  if (carried) bodies.push_back({robot.tool_link(), carried->shape, carried->in_tool, carried_radius(*carried)});
  if (bodies.empty()) return {};

  SweepChecker checker(robot, base, bodies, obstacles, options, st);
  Sample prev = checker.sample(path.front());
  if (path.size() == 1) {
    checker.segment(path.front(), path.front(), prev, prev);
    return checker.hit_tags();
  }
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    Sample next = checker.sample(path[i + 1]);
    checker.segment(path[i], path[i + 1], prev, next);
    prev = std::move(next);
  }
  return checker.hit_tags();
}

std::vector<int> swept_hits(const robot::RobotModel& robot, const Eigen::Vector3d& base, const JointPath& path,
                            const std::vector<SweptObstacle>& obstacles, const std::optional<Carried>& carried,
                            const SweptOptions& options, SweptStats* stats) {
  return swept_hits(SweptRobot(robot), base, path, obstacles, carried, options, stats);
}

}  // namespace objsearch::motion
