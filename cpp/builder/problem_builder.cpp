#include "objsearch/builder/problem_builder.hpp"

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "objsearch/error.hpp"
#include "objsearch/geometry/collision.hpp"
#include "objsearch/problem/validate.hpp"

namespace objsearch::builder {
namespace {

using geometry::Vec3;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Dogar's simple manipulator: the gripper holds the object and slides it
/// straight out, horizontally, toward the robot's base, until it leaves its
/// container's region; back in and out again takes 2 L / speed. Every other
/// object of the container that the swept object (widened by the margin)
/// meets must go first.
void simple_manipulator(const geometry::Scene& scene, const std::vector<perception::KeyplaceCamera>& kps,
                        const std::vector<int>& object_kp, const BuildOptions& o, Problem& p) {
  std::vector<geometry::CollisionShape> shapes;
  for (const auto& obj : scene.objects) shapes.emplace_back(obj.shape);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& obj = scene.objects[i];
    const auto& kp = kps[object_kp[i]];
    const Vec3 c = obj.pose.translation();
    Vec3 d(kp.x - c.x(), kp.y - c.y(), 0);
    if (d.norm() < 1e-9) d = Vec3::UnitX();
    d.normalize();
    // Extent of the object along d and across it (its bounds' corners).
    const geometry::Aabb lb = obj.shape.local_bounds();
    const Vec3 across = Vec3::UnitZ().cross(d);
    double along_hi = 0, across_hi = 0, z_lo = 1e300, z_hi = -1e300;
    for (int k = 0; k < 8; ++k) {
      const Vec3 q = obj.pose * Vec3(k & 1 ? lb.hi.x() : lb.lo.x(), k & 2 ? lb.hi.y() : lb.lo.y(), k & 4 ? lb.hi.z() : lb.lo.z()) - c;
      along_hi = std::max(along_hi, std::abs(q.dot(d)));
      across_hi = std::max(across_hi, std::abs(q.dot(across)));
      z_lo = std::min(z_lo, q.z());
      z_hi = std::max(z_hi, q.z());
    }
    // Distance until the object's back face leaves the container's regions.
    const int ci = scene.container_index(obj.container);
    double exit = 0;
    for (const auto& r : scene.containers[ci].regions) {
      const geometry::Aabb b = r.bounds();
      for (double t = 0; t < 10; t += 0.005) {
        const Vec3 q = c + d * t;
        if (!b.contains(Vec3(q.x(), q.y(), b.lo.z()))) {
          exit = std::max(exit, t);
          break;
        }
      }
    }
    const double length = exit + 2 * along_hi;  // travel until fully out
    Object& po = p.objects[i];
    Grasp g;
    g.time = o.grasp_time + 2 * length / o.gripper_speed;
    // The swept box: from the object's start to its exit position.
    geometry::Pose sweep = geometry::Pose::Identity();
    sweep.linear().col(0) = d;
    sweep.linear().col(1) = across;
    sweep.linear().col(2) = Vec3::UnitZ();
    sweep.translation() = c + d * (length / 2) + Vec3(0, 0, (z_lo + z_hi) / 2);
    const geometry::CollisionShape swept(geometry::Shape::box(
        Vec3(length + 2 * along_hi, 2 * (across_hi + o.gripper_margin), std::max(1e-3, z_hi - z_lo))));
    for (std::size_t j = 0; j < scene.objects.size(); ++j) {
      if (j == i || scene.objects[j].container != obj.container) continue;
      // Only what lies ahead on the way out can be in the way.
      if ((scene.objects[j].pose.translation() - c).dot(d) <= 0) continue;
      if (geometry::shapes_meet(swept, sweep, shapes[j], scene.objects[j].pose)) g.blocked_by.push_back(static_cast<int>(j));
    }
    po.grasps = {g};
  }
}

}  // namespace

