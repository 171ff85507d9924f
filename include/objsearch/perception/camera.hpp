#pragma once
// Where the camera is at a key-place and what it can see: a pinhole frustum
// with a range. At a container key-place the camera aims at a point (the
// container's centre); at a viewpoint it turns a full circle, so a point is
// in view when its elevation is within the vertical field of view around
// the tilt (the centre column of the image reaches the extreme elevations:
// the corners of a tilted pinhole image never reach further).
#include "objsearch/geometry/scene.hpp"

namespace objsearch::perception {

using geometry::Vec3;

struct CameraPlacement {
  Vec3 position = Vec3::Zero();
  bool full_circle = true;
  /// Camera frame (columns: forward, left, up) when aimed.
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
};

/// Camera on a base at floor position (x, y), aimed at `target`.
CameraPlacement aimed_camera(const geometry::Camera& camera, double x, double y, const Vec3& target);
/// Camera on a base at (x, y) turning a full circle.
CameraPlacement turning_camera(const geometry::Camera& camera, double x, double y);

/// Is `point` inside the field of view and range?
bool in_view(const geometry::Camera& camera, const CameraPlacement& placement, const Vec3& point);

}  // namespace objsearch::perception
