// Perception: the Embree all-hits caster against a brute force, and the
// analytic cases of the issue.
#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <set>

#include "brute_force_rays.hpp"
#include "objsearch/error.hpp"
#include "objsearch/geometry/shape.hpp"
#include "objsearch/perception/ray_scene.hpp"

using namespace objsearch;
using geometry::Pose;
using geometry::Vec3;

namespace {

Pose random_pose(std::mt19937_64& rng, const Vec3& lo, const Vec3& hi) {
  std::uniform_real_distribution<double> u(0, 1);
  Pose p = Pose::Identity();
  p.translation() = lo + (hi - lo).cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
  Eigen::Quaterniond q(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
  p.linear() = q.normalized().toRotationMatrix();
  return p;
}

}  // namespace

TEST_CASE("all-hits segments match a brute force on random scenes", "[perception][rays]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  int checked = 0, ambiguous = 0, with_hits = 0, multi = 0;
  for (int scene_i = 0; scene_i < 25; ++scene_i) {
    std::vector<geometry::TriangleMesh> objects;
    const int n = 3 + scene_i % 12;
    for (int i = 0; i < n; ++i) {
      geometry::Shape s = (i % 3 == 0)   ? geometry::Shape::cylinder(0.02 + 0.05 * u(rng), 0.05 + 0.2 * u(rng))
                          : (i % 3 == 1) ? geometry::Shape::box(Vec3(0.03 + 0.2 * u(rng), 0.03 + 0.2 * u(rng), 0.03 + 0.2 * u(rng)))
                                         : geometry::Shape::sphere(0.02 + 0.06 * u(rng));
      objects.push_back(s.triangles().transformed(random_pose(rng, Vec3(0, 0, 0), Vec3(1, 0.8, 0.4))));
    }
    geometry::TriangleMesh statics = geometry::box_mesh(Vec3(0.3, 0.02, 0.3)).transformed(random_pose(rng, Vec3(0, 0, 0), Vec3(1, 0.8, 0.4)));
    statics.append(geometry::box_mesh(Vec3(2, 2, 0.02)), Pose(Eigen::Translation3d(0.5, 0.4, -0.02)));
    perception::RayScene scene(objects, statics);
    const int rays = 400;
    std::vector<Vec3> origins(rays), ends(rays);
    for (int r = 0; r < rays; ++r) {
      origins[r] = scene_i % 2 ? Vec3(0.5, -0.6, 0.6) : Vec3(u(rng) * 1.0, -0.5 + u(rng) * 0.2, 0.5 + 0.3 * u(rng));
      ends[r] = Vec3(u(rng) * 1.0, u(rng) * 0.8, u(rng) * 0.4);
    }
    for (auto method : {perception::TraceMethod::Coherent, perception::TraceMethod::Plain}) {
      for (int threads : {1, 2, 3}) {
        perception::TraceResult res;
        perception::TraceOptions opt;
        opt.method = method;
        scene.trace(origins.data(), origins.size(), ends.data(), ends.size(), res, opt, threads);
        for (int r = 0; r < rays; ++r) {
          testing::BruteHits bf = testing::brute_force_segment(objects, statics, origins[r], ends[r]);
          if (bf.ambiguous) {
            ++ambiguous;
            continue;
          }
          ++checked;
          INFO("scene " << scene_i << " ray " << r << " threads " << threads);
          REQUIRE(bool(res.blocked[r]) == bf.blocked);
          if (method == perception::TraceMethod::Coherent && bf.blocked) continue;
          std::set<int> got;
          for (int o = 0; o < n; ++o)
            if (res.hit(r, o)) got.insert(o);
          REQUIRE(got == bf.objects);
          with_hits += !got.empty();
          multi += got.size() > 1;
        }
      }
    }
  }
  INFO("checked " << checked << " ambiguous " << ambiguous);
  CHECK(checked > 50000);
  CHECK(ambiguous * 1000 < checked);  // a handful at most
  CHECK(with_hits > checked / 10);    // the scenes are not empty
  CHECK(multi > 500);                 // and rays cross several objects
}

TEST_CASE("bad triangles and origin counts are errors", "[perception][rays]") {
  geometry::TriangleMesh bad = geometry::box_mesh(Vec3(1, 1, 1));
  bad.triangles[3][1] = 99;
  REQUIRE_THROWS_WITH(perception::RayScene({bad}, {}), Catch::Contains("names vertex 99"));
  perception::RayScene ok({geometry::box_mesh(Vec3(1, 1, 1))}, {});
  std::vector<Vec3> o(2, Vec3(5, 0, 0)), e(3, Vec3(-5, 0, 0));
  perception::TraceResult r;
  REQUIRE_THROWS_WITH(ok.trace(o.data(), o.size(), e.data(), e.size(), r), Catch::Contains("2 origins for 3"));
  r = ok.trace(Vec3(5, 0, 0), e);
  REQUIRE(r.hit(0, 0));
}

// ---- occluder sets ------------------------------------------------------

#include "objsearch/perception/occlusion.hpp"

namespace {

/// Slab test: does the segment from -> to cross the axis-aligned box?
bool segment_crosses_box(const Vec3& from, const Vec3& to, const Vec3& lo, const Vec3& hi) {
  double t0 = 0, t1 = 1;
  const Vec3 d = to - from;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (from[k] < lo[k] || from[k] > hi[k]) return false;
      continue;
    }
    double a = (lo[k] - from[k]) / d[k], b = (hi[k] - from[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 <= t1;
}

geometry::Scene box_scene(geometry::CellModel::Kind kind) {
  geometry::Scene s;
  s.name = "analytic";
  geometry::Container c;
  c.id = "table";
  geometry::OrientedBox region;
  region.pose.translation() = Vec3(0.5, 0.5, 0.2);
  region.size = Vec3(1.0, 1.0, 0.4);
  c.regions.push_back(region);
  geometry::SupportSurface surface;
  surface.pose.translation() = Vec3(0.5, 0.5, 0.0);
  surface.size = Eigen::Vector2d(1.0, 1.0);
  c.surfaces.push_back(surface);
  s.containers.push_back(c);
  s.camera.horizontal_fov = s.camera.vertical_fov = 3.0;  // ~172 deg: everything in view
  s.camera.min_range = 0.0;
  s.camera.max_range = 100.0;
  s.camera.height = 0.6;
  s.cells.kind = kind;
  s.cells.voxel_size = 0.04;
  s.cells.xy_step = 0.04;
  s.cells.yaw_steps = 1;
  s.cells.samples_per_edge = 2;
  s.target = geometry::Shape::box(Vec3(0.06, 0.06, 0.1));
  return s;
}

void add_box(geometry::Scene& s, const std::string& id, const Vec3& lo, const Vec3& hi) {
  geometry::MovableObject o;
  o.id = id;
  o.shape = geometry::Shape::box(hi - lo);
  o.pose = Pose::Identity();
  o.pose.translation() = (lo + hi) / 2;
  o.container = "table";
  s.objects.push_back(o);
}

/// Expected occluders by slab tests over the facing samples (same facing
/// rule as the model); `blocked_by_static` says which segments a wall cuts.
template <class Blocked>
void check_against_slabs(const geometry::Scene& s, const std::vector<std::pair<Vec3, Vec3>>& boxes,
                         Blocked blocked_by_static, int& with_views, int& without, std::map<std::set<int>, int>& sets) {
  const perception::CellSet cells = perception::make_cells(s);
  const perception::RayScene rays = perception::make_ray_scene(s);
  perception::KeyplaceCamera kp{"front", 0.5, -0.5, 0};
  const auto views = perception::compute_views(s, cells, {kp}, rays);
  const Vec3 cam(0.5, -0.5, s.camera.height);
  REQUIRE(!cells.cells.empty());
  for (std::size_t i = 0; i < cells.cells.size(); ++i) {
    const auto& c = cells.cells[i];
    std::set<int> expect;
    bool blocked = false;
    for (std::uint32_t k = c.first_sample; k < c.first_sample + c.num_samples; ++k) {
      const Vec3& p = cells.samples[k];
      if (!cells.normals[k].isZero() && cells.normals[k].dot(cam - p) <= 0) continue;
      blocked = blocked || blocked_by_static(cam, p);
      for (std::size_t b = 0; b < boxes.size(); ++b)
        if (segment_crosses_box(cam, p, boxes[b].first, boxes[b].second)) expect.insert(static_cast<int>(b));
    }
    INFO("cell " << i << " at " << c.centre.transpose());
    if (blocked) {
      REQUIRE(views[i].empty());
      ++without;
      continue;
    }
    REQUIRE(views[i].size() == 1);
    REQUIRE(std::set<int>(views[i][0].occluders.begin(), views[i][0].occluders.end()) == expect);
    ++with_views;
    ++sets[expect];
  }
}

}  // namespace

TEST_CASE("a box in front of the camera hides exactly its shadow", "[perception][occlusion]") {
  geometry::Scene s = box_scene(geometry::CellModel::Kind::Voxels);
  const Vec3 lo(0.3107, 0.2113, 0.0), hi(0.5309, 0.3311, 0.3101);  // off-grid, see below
  add_box(s, "A", lo, hi);
  const perception::CellSet cells = perception::make_cells(s);
  // Voxels meeting the box are dropped: count them by an AABB test.
  std::size_t meeting = 0;
  const double h = s.cells.voxel_size / 2;
  for (int i = 0; i < 25; ++i)
    for (int j = 0; j < 25; ++j)
      for (int k = 0; k < 10; ++k) {
        Vec3 c(0.02 + 0.04 * i, 0.02 + 0.04 * j, 0.02 + 0.04 * k);
        if ((c.array() + h >= lo.array()).all() && (c.array() - h <= hi.array()).all()) ++meeting;
      }
  REQUIRE(cells.cells.size() == 25 * 25 * 10 - meeting);
  REQUIRE(cells.dropped_colliding == meeting);
  int with_views = 0, without = 0;
  std::map<std::set<int>, int> sets;
  check_against_slabs(s, {{lo, hi}}, [](const Vec3&, const Vec3&) { return false; }, with_views, without, sets);
  CHECK(without == 0);
  CHECK(sets[{0}] > 100);  // a real shadow
  CHECK(sets[{}] > 1000);
}

TEST_CASE("two boxes side by side make Dogar's joint occlusion (Fig. 2)", "[perception][occlusion]") {
  geometry::Scene s = box_scene(geometry::CellModel::Kind::Poses);
  // A gap narrower than the target: poses behind it are seen only when one
  // of the two boxes is gone, their samples hidden partly by each.
  // Off-grid corners: a segment exactly through a box edge is a touch that
  // float and double may call either way.
  const Vec3 a_lo(0.3011, 0.2017, 0.0), a_hi(0.4693, 0.3031, 0.3013);
  const Vec3 b_lo(0.4851, 0.2017, 0.0), b_hi(0.7023, 0.3031, 0.3013);
  add_box(s, "A", a_lo, a_hi);
  add_box(s, "B", b_lo, b_hi);
  int with_views = 0, without = 0;
  std::map<std::set<int>, int> sets;
  check_against_slabs(s, {{a_lo, a_hi}, {b_lo, b_hi}}, [](const Vec3&, const Vec3&) { return false; }, with_views,
                      without, sets);
  CHECK(sets[{0, 1}] > 5);
  CHECK(sets[{0}] > 5);
  CHECK(sets[{1}] > 5);
}

TEST_CASE("a wall hides everything behind it", "[perception][occlusion]") {
  geometry::Scene s = box_scene(geometry::CellModel::Kind::Voxels);
  geometry::StaticPart wall;
  wall.name = "wall";
  const Vec3 wlo(0.3013, 0.4907, 0.0), whi(0.7011, 0.5109, 0.4003);  // across the middle
  wall.shape = geometry::Shape::box(whi - wlo);
  wall.pose = Pose::Identity();
  wall.pose.translation() = (wlo + whi) / 2;
  s.statics.push_back(wall);
  int with_views = 0, without = 0;
  std::map<std::set<int>, int> sets;
  check_against_slabs(s, {}, [&](const Vec3& a, const Vec3& b) { return segment_crosses_box(a, b, wlo, whi); },
                      with_views, without, sets);
  CHECK(without > 300);
  CHECK(with_views > 1000);
}

TEST_CASE("open-space cells behind an object get no view by default", "[perception][occlusion]") {
  // Open space beside the table, a box standing in it between the camera
  // and part of the open voxels (it belongs to the table's container, as an
  // object on a counter's edge would).
  geometry::Scene s = box_scene(geometry::CellModel::Kind::Voxels);
  geometry::OrientedBox open;
  open.pose.translation() = Vec3(1.5, 0.5, 0.2);
  open.size = Vec3(0.8, 1.0, 0.4);
  s.open_space.regions.push_back(open);
  s.open_space.voxel_size = 0.1;
  const Vec3 lo(1.3013, 0.1017, 0.0), hi(1.4021, 0.2031, 0.3807);
  add_box(s, "A", lo, hi);
  const perception::CellSet cells = perception::make_cells(s);
  const perception::RayScene rays = perception::make_ray_scene(s);
  const std::vector<perception::KeyplaceCamera> kps = {{"front", 0.5, -0.5, 0}, {"viewpoint", 0.075, -0.825, -1}};  // behind "front", same line through the box
  perception::OcclusionOptions keep;
  keep.open_cells_unoccluded_only = false;
  const auto all = perception::compute_views(s, cells, kps, rays, keep);
  const auto open_only = perception::compute_views(s, cells, kps, rays);
  int open_cells = 0, behind = 0, unseen_now = 0;
  for (std::size_t i = 0; i < cells.cells.size(); ++i) {
    const bool is_open = cells.cells[i].container < 0;
    std::vector<perception::CellView> expect;
    for (const auto& v : all[i])
      if (!is_open || v.occluders.empty()) expect.push_back(v);
    INFO("cell " << i);
    REQUIRE(open_only[i].size() == expect.size());
    for (std::size_t v = 0; v < expect.size(); ++v) {
      REQUIRE(open_only[i][v].keyplace == expect[v].keyplace);
      REQUIRE(open_only[i][v].occluders == expect[v].occluders);
    }
    if (!is_open) continue;
    ++open_cells;
    for (const auto& v : all[i]) {
      if (v.occluders.empty()) continue;
      ++behind;
      // Independent check of the kept view's occluder: the centre's segment
      // from that camera crosses the box.
      const Vec3 cam = perception::scan_placements(s, kps[v.keyplace], {}).front().position;
      CHECK(segment_crosses_box(cam, cells.cells[i].centre, lo, hi));
    }
    unseen_now += !all[i].empty() && open_only[i].empty();
  }
  CHECK(open_cells > 100);
  CHECK(behind > 5);       // the box does hide open voxels ...
  CHECK(unseen_now > 0);   // ... some from both cameras, now unseen
}

// ---- scene to problem ---------------------------------------------------

#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/generators/scenes.hpp"
#include "objsearch/objsearch.hpp"
#include "objsearch/problem/validate.hpp"
#include "objsearch/perception/cells.hpp"
#include "plan_checks.hpp"

TEST_CASE("tabletop scenes build into problems the core planners solve", "[perception][builder]") {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    generators::TabletopSceneOptions o;
    o.num_objects = 4 + 2 * static_cast<int>(seed % 3);
    o.xy_step = 0.04;
    const geometry::Scene scene = generators::tabletop_scene(seed, o);
    builder::BuildReport report;
    const Problem p = builder::build_problem(scene, {}, {}, &report);
    INFO("seed " << seed << " cells " << report.cells);
    REQUIRE_NOTHROW(validate(p));
    REQUIRE(p.single_keyplace());  // Dogar's setting: the table's key-place is the start
    REQUIRE(p.objects.size() == static_cast<std::size_t>(o.num_objects));
    REQUIRE(report.cells > 100);
    // Some cells are hidden: a problem where every cell is in plain view of
    // the table's key-place would be trivial.
    std::size_t occluded = 0;
    for (const auto& c : p.cells) occluded += c.views.size() == 1 && !c.views[0].occluders.empty();
    REQUIRE(occluded > 10);
    const Plan exact = objsearch::plan(p, "exact");
    const Plan astar = objsearch::plan(p, "astar");
    REQUIRE(exact.status == Status::optimal);
    objsearch::testing::check_plan(p, astar);
    REQUIRE(objsearch::testing::rel_equal(astar.cost, exact.cost, 1e-9));
  }
}

TEST_CASE("a small box in front of a large one blocks it (Dogar Fig. 1/3)", "[perception][builder]") {
  geometry::Scene s = box_scene(geometry::CellModel::Kind::Voxels);
  s.cells.voxel_size = 0.05;
  geometry::OrientedBox floor_area;
  floor_area.pose.translation() = Vec3(0.5, -0.6, 0);
  floor_area.size = Vec3(2, 1, 0.01);
  s.floor.areas.push_back(floor_area);
  s.floor.robot_radius = 0.2;
  s.start = Eigen::Vector3d(0.5, -0.8, 0);
  add_box(s, "large", Vec3(0.3011, 0.5017, 0), Vec3(0.6013, 0.6019, 0.3007));
  add_box(s, "small", Vec3(0.4009, 0.3011, 0), Vec3(0.5021, 0.3517, 0.1013));
  builder::BuildOptions opt;
  opt.keyplaces.reach = 1.6;
  const Problem p = builder::build_problem(s, opt);
  const int large = p.object_index("large"), small = p.object_index("small");
  REQUIRE(p.objects[large].grasps.size() == 1);
  REQUIRE(p.objects[large].grasps[0].blocked_by == std::vector<int>{small});
  REQUIRE(p.objects[small].grasps[0].blocked_by.empty());
}

TEST_CASE("occluder sets match a brute force for every cell and key-place of random scenes", "[perception][occlusion]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int cells_checked = 0, ambiguous = 0, occluded = 0, unseen = 0;
  for (int trial = 0; trial < 12; ++trial) {
    geometry::Scene s = box_scene(trial % 2 ? geometry::CellModel::Kind::Poses : geometry::CellModel::Kind::Voxels);
    s.cells.voxel_size = 0.05;
    s.cells.xy_step = 0.05;
    s.cells.yaw_steps = 2;
    s.camera.horizontal_fov = 1.2;
    s.camera.vertical_fov = 0.9;
    s.camera.max_range = 1.6;
    for (int i = 0; i < 5 + trial % 4; ++i) {
      geometry::MovableObject o;
      o.id = "o" + std::to_string(i);
      o.shape = i % 2 ? geometry::Shape::cylinder(0.02 + 0.04 * u(rng), 0.1 + 0.2 * u(rng))
                      : geometry::Shape::box(Vec3(0.04 + 0.12 * u(rng), 0.04 + 0.12 * u(rng), 0.1 + 0.2 * u(rng)));
      o.pose = Pose::Identity();
      o.pose.linear() = Eigen::AngleAxisd(u(rng) * M_PI, Vec3::UnitZ()).toRotationMatrix();
      o.pose.translation() = Vec3(0.1 + 0.8 * u(rng), 0.1 + 0.8 * u(rng), o.shape.local_bounds().hi.z());
      o.container = "table";
      s.objects.push_back(o);
    }
    geometry::StaticPart post;
    post.name = "post";
    post.shape = geometry::Shape::box(Vec3(0.05, 0.05, 0.5));
    post.pose = Pose::Identity();
    post.pose.translation() = Vec3(0.2 + 0.6 * u(rng), 0.2 + 0.6 * u(rng), 0.25);
    s.statics.push_back(post);
    const perception::CellSet cells = perception::make_cells(s);
    const perception::RayScene rays = perception::make_ray_scene(s);
    std::vector<geometry::TriangleMesh> objects;
    for (const auto& o : s.objects) objects.push_back(o.shape.triangles().transformed(o.pose));
    geometry::TriangleMesh statics = post.shape.triangles().transformed(post.pose);
    const std::vector<perception::KeyplaceCamera> kps = {
        {"front", 0.5, -0.4, 0}, {"side", 1.4, 0.5, 0}, {"turning", -0.3, -0.3, -1}};
    perception::OcclusionOptions opt;
    opt.container_cells_from_own_keyplaces = false;  // the turning camera sees the cells too
    const auto views = perception::compute_views(s, cells, kps, rays, opt);
    for (std::size_t i = 0; i < cells.cells.size(); ++i) {
      const auto& c = cells.cells[i];
      std::vector<perception::CellView> expect;
      bool skip = false;
      for (std::size_t k = 0; k < kps.size() && !skip; ++k) {
        const perception::CameraPlacement cam = perception::scan_placements(s, kps[k], {}).front();
        bool visible = true;
        int facing = 0;
        std::set<int> occ;
        for (std::uint32_t j = c.first_sample; j < c.first_sample + c.num_samples; ++j) {
          const Vec3& p = cells.samples[j];
          if (!cells.normals[j].isZero() && cells.normals[j].dot(cam.position - p) <= 0) continue;
          ++facing;
          if (!perception::in_view(s.camera, cam, p)) {
            visible = false;
            break;
          }
          testing::BruteHits bf = testing::brute_force_segment(objects, statics, cam.position, p);
          skip = skip || bf.ambiguous;
          visible = visible && !bf.blocked;
          occ.insert(bf.objects.begin(), bf.objects.end());
        }
        if (visible && facing > 0) expect.push_back({static_cast<int>(k), std::vector<int>(occ.begin(), occ.end())});
      }
      if (skip) {
        ++ambiguous;
        continue;
      }
      ++cells_checked;
      INFO("trial " << trial << " cell " << i);
      REQUIRE(views[i].size() == expect.size());
      for (std::size_t v = 0; v < expect.size(); ++v) {
        REQUIRE(views[i][v].keyplace == expect[v].keyplace);
        REQUIRE(views[i][v].occluders == expect[v].occluders);
        occluded += !expect[v].occluders.empty();
      }
      unseen += expect.empty();
    }
  }
  INFO("checked " << cells_checked << " ambiguous " << ambiguous);
  CHECK(cells_checked > 10000);
  CHECK(ambiguous * 100 < cells_checked);
  CHECK(occluded > 1000);
  CHECK(unseen > 20);  // some cells no camera sees (post, field of view)
}

#include <atomic>
#include <mutex>

#include "objsearch/keyplaces/keyplaces.hpp"

TEST_CASE("a container key-place climbs to a neighbour that reaches every object", "[perception][keyplaces]") {
  const geometry::Scene scene = generators::shelf_scene();
  perception::CellOptions co;
  const perception::CellSet cells = perception::make_cells(scene, co, {});
  const perception::RayScene rays = perception::make_ray_scene(scene);
  keyplaces::KeyplaceOptions o;
  o.reach = 1.0;
  o.reach_climb = 0;
  // A smooth score no candidate reaches 1 with: the spread takes its best.
  auto smooth = [](double x, double y) { return 0.5 / (1.0 + std::hypot(x - 3.0, y + 2.0)); };
  std::mutex mutex;
  std::vector<std::pair<double, double>> tested;  // by the spread, without a climb
  o.reach_score = [&](int, double x, double y, double) {
    const std::lock_guard<std::mutex> lock(mutex);
    tested.emplace_back(x, y);
    return smooth(x, y);
  };
  const perception::KeyplaceCamera unclimbed = keyplaces::container_keyplaces(scene, cells, rays, o).front();
  // The same score, but 1 at those of the eight positions four grid steps
  // around that choice the spread did not test: only a climb finds one.
  const double ring = 4 * o.grid_step;
  auto was_tested = [&](double x, double y) {
    for (const auto& [tx, ty] : tested)
      if (std::abs(tx - x) < 1e-6 && std::abs(ty - y) < 1e-6) return true;
    return false;
  };
  auto near_ring = [&](double x, double y) {
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        if ((dx || dy) && std::abs(x - unclimbed.x - dx * ring) < 1e-6 && std::abs(y - unclimbed.y - dy * ring) < 1e-6)
          return !was_tested(x, y);
    return false;
  };
  o.reach_score = [&](int, double x, double y, double) { return near_ring(x, y) ? 1.0 : smooth(x, y); };
  const perception::KeyplaceCamera still = keyplaces::container_keyplaces(scene, cells, rays, o).front();
  CHECK(still.x == unclimbed.x);  // no climb: the same positions tested, the same choice
  CHECK(still.y == unclimbed.y);
  o.reach_climb = 2;
  const perception::KeyplaceCamera climbed = keyplaces::container_keyplaces(scene, cells, rays, o).front();
  CHECK(near_ring(climbed.x, climbed.y));
}

TEST_CASE("a reach score cut short by the cutoff chooses the same key-place", "[perception][keyplaces]") {
  // Eight pseudo-objects, each reached from (x, y) by a hash of the
  // position: the full share, and the builder's early stop (once even
  // reaching every object left cannot beat the cutoff). Same choice, with
  // and without the climb, on every thread count; and the stop happened.
  const geometry::Scene scene = generators::shelf_scene();
  const perception::CellSet cells = perception::make_cells(scene, {}, {});
  const perception::RayScene rays = perception::make_ray_scene(scene);
  auto reached = [](double x, double y, int k) {
    const auto h = std::hash<long long>()(std::llround(x * 1000) * 1000003LL + std::llround(y * 1000) * 7919LL + k);
    return (h * 0x9E3779B97F4A7C15ULL) >> 62 != 0;  // three in four
  };
  std::atomic<int> cut{0};
  auto full = [&](int, double x, double y, double) {
    int ok = 0;
    for (int k = 0; k < 8; ++k) ok += reached(x, y, k);
    return ok / 8.0;
  };
  auto early = [&](int, double x, double y, double cutoff) {
    int ok = 0;
    for (int k = 0; k < 8; ++k) {
      ok += reached(x, y, k);
      const double most = (ok + 7 - k) / 8.0;
      if (k < 7 && most <= cutoff) {
        ++cut;
        return most;
      }
    }
    return ok / 8.0;
  };
  // With up to three key-places (coverage and gain rules off) the later
  // choices reuse scores computed under an earlier cutoff.
  for (int most : {1, 3})
  for (int climb : {0, 2})
    for (int threads : {1, 2}) {
      keyplaces::KeyplaceOptions o;
      o.reach = 1.0;
      o.reach_climb = climb;
      o.max_per_container = most;
      o.container_coverage = 1.1;
      o.container_min_gain = 0.0;
      RunContext ctx;
      ctx.threads = threads;
      o.reach_score = full;
      const auto a = keyplaces::container_keyplaces(scene, cells, rays, o, ctx);
      o.reach_score = early;
      const auto b = keyplaces::container_keyplaces(scene, cells, rays, o, ctx);
      INFO("key-places at most " << most << ", climb " << climb << ", threads " << threads);
      REQUIRE(a.size() == b.size());
      if (most > 1) CHECK(a.size() > 1);
      for (std::size_t k = 0; k < a.size(); ++k) {
        CHECK(a[k].x == b[k].x);
        CHECK(a[k].y == b[k].y);
      }
    }
  CHECK(cut > 0);
}

#include "objsearch/perception/scan.hpp"

TEST_CASE("a camera that cannot be lowered backs away to see a low level under its board", "[perception][scan]") {
  // A cupboard level 0.4 m deep (x 1.8 .. 2.2), z 0.05 .. 0.35, under a
  // board (x 1.78 .. 2.22, z 0.35 .. 0.37); the key-place 0.6 m in front of
  // it, the lens fixed at 0.71 m.
  geometry::Scene s = box_scene(geometry::CellModel::Kind::Voxels);
  s.containers[0].regions[0].pose.translation() = Vec3(2.0, 0.0, 0.2);
  s.containers[0].regions[0].size = Vec3(0.4, 0.6, 0.3);
  s.containers[0].surfaces[0].pose.translation() = Vec3(2.0, 0.0, 0.05);
  s.containers[0].surfaces[0].size = Eigen::Vector2d(0.4, 0.6);
  s.camera.horizontal_fov = s.camera.vertical_fov = 1.5;
  const double lens = 0.71;
  s.camera.height = lens;
  geometry::StaticPart board;
  board.name = "board";
  board.shape = geometry::Shape::box(Vec3(0.44, 0.64, 0.02));
  board.pose = Pose::Identity();
  board.pose.translation() = Vec3(2.0, 0.0, 0.36);
  s.statics.push_back(board);
  perception::CameraRig rig;
  rig.rest_height = rig.min_height = rig.max_height = lens;
  rig.head = true;
  rig.min_elevation = -1.2;
  rig.max_elevation = 0.6;
  rig.base_speed = 0.25;
  perception::KeyplaceCamera kp{"cupboard", 1.2, 0.0, 0};
  // By hand: lip 0.35 - 0.08 = 0.27, so the front must be 3 x 0.4 (0.71 -
  // 0.27) / (0.27 - 0.05) = 2.4 m away: 1.8 m further back than it is.
  CHECK(perception::step_back_needed(s, kp, rig) == Approx(1.8));
  perception::CameraRig short_rig = rig;
  short_rig.max_step_back = 0.7;
  CHECK(perception::step_back_needed(s, kp, short_rig) == Approx(0.7));
  perception::CameraRig low_rig = rig;
  low_rig.min_height = 0.2;  // a torso that lowers the lens to the lip: no step back
  CHECK(perception::step_back_needed(s, kp, low_rig) == 0.0);

  const perception::CellSet cells = perception::make_cells(s);
  const perception::RayScene rays = perception::make_ray_scene(s);
  perception::OcclusionOptions options;
  options.rig = rig;
  auto seen = [&](double step_back, std::vector<perception::CameraPlacement>& placements) {
    kp.step_back = step_back;
    placements = perception::scan_placements(s, kp, rig);
    return perception::compute_views(s, cells, {kp}, rays, options);
  };
  std::vector<perception::CameraPlacement> at_place, backed;
  const auto views_at_place = seen(0.0, at_place), views_backed = seen(1.8, backed);
  // By hand, each voxel's centre against the board's front bottom edge
  // (x 1.78, z 0.35): seen from a camera at x0 when the segment passes under it.
  auto under_board = [&](double x0, const Vec3& c) {
    return lens + (c.z() - lens) * (1.78 - x0) / (c.x() - x0) < 0.35;
  };
  int seen_at_place = 0, seen_backed = 0, hidden_backed = 0;
  for (std::size_t i = 0; i < cells.cells.size(); ++i) {
    const Vec3& c = cells.cells[i].centre;
    INFO("cell at " << c.transpose());
    // From the key-place: its one view at x 1.2; backed away also from
    // half the step (x 0.3) and all of it (x -0.6).
    CHECK(!views_at_place[i].empty() == under_board(1.2, c));
    CHECK(!views_backed[i].empty() == (under_board(1.2, c) || under_board(0.3, c) || under_board(-0.6, c)));
    seen_at_place += !views_at_place[i].empty();
    seen_backed += !views_backed[i].empty();
    hidden_backed += views_backed[i].empty() && c.z() < 0.27;
  }
  INFO(cells.cells.size() << " cells, seen " << seen_at_place << " from the key-place, " << seen_backed << " backed away");
  CHECK(3 * (seen_backed - seen_at_place) > static_cast<int>(cells.cells.size()));  // a third of the level more
  // Below the lip the hidden wedge is at most a sixth of the level.
  CHECK(hidden_backed * 6 <= static_cast<int>(cells.cells.size()));
  // The level is looked into again 0.9 and 1.8 m back along the line from
  // the container.
  REQUIRE(at_place.size() == 1);
  REQUIRE(backed.size() == 3);
  CHECK(backed[0].position.head<2>().isApprox(Eigen::Vector2d(1.2, 0.0)));
  CHECK(backed[1].position.head<2>().isApprox(Eigen::Vector2d(0.3, 0.0)));
  CHECK(backed[2].position.head<2>().isApprox(Eigen::Vector2d(-0.6, 0.0)));
  // ... and the scan charges backing away and returning at 0.25 m/s, the
  // head's turns between the views and a dwell per extra view.
  CHECK(perception::scan_time(at_place, rig) == 0.0);
  const double turns = std::acos(backed[0].frame.col(0).dot(backed[1].frame.col(0))) +
                       std::acos(backed[1].frame.col(0).dot(backed[2].frame.col(0)));
  CHECK(perception::scan_time(backed, rig) == Approx(2 * 1.8 / 0.25 + turns / rig.head_speed + 2 * rig.dwell));
}

TEST_CASE("in_view: the field of view test agrees with its arc-tangent definition", "[perception]") {
  // The definition: in range, in front, |atan2(left, forward)| <= hfov / 2
  // and |atan2(up, forward)| <= vfov / 2 in the camera's frame.
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int inside = 0, outside = 0;
  for (int t = 0; t < 20000; ++t) {
    geometry::Camera cam;
    cam.horizontal_fov = std::uniform_real_distribution<double>(0.2, 3.5)(rng);
    cam.vertical_fov = std::uniform_real_distribution<double>(0.2, 3.5)(rng);
    cam.min_range = 0.05;
    cam.max_range = 3.0;
    const perception::CameraPlacement place =
        perception::aimed_camera(cam, u(rng), u(rng), Vec3(u(rng) * 2, u(rng) * 2, u(rng)));
    const Vec3 p = place.position + 2.0 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 v = p - place.position;
    const Vec3 c = place.frame.transpose() * v;
    const double d = v.norm();
    const double h = std::abs(std::atan2(c.y(), c.x())), e = std::abs(std::atan2(c.z(), c.x()));
    if (std::abs(h - cam.horizontal_fov / 2) < 1e-9 || std::abs(e - cam.vertical_fov / 2) < 1e-9) continue;
    const bool expected = d >= cam.min_range && d <= cam.max_range && c.x() > 0 && h <= cam.horizontal_fov / 2 &&
                          e <= cam.vertical_fov / 2;
    CHECK(perception::in_view(cam, place, p) == expected);
    (expected ? inside : outside)++;
  }
  CHECK(inside > 1000);
  CHECK(outside > 1000);
}
