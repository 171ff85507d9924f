#pragma once
// A robot read from URDF (urdfdom): its links with collision geometry, its
// joints with limits, a mobile base (the URDF's planar joint, or a virtual
// SE(2) base under the root link when it has none), the arm chain from a
// named base link to a named tool frame, and the camera link. Forward
// kinematics with Eigen. No urdfdom type appears here.
//
// Frames: the base configuration is (x, y, yaw) of the robot's root on the
// floor; arm configurations q are the movable joints of the arm chain, in
// chain order (root to tool). Joints off the chain stay at 0 (clamped into
// their limits).
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "objsearch/geometry/shape.hpp"

namespace objsearch::robot {

using geometry::Pose;
using geometry::Vec3;

enum class JointType { Fixed, Revolute, Continuous, Prismatic, Planar, Floating };

struct Srdf;

struct RobotJoint {
  std::string name;
  JointType type = JointType::Fixed;
  int parent_link = -1;
  int child_link = -1;
  Pose origin = Pose::Identity();  ///< child joint frame in the parent link frame
  Vec3 axis = Vec3::UnitZ();        ///< unit, in the joint frame
  double lower = 0.0, upper = 0.0;  ///< radians or metres (continuous: -pi..pi)
  double velocity = 0.0;            ///< URDF velocity limit (0: none given)
  /// Mimic: value = mimic_multiplier * value(mimic_joint) + mimic_offset.
  int mimic_joint = -1;
  double mimic_multiplier = 1.0, mimic_offset = 0.0;
  bool movable() const { return type == JointType::Revolute || type == JointType::Continuous || type == JointType::Prismatic; }
};

struct RobotLink {
  std::string name;
  int parent_joint = -1;  ///< -1: the root link
  std::vector<geometry::Shape> shapes;  ///< collision geometry
  std::vector<Pose> shape_poses;        ///< in the link frame
  /// Radius of a ball about the link frame's origin holding all its shapes
  /// (0 without geometry).
  double radius = 0.0;
};

/// How fast the robot moves, when its description says (else the builder's
/// PickOptions and BaseOptions decide).
struct RobotSpeeds {
  bool given = false;
  double joint = 0.5235987755982988;  ///< rad/s, revolute arm joints (the joint that moves most sets the pace)
  double prismatic = 0.05;            ///< m/s, a torso lift in the arm chain
  double base = 0.2;                  ///< m/s
  double head = 1.0;                  ///< rad/s
  double torso = 0.05;                ///< m/s, moving the camera up and down to scan
};

/// How a robot is read: its URDF's chain and frames, and what an SRDF or a
/// robot file (objsearch.robot/1, robot_file.hpp) adds.
struct RobotOptions {
  std::string base_link;    ///< root of the arm chain; "" : the SRDF group's, else the root link (or the planar joint's child)
  std::string tool_frame;   ///< end of the arm chain; "" : the SRDF end effector's or group's tip, else the one leaf chain
  std::string camera_link;  ///< "" : none, or a link whose name contains "camera" if exactly one does
  /// Folders that package://NAME/... URIs are resolved against (as NAME/...),
  /// after the URDF's own folder for relative URIs; then ROS_PACKAGE_PATH
  /// and AMENT_PREFIX_PATH.
  std::vector<std::string> search_paths;
  bool load_meshes = true;  ///< false: skip mesh geometry (kinematics only)
  /// Meshes collide as their convex hulls (Qhull): they contain the mesh, so
  /// no contact is missed, at a fraction of the cost for detailed meshes.
  bool convex_meshes = false;
  /// With convex_meshes, at most this many vertices per hull
  /// (geometry::bounded_hull, still containing the mesh); 0: the exact hull.
  int hull_vertices = 0;

