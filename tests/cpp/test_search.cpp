// The search templates on a domain of their own (a weighted grid with
// obstacles), against Dijkstra written independently here.
#include <catch2/catch.hpp>
#include <atomic>
#include <cmath>
#include <memory>
#include <queue>
#include <vector>

#include "objsearch/generators/random_structured.hpp"
#include "objsearch/search/arastar.hpp"
#include "objsearch/search/astar.hpp"
#include "objsearch/search/descent.hpp"
#include "objsearch/search/growth_bytes.hpp"

using namespace objsearch;

namespace {

struct Grid {
  int w, h;
  std::vector<double> cost;  // cost of entering a cell; < 0 is a wall
  int goal;

  struct State {
    int cell;
    bool operator==(const State& o) const { return cell == o.cell; }
  };
  using Action = int;  // the cell entered

  State start() const { return {0}; }
  bool is_goal(const State& s) const { return s.cell == goal; }
  double heuristic(const State& s) const {
    // Manhattan distance times the cheapest step: admissible and consistent.
    return (std::abs(s.cell % w - goal % w) + std::abs(s.cell / w - goal / w)) * 1.0;
  }
  std::uint64_t hash(const State& s) const { return mix64(static_cast<std::uint64_t>(s.cell)); }
  template <class Emit>
  void successors(const State& s, Emit&& emit) const {
    const int x = s.cell % w, y = s.cell / w;
    const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      int nx = x + dx[k], ny = y + dy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      int c = ny * w + nx;
      if (cost[c] < 0) continue;
      emit(State{c}, c, cost[c]);
    }
  }
};

Grid make_grid(std::uint64_t seed, int w, int h) {
  generators::Rng rng(seed);
  Grid g{w, h, std::vector<double>(w * h), w * h - 1};
  for (double& c : g.cost) c = rng.chance(0.2) ? -1.0 : 1.0 + std::floor(rng.uniform(0, 9));
  g.cost[0] = 1.0;
  g.cost[g.goal] = 1.0;
  return g;
}

double dijkstra(const Grid& g) {
  std::vector<double> dist(g.cost.size(), INFINITY);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  dist[0] = 0;
  q.push({0.0, 0});
  while (!q.empty()) {
    auto [d, c] = q.top();
    q.pop();
    if (d > dist[c]) continue;
    g.successors(Grid::State{c}, [&](const Grid::State& t, int, double cost) {
      if (d + cost < dist[t.cell]) {
        dist[t.cell] = d + cost;
        q.push({dist[t.cell], t.cell});
      }
    });
  }
  return dist[g.goal];
}

double path_cost(const Grid& g, const std::vector<int>& actions) {
  double c = 0;
  for (int a : actions) c += g.cost[a];
  return c;
}

}  // namespace

TEST_CASE("A* and weighted A* match Dijkstra on random grids", "[search]") {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Grid g = make_grid(seed, 12 + seed % 9, 9 + seed % 7);
    double best = dijkstra(g);
    Termination term;
    auto r = astar(g, term);
    INFO("seed " << seed);
    if (std::isinf(best)) {
      CHECK_FALSE(r.solution.found);
      CHECK(r.stop == StopReason::none);
      continue;
    }
    REQUIRE(r.solution.found);
    CHECK(r.solution.cost == Approx(best));
    CHECK(path_cost(g, r.solution.actions) == Approx(best));
    CHECK(r.solution.bound == 1.0);
    for (double w : {1.5, 3.0}) {
      auto rw = astar(g, term, w);
      REQUIRE(rw.solution.found);
      CHECK(rw.solution.cost <= w * best + 1e-9);
      CHECK(rw.solution.cost >= best - 1e-9);
      CHECK(rw.solution.lower_bound <= best + 1e-9);
      CHECK(path_cost(g, rw.solution.actions) == Approx(rw.solution.cost));
    }
  }
}

namespace {

/// The grid with a lazy heuristic: the cheap bound a third of Manhattan's
/// (so that many states go back to OPEN with their full key).
struct LazyGrid : Grid {
  bool lazy = true;
  bool lazy_heuristic() const { return lazy; }
  double cheap_heuristic(const State& s) const { return heuristic(s) / 3.0; }
};

}  // namespace

