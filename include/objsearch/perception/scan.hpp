#pragma once
// Looking into a container: the camera placements a robot uses at a
// key-place, and the time they take. With a pan/tilt head or a torso the
// robot scans a container level by level (each level from the lens height
// nearest the level's top, where the board above hides the least, aimed at
// the level's centre); without either it looks once, from its rest
// height, aimed at the container's centre (the base turns to face it). The
// scan's time is charged to arriving at the key-place (docs/perception.md).
#include <vector>

#include "objsearch/geometry/scene.hpp"
#include "objsearch/perception/camera.hpp"

namespace objsearch::perception {

struct KeyplaceCamera;

/// What a robot can do with its camera at a key-place. The default, no
/// head and no torso range, is a fixed camera: the scene's.
struct CameraRig {
  double rest_height = 1.2;   ///< lens height at rest, m (a scanning rig)
  double min_height = 1.2;    ///< lens heights a torso reaches, m
  double max_height = 1.2;
  bool head = false;          ///< a pan/tilt head aims the camera at each level
  /// Elevations of the optical axis the head reaches, rad (negative: down);
  /// without a head both are the fixed camera's.
  double min_elevation = -1.5707963267948966;
  double max_elevation = 1.5707963267948966;
  double torso_speed = 0.05;  ///< m/s
  double head_speed = 1.0;    ///< rad/s, the angle between successive optical axes
  double dwell = 0.5;         ///< s per view
  /// A level whose lip the lens cannot be lowered to is seen from further
  /// back: the base backs away (up to this far, on free floor) until the
  /// line of sight to the level's back bottom passes under the board above.
  /// 0: never (a fixed base).
  double max_step_back = 2.0;  ///< m
  double base_speed = 0.2;     ///< m/s, backing away and returning
  bool scans() const { return head || max_height > min_height; }
};

/// The camera placements at `kp`, in the order the scan takes them: first
/// the view from the rest height aimed at the container's centre (a
/// viewpoint: turning a full circle), then with a scanning rig one per
/// level of a container, from the top level down, then for each level the
/// lens cannot be lowered to, views from the base backed away (half and
/// all of its step, up to kp.step_back), nearest first; repeated
/// placements are left out.
std::vector<CameraPlacement> scan_placements(const geometry::Scene& scene, const KeyplaceCamera& kp,
                                             const CameraRig& rig);

/// The largest step back (m, at most rig.max_step_back) any level of kp's
/// container needs; 0 at a viewpoint or when the lens reaches every lip.
double step_back_needed(const geometry::Scene& scene, const KeyplaceCamera& kp, const CameraRig& rig);

/// Where the base stands backed away `step` m from kp, along the line from
/// its container's centre through it (kp itself at a viewpoint).
Eigen::Vector2d stepped_back(const geometry::Scene& scene, const KeyplaceCamera& kp, double step);

/// Seconds the scan takes: the torso's travel (from rest, through every
/// placement, back to rest) at torso_speed, the head's turns at head_speed,
/// the base's steps back and return at base_speed, and a dwell per view
/// beyond the first. 0 for a single placement.
double scan_time(const std::vector<CameraPlacement>& placements, const CameraRig& rig);

}  // namespace objsearch::perception
