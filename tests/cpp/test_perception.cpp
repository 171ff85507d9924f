// Perception: the Embree all-hits caster against a brute force, and the
// analytic cases of the issue.
#include <catch2/catch.hpp>

#include <random>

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
        opt.threads = threads;
        scene.trace(origins.data(), origins.size(), ends.data(), ends.size(), res, opt);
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