TEST_CASE("lazy evaluation: the same optimum and expansions as A* with the full heuristic, fewer full evaluations",
          "[search]") {
  long long full_eager = 0, full_lazy = 0;
  int same_expansions = 0, solved = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    LazyGrid g{make_grid(seed, 12 + seed % 9, 9 + seed % 7)};
    const double best = dijkstra(g);
    if (std::isinf(best)) continue;
    INFO("seed " << seed);
    ++solved;
    Termination term;
    const auto lazy = astar(g, term);
    g.lazy = false;
    const auto eager = astar(g, term);
    REQUIRE(lazy.solution.found);
    CHECK(lazy.solution.cost == Approx(best));
    CHECK(path_cost(g, lazy.solution.actions) == Approx(best));
    CHECK(lazy.solution.bound == 1.0);
    CHECK(eager.stats.completed == 0);
    CHECK(lazy.stats.completed <= lazy.stats.evaluated);
    same_expansions += lazy.stats.expanded == eager.stats.expanded;
    full_eager += eager.stats.evaluated;
    full_lazy += lazy.stats.completed;
    // Stopped early: the lower bound still bounds the optimum.
    Termination few;
    few.max_expansions = 5;
    g.lazy = true;
    const auto stopped = astar(g, few);
    CHECK(stopped.solution.lower_bound <= best + 1e-9);
    for (double w : {1.5, 3.0}) {
      const auto rw = astar(g, term, w);
      REQUIRE(rw.solution.found);
      CHECK(rw.solution.cost <= w * best + 1e-9);
      CHECK(rw.solution.lower_bound <= best + 1e-9);
    }
  }
  WARN("lazy evaluation on " << solved << " grids: the same expansions on " << same_expansions << "; full evaluations "
                             << full_lazy << " against " << full_eager);
  CHECK(full_lazy < full_eager);
  CHECK(same_expansions * 10 >= solved * 9);  // A*'s search with the full heuristic, not the cheap one's
}

TEST_CASE("ARA*: costs never rise, bounds hold, epsilon 1 is optimal", "[search][arastar]") {
  int improvements = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Grid g = make_grid(seed, 20, 15);
    double best = dijkstra(g);
    if (std::isinf(best)) continue;
    std::vector<AraStarIteration<int>> its;
    Termination term;
    auto r = arastar(g, AraStarOptions{3.0, 0.5}, term, [&](const AraStarIteration<int>& it) { its.push_back(it); });
    INFO("seed " << seed);
    REQUIRE(!its.empty());
    for (std::size_t i = 0; i < its.size(); ++i) {
      CHECK(its[i].cost <= its[i].bound * best + 1e-9);
      CHECK(its[i].lower_bound <= best + 1e-9);
      CHECK(path_cost(g, its[i].actions) == Approx(its[i].cost));
      if (i > 0) {
        CHECK(its[i].cost <= its[i - 1].cost + 1e-12);
        CHECK(its[i].epsilon < its[i - 1].epsilon);
      }
    }
    improvements += static_cast<int>(its.size());
    CHECK(its.back().epsilon == 1.0);
    CHECK(its.back().cost == Approx(best));
    CHECK(r.solution.cost == Approx(best));
    CHECK(r.solution.bound == 1.0);
  }
  CHECK(improvements > 200);  // some runs improve more than once
}