Problem build_problem(const geometry::Scene& scene, const BuildOptions& options, BuildReport* report_out) {
  geometry::validate_scene(scene);
  BuildReport report;
  auto progress = [&](const std::string& stage, double f) {
    if (options.progress) options.progress(stage, f);
  };
  // Cells.
  auto t0 = Clock::now();
  progress("cells", 0);
  perception::CellOptions cell_options = options.cells;
  cell_options.threads = options.threads;
  const perception::CellSet cells = perception::make_cells(scene, cell_options);
  report.seconds_cells = seconds_since(t0);
  report.cells_dropped_colliding = cells.dropped_colliding;
  progress("cells", 1);
  // Embree scene.
  t0 = Clock::now();
  const perception::RayScene rays = perception::make_ray_scene(scene);
  report.seconds_rays = seconds_since(t0);
  // Key-places.
  t0 = Clock::now();
  keyplaces::KeyplaceOptions kp_options = options.keyplaces;
  kp_options.threads = options.threads;
  if (!kp_options.progress && options.progress)
    kp_options.progress = [&](const char* stage, std::size_t done, std::size_t total) {
      progress(stage, total ? static_cast<double>(done) / total : 1.0);
    };
  const keyplaces::KeyplaceSet kps = keyplaces::compute_keyplaces(scene, cells, rays, kp_options);
  report.seconds_keyplaces = seconds_since(t0);
  report.viewpoint_samples = kps.viewpoint_samples;
  report.open_uncovered = kps.open_uncovered;
  for (const auto& k : kps.keyplaces) (k.container >= 0 ? report.container_keyplaces : report.viewpoints)++;
  // Occluder sets.
  t0 = Clock::now();
  perception::OcclusionOptions occ = options.occlusion;
  occ.trace.threads = options.threads;
  if (!occ.progress && options.progress)
    occ.progress = [&](std::size_t done, std::size_t total) { progress("occlusion", static_cast<double>(done) / total); };
  perception::OcclusionStats ostats;
  const auto views = perception::compute_views(scene, cells, kps.keyplaces, rays, occ, &ostats);
  report.seconds_views = seconds_since(t0);
  report.seconds_trace = ostats.trace_seconds;
  report.segments = ostats.segments;

  // The problem: start, then the key-places in their order. One container
  // key-place and nothing else is Dogar's setting: the robot starts there
  // (shared/problem-format.md: that key-place is also the start).
  t0 = Clock::now();
  Problem p;
  p.name = scene.name;
  const bool dogar = kps.keyplaces.size() == 1 && kps.keyplaces[0].container >= 0;
  const int offset = dogar ? 0 : 1;
  std::vector<Vec3> base;
  if (!dogar) {
    p.keyplaces.push_back({"start", KeyplaceKind::Start});
    base.emplace_back(scene.start.x(), scene.start.y(), 0);
  }
  for (const auto& k : kps.keyplaces) {
    p.keyplaces.push_back({k.id, k.container >= 0 ? KeyplaceKind::Container : KeyplaceKind::Viewpoint});
    base.emplace_back(k.x, k.y, 0);
  }
  p.start = 0;
  const std::size_t nk = p.keyplaces.size();
  p.travel_time.assign(nk, std::vector<double>(nk, 0.0));
  for (std::size_t a = 0; a < nk; ++a)
    for (std::size_t b = 0; b < nk; ++b) p.travel_time[a][b] = (base[a] - base[b]).norm() / options.base_speed;
  // Objects: at their container's first key-place.
  std::vector<int> object_kp(scene.objects.size(), -1);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const int ci = scene.container_index(scene.objects[i].container);
    for (std::size_t k = 0; k < kps.keyplaces.size() && object_kp[i] < 0; ++k)
      if (kps.keyplaces[k].container == ci) object_kp[i] = static_cast<int>(k);
    Object o;
    o.id = scene.objects[i].id;
    o.keyplace = object_kp[i] + offset;
    p.objects.push_back(o);
  }
  simple_manipulator(scene, kps.keyplaces, object_kp, options, p);
  report.seconds_motion = seconds_since(t0);
  // Cells that some key-place sees.
  for (std::size_t i = 0; i < cells.cells.size(); ++i) {
    const double w = cells.cells[i].weight;
    report.weight_total += w;
    if (views[i].empty()) {
      ++report.cells_unseen;
      report.weight_unseen += w;
      continue;
    }
    Cell c;
    c.weight = w;
    bool seen_at_start = false;
    for (const auto& v : views[i]) {
      c.views.push_back({v.keyplace + offset, v.occluders});
      seen_at_start = seen_at_start || (c.views.back().keyplace == p.start && v.occluders.empty());
    }
    if (seen_at_start) {  // in plain view before any step: cannot hide the target
      ++report.cells_seen_at_start;
      report.weight_seen_at_start += w;
      continue;
    }
    p.cells.push_back(std::move(c));
  }
  report.weight_total += cells.dropped_colliding_weight;
  report.cells = p.cells.size();
  if (p.cells.empty())
    throw Error((scene.source.empty() ? scene.name : scene.source) +
                ": every cell is either unseen from every key-place or in plain view at the start: nothing to search");

  nlohmann::json meta = {
      {"built_from", scene.source.empty() ? scene.name : scene.source},
      {"cell_model", scene.cells.kind == geometry::CellModel::Kind::Voxels ? "voxels" : "poses"},
      {"cells", report.cells},
      {"cells_dropped_colliding", report.cells_dropped_colliding},
      {"cells_unseen", report.cells_unseen},
      {"cells_seen_at_start", report.cells_seen_at_start},
      {"weight_seen_at_start", report.weight_seen_at_start},
      {"weight_unseen", report.weight_unseen},
      {"open_space_uncovered", report.open_uncovered},
      {"motion_model", "simple manipulator (straight gripper) and straight-line base travel"},
      {"keyplace_positions", nlohmann::json::array()}};
  for (std::size_t k = 0; k < nk; ++k) meta["keyplace_positions"].push_back({base[k].x(), base[k].y()});
  p.extra_json = nlohmann::json{{"meta", meta}}.dump();
  validate(p, scene.source.empty() ? scene.name : scene.source);
  if (report_out) *report_out = report;
  progress("done", 1);
  return p;
}

}  // namespace objsearch::builder
