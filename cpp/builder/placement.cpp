// Dogar's four placement constraints (Sec. 7, Fig. 11) as geometric tests
// on the object's bounding box. Each is conservative: it may refuse a pose
// that would have been fine, never accept one that is not.
#include "objsearch/builder/placement.hpp"

#include <algorithm>
#include <cmath>

#include "objsearch/error.hpp"

namespace objsearch::builder {

using geometry::Vec3;

const char* to_string(PlacementOptions::Strategy strategy) {
  return strategy == PlacementOptions::Strategy::surfaces ? "surfaces" : "explored";
}

PlacementOptions::Strategy placement_strategy(const std::string& name) {
  if (name == "surfaces") return PlacementOptions::Strategy::surfaces;
  if (name == "explored") return PlacementOptions::Strategy::explored;
  throw Error("placement: expected surfaces or explored, got '" + name + "'");
}

void group_samples(PlacementWorld& world, std::size_t per_group) {
  world.groups.clear();
  const auto& s = world.unexplored_samples;
  for (std::size_t b = 0; b < s.size(); b += per_group) {
    PlacementWorld::Group g;
    g.begin = b;
    g.end = std::min(s.size(), b + per_group);
    for (std::size_t i = g.begin; i < g.end; ++i) g.centre += s[i];
    g.centre /= static_cast<double>(g.end - g.begin);
    for (std::size_t i = g.begin; i < g.end; ++i) g.radius = std::max(g.radius, (s[i] - g.centre).norm());
    world.groups.push_back(g);
  }
}

geometry::OrientedBox bounding_box(const geometry::Shape& shape, const geometry::Pose& pose) {
  const geometry::Aabb lb = shape.local_bounds();
  geometry::OrientedBox b;
  b.pose = pose;
  b.pose.translation() = pose * ((lb.lo + lb.hi) / 2);
  b.size = lb.hi - lb.lo;
  return b;
}

bool segment_meets_box(const Vec3& a, const Vec3& b, const geometry::OrientedBox& box) {
  // Slab method in the box's frame.
  const Vec3 la = box.pose.inverse() * a;
  const Vec3 d = box.pose.linear().transpose() * (b - a);
  double lo = 0, hi = 1;
  for (int k = 0; k < 3; ++k) {
    const double h = box.size[k] / 2;
    if (std::abs(d[k]) < 1e-15) {
      if (std::abs(la[k]) > h) return false;
      continue;
    }
    double t0 = (-h - la[k]) / d[k], t1 = (h - la[k]) / d[k];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (lo > hi) return false;
  }
  return true;
}

namespace {

/// Distance from p to the (solid) box.
double distance_to_box(const Vec3& p, const geometry::OrientedBox& box) {
  const Vec3 l = box.pose.inverse() * p;
  const Vec3 out = (l.cwiseAbs() - box.size / 2).cwiseMax(0.0);
  return out.norm();
}

bool boxes_meet(const geometry::OrientedBox& a, const geometry::OrientedBox& b) {
  return geometry::shapes_meet(geometry::CollisionShape(geometry::Shape::box(a.size)), a.pose,
                               geometry::CollisionShape(geometry::Shape::box(b.size)), b.pose);
}

}  // namespace

int placement_violations(const PlacementWorld& world, const geometry::OrientedBox& box, bool first_only) {
  int v = 0;
  for (const auto& ball : world.unexplored)
    if (distance_to_box(ball.centre, box) < ball.radius) {
      v |= kPenetratesUnexplored;
      break;
    }
  if (first_only && v) return v;
  // Every ray a camera may cast to an unexplored sample: the occlusion
  // code's segments (their ends), with a box around the whole object. A
  // ray to a point within r of a run's centre stays within r of the ray to
  // the centre, so a box grown by r that misses that ray misses them all.
  const auto& samples = world.unexplored_samples;
  auto any_ray = [&](const Vec3& cam, std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i)
      if (segment_meets_box(cam, samples[i], box)) return true;
    return false;
  };
  for (std::size_t c = 0; c < world.cameras.size() && !(v & kOccludesUnexplored); ++c) {
    if (world.groups.empty()) {
      if (any_ray(world.cameras[c], 0, samples.size())) v |= kOccludesUnexplored;
      continue;
    }
    for (const auto& g : world.groups) {
      const geometry::OrientedBox grown{box.pose, box.size + Vec3::Constant(2 * g.radius)};
      if (segment_meets_box(world.cameras[c], g.centre, grown) && any_ray(world.cameras[c], g.begin, g.end)) {
        v |= kOccludesUnexplored;
        break;
      }
    }
  }
  if (first_only && v) return v;
  for (const auto& s : world.sweeps)
    if (boxes_meet(s, box)) {
      v |= kBlocksUnmoved;
      break;
    }
  if (!(v & kBlocksUnmoved) && world.meets_arm && world.meets_arm(box)) v |= kBlocksUnmoved;
  if (first_only && v) return v;
  const geometry::CollisionShape mine(geometry::Shape::box(box.size));
  for (const auto& o : world.obstacles)
    if (geometry::shapes_meet(mine, box.pose, *o.shape, o.pose)) {
      v |= kCollidesPlaced;
      break;
    }
  return v;
}

}  // namespace objsearch::builder
