#pragma once
// Scene -> objsearch.problem/1: cells, key-places, occluder sets (Embree),
// and the motion model. Until the robot issue lands, motion is Dogar's
// simple manipulator (Sec. 6: a gripper moving straight, parallel to the
// support, at constant speed) and straight-line base travel; docs/perception.md
// says what each number is.
#include <functional>
#include <string>

#include "objsearch/geometry/scene.hpp"
#include "objsearch/keyplaces/keyplaces.hpp"
#include "objsearch/perception/occlusion.hpp"
#include "objsearch/problem/problem.hpp"

namespace objsearch::builder {

struct BuildOptions {
  perception::CellOptions cells;
  keyplaces::KeyplaceOptions keyplaces;
  perception::OcclusionOptions occlusion;
  double gripper_speed = 0.1;   ///< m/s, straight-line gripper
  double grasp_time = 0.0;      ///< s added to every pick
  double gripper_margin = 0.01; ///< m on each side of the swept object
  double base_speed = 0.2;      ///< m/s, straight-line base travel
  int threads = 0;              ///< for every stage; 0: all cores
  /// Called with a stage name and its completed fraction.
  std::function<void(const std::string& stage, double fraction)> progress;
};

struct BuildReport {
  std::size_t cells = 0;            ///< cells in the problem
  std::size_t cells_dropped_colliding = 0;
  std::size_t cells_unseen = 0;     ///< no key-place sees them
  double weight_total = 0.0;        ///< before dropping
  double weight_unseen = 0.0;
  std::size_t cells_seen_at_start = 0;  ///< Dogar's setting: in plain view at the start
  double weight_seen_at_start = 0.0;
  std::size_t container_keyplaces = 0, viewpoints = 0, viewpoint_samples = 0;
  double open_uncovered = 0.0;
  std::size_t segments = 0;
  double seconds_cells = 0, seconds_rays = 0, seconds_keyplaces = 0, seconds_views = 0, seconds_motion = 0;
  double seconds_trace = 0;          ///< inside seconds_views: Embree only
};

Problem build_problem(const geometry::Scene& scene, const BuildOptions& options = {}, BuildReport* report = nullptr);

}  // namespace objsearch::builder
