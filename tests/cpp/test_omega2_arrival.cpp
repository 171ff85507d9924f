// The first-arrival bound of Omega^2 (cpp/planners/omega2/arrival_bound.hpp,
// docs/omega2.md "A"): its dynamic program against brute force over every
// order, and the whole heuristic with it on problems of many containers.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "objsearch/objsearch.hpp"
#include "omega2_probe.hpp"
#include "plan_checks.hpp"
#include "planners/omega2/arrival_bound.hpp"

using namespace objsearch;
using omega2::detail::ArrivalBound;
using testing::check_plan;
using testing::rel_equal;

namespace {

/// Points in the plane: their distances obey the triangle inequality.
std::vector<std::vector<double>> random_metric(SplitMix64& rng, int K) {
  std::vector<double> x(K), y(K);
  for (int k = 0; k < K; ++k) x[k] = rng.uniform(0, 10), y[k] = rng.uniform(0, 10);
  std::vector<std::vector<double>> d(K, std::vector<double>(K));
  for (int a = 0; a < K; ++a)
    for (int b = 0; b < K; ++b) d[a][b] = std::hypot(x[a] - x[b], y[a] - y[b]);
  return d;
}

/// Many containers of few objects: the arrival bound's assignment has
/// room to matter, and the space is small enough to walk.
Problem many_containers(std::uint64_t seed) {
  generators::MultiContainerOptions o;
  o.num_containers = 4 + static_cast<int>(seed % 3);
  o.num_objects = o.num_containers + static_cast<int>(seed % 3);
  o.num_viewpoints = static_cast<int>(seed % 3);
  o.rooms_x = 3;
  if (seed % 2) o.container_weights = {6.0, 3.0, 1.0, 0.5};
  return generators::multi_container(seed, o);
}

}  // namespace

TEST_CASE("the first-arrival bound is the best order of first arrivals, above direct travel", "[omega2][arrival]") {
  SplitMix64 rng(11);
  int above_direct = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int K = 3 + trial % 6;  // key-places; node i is key-place i + 1 (0 is a viewpoint)
    const auto d = random_metric(rng, K);
    std::vector<int> nodes;
    for (int k = 1; k < K; ++k) nodes.push_back(k);
    ArrivalBound a;
    a.build(K, d, nodes);
    std::vector<double> w(nodes.size());
    for (double& x : w) x = rng.chance(0.2) ? 0.0 : rng.uniform(0, 5);
    const int at = static_cast<int>(rng.below(K));
    const double bound = a.value(at, w.data());
    REQUIRE(bound == a.solve(at, w.data()));  // the cache returns what it stored
    REQUIRE(a.value(at, w.data()) == bound);
    // Brute force: every order of the pending nodes, the weighted arrival times.
    std::vector<int> pending;
    double direct = 0;
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (w[i] > 0 && nodes[i] != at) pending.push_back(static_cast<int>(i)), direct += w[i] * d[at][nodes[i]];
    std::sort(pending.begin(), pending.end());
    double best = pending.empty() ? 0.0 : INFINITY;
    if (!pending.empty()) do {
        double t = 0, s = 0;
        int here = at;
        for (int i : pending) {
          t += d[here][nodes[i]];
          here = nodes[i];
          s += w[i] * t;
        }
        best = std::min(best, s);
      } while (std::next_permutation(pending.begin(), pending.end()));
    INFO("trial " << trial);
    REQUIRE(bound == Approx(best).epsilon(1e-12).margin(1e-12));
    REQUIRE(bound >= direct * (1 - 1e-12) - 1e-12);
    above_direct += bound > direct * (1 + 1e-9);
  }
  CHECK(above_direct > 50);  // it is tighter than direct travel, often
}

TEST_CASE("with the first-arrival bound, many containers: admissible, consistent, optimal", "[omega2][arrival]") {
  long long states = 0, edges = 0;
  int tighter = 0;
  for (std::uint64_t seed = 0; seed < 60; ++seed) {
    Problem p = many_containers(seed);
    INFO(p.name);
    REQUIRE(omega2::check_assumptions(compile(p)).hold());
    for (bool blocks : {true, false}) {
      omega2::HierarchicalOptions s;
      s.whole_blocks = blocks;
      const testing::HeuristicWalk walk = testing::check_heuristic_everywhere(p, s);
      states += walk.states;
      edges += walk.edges;
    }
    // Agreement: the proof with every container by object equals exact and flat-astar.
    Plan e = objsearch::plan(p, "exact");
    Plan f = objsearch::plan(p, "flat-astar");
    Plan a = objsearch::plan(p, "omega2-astar", {{"exact_containers", std::string("all")}});
    Plan d = objsearch::plan(p, "omega2-astar");
    Plan old = objsearch::plan(p, "omega2-astar", {{"arrival_bound", 0.0}});
    check_plan(p, a);
    check_plan(p, d);
    REQUIRE(e.status == Status::optimal);
    REQUIRE(a.status == Status::optimal);
    REQUIRE(rel_equal(f.cost, e.cost));
    REQUIRE(rel_equal(a.cost, e.cost));
    REQUIRE(rel_equal(d.cost, old.cost));  // the same optimum of the hierarchy as without the bound
    REQUIRE(d.stats.counters.at("start_bound") >= old.stats.counters.at("start_bound") * (1 - 1e-12));
    tighter += d.stats.counters.at("start_bound") > old.stats.counters.at("start_bound") * (1 + 1e-9);
  }
  WARN("first-arrival bound: " << states << " states, " << edges << " edges checked; start bound tighter on "
                               << tighter << " of 60");
  CHECK(tighter > 10);
}
