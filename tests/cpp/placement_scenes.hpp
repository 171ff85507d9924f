#pragma once
// Scenes shared by the placement tests (test_placement.cpp,
// test_explored_placement.cpp): a counter strip, and random subsets of
// Dogar's shelf.
#include <random>
#include <vector>

#include "objsearch/generators/scenes.hpp"
#include "objsearch/geometry/scene.hpp"

namespace objsearch::testing {

/// A strip "counter" centred at (x, y, z), sx by sy: in front of the
/// furniture and wide enough that its sides are clear of every ray and
/// corridor, some of its places are in the way, some not.
inline geometry::PlacementSurface counter_strip(double x, double y, double z, double sx, double sy) {
  geometry::PlacementSurface s;
  s.id = "counter";
  s.pose = geometry::Pose::Identity();
  s.pose.translation() = geometry::Vec3(x, y, z);
  s.size = Eigen::Vector2d(sx, sy);
  return s;
}

/// Dogar's shelf keeping each object with probability `keep` (drawn from `u(rng)`).
inline geometry::Scene random_shelf_subset(std::mt19937_64& rng, std::uniform_real_distribution<double>& u,
                                           double keep) {
  geometry::Scene s = generators::shelf_scene();
  std::vector<geometry::MovableObject> kept;
  for (const auto& o : s.objects)
    if (u(rng) < keep) kept.push_back(o);
  s.objects = kept;
  return s;
}

}  // namespace objsearch::testing
