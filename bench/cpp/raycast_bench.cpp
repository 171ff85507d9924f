// Throughput of the all-hits caster on the scene: a floor and 150
// boxes of 3-20 cm in a 1.4 x 0.8 x 0.4 m region, 1M segments from a camera
// at (0.7, -0.6, 0.5) to random points in the region. Prints Mrays/s for
// each method and thread count, as ratios to the plain single-thread run.
#include <chrono>
#include <cstdio>
#include <random>

#include "objsearch/geometry/shape.hpp"
#include "objsearch/perception/ray_scene.hpp"

using namespace objsearch;
using geometry::Vec3;

int main(int argc, char** argv) {
  const std::size_t rays = argc > 1 ? std::stoul(argv[1]) : 1000000;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<geometry::TriangleMesh> boxes;
  for (int i = 0; i < 150; ++i) {
    Vec3 size(0.03 + 0.17 * u(rng), 0.03 + 0.17 * u(rng), 0.03 + 0.17 * u(rng));
    geometry::Pose p = geometry::Pose::Identity();
    p.translation() = Vec3(1.4 * u(rng), 0.8 * u(rng), size.z() / 2);
    p.linear() = Eigen::AngleAxisd(u(rng) * M_PI, Vec3::UnitZ()).toRotationMatrix();
    boxes.push_back(geometry::box_mesh(size).transformed(p));
  }
  geometry::TriangleMesh floor = geometry::box_mesh(Vec3(3, 3, 0.02));
  floor = floor.transformed(geometry::Pose(Eigen::Translation3d(0.7, 0.4, -0.0101)));
  perception::RayScene scene(boxes, floor);
  const Vec3 cam(0.7, -0.6, 0.5);
  std::vector<Vec3> ends(rays);
  for (auto& e : ends) e = Vec3(1.4 * u(rng), 0.8 * u(rng), 0.4 * u(rng));
  double base = 0;
  for (auto method : {perception::TraceMethod::Plain, perception::TraceMethod::Coherent}) {
    for (int threads : {1, 2}) {
      perception::TraceOptions opt;
      opt.method = method;
      perception::TraceResult r;
      double best = 1e9;
      for (int rep = 0; rep < 3; ++rep) {
        auto t0 = std::chrono::steady_clock::now();
        scene.trace(&cam, 1, ends.data(), ends.size(), r, opt, threads);
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      }
      std::size_t hits = 0, blocked = 0;
      for (std::size_t i = 0; i < rays; ++i) {
        blocked += r.blocked[i];
        for (int w = 0; w < r.words; ++w) hits += __builtin_popcountll(r.mask(i)[w]);
      }
      const double rate = rays / best / 1e6;
      if (base == 0) base = rate;
      std::printf("%-9s threads=%d  %6.2f Mrays/s  x%.2f  (hits %zu, blocked %zu)\n",
                  method == perception::TraceMethod::Plain ? "plain" : "coherent", threads, rate, rate / base, hits,
                  blocked);
    }
  }
}
