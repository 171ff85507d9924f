// The objects of the scene as the robot now knows it (docs/execution.md,
// "Moved and missing objects" and "Hidden objects"): the known objects as
// corrected, then the revealed ones, each checked where the kept stages
// (key-places, base motions) or the scene itself could not hold it.
#include "scene_objects.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "objsearch/error.hpp"
#include "objsearch/geometry/collision.hpp"

namespace objsearch::builder::detail {
namespace {

using geometry::Aabb;

std::string span(const Aabb& b) {
  return "(" + std::to_string(b.lo.x()) + ".." + std::to_string(b.hi.x()) + ", " + std::to_string(b.lo.y()) + ".." +
         std::to_string(b.hi.y()) + ")";
}

/// The shape shrunk by `by` on every side: touching a support or a
/// neighbour is standing on it, not overlapping it.
geometry::Shape shrunk(const geometry::Shape& s, double by) {
  geometry::Shape out = s;
  switch (s.kind) {
    case geometry::Shape::Kind::Box: out.size = (s.size.array() - 2 * by).max(1e-6); break;
    case geometry::Shape::Kind::Cylinder:
      out.radius = std::max(s.radius - by, 1e-6);
      out.length = std::max(s.length - 2 * by, 1e-6);
      break;
    case geometry::Shape::Kind::Sphere: out.radius = std::max(s.radius - by, 1e-6); break;
    case geometry::Shape::Kind::Mesh: {
      // Toward the centre of its bounds, per axis.
      const Aabb b = s.local_bounds();
      const geometry::Vec3 c = (b.lo + b.hi) / 2, half = ((b.hi - b.lo) / 2).cwiseMax(1e-9);
      const geometry::Vec3 f = ((half.array() - by).max(1e-6) / half.array()).matrix();
      for (auto& v : out.mesh.vertices) v = c + (v - c).cwiseProduct(f);
      break;
    }
  }
  return out;
}

}  // namespace

void check_on_floor(const geometry::Scene& scene, const geometry::MovableObject& o, const std::string& what) {
  const Aabb b = geometry::transformed_bounds(o.shape.local_bounds(), o.pose);
  if (b.lo.z() >= scene.floor.robot_height) return;
  const bool under_static = std::any_of(scene.statics.begin(), scene.statics.end(), [&](const auto& st) {
    const Aabb s = geometry::transformed_bounds(st.shape.local_bounds(), st.pose);
    return s.lo.z() < scene.floor.robot_height && s.lo.x() <= b.lo.x() && s.lo.y() <= b.lo.y() &&
           b.hi.x() <= s.hi.x() && b.hi.y() <= s.hi.y();
  });
  if (!under_static)
    throw Error(what + " at " + span(b) +
                " is outside every static's footprint: the key-places and base motions kept from the first "
                "build did not plan around it on the floor (build the scene with it instead)");
}

std::vector<geometry::MovableObject> corrected_objects(const geometry::Scene& scene,
                                                       const std::vector<geometry::MovableObject>& known,
                                                       const std::vector<geometry::MovableObject>& hidden,
                                                       const std::vector<geometry::MovableObject>& revealed,
                                                       const std::vector<geometry::ObjectCorrection>& corrections) {
  const std::string name = "set_corrections: ";
  auto index_in = [](const std::vector<geometry::MovableObject>& list, const std::string& id) {
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list[i].id == id) return static_cast<int>(i);
    return -1;
  };
  // Known objects, then revealed ones: a correction may name either.
  std::vector<geometry::MovableObject> all = known;
  all.insert(all.end(), revealed.begin(), revealed.end());
  std::vector<const geometry::ObjectCorrection*> of(all.size(), nullptr);
  for (std::size_t k = 0; k < corrections.size(); ++k) {
    const geometry::ObjectCorrection& c = corrections[k];
    const std::string who = name + "object '" + c.id + "'";
    const int i = index_in(all, c.id);
    if (i < 0) {
      if (index_in(hidden, c.id) >= 0) throw Error(who + " is hidden and not revealed: the robot does not know it yet");
      throw Error(who + " is not an object of the scene" + (scene.source.empty() ? "" : " '" + scene.source + "'"));
    }
    if (of[i]) throw Error(who + " is corrected twice");
    of[i] = &c;
    if (c.missing) continue;
    if (!c.pose.matrix().allFinite()) throw Error(who + ": its pose is not finite");
    const Eigen::Matrix3d r = c.pose.linear();
    if (!(r.transpose() * r).isApprox(Eigen::Matrix3d::Identity(), 1e-6) || !(std::abs(r.determinant() - 1) < 1e-6) ||
        !c.pose.matrix().row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)))
      throw Error(who + ": its pose is not a rigid motion (the rotation is not orthonormal)");
    if (!c.container.empty() && scene.container_index(c.container) < 0)
      throw Error(who + ": '" + c.container + "' is not a container of the scene");
  }
  std::vector<geometry::MovableObject> out;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (of[i] && of[i]->missing) continue;
    out.push_back(all[i]);
    if (!of[i]) continue;
    out.back().pose = of[i]->pose;
    if (!of[i]->container.empty()) out.back().container = of[i]->container;
  }
  const std::size_t n = out.size();
  // A moved object must be where it can be: not inside a static part or
  // another object (1 mm allowed: standing on or against one touches it).
  constexpr double kTouch = 1e-3;
  for (std::size_t i = 0; i < n; ++i) {
    const auto at = std::find_if(corrections.begin(), corrections.end(),
                                 [&](const geometry::ObjectCorrection& c) { return c.id == out[i].id; });
    if (at == corrections.end()) continue;
    const std::string who = name + "moved object '" + out[i].id + "'";
    const geometry::Vec3 t = out[i].pose.translation();
    const std::string at_where = who + " at (" + std::to_string(t.x()) + ", " + std::to_string(t.y()) + ", " +
                                 std::to_string(t.z()) + ") overlaps ";
    const geometry::CollisionShape mine(shrunk(out[i].shape, kTouch));
    for (const auto& st : scene.statics)
      if (geometry::shapes_meet(mine, out[i].pose, geometry::CollisionShape(st.shape), st.pose))
        throw Error(at_where + "the static part '" + st.name + "'");
    for (std::size_t j = 0; j < out.size(); ++j)
      if (j != i && geometry::shapes_meet(mine, out[i].pose, geometry::CollisionShape(out[j].shape), out[j].pose))
        throw Error(at_where + "the object '" + out[j].id + "'");
    check_on_floor(scene, out[i], who);
  }
  return out;
}

}  // namespace objsearch::builder::detail
