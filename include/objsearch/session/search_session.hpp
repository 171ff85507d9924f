#pragma once
// A search session (docs/execution.md): the plan executed step by step from
// outside (a robot's control loop, a simulator). next_step() says what to do
// next; observe() says what happened; the session keeps where the robot
// stands, what it has removed and which cells it has seen (the target is
// not in them), and plans again, from that state, when an observation
// departs from what the plan assumed. Planning again means planning the
// residual problem (residual_problem()) with any registered planner.
//
// The session is in objsearch::core: it needs the problem and the planners
// only. The motions of a built scene come in as plain data (StepMotions);
// objsearch/session/build_motions.hpp makes them from a BuildReport.
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "objsearch/planners/parameters.hpp"
#include "objsearch/problem/plan.hpp"
#include "objsearch/problem/problem.hpp"

namespace objsearch::session {

inline constexpr const char* kSessionFormat = "objsearch.session/1";

/// One joint-space waypoint list (the arm moves linearly between waypoints).
using JointWaypoints = std::vector<std::vector<double>>;

/// The arm motion of one object and grasp, from a build with a robot.
struct PickMotionData {
  int object = -1;  ///< problem object index
  int grasp = -1;   ///< index into the object's grasps
  std::array<double, 3> base{0.0, 0.0, 0.0};  ///< base pose (x, y, yaw) at the object's key-place
  JointWaypoints approach;  ///< rest -> grasp
  JointWaypoints retreat;   ///< grasp -> rest, carrying the object
  /// The carried object in the tool frame: a 4x4 matrix, column-major.
  std::array<double, 16> object_in_tool{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  double time = 0.0;  ///< the motion's time (the grasp's time in the problem)
};

/// A pose as x, y, z and a unit quaternion w, x, y, z (world frame).
using PoseArray = std::array<double, 7>;
inline constexpr PoseArray kIdentityPose{0, 0, 0, 1, 0, 0, 0};

/// Where a build puts an object down after its pick (docs/execution.md,
/// "Placement"), in problem indices.
struct PlacementData {
  int object = -1;             ///< problem object index
  std::string surface;         ///< placement surface id; "": put back where it was
  PoseArray pose = kIdentityPose;
  std::vector<double> seconds;  ///< per grasp of the object: the share of its time that is the placement
};

/// The motions behind a built problem's numbers, in problem indices. Empty
/// (no motions) for a problem read from a file.
struct StepMotions {
  /// base_paths[a * K + b] for key-places a < b: the (x, y) polyline the
  /// base drives between them (other entries empty). Empty: no base paths.
  std::vector<std::vector<std::array<double, 2>>> base_paths;
  std::size_t keyplaces = 0;  ///< K of base_paths
  std::vector<PickMotionData> picks;  ///< with a robot; empty with Dogar's simple manipulator
  std::vector<PlacementData> placements;  ///< one per placed object; empty: no placement modelled

  bool empty() const { return base_paths.empty() && picks.empty() && placements.empty(); }
};

/// What the robot is to do next.
struct Action {
  enum class Kind {
    move,  ///< drive to key-place `target` (a viewpoint: drive there and look)
    pick,  ///< pick object `target` (at the key-place the robot stands at)
    done,  ///< nothing: the search is over (`done_reason` says why)
  };
  Kind kind = Kind::done;
  int target = -1;        ///< key-place index (move) or object index (pick) of the session's problem
  std::string target_id;  ///< its id
  /// Problem time of the step: the travel time, or the shortest grasp free now.
  double duration = 0.0;
  /// Pick: the grasp that time is for (the shortest free one, lowest index on a tie).
  int grasp = -1;
  /// The index of this action among the steps done so far (0 first).
  int step = 0;
  /// "found" (the target was seen) or "exhausted" (every cell seen, no
  /// target: the prior was wrong); empty unless kind is done.
  std::string done_reason;

