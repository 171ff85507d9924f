#include "objsearch/perception/camera.hpp"

#include <cmath>

namespace objsearch::perception {

CameraPlacement aimed_camera(const geometry::Camera& camera, double x, double y, const Vec3& target) {
  CameraPlacement p;
  p.position = Vec3(x, y, camera.height);
  p.full_circle = false;
  Vec3 f = target - p.position;
  if (f.norm() < 1e-12) f = Vec3::UnitX();
  f.normalize();
  // Left is horizontal (a pan-tilt head does not roll); a camera looking
  // straight down keeps the world's y as its left.
  Vec3 left = Vec3::UnitZ().cross(f);
  if (left.norm() < 1e-9) left = Vec3::UnitY();
  left.normalize();
  const Vec3 up = f.cross(left);
  p.frame.col(0) = f;
  p.frame.col(1) = left;
  p.frame.col(2) = up;
  return p;
}

CameraPlacement turning_camera(const geometry::Camera& camera, double x, double y) {
  CameraPlacement p;
  p.position = Vec3(x, y, camera.height);
  p.full_circle = true;
  return p;
}

namespace {

/// tan(fov / 2), recomputed only when the field of view changes (one
/// camera per build: the cache almost always hits).
struct HalfTan {
  double fov = -1.0, tan = 0.0;
  double of(double f) {
    if (f != fov) fov = f, tan = f >= M_PI ? INFINITY : std::tan(f / 2);
    return tan;
  }
};
thread_local HalfTan horizontal_tan, vertical_tan;

/// |atan2(a, x)| <= fov / 2 for x > 0.
bool within_half_angle(double a, double x, double fov, HalfTan& cache) {
  return std::abs(a) <= x * cache.of(fov);
}

}  // namespace

bool in_view(const geometry::Camera& camera, const CameraPlacement& placement, const Vec3& point) {
  const Vec3 v = point - placement.position;
  const double dist = v.norm();
  if (dist < camera.min_range || dist > camera.max_range || dist == 0) return false;
  if (placement.full_circle) {
    const double elevation = std::asin(std::clamp(v.z() / dist, -1.0, 1.0));
    return std::abs(elevation + camera.tilt) <= camera.vertical_fov / 2;
  }
  const Vec3 c = placement.frame.transpose() * v;  // forward, left, up
  if (c.x() <= 0) return false;
  // |atan2(y, x)| <= fov / 2 with x > 0, without the arc tangent (two per
  // sample were a tenth of the key-place stage): |y| <= x tan(fov / 2).
  return within_half_angle(c.y(), c.x(), camera.horizontal_fov, horizontal_tan) &&
         within_half_angle(c.z(), c.x(), camera.vertical_fov, vertical_tan);
}

}  // namespace objsearch::perception
