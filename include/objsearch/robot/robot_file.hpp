#pragma once
// A robot described once: a robot file (objsearch.robot/1, YAML; the format
// is docs/robot-format.md) names the URDF, optionally an SRDF, and what
// objsearch needs beyond them: the arm chain or SRDF group, the tool and
// camera, head and torso joints, the gripper, the rest pose and the speeds.
#include <string>
#include <vector>

#include "objsearch/robot/robot_model.hpp"

namespace objsearch::robot {

/// One robot fixed to another's link: an arm on a mobile base, a gripper on
/// an arm's flange.
struct Attachment {
  std::string urdf;  ///< a built-in name (objsearch_base, objsearch_gripper) or a resolved path; "" : none
  std::string at;    ///< the carrying link ("" : the built-in's mount frame)
  Pose origin = Pose::Identity();  ///< the carried robot's root in `at`'s frame
  bool given() const { return !urdf.empty(); }
};

struct RobotFile {
  std::string source;  ///< the robot file, for messages
  std::string urdf;    ///< resolved path of the arm's (or the whole robot's) URDF
  Attachment mount;    ///< the arm on this base
  Attachment gripper;  ///< this gripper on the arm (at: its flange link)
  RobotOptions options;  ///< options.speeds.given when the file sets speeds
};

/// The built-in mobile base and gripper (data/robots/objsearch_base.urdf,
/// objsearch_gripper.urdf, compiled into the library).
constexpr const char* kBuiltinBase = "objsearch_base";
constexpr const char* kBuiltinGripper = "objsearch_gripper";

/// Reads and checks a robot file; relative paths and package:// URIs
/// resolve against its folder, then `search_paths`, ROS_PACKAGE_PATH and
/// AMENT_PREFIX_PATH. Throws Error naming the file, the line and the field.
RobotFile read_robot_file(const std::string& path, const std::vector<std::string>& search_paths = {});

/// The robot a robot file describes: with a mount or a gripper, the URDFs
/// joined into one (the SRDF then describes the arm's links only).
RobotModel load_robot(const RobotFile& file);

/// The file's text (objsearch.robot/1): read_robot_file of it gives `file`
/// back. Paths are written as resolved (absolute).
std::string robot_file_text(const RobotFile& file);
/// Writes robot_file_text to `path` through a temporary file and a rename,
/// so a failure leaves nothing half-written.
void write_robot_file(const RobotFile& file, const std::string& path);

/// Is `path` a robot file (a .yaml/.yml name) rather than a URDF?
bool is_robot_file(const std::string& path);

}  // namespace objsearch::robot
