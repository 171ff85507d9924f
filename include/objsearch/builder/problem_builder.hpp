#pragma once
// Scene (+ robot) -> objsearch.problem/1, in stages: cells, key-places,
// occluder sets (Embree), pick motions with their swept-volume accessibility
// (OMPL + FCL, or Dogar's simple manipulator), base motions between
// key-places (OMPL), then the problem. ProblemBuilder keeps each finished
// stage, so changing only what a later stage reads (pick or base settings)
// recomputes only that stage and what follows. docs/motion.md says what
// each number is. Every stage runs with the builder's RunContext: its seed
// (each stage derives its own streams), threads, progress and stop.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "objsearch/builder/placement.hpp"
#include "objsearch/geometry/scene.hpp"
#include "objsearch/keyplaces/keyplaces.hpp"
#include "objsearch/motion/arm_motion.hpp"
#include "objsearch/motion/base_motion.hpp"
#include "objsearch/motion/swept_volume.hpp"
#include "objsearch/perception/occlusion.hpp"
#include "objsearch/problem/problem.hpp"
#include "objsearch/robot/robot_model.hpp"
#include "objsearch/run_context.hpp"

namespace objsearch::builder {

/// Dogar Sec. 6's simple manipulator: a gripper that slides the object
/// straight out, parallel to the support, toward the robot.
struct SimpleManipulatorOptions {
  double gripper_speed = 0.1;    ///< m/s
  double grasp_time = 0.0;       ///< s added to every pick
  double gripper_margin = 0.01;  ///< m on each side of the swept object
};

/// What to build: each stage's physical and method parameters. (The seed,
/// threads, progress and stop are the RunContext's.)
struct BuildOptions {
  perception::CellOptions cells;
  keyplaces::KeyplaceOptions keyplaces;
  perception::OcclusionOptions occlusion;
  /// The robot whose arm picks. Empty: the simple manipulator.
  std::shared_ptr<const robot::RobotModel> robot;
  SimpleManipulatorOptions simple;
  motion::PickOptions picks;    ///< with a robot
  motion::SweptOptions swept;   ///< with a robot
  motion::BaseOptions base;     ///< base motions (any arm)
  /// Where each picked object is put down (Dogar Sec. 7); its time joins
  /// the pick's. docs/execution.md, "Placement".
  PlacementOptions placement;
};

struct BuildReport {
  std::size_t cells = 0;            ///< cells in the problem
  std::size_t cells_dropped_colliding = 0;
  std::size_t cells_unseen = 0;     ///< no key-place sees them
  double weight_total = 0.0;        ///< before dropping
  double weight_unseen = 0.0;
  std::size_t cells_seen_at_start = 0;  ///< Dogar's setting: in plain view at the start
  double weight_seen_at_start = 0.0;
  std::size_t cells_unreachable = 0;    ///< every view needs an object that cannot be picked
  double weight_unreachable = 0.0;
  std::size_t objects = 0;          ///< movable objects in the scene
  std::vector<std::string> objects_unpickable;  ///< no grasp, or blocked for ever
  /// Why, for each of objects_unpickable: a PickFailure's text, or "blocked by
  /// objects that cannot be picked".
  std::vector<std::string> unpickable_reasons;
  /// Objects planned again with PickOptions::retry_grasps motions (blocked
  /// for ever by their first ones).
  std::size_t objects_replanned = 0;
  std::size_t container_keyplaces = 0, viewpoints = 0, viewpoint_samples = 0;
  double open_uncovered = 0.0;
  std::size_t segments = 0;
  std::size_t grasps = 0;           ///< pick motions in the problem
  std::size_t base_closures = 0;    ///< travel times shortened through a third key-place
  double seconds_cells = 0, seconds_rays = 0, seconds_keyplaces = 0, seconds_views = 0, seconds_picks = 0,
         seconds_base = 0, seconds_assemble = 0;
  double seconds_trace = 0;          ///< inside seconds_views: Embree only
  double seconds_swept = 0;          ///< inside seconds_picks: swept-volume checks
  /// Inside seconds_picks, summed over threads: collision-aware IK, OMPL
  /// queries (CPU seconds: with several threads they can exceed the stage's).
  double seconds_pick_ik = 0, seconds_pick_ompl = 0;
  /// With a robot: pick plans (OMPL, per object and key-place tried) made
  /// by the last picks stage, and those it took from an earlier build of
  /// the same ProblemBuilder (a reveal replans only the new objects).
  std::size_t pick_queries_planned = 0, pick_queries_reused = 0;
  /// Where each of the problem's cells is (its centre), in problem order:
  /// for pictures and for tying plans back to the scene.
  std::vector<geometry::Vec3> cell_centres;
  /// Per problem cell: is it hidden behind objects in every view?
  std::vector<bool> cell_occluded;
  /// Where the base stands at each of the problem's key-places (x, y), in
  /// problem order.
  std::vector<Eigen::Vector2d> keyplace_positions;
  /// Seconds a scan of each key-place takes (problem order; 0: one view),
  /// included in the travel times into it.
  std::vector<double> scan_seconds;
  /// Per scene container (then "open space"): weight in the prior, unseen
  /// from every key-place, and behind objects that cannot be picked.
  struct ContainerWeights {
    std::string id;
    double total = 0.0, unseen = 0.0, unreachable = 0.0;
  };
  std::vector<ContainerWeights> containers;

