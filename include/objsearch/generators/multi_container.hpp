#pragma once
// Seeded multi-container problems: a start, container key-places holding
// objects, viewpoint key-places that see open volume, and travel times over
// a room layout (shortest paths through doors, at a base speed).
#include <cstdint>
#include <string>
#include <vector>

#include "objsearch/problem/problem.hpp"

namespace objsearch::generators {

struct MultiContainerOptions {
  int num_containers = 2;
  int num_objects = 6;      ///< spread over the containers, at most objects_per_container each
  int objects_per_container = 8;
  int num_viewpoints = 2;
  std::vector<double> container_weights;  ///< prior per container (default 1)
  double viewpoint_weight = 0.01;         ///< weight of each open-volume cell
  int rooms_x = 2, rooms_y = 2;
  double room_size = 5.0;   ///< metres
  double base_speed = 0.2;  ///< m/s
  /// true: containers are tabletops (objsearch's 2D tabletop, many cells);
  /// false: random structure (few cells; for exhaustive tests).
  bool tabletop_containers = false;
  /// Break Omega^2's assumptions on purpose (for the general planner's tests).
  bool cross_container_blocking = false;
  bool occluded_viewpoint_views = false;
  bool shared_container_cells = false;
  /// Container c0 over this many key-places (1: one; up to 3): its objects
  /// picked from any of them (blocking across them), each of its cells seen
  /// from one of them and sometimes from a second behind other objects. A
  /// container group, which Omega^2 plans object by object.
  int split_keyplaces = 1;
  /// With split_keyplaces > 1: the chance that a c0 cell is also seen
  /// openly (no occluders) from a c0 key-place other than its first view's:
  /// a cell both open and occluded, inside the group.
  /// 0 draws nothing (the problems above stay as they were).
  double split_open_views = 0.0;
};

Problem multi_container(std::uint64_t seed, const MultiContainerOptions& options);

/// The four domains of Cho et al. Sec. V-A, shaped by their counts and
/// weights: "pomaria2", "merom0", "benevolence2", "merom1".
MultiContainerOptions omega2_domain_options(const std::string& domain);
std::vector<std::string> omega2_domains();

}  // namespace objsearch::generators
