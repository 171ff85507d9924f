// Convex hulls and bounded hulls of robot link meshes: containment checked
// against each output triangle's own plane, volumes by the divergence
// theorem, vertex counts against the cap.
#include <catch2/catch.hpp>

#include <random>

#include "objsearch/error.hpp"
#include "objsearch/geometry/convex_hull.hpp"

using namespace objsearch;
using geometry::TriangleMesh;
using geometry::Vec3;

namespace {

// Points on a noisy, elongated ellipsoid (like a forearm link's mesh).
TriangleMesh cloud(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> noise(0.95, 1.0);
  TriangleMesh m;
  for (int i = 0; i < n; ++i) {
    Vec3 d(g(rng), g(rng), g(rng));
    d = d.normalized() * noise(rng);
    m.vertices.push_back(Vec3(0.05 * d.x(), 0.06 * d.y(), 0.2 * d.z()) + Vec3(0.3, -0.1, 0.5));
  }
  return m;
}

double volume(const TriangleMesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6;
  return v;
}

// How far the farthest point lies outside the mesh's face planes (<= 0: inside all).
double worst_outside(const TriangleMesh& hull, const std::vector<Vec3>& points) {
  double worst = -1e300;
  for (const auto& t : hull.triangles) {
    const Vec3& a = hull.vertices[t[0]];
    const Vec3 n = (hull.vertices[t[1]] - a).cross(hull.vertices[t[2]] - a).normalized();
    for (const Vec3& p : points) worst = std::max(worst, n.dot(p - a));
  }
  return worst;
}

}  // namespace

TEST_CASE("a bounded hull holds every mesh vertex within its vertex cap, tighter as the cap grows", "[geometry]") {
  for (unsigned seed : {1u, 2u, 3u}) {
    const TriangleMesh mesh = cloud(3000, seed);
    const TriangleMesh exact = geometry::convex_hull(mesh, "cloud");
    REQUIRE(exact.vertices.size() > 200);
    CHECK(worst_outside(exact, mesh.vertices) < 1e-9);
    const double v_exact = volume(exact);
    REQUIRE(v_exact > 0);
    double previous = 1e300;
    for (int cap : {8, 16, 32, 64, 128}) {
      INFO("seed " << seed << ", cap " << cap);
      const TriangleMesh b = geometry::bounded_hull(mesh, cap, "cloud");
      CHECK(static_cast<int>(b.vertices.size()) <= cap);
      CHECK(worst_outside(b, mesh.vertices) < 1e-9);  // contains the mesh
      const double v = volume(b);
      CHECK(v >= v_exact * (1 - 1e-9));
      CHECK(v <= previous * (1 + 1e-9));  // a larger cap runs the same cuts further
      previous = v;
      if (cap == 8) CHECK(v == Approx(8 * 0.05 * 0.06 * 0.2).epsilon(0.05));  // the bounding box
      if (cap == 64) CHECK(v < 1.25 * v_exact);
    }
  }
}

TEST_CASE("a bounded hull whose cap the hull fits is the hull; a cap under 8 is refused", "[geometry]") {
  TriangleMesh cube;
  for (int i = 0; i < 8; ++i) cube.vertices.push_back(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  cube.vertices.push_back(Vec3(0.5, 0.5, 0.5));  // inside: not a hull vertex
  const TriangleMesh b = geometry::bounded_hull(cube, 8, "cube");
  CHECK(b.vertices.size() == 8);
  CHECK(volume(b) == Approx(1.0));
  CHECK_THROWS_WITH(geometry::bounded_hull(cube, 6, "cube.stl"),
                    Catch::Contains("cube.stl") && Catch::Contains("at least 8"));
}