  /// An SRDF: its group's chain (base_link, tip_link), an end effector's
  /// parent link as the tool frame, a group_state as the rest pose, a
  /// virtual joint for the base, and its disabled collision pairs instead
  /// of guessed ones.
  std::string srdf;
  /// The links the SRDF was written for (an arm mounted on a base, a
  /// gripper added: the arm's links); empty: all. Self pairs with another
  /// link are guessed, and the SRDF's virtual joints are ignored (the mount
  /// is the base).
  std::vector<std::string> srdf_links;
  std::string group;       ///< SRDF planning group of the arm ("" : none)
  std::string rest_state;  ///< SRDF group_state for the rest pose ("" : none)
  /// Joint values at rest: arm joints start there, joints off the arm chain
  /// (another arm, fingers, head) are held there. Over rest_state's.
  std::map<std::string, double> joint_values;
  /// The tool frame is this pose in the tool_frame link (a grasp point past
  /// a flange); identity: the link itself.
  Pose tool_offset = Pose::Identity();
  /// Joints for seeing and reaching: a pan/tilt head, a torso lift.
  std::string head_pan_joint, head_tilt_joint, torso_joint;
  Vec3 camera_axis = Vec3::UnitX();  ///< the optical axis in the camera link frame (UnitZ for a ROS optical frame)
  Vec3 approach_axis = Vec3::UnitZ();  ///< the grasp's approach direction in the tool frame
  Vec3 closing_axis = Vec3::UnitY();   ///< the fingers' closing direction in the tool frame
  double gripper_opening = 0.0;        ///< m between the open fingers' inner faces; 0: not known (no width check)
  RobotSpeeds speeds;
};

class RobotModel {
 public:
  /// Reads a URDF file; throws objsearch::Error naming the file and what is
  /// wrong (unknown link, missing mesh with every path tried, ...).
  static RobotModel load(const std::string& urdf_path, const RobotOptions& options = {});
  /// From URDF text; `base_dir` resolves relative mesh URIs.
  static RobotModel from_string(const std::string& urdf_xml, const std::string& base_dir,
                                const RobotOptions& options = {}, const std::string& source = "<string>");
  /// Our default mobile manipulator (data/robots/objsearch_mm.urdf, built
  /// in): the chain from the floor through the torso lift to the tool.
  static RobotModel default_robot();
  /// Its 6R arm alone: the chain from arm_base_link, the torso held up.
  static RobotModel default_arm();

  const std::string& name() const { return name_; }
  const std::vector<RobotLink>& links() const { return links_; }
  const std::vector<RobotJoint>& joints() const { return joints_; }
  int link_index(const std::string& name) const;  ///< -1 when absent
  int joint_index(const std::string& name) const;  ///< -1 when absent
  std::vector<std::string> link_names() const;
  std::vector<std::string> arm_joint_names() const;

  /// True when the URDF has a planar (or floating) joint for the base; else
  /// the base is virtual. Either way base configurations are (x, y, yaw).
  bool has_base_joint() const { return base_joint_ >= 0; }
  int root_link() const { return root_link_; }
  int arm_base_link() const { return arm_base_link_; }
  int tool_link() const { return tool_link_; }
  int camera_link() const { return camera_link_; }  ///< -1: none
  int head_pan_joint() const { return head_pan_joint_; }    ///< -1: none
  int head_tilt_joint() const { return head_tilt_joint_; }  ///< -1: none
  int torso_joint() const { return torso_joint_; }          ///< -1: none
  const Vec3& camera_axis() const { return camera_axis_; }
  const Vec3& approach_axis() const { return approach_axis_; }
  const Vec3& closing_axis() const { return closing_axis_; }
  double gripper_opening() const { return gripper_opening_; }
  /// How far the collision geometry that moves with the tool (hand,
  /// fingers) reaches past the tool point along the approach axis, m (0
  /// when none does): a grasp from above holds the tool at least this high
  /// over the object's support.
  double hand_reach() const { return hand_reach_; }
  /// A bound on how far from the arm base frame's origin the tool frame gets:
  /// the joint offsets along the chain plus prismatic travel (triangle
  /// inequality). A pose farther than this has no IK solution.
  double arm_reach() const { return arm_reach_; }
  const RobotSpeeds& speeds() const { return speeds_; }
  /// The SRDF's virtual joint is fixed: the robot does not drive.
  bool fixed_base() const { return fixed_base_; }
  /// Link pairs never checked against each other (from the SRDF), sorted
  /// (smaller index first); empty: guessed (see self_collision_rule).
  const std::vector<std::pair<int, int>>& disabled_collisions() const { return disabled_collisions_; }
  bool has_srdf() const { return !srdf_source_.empty(); }
  /// Every file read to make it, resolved: the robot file, URDFs, the SRDF,
  /// meshes (none for the built-in robot).
  std::vector<std::string> files() const;
  /// Files read before the URDF (a robot file, mounted URDFs): loaders add them.
  void add_source_files(const std::vector<std::string>& files);
  /// Does the SRDF decide the self pair (a, b)? Both links are ones it
  /// describes (RobotOptions::srdf_links).
  bool srdf_decides(int a, int b) const {
    return has_srdf() && (srdf_scope_.empty() || (srdf_scope_[a] && srdf_scope_[b]));
  }
  /// Where the self-collision pairs come from, in words (for reports).
  std::string self_collision_rule() const;
  /// Value of any joint when the arm is at q (arm joints from q, the others
  /// held or mimicking).
  double joint_value_at(int joint, const Eigen::VectorXd& q) const { return joint_value(joint, q); }
  /// Does the joint move with the arm (an arm joint, or mimicking one)?
  bool driven(int joint) const { return driver_[joint] >= 0; }
  /// Does the pose of one link relative to the other depend on the arm
  /// (some driven joint on the tree path between them)?
  bool moves_relative(int link_a, int link_b) const;

