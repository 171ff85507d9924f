#include "objsearch/perception/cells.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "../detail/parallel.hpp"
#include "objsearch/error.hpp"
#include "objsearch/geometry/collision.hpp"

namespace objsearch::perception {
namespace {

using geometry::Aabb;
using geometry::CollisionShape;
using geometry::Pose;
using geometry::Shape;

/// Everything a cell may not meet: movable objects and static parts.
struct Obstacles {
  std::vector<CollisionShape> shapes;
  std::vector<Pose> poses;
  std::vector<Aabb> bounds;

  explicit Obstacles(const geometry::Scene& scene) {
    for (const auto& o : scene.objects) add(o.shape, o.pose);
    for (const auto& s : scene.statics) add(s.shape, s.pose);
  }
  void add(const Shape& shape, const Pose& pose) {
    shapes.emplace_back(shape);
    poses.push_back(pose);
    bounds.push_back(geometry::transformed_bounds(shape.local_bounds(), pose));
  }
  /// Obstacles whose bounds meet `box`.
  std::vector<int> near(const Aabb& box) const {
    std::vector<int> out;
    for (std::size_t i = 0; i < bounds.size(); ++i)
      if (bounds[i].overlaps(box)) out.push_back(static_cast<int>(i));
    return out;
  }
  bool meets(const std::vector<int>& candidates, const CollisionShape& probe, const Pose& pose) const {
    const Aabb pb = geometry::transformed_bounds(probe.local_bounds(), pose);
    for (int i : candidates)
      if (bounds[i].overlaps(pb) && geometry::shapes_meet(probe, pose, shapes[i], poses[i])) return true;
    return false;
  }
};

/// Prior density at a point: the container's (or open space's) multiplier
/// times the semantic bumps of Dogar Sec. 8.
struct Prior {
  std::vector<Vec3> centres;
  std::vector<geometry::PriorBump> bumps;
  Prior(const geometry::Scene& scene) {
    for (const auto& b : scene.prior_bumps) {
      const int o = scene.object_index(b.object);
      if (o < 0) throw Error(scene.source + ": prior_bumps: '" + b.object + "' is not an object id");
      centres.push_back(scene.objects[o].pose.translation());
      bumps.push_back(b);
    }
  }
  double factor(const Vec3& p) const {
    double f = 1.0;
    for (std::size_t i = 0; i < bumps.size(); ++i) {
      const double d2 = (p - centres[i]).squaredNorm();
      f += bumps[i].amplitude * std::exp(-d2 / (2 * bumps[i].sigma * bumps[i].sigma));
    }
    return f;
  }
};

/// Voxel centres filling an oriented box: floor(size / step) per axis,
/// centred, so every voxel lies inside.
std::vector<Vec3> voxel_centres(const geometry::OrientedBox& box, double step) {
  std::vector<Vec3> out;
  int n[3];
  Vec3 start;
  for (int k = 0; k < 3; ++k) {
    n[k] = static_cast<int>(std::floor(box.size[k] / step + 1e-9));
    start[k] = -0.5 * n[k] * step + 0.5 * step;
  }
  out.reserve(static_cast<std::size_t>(n[0]) * n[1] * n[2]);
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k) out.push_back(box.pose * (start + Vec3(i, j, k) * step));
  return out;
}

/// Adds the voxels of `regions` (keeping those `keep` accepts) that meet
/// no obstacle, in parallel but in a fixed order. Per voxel: 0 not kept,
/// 1 free, 2 meets an obstacle (dropped and counted), as for poses.
void add_voxels(CellSet& set, const std::vector<geometry::OrientedBox>& regions, double step, int container,
                double prior, const Obstacles& obstacles, const Prior& bumps, int threads,
                const std::function<bool(const Vec3&)>& keep) {
  const CollisionShape probe(Shape::box(Vec3::Constant(step * (1 - 1e-6))));
  const double volume = step * step * step;
  for (const auto& region : regions) {
    const std::vector<Vec3> centres = voxel_centres(region, step);
    const std::vector<int> near = obstacles.near(region.bounds());
    std::vector<std::uint8_t> ok(centres.size(), 0);
    Pose pose = Pose::Identity();
    pose.linear() = region.pose.linear();
    objsearch::detail::parallel_chunks(centres.size(), 4096, threads, [] {}, [&](std::size_t b, std::size_t e) {
      Pose p = pose;
      for (std::size_t i = b; i < e; ++i) {
        if (!keep(centres[i])) continue;  // 0: not wanted
        p.translation() = centres[i];
        ok[i] = obstacles.meets(near, probe, p) ? 2 : 1;
      }
    });
    for (std::size_t i = 0; i < centres.size(); ++i) {
      if (ok[i] == 0) continue;
      const double w = prior * volume * bumps.factor(centres[i]);
      if (ok[i] == 2) {
        ++set.dropped_colliding;
        set.dropped_colliding_weight += w;
        continue;
      }
      Cell c;
      c.centre = centres[i];
      c.container = container;
      c.weight = w;
      c.first_sample = static_cast<std::uint32_t>(set.samples.size());
      c.num_samples = 1;
      set.samples.push_back(c.centre);
      set.normals.push_back(Vec3::Zero());
      set.cells.push_back(c);
    }
  }
}

}  // namespace

