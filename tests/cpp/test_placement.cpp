// Placement (Dogar Sec. 7): the four constraints on Fig. 11's cases, no new
// relation on random scenes (checked with the occlusion and sweep code on
// the scene with the objects put down, not with the placement's own test),
// the placement's time in plans (hand formula and brute force), the
// put-back special case, and the scene format's errors.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <random>

#include "objsearch/builder/placement.hpp"
#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/error.hpp"
#include "objsearch/generators/scenes.hpp"
#include "objsearch/motion/static_world.hpp"
#include "objsearch/robot/robot_model.hpp"
#include "objsearch/geometry/scene_io.hpp"
#include "objsearch/perception/cells.hpp"
#include "objsearch/perception/occlusion.hpp"
#include "objsearch/planners/planner.hpp"
#include "objsearch/problem/evaluate.hpp"
#include "../../cpp/builder/stages.hpp"
#include "placement_scenes.hpp"

using namespace objsearch;
using builder::PlacementWorld;
using geometry::OrientedBox;
using geometry::Pose;
using geometry::Vec3;
using testing::counter_strip;

namespace {

Pose at(double x, double y, double z) {
  Pose p = Pose::Identity();
  p.translation() = Vec3(x, y, z);
  return p;
}

OrientedBox box(double x, double y, double z, Vec3 size) { return {at(x, y, z), size}; }

/// Fig. 11 in numbers: a table top at z = 0.75 seen by a camera high in
/// front; the small box S already moved to the left, the large box L in the
/// hand, C not moved yet with the volume U behind it unexplored. Built by
/// hand: U's voxels, C's slide toward the robot, S and C as obstacles.
PlacementWorld fig11_world() {
  PlacementWorld w;
  const double v = 0.05;  // U's voxels: x 0.9..1.3, y 0.5..0.8, z 0.75..1.05
  for (double x = 0.925; x < 1.3; x += v)
    for (double y = 0.525; y < 0.8; y += v)
      for (double z = 0.775; z < 1.05; z += v) {
        w.unexplored.push_back({Vec3(x, y, z), v * std::sqrt(3.0) / 2});
        w.unexplored_samples.push_back(Vec3(x, y, z));
      }
  w.cameras.push_back(Vec3(0.7, -1.0, 2.5));
  // C: a 0.1 x 0.1 x 0.25 box at (1.1, 0.35), slid out toward -y past the
  // front edge, 0.02 m of gripper on each side.
  w.sweeps.push_back(box(1.1, 0.15, 0.875, Vec3(0.14, 0.5, 0.25)));
  auto obstacle = [&](const OrientedBox& b) {
    w.obstacles.push_back({std::make_shared<const geometry::CollisionShape>(geometry::Shape::box(b.size)), b.pose});
  };
  obstacle(box(1.1, 0.35, 0.875, Vec3(0.1, 0.1, 0.25)));  // C
  obstacle(box(0.2, 0.2, 0.8, Vec3(0.05, 0.05, 0.1)));    // S, where it was put
  return w;
}

const Vec3 kLarge(0.16, 0.10, 0.25);  // L, the large box

}  // namespace

