#pragma once
// One URDF from two: an arm on a mobile base, a gripper on an arm's flange.
// The child robot's root link is fixed to a link of the parent by a new
// joint; every link, joint and material of both is kept, by name. Parsed
// and written with tinyxml2.
#include <string>
#include <vector>

#include "objsearch/geometry/mesh.hpp"

namespace objsearch::robot::detail {

struct UrdfText {
  std::string xml;     ///< the URDF
  std::string dir;     ///< where its relative mesh paths start ("" : none)
  std::string source;  ///< for messages
};

/// `child` fixed to `parent`'s link `at` with `origin` (child root in
/// `at`'s frame). Relative mesh filenames of both become absolute, so the
/// result needs no folder. Throws Error naming both sources when `at` is
/// not a link of the parent, when a link or joint name is in both, or when
/// either is not a URDF. The result's robot is called `name`.
UrdfText mount_urdf(const UrdfText& parent, const std::string& at, const UrdfText& child,
                    const geometry::Pose& origin, const std::string& name);

/// The names of the URDF's links.
std::vector<std::string> urdf_link_names(const UrdfText& urdf);

/// A URDF file's text and folder; Error naming the file when unreadable.
UrdfText read_urdf_text(const std::string& path);

}  // namespace objsearch::robot::detail