  /// Movable joints of the arm chain (indices into joints()), root to tool.
  const std::vector<int>& arm_joints() const { return arm_joints_; }
  int dof() const { return static_cast<int>(arm_joints_.size()); }
  Eigen::VectorXd lower() const;
  Eigen::VectorXd upper() const;
  /// URDF velocity limits of the arm joints (0 where none was given).
  Eigen::VectorXd velocity_limits() const;
  /// q clamped into the limits (continuous joints wrapped into -pi..pi).
  Eigen::VectorXd clamp(const Eigen::VectorXd& q) const;
  /// The same in place (IK's inner loop: no allocation).
  void clamp_in_place(Eigen::Ref<Eigen::VectorXd> q) const;
  /// Does arm joint i (index into the configuration) turn more than a full
  /// circle within its limits? Then q[i] and q[i] +- 2 pi are one pose.
  bool turns_past_circle(int i) const;
  /// q with each such joint moved by whole turns, within its limits, to
  /// the value nearest ref's: the same link poses, the shortest way from ref.
  Eigen::VectorXd nearest_turn(const Eigen::VectorXd& q, const Eigen::VectorXd& ref) const;
  /// Rest configuration of the arm (default: 0 clamped into the limits).
  const Eigen::VectorXd& rest() const { return rest_; }
  void set_rest(const Eigen::VectorXd& q);
  /// Links whose pose depends on the arm joints (descendants of the first
  /// arm joint): the ones a pick motion moves.
  const std::vector<int>& arm_links() const { return arm_links_; }

  // ---- kinematics --------------------------------------------------------
  /// World pose of every link, base at (x, y, yaw), arm at q.
  void link_poses(const Eigen::Vector3d& base, const Eigen::VectorXd& q, std::vector<Pose>& out) const;
  /// World pose of the arm base link (independent of q).
  Pose arm_base_pose(const Eigen::Vector3d& base) const;
  /// Tool frame in the arm base link frame.
  Pose arm_fk(const Eigen::VectorXd& q) const;
  /// World pose of the tool frame: arm_base_pose(base) * arm_fk(q).
  Pose tool_pose(const Eigen::Vector3d& base, const Eigen::VectorXd& q) const;
  /// Geometric Jacobian of the tool (rows: linear then angular velocity, in
  /// the arm base link frame) at q.
  Eigen::Matrix<double, 6, Eigen::Dynamic> arm_jacobian(const Eigen::VectorXd& q) const;
  /// arm_fk and arm_jacobian in one pass (IK's inner loop): `jac` must be
  /// 6 x dof(). No allocation.
  void arm_fk_jacobian(const Eigen::Ref<const Eigen::VectorXd>& q, Pose& tool,
                       Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> jac) const;

  /// A bound on how far any point of `link` (its collision geometry) moves
  /// when the arm goes linearly in joint space from q to q + dq:
  /// sum over arm joints j of |dq_j| * r(j, link), with r the largest
  /// distance from joint j's axis to the link's geometry over every
  /// configuration (revolute), or 1 (prismatic). `extra_radius` widens the
  /// link's ball (a carried object).
  /// r(j, link) = (sum of the lengths of the joint-origin translations from
  /// joint j down to the link's frame, plus the travel of prismatic joints
  /// on the way) + link radius + extra_radius: the triangle inequality along
  /// the chain. Mimic joints driven by j add their own term times
  /// |multiplier|. 0 for links that no arm joint moves.
  double displacement_bound(int link, const Eigen::VectorXd& dq, double extra_radius = 0.0) const;