  /// The motions behind the travel and pick times, for viewers and pictures
  /// (docs/motion.md, "The motions a build keeps"): base_paths[a*K+b], for
  /// problem key-places a < b (other entries empty), is the (x, y) polyline
  /// the base drives, whose length is the drive's distance.
  std::vector<std::vector<Eigen::Vector2d>> base_paths;
  /// With a robot, one per problem object and grasp (problem indices): the
  /// base pose (x, y, yaw) at the object's key-place and the arm's motion,
  /// whose time is that grasp's. None with the simple manipulator.
  struct ObjectMotion {
    int object = -1, grasp = -1;
    Eigen::Vector3d base = Eigen::Vector3d::Zero();
    motion::PickMotion motion;
  };
  std::vector<ObjectMotion> pick_motions;
  /// One per problem object that has a placement (none when the strategy
  /// is surfaces and the scene names no surface): where it is put down
  /// and the seconds that adds to each of its problem grasps (already in
  /// their times).
  struct ObjectPlacement {
    int object = -1;
    std::string surface;  ///< "" : put back where it was
    geometry::Pose pose = geometry::Pose::Identity();
    std::vector<double> seconds;  ///< per problem grasp
  };
  std::vector<ObjectPlacement> placements;
  double seconds_placement = 0;  ///< the placement stage

  /// (weight_unseen + weight_unreachable) / weight_total: what no plan finds.
  double share_lost() const;
  /// One line: that share, split, and how many objects cannot be picked.
  std::string loss_summary() const;
  /// Empty unless share_lost() > threshold or no object can be picked; then
  /// one line naming the main reason (the unseen weight as "camera cannot
  /// see", else the commonest unpickable reason) with counts, then the rest.
  std::string loss_warning(double threshold = 0.25) const;
  /// "main reason: ...; also: ..." (loss_warning's second part).
  std::string loss_reasons() const;
};

/// The pick motions of one object at its key-place (index into the
/// key-place set), each with the objects that must go first.
struct ObjectPicks {
  int keyplace = -1;  ///< -1: not pickable from any key-place of its container
  std::vector<Grasp> grasps;  ///< blocked_by: scene object indices
  std::vector<motion::PickMotion> motions;  ///< with a robot, one per grasp
  motion::PickFailure failure = motion::PickFailure::none;  ///< with a robot and no motion: why
};

/// Where a scene object is seen from (ProblemBuilder::object_views): at a
/// problem key-place once every occluder (scene object indices) is gone.
struct ObjectView {
  int keyplace = -1;           ///< problem key-place index
  std::vector<int> occluders;  ///< scene object indices (of ProblemBuilder::scene()), ascending
};

class ProblemBuilder {
 public:
  /// The scene's hidden objects (MovableObject::hidden) are set aside: the
  /// problem is what the robot knows, and they join it when revealed.
  ProblemBuilder(geometry::Scene scene, BuildOptions options = {}, RunContext ctx = {});
  ~ProblemBuilder();

  /// The scene as the robot knows it: the objects not hidden, in file
  /// order (as corrected: set_corrections), then those revealed so far
  /// (set_revealed), in that order.
  const geometry::Scene& scene() const { return scene_; }
  /// The scene's hidden objects, in file order (revealed or not).
  const std::vector<geometry::MovableObject>& hidden_objects() const { return hidden_; }
  /// Objects the robot has found beyond the known ones (the scene's hidden
  /// objects, or any it saw with their poses), replacing those given
  /// before; each must fit in the target's bounding box (validate_scene's
  /// rule) and have an id of its own. The key-places and base motions stay
  /// (the robot plans on with the places it has); cells, occluder sets,
  /// picks and the problem are rebuilt on the next call (Sec. 9's replan).
  /// With a robot the picks stage reuses every pick motion and every
  /// swept-volume check whose inputs are unchanged (the objects' poses and
  /// shapes, the static world), so it plans only the new objects' motions and
  /// sweeps only against what is new: the same bytes as a fresh build.
  void set_revealed(std::vector<geometry::MovableObject> objects);
  const std::vector<geometry::MovableObject>& revealed() const { return revealed_; }
  /// Known objects (the scene's not hidden, or revealed ones) found
  /// somewhere else or not there at all, replacing those given before
  /// (docs/execution.md, "Moved and missing objects"). A moved object takes
  /// its new pose (and container, when given) in its place in scene()'s
  /// order; a missing one leaves the scene. Kept across set_revealed (which
  /// must then still give every revealed object a correction names). As for
  /// set_revealed, the key-places and base motions stay and cells, occluder
  /// sets, picks and the problem are rebuilt on the next call. Error,
  /// naming the object and why, for an id that is not a known object
  /// (unknown, or hidden and not revealed), one given twice, a pose that is
  /// not finite or not a rotation, an unknown container, a moved object
  /// that overlaps a static part or another object (by more than 1 mm) or
  /// that stands on the floor outside every static's footprint
  /// (set_revealed's rule). On error nothing changes.
  void set_corrections(std::vector<geometry::ObjectCorrection> corrections);
  const std::vector<geometry::ObjectCorrection>& corrections() const { return corrections_; }
  /// Where scene object `object` (an index of scene()) is entirely seen
  /// from, by the occluder-set rule of the cells (its surface samples,
  /// the target's rule): views at the problem's key-places, with the
  /// objects in front of it. The simulator reveals a hidden object with it.
  std::vector<ObjectView> object_views(int object);
  const BuildOptions& options() const { return options_; }
  const RunContext& context() const { return ctx_; }
  /// New pick (and swept, simple-manipulator) settings: the pick stage and what follows are redone.
  void set_pick_options(const motion::PickOptions& picks, const motion::SweptOptions& swept,
                        const SimpleManipulatorOptions& simple);
  /// New base settings: only base motions and the problem are redone.
  void set_base_options(const motion::BaseOptions& base);
  /// Where progress goes, and the stop, for the stages still to run (the
  /// seed and threads stay: finished stages were built with them).
  void set_progress(ProgressCallback progress);
  void set_termination(const Termination& termination);

