#pragma once
// Pick motions (Omega^2 Sec. V-A): grasp poses sampled around an object,
// inverse kinematics, then an OMPL motion (RRTConnect, then path
// simplification) in joint space from the arm's rest pose, collision-checked
// with FCL against the static world and the robot itself (arm links against
// the robot's other links and against each other; not against movable
// objects, which the swept-volume check handles). Deterministic for a seed
// (cpp/motion/ompl_support.hpp says how).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "objsearch/geometry/shape.hpp"
#include "objsearch/motion/static_world.hpp"
#include "objsearch/robot/inverse_kinematics.hpp"
#include "objsearch/robot/robot_model.hpp"
#include "objsearch/run_context.hpp"

namespace objsearch::motion {

/// A joint-space polyline: the arm moves linearly between waypoints.
using JointPath = std::vector<Eigen::VectorXd>;

struct PickOptions {
  double joint_speed = 0.5235987755982988;  ///< rad/s (30 deg/s) on the revolute joint that moves most
  double prismatic_speed = 0.05;             ///< m/s on a prismatic arm joint (a torso lift)
  double grasp_and_place_time = 2.0;         ///< s added to each pick
  int grasp_yaws = 7;                        ///< side-grasp approach directions sampled
  double grasp_yaw_spread = 1.0471975511965976;  ///< +- around facing the robot, rad
  bool top_grasps = true;
  double pregrasp_distance = 0.08;  ///< m backed off along the approach
  double grasp_top_margin = 0.02;   ///< m: a high grasp's tool point under the object's top
  double finger_clearance = 0.01;   ///< m the open fingers must exceed the object's width by
  /// m between the hand and the object's support in a grasp from above
  /// (the hand reaches RobotModel::hand_reach past the tool point).
  double support_clearance = 0.005;
  /// Edge grasps, tried only when no other grasp of an object this low
  /// (m) is collision-free: side grasps holding its top edge, the tool
  /// point edge_depth under the top, pitched down by each of edge_pitches
  /// (rad), so that the wrist clears the support a flat object lies on.
  double edge_grasp_max_height = 0.08;
  double edge_depth = 0.01;
  std::vector<double> edge_pitches{0.0, 0.2617993877991494, 0.5235987755982988};  // 0, 15, 30 deg
  /// m the carried object is lifted off its support before it moves: on the
  /// way out it must clear the static world (checked like the arm).
  double carry_lift = 0.01;
  /// Pick plans kept per object (fastest first). More than one lets the
  /// builder offer alternative grasps whose swept volumes differ: on
  /// Merom0, 3 keep 18 objects pickable where 1 keeps 9 (the others wait
  /// for ever on blocked neighbours).
  int max_grasps = 3;
  /// An object whose kept motions all wait on objects that can never go is
  /// planned again keeping this many (0 or <= max_grasps: not again).
  int retry_grasps = 9;
  /// Work per OMPL query (RRTConnect iterations), not time, so that a build
  /// is the same on any machine under any load. On the four homes the
  /// longest successful query took 1,271 (0.43 s here); a query past
  /// `plan_safety_time` fails the build instead of depending on the clock.
  long long plan_iterations = 4000;
  double plan_safety_time = 60.0;   ///< s
  double check_resolution = 0.005;  ///< m: arm_motion_valid's resolution (a piece of motion this short not cleared is a contact)
  robot::IkOptions ik;
};

/// Where the tool goes to grasp: its world pose at the grasp (tool above
/// the object's centre at the grasp height, the approach axis along the
/// approach direction, the closing axis across the fingers, kept
/// horizontal) and at the pre-grasp (backed off by pregrasp_distance along
/// the approach).
struct GraspPose {
  geometry::Pose tool = geometry::Pose::Identity();
  geometry::Pose pregrasp = geometry::Pose::Identity();
  bool top = false;  ///< approach straight down (else horizontal, or pitched down by `pitch`)
  double pitch = 0.0;  ///< rad below the horizontal (edge grasps)
};

/// The grasps plan_picks tries, in its order: grasp_yaws side grasps with
/// the approach horizontal, pointing at the object's centre from directions
/// within +-grasp_yaw_spread of "from the base (x, y) toward the object";
/// the same again grasp_top_margin under the object's top (when that is
/// above its centre: low and flat objects are grasped where the wrist
/// clears their support); square to the object's faces (at both heights);
/// then (top_grasps) top grasps, approach down, the fingers across and
/// along the facing direction and along the object's own horizontal axes,
/// at the high height, raised so that the hand (reaching `hand_reach` past
/// the tool point) stays support_clearance above the object's bottom; none
/// when that is not under the object's top. The tool
/// frame's `approach_axis` and `closing_axis` (its z and y by default) are
/// put along the approach and across it.
std::vector<GraspPose> grasp_poses(const Eigen::Vector3d& base, const geometry::Shape& object,
                                   const geometry::Pose& object_pose, const PickOptions& options,
                                   const Eigen::Vector3d& approach_axis = Eigen::Vector3d::UnitZ(),
                                   const Eigen::Vector3d& closing_axis = Eigen::Vector3d::UnitY(),
                                   double hand_reach = 0.0);
/// The edge grasps of a flat object (none when it is taller than
/// edge_grasp_max_height): the side grasps' directions, the tool point
/// edge_depth under the top, for each of edge_pitches.
std::vector<GraspPose> edge_grasp_poses(const Eigen::Vector3d& base, const geometry::Shape& object,
                                        const geometry::Pose& object_pose, const PickOptions& options,
                                        const Eigen::Vector3d& approach_axis = Eigen::Vector3d::UnitZ(),
                                        const Eigen::Vector3d& closing_axis = Eigen::Vector3d::UnitY());
/// The robot's grasps: its tool frame's axes, and only those whose fingers
/// open (gripper_opening, when the robot says) wider than the object across
/// them by finger_clearance.
std::vector<GraspPose> grasp_poses(const robot::RobotModel& robot, const Eigen::Vector3d& base,
                                   const geometry::Shape& object, const geometry::Pose& object_pose,
                                   const PickOptions& options);
/// The robot's edge grasps, those the fingers open wide enough for.
std::vector<GraspPose> edge_grasp_poses(const robot::RobotModel& robot, const Eigen::Vector3d& base,
                                        const geometry::Shape& object, const geometry::Pose& object_pose,
                                        const PickOptions& options);

/// Why an object has no pick motion, the first obstacle in plan_picks'
/// order (docs/motion.md says what to change for each).
enum class PickFailure {
  none,          ///< it has one
  rest_collides, ///< the arm's rest pose meets the world here, so no motion can start
  too_wide,      ///< the object is wider than the open gripper across every grasp
  no_ik,         ///< no grasp pose has an IK solution within the joint limits
  no_free_grasp, ///< IK solutions exist, but each meets the world or the robot (at pre-grasp, grasp or between)
  no_motion,     ///< collision-free grasps exist, but no path from rest to them was found
  carried_collides,  ///< motions exist, but the carried object meets the static world on each way out
};
const char* to_string(PickFailure failure);

/// What plan_picks spent (summed over calls when the same struct is passed).
struct PickStats {
  std::size_t grasps = 0;          ///< grasp poses tried
  std::size_t ik_found = 0;        ///< with IK solutions for the pre-grasp and the grasp (collisions not checked)
  std::size_t ik_solved = 0;       ///< with both IK solutions collision-free and the straight final move valid
  std::size_t straight = 0;        ///< approaches where rest -> pre-grasp was straight (no OMPL)
  std::size_t planned = 0;         ///< RRTConnect queries
  std::size_t plan_failed = 0;     ///< of those, none found within plan_iterations
  std::size_t pruned = 0;          ///< grasps not planned: their lower bound could not beat the kept ones
  std::size_t carry_blocked = 0;   ///< motions dropped: the carried object met the static world on the way out
  std::size_t pulled_out = 0;      ///< carried retreats that backed out along the approach before turning home
  std::size_t states_checked = 0;  ///< configurations checked for collision (with or without distance)
  double seconds_ik = 0.0, seconds_ompl = 0.0, seconds_total = 0.0;
  /// The last call's outcome: why it found no motion (none when it found one).
  PickFailure failure = PickFailure::none;
};

/// One way to pick an object: the arm goes rest -> pre-grasp -> grasp along
/// `approach` and back along its reverse carrying the object.
struct PickMotion {
  JointPath approach;               ///< from rest to the grasp configuration
  /// From the grasp back to rest carrying the object (lifted carry_lift):
  /// the approach reversed where the object clears the static world along
  /// it; else grasp -> pre-grasp -> backed off as far again as the object is
  /// long, then home (straight or planned); else a path planned with the
  /// object from the grasp.
  JointPath retreat;
  geometry::Pose object_in_tool;    ///< the carried object in the tool frame
  double time = 0.0;                ///< both paths at the joint speeds + grasp_and_place_time
};

/// The time to follow `path` at `joint_speed` (the slowest joint sets the pace).
double path_time(const JointPath& path, double joint_speed);
/// The same with a speed per joint (a waypoint's leg lasts the longest of
/// |dq_j| / speed_j).
double path_time(const JointPath& path, const Eigen::VectorXd& speeds);
/// Each arm joint's speed: joint_speed for revolute, prismatic_speed for
/// prismatic joints.
Eigen::VectorXd arm_speeds(const robot::RobotModel& robot, const PickOptions& options);

/// Checks the straight joint-space motion a -> b against the static world
/// and the robot itself, certified: a piece of the motion is cleared only
/// when, for every arm link, its clearances at the piece's two ends add up
/// to at least how far it can move over the piece
/// (RobotModel::displacement_bound; for two arm links, both bounds). Pieces
/// are halved until cleared; one whose bound is under `resolution` and still
/// not cleared counts as a contact. So an accepted motion touches nothing,
/// and a motion passing within about resolution / 2 of an obstacle may be
/// rejected. Self pairs skipped: links joined by a joint, two arm links one
/// link apart (they overlap near the joint between them), and pairs touching
/// at the rest or zero configuration (the arm's mount).
/// With a == b it checks that one configuration.
bool arm_motion_valid(const robot::RobotModel& robot, const StaticWorld& world, const Eigen::Vector3d& base,
                      const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution);

/// Is there a grasp whose pre-grasp and grasp configurations (collision-
/// aware IK) are free, with a valid straight move between them? The first
/// stage of plan_picks, without the motion from rest: a screening test.
bool has_free_grasp(const robot::RobotModel& robot, const StaticWorld& world, const Eigen::Vector3d& base,
                    const geometry::Shape& object, const geometry::Pose& object_pose, const PickOptions& options);

/// Pick motions for an object at `object_pose` with the base at `base`
/// (x, y, yaw), fastest first, at most options.max_grasps; empty when no
/// grasp is reachable and collision-free (stats->failure says why). For
/// each grasp: collision-aware IK for the pre-grasp (seeded from rest, the
/// torso near the grasp's height) and the grasp (seeded from the
/// pre-grasp, so both are on one branch); the straight joint move
/// pre-grasp -> grasp must be valid; then rest -> pre-grasp straight when
/// valid, else RRTConnect and simplification. The way back carries the
/// object lifted carry_lift and checks it against the static world. Grasps
/// are planned in order of a lower bound on their time (straight joint
/// paths there and back) and skipped once max_grasps are kept and the bound
/// cannot beat them. time = path_time(approach) + path_time(retreat) +
/// grasp_and_place_time, at arm_speeds. Movable objects are not checked
/// here (the swept-volume check is).
/// IK restarts and OMPL queries are seeded from ctx.seed; a cancel or time
/// limit in ctx throws Stopped.
std::vector<PickMotion> plan_picks(const robot::RobotModel& robot, const StaticWorld& world,
                                   const Eigen::Vector3d& base, const geometry::Shape& object,
                                   const geometry::Pose& object_pose, const PickOptions& options,
                                   const RunContext& ctx = {}, PickStats* stats = nullptr);

}  // namespace objsearch::motion
