// The 3D scene generators (generators/scenes.hpp): determinism, the counts
// docs/scenes.md promises, and the geometric conventions, checked with
// separation and containment tests written here (not the library's).
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "objsearch/error.hpp"
#include "objsearch/generators/scenes.hpp"
#include "objsearch/geometry/scene.hpp"
#include "objsearch/geometry/scene_io.hpp"

using namespace objsearch;
using geometry::Aabb;
using geometry::Container;
using geometry::MovableObject;
using geometry::OrientedBox;
using geometry::Pose;
using geometry::Scene;
using geometry::Shape;
using geometry::Vec3;
using Vec2 = Eigen::Vector2d;

namespace {

constexpr double kTol = 1e-9;
constexpr double kGap = 0.005;  // the generators' gap between objects

// ---- equality -----------------------------------------------------------------

bool same_pose(const Pose& a, const Pose& b) { return a.matrix() == b.matrix(); }

bool same_shape(const Shape& a, const Shape& b) {
  return a.kind == b.kind && a.size == b.size && a.radius == b.radius && a.length == b.length;
}

bool same_box(const OrientedBox& a, const OrientedBox& b) { return same_pose(a.pose, b.pose) && a.size == b.size; }

template <class T, class Eq>
bool same_list(const std::vector<T>& a, const std::vector<T>& b, Eq eq) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!eq(a[i], b[i])) return false;
  return true;
}

/// Every field the generators set, compared exactly.
bool same_scene(const Scene& a, const Scene& b) {
  auto part = [](const geometry::StaticPart& x, const geometry::StaticPart& y) {
    return x.name == y.name && same_shape(x.shape, y.shape) && same_pose(x.pose, y.pose);
  };
  auto surface = [](const geometry::SupportSurface& x, const geometry::SupportSurface& y) {
    return same_pose(x.pose, y.pose) && x.size == y.size;
  };
  auto container = [&](const Container& x, const Container& y) {
    return x.id == y.id && x.prior == y.prior && same_list(x.regions, y.regions, same_box) &&
           same_list(x.surfaces, y.surfaces, surface);
  };
  auto object = [](const MovableObject& x, const MovableObject& y) {
    return x.id == y.id && x.container == y.container && same_shape(x.shape, y.shape) && same_pose(x.pose, y.pose);
  };
  return a.name == b.name && same_list(a.statics, b.statics, part) && same_list(a.containers, b.containers, container) &&
         same_list(a.objects, b.objects, object) && same_shape(a.target, b.target) &&
         same_list(a.open_space.regions, b.open_space.regions, same_box) &&
         same_list(a.floor.areas, b.floor.areas, same_box) && a.start == b.start &&
         a.camera.height == b.camera.height && a.cells.kind == b.cells.kind;
}

bool same_objects(const Scene& a, const Scene& b) {
  if (a.objects.size() != b.objects.size()) return false;
  for (size_t i = 0; i < a.objects.size(); ++i)
    if (!same_pose(a.objects[i].pose, b.objects[i].pose) || !same_shape(a.objects[i].shape, b.objects[i].shape))
      return false;
  return true;
}

// ---- geometry written for the test -----------------------------------------------

std::array<Vec3, 8> corners(const Aabb& b, const Pose& p) {
  std::array<Vec3, 8> out;
  for (int i = 0; i < 8; ++i)
    out[i] = p * Vec3(i & 1 ? b.hi.x() : b.lo.x(), i & 2 ? b.hi.y() : b.lo.y(), i & 4 ? b.hi.z() : b.lo.z());
  return out;
}

bool in_box(const OrientedBox& box, const Vec3& p, double tol = kTol) {
  const Vec3 local = box.pose.inverse() * p;
  return (local.cwiseAbs().array() <= (box.size / 2).array() + tol).all();
}

/// Inside the x-y rectangle of the box (its z is ignored: floor areas).
bool in_rect(const OrientedBox& box, const Vec3& p) {
  const Vec3 local = box.pose.inverse() * p;
  return std::abs(local.x()) <= box.size.x() / 2 + kTol && std::abs(local.y()) <= box.size.y() / 2 + kTol;
}

