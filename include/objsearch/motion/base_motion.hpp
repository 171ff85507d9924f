#pragma once
// Base motions between key-places: OMPL plans the base footprint (a disc of
// the floor's robot radius) over the free floor among the static world
// (keyplaces::FreeFloor decides what is free, the rule key-places are placed
// by), between every pair of points: the straight segment when it is free,
// else RRTConnect then path simplification. The state space is R^2, not
// SE(2): a disc's validity does not depend on yaw, and turning on the spot
// is not charged. Travel time is path length over speed; the matrix is
// closed under the triangle inequality (going through a third key-place is
// itself a valid motion), which also connects a pair RRTConnect missed.
// Deterministic for a seed (cpp/motion/ompl_support.hpp says how), whatever
// the thread count and whatever ran before in the process.
//
// A segment is checked at points `check_resolution` apart, so it may cut
// into an obstacle's margin between two checked points by at most
// r - sqrt(r^2 - (res/2)^2) (0.17 mm for r = 0.3 m, res = 2 cm) at a rounded
// corner, and by at most res/2 across a concave corner of the floor areas.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "objsearch/geometry/scene.hpp"
#include "objsearch/run_context.hpp"

namespace objsearch::motion {

struct BaseOptions {
  double speed = 0.2;        ///< m/s
  /// Work per OMPL query (RRTConnect iterations; the longest on the four
  /// homes took 1,415, 6 ms here), and the safety net past which the build
  /// fails rather than depend on the clock.
  long long plan_iterations = 20000;
  double plan_safety_time = 30.0;  ///< s
  double check_resolution = 0.02;  ///< m between checked positions
};

struct BaseMotions {
  /// lengths[a][b]: metres of the planned path (after closure), symmetric.
  std::vector<std::vector<double>> lengths;
  /// times[a][b] = lengths[a][b] / speed.
  std::vector<std::vector<double>> times;
  /// The planned paths (x, y) from a to b for a < b, before closure, at
  /// index a*n+b (other entries empty; empty too when RRTConnect found none
  /// and the closure connected the pair).
  std::vector<std::vector<Eigen::Vector2d>> paths;
  std::size_t closures = 0;  ///< pairs shortened by going through another point
  std::size_t straight = 0;  ///< pairs joined by their straight segment
  std::size_t planned = 0;   ///< pairs RRTConnect was run on
  std::size_t failed = 0;    ///< of those, pairs it found no path for in plan_iterations
};

/// Throws objsearch::Error naming the points when one is not on the free
/// floor or a pair cannot be connected (directly or through other points).
/// Pairs are planned on ctx.threads threads, each seeded from ctx.seed and
/// its index; progress: "base motions", one item per pair.
BaseMotions plan_base_motions(const geometry::Scene& scene, const std::vector<Eigen::Vector2d>& points,
                              const std::vector<std::string>& names, const BaseOptions& options = {},
                              const RunContext& ctx = {});

/// The polyline (x, y) the base drives from point a to point b, whose length
/// is lengths[a][b]: the planned path (reversed when a > b), or, where the
/// closure went through other points, their planned paths joined. Empty
/// when a == b.
std::vector<Eigen::Vector2d> base_route(const BaseMotions& motions, std::size_t a, std::size_t b);

}  // namespace objsearch::motion
