#pragma once
// Occluder sets: for each cell and key-place, whether the camera there can
// see the cell once some objects are gone, and which objects must go. A
// cell is seen from a key-place when every one of its sample points that
// faces the camera is in view and no static geometry crosses the segment
// to it; its occluders are every movable object crossing any of those
// segments (all hits along each ray, Embree).
#include <functional>
#include <string>
#include <vector>

#include "objsearch/perception/camera.hpp"
#include "objsearch/perception/cells.hpp"
#include "objsearch/perception/ray_scene.hpp"
#include "objsearch/perception/scan.hpp"

namespace objsearch::perception {

/// A key-place as perception sees it: a base position and how the camera
/// points there.
struct KeyplaceCamera {
  std::string id;
  double x = 0.0, y = 0.0;
  /// Scene container index the camera aims at; -1: a viewpoint (full circle).
  int container = -1;
  /// How far (m) the base may back away from the container, on free floor,
  /// to look into levels the camera cannot be lowered to (scan.hpp).
  double step_back = 0.0;
};

struct CellView {
  int keyplace = -1;
  std::vector<int> occluders;  ///< scene object indices, ascending
};

struct OcclusionOptions {
  TraceOptions trace;
  /// How the robot looks at each key-place (scan.hpp); the builder derives
  /// it from the robot. The default: the scene's fixed camera, one view.
  CameraRig rig;
  /// Omega^2's reading (Sec. IV-A): a container's inside is searched from
  /// its own key-places, so only they get views of its cells; viewpoints
  /// and other containers' key-places see the open space. Off: every
  /// key-place sees whatever its camera sees.
  bool container_cells_from_own_keyplaces = true;
  /// Omega^2's other half: the open space is revealed by looking, objects
  /// are moved only at containers. An open-space cell behind a movable
  /// object from a key-place gets no view there (on Merom0, open voxels
  /// behind a counter's objects were seen from viewpoints and container
  /// key-places alike, which broke every Omega^2 assumption at once); a cell
  /// left with no view is unseen and reported. Off: such views are kept.
  bool open_cells_unoccluded_only = true;
};

struct OcclusionStats {
  std::size_t segments = 0;
  double trace_seconds = 0.0;
};

/// The visibility rule, shared by the occluder sets and the key-place
/// search. A sample faces the camera when its outward normal points to it
/// (a voxel centre, normal zero, faces every camera); one facing away is
/// hidden by the (convex) target itself.
bool faces_camera(const CellSet& set, std::uint32_t sample, const Vec3& camera);
/// The cell has a facing sample and every facing sample is in view and range.
bool cell_in_view(const geometry::Camera& camera, const CameraPlacement& placement, const CellSet& set,
                  const Cell& cell);
/// Appends the cell's facing samples: the ends of the segments to trace.
void append_facing_samples(const CellSet& set, const Cell& cell, const Vec3& camera, std::vector<Vec3>& ends);

/// views[cell] lists the key-places (by index into `keyplaces`) that can
/// see it, each with its occluders, in key-place order. Progress: stage
/// "occlusion", one item per key-place.
std::vector<std::vector<CellView>> compute_views(const geometry::Scene& scene, const CellSet& cells,
                                                 const std::vector<KeyplaceCamera>& keyplaces,
                                                 const RayScene& rays, const OcclusionOptions& options = {},
                                                 const RunContext& ctx = {}, OcclusionStats* stats = nullptr);

/// The scene's movable objects and static world as ray-casting meshes.
RayScene make_ray_scene(const geometry::Scene& scene);

/// Centre of a container (the centre of its regions' bounds).
Vec3 container_centre(const geometry::Scene& scene, int container);

}  // namespace objsearch::perception
