#include "objsearch/motion/static_world.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>

#include <limits>

namespace objsearch::motion {
namespace {

// The broad phase holds one axis-aligned box per static part (its world
// bounds) as a proxy; the exact test is then shapes_meet / shapes_distance
// on the part's own CollisionShape. That keeps FCL's geometry of a
// CollisionShape private to geometry/collision.cpp, and the proxies' bounds
// are exactly the parts' bounds, so the broad phase prunes nothing it should
// not (a bound on the distance is a lower bound on the parts' distance).
std::shared_ptr<fcl::CollisionObjectd> box_proxy(const geometry::Aabb& box, void* user) {
  const geometry::Vec3 size = (box.hi - box.lo).cwiseMax(1e-9);
  auto object = std::make_shared<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(size));
  object->setTranslation(0.5 * (box.lo + box.hi));
  object->computeAABB();
  object->setUserData(user);
  return object;
}

/// The query's proxy, one per thread and reused: a fresh box and object per
/// query was a tenth of an arm check's cost in allocation alone.
fcl::CollisionObjectd* query_proxy(const geometry::Aabb& box) {
  struct Proxy {
    std::shared_ptr<fcl::Boxd> shape = std::make_shared<fcl::Boxd>(1.0, 1.0, 1.0);
    fcl::CollisionObjectd object{shape};
  };
  thread_local Proxy proxy;
  proxy.shape->side = (box.hi - box.lo).cwiseMax(1e-9);
  proxy.shape->computeLocalAABB();
  proxy.object.setTranslation(0.5 * (box.lo + box.hi));
  proxy.object.computeAABB();
  return &proxy.object;
}

}  // namespace

struct StaticWorld::Impl {
  std::vector<geometry::CollisionShape> shapes;
  std::vector<geometry::Pose> poses;
  std::vector<std::shared_ptr<fcl::CollisionObjectd>> proxies;  // userData: index + 1 into shapes
  fcl::DynamicAABBTreeCollisionManagerd manager;

  // A query: the shape, its pose, and the answer so far.
  struct Query {
    const Impl* world;
    const geometry::CollisionShape* shape;
    const geometry::Pose* pose;
    bool hit = false;
    double distance = std::numeric_limits<double>::infinity();
  };

  static std::size_t part_of(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b) {
    // Exactly one of the pair is a registered proxy (the query has no user data).
    const auto tag = reinterpret_cast<std::uintptr_t>(a->getUserData() ? a->getUserData() : b->getUserData());
    return static_cast<std::size_t>(tag - 1);
  }

  static bool on_overlap(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
    auto* q = static_cast<Query*>(data);
    const std::size_t i = part_of(a, b);
    // The boxes' bounds overlap; their turned boxes may still be apart.
    q->hit = geometry::bounds_gap(q->shape->local_bounds(), *q->pose, q->world->shapes[i].local_bounds(),
                                  q->world->poses[i], std::numeric_limits<double>::min()) <= 0 &&
             geometry::shapes_meet(*q->shape, *q->pose, q->world->shapes[i], q->world->poses[i]);
    return q->hit;  // true stops the traversal
  }

  static bool on_near(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data, double& best) {
    auto* q = static_cast<Query*>(data);
    // FCL measures the first leaf it reaches whatever its bounds' distance;
    // a part whose bounds (world boxes, then both shapes' own turned boxes)
    // are already farther than the answer so far (or the caller's `below`)
    // cannot lower it.
    const std::size_t i = part_of(a, b);
    if (a->getAABB().distance(b->getAABB()) < q->distance &&
        geometry::bounds_gap(q->shape->local_bounds(), *q->pose, q->world->shapes[i].local_bounds(),
                             q->world->poses[i], q->distance) < q->distance) {
      const double d = geometry::shapes_distance(*q->shape, *q->pose, q->world->shapes[i], q->world->poses[i]);
      if (d < q->distance) q->distance = d;
    }
    best = q->distance;
    return q->distance <= 0.0;
  }

  static bool on_near_bounds(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data, double& best) {
    auto* q = static_cast<Query*>(data);
    const double d = a->getAABB().distance(b->getAABB());
    if (d < q->distance) q->distance = d;
    best = q->distance;
    return q->distance <= 0.0;
  }
};

StaticWorld::StaticWorld(const geometry::Scene& scene) : StaticWorld(scene, {}) {}

StaticWorld::StaticWorld(const geometry::Scene& scene, const std::vector<int>& objects)
    : impl_(std::make_unique<Impl>()) {
  for (const auto& part : scene.statics) add(part.shape, part.pose);
  for (int o : objects) add(scene.objects.at(o).shape, scene.objects.at(o).pose);
  finish();
}

void StaticWorld::add(const geometry::Shape& shape, const geometry::Pose& pose) {
  impl_->shapes.emplace_back(shape);
  impl_->poses.push_back(pose);
  const geometry::Aabb box = geometry::transformed_bounds(impl_->shapes.back().local_bounds(), pose);
  impl_->proxies.push_back(box_proxy(box, reinterpret_cast<void*>(static_cast<std::uintptr_t>(impl_->shapes.size()))));
}

void StaticWorld::finish() {
  std::vector<fcl::CollisionObjectd*> objects;
  for (const auto& proxy : impl_->proxies) objects.push_back(proxy.get());
  impl_->manager.registerObjects(objects);
  impl_->manager.setup();
}

StaticWorld::~StaticWorld() = default;
StaticWorld::StaticWorld(StaticWorld&&) noexcept = default;
StaticWorld& StaticWorld::operator=(StaticWorld&&) noexcept = default;

bool StaticWorld::collides(const geometry::CollisionShape& shape, const geometry::Pose& pose) const {
  if (impl_->proxies.empty()) return false;
  Impl::Query q{impl_.get(), &shape, &pose};
  impl_->manager.collide(query_proxy(geometry::transformed_bounds(shape.local_bounds(), pose)), &q, &Impl::on_overlap);
  return q.hit;
}

double StaticWorld::distance(const geometry::CollisionShape& shape, const geometry::Pose& pose, double below) const {
  if (impl_->proxies.empty()) return std::numeric_limits<double>::infinity();
  Impl::Query q{impl_.get(), &shape, &pose};
  q.distance = below;
  impl_->manager.distance(query_proxy(geometry::transformed_bounds(shape.local_bounds(), pose)), &q, &Impl::on_near);
  return q.distance;
}

double StaticWorld::distance_bound(const geometry::Aabb& box) const {
  if (impl_->proxies.empty()) return std::numeric_limits<double>::infinity();
  Impl::Query q{impl_.get(), nullptr, nullptr};
  impl_->manager.distance(query_proxy(box), &q, &Impl::on_near_bounds);
  return q.distance;
}

}  // namespace objsearch::motion