void target_samples(const Shape& target, int per_edge, std::vector<Vec3>& points, std::vector<Vec3>& normals) {
  points.clear();
  normals.clear();
  const int n = std::max(1, per_edge);
  auto grid = [&](const Vec3& centre, const Vec3& u, const Vec3& v, const Vec3& normal) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        points.push_back(centre + u * ((i + 0.5) / n - 0.5) + v * ((j + 0.5) / n - 0.5));
        normals.push_back(normal);
      }
  };
  switch (target.kind) {
    case Shape::Kind::Box: {
      const Vec3 h = target.size / 2;
      for (int axis = 0; axis < 3; ++axis)
        for (int sign : {-1, 1}) {
          if (axis == 2 && sign < 0) continue;  // the bottom rests on the surface
          Vec3 normal = Vec3::Zero();
          normal[axis] = sign;
          Vec3 u = Vec3::Zero(), v = Vec3::Zero();
          u[(axis + 1) % 3] = target.size[(axis + 1) % 3];
          v[(axis + 2) % 3] = target.size[(axis + 2) % 3];
          grid(normal.cwiseProduct(h), u, v, normal);
        }
      break;
    }
    case Shape::Kind::Cylinder: {
      const int around = 4 * n;
      for (int a = 0; a < around; ++a) {
        const double t = 2 * M_PI * (a + 0.5) / around;
        const Vec3 radial(std::cos(t), std::sin(t), 0);
        for (int k = 0; k < n; ++k) {
          points.push_back(radial * target.radius + Vec3(0, 0, target.length * ((k + 0.5) / n - 0.5)));
          normals.push_back(radial);
        }
        points.push_back(radial * target.radius * 0.5 + Vec3(0, 0, target.length / 2));
        normals.push_back(Vec3::UnitZ());
      }
      points.push_back(Vec3(0, 0, target.length / 2));
      normals.push_back(Vec3::UnitZ());
      break;
    }
    case Shape::Kind::Sphere:
    case Shape::Kind::Mesh: {
      const geometry::TriangleMesh m = target.triangles();
      const double bottom = m.bounds().lo.z();
      for (const auto& t : m.triangles) {
        const Vec3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &c = m.vertices[t[2]];
        const Vec3 centre = (a + b + c) / 3;
        Vec3 normal = (b - a).cross(c - a);
        if (normal.norm() == 0 || centre.z() - bottom < 1e-6) continue;
        points.push_back(centre);
        normals.push_back(normal.normalized());
      }
      break;
    }
  }
}

