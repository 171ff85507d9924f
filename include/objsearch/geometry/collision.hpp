#pragma once
// Exact overlap tests between shapes with FCL: primitives as FCL
// primitives, meshes as OBBRSS bounding-volume hierarchies. FCL types stay
// in the source file.
#include <limits>
#include <memory>

#include "objsearch/geometry/shape.hpp"

namespace objsearch::geometry {

/// A shape prepared once for many collision queries.
class CollisionShape {
 public:
  explicit CollisionShape(const Shape& shape);
  ~CollisionShape();
  CollisionShape(CollisionShape&&) noexcept;
  CollisionShape& operator=(CollisionShape&&) noexcept;

  const Aabb& local_bounds() const { return bounds_; }

 private:
  friend bool shapes_meet(const CollisionShape&, const Pose&, const CollisionShape&, const Pose&);
  friend double shapes_distance(const CollisionShape&, const Pose&, const CollisionShape&, const Pose&);
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Aabb bounds_;
};

/// Do the two shapes at these poses overlap (touching counts)?
bool shapes_meet(const CollisionShape& a, const Pose& pose_a, const CollisionShape& b, const Pose& pose_b);

/// Smallest distance between the two shapes at these poses; 0 when they
/// meet. FCL's distance (its own GJK for primitives, to about 1e-6 m: not
/// libccd's, which overstates aligned pairs; meshes are their triangle
/// surfaces, as in shapes_meet).
double shapes_distance(const CollisionShape& a, const Pose& pose_a, const CollisionShape& b, const Pose& pose_b);

/// World bounds of a box of local bounds `local` under `pose`.
Aabb transformed_bounds(const Aabb& local, const Pose& pose);

/// A lower bound on the distance between two boxes given as local bounds
/// under rigid poses (so on the distance between any shapes inside them):
/// the widest gap between their projections on the 15 axes of the
/// separating-axis test (each box's face normals and their cross
/// products); 0 when no axis separates them. Exact for boxes that face
/// each other across a face. Stops at the first axis whose gap reaches
/// `enough` (the answer is then that gap: still a lower bound).
double bounds_gap(const Aabb& a, const Pose& pose_a, const Aabb& b, const Pose& pose_b,
                  double enough = std::numeric_limits<double>::infinity());

}  // namespace objsearch::geometry
