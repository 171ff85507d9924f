// Base motions: shortest length through a door against the hand-computed
// tangent-arc path, the straight case exactly, every path point free on a
// fine walk, the triangle inequality and symmetry on random home points,
// determinism, errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "objsearch/error.hpp"
#include "objsearch/geometry/scene_io.hpp"
#include "objsearch/keyplaces/keyplaces.hpp"
#include "objsearch/motion/base_motion.hpp"

using namespace objsearch;
using geometry::Vec3;
using Vec2 = Eigen::Vector2d;

namespace {


geometry::StaticPart wall_box(const std::string& name, double x0, double x1, double y0, double y1) {
  geometry::StaticPart p;
  p.name = name;
  p.shape = geometry::Shape::box(Vec3(x1 - x0, y1 - y0, 2.5));
  p.pose = geometry::Pose::Identity();
  p.pose.translation() = Vec3((x0 + x1) / 2, (y0 + y1) / 2, 1.25);
  return p;
}

/// A 6 m x 4 m floor split by a 0.1 m wall along x = 0 with a door for
/// y in [0.5, 1.5] (no door: the wall runs through).
geometry::Scene door_scene(bool door = true) {
  geometry::Scene s;
  s.name = door ? "door" : "no-door";
  geometry::OrientedBox area;
  area.size = Vec3(6, 4, 0.01);
  s.floor.areas.push_back(area);
  s.floor.robot_radius = 0.3;
  if (door) {
    s.statics.push_back(wall_box("wall-low", -0.05, 0.05, -2, 0.5));
    s.statics.push_back(wall_box("wall-high", -0.05, 0.05, 1.5, 2));
  } else {
    s.statics.push_back(wall_box("wall", -0.05, 0.05, -2, 2));
  }
  return s;
}

/// Shortest path from (-ax, ay) to (ax, ay) (ay below the door) around the
/// rounded corners of the lower wall inflated by r: tangent, arc, the flat
/// top (0.1 m), arc, tangent.
double door_shortest(double ax, double ay, double r) {
  const Vec2 a(-ax, ay), c(-0.05, 0.5);  // the left corner circle's centre
  const double d = (a - c).norm();
  const double tangent = std::sqrt(d * d - r * r);
  const double from_up = std::acos((a - c).normalized().dot(Vec2(0, 1)));  // angle of CA from straight up
  const double arc = from_up - std::acos(r / d);                          // tangent point to the top
  return 2 * (tangent + r * arc) + 0.1;
}

double polyline_length(const std::vector<Vec2>& p) {
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

/// Every point of the polyline at `step` spacing is free for a robot of
/// radius `radius` (the scene's own rule, keyplaces::FreeFloor).
bool walk_free(geometry::Scene scene, double radius, const std::vector<Vec2>& path, double step) {
  scene.floor.robot_radius = radius;
  const keyplaces::FreeFloor floor(scene);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((path[i] - path[i - 1]).norm() / step)));
    for (int k = 0; k <= n; ++k) {
      const Vec2 p = path[i - 1] + (path[i] - path[i - 1]) * (static_cast<double>(k) / n);
      if (!floor.free(p.x(), p.y())) return false;
    }
  }
  return true;
}

std::vector<Vec2> random_free_points(const geometry::Scene& scene, int count, unsigned seed) {
  const keyplaces::FreeFloor floor(scene);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(floor.bounds().lo.x(), floor.bounds().hi.x());
  std::uniform_real_distribution<double> uy(floor.bounds().lo.y(), floor.bounds().hi.y());
  std::vector<Vec2> out;
  while (static_cast<int>(out.size()) < count) {
    const Vec2 p(ux(rng), uy(rng));
    if (floor.free(p.x(), p.y())) out.push_back(p);
  }
  return out;
}

std::vector<std::string> names_for(std::size_t n) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back("kp" + std::to_string(i));
  return out;
}

}  // namespace

TEST_CASE("base motion through a door: near the tangent-arc shortest length, never below, every point free",
          "[base_motion]") {
  const geometry::Scene scene = door_scene();
  const std::vector<Vec2> points = {{-2, -1}, {2, -1}, {-2, 1.8}};
  motion::BaseOptions options;
  const auto m = motion::plan_base_motions(scene, points, {"left", "right", "left-top"}, options);
  const double shortest = door_shortest(2, -1, 0.3);
  REQUIRE(shortest > 4.0);  // the straight line (4 m) is blocked by the wall
  const auto& path = m.paths[0 * 3 + 1];
  REQUIRE(path.size() >= 3);
  CHECK(path.front() == points[0]);
  CHECK(path.back() == points[1]);
  CHECK(m.lengths[0][1] == Approx(polyline_length(path)).epsilon(1e-12));
  // Checked at 2 cm, a segment may cut a rounded corner by at most
  // r - sqrt(r^2 - 0.01^2) = 0.17 mm, which shortens it by far less than 1 mm.
  CHECK(m.lengths[0][1] >= shortest - 1e-3);
  CHECK(m.lengths[0][1] <= shortest * 1.03);
  CHECK(m.times[0][1] == Approx(m.lengths[0][1] / options.speed));
  CHECK(m.lengths[1][0] == m.lengths[0][1]);
  // A fine walk (1 mm) of every planned path is free for a robot 0.5 mm
  // thinner (the intrusion bound above), and its vertices for the real one.
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = a + 1; b < 3; ++b) {
      const auto& p = m.paths[a * 3 + b];
      REQUIRE(p.size() >= 2);
      CHECK(walk_free(scene, 0.3 - 0.0005, p, 0.001));
      for (const auto& v : p) CHECK(keyplaces::FreeFloor(scene).free(v.x(), v.y()));
    }
  // "left" and "left-top" are in the same room: straight, exact.
  CHECK(m.paths[0 * 3 + 2].size() == 2);
  CHECK(m.lengths[0][2] == std::hypot(0.0, 2.8));
  CHECK(m.straight == 1);
  CHECK(m.planned == 2);
  CHECK(m.failed == 0);
}

