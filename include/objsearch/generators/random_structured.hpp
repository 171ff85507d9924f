#pragma once
// Seeded random single-key-place problems with structure: cells hidden by
// one object, joint occlusions, cells with alternative views, blocking
// chains and alternative grasps. For tests and benchmarks.
#include <cstdint>
#include <vector>

#include "objsearch/problem/problem.hpp"
#include "objsearch/random.hpp"

namespace objsearch::generators {

struct RandomStructuredOptions {
  int num_objects = 8;
  /// Link every object to an earlier one (by a joint occlusion or a block),
  /// so the constraint graph is one connected component.
  bool connected = false;
  double p_block = 0.15;       ///< chance that an object is blocked by each earlier one (in a random order)
  double joint_cells = 1.0;    ///< joint-occlusion cells per object, on average
  double p_multiview = 0.1;    ///< chance that a cell gets a second view
  double p_grasps = 0.1;       ///< chance that an object gets an alternative grasp
  double min_time = 1.0;       ///< pick times are uniform in [min_time, max_time)
  double max_time = 10.0;      ///< (close bounds make a flat, hard landscape)
};

Problem random_structured(std::uint64_t seed, const RandomStructuredOptions& options);

/// One single-key-place problem holding the given ones side by side (their
/// objects renamed with a prefix "s<i>_"), e.g. shelves seen from one place.
Problem side_by_side(const std::vector<Problem>& parts, const std::string& name);

/// The generators' random numbers (portable: the same on every platform).
using Rng = SplitMix64;

}  // namespace objsearch::generators
