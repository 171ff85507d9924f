#pragma once
// What the static-furniture reader (urdf_static.cpp) and the robot reader
// (cpp/robot/urdf_robot.cpp) share about urdfdom: its poses as Eigen poses,
// its geometry as our shapes (meshes found through resolve_resource), and
// which elements of a link count as its collision geometry. Internal: it
// names urdfdom types, so it stays out of include/.
#include <memory>
#include <string>
#include <vector>

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include "objsearch/geometry/shape.hpp"

namespace objsearch::geometry::urdf_detail {

Pose to_pose(const urdf::Pose& p);

/// Our shape for a URDF geometry of link `link`. Meshes are resolved against
/// `dir` (the URDF's folder) and `search_paths`, then read with assimp at the
/// URDF's scale; a missing mesh throws Error naming `source`, the link, the
/// URI and every path tried.
Shape to_shape(const urdf::Geometry& g, const std::string& source, const std::string& link, const std::string& dir,
               const std::vector<std::string>& search_paths);

/// (geometry, origin) of a link's collision elements, or of its visual ones
/// when it has no collision element (furniture models often have only
/// visuals). Older urdfdom filled only the single collision/visual member.
struct GeometryElement {
  std::shared_ptr<urdf::Geometry> geometry;
  urdf::Pose origin;
};
std::vector<GeometryElement> collision_geometry(const urdf::Link& link);

/// urdfdom's parse with its console lines caught (they went to stderr ahead
/// of our error): a URDF it cannot read throws Error naming `source` and
/// what urdfdom said.
urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& xml, const std::string& source);

}  // namespace objsearch::geometry::urdf_detail
