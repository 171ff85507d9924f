#include "objsearch/perception/scan.hpp"

#include <algorithm>
#include <cmath>

#include "objsearch/perception/occlusion.hpp"

namespace objsearch::perception {

namespace {

/// A level is looked into from this far under its top: below the lip of
/// the board above (a rail, a frame), whose height the scene does not say.
constexpr double kBelowTop = 0.08;  // m

/// The camera at (x, y, z) aimed at `target`, its elevation kept within
/// the head's range.
CameraPlacement aimed_from(const geometry::Camera& camera, double x, double y, double z, const Vec3& target,
                           const CameraRig& rig) {
  geometry::Camera c = camera;
  c.height = z;
  Vec3 t = target;
  if (rig.scans()) {  // a head reaches its elevations; a fixed camera keeps its own
    const Vec3 from(x, y, z);
    Vec3 d = target - from;
    const double horizontal = std::hypot(d.x(), d.y());
    const double elevation = std::clamp(std::atan2(d.z(), horizontal), rig.min_elevation, rig.max_elevation);
    t = from + Vec3(d.x(), d.y(), std::tan(elevation) * horizontal);
  }
  return aimed_camera(c, x, y, t);
}

/// Where to aim at a level: its centre, and with a head, when the level is
/// wider (as the camera sees it) than the field of view, also the centres
/// of its left and right parts, so that the views together span it.
std::vector<Vec3> level_targets(const geometry::Camera& camera, const Vec3& eye, const geometry::OrientedBox& level,
                                const CameraRig& rig) {
  const Vec3 centre = level.pose.translation();
  std::vector<Vec3> out{centre};
  if (!rig.head) return out;
  const double facing = std::atan2(centre.y() - eye.y(), centre.x() - eye.x());
  double lo = 0, hi = 0;  // the corners' bearings relative to the centre's
  Vec3 lo_corner = centre, hi_corner = centre;
  for (int k = 0; k < 8; ++k) {
    const Vec3 c = level.corner(k);
    const double b = std::remainder(std::atan2(c.y() - eye.y(), c.x() - eye.x()) - facing, 2 * M_PI);
    if (b < lo) lo = b, lo_corner = c;
    if (b > hi) hi = b, hi_corner = c;
  }
  if (hi - lo <= 0.9 * camera.horizontal_fov) return out;
  // Halfway between the centre and each extreme corner, at the centre's height.
  for (const Vec3& c : {lo_corner, hi_corner}) {
    Vec3 t = 0.5 * (centre + c);
    t.z() = centre.z();
    out.push_back(t);
  }
  return out;
}

/// From a lens above a level's lip (the board above, kBelowTop under the
/// level's top) the level is seen below the line from the lens past the
/// lip: at the back, a wedge of height about D (z - t) / d stays hidden,
/// where d is the front's distance from the base (along the direction away
/// from the container), D the level's depth, t the lip's height and b the
/// bottom's. d >= kWedge D (z - t) / (t - b) keeps that wedge to at most
/// 1 / (2 kWedge) of the level's side section. The step back (m) that
/// takes the front that far; 0 when the lens is not above the lip.
constexpr double kWedge = 3.0;

/// The horizontal unit vector from the container's centre through the
/// key-place; zero when the key-place stands on the centre.
Eigen::Vector2d away_from(const Vec3& centre, const KeyplaceCamera& kp) {
  const Eigen::Vector2d d(kp.x - centre.x(), kp.y - centre.y());
  const double length = std::hypot(d.x(), d.y());
  return length < 1e-9 ? Eigen::Vector2d::Zero() : Eigen::Vector2d(d / length);
}

double level_step_back(const Vec3& centre, const KeyplaceCamera& kp, const geometry::OrientedBox& level, double z) {
  const geometry::Aabb box = level.bounds();
  const double lip = box.hi.z() - kBelowTop, bottom = box.lo.z();
  if (!(z > lip + 1e-9) || !(lip > bottom)) return 0.0;
  const Eigen::Vector2d away = away_from(centre, kp);
  if (away.isZero()) return 0.0;
  double front = 1e300, back = -1e300;  // the level's extent along -away, from the base
  for (int k = 0; k < 8; ++k) {
    const double t = (Eigen::Vector2d(kp.x, kp.y) - level.corner(k).head<2>()).dot(away);
    front = std::min(front, t);
    back = std::max(back, t);
  }
  const double needed = kWedge * (back - front) * (z - lip) / (lip - bottom);
  return std::max(0.0, needed - front);
}

double lens_height(const geometry::OrientedBox& level, const CameraRig& rig) {
  return std::clamp(level.bounds().hi.z() - kBelowTop, rig.min_height, rig.max_height);
}

double angle_between(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
}

}  // namespace

std::vector<CameraPlacement> scan_placements(const geometry::Scene& scene, const KeyplaceCamera& kp,
                                             const CameraRig& rig) {
  // Without a scan the camera is the scene's (its height set by the builder
  // from the robot's camera link).
  const double rest = rig.scans() ? rig.rest_height : scene.camera.height;
  if (kp.container < 0) {
    geometry::Camera c = scene.camera;
    c.height = rest;
    return {turning_camera(c, kp.x, kp.y)};
  }
  std::vector<CameraPlacement> out{
      aimed_from(scene.camera, kp.x, kp.y, rest, container_centre(scene, kp.container), rig)};
  if (!rig.scans()) return out;
  // One view per level, top level first: from just under the board above
  // (kBelowTop under the region's top), aimed at the level's centre (and
  // its two sides when it is wider than the field of view).
  const Vec3 centre = container_centre(scene, kp.container);
  std::vector<const geometry::OrientedBox*> levels;
  for (const auto& r : scene.containers.at(kp.container).regions) levels.push_back(&r);
  std::stable_sort(levels.begin(), levels.end(), [](const auto* a, const auto* b) {
    return a->bounds().hi.z() > b->bounds().hi.z();
  });
  auto add = [&](const geometry::OrientedBox& level, double x, double y, double z) {
    for (const Vec3& target : level_targets(scene.camera, Vec3(x, y, z), level, rig)) {
      CameraPlacement p = aimed_from(scene.camera, x, y, z, target, rig);
      const bool repeated = std::any_of(out.begin(), out.end(), [&](const CameraPlacement& q) {
        return (q.position - p.position).norm() < 1e-9 && (q.frame - p.frame).norm() < 1e-9;
      });
      if (!repeated) out.push_back(p);
    }
  };
  // Levels the lens cannot be lowered to are looked into again after the
  // scan, from half their step back and from all of it, nearest first: the
  // base backs away once and returns once. Nearer views see the front,
  // further ones under the board; keeping both never sees less.
  std::vector<std::pair<double, const geometry::OrientedBox*>> stepped;
  for (const auto* r : levels) {
    const double z = lens_height(*r, rig);
    add(*r, kp.x, kp.y, z);
    const double step = std::min({level_step_back(centre, kp, *r, z), kp.step_back, rig.max_step_back});
    if (step > 0) {
      stepped.emplace_back(step / 2, r);
      stepped.emplace_back(step, r);
    }
  }
  std::stable_sort(stepped.begin(), stepped.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [step, r] : stepped) {
    const Eigen::Vector2d at = stepped_back(scene, kp, step);
    add(*r, at.x(), at.y(), lens_height(*r, rig));
  }
  return out;
}

Eigen::Vector2d stepped_back(const geometry::Scene& scene, const KeyplaceCamera& kp, double step) {
  if (kp.container < 0) return {kp.x, kp.y};
  return Eigen::Vector2d(kp.x, kp.y) + step * away_from(container_centre(scene, kp.container), kp);
}

double step_back_needed(const geometry::Scene& scene, const KeyplaceCamera& kp, const CameraRig& rig) {
  if (kp.container < 0 || !rig.scans() || !(rig.max_step_back > 0)) return 0.0;
  const Vec3 centre = container_centre(scene, kp.container);
  double needed = 0.0;
  for (const auto& r : scene.containers.at(kp.container).regions)
    needed = std::max(needed, level_step_back(centre, kp, r, lens_height(r, rig)));
  return std::min(needed, rig.max_step_back);
}

double scan_time(const std::vector<CameraPlacement>& placements, const CameraRig& rig) {
  if (placements.size() <= 1) return 0.0;
  double torso = 0.0, head = 0.0, base = 0.0;
  double z = rig.rest_height;
  for (std::size_t i = 0; i < placements.size(); ++i) {
    torso += std::abs(placements[i].position.z() - z);
    z = placements[i].position.z();
    if (i > 0) {
      head += angle_between(placements[i - 1].frame.col(0), placements[i].frame.col(0));
      base += (placements[i].position - placements[i - 1].position).head<2>().norm();
    }
  }
  torso += std::abs(z - rig.rest_height);
  // Back to where the scan began (the key-place: the first placement's base).
  base += (placements.back().position - placements.front().position).head<2>().norm();
  const double backing = base > 1e-12 ? base / rig.base_speed : 0.0;
  return torso / rig.torso_speed + head / rig.head_speed + backing +
         rig.dwell * static_cast<double>(placements.size() - 1);
}

}  // namespace objsearch::perception