TEST_CASE("Fig. 11: each constraint rules out its own poses of the large box", "[placement]") {
  const PlacementWorld w = fig11_world();
  struct Case {
    const char* what;
    Vec3 centre;
    int expected;
  };
  // Expected bits from the geometry above, not from the code: (b) inside U
  // (a box holding a sample also holds the end of the ray to it, so it
  // occludes too); (c) on the segment from the camera to U's sample
  // (0.95, 0.55, 0.8), at 0.9 of the way, clear of C's corridor (x < 1.03)
  // and 0.08 m in front of U; (d) in C's corridor at the front edge, where
  // every ray to U passes above z = 1.4; (e) on S; (f) left of the table's
  // middle, behind S: no ray, no corridor, no object.
  const Case cases[] = {
      {"(b) penetrates unexplored volume", Vec3(1.1, 0.65, 0.875),
       builder::kPenetratesUnexplored | builder::kOccludesUnexplored},
      {"(c) occludes unexplored volume", Vec3(0.925, 0.395, 0.875), builder::kOccludesUnexplored},
      {"(d) blocks an object not moved yet", Vec3(1.1, -0.05, 0.875), builder::kBlocksUnmoved},
      {"(e) collides with an object already placed", Vec3(0.22, 0.2, 0.875), builder::kCollidesPlaced},
      {"(f) feasible", Vec3(0.2, 0.6, 0.875), 0},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    CHECK(builder::placement_violations(w, {at(c.centre.x(), c.centre.y(), c.centre.z()), kLarge}) == c.expected);
  }
  // (f) of the figure, the combined region, on a grid over the table: a pose
  // is feasible exactly when it breaks none of the four, each decided here
  // by its own brute-force rule (sampled segments, corner tests).
  int feasible = 0, total = 0;
  // Off the 0.05 grid of the figure's edges: no pose exactly touches another box.
  for (double x = 0.113; x <= 1.3; x += 0.05)
    for (double y = -0.087; y <= 0.75; y += 0.05) {
      const OrientedBox b{at(x, y, 0.875), kLarge};
      const Vec3 lo = b.pose.translation() - kLarge / 2, hi = b.pose.translation() + kLarge / 2;
      auto inside = [&](const Vec3& p, double grow) {
        return (p.array() >= lo.array() - grow).all() && (p.array() <= hi.array() + grow).all();
      };
      bool penetrates = false, occludes = false;
      for (const auto& ball : w.unexplored) penetrates = penetrates || inside(ball.centre, ball.radius / std::sqrt(3.0));
      for (const Vec3& s : w.unexplored_samples)
        for (int k = 0; k <= 400 && !occludes; ++k) occludes = inside(w.cameras[0] + (s - w.cameras[0]) * (k / 400.0), 0);
      // Boxes along the axes meet when their extents overlap on each axis.
      auto overlap = [&](const OrientedBox& o) {
        const Vec3 d = (o.pose.translation() - b.pose.translation()).cwiseAbs();
        return (d.array() <= (o.size + kLarge).array() / 2).all();
      };
      const bool blocks = overlap(w.sweeps[0]);
      bool collides = false;
      for (const OrientedBox& o : {box(1.1, 0.35, 0.875, Vec3(0.1, 0.1, 0.25)), box(0.2, 0.2, 0.8, Vec3(0.05, 0.05, 0.1))})
        collides = collides || overlap(o);
      const int v = builder::placement_violations(w, b);
      ++total;
      feasible += v == 0 ? 1 : 0;
      INFO("x " << x << " y " << y << " bits " << v);
      // The code's tests are conservative (a ball around each voxel, a box
      // around the object): never feasible where a brute-force rule says no.
      if (penetrates) CHECK((v & builder::kPenetratesUnexplored));
      if (occludes) CHECK((v & builder::kOccludesUnexplored));
      CHECK(bool(v & builder::kBlocksUnmoved) == blocks);
      CHECK(bool(v & builder::kCollidesPlaced) == collides);
    }
  CHECK(feasible > 0);
  CHECK(feasible < total);
}