bool upright(const Pose& p) { return (p.rotation() * Vec3::UnitZ() - Vec3::UnitZ()).norm() < 1e-9; }

struct Obb {
  Vec3 centre;
  Eigen::Matrix3d axes;
  Vec3 half;
};

/// The box of a shape's local bounds under its pose, shrunk by `shrink`
/// (conservative for cylinders).
Obb obb_of(const Shape& s, const Pose& p, double shrink = 0.0) {
  const Aabb b = s.local_bounds();
  return {p * ((b.lo + b.hi) / 2), p.rotation(), (b.hi - b.lo) / 2 - Vec3::Constant(shrink)};
}

/// Separating-axis test (15 axes): true if some axis shows a gap >= `gap`.
bool separated(const Obb& a, const Obb& b, double gap) {
  std::vector<Vec3> axes;
  for (int i = 0; i < 3; ++i) {
    axes.push_back(a.axes.col(i));
    axes.push_back(b.axes.col(i));
    for (int j = 0; j < 3; ++j) {
      const Vec3 c = a.axes.col(i).cross(b.axes.col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  }
  for (const Vec3& n : axes) {
    double ra = 0, rb = 0;
    for (int i = 0; i < 3; ++i) {
      ra += a.half[i] * std::abs(n.dot(a.axes.col(i)));
      rb += b.half[i] * std::abs(n.dot(b.axes.col(i)));
    }
    if (std::abs(n.dot(b.centre - a.centre)) >= ra + rb + gap - kTol) return true;
  }
  return false;
}

/// An upright object seen from above: a disc or a rectangle in world x-y.
struct Footprint {
  bool disc;
  Vec2 centre;
  double yaw;
  Vec2 half;  ///< disc: radius in x
  double z0, z1;
};

Footprint footprint(const MovableObject& o) {
  const Aabb b = o.shape.local_bounds();
  const Vec3 c = o.pose * ((b.lo + b.hi) / 2);
  const Vec3 x = o.pose.rotation().col(0);
  return {o.shape.kind == Shape::Kind::Cylinder, c.head<2>(), std::atan2(x.y(), x.x()),
          ((b.hi - b.lo) / 2).head<2>(), c.z() + b.lo.z() - (b.lo.z() + b.hi.z()) / 2,
          c.z() + b.hi.z() - (b.lo.z() + b.hi.z()) / 2};
}

double rect_point_distance(const Footprint& r, const Vec2& p) {
  const Vec2 q = (Eigen::Rotation2Dd(-r.yaw) * (p - r.centre)).cwiseAbs() - r.half;
  return q.cwiseMax(0.0).norm();
}

/// The 2D separation of two upright footprints, at least `gap` apart.
bool footprints_apart(const Footprint& a, const Footprint& b, double gap) {
  if (a.disc && b.disc) return (a.centre - b.centre).norm() >= a.half.x() + b.half.x() + gap - kTol;
  if (a.disc) return rect_point_distance(b, a.centre) >= a.half.x() + gap - kTol;
  if (b.disc) return rect_point_distance(a, b.centre) >= b.half.x() + gap - kTol;
  for (const Footprint* f : {&a, &b})
    for (double t : {f->yaw, f->yaw + M_PI / 2}) {
      const Vec2 n(std::cos(t), std::sin(t));
      auto r = [&](const Footprint& g) {
        return g.half.x() * std::abs(std::cos(g.yaw - t)) + g.half.y() * std::abs(std::sin(g.yaw - t));
      };
      if (std::abs(n.dot(b.centre - a.centre)) >= r(a) + r(b) + gap - kTol) return true;
    }
  return false;
}

bool objects_apart(const MovableObject& a, const MovableObject& b, double gap) {
  if (upright(a.pose) && upright(b.pose)) {
    const Footprint fa = footprint(a), fb = footprint(b);
    if (fa.z1 + gap <= fb.z0 + kTol || fb.z1 + gap <= fa.z0 + kTol) return true;
    return footprints_apart(fa, fb, gap);
  }
  return separated(obb_of(a.shape, a.pose), obb_of(b.shape, b.pose), gap);
}

/// Statics that stand in the robot's way (below its height).
std::vector<Obb> floor_obstacles(const Scene& s) {
  std::vector<Obb> out;
  for (const auto& p : s.statics) {
    const Obb o = obb_of(p.shape, p.pose);
    double bottom = o.centre.z();
    for (int i = 0; i < 3; ++i) bottom -= o.half[i] * std::abs(o.axes(2, i));
    if (bottom < s.floor.robot_height) out.push_back(o);
  }
  return out;
}

/// Distance in x-y from a point to an upright box's footprint.
double footprint_distance(const Obb& o, const Vec2& p) {
  const Vec3 local = o.axes.transpose() * (Vec3(p.x(), p.y(), o.centre.z()) - o.centre);
  return (local.head<2>().cwiseAbs() - o.half.head<2>()).cwiseMax(0.0).norm();
}

bool on_floor(const Scene& s, const Vec2& p) {
  for (const OrientedBox& a : s.floor.areas)
    if (in_rect(a, Vec3(p.x(), p.y(), 0))) return true;
  return false;
}

// ---- the conventions -------------------------------------------------------------------

/// All 8 corners of its local bounds inside one region of its container.
bool inside_region(const Scene& s, const MovableObject& o) {
  const int k = s.container_index(o.container);
  if (k < 0) return false;
  const auto pts = corners(o.shape.local_bounds(), o.pose);
  for (const OrientedBox& r : s.containers[k].regions) {
    bool all = true;
    for (const Vec3& p : pts) all = all && in_box(r, p);
    if (all) return true;
  }
  return false;
}

/// Upright, bottom within 1 mm of one of its container's surfaces, centre over it.
bool rests_on_surface(const Scene& s, const MovableObject& o) {
  const int k = s.container_index(o.container);
  if (k < 0 || !upright(o.pose)) return false;
  const Footprint f = footprint(o);
  for (const auto& t : s.containers[k].surfaces) {
    const Vec3 local = t.pose.inverse() * Vec3(f.centre.x(), f.centre.y(), f.z0);
    if (upright(t.pose) && std::abs(local.z()) <= 0.001 && std::abs(local.x()) <= t.size.x() / 2 &&
        std::abs(local.y()) <= t.size.y() / 2)
      return true;
  }
  return false;
}

void check_inside_regions(const Scene& s) {
  for (const MovableObject& o : s.objects) {
    INFO("object " << o.id);
    CHECK(inside_region(s, o));
  }
}

void check_no_overlaps(const Scene& s) {
  for (size_t i = 0; i < s.objects.size(); ++i)
    for (size_t j = i + 1; j < s.objects.size(); ++j) {
      INFO(s.objects[i].id << " and " << s.objects[j].id);
      CHECK(objects_apart(s.objects[i], s.objects[j], kGap));
    }
  // Touching a board from above is resting, not overlapping: shrink by 1 mm.
  for (const MovableObject& o : s.objects)
    for (const auto& p : s.statics) {
      INFO(o.id << " and static " << p.name);
      CHECK(separated(obb_of(o.shape, o.pose, 0.001), obb_of(p.shape, p.pose), 0.0));
    }
}

void check_resting(const Scene& s) {
  for (const MovableObject& o : s.objects) {
    INFO("object " << o.id);
    CHECK(rests_on_surface(s, o));
  }
}

void check_start(const Scene& s) {
  const Vec2 start = s.start.head<2>();
  CHECK(on_floor(s, start));
  for (const Obb& o : floor_obstacles(s)) CHECK(footprint_distance(o, start) >= s.floor.robot_radius);
}

/// At least 0.8 m of free floor in front of every region (its local -y);
/// the band starts 5 cm out, past a cabinet's 2 cm face frame.
void check_front_clearance(const Scene& s) {
  const std::vector<Obb> obstacles = floor_obstacles(s);
  for (const Container& c : s.containers)
    for (const OrientedBox& r : c.regions) {
      INFO("container " << c.id);
      for (double u = -0.5; u <= 0.5 + kTol; u += 0.1)
        for (double d = 0.05; d <= 0.85 + kTol; d += 0.05) {
          const Vec3 p = r.pose * Vec3(u * r.size.x(), -r.size.y() / 2 - d, 0);
          INFO("at " << p.x() << ", " << p.y());
          CHECK(on_floor(s, p.head<2>()));
          for (const Obb& o : obstacles) CHECK(footprint_distance(o, p.head<2>()) > 0);
        }
    }
}

void check_conventions(const Scene& s) {
  CHECK_NOTHROW(geometry::validate_scene(s));
  check_inside_regions(s);
  check_no_overlaps(s);
  check_resting(s);
  check_start(s);
}

double region_volume(const Container& c) {
  double v = 0;
  for (const OrientedBox& r : c.regions) v += r.size.prod();
  return v;
}

long long voxel_count(const Container& c, double voxel) {
  long long n = 0;
  for (const OrientedBox& r : c.regions) {
    long long m = 1;
    for (int i = 0; i < 3; ++i) m *= static_cast<long long>(std::ceil(r.size[i] / voxel - 1e-9));
    n += m;
  }
  return n;
}

std::map<std::string, int> per_container(const Scene& s) {
  std::map<std::string, int> n;
  for (const MovableObject& o : s.objects) ++n[o.container];
  return n;
}

}  // namespace

TEST_CASE("tabletop scene: Dogar's table, half bottles and half boxes", "[scene_generators]") {
  for (int n : {4, 6, 8, 12})
    for (std::uint64_t seed : {1, 2, 3, 17, 99}) {
      INFO("n = " << n << ", seed " << seed);
      generators::TabletopSceneOptions o;
      o.num_objects = n;
      const Scene s = generators::tabletop_scene(seed, o);
      CHECK(same_scene(s, generators::tabletop_scene(seed, o)));
      CHECK_FALSE(same_objects(s, generators::tabletop_scene(seed + 1000, o)));
      REQUIRE(s.objects.size() == static_cast<size_t>(n));
      int bottles = 0, boxes = 0;
      for (const MovableObject& obj : s.objects) {
        bottles += obj.shape.kind == Shape::Kind::Cylinder && obj.shape.radius == 0.035 && obj.shape.length == 0.20;
        boxes += obj.shape.kind == Shape::Kind::Box && obj.shape.size == Vec3(0.16, 0.10, 0.25);
      }
      CHECK(bottles == n / 2 + n % 2);
      CHECK(boxes == n / 2);
      REQUIRE(s.containers.size() == 1);
      const Container& table = s.containers[0];
      CHECK(table.id == "table");
      REQUIRE(table.surfaces.size() == 1);
      CHECK(table.surfaces[0].pose.translation().z() == Approx(0.75));
      CHECK(table.surfaces[0].size == Vec2(1.4, 0.8));
      CHECK(region_volume(table) == Approx(1.4 * 0.8 * 0.30));
      CHECK(s.cells.kind == geometry::CellModel::Kind::Poses);
      CHECK(s.cells.xy_step == 0.02);
      CHECK(s.cells.yaw_steps == 4);
      CHECK(s.start.y() < 0);  // in front of the table's front edge (y = 0)
      check_conventions(s);
      check_front_clearance(s);
    }
}

TEST_CASE("tabletop scene: impossible packing throws", "[scene_generators]") {
  generators::TabletopSceneOptions o;
  o.num_objects = 80;
  CHECK_THROWS_AS(generators::tabletop_scene(1, o), Error);
}

TEST_CASE("Dogar 6.2 scenes: shelf, cabinet, fridge", "[scene_generators]") {
  struct Expect {
    const char* name;
    Scene (*make)();
    size_t objects, levels;
  };
  for (const Expect& e : {Expect{"shelf", generators::shelf_scene, 8, 3}, Expect{"cabinet", generators::cabinet_scene, 7, 2},
                          Expect{"fridge", generators::fridge_scene, 9, 3}}) {
    INFO(e.name);
    const Scene s = e.make();
    CHECK(same_scene(s, e.make()));
    CHECK(s.objects.size() == e.objects);
    REQUIRE(s.containers.size() == 1);
    CHECK(s.containers[0].id == e.name);
    CHECK(s.containers[0].regions.size() == e.levels);
    CHECK(s.containers[0].surfaces.size() == e.levels);
    check_conventions(s);
    check_front_clearance(s);
  }
}

TEST_CASE("home scenes: Omega^2's counts and priors", "[scene_generators]") {
  struct Expect {
    const char* domain;
    size_t objects, containers, rooms;
    std::vector<double> priors;  // the first containers'; the rest are 1
  };
  const std::vector<Expect> expect = {
      {"pomaria2", 24, 3, 3, {14.8, 9.6}},
      {"merom0", 32, 4, 4, {}},
      {"benevolence2", 21, 3, 6, {}},
      {"merom1", 75, 10, 6, {28, 10, 2.35}},
  };
  CHECK(generators::home_domains() == std::vector<std::string>{"pomaria2", "merom0", "benevolence2", "merom1"});
  for (const Expect& e : expect)
    for (std::uint64_t seed : {1, 2, 7}) {
      INFO(e.domain << " seed " << seed);
      const Scene s = generators::home_scene(e.domain, seed);
      CHECK(same_scene(s, generators::home_scene(e.domain, seed)));
      CHECK_FALSE(same_objects(s, generators::home_scene(e.domain, seed + 1)));
      CHECK(s.objects.size() == e.objects);
      REQUIRE(s.containers.size() == e.containers);
      for (size_t k = 0; k < s.containers.size(); ++k)
        CHECK(s.containers[k].prior == (k < e.priors.size() ? e.priors[k] : 1.0));
      for (const auto& [id, n] : per_container(s)) {
        INFO(id);
        CHECK(n >= 1);
        CHECK(n <= 8);
      }
      CHECK(s.open_space.regions.size() == e.rooms);
      CHECK(s.floor.areas.size() == e.rooms);
      CHECK(s.open_space.voxel_size == 0.1);
      CHECK(s.open_space.prior == 0.01);
      for (const OrientedBox& r : s.open_space.regions) CHECK(r.size.z() == Approx(2.0));
      CHECK(s.cells.kind == geometry::CellModel::Kind::Voxels);
      CHECK(s.cells.voxel_size == 0.01);
      check_conventions(s);
      check_front_clearance(s);
    }
}

TEST_CASE("home scenes: Merom1's container voxels stay under two million", "[scene_generators]") {
  const Scene s = generators::home_scene("merom1", 1);
  long long voxels = 0;
  for (const Container& c : s.containers) voxels += voxel_count(c, s.cells.voxel_size);
  CHECK(voxels < 2000000);
  CHECK(voxels > 1000000);  // and large enough to exercise the perception at scale
}

TEST_CASE("home scenes: furniture is fixed per domain, walls have doorways", "[scene_generators]") {
  const Scene a = generators::home_scene("merom0", 1), b = generators::home_scene("merom0", 5);
  CHECK(same_list(a.statics, b.statics, [](const geometry::StaticPart& x, const geometry::StaticPart& y) {
    return x.name == y.name && same_pose(x.pose, y.pose);
  }));
  int walls = 0;
  for (const auto& p : a.statics)
    if (p.name.rfind("wall", 0) == 0) {
      ++walls;
      CHECK(p.shape.size.z() == 2.5);
      CHECK((p.shape.size.x() == Approx(0.1) || p.shape.size.y() == Approx(0.1)));
    }
  // 2 x 2 rooms: 8 outer segments and 4 inner ones split in two by a door.
  CHECK(walls == 8 + 4 * 2);
  CHECK_THROWS_AS(generators::home_scene("pomaria9", 1), Error);
}

TEST_CASE("scene generator checks: the test's own geometry catches broken scenes", "[scene_generators]") {
  Scene s = generators::shelf_scene();
  MovableObject& o = s.objects[0];
  REQUIRE(inside_region(s, o));
  REQUIRE(rests_on_surface(s, o));
  const Pose saved = o.pose;
  o.pose.translation().z() += 0.002;  // floating
  CHECK_FALSE(rests_on_surface(s, o));
  o.pose = saved;
  o.pose.translation().y() -= 0.3;  // out of the front
  CHECK_FALSE(inside_region(s, o));
  o.pose = saved;
  o.pose.rotate(Eigen::AngleAxisd(0.3, Vec3::UnitX()));  // tipped over
  CHECK_FALSE(rests_on_surface(s, o));
  o.pose = saved;

  // Two objects: a rotated box and a disc 4 mm apart are too close, 6 mm is fine.
  MovableObject box{"b", Shape::box(Vec3(0.2, 0.1, 0.2)), Pose::Identity(), "shelf"};
  box.pose.rotate(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitZ()));
  MovableObject can{"c", Shape::cylinder(0.05, 0.2), Pose::Identity(), "shelf"};
  const Vec2 out = Vec2(-std::sin(M_PI / 4), std::cos(M_PI / 4));  // the box's local +y
  can.pose.translation().head<2>() = out * (0.05 + 0.05 + 0.004);
  CHECK_FALSE(objects_apart(box, can, kGap));
  can.pose.translation().head<2>() = out * (0.05 + 0.05 + 0.006);
  CHECK(objects_apart(box, can, kGap));
  can.pose.translation().z() = 0.206;  // stacked above: apart
  can.pose.translation().head<2>().setZero();
  CHECK(objects_apart(box, can, kGap));
  // Boxes: the yawed one's corner reaches 0.106 along x.
  MovableObject other{"d", Shape::box(Vec3(0.1, 0.1, 0.2)), Pose::Identity(), "shelf"};
  other.pose.translation().x() = 0.05 + 0.15 * std::sqrt(0.5) + 0.004;
  CHECK_FALSE(objects_apart(box, other, kGap));
  other.pose.translation().x() += 0.002;
  CHECK(objects_apart(box, other, kGap));
  // The 3D test agrees on boxes.
  CHECK_FALSE(separated(obb_of(box.shape, box.pose), obb_of(other.shape, other.pose), 0.0078));
  CHECK(separated(obb_of(box.shape, box.pose), obb_of(other.shape, other.pose), 0.0058));
}

