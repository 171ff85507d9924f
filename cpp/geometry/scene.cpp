// Scene helpers and validation. Validation is separate from the YAML loader
// so scenes built in code (generators, Python) get the same checks; the
// loader passes a locator so messages also name the line.
#include "objsearch/geometry/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "objsearch/error.hpp"
#include "objsearch/geometry/scene_io.hpp"

namespace objsearch::geometry {

bool OrientedBox::contains(const Vec3& p, double margin) const {
  const Vec3 local = pose.inverse() * p;
  return (local.cwiseAbs().array() <= (size / 2).array() + margin).all();
}

Aabb OrientedBox::bounds() const {
  Aabb b;
  for (int i = 0; i < 8; ++i) b.extend(corner(i));
  return b;
}

Vec3 OrientedBox::corner(int k) const {
  const Vec3 h = size / 2;
  return pose * Vec3((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(), (k & 4) ? h.z() : -h.z());
}

int Scene::container_index(const std::string& id) const {
  for (size_t i = 0; i < containers.size(); ++i)
    if (containers[i].id == id) return static_cast<int>(i);
  return -1;
}

int Scene::object_index(const std::string& id) const {
  for (size_t i = 0; i < objects.size(); ++i)
    if (objects[i].id == id) return static_cast<int>(i);
  return -1;
}

namespace {

using Where = std::function<std::string(const std::string&)>;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// One object per validation so each check is a line and every message has
// the same "where: field: what" form.
class Checker {
 public:
  explicit Checker(const Where& where) : where_(where) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw Error(where_(field) + ": " + field + ": " + what);
  }
  void finite(const std::string& field, double v) const {
    if (!std::isfinite(v)) fail(field, "must be a finite number, got " + fmt(v));
  }
  void positive(const std::string& field, double v) const {
    if (!(v > 0) || !std::isfinite(v)) fail(field, "must be positive, got " + fmt(v));
  }
  void at_least(const std::string& field, double v, double lo) const {
    if (!(v >= lo) || !std::isfinite(v)) fail(field, "must be >= " + fmt(lo) + ", got " + fmt(v));
  }
  void positive(const std::string& field, const Vec3& v, int n = 3) const {
    for (int i = 0; i < n; ++i)
      if (!(v[i] > 0) || !std::isfinite(v[i])) fail(field, "every entry must be positive, got " + fmt(v[i]) + " at [" + std::to_string(i) + "]");
  }
  void pose(const std::string& field, const Pose& p) const {
    if (!p.matrix().allFinite()) fail(field, "must be finite");
  }
  void shape(const std::string& field, const Shape& s) const {
    switch (s.kind) {
      case Shape::Kind::Box: positive(field + ".box", s.size); break;
      case Shape::Kind::Cylinder:
        positive(field + ".cylinder.radius", s.radius);
        positive(field + ".cylinder.length", s.length);
        break;
      case Shape::Kind::Sphere: positive(field + ".sphere", s.radius); break;
      case Shape::Kind::Mesh:
        positive(field + ".scale", s.scale);
        if (s.mesh.empty()) fail(field + ".mesh", "mesh '" + s.mesh_path + "' has no triangles (not loaded?)");
        break;
    }
  }
  void box(const std::string& field, const OrientedBox& b) const {
    pose(field + ".pose", b.pose);
    positive(field + ".size", b.size);
  }

 private:
  const Where& where_;
};

std::string at(const std::string& list, size_t i) { return list + "[" + std::to_string(i) + "]"; }

/// RFC 3629: no overlong forms, no surrogates, nothing past U+10FFFF.
bool valid_utf8(const std::string& s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned c = p[i];
    int len = 0;
    unsigned lo = 0x80, hi = 0xbf;  // the second byte's range
    if (c < 0x80) len = 1;
    else if (c >= 0xc2 && c <= 0xdf) len = 2;
    else if (c >= 0xe0 && c <= 0xef) len = 3, lo = c == 0xe0 ? 0xa0 : 0x80, hi = c == 0xed ? 0x9f : 0xbf;
    else if (c >= 0xf0 && c <= 0xf4) len = 4, lo = c == 0xf0 ? 0x90 : 0x80, hi = c == 0xf4 ? 0x8f : 0xbf;
    else return false;
    if (i + len > n) return false;
    for (int k = 1; k < len; ++k) {
      const unsigned b = p[i + k];
      if (k == 1 ? (b < lo || b > hi) : (b < 0x80 || b > 0xbf)) return false;
    }
    i += len;
  }
  return true;
}

double region_cells(const std::vector<OrientedBox>& regions, double step) {
  double n = 0;
  for (const auto& r : regions) n += std::ceil(r.size.x() / step) * std::ceil(r.size.y() / step) * std::ceil(r.size.z() / step);
  return n;
}

double estimated_cells(const Scene& scene) {
  double n = 0;
  for (const auto& k : scene.containers) {
    if (scene.cells.kind == CellModel::Kind::Voxels) {
      n += region_cells(k.regions, scene.cells.voxel_size);
    } else {
      for (const auto& s : k.surfaces)
        n += std::floor(s.size.x() / scene.cells.xy_step) * std::floor(s.size.y() / scene.cells.xy_step) *
             std::max(1, scene.cells.yaw_steps);
    }
  }
  return n;
}

double estimated_open_voxels(const Scene& scene) { return region_cells(scene.open_space.regions, scene.open_space.voxel_size); }

}  // namespace