namespace {

struct BuildReportHolder {
  builder::BuildReport report;
};

/// The scene with every placed object standing where it was put, as an
/// extra movable object of the first container (so the sweep code tests it).
geometry::Scene with_placed(const geometry::Scene& scene, const std::vector<builder::Placement>& placements) {
  geometry::Scene s = scene;
  for (const auto& pl : placements) {
    geometry::MovableObject o = scene.objects[pl.object];
    o.id = "placed_" + o.id;
    o.pose = pl.pose;
    o.container = scene.containers[0].id;
    s.objects.push_back(o);
  }
  return s;
}

/// Every placement leaves every relation as it was: the same cells (none
/// filled by a placed object), the same views with the same occluders
/// (Embree, on the scene with the objects put down), the same blocks
/// (the pick sweeps against them), and nothing placed meets anything.
/// Returns how many objects were placed.
std::size_t check_no_new_relation(const geometry::Scene& scene, const builder::BuildOptions& options = {}) {
  builder::ProblemBuilder b(scene, options);
  const auto& placements = b.placements();
  const geometry::Scene after = with_placed(b.scene(), placements);
  const std::size_t n = b.scene().objects.size();
  // Penetration: make_cells drops the poses that meet an object.
  const perception::CellSet cells_after = perception::make_cells(after);
  CHECK(cells_after.cells.size() == b.cells().cells.size());
  // Occlusion: the occluder sets of the original cells, seen in the new scene.
  const auto& kps = b.keyplaces().keyplaces;
  const perception::RayScene rays = perception::make_ray_scene(after);
  const auto views_after = perception::compute_views(after, b.cells(), kps, rays, b.options().occlusion);
  const auto& views = b.views();
  REQUIRE(views_after.size() == views.size());
  std::size_t differ = 0;
  for (std::size_t c = 0; c < views.size(); ++c) {
    bool same = views_after[c].size() == views[c].size();
    for (std::size_t k = 0; same && k < views[c].size(); ++k)
      same = views_after[c][k].keyplace == views[c][k].keyplace && views_after[c][k].occluders == views[c][k].occluders;
    differ += same ? 0 : 1;
  }
  CHECK(differ == 0);
  // Accessibility: the picks of the original objects, with the placed ones
  // there (with a robot: its pick motions and their swept volumes).
  BuildReportHolder holder;
  const auto picks_after =
      options.robot ? builder::detail::robot_picks(after, *options.robot, motion::StaticWorld(after), b.cells(), kps,
                                                   views, b.options(), RunContext{}, holder.report)
                    : builder::detail::simple_manipulator_picks(after, kps, b.options().simple);
  for (std::size_t i = 0; i < n; ++i)
    for (const auto& g : picks_after[i].grasps)
      for (int blocker : g.blocked_by) {
        INFO("object " << b.scene().objects[i].id << " blocked by " << after.objects[blocker].id);
        CHECK(blocker < static_cast<int>(n));
      }
  // Collision: the placed objects (exact shapes) meet no other placed one,
  // no object still standing and no static part.
  std::vector<geometry::CollisionShape> shapes;
  for (const auto& o : after.objects) shapes.emplace_back(o.shape);
  for (std::size_t i = n; i < after.objects.size(); ++i) {
    for (std::size_t j = 0; j < after.objects.size(); ++j)
      if (j != i) {
        INFO(after.objects[i].id << " meets " << after.objects[j].id);
        CHECK_FALSE(geometry::shapes_meet(shapes[i], after.objects[i].pose, shapes[j], after.objects[j].pose));
      }
    for (const auto& st : after.statics) {
      INFO(after.objects[i].id << " meets " << st.name);
      CHECK_FALSE(geometry::shapes_meet(shapes[i], after.objects[i].pose, geometry::CollisionShape(st.shape), st.pose));
    }
  }
  return placements.size();
}

}  // namespace

TEST_CASE("a placement on a surface creates no occlusion or block (random tabletops and shelves)", "[placement]") {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::size_t placed = 0, scenes = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    geometry::Scene s = generators::tabletop_scene(seed);
    // In front of the table (top 0.75 m high, front edge y = 0), up to 2 m
    // wide: the middle lies under the camera's rays and the gripper's way out.
    s.placement_surfaces.push_back(counter_strip(0.7, -0.15 - 0.3 * u(rng), 0.75, 2.4 + 0.6 * u(rng), 0.3));
    INFO("tabletop seed " << seed);
    placed += check_no_new_relation(s);
    ++scenes;
  }
  for (int k = 0; k < 4; ++k) {
    // A random half of the objects, and a counter in front at a random height.
    geometry::Scene s = testing::random_shelf_subset(rng, u, 0.6);
    s.placement_surfaces.push_back(counter_strip(0.0, -0.2 - 0.2 * u(rng), 0.3 + 0.4 * u(rng), 2.2, 0.3));
    INFO("shelf variant " << k);
    placed += check_no_new_relation(s);
    ++scenes;
  }
  CHECK(scenes == 10);
  CHECK(placed > 30);
}

TEST_CASE("with a robot, a placement creates no block for its arm's motions (the shelf)", "[placement]") {
  geometry::Scene s = generators::shelf_scene();
  s.placement_surfaces.push_back(counter_strip(0.0, -0.35, 0.5, 2.4, 0.3));
  builder::BuildOptions options;
  options.robot = std::make_shared<const robot::RobotModel>(robot::RobotModel::default_robot());
  CHECK(check_no_new_relation(s, options) == s.objects.size());
}

