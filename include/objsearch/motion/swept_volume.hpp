#pragma once
// What a moving arm touches (Dogar Sec. 2.2): the volume swept by the arm's
// links (and a carried shape) along a joint-space polyline, tested against
// obstacles (other objects, still-occluded cells). Certified, never misses a
// contact: a stretch of motion is cleared for a body and an obstacle only
// when their clearances at its two ends add up to more than the bound on how
// far the body can move over it (RobotModel::displacement_bound); otherwise
// it is halved, down to `tolerance`, where a pair still undecided counts as
// a contact. So every obstacle the swept volume meets is reported, and every
// reported obstacle is within `tolerance` of the swept volume. docs/motion.md.
#include <cstddef>
#include <optional>
#include <vector>

#include "objsearch/geometry/collision.hpp"
#include "objsearch/motion/arm_motion.hpp"

namespace objsearch::motion {

struct SweptObstacle {
  const geometry::CollisionShape* shape = nullptr;  ///< not owned
  geometry::Pose pose = geometry::Pose::Identity();
  int tag = 0;  ///< returned when hit (several obstacles may share a tag)
};

struct SweptOptions {
  double tolerance = 0.002;  ///< m: > 0; the largest body displacement of an undecided stretch
  /// m: taken off every FCL distance before it clears anything, for GJK's
  /// convergence error (its distances are upper bounds, about 1e-6 m off).
  double distance_slack = 1e-5;
};

struct SweptStats {
  std::size_t segments_tested = 0;   ///< path segments (a one-waypoint path counts one)
  std::size_t distance_queries = 0;  ///< exact FCL distances
  std::size_t pair_candidates = 0;   ///< (body, obstacle, segment) triples left by the box bounds
  std::size_t subdivisions = 0;      ///< midpoints evaluated (one FK each)
  std::size_t tolerance_reports = 0; ///< hits decided at `tolerance` without a contact found
};

/// Carried shape: held rigidly in the tool frame.
struct Carried {
  const geometry::CollisionShape* shape = nullptr;
  geometry::Pose in_tool = geometry::Pose::Identity();
};

/// The arm links' collision shapes prepared once (FCL objects), for many
/// swept_hits calls with the same robot. Holds a reference to `robot`.
class SweptRobot {
 public:
  explicit SweptRobot(const robot::RobotModel& robot);

  struct Body {
    int link = -1;                     ///< index into robot.links()
    std::size_t shape = 0;             ///< index into shapes()
    geometry::Pose in_link = geometry::Pose::Identity();
  };
  const robot::RobotModel& robot() const { return *robot_; }
  /// One body per collision shape of every arm link (RobotModel::arm_links).
  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<geometry::CollisionShape>& shapes() const { return shapes_; }

 private:
  const robot::RobotModel* robot_;
  std::vector<geometry::CollisionShape> shapes_;
  std::vector<Body> bodies_;
};

/// Sorted, unique tags of the obstacles that the arm links (and `carried`,
/// when given) meet anywhere along `path` with the base at `base`. Links off
/// the arm (the base, the torso below the first arm joint) do not move during
/// the motion and are not checked. Throws objsearch::Error on a waypoint of
/// the wrong size, a null shape, or tolerance <= 0.
std::vector<int> swept_hits(const SweptRobot& robot, const Eigen::Vector3d& base, const JointPath& path,
                            const std::vector<SweptObstacle>& obstacles, const std::optional<Carried>& carried = {},
                            const SweptOptions& options = {}, SweptStats* stats = nullptr);

/// The same, preparing the robot's shapes for this one call.
std::vector<int> swept_hits(const robot::RobotModel& robot, const Eigen::Vector3d& base, const JointPath& path,
                            const std::vector<SweptObstacle>& obstacles, const std::optional<Carried>& carried = {},
                            const SweptOptions& options = {}, SweptStats* stats = nullptr);

}  // namespace objsearch::motion
