#pragma once
// A small 2D tabletop in the spirit of Dogar et al. Section 6: a 1.4 x 0.8 m
// table seen from a camera in front of it, half juice bottles (discs) and
// half large boxes (rectangles) placed uniformly without overlap, target
// poses on a grid (a small square target, fully visible only when its
// centre and four corners are seen), and a gripper that moves straight in
// from the front edge, parallel to the table, at 0.1 m/s. Occlusion and
// sweeping are exact 2D segment/shape tests in the table plane (objects are
// taller than the target). The perception issue replaces this with Embree.
#include <cstdint>

#include "objsearch/problem/problem.hpp"

namespace objsearch::generators {

struct TabletopOptions {
  int num_objects = 6;
  double width = 1.4;
  double depth = 0.8;
  double camera_x = 0.7;
  double camera_y = -0.6;        ///< in front of the front edge (y = 0)
  double bottle_radius = 0.035;
  double box_x = 0.16;           ///< box width along the table's front edge
  double box_y = 0.10;
  double target_size = 0.05;     ///< side of the square target
  double grid = 0.02;            ///< target pose spacing
  double gripper_speed = 0.1;    ///< m/s
  double gripper_margin = 0.02;  ///< corridor half-width beyond the object's
  double gripper_rest_y = -0.1;  ///< where each reach starts and ends
  double grasp_time = 0.0;       ///< added to every pick
};

/// Seeded; scenes that no plan could complete (a cycle of blocks) are
/// redrawn with the next internal seed.
Problem tabletop(std::uint64_t seed, const TabletopOptions& options);

}  // namespace objsearch::generators