TEST_CASE("the placement's time is in each pick, and plans weigh it (hand formula, brute force)", "[placement]") {
  for (std::uint64_t seed : {3, 7}) {
    generators::TabletopSceneOptions to;
    to.num_objects = 4;
    geometry::Scene s = generators::tabletop_scene(seed, to);
    const Problem plain = builder::build_problem(s);
    s.placement_surfaces.push_back(counter_strip(0.7, -0.3, 0.75, 2.6, 0.3));
    builder::BuildOptions options;
    options.placement.speed = 0.25;
    options.placement.place_time = 1.5;
    builder::BuildReport report;
    const Problem placed = builder::build_problem(s, options, {}, &report);
    REQUIRE(placed.objects.size() == plain.objects.size());
    REQUIRE(report.placements.size() == placed.objects.size());
    // Carry there and back at 0.25 m/s plus 1.5 s, from where it stood.
    std::vector<double> extra(placed.objects.size());
    for (const auto& pl : report.placements) {
      const int i = s.object_index(placed.objects[pl.object].id);
      const double d = (pl.pose.translation() - s.objects[i].pose.translation()).norm();
      extra[pl.object] = 2 * d / 0.25 + 1.5;
      for (std::size_t k = 0; k < placed.objects[pl.object].grasps.size(); ++k)
        CHECK(placed.objects[pl.object].grasps[k].time ==
              Approx(plain.objects[pl.object].grasps[k].time + extra[pl.object]).epsilon(1e-12));
    }
    // Brute force over every order, with the times of the plain problem plus
    // the hand formula: each cell is found when the first of its views at
    // the key-place has every occluder gone.
    std::vector<int> order(placed.objects.size());
    std::iota(order.begin(), order.end(), 0);
    double best = 1e300;
    do {
      std::vector<bool> gone(order.size(), false);
      std::vector<double> found(placed.cells.size(), -1.0);
      double t = 0;
      bool legal = true;
      for (int o : order) {
        double dt = -1;
        for (const Grasp& g : plain.objects[o].grasps) {
          const bool free = std::all_of(g.blocked_by.begin(), g.blocked_by.end(), [&](int b) { return gone[b]; });
          if (free && (dt < 0 || g.time < dt)) dt = g.time;
        }
        if (dt < 0) {
          legal = false;
          break;
        }
        t += dt + extra[o];
        gone[o] = true;
        for (std::size_t c = 0; c < placed.cells.size(); ++c)
          for (const View& v : placed.cells[c].views)
            if (found[c] < 0 && std::all_of(v.occluders.begin(), v.occluders.end(), [&](int b) { return gone[b]; }))
              found[c] = t;
      }
      if (!legal) continue;
      double cost = 0, weight = 0;
      for (std::size_t c = 0; c < placed.cells.size(); ++c) {
        REQUIRE(found[c] >= 0);
        cost += placed.cells[c].weight * found[c];
        weight += placed.cells[c].weight;
      }
      best = std::min(best, cost / weight);
    } while (std::next_permutation(order.begin(), order.end()));
    const Plan p = plan(placed, "exact");
    CHECK(p.expected_time == Approx(best).epsilon(1e-9));
    CHECK(evaluate(placed, p.steps).expected_time == Approx(best).epsilon(1e-9));
    CHECK(p.expected_time > plan(plain, "exact").expected_time);
  }
}