  const perception::CellSet& cells();
  const keyplaces::KeyplaceSet& keyplaces();
  const std::vector<std::vector<perception::CellView>>& views();
  const std::vector<ObjectPicks>& picks();
  /// Per scene object with a place, in scene order (docs/execution.md,
  /// "Placement"); run after picks.
  const std::vector<Placement>& placements();
  /// Strategy explored with placement surfaces: where `state.object` goes
  /// now (docs/execution.md, "Re-use of explored space"): the nearest pose
  /// in its container's region, at its own height and rotation, that
  /// breaks none of the four constraints in `state` and takes no longer
  /// than its place in placements() (the problem's bound), else that
  /// place. Error for another strategy, a state that does not fit the
  /// scene, or a bound place that `state` makes infeasible (an object put
  /// down elsewhere than chosen).
  Placement place_now(const ExploredState& state);
  /// Per cell of cells(): its index in problem()'s cells, or -1 when the
  /// problem dropped it as seen at the start, or -2 when no plan sees it
  /// (no view, or every view needs an object that cannot be picked).
  const std::vector<int>& problem_cells();
  /// A new placement strategy or settings: placements and the problem are redone.
  void set_placement_options(const PlacementOptions& placement);
  const motion::BaseMotions& base_motions();
  /// The problem (built once; later calls return the same).
  const Problem& problem();
  const BuildReport& report() const { return report_; }
  /// Stages computed so far, in order (for tests of reuse and for reports).
  const std::vector<std::string>& stages_run() const { return stages_run_; }

 private:
  struct Cache;
  void add_scan_times(Problem& p, const std::vector<perception::KeyplaceCamera>& kps, int offset);
  void assemble_objects(Problem& p, std::vector<int>& remap);
  void assemble_cells(Problem& p, const std::vector<int>& remap, int offset);
  void keep_base_paths(const motion::BaseMotions& base, std::size_t k);
  std::string meta_json(const std::vector<Eigen::Vector2d>& positions) const;

  const perception::RayScene& rays();

  geometry::Scene scene_;
  /// The scene with these corrections and revealed objects (validated);
  /// the caches that read the objects reset.
  void set_objects(std::vector<geometry::ObjectCorrection> corrections, std::vector<geometry::MovableObject> revealed);

  std::vector<geometry::MovableObject> known_;  ///< the scene's objects not hidden, as in the file
  std::vector<geometry::MovableObject> hidden_, revealed_;
  std::vector<geometry::ObjectCorrection> corrections_;
  BuildOptions options_;
  RunContext ctx_;
  BuildReport report_;
  std::vector<std::string> stages_run_;
  std::unique_ptr<Cache> cache_;
};

/// The robot a scene names (RobotSpec): null for the simple manipulator,
/// the default robot, or the URDF loaded with its chain; `search_paths`
/// resolve its package:// URIs.
std::shared_ptr<const robot::RobotModel> robot_for(const geometry::RobotSpec& spec,
                                                   const std::vector<std::string>& search_paths = {});

/// The robot a user names: "scene" (what the scene says), "default" (our
/// mobile manipulator), "simple" (Dogar's straight-line gripper), or a URDF
/// file (its chain found by RobotModel's rule). The CLI and Python use it.
std::shared_ptr<const robot::RobotModel> robot_named(const std::string& name, const geometry::Scene& scene,
                                                     const std::vector<std::string>& search_paths = {});

/// One-shot: ProblemBuilder(scene, options, ctx).problem().
Problem build_problem(const geometry::Scene& scene, const BuildOptions& options = {}, const RunContext& ctx = {},
                      BuildReport* report = nullptr);

}  // namespace objsearch::builder