void validate_scene(const Scene& scene) {
  const std::string source = scene.source.empty() ? std::string("scene") : scene.source;
  validate_scene(scene, [&](const std::string&) { return source; });
}

void validate_scene(const Scene& scene, const Where& where) {
  const Checker c(where);
  auto text = [&](const std::string& f, const std::string& v) {
    if (!valid_utf8(v)) c.fail(f, "is not valid UTF-8 text");
  };
  text("name", scene.name);
  for (size_t i = 0; i < scene.statics.size(); ++i) text(at("statics", i) + ".name", scene.statics[i].name);
  for (size_t i = 0; i < scene.containers.size(); ++i) text(at("containers", i) + ".id", scene.containers[i].id);
  for (size_t i = 0; i < scene.objects.size(); ++i) text(at("objects", i) + ".id", scene.objects[i].id);
  for (size_t i = 0; i < scene.statics.size(); ++i) {
    // URDF parts have no entry of their own in the file: the name finds them.
    const std::string f = at("statics", i);
    const std::string named = " (part '" + scene.statics[i].name + "')";
    try {
      c.shape(f + ".shape", scene.statics[i].shape);
      c.pose(f + ".pose", scene.statics[i].pose);
    } catch (const Error& e) {
      throw Error(e.what() + named);
    }
  }

  // Containers and objects share one id space: a plan step names either.
  std::set<std::string> ids;
  auto id = [&](const std::string& f, const std::string& v) {
    if (v.empty()) c.fail(f, "must not be empty");
    if (!ids.insert(v).second) c.fail(f, "'" + v + "' is used twice (container and object ids must be unique)");
  };
  for (size_t i = 0; i < scene.containers.size(); ++i) {
    const Container& k = scene.containers[i];
    const std::string f = at("containers", i);
    id(f + ".id", k.id);
    for (size_t j = 0; j < k.regions.size(); ++j) c.box(at(f + ".regions", j), k.regions[j]);
    for (size_t j = 0; j < k.surfaces.size(); ++j) {
      const std::string g = at(f + ".surfaces", j);
      c.pose(g + ".pose", k.surfaces[j].pose);
      c.positive(g + ".size", Vec3(k.surfaces[j].size.x(), k.surfaces[j].size.y(), 1.0), 2);
    }
    c.at_least(f + ".prior", k.prior, 0.0);
    c.at_least(f + ".keyplaces", k.keyplaces, 0.0);
  }
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const MovableObject& o = scene.objects[i];
    const std::string f = at("objects", i);
    id(f + ".id", o.id);
    c.shape(f + ".shape", o.shape);
    c.pose(f + ".pose", o.pose);
    if (scene.container_index(o.container) < 0) c.fail(f + ".container", "'" + o.container + "' is not a container id");
  }
  // Placement surfaces have ids of their own (a placement names one).
  std::set<std::string> surface_ids;
  for (size_t i = 0; i < scene.placement_surfaces.size(); ++i) {
    const PlacementSurface& ps = scene.placement_surfaces[i];
    const std::string f = at("placement_surfaces", i);
    text(f + ".id", ps.id);
    if (ps.id.empty()) c.fail(f + ".id", "must not be empty");
    if (!surface_ids.insert(ps.id).second) c.fail(f + ".id", "'" + ps.id + "' is used twice (placement surface ids must be unique)");
    c.pose(f + ".pose", ps.pose);
    c.positive(f + ".size", Vec3(ps.size.x(), ps.size.y(), 1.0), 2);
    // Objects are set down upright on it: its normal must point up.
    if (ps.pose.linear().col(2).z() < std::cos(1e-2))
      c.fail(f + ".pose", "must keep the surface horizontal (its z axis up, within 0.6 degrees); a placement "
                          "sets objects down upright");
  }
  c.shape("target", scene.target);
  // Dogar et al. Sec. 9: a hidden object must be smaller than the target,
  // so that the arm, planned around the space the target may fill, cannot
  // meet one. Smaller: its extents, sorted, each at most the target's (it
  // fits in the target's bounding box).
  auto sorted_extents = [](const Shape& s) {
    const Aabb b = s.local_bounds();
    Vec3 e = b.hi - b.lo;
    std::sort(e.data(), e.data() + 3);
    return e;
  };
  const Vec3 target = sorted_extents(scene.target);
  auto extents = [](const Vec3& e) { return fmt(e[0]) + " x " + fmt(e[1]) + " x " + fmt(e[2]) + " m"; };
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const MovableObject& o = scene.objects[i];
    if (!o.hidden) continue;
    const Vec3 e = sorted_extents(o.shape);
    if ((e.array() > target.array() + 1e-12).any())
      c.fail(at("objects", i) + ".hidden",
             "object '" + o.id + "' is hidden but not smaller than the target: its extents " + extents(e) +
                 " do not fit in the target's " + extents(target) +
                 " (Dogar et al. Sec. 9: a hidden object must be smaller than the target)");
  }

  const Camera& cam = scene.camera;
  for (auto [name, v] : {std::pair<const char*, double>{"camera.horizontal_fov", cam.horizontal_fov},
                         {"camera.vertical_fov", cam.vertical_fov}})
    if (!(v > 0 && v <= 2 * M_PI)) c.fail(name, "must be in (0, 360] degrees, got " + fmt(v * 180 / M_PI));
  c.at_least("camera.min_range", cam.min_range, 0.0);
  c.finite("camera.max_range", cam.max_range);
  if (!(cam.max_range > cam.min_range))
    c.fail("camera.max_range", "must be greater than min_range (" + fmt(cam.min_range) + "), got " + fmt(cam.max_range));
  c.finite("camera.height", cam.height);
  c.finite("camera.tilt", cam.tilt);

  c.positive("cells.voxel_size", scene.cells.voxel_size);
  c.positive("cells.xy_step", scene.cells.xy_step);
  c.positive("cells.yaw_steps", scene.cells.yaw_steps);
  c.positive("cells.samples_per_edge", scene.cells.samples_per_edge);
  if (scene.cells.samples_per_edge > kMaxSamplesPerEdge)
    c.fail("cells.samples_per_edge", "is " + std::to_string(scene.cells.samples_per_edge) + ", past the limit of " +
                                         std::to_string(kMaxSamplesPerEdge) + " (each cell checks about 5 x its square points)");

  for (size_t j = 0; j < scene.open_space.regions.size(); ++j) c.box(at("open_space.regions", j), scene.open_space.regions[j]);
  c.positive("open_space.voxel_size", scene.open_space.voxel_size);
  // Refused before anything is allocated: a typo in a step (0.00001 for
  // 0.01) would otherwise run out of memory minutes later.
  const double cells = estimated_cells(scene);
  if (cells > kMaxCells)
    c.fail(scene.cells.kind == CellModel::Kind::Voxels ? "cells.voxel_size" : "cells.xy_step",
           "would make about " + fmt(cells) + " cells, past the limit of " + fmt(kMaxCells) +
               " (a larger step makes fewer)");
  const double open = estimated_open_voxels(scene);
  if (open > kMaxCells)
    c.fail("open_space.voxel_size", "would make about " + fmt(open) + " open-space voxels, past the limit of " +
                                        fmt(kMaxCells) + " (a larger voxel makes fewer)");
  c.at_least("open_space.prior", scene.open_space.prior, 0.0);
  c.at_least("open_space.viewpoint_min_gain", scene.open_space.viewpoint_min_gain, 0.0);
  if (scene.open_space.viewpoint_min_gain > 1)
    c.fail("open_space.viewpoint_min_gain", "is a share of the open voxels, at most 1, got " +
                                                fmt(scene.open_space.viewpoint_min_gain));

  for (size_t i = 0; i < scene.prior_bumps.size(); ++i) {
    const PriorBump& b = scene.prior_bumps[i];
    const std::string f = at("prior_bumps", i);
    if (scene.object_index(b.object) < 0) c.fail(f + ".object", "'" + b.object + "' is not an object id");
    if (scene.objects[scene.object_index(b.object)].hidden)
      c.fail(f + ".object", "'" + b.object + "' is hidden: the prior cannot lean on an object the robot does not know");
    c.positive(f + ".sigma", b.sigma);
    // The density is multiplied by 1 + amplitude * (0..1]: below -1 it would go negative.
    c.at_least(f + ".amplitude", b.amplitude, -1.0);
  }

  for (size_t j = 0; j < scene.floor.areas.size(); ++j) c.box(at("floor.areas", j), scene.floor.areas[j]);
  c.positive("floor.robot_radius", scene.floor.robot_radius);
  c.positive("floor.robot_height", scene.floor.robot_height);
  if (!scene.start.allFinite()) c.fail("start", "must be finite");
}

}  // namespace objsearch::geometry