// Not run by default: prints what docs/scenes.md reports.
TEST_CASE("scene report", "[.scene_report]") {
  auto report = [](const Scene& s) {
    std::printf("%s: %zu objects, %zu containers, %zu statics\n", s.name.c_str(), s.objects.size(),
                s.containers.size(), s.statics.size());
    const std::map<std::string, int> n = per_container(s);
    long long total = 0;
    for (const Container& c : s.containers) {
      const long long v = voxel_count(c, 0.01);
      total += v;
      std::printf("  %-18s prior %5.2f  objects %d  regions %zu  volume %.4f m^3  1 cm voxels %lld\n", c.id.c_str(),
                  c.prior, n.count(c.id) ? n.at(c.id) : 0, c.regions.size(), region_volume(c), v);
    }
    std::printf("  total 1 cm voxels %lld\n", total);
  };
  report(generators::tabletop_scene(1, {}));
  report(generators::shelf_scene());
  report(generators::cabinet_scene());
  report(generators::fridge_scene());
  for (const std::string& d : generators::home_domains()) report(generators::home_scene(d, 1));
}

// Not run by default: regenerates data/scenes/ (docs/scenes.md has the
// command), then reads each file back and checks it like a generated scene.
TEST_CASE("make scenes: write data/scenes/*.yaml", "[.make_scenes]") {
  const std::filesystem::path dir = std::filesystem::path(OBJSEARCH_DATA_DIR) / "scenes";
  std::filesystem::create_directories(dir);
  std::vector<std::pair<std::string, Scene>> scenes = {
      {"tabletop", generators::tabletop_scene(1, {})},
      {"shelf", generators::shelf_scene()},
      {"cabinet", generators::cabinet_scene()},
      {"fridge", generators::fridge_scene()},
  };
  for (const std::string& d : generators::home_domains()) scenes.emplace_back("home-" + d, generators::home_scene(d, 1));
  for (const auto& [name, scene] : scenes) {
    INFO(name);
    const std::string path = (dir / (name + ".yaml")).string();
    geometry::save_scene(scene, path);
    const Scene back = geometry::load_scene(path);
    CHECK(back.objects.size() == scene.objects.size());
    CHECK(back.containers.size() == scene.containers.size());
    CHECK(back.statics.size() == scene.statics.size());
    check_conventions(back);
  }
}