TEST_CASE("'explored': put back where it was when nothing blocks or jointly hides, else a clear error",
          "[placement]") {
  generators::TabletopSceneOptions to;
  to.num_objects = 1;
  geometry::Scene one = generators::tabletop_scene(2, to);
  builder::BuildOptions options;
  options.simple.grasp_time = 0.5;
  const Problem plain = builder::build_problem(one, options);
  options.placement.strategy = builder::PlacementOptions::Strategy::explored;
  builder::BuildReport report;
  const Problem back = builder::build_problem(one, options, {}, &report);
  REQUIRE(report.placements.size() == 1);
  CHECK(report.placements[0].surface.empty());
  CHECK(report.placements[0].pose.isApprox(one.objects[0].pose));
  // In and out again without closing the gripper a second time: the slide twice.
  const double slide = plain.objects[0].grasps[0].time - 0.5;
  CHECK(back.objects[0].grasps[0].time == Approx(0.5 + 2 * slide).epsilon(1e-12));

  // The shelf has blocks and joint occlusions: refused, naming the relation.
  const geometry::Scene shelf = generators::shelf_scene();
  try {
    builder::build_problem(shelf, options);
    FAIL("no error");
  } catch (const Error& e) {
    const std::string m = e.what();
    CHECK((m.find("accessibility relation") != std::string::npos || m.find("jointly") != std::string::npos));
    CHECK(m.find("placement 'explored'") != std::string::npos);
  }
}

TEST_CASE("a scene without placement surfaces builds as before; an object with no place is an error",
          "[placement]") {
  geometry::Scene s = generators::tabletop_scene(4);
  builder::ProblemBuilder b(s);
  b.problem();
  CHECK(b.placements().empty());
  CHECK(std::find(b.stages_run().begin(), b.stages_run().end(), "placements") == b.stages_run().end());
  CHECK(b.report().placements.empty());
  // A surface inside the table's region: every place fills volume not explored yet.
  s.placement_surfaces.push_back(counter_strip(0.7, 0.4, 0.75, 1.2, 0.6));
  try {
    builder::build_problem(s);
    FAIL("no error");
  } catch (const Error& e) {
    const std::string m = e.what();
    CHECK(m.find("placement_surfaces: no place for object") != std::string::npos);
    CHECK(m.find("unexplored volume") != std::string::npos);
  }
}

TEST_CASE("placement surfaces in the scene file: read, written back, bad fields named", "[placement]") {
  const std::string dir = std::string(OBJSEARCH_DATA_DIR) + "/scenes/";
  geometry::Scene s = geometry::load_scene(dir + "tabletop.yaml");
  REQUIRE(s.placement_surfaces.empty());
  s.placement_surfaces.push_back(counter_strip(0.7, -0.3, 0.75, 2.6, 0.3));
  const std::string path = "/tmp/objsearch_placement_test.yaml";
  geometry::save_scene(s, path);
  const geometry::Scene r = geometry::load_scene(path);
  REQUIRE(r.placement_surfaces.size() == 1);
  CHECK(r.placement_surfaces[0].id == "counter");
  CHECK(r.placement_surfaces[0].pose.isApprox(s.placement_surfaces[0].pose));
  CHECK(r.placement_surfaces[0].size == s.placement_surfaces[0].size);

  auto error_of = [&](const std::string& entry) {
    std::ifstream in(dir + "tabletop.yaml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text += "placement_surfaces:\n" + entry;
    const std::string bad = "/tmp/objsearch_placement_bad.yaml";
    std::ofstream(bad) << text;
    try {
      geometry::load_scene(bad);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string m = error_of("  - {id: c, pose: {xyz: [0, 0, 1]}, size: [0.5, -1]}\n");
  CHECK(m.find("objsearch_placement_bad.yaml") != std::string::npos);
  CHECK(m.find("placement_surfaces[0].size") != std::string::npos);
  m = error_of("  - {id: c, size: [0.5, 1], height: 3}\n");
  CHECK(m.find("placement_surfaces[0]") != std::string::npos);
  CHECK(m.find("height") != std::string::npos);
  m = error_of("  - {id: c, size: [0.5, 1]}\n  - {id: c, size: [1, 1]}\n");
  CHECK(m.find("placement_surfaces[1].id") != std::string::npos);
  m = error_of("  - {id: c, pose: {xyz: [0, 0, 1], rpy: [90, 0, 0]}, size: [0.5, 1]}\n");
  CHECK(m.find("placement_surfaces[0].pose") != std::string::npos);
  CHECK(m.find("horizontal") != std::string::npos);
  m = error_of("  - {pose: {xyz: [0, 0, 1]}, size: [0.5, 1]}\n");
  CHECK(m.find("placement_surfaces[0]") != std::string::npos);
  CHECK(m.find("id") != std::string::npos);
}