CellSet make_cells(const geometry::Scene& scene, const CellOptions& options, const RunContext& ctx) {
  CellSet set;
  set.kind = scene.cells.kind;
  const Obstacles obstacles(scene);
  const Prior bumps(scene);
  auto inside_container = [&](const Vec3& p) {
    for (const auto& c : scene.containers)
      for (const auto& r : c.regions)
        if (r.contains(p)) return true;
    return false;
  };
  if (scene.cells.kind == geometry::CellModel::Kind::Voxels) {
    for (std::size_t ci = 0; ci < scene.containers.size(); ++ci) {
      const auto& c = scene.containers[ci];
      ctx.throw_if_stopped("cells");
      add_voxels(set, c.regions, scene.cells.voxel_size, static_cast<int>(ci), c.prior, obstacles, bumps,
                 ctx.threads, [](const Vec3&) { return true; });
    }
  } else {
    std::vector<Vec3> local_points, local_normals;
    target_samples(scene.target, scene.cells.samples_per_edge, local_points, local_normals);
    const CollisionShape probe(scene.target);
    const double lift = -scene.target.local_bounds().lo.z();
    const double step = scene.cells.xy_step;
    const int yaws = std::max(1, scene.cells.yaw_steps);
    const double area = step * step / yaws;
    for (std::size_t ci = 0; ci < scene.containers.size(); ++ci) {
      const auto& c = scene.containers[ci];
      ctx.throw_if_stopped("cells");
      for (const auto& surface : c.surfaces) {
        const int nx = static_cast<int>(std::floor(surface.size.x() / step + 1e-9));
        const int ny = static_cast<int>(std::floor(surface.size.y() / step + 1e-9));
        struct Candidate { Pose pose; Vec3 centre; double yaw; };
        std::vector<Candidate> cand;
        for (int i = 0; i < nx; ++i)
          for (int j = 0; j < ny; ++j)
            for (int k = 0; k < yaws; ++k) {
              const double yaw = 2 * M_PI * k / yaws;
              Pose local = Pose::Identity();
              local.translation() = Vec3((i + 0.5 - 0.5 * nx) * step, (j + 0.5 - 0.5 * ny) * step, lift);
              local.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
              Pose world = surface.pose * local;
              cand.push_back({world, world.translation(), yaw});
            }
        Aabb all;
        for (const auto& k : cand) all.extend(geometry::transformed_bounds(scene.target.local_bounds(), k.pose));
        const std::vector<int> near = obstacles.near(all);
        std::vector<std::uint8_t> ok(cand.size(), 0);
        const Vec3 up = surface.pose.linear().col(2) * options.support_clearance;
        objsearch::detail::parallel_chunks(cand.size(), 256, ctx.threads, [] {}, [&](std::size_t b, std::size_t e) {
          for (std::size_t i = b; i < e; ++i) {
            bool in = false;
            for (const auto& r : c.regions) in = in || r.contains(cand[i].centre);
            if (!in) continue;  // 0: outside the regions
            Pose lifted = cand[i].pose;
            lifted.translation() += up;
            ok[i] = obstacles.meets(near, probe, lifted) ? 2 : 1;
          }
        });
        for (std::size_t i = 0; i < cand.size(); ++i) {
          if (ok[i] == 0) continue;
          const double w = c.prior * area * bumps.factor(cand[i].centre);
          if (ok[i] == 2) {
            ++set.dropped_colliding;
            set.dropped_colliding_weight += w;
            continue;
          }
          Cell cell;
          cell.centre = cand[i].centre;
          cell.yaw = cand[i].yaw;
          cell.container = static_cast<int>(ci);
          cell.weight = w;
          cell.first_sample = static_cast<std::uint32_t>(set.samples.size());
          cell.num_samples = static_cast<std::uint32_t>(local_points.size());
          for (std::size_t s = 0; s < local_points.size(); ++s) {
            set.samples.push_back(cand[i].pose * local_points[s]);
            set.normals.push_back(cand[i].pose.linear() * local_normals[s]);
          }
          set.cells.push_back(cell);
        }
      }
    }
  }
  // Open space: voxels outside every container region.
  if (!scene.open_space.regions.empty())
    add_voxels(set, scene.open_space.regions, scene.open_space.voxel_size, -1, scene.open_space.prior, obstacles,
               bumps, ctx.threads, [&](const Vec3& p) { return !inside_container(p); });
  return set;
}

}  // namespace objsearch::perception
