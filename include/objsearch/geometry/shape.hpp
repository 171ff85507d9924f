#pragma once
// A shape as a scene file names it: a primitive or a mesh file. Shapes are
// in their own frame; a pose places them.
#include <string>

#include "objsearch/geometry/mesh.hpp"

namespace objsearch::geometry {

struct Shape {
  enum class Kind { Box, Cylinder, Sphere, Mesh };
  Kind kind = Kind::Box;
  Vec3 size = Vec3::Zero();        ///< Box: full extents
  double radius = 0.0;             ///< Cylinder, Sphere
  double length = 0.0;             ///< Cylinder: along z
  std::string mesh_path;           ///< Mesh: resolved absolute path
  Vec3 scale = Vec3::Ones();       ///< Mesh: per-axis scale
  TriangleMesh mesh;               ///< Mesh: loaded triangles (scale applied)
  bool convex = false;             ///< Mesh: `mesh` is a convex hull and collides as a solid (FCL Convex)

  static Shape box(const Vec3& size);
  static Shape cylinder(double radius, double length);
  static Shape sphere(double radius);

  /// Triangles of the shape in its own frame (primitives tessellated).
  TriangleMesh triangles() const;
  /// Bounds in its own frame.
  Aabb local_bounds() const;
  /// How wide the shape is along `direction` (its own frame, unit length):
  /// the length of its projection on that line, what a parallel gripper
  /// closing along it must span. A cylinder is 2r across any horizontal
  /// direction, not its bounding box's diagonal.
  double width_along(const Vec3& direction) const;
};

const char* to_string(Shape::Kind kind);

}  // namespace objsearch::geometry