 private:
  /// Built from links_/joints_ (filled by the URDF reader): the tree order,
  /// base joint, arm chain, camera, rest and the reach tables. Throws Error
  /// prefixed with `source`.
  void finish(const RobotOptions& options, const std::string& source);
  // The steps of finish(), in order.
  std::vector<std::vector<int>> order_tree(const std::string& source);  ///< root, order_; returns child joints per link
  void choose_frames(const RobotOptions& options, const std::vector<std::vector<int>>& children,
                     const std::string& source);  ///< arm base, tool and camera links
  void build_chain(const std::string& source);    ///< chain_, arm_joints_, arm_index_
  /// fixed_value_ (given values for joints off the chain), driver_, drive_factor_, arm_links_
  void resolve_joint_values(const std::map<std::string, double>& values, const std::string& source);
  void add_tool_offset(RobotOptions& options, const std::string& source);  ///< a fixed link at tool_offset; tool_frame becomes it
  void apply_srdf(const Srdf& srdf, const std::vector<std::string>& scope, const std::string& source);    ///< virtual joint, disabled pairs
  void build_reach_tables();                      ///< chain_reach_, ball_weight_, slide_weight_
  void compile_chain();                           ///< arm_steps_, arm_tail_, arm_reach_
  void apply_description(const RobotOptions& options, const std::string& source);  ///< head, torso, gripper, rest, SRDF pairs
  void measure_hand();  ///< hand_reach_
  bool is_ancestor(int above, int link) const;
  double joint_travel(int joint) const;  ///< largest |value| of a prismatic joint (0 otherwise)
  std::string name_;
  std::vector<RobotLink> links_;
  std::vector<RobotJoint> joints_;
  int root_link_ = -1, arm_base_link_ = -1, tool_link_ = -1, camera_link_ = -1, base_joint_ = -1;
  int head_pan_joint_ = -1, head_tilt_joint_ = -1, torso_joint_ = -1;
  Vec3 camera_axis_ = Vec3::UnitX(), approach_axis_ = Vec3::UnitZ(), closing_axis_ = Vec3::UnitY();
  double gripper_opening_ = 0.0, hand_reach_ = 0.0, arm_reach_ = 0.0;
  RobotSpeeds speeds_;
  bool fixed_base_ = false;
  std::vector<std::pair<int, int>> disabled_collisions_;
  std::string srdf_source_;
  std::vector<std::string> source_files_;  ///< URDFs and robot files read (files() adds the SRDF and meshes)
  std::vector<char> srdf_scope_;  ///< per link: described by the SRDF (empty: all)
  std::vector<int> arm_joints_;
  std::vector<int> arm_links_;
  Eigen::VectorXd rest_;
  // Implementation may add members (topological order, chain radii, ...).
  std::vector<int> order_;                      ///< joints parent before child
  std::vector<std::vector<double>> chain_reach_;  ///< [arm joint][link]: r without the link ball
  /// [arm joint][link]: weight of the link ball (sum of |multiplier| of the
  /// revolute joints it drives that move the link) and of prismatic travel.
  std::vector<std::vector<double>> ball_weight_, slide_weight_;
  std::vector<int> chain_;        ///< every joint from the arm base link to the tool link, in order
  std::vector<int> arm_index_;    ///< [joint]: its index in q, or -1
  std::vector<int> driver_;       ///< [joint]: the index in q that drives it (itself or through mimic), or -1
  std::vector<double> drive_factor_;  ///< [joint]: d value / d q[driver_]
  std::vector<double> fixed_value_;   ///< [joint]: its value when no arm joint drives it
  /// A joint of the arm chain that some arm joint drives, with every fixed
  /// (or held) joint before it folded into its origin; value =
  /// factor * q[column] + offset. Revolute: R_o R(axis, v) =
  /// cos v R_o + sin v R_o [axis]x + (1 - cos v) (R_o axis) axis^T.
  struct ArmStep {
    Eigen::Matrix3d rot, rot_cross;  ///< R_o and R_o [axis]x
    Vec3 trans, axis, rot_axis;      ///< origin translation, axis, R_o axis
    int column;
    double factor, offset;
    bool prismatic;
  };
  std::vector<ArmStep> arm_steps_;
  Pose arm_tail_ = Pose::Identity();  ///< fixed joints after the last step
  double joint_value(int joint, const Eigen::VectorXd& q) const;
  Pose joint_motion(int joint, double value) const;
  Pose base_motion(const Eigen::Vector3d& base) const;  ///< the root's world pose, or the base joint's motion
};

}  // namespace objsearch::robot