  // With motions (a built scene) only:
  bool has_motion = false;
  std::vector<std::array<double, 2>> base_path;  ///< move: from here to the target key-place
  PickMotionData pick_motion;                     ///< pick: the grasp's motion
  /// Pick, with a build's placements: where the object is to be put down
  /// (its time, placement_time, is inside `duration`).
  bool has_placement = false;
  std::string placement_surface;  ///< "" : in its container (back where it was, or explored space)
  PoseArray placement_pose = kIdentityPose;
  double placement_time = 0.0;
  /// The place was chosen now (SearchSession::set_placer): `duration` is
  /// the grasp's time less (placement_bound - placement_time), where
  /// placement_bound is the problem's (the planned place's) time.
  bool placement_chosen = false;
  double placement_bound = 0.0;
};
const char* to_string(Action::Kind kind);

/// What happened in the step next_step() returned. (Objects revealed,
/// found elsewhere or missing come as a rebuilt problem, update_problem:
/// docs/execution.md.)
struct Observation {
  bool target_found = false;  ///< the target was seen during or at the end of the step
  /// A pick that did not take the object away (it is still where it was,
  /// the robot where it stood). Only for a pick.
  bool pick_failed = false;
  /// Seconds the step took; negative: the problem's duration.
  double duration = -1.0;
  /// A pick that did not fail: where the object was really put down
  /// (recorded, not checked: docs/execution.md). Not given: the action's
  /// placement_pose, when it has one.
  bool placed = false;
  PoseArray placed_pose = kIdentityPose;
};

class SearchSession;

/// A place chosen when a pick is handed out (re-use of explored space,
/// docs/execution.md): where, and the seconds it adds to the pick.
struct PlacementChoice {
  std::string surface;  ///< as Action::placement_surface
  PoseArray pose = kIdentityPose;
  double seconds = 0.0;  ///< at most the action's planned placement_time
};
/// Chooses a pick's place from the session's state (before the pick) and
/// the action as planned (its placement the problem's, a bound).
using Placer = std::function<PlacementChoice(const SearchSession& session, const Action& planned)>;

/// How the session plans.
struct SessionOptions {
  /// A registered planner; empty: default_planner(problem).
  std::string planner;
  ParameterValues settings;
  double time_limit = 0.0;  ///< s per planning call; <= 0: none
  long long max_expansions = -1;
  std::uint64_t seed = 1;
  /// Plan again after an observation the plan did not assume (true), or
  /// keep executing the old plan, retrying a failed pick (false: the
  /// baseline replanning is checked against).
  bool replan = true;
};

/// A step done, as the session's history keeps it.
struct DoneStep {
  Action::Kind kind = Action::Kind::move;
  /// Key-place or object index; -1 for a failed pick of an object that has
  /// left the problem since (found missing): then `gone_id` names it.
  int target = -1;
  std::string gone_id;
  double duration = 0.0;   ///< seconds it took (observed, or the problem's)
  bool pick_failed = false;
  bool target_found = false;
  std::size_t cells_seen = 0;  ///< cells newly seen at its end
  /// A pick that took the object away and put it down (observed, or the
  /// planned placement): where.
  bool placed = false;
  PoseArray placed_pose = kIdentityPose;
};

/// The residual problem of a state: what is left to search. Its objects are
/// the ones not removed (occluders and blockers that were removed dropped),
/// its cells the ones not seen (weights kept as they are: planners and
/// expected times divide by the total, which conditions the prior on "not
/// in the cells seen"), its key-places and travel times the original ones,
/// and it starts where the robot stands. Plans on it are translated back
/// with `object_of`.
struct Residual {
  Problem problem;
  std::vector<int> object_of;  ///< residual object index -> original index
  std::vector<int> cell_of;    ///< residual cell index -> original index
};

/// Builds the residual problem (validated; Error naming the state when it is
/// not a valid problem, e.g. no cell left). `removed` per object, `seen` per
/// cell, `at` a key-place index.
Residual residual_problem(const Problem& problem, int at, const std::vector<bool>& removed,
                          const std::vector<bool>& seen);

/// The cells a robot standing at `at` with `removed` gone sees (in cell
/// order): those with a view at `at` whose occluders are all removed.
std::vector<int> visible_cells(const Problem& problem, int at, const std::vector<bool>& removed);

class SearchSession {
 public:
  /// Plans `problem` (validated first) with `options`. Error for an unknown
  /// planner or setting, or motions that do not fit the problem.
  SearchSession(Problem problem, SessionOptions options = {}, StepMotions motions = {});
  /// The same starting from `initial`, a plan of `problem` (a simulator
  /// plans once and runs many sessions); evaluated first (Error when illegal
  /// or incomplete).
  SearchSession(Problem problem, const Plan& initial, SessionOptions options = {}, StepMotions motions = {});

