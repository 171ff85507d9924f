#pragma once
// Triangle meshes and the primitives the scenes are made of. Everything the
// ray caster and the collision checks see is a TriangleMesh in world
// coordinates (metres), or a primitive that FCL handles exactly.
#include <array>
#include <vector>

#include <Eigen/Geometry>

namespace objsearch::geometry {

using Vec3 = Eigen::Vector3d;
using Pose = Eigen::Isometry3d;

/// An axis-aligned box, empty when lo > hi.
struct Aabb {
  Vec3 lo = Vec3::Constant(1e300);
  Vec3 hi = Vec3::Constant(-1e300);
  bool empty() const { return (lo.array() > hi.array()).any(); }
  void extend(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Aabb& b) {
    if (b.empty()) return;
    extend(b.lo);
    extend(b.hi);
  }
  bool overlaps(const Aabb& b) const { return (lo.array() <= b.hi.array()).all() && (b.lo.array() <= hi.array()).all(); }
  bool contains(const Vec3& p) const { return (lo.array() <= p.array()).all() && (p.array() <= hi.array()).all(); }
};

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;  ///< counter-clockwise seen from outside

  bool empty() const { return triangles.empty(); }
  /// Appends `other` moved by `pose`.
  void append(const TriangleMesh& other, const Pose& pose = Pose::Identity());
  TriangleMesh transformed(const Pose& pose) const;
  Aabb bounds() const;
};

/// A box of full extents `size`, centred at the origin.
TriangleMesh box_mesh(const Vec3& size);
/// A cylinder along z, centred at the origin, `segments` sides.
TriangleMesh cylinder_mesh(double radius, double length, int segments = 24);
/// An icosphere with `subdivisions` refinements (0: 20 triangles).
TriangleMesh sphere_mesh(double radius, int subdivisions = 2);

}  // namespace objsearch::geometry
