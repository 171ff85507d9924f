// The A* heuristics against an independent brute force: admissible at every
// reachable state (h <= exact cost-to-go) and consistent along every edge.
#include <catch2/catch.hpp>
#include <algorithm>
#include <limits>
#include <vector>

#include "objsearch/objsearch.hpp"

using namespace objsearch;

namespace {

/// Brute force straight from the cells: cost-to-go of every removed set.
struct BruteForce {
  const Problem& p;
  std::vector<double> memo;
  explicit BruteForce(const Problem& problem) : p(problem), memo(std::size_t{1} << problem.objects.size(), -1.0) {}

  double unrevealed(unsigned removed) const {
    double w = 0.0;
    for (const Cell& c : p.cells) {
      bool seen = std::any_of(c.views.begin(), c.views.end(), [&](const View& v) {
        return std::all_of(v.occluders.begin(), v.occluders.end(), [&](int o) { return removed >> o & 1; });
      });
      if (!seen) w += c.weight;
    }
    return w;
  }
  double pick_time(int o, unsigned removed) const {
    double best = -1;
    for (const Grasp& g : p.objects[o].grasps)
      if (std::all_of(g.blocked_by.begin(), g.blocked_by.end(), [&](int b) { return removed >> b & 1; }))
        if (best < 0 || g.time < best) best = g.time;
    return best;
  }
  double cost_to_go(unsigned removed) {
    if (memo[removed] >= 0) return memo[removed];
    double w = unrevealed(removed);
    double best = 0.0;
    if (w > 1e-12) {
      best = std::numeric_limits<double>::infinity();
      for (int o = 0; o < static_cast<int>(p.objects.size()); ++o) {
        if (removed >> o & 1) continue;
        double t = pick_time(o, removed);
        if (t >= 0) best = std::min(best, w * t + cost_to_go(removed | 1u << o));
      }
    }
    return memo[removed] = best;
  }
};

}  // namespace

TEST_CASE("heuristics are admissible and consistent at every reachable state", "[heuristic]") {
  int states = 0, edges = 0;
  double tightness_smith = 0.0, tightness_dogar = 0.0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    const int n = 2 + static_cast<int>(seed % 9);
    Problem p;
    if (seed % 2) {
      generators::RandomStructuredOptions o;
      o.num_objects = n;
      o.connected = seed % 3 == 0;
      o.p_grasps = 0.3;
      o.p_multiview = 0.2;
      p = generators::random_structured(seed, o);
    } else {
      generators::TabletopOptions o;
      o.num_objects = n;
      p = generators::tabletop(seed, o);
    }
    INFO(p.name);
    BruteForce bf(p);
    dogar::SubProblem sub = dogar::whole_problem(compile(p), "test");
    // Reachable states: every removed set some legal sequence of picks makes.
    std::vector<char> reachable(std::size_t{1} << n, 0);
    reachable[0] = 1;
    for (unsigned s = 0; s < reachable.size(); ++s) {
      if (!reachable[s]) continue;
      if (bf.unrevealed(s) <= 1e-12) continue;  // a goal: the search stops there
      ++states;
      for (auto kind : {dogar::Heuristic::smith, dogar::Heuristic::dogar}) {
        double h = dogar::heuristic_value(sub, kind, s), hstar = bf.cost_to_go(s);
        REQUIRE(h <= hstar * (1 + 1e-9) + 1e-9);
        (kind == dogar::Heuristic::smith ? tightness_smith : tightness_dogar) += hstar > 0 ? h / hstar : 1.0;
      }
      for (int o = 0; o < n; ++o) {
        if (s >> o & 1) continue;
        double t = bf.pick_time(o, s);
        if (t < 0) continue;
        unsigned next = s | 1u << o;
        reachable[next] = 1;
        ++edges;
        double cost = bf.unrevealed(s) * t;
        for (auto kind : {dogar::Heuristic::smith, dogar::Heuristic::dogar}) {
          double hs = dogar::heuristic_value(sub, kind, s), hn = dogar::heuristic_value(sub, kind, next);
          REQUIRE(hs <= cost + hn + 1e-9 * (1 + hs));
        }
      }
    }
  }
  WARN("heuristic check: " << states << " states, " << edges << " edges; mean h/h* smith "
                           << tightness_smith / states << ", dogar " << tightness_dogar / states);
  CHECK(tightness_smith > tightness_dogar);
}
