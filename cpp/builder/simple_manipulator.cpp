// Dogar's simple manipulator (Sec. 6): the gripper holds the object and
// slides it straight out, horizontally, toward the robot's base, until it
// leaves its container's region; back in and out again takes 2 L / speed.
// Every other object of the container that the swept object (widened by the
// margin) meets must go first.
#include <cmath>

#include "objsearch/geometry/collision.hpp"
#include "stages.hpp"

namespace objsearch::builder::detail {

using geometry::Vec3;

namespace {

/// Largest t >= 0 at which the ray c + t d (projected on the floor) is still
/// inside the box's x-y footprint (slab method in the box's frame); 0 when c
/// is outside it.
double footprint_exit(const geometry::OrientedBox& box, const Vec3& c, const Vec3& d) {
  const Vec3 lc = box.pose.inverse() * c;
  const Vec3 ld = box.pose.linear().transpose() * d;
  double t_hi = 1e300;
  for (int axis = 0; axis < 2; ++axis) {  // x-y of the box frame; boxes here stand upright
    const double h = box.size[axis] / 2;
    if (std::abs(lc[axis]) > h) return 0.0;
    if (std::abs(ld[axis]) < 1e-12) continue;
    const double t = ((ld[axis] > 0 ? h : -h) - lc[axis]) / ld[axis];
    t_hi = std::min(t_hi, t);
  }
  return t_hi == 1e300 ? 0.0 : std::max(0.0, t_hi);
}

}  // namespace

SimpleSweep simple_sweep(const geometry::Scene& scene, int i, const std::vector<perception::KeyplaceCamera>& kps,
                         const SimpleManipulatorOptions& model) {
  SimpleSweep out;
  const auto& obj = scene.objects[i];
  const int ci = scene.container_index(obj.container);
  for (std::size_t j = 0; j < kps.size() && out.keyplace < 0; ++j)
    if (kps[j].container == ci) out.keyplace = static_cast<int>(j);
  if (out.keyplace < 0) return out;
  const auto& kp = kps[out.keyplace];
  const Vec3 c = obj.pose.translation();
  Vec3 d(kp.x - c.x(), kp.y - c.y(), 0);
  if (d.norm() < 1e-9) d = Vec3::UnitX();
  d.normalize();
  // Extent of the object along d and across it (its bounds' corners).
  const geometry::Aabb lb = obj.shape.local_bounds();
  const Vec3 across = Vec3::UnitZ().cross(d);
  double along_hi = 0, across_hi = 0, z_lo = 1e300, z_hi = -1e300;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 q = obj.pose * Vec3(corner & 1 ? lb.hi.x() : lb.lo.x(), corner & 2 ? lb.hi.y() : lb.lo.y(),
                                   corner & 4 ? lb.hi.z() : lb.lo.z()) - c;
    along_hi = std::max(along_hi, std::abs(q.dot(d)));
    across_hi = std::max(across_hi, std::abs(q.dot(across)));
    z_lo = std::min(z_lo, q.z());
    z_hi = std::max(z_hi, q.z());
  }
  // Distance until the object's centre leaves its container's regions.
  double exit = 0;
  for (const auto& r : scene.containers[ci].regions) exit = std::max(exit, footprint_exit(r, c, d));
  out.length = exit + 2 * along_hi;  // travel until the object is fully out
  out.direction = d;
  // The swept box: from the object's start to its exit position.
  out.box.pose = geometry::Pose::Identity();
  out.box.pose.linear().col(0) = d;
  out.box.pose.linear().col(1) = across;
  out.box.pose.linear().col(2) = Vec3::UnitZ();
  out.box.pose.translation() = c + d * (out.length / 2) + Vec3(0, 0, (z_lo + z_hi) / 2);
  out.box.size = Vec3(out.length + 2 * along_hi, 2 * (across_hi + model.gripper_margin), std::max(1e-3, z_hi - z_lo));
  return out;
}

std::vector<ObjectPicks> simple_manipulator_picks(const geometry::Scene& scene,
                                                  const std::vector<perception::KeyplaceCamera>& kps,
                                                  const SimpleManipulatorOptions& model) {
  std::vector<geometry::CollisionShape> shapes;
  for (const auto& obj : scene.objects) shapes.emplace_back(obj.shape);
  std::vector<ObjectPicks> out(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& obj = scene.objects[i];
    const SimpleSweep sw = simple_sweep(scene, static_cast<int>(i), kps, model);
    out[i].keyplace = sw.keyplace;
    if (sw.keyplace < 0) continue;
    const Vec3 c = obj.pose.translation();
    Grasp g;
    g.time = model.grasp_time + 2 * sw.length / model.gripper_speed;
    const geometry::CollisionShape swept(geometry::Shape::box(sw.box.size));
    for (std::size_t j = 0; j < scene.objects.size(); ++j) {
      if (j == i || scene.objects[j].container != obj.container) continue;
      // Only what lies ahead on the way out can be in the way.
      if ((scene.objects[j].pose.translation() - c).dot(sw.direction) <= 0) continue;
      if (geometry::shapes_meet(swept, sw.box.pose, shapes[j], scene.objects[j].pose))
        g.blocked_by.push_back(static_cast<int>(j));
    }
    out[i].grasps = {g};
  }
  return out;
}

}  // namespace objsearch::builder::detail
