#pragma once
// Seeded 3D scenes for the perception stage (docs/scenes.md): Dogar et al.'s
// tabletop (Section 6) and their shelf, cabinet and fridge (Section 6.2),
// and multi-room homes with the object and container counts of Cho et al.'s
// Omega^2 domains (Section V-A). Metres, radians, z up, floor at z = 0.
//
// Conventions every generator keeps (the tests check them):
//  - a container's regions are the free volumes where the target may lie
//    (one per shelf level), its surfaces the boards under them;
//  - furniture opens towards the local -y axis of its region poses: the
//    robot stands there, with at least 0.8 m of free floor (homes);
//  - objects stand upright on a surface, bottom touching it, inside one
//    region of their container, at least `gap` from each other and from
//    the region's sides;
//  - the start lies on the free floor (inside an area, clear of statics).
#include <cstdint>
#include <string>
#include <vector>

#include "objsearch/geometry/scene.hpp"

namespace objsearch::generators {

/// Dogar Section 6: one 1.4 x 0.8 m table, half juice bottles and half large
/// boxes placed uniformly with random yaw (boxes), seen from the front.
struct TabletopSceneOptions {
  int num_objects = 6;            ///< even indices are bottles, odd ones boxes
  double width = 1.4;             ///< table top along x (its front edge)
  double depth = 0.8;             ///< table top along y (away from the robot)
  double table_height = 0.75;     ///< top surface above the floor
  double top_thickness = 0.04;
  double leg_size = 0.05;         ///< square legs, inset by their own size
  double region_height = 0.30;    ///< target region above the top (boxes are 0.25 tall)
  double bottle_radius = 0.035;   ///< a 1 l juice bottle
  double bottle_height = 0.20;
  geometry::Vec3 box_size = geometry::Vec3(0.16, 0.10, 0.25);  ///< a cereal-box-sized "large box"
  geometry::Vec3 target_size = geometry::Vec3(0.05, 0.05, 0.10);  ///< a small box (a battery pack)
  double gap = 0.005;             ///< between objects, and from the table's edges
  double xy_step = 0.02;          ///< cell model: target pose grid
  int yaw_steps = 4;
  double standoff = 1.0;          ///< start (and camera base) in front of the front edge
};

/// Seeded; when the objects cannot be placed without overlap the scene is
/// redrawn with the next internal seed (throws after 100 redraws).
geometry::Scene tabletop_scene(std::uint64_t seed, const TabletopSceneOptions& options = {});

/// Dogar Section 6.2: deterministic, hand-placed household clutter. Each is
/// one container whose regions are its shelf levels (one key-place, as in
/// the paper); target poses on a 2 cm grid with 4 yaws.
geometry::Scene shelf_scene();    ///< open bookshelf, 3 levels, 8 objects
geometry::Scene cabinet_scene();  ///< cabinet with a framed door opening, 2 levels, 7 objects
geometry::Scene fridge_scene();   ///< fridge with 3 shelves under a freezer, 9 objects

/// Multi-room homes with Omega^2's counts (docs/scenes.md for what is the
/// paper's and what is ours).
struct HomeSceneOptions {
  double voxel_size = 0.01;        ///< container cells (Omega^2 measures 1 cm voxels)
  double open_voxel_size = 0.1;    ///< open-space cells, one region per room
  double open_prior = 0.01;        ///< Omega^2's w(tau) of viewpoint key-places
  double open_height = 2.0;        ///< open-space regions reach from the floor to here
  double gap = 0.005;              ///< between objects, and from the regions' sides
  /// Key-places each container may have (Container::keyplaces): a second one
  /// where the first does not see or reach all of it.
  int keyplaces_per_container = 2;
};

/// The domains home_scene knows: "pomaria2", "merom0", "benevolence2", "merom1".
std::vector<std::string> home_domains();

/// Furniture is fixed per domain; the objects (which household item, which
/// level, where, yaw) are drawn from `seed`, redrawn with the next internal
/// seed when a container cannot be filled. Throws objsearch::Error for an
/// unknown domain.
geometry::Scene home_scene(const std::string& domain, std::uint64_t seed, const HomeSceneOptions& options = {});

}  // namespace objsearch::generators