TEST_CASE("an upper bound from elsewhere: only cheaper solutions, and the lower bound stays valid", "[search]") {
  int pruned_to_nothing = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Grid g = make_grid(seed, 14 + seed % 7, 10 + seed % 5);
    const double best = dijkstra(g);
    if (std::isinf(best)) continue;
    INFO("seed " << seed);
    Termination term;
    // Just above the optimum (costs are integers): A* still finds it.
    auto above = astar(g, term, 1.0, best + 0.5);
    REQUIRE(above.solution.found);
    CHECK(above.solution.cost == Approx(best));
    CHECK(path_cost(g, above.solution.actions) == Approx(best));
    // At the optimum: nothing cheaper exists; A*'s lower bound proves it,
    // weighted A*'s is within its weight (its least key is not below U).
    for (double w : {1.0, 2.0}) {
      auto at = astar(g, term, w, best);
      CHECK_FALSE(at.solution.found);
      CHECK(at.stop == StopReason::none);
      if (w == 1.0) CHECK(at.solution.lower_bound == Approx(best));
      CHECK(at.solution.lower_bound <= best + 1e-9);
      CHECK(at.solution.lower_bound * w >= best - 1e-9);
      pruned_to_nothing += at.stats.expanded < above.stats.expanded;
    }
    // Below it (a wrong "incumbent"): nothing found, the bound not above it.
    auto below = astar(g, term, 1.0, best * 0.8);
    CHECK_FALSE(below.solution.found);
    CHECK(below.solution.lower_bound <= best * 0.8 + 1e-9);
  }
  CHECK(pruned_to_nothing > 100);  // pruning with g + h >= U saves expansions
}

TEST_CASE("descend and pilot: paths whose cost is their edges', the pilot never dearer", "[search]") {
  int found = 0, improved = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Grid g = make_grid(seed, 20, 15);
    const double best = dijkstra(g);
    if (std::isinf(best)) continue;
    INFO("seed " << seed);
    Termination term;
    auto d = descend(g, term);
    if (!d.solution.found) continue;  // a greedy walk may corner itself
    ++found;
    CHECK(path_cost(g, d.solution.actions) == Approx(d.solution.cost));
    CHECK(d.solution.cost >= best - 1e-9);
    std::vector<double> seen;
    auto score = [&](const Grid::State&, const Grid::State& t, double edge) { return edge + g.heuristic(t); };
    auto p = pilot(g, term, score, [&](const SearchSolution<int>& s) { seen.push_back(s.cost); });
    REQUIRE(p.solution.found);
    CHECK(path_cost(g, p.solution.actions) == Approx(p.solution.cost));
    CHECK(p.solution.cost >= best - 1e-9);
    CHECK(p.solution.cost <= d.solution.cost + 1e-9);
    REQUIRE(!seen.empty());
    CHECK(seen.front() == Approx(d.solution.cost));  // descend's own, reported first
    for (std::size_t i = 1; i < seen.size(); ++i) CHECK(seen[i] < seen[i - 1]);
    CHECK(seen.back() == Approx(p.solution.cost));
    improved += p.solution.cost < d.solution.cost - 1e-9;
    // A* pruning with the pilot's cost still finds the optimum when cheaper.
    auto a = astar(g, term, 1.0, p.solution.cost);
    if (best < p.solution.cost - 1e-9) {
      REQUIRE(a.solution.found);
      CHECK(a.solution.cost == Approx(best));
    } else {
      CHECK_FALSE(a.solution.found);
    }
  }
  CHECK(found > 20);
  CHECK(improved > 3);  // the pilot does beat the descent on some grids
}