  /// The next action: the current plan's next step, after planning the
  /// residual problem again when an observation asked for it. Calling it
  /// twice without observe() returns the same action. Error when the
  /// planner finds no plan (the state is unchanged: call again). `cancel`
  /// (may be null) stops a planning call: Stopped, state unchanged.
  Action next_step(const std::atomic<bool>* cancel = nullptr);
  /// What happened in the action next_step() returned (Error without one,
  /// or for pick_failed after a move).
  void observe(const Observation& observation);
  /// The world is not what the problem said (Dogar Sec. 9: an object was
  /// revealed; or a known object is elsewhere or not there): `updated` is
  /// the problem of the world as now known (the builder's, rebuilt:
  /// ProblemBuilder::set_revealed, set_corrections), with the same
  /// key-places and every object the search has picked, by id. The state
  /// carries over by id: where the robot stands, what is removed; the
  /// cells seen are those some state so far shows in `updated` (the
  /// history replayed: a cell the revealed object hides was not seen after
  /// all). A failed pick of an object `updated` no longer has (missing)
  /// stays in the history by id (DoneStep::gone_id). next_step() then
  /// plans again, unless `updated` is the problem the session had (a
  /// correction that changed no cell, view or pick); with replan=false the
  /// old plan goes on while its steps are legal. Error with a step
  /// pending, after the search is over, or for a problem that does not fit
  /// the state.
  void update_problem(Problem updated, StepMotions motions = {});
  /// The same for known objects that may have moved at any moment of the
  /// search (someone moved them), not the map wrong from the start: the
  /// history cannot be replayed, since before the unknown moment the
  /// objects stood where the session had them. `cell_of_old` gives, per
  /// cell of `updated`, the session's cell it is (-1: none; the scene layer
  /// matches them by pose). A cell keeps its state when its views (by
  /// key-place and occluder ids) are the same in both problems (no move
  /// changes what it takes to see it); any other cell counts as seen only
  /// if it is in view now. Sound whenever the objects moved; it searches
  /// again what the replay would have counted seen. Error also for a
  /// cell_of_old that does not fit. After it, update_problem (a reveal,
  /// a correction read as the map wrong) replays only the states from this
  /// one on (before it the object may have stood elsewhere); saved as
  /// "moved_since".
  void update_problem_moved(Problem updated, const std::vector<int>& cell_of_old, StepMotions motions = {});
  int problem_updates() const { return updates_; }  ///< update_problem calls so far
  /// Picks with a planned placement get their place from `placer` when
  /// handed out (an Error if it takes longer than planned: the plan's
  /// times are bounds). Not saved: set it again after load(). Empty: the
  /// planned places.
  void set_placer(Placer placer);
  /// The objects the scene layer revealed so far (Dogar Sec. 9), as it
  /// gave them to ProblemBuilder::set_revealed: a JSON list of the scene
  /// format's `objects` entries (geometry::objects_from_yaml reads it),
  /// kept as given, so that a restart rebuilds the same problem. The
  /// session does not read it; it is saved (key "revealed") and loaded.
  /// Error unless a JSON list ("" or [] : none).
  void set_revealed_objects(const std::string& json_list);
  const std::string& revealed_objects() const { return revealed_; }
  /// The "revealed" list of a saved session file ("" : none), read before
  /// loading it: the caller rebuilds the problem with those objects, then
  /// load()s the file for that problem.
  static std::string saved_revealed_objects(const std::string& path);
  /// The same for the known objects the scene layer corrected (found
  /// elsewhere or missing: ProblemBuilder::set_corrections), as a JSON list
  /// of geometry::corrections_from_yaml's entries, kept as given; saved as
  /// "corrected" (apply_corrections sets it).
  void set_corrected_objects(const std::string& json_list);
  const std::string& corrected_objects() const { return corrected_; }
  static std::string saved_corrected_objects(const std::string& path);

