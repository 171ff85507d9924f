#pragma once
// The builder's stages that are not perception: pick motions (simple
// manipulator or robot) and the problem's assembly. Internal.
#include <array>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/motion/static_world.hpp"

namespace objsearch::builder::detail {

using geometry::Vec3;

/// The reason given for an object that has motions, each waiting on an
/// object that can never be picked (BuildReport::unpickable_reasons).
inline constexpr const char* kBlockedReason = "blocked by objects that cannot be picked";

/// What the robot can do with its camera: lens heights (a torso lift),
/// elevations (a head tilt), speeds. A robot without either scans nothing.
perception::CameraRig camera_rig(const robot::RobotModel& robot);

/// The robot's footprint: the farthest point of its geometry at rest from
/// the base's vertical axis.
double footprint_radius(const robot::RobotModel& robot);

/// Container key-place of each object: the first of its container's
/// key-places (simple manipulator), or per robot picks.
std::vector<ObjectPicks> simple_manipulator_picks(const geometry::Scene& scene,
                                                  const std::vector<perception::KeyplaceCamera>& kps,
                                                  const SimpleManipulatorOptions& model);

/// The simple manipulator's slide of scene object i: from the first
/// key-place of its container (-1: none), along `direction` (toward it,
/// horizontal) for `length`, sweeping `box` (widened by the margin).
struct SimpleSweep {
  int keyplace = -1;
  Vec3 direction = Vec3::UnitX();
  double length = 0.0;
  geometry::OrientedBox box;
};
SimpleSweep simple_sweep(const geometry::Scene& scene, int i, const std::vector<perception::KeyplaceCamera>& kps,
                         const SimpleManipulatorOptions& model);

/// What robot_picks keeps between the builds of one ProblemBuilder, so that
/// a reveal (set_revealed) computes again only what the new objects change.
/// A pick's OMPL motions read the static world (plus, when planned again,
/// the stuck objects planned around), the object's shape and pose, its
/// index and the key-place (the seed), never the other objects; and whether
/// a motion's sweep meets one obstacle reads that obstacle's shape and pose
/// alone (swept_hits decides each obstacle on its own). So both are kept by
/// those inputs and reused when they are the same, giving the same bytes as
/// a fresh build. Cleared when the pick settings change.
struct PickCache {
  struct Planned {
    std::string object;  ///< object_key of what was planned
    std::string world;   ///< object_keys of the objects planned around ("" : the static world)
    std::vector<motion::PickMotion> motions;
    motion::PickFailure failure = motion::PickFailure::none;
    /// Per motion, way in (0) and way out carrying (1): obstacle key -> met.
    std::vector<std::array<std::unordered_map<std::string, bool>, 2>> met;
  };
  std::mutex mutex;
  /// By (object index, key-place index, max_grasps).
  std::map<std::tuple<int, int, int>, std::vector<std::unique_ptr<Planned>>> planned;
};

/// The inputs of a pick plan or a sweep that a scene object contributes:
/// its shape and pose, as bytes (a mesh by its path, scale and a hash of
/// its triangles).
std::string object_key(const geometry::MovableObject& o);

/// Robot picks: OMPL pick motions from each object's container key-places
/// (first that works), swept-volume accessibility against the other objects
/// and against the cells still occluded from that key-place.
std::vector<ObjectPicks> robot_picks(const geometry::Scene& scene, const robot::RobotModel& robot,
                                     const motion::StaticWorld& world, const perception::CellSet& cells,
                                     const std::vector<perception::KeyplaceCamera>& kps,
                                     const std::vector<std::vector<perception::CellView>>& views,
                                     const BuildOptions& options, const RunContext& ctx, BuildReport& report,
                                     PickCache* cache = nullptr);

/// The placement stage (placement_stage.cpp): per picked scene object, where
/// it goes and what that adds to each grasp; empty when the strategy is
/// surfaces and the scene names none. Error when an object has no place.
std::vector<Placement> plan_placements(const geometry::Scene& scene, const perception::CellSet& cells,
                                       const std::vector<perception::KeyplaceCamera>& kps,
                                       const std::vector<std::vector<perception::CellView>>& views,
                                       const std::vector<ObjectPicks>& picks, const BuildOptions& options);

/// Strategy explored, chosen when picking (ProblemBuilder::place_now):
/// `bounds` are plan_placements' surface places.
Placement place_in_explored(const geometry::Scene& scene, const perception::CellSet& cells,
                            const std::vector<perception::KeyplaceCamera>& kps, const std::vector<ObjectPicks>& picks,
                            const std::vector<Placement>& bounds, const BuildOptions& options,
                            const ExploredState& state);

/// Base pose (x, y, yaw) at a key-place: facing its container's centre, or
/// the world's +x at a viewpoint.
Eigen::Vector3d keyplace_base(const geometry::Scene& scene, const perception::KeyplaceCamera& kp);

/// A bound on how far from the base's centre (horizontally) the tool gets:
/// the arm base's offset plus RobotModel::arm_reach. Prefilters key-place
/// candidates; IK decides.
double horizontal_reach(const robot::RobotModel& robot);

/// Does IK reach some grasp of the object from this base pose with the arm
/// clear of the static world and itself there? A screening test (fewer IK
/// restarts per grasp); plan_picks decides.
bool grasp_reachable(const robot::RobotModel& robot, const motion::StaticWorld& world, const Eigen::Vector3d& base,
                     const geometry::Shape& object, const geometry::Pose& object_pose,
                     const motion::PickOptions& options);

/// A box of voxels: `pose` at its centre, rotated as its voxels are.
struct VoxelBox {
  geometry::Pose pose = geometry::Pose::Identity();
  Vec3 size = Vec3::Zero();
};

/// Cubes of edge `size` (centre and rotation each) merged into boxes that
/// cover exactly their union, without overlap: runs along the voxels' x,
/// then equal runs along y, then along z, on each grid (rotation and
/// lattice offset) apart.
std::vector<VoxelBox> merge_voxels(const std::vector<geometry::Pose>& voxels, double size);

/// Per grasp: is another grasp at least as fast that waits on a subset of
/// its objects (so it is never the one taken)? Of identical grasps the first
/// is kept. blocked_by lists must be sorted.
std::vector<bool> dominated_grasps(const std::vector<Grasp>& grasps);

/// Objects that can never be picked (no grasp, or every grasp waits on such
/// an object): least fixed point. Returns a flag per scene object.
std::vector<bool> unpickable_objects(const std::vector<ObjectPicks>& picks);
/// The sets of `sets` that contain none of the others, smallest first
/// (then in order); each set sorted.
std::vector<std::vector<int>> minimal_sets(std::vector<std::vector<int>> sets);
/// What must be gone before a motion of object i runs: `objects` (those it
/// meets) and, for each occluded cell it meets, one of that cell's occluder
/// sets (sorted; any one gone, the cell is seen). Every way of choosing,
/// i left out (the gripper closing around i enters only space i alone
/// hides), minimal ones only, smallest first, at most `cap` (kept while
/// choosing: fewer ways, each still sound).
std::vector<std::vector<int>> blocker_sets(std::vector<int> objects,
                                           const std::vector<const std::vector<std::vector<int>>*>& cells, int i,
                                           std::size_t cap);

}  // namespace objsearch::builder::detail