TEST_CASE("termination: expansions, memory and the cancel flag stop the search", "[search]") {
  Grid g = make_grid(7, 60, 60);
  REQUIRE_FALSE(std::isinf(dijkstra(g)));
  {
    Termination t;
    t.max_expansions = 10;
    auto r = astar(g, t);
    CHECK(r.stop == StopReason::expansions);
    CHECK(r.stats.expanded == 10);
  }
  {
    Termination t;
    t.memory_limit_bytes = 1;
    CHECK(astar(g, t).stop == StopReason::memory);
  }
  {
    // Stopped before a growth passes the limit, not after: the count at
    // the stop is within it (the check once counted only what was there).
    Termination t;
    t.memory_limit_bytes = 300'000;
    t.restart();
    auto r = astar(g, t);
    CHECK(r.stop == StopReason::memory);
#if !defined(__SANITIZE_ADDRESS__)
    // Not too early either. Under AddressSanitizer the process grows several
    // times what it holds (redzones, shadow, quarantine), and the resident
    // set's reading rightly stops the search sooner.
    CHECK(r.stats.memory_bytes > 100'000);
#endif
    CHECK(r.stats.memory_bytes <= t.memory_limit_bytes);
  }
  {
    std::atomic<bool> cancel{true};
    Termination t;
    t.cancel = &cancel;
    CHECK(astar(g, t).stop == StopReason::cancelled);
  }
  {
    Termination t;
    t.time_limit_s = 0.0;
    CHECK(astar(g, t).stop == StopReason::time);
  }
}

TEST_CASE("termination: memory the search does not count stops it too", "[search]") {
  constexpr std::size_t MiB = std::size_t{1} << 20;
  Termination t;
  t.memory_limit_bytes = 32 * MiB;
  t.restart();
  CHECK(t.check_now() == StopReason::none);
  {
    std::vector<char> held(64 * MiB, 1);  // touched: resident and in use
    CHECK(t.memory_growth() >= 64 * MiB);
    CHECK(t.check_now() == StopReason::memory);
    // A search counting nothing of it is stopped at its next read (every 256 checks).
    StopReason r = StopReason::none;
    int calls = 0;
    while (r == StopReason::none && calls < 1000) r = t.check(++calls, 0);
    CHECK(r == StopReason::memory);
    CHECK(calls <= 256);
  }
  // Small blocks the heap hands out count while held and not after.
  const std::size_t before = heap_in_use_bytes();
  {
    std::vector<std::unique_ptr<char[]>> blocks;
    for (int i = 0; i < 100'000; ++i) blocks.emplace_back(new char[100]);
    CHECK(heap_in_use_bytes() >= before + 100'000 * 100);
  }
  CHECK(heap_in_use_bytes() < before + 100'000 * 100);
}

TEST_CASE("vector_growth_bytes: the copy of a vector about to grow, nothing otherwise", "[search]") {
  std::vector<double> v;
  v.reserve(16);
  v.resize(10);  // 10 + 16/8 < 16
  CHECK(detail::vector_growth_bytes(v) == 0);
  v.resize(14);  // 14 + 2 >= 16
  CHECK(detail::vector_growth_bytes(v) == 16 * sizeof(double));
}

#include "planners/tour_bound.hpp"

namespace {

/// K key-places on a line one second apart, one group of weight 1 at each.
struct LineTour {
  int K;
  std::vector<std::vector<double>> travel;
  std::vector<search_bounds::TourGroup> groups;
  explicit LineTour(int k) : K(k), travel(k, std::vector<double>(k)) {
    for (int a = 0; a < K; ++a)
      for (int b = 0; b < K; ++b) travel[a][b] = std::abs(a - b);
    for (int i = 0; i < K; ++i) groups.push_back({std::uint64_t{1} << i, 1.0});
  }
};

}  // namespace

TEST_CASE("a tour table stopped while it is built is left out, not used half-built", "[search]") {
  // 18 key-places on a line, one group each: a 2^18 x 18 table (38 MB).
  const LineTour line(18);
  const int K = line.K;
  const auto& travel = line.travel;
  const auto& groups = line.groups;
  const std::uint64_t all = (std::uint64_t{1} << K) - 1;
  search_bounds::TourBound built;
  REQUIRE(built.build(K, travel, groups, all, 20));
  REQUIRE(built.active());
  // From 0 with 0 done: walk 1, 2, ..., 17, one second each, with 17, 16,
  // ..., 1 groups unrevealed on the way: 17 + 16 + ... + 1.
  CHECK(built.value(0, 1) == Approx(153.0));
  // A memory limit the table's own cost array passes once it is allocated:
  // the check before that passes, one inside the loop does not.
  Termination t;
  t.memory_limit_bytes = 20u << 20;
  t.restart();
  search_bounds::TourBound stopped;
  CHECK_FALSE(stopped.build(K, travel, groups, all, 20, &t));
  CHECK_FALSE(stopped.active());
  for (std::size_t g = 0; g < groups.size(); ++g) CHECK_FALSE(stopped.covers(g));
  for (int k = 0; k < K; ++k) CHECK(stopped.bit(k) == -1);
}

TEST_CASE("a tour table filled by two threads is the one-thread table, and stops as it does", "[search][parallel]") {
  long long compared = 0;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    generators::Rng rng(seed);
    const int K = seed < 24 ? 3 + static_cast<int>(seed % 12) : 17;  // the last ones large enough to race
    // Points in the plane: Euclidean travel obeys the triangle inequality.
    std::vector<double> x(K), y(K);
    for (int k = 0; k < K; ++k) x[k] = rng.uniform(0, 10), y[k] = rng.uniform(0, 10);
    std::vector<std::vector<double>> travel(K, std::vector<double>(K));
    for (int a = 0; a < K; ++a)
      for (int b = 0; b < K; ++b) travel[a][b] = std::hypot(x[a] - x[b], y[a] - y[b]);
    std::vector<search_bounds::TourGroup> groups;
    for (int g = 0; g < K + 2; ++g) {
      std::uint64_t kp = std::uint64_t{1} << static_cast<int>(rng.uniform(0, K - 1e-9));
      if (rng.chance(0.3)) kp |= std::uint64_t{1} << static_cast<int>(rng.uniform(0, K - 1e-9));
      groups.push_back({kp, rng.uniform(0.1, 3.0)});
    }
    const std::uint64_t all = (std::uint64_t{1} << K) - 1;
    search_bounds::TourBound one, two;
    REQUIRE(one.build(K, travel, groups, all, 20));
    REQUIRE(two.build(K, travel, groups, all, 20, nullptr, 2));
    for (int at = 0; at < K; ++at)
      for (std::uint64_t done = 0; done <= all; done += 1 + (all >> 6)) {
        INFO("seed " << seed << " at " << at << " done " << done);
        REQUIRE(two.value(at, done | (std::uint64_t{1} << at)) == one.value(at, done | (std::uint64_t{1} << at)));
        ++compared;
      }
  }
  CHECK(compared > 1000);
  // Stopped while two threads fill it: left out, as on one thread.
  const LineTour on_line(18);
  const int K = on_line.K;
  const auto& travel = on_line.travel;
  const auto& groups = on_line.groups;
  Termination t;
  t.memory_limit_bytes = 20u << 20;
  t.restart();
  search_bounds::TourBound stopped;
  CHECK_FALSE(stopped.build(K, travel, groups, (std::uint64_t{1} << K) - 1, 20, &t, 2));
  CHECK_FALSE(stopped.active());
  search_bounds::TourBound line;
  REQUIRE(line.build(K, travel, groups, (std::uint64_t{1} << K) - 1, 20, nullptr, 2));
  CHECK(line.value(0, 1) == Approx(153.0));
}

TEST_CASE("a tour table over too many key-places keeps those carrying the most weight", "[search]") {
  // Key-places 0-4; groups: {0} 1.0, {1} 0.2, {2, 3} 1.0 (0.5 each), {4} 0.6.
  // Shares: 0 -> 1.0, 1 -> 0.2, 2 -> 0.5, 3 -> 0.5, 4 -> 0.6.
  const std::vector<search_bounds::TourGroup> groups = {{1, 1.0}, {2, 0.2}, {4 | 8, 1.0}, {16, 0.6}};
  CHECK(search_bounds::choose_keyplaces(5, groups, 31, 5) == 31);           // all fit
  CHECK(search_bounds::choose_keyplaces(5, groups, 31, 2) == (1u | 16u));   // 0 and 4
  CHECK(search_bounds::choose_keyplaces(5, groups, 31, 4) == (31u & ~2u));  // all but 1
  // Only groups inside `allowed` count: without 4, key-places 0 and 2.
  CHECK(search_bounds::choose_keyplaces(5, groups, 15, 2) == (1u | 4u));
}

namespace {

/// The grid for A*'s parallel rounds: which search slot (worker_slot.hpp)
/// evaluated each bound is counted, and `wobble` makes the bound
/// admissible but inconsistent (Manhattan times a factor in [0.2, 1] that
/// depends on the cell), so that a state expanded in a round before
/// another's successors give it a smaller g must be reopened.
struct ParallelGrid : LazyGrid {
  bool wobble = false;
  mutable std::atomic<long long> by_slot[kSearchSlots] = {};
  mutable std::atomic<int> prepared{0};
  void prepare_parallel_heuristic() const { ++prepared; }
  double heuristic(const State& s) const {
    ++by_slot[search_slot];
    const double f = wobble ? 0.2 + 0.8 * static_cast<double>(mix64(s.cell) % 1000) / 999.0 : 1.0;
    return Grid::heuristic(s) * f;
  }
  double cheap_heuristic(const State& s) const { return heuristic(s) / 3.0; }
};

}  // namespace

TEST_CASE("parallel rounds: Dijkstra's optimum on random grids, the bound evaluated on both threads, the same run twice",
          "[search][parallel]") {
  long long rounds = 0, on_worker = 0, reopened = 0;
  int solved = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    for (int variant = 0; variant < 3; ++variant) {
      ParallelGrid g;
      static_cast<Grid&>(g) = make_grid(seed, 12 + seed % 9, 9 + seed % 7);
      g.lazy = variant != 1;
      g.wobble = variant == 2;
      const double best = dijkstra(g);
      INFO("seed " << seed << " variant " << variant);
      Termination term;
      BestFirstSearch<ParallelGrid> search(g, term);
      search.set_threads(2, 0);
      REQUIRE(search.improve(1.0, true) == StopReason::none);
      const auto sol = search.solution();
      const SearchStats stats = search.stats();
      if (std::isinf(best)) {
        CHECK_FALSE(sol.found);
        continue;
      }
      ++solved;
      REQUIRE(sol.found);
      CHECK(sol.cost == Approx(best));
      CHECK(path_cost(g, sol.actions) == Approx(sol.cost));
      CHECK(sol.lower_bound <= best + 1e-9);
      rounds += stats.rounds;
      reopened += stats.reopened;
      on_worker += g.by_slot[1];
      CHECK(g.prepared <= 1);
      // The rounds do not depend on the threads' timing: the same run again.
      ParallelGrid again;
      static_cast<Grid&>(again) = static_cast<const Grid&>(g);
      again.lazy = g.lazy;
      again.wobble = g.wobble;
      BestFirstSearch<ParallelGrid> second(again, term);
      second.set_threads(2, 0);
      second.improve(1.0, true);
      CHECK(second.stats().expanded == stats.expanded);
      CHECK(second.stats().generated == stats.generated);
      CHECK(second.solution().actions == sol.actions);
    }
  }
  WARN("parallel rounds on " << solved << " grid searches: " << rounds << " rounds, " << on_worker
                             << " bounds evaluated on the worker, " << reopened << " states reopened");
  CHECK(rounds > 0);
  CHECK(on_worker > 0);
  CHECK(reopened > 0);  // the inconsistent bound's case happens
}

TEST_CASE("parallel rounds: stopped early, the lower bound holds; one thread or weighted, no rounds", "[search][parallel]") {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    ParallelGrid g;
    static_cast<Grid&>(g) = make_grid(seed, 20, 15);
    const double best = dijkstra(g);
    if (std::isinf(best)) continue;
    INFO("seed " << seed);
    Termination few;
    few.max_expansions = 7;
    BestFirstSearch<ParallelGrid> stopped(g, few);
    stopped.set_threads(2, 0);
    CHECK(stopped.improve(1.0, true) == StopReason::expansions);
    CHECK(stopped.solution().lower_bound <= best + 1e-9);
    CHECK(stopped.stats().expanded <= 8);
    Termination term;
    BestFirstSearch<ParallelGrid> one(g, term);
    one.set_threads(1, 0);
    one.improve(1.0, true);
    CHECK(one.stats().rounds == 0);
    CHECK(one.solution().cost == Approx(best));
    BestFirstSearch<ParallelGrid> weighted(g, term);
    weighted.set_threads(2, 0);
    weighted.improve(2.0, true);
    CHECK(weighted.stats().rounds == 0);
    CHECK(weighted.solution().cost <= 2 * best + 1e-9);
    // A Domain without prepare_parallel_heuristic() never runs rounds.
    BestFirstSearch<LazyGrid> plain(g, term);
    plain.set_threads(2, 0);
    plain.improve(1.0, true);
    CHECK(plain.stats().rounds == 0);
  }
}