  const Problem& problem() const { return problem_; }
  const SessionOptions& options() const { return options_; }
  bool finished() const { return finished_; }
  bool found() const { return found_; }
  int keyplace() const { return at_; }                      ///< where the robot stands
  const std::vector<bool>& removed() const { return removed_; }  ///< per object
  const std::vector<bool>& seen() const { return seen_; }        ///< per cell
  double elapsed() const { return elapsed_; }  ///< seconds of the steps done
  /// The prior's weight not seen yet, over its total.
  double remaining_share() const;
  int replans() const { return replans_; }  ///< plans made after the first
  double planning_time_s() const { return planning_time_s_; }  ///< every planning call's
  /// The plan being executed (on the residual problem it was made for, its
  /// steps translated to this problem's indices) and how many of its steps
  /// are done.
  const Plan& plan() const { return plan_; }
  std::size_t plan_position() const { return cursor_; }
  /// Will next_step() plan again first?
  bool replan_pending() const { return needs_replan_; }
  const std::vector<DoneStep>& history() const { return history_; }
  /// The residual problem of the current state (Error once no cell is left).
  Residual residual() const;

  /// The state as objsearch.session/1 JSON (docs/execution.md).
  std::string to_json(int indent = 1) const;
  /// Writes to_json() atomically (a temporary file, then a rename).
  void save(const std::string& path) const;
  /// A session from to_json() text for the same problem (Error when the file
  /// was written for another problem, naming both). `motions` as for the
  /// constructor; the options are the file's.
  static SearchSession from_json(Problem problem, const std::string& text, StepMotions motions = {},
                                 const std::string& source = "<session>");
  static SearchSession load(Problem problem, const std::string& path, StepMotions motions = {});

 private:
  SearchSession(Problem problem, SessionOptions options, StepMotions motions, int);  // state only, no plan
  void plan_residual(const std::atomic<bool>* cancel);
  void update(Problem updated, StepMotions motions, const std::vector<int>* cell_of_old);
  void set_plan(Plan plan, const std::vector<int>& object_of);
  std::size_t see_here();
  Action make_action(const Step& step) const;
  /// make_action with the placer's place (the action handed out).
  Action chosen_action(const Step& step) const;
  static void check_motions(const Problem& problem, const StepMotions& motions);

  Problem problem_;
  SessionOptions options_;
  StepMotions motions_;
  int at_ = 0;
  std::vector<bool> removed_, seen_;
  double elapsed_ = 0.0;
  bool finished_ = false, found_ = false, exhausted_ = false;
  bool needs_replan_ = false, pending_ = false;
  Plan plan_;
  std::size_t cursor_ = 0;
  int plans_ = 0, replans_ = 0, updates_ = 0;
  double planning_time_s_ = 0.0;
  std::vector<DoneStep> history_;
  std::string revealed_;  ///< compact JSON list, "" : none
  std::string corrected_;  ///< compact JSON list, "" : none
  Placer placer_;
  std::optional<Action> pending_action_;  ///< the action handed out, while pending_
  /// States (0: the start, k: after step k) before this one are not
  /// replayed by update_problem: update_problem_moved's state (0: none).
  int moved_since_ = 0;
};

/// connected-components for Dogar's one-key-place problems, else
/// omega2-arastar (as the Python package's default_planner).
std::string default_planner(const Problem& problem);

/// A 64-bit FNV-1a hash of the problem's JSON (hex): what a saved session
/// was made for.
std::string problem_fingerprint(const Problem& problem);

}  // namespace objsearch::session
