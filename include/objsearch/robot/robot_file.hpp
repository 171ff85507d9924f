#pragma once
// A robot described once: a robot file (objsearch.robot/1, YAML; the format
// is docs/robot-format.md) names the URDF, optionally an SRDF, and what
// objsearch needs beyond them: the arm chain or SRDF group, the tool and
// camera, head and torso joints, the gripper, the rest pose and the speeds.
#include <string>
#include <vector>

#include "objsearch/robot/robot_model.hpp"

namespace objsearch::robot {

struct RobotFile {
  std::string source;  ///< the robot file, for messages
  std::string urdf;    ///< resolved path
  RobotOptions options;  ///< options.speeds.given when the file sets speeds
};

/// Reads and checks a robot file; relative paths and package:// URIs
/// resolve against its folder, then `search_paths`, ROS_PACKAGE_PATH and
/// AMENT_PREFIX_PATH. Throws Error naming the file, the line and the field.
RobotFile read_robot_file(const std::string& path, const std::vector<std::string>& search_paths = {});

/// The robot a robot file describes.
RobotModel load_robot(const RobotFile& file);

/// Is `path` a robot file (a .yaml/.yml name) rather than a URDF?
bool is_robot_file(const std::string& path);

}  // namespace objsearch::robot
