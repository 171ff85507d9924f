#include "objsearch/geometry/collision.hpp"

#include <algorithm>
#include <cmath>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "objsearch/error.hpp"

namespace objsearch::geometry {

struct CollisionShape::Impl {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
};

CollisionShape::CollisionShape(const Shape& shape) : impl_(std::make_unique<Impl>()), bounds_(shape.local_bounds()) {
  switch (shape.kind) {
    case Shape::Kind::Box: impl_->geometry = std::make_shared<fcl::Boxd>(shape.size); break;
    case Shape::Kind::Cylinder: impl_->geometry = std::make_shared<fcl::Cylinderd>(shape.radius, shape.length); break;
    case Shape::Kind::Sphere: impl_->geometry = std::make_shared<fcl::Sphered>(shape.radius); break;
    case Shape::Kind::Mesh: {
      if (shape.mesh.empty()) throw Error("CollisionShape: mesh '" + shape.mesh_path + "' has no triangles");
      if (shape.convex) {
        auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(shape.mesh.vertices.begin(), shape.mesh.vertices.end());
        auto faces = std::make_shared<std::vector<int>>();
        for (const auto& t : shape.mesh.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
        impl_->geometry =
            std::make_shared<fcl::Convexd>(vertices, static_cast<int>(shape.mesh.triangles.size()), faces);
        break;
      }
      auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
      std::vector<fcl::Triangle> tris;
      tris.reserve(shape.mesh.triangles.size());
      for (const auto& t : shape.mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
      model->beginModel();
      model->addSubModel(shape.mesh.vertices, tris);
      model->endModel();
      impl_->geometry = model;
      break;
    }
  }
  impl_->geometry->computeLocalAABB();
}

CollisionShape::~CollisionShape() = default;
CollisionShape::CollisionShape(CollisionShape&&) noexcept = default;
CollisionShape& CollisionShape::operator=(CollisionShape&&) noexcept = default;

bool shapes_meet(const CollisionShape& a, const Pose& pose_a, const CollisionShape& b, const Pose& pose_b) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a.impl_->geometry.get(), pose_a, b.impl_->geometry.get(), pose_b, request, result);
  return result.isCollision();
}

double shapes_distance(const CollisionShape& a, const Pose& pose_a, const CollisionShape& b, const Pose& pose_b) {
  fcl::DistanceRequestd request;  // no nearest points, unsigned: only the clearance is wanted
  // FCL's own GJK, not libccd's: FCL 0.7's libccd distance overstates
  // aligned pairs (two unit cubes 3 m apart along y: 3.162; a cylinder
  // 0.45 m beside a box: 0.450086), and every certified motion check
  // clears pieces by these distances, so they must never be too large.
  request.gjk_solver_type = fcl::GST_INDEP;
  request.distance_tolerance = 1e-8;
  fcl::DistanceResultd result;
  const double d =
      fcl::distance(a.impl_->geometry.get(), pose_a, b.impl_->geometry.get(), pose_b, request, result);
  return d > 0.0 ? d : 0.0;  // FCL reports "in collision" as a negative value (mostly -1)
}

Aabb transformed_bounds(const Aabb& local, const Pose& pose) {
  Aabb out;
  if (local.empty()) return out;
  for (int i = 0; i < 8; ++i)
    out.extend(pose * Vec3((i & 1) ? local.hi.x() : local.lo.x(), (i & 2) ? local.hi.y() : local.lo.y(),
                           (i & 4) ? local.hi.z() : local.lo.z()));
  return out;
}

double bounds_gap(const Aabb& a, const Pose& pose_a, const Aabb& b, const Pose& pose_b, double enough) {
  if (a.empty() || b.empty()) return 0.0;
  // In A's frame: B's axes are R's columns, t joins the centres.
  const Eigen::Matrix3d ra = pose_a.linear();
  const Eigen::Matrix3d r = ra.transpose() * pose_b.linear();
  const Vec3 t = ra.transpose() * (pose_b * (0.5 * (b.lo + b.hi)) - pose_a * (0.5 * (a.lo + a.hi)));
  const Vec3 ha = 0.5 * (a.hi - a.lo), hb = 0.5 * (b.hi - b.lo);
  const Eigen::Matrix3d abs_r = r.cwiseAbs();
  // Projections are 1-Lipschitz, so each axis' gap is at most the distance.
  double best = 0.0;
  for (int i = 0; i < 3 && best < enough; ++i) best = std::max(best, std::abs(t[i]) - ha[i] - hb.dot(abs_r.row(i)));
  for (int j = 0; j < 3 && best < enough; ++j)
    best = std::max(best, std::abs(t.dot(r.col(j))) - ha.dot(abs_r.col(j)) - hb[j]);
  for (int i = 0; i < 3 && best < enough; ++i)
    for (int j = 0; j < 3 && best < enough; ++j) {
      // Axis A_i x B_j, of length sqrt(1 - R_ij^2); B_m . axis = +-R_{i,k}
      // for the other two m, k of B's axes.
      const double length = std::sqrt(std::max(0.0, 1.0 - r(i, j) * r(i, j)));
      if (length < 1e-6) continue;
      const Vec3 axis = Vec3::Unit(i).cross(r.col(j));
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double rb = hb[j1] * abs_r(i, j2) + hb[j2] * abs_r(i, j1);
      best = std::max(best, (std::abs(t.dot(axis)) - ha.dot(axis.cwiseAbs()) - rb) / length);
    }
  return best;
}

}  // namespace objsearch::geometry
