#pragma once
// The static world of a scene prepared for many collision queries (FCL
// broad phase over the static parts). FCL types stay in the source file.
#include <limits>
#include <memory>
#include <vector>

#include "objsearch/geometry/collision.hpp"
#include "objsearch/geometry/scene.hpp"

namespace objsearch::motion {

class StaticWorld {
 public:
  explicit StaticWorld(const geometry::Scene& scene);
  /// The static parts and, as if they were static, the scene's objects
  /// listed (indices into scene.objects): motions planned around them.
  StaticWorld(const geometry::Scene& scene, const std::vector<int>& objects);
  ~StaticWorld();
  StaticWorld(StaticWorld&&) noexcept;
  StaticWorld& operator=(StaticWorld&&) noexcept;

  /// Does the shape at this pose meet any static part (touching counts)?
  bool collides(const geometry::CollisionShape& shape, const geometry::Pose& pose) const;
  /// Smallest distance from the shape to the static parts (0 when they meet,
  /// infinity when there are none). With `below`: that distance when it is
  /// under `below`, else some value in [below, distance]; parts farther
  /// than `below` by their bounds are not measured (a clearance check that
  /// needs only so much).
  double distance(const geometry::CollisionShape& shape, const geometry::Pose& pose,
                  double below = std::numeric_limits<double>::infinity()) const;
  /// A cheap lower bound on the distance from anything inside `box` to the
  /// static parts: the distance to the nearest part's bounds (0 when they
  /// overlap, infinity when there are none).
  double distance_bound(const geometry::Aabb& box) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  void add(const geometry::Shape& shape, const geometry::Pose& pose);
  void finish();
};

}  // namespace objsearch::motion
