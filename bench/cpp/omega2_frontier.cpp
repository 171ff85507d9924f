// Where omega2-astar's expansions go on a generated Omega^2 domain
// (docs/benchmarks.md, "The pattern bound ..."): a plain A* over the
// planner's own internal domain (cpp/planners/omega2/domain.hpp) for a
// number of expansions, then the f it reached (over a reference cost, e.g.
// the best plan known), how many distinct (key-place, container progress)
// pairs the expanded states have, and how many expanded states another
// expanded state dominates (same key-place and progress, a superset of
// key-places done, g no higher).
//
//   omega2_frontier DOMAIN SEED EXPANSIONS REFERENCE [PATTERN_LOG2]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <queue>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "objsearch/generators/multi_container.hpp"
#include "objsearch/problem/compiled.hpp"
#include "planners/omega2/domain.hpp"

using namespace objsearch;
using namespace objsearch::omega2;
using namespace objsearch::omega2::detail;

int main(int argc, char** argv) {
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s DOMAIN SEED EXPANSIONS REFERENCE [PATTERN_LOG2]\n", argv[0]);
    return 2;
  }
  const std::string domain = argv[1];
  const int seed = std::atoi(argv[2]);
  const long long max_expansions = std::atoll(argv[3]);
  const double reference = std::atof(argv[4]);
  const int pattern = argc > 5 ? std::atoi(argv[5]) : HierarchyBounds::kDefaultPatternLog2;
  const Problem p = generators::multi_container(seed, generators::omega2_domain_options(domain));
  const CompiledProblem cp = compile(p);
  if (!check_assumptions(cp).hold()) return 1;
  const HierarchicalOptions o;
  const Hierarchy h = build_hierarchy(cp, o.intra, Termination{}, o.exact_containers);
  const auto t0 = std::chrono::steady_clock::now();
  const HierarchyBounds b(h, NavBound::tight, o.max_tour_keyplaces, nullptr, true, pattern);
  const HierarchicalDomain d(b, true, true);
  struct Hash {
    const HierarchicalDomain* d;
    std::size_t operator()(const HState& s) const { return d->hash(s); }
  };
  std::unordered_map<HState, std::pair<double, bool>, Hash> g(1024, Hash{&d});
  using Entry = std::tuple<double, double, HState>;  // f, g, state
  auto later = [](const Entry& x, const Entry& y) {
    return std::get<0>(x) > std::get<0>(y) || (std::get<0>(x) == std::get<0>(y) && std::get<1>(x) < std::get<1>(y));
  };
  std::priority_queue<Entry, std::vector<Entry>, decltype(later)> open(later);
  const HState s0 = d.start();
  const double h0 = d.heuristic(s0);
  g[s0] = {0.0, false};
  open.push({h0, 0.0, s0});
  long long expanded = 0;
  double f_reached = h0, best = 1e300;
  std::map<std::vector<int>, std::vector<std::pair<std::uint64_t, double>>> by_key;
  while (!open.empty() && expanded < max_expansions) {
    auto [f, gs, s] = open.top();
    open.pop();
    auto& e = g[s];
    if (e.second || gs > e.first) continue;
    if (f >= best) break;
    e.second = true;
    if (d.is_goal(s)) continue;
    ++expanded;
    f_reached = f;
    std::vector<int> key{s.at};
    for (std::size_t c = 0; c < h.containers.size(); ++c) key.push_back(d.progress(s, c));
    by_key[key].push_back({s.done, gs});
    d.successors(s, [&](const HState& t, const HAction&, double cost) {
      const double gt = gs + cost;
      auto it = g.find(t);
      if (it != g.end() && !(gt < it->second.first)) return;
      if (d.is_goal(t)) {
        best = std::min(best, gt);
        g[t] = {gt, true};
        return;
      }
      g[t] = {gt, false};
      open.push({gt + d.heuristic(t), gt, t});
    });
  }
  long long dominated = 0;
  std::size_t largest = 0;
  for (const auto& [key, v] : by_key) {
    largest = std::max(largest, v.size());
    for (const auto& x : v)
      for (const auto& y : v)
        if (&x != &y && (y.first & x.first) == x.first && y.first != x.first && y.second <= x.second) {
          ++dominated;
          break;
        }
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s seed %d, pattern 2^%d (%d containers in the table): h(start)/reference %.4f; %lld expansions, "
              "f reached/reference %.4f%s; %zu distinct (key-place, progress) pairs, at most %zu done sets per pair; "
              "%lld expanded states dominated; %.1f s\n",
              domain.c_str(), seed, pattern, b.pattern().active() ? __builtin_popcount(b.pattern().mask()) : 0,
              h0 / reference, expanded, f_reached / reference, best < 1e300 ? " (finished)" : "", by_key.size(),
              largest, dominated, secs);
  return 0;
}