TEST_CASE("base motions on random home points: metric, symmetric, no shorter than straight", "[base_motion]") {
  const geometry::Scene scene = geometry::load_scene(std::string(OBJSEARCH_DATA_DIR) + "/scenes/home-merom0.yaml");
  const auto points = random_free_points(scene, 9, 7);
  std::size_t calls = 0;
  motion::BaseOptions options;
  RunContext ctx;
  ctx.progress = [&](const std::string& stage, std::size_t done, std::size_t total) {
    ++calls;
    CHECK(stage == "base motions");
    CHECK(done <= total);
    CHECK(total == 36);
  };
  const auto m = motion::plan_base_motions(scene, points, names_for(points.size()), options, ctx);
  CHECK(calls == 36);
  const std::size_t n = points.size();
  for (std::size_t a = 0; a < n; ++a) {
    CHECK(m.lengths[a][a] == 0.0);
    for (std::size_t b = 0; b < n; ++b) {
      CHECK(m.lengths[a][b] == m.lengths[b][a]);
      CHECK(m.lengths[a][b] >= (points[a] - points[b]).norm() * (1 - 1e-12));
      if (a < b && !m.paths[a * n + b].empty())
        CHECK(m.lengths[a][b] <= polyline_length(m.paths[a * n + b]) * (1 + 1e-12));
      for (std::size_t c = 0; c < n; ++c) CHECK(m.times[a][b] <= m.times[a][c] + m.times[c][b] + 1e-9);
    }
  }
  CHECK(m.straight + m.planned == 36);
  CHECK(m.planned > 0);  // the points are spread over several rooms
}

TEST_CASE("base motions are deterministic: repeated calls, calls in between, thread counts", "[base_motion]") {
  const geometry::Scene scene = geometry::load_scene(std::string(OBJSEARCH_DATA_DIR) + "/scenes/home-merom0.yaml");
  const auto points = random_free_points(scene, 6, 3);
  const auto names = names_for(points.size());
  motion::BaseOptions options;
  RunContext ctx;
  ctx.seed = 42;
  const auto first = motion::plan_base_motions(scene, points, names, options, ctx);
  const auto second = motion::plan_base_motions(scene, points, names, options, ctx);
  (void)motion::plan_base_motions(scene, random_free_points(scene, 5, 11), names_for(5), options, ctx.with_seed(5));
  RunContext one_thread = ctx;
  one_thread.threads = 1;
  const auto third = motion::plan_base_motions(scene, points, names, options, one_thread);
  REQUIRE(first.planned > 0);
  for (const auto* m : {&second, &third}) {
    CHECK(m->lengths == first.lengths);  // bit for bit
    CHECK(m->closures == first.closures);
    for (std::size_t k = 0; k < first.paths.size(); ++k) CHECK(m->paths[k] == first.paths[k]);
  }
}

TEST_CASE("base motion errors name the key-places", "[base_motion]") {
  const geometry::Scene scene = door_scene();
  using Catch::Matchers::Contains;
  // In the wall's margin.
  CHECK_THROWS_WITH(motion::plan_base_motions(scene, {{-2, 0}, {0.2, -1}}, {"ok", "by-the-wall"}),
                    Contains("by-the-wall") && Contains("free floor"));
  CHECK_THROWS_WITH(motion::plan_base_motions(scene, {{-2, 0}, {9, 0}}, {"ok", "outside"}), Contains("outside"));
  CHECK_THROWS_AS(motion::plan_base_motions(scene, {{-2, 0}}, {"a", "b"}), Error);
  // Two rooms with no door: no motion, however long RRTConnect tries.
  motion::BaseOptions quick;
  quick.plan_iterations = 2000;
  CHECK_THROWS_WITH(motion::plan_base_motions(door_scene(false), {{-2, 0}, {2, 0}}, {"west", "east"}, quick),
                    Contains("'west'") && Contains("'east'"));
  // One point, no pairs; a point twice is a zero-length motion.
  CHECK(motion::plan_base_motions(scene, {{-2, 0}}, {"a"}).lengths == std::vector<std::vector<double>>{{0.0}});
  CHECK(motion::plan_base_motions(scene, {{-2, 0}, {-2, 0}}, {"a", "b"}).lengths[0][1] == 0.0);
}
