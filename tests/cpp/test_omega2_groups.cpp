// Omega^2 with container groups: a container over several key-places (its
// objects picked from any of them, its cells seen from one or two of them
// behind different objects, blocking across them), planned in the
// hierarchy object by object, against exact and flat-astar.
#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>

#include "objsearch/objsearch.hpp"
#include "omega2_probe.hpp"
#include "plan_checks.hpp"

using namespace objsearch;

using testing::check_plan;
using testing::rel_equal;

namespace {

/// c0 split over 2 or 3 key-places, a second container (plain) on odd
/// seeds, up to 2 viewpoints; small enough for exact.
generators::MultiContainerOptions split_options(std::uint64_t seed) {
  generators::MultiContainerOptions o;
  o.num_containers = 1 + static_cast<int>(seed % 2);
  o.num_objects = std::min(7, o.num_containers + 2 + static_cast<int>(seed % 5));
  o.num_viewpoints = static_cast<int>(seed / 2 % 3);
  o.split_keyplaces = 2 + static_cast<int>(seed / 3 % 2);
  return o;
}

Problem split_problem(std::uint64_t seed) { return generators::multi_container(seed, split_options(seed)); }

/// split_problem with some of c0's cells also seen openly from another of
/// its key-places: cells both open and occluded, inside the group.
Problem mixed_problem(std::uint64_t seed) {
  generators::MultiContainerOptions o = split_options(seed);
  o.split_open_views = 0.4;
  return generators::multi_container(seed, o);
}

bool has_mixed_cell(const omega2::Assumptions& a) {
  return a.grouped_summary().find("cell open from one container, occluded from another") != std::string::npos;
}

int multi_keyplace_containers(const Problem& p) {
  int n = 0;
  for (const omega2::ContainerPlan& c : omega2::build_hierarchy(compile(p), {}, Termination{}).containers)
    n += c.multi_keyplace();
  return n;
}

/// With every container object by object the search is a proof, and the
/// plain search (no blocks, no stay dominance, the paper's h_nav) agrees:
/// both at exact's cost `optimum`.
void check_exhaustive_and_plain(const Problem& p, double optimum) {
  Plan all = objsearch::plan(p, "omega2-astar", {{"exact_containers", std::string("all")}});
  check_plan(p, all);
  REQUIRE(all.status == Status::optimal);
  REQUIRE(rel_equal(all.cost, optimum));
  omega2::HierarchicalOptions plain;
  plain.whole_blocks = false;
  plain.stay_dominance = false;
  plain.nav = omega2::NavBound::paper;
  REQUIRE(rel_equal(omega2::hierarchical_plan(compile(p), plain, {}).cost, optimum));
}

/// The heuristic walk in four settings (tight and paper bounds, tour tables
/// capped at 2 key-places, every container object by object: then the
/// space holds every plan and its optimum is exact's), states and edges
/// added up.
void walk_four_settings(const Problem& p, long long& states, long long& edges) {
  const double optimum = objsearch::plan(p, "exact").cost;
  for (int variant = 0; variant < 4; ++variant) {
    omega2::HierarchicalOptions s;
    s.nav = variant == 1 ? omega2::NavBound::paper : omega2::NavBound::tight;
    if (variant == 2) s.max_tour_keyplaces = 2;
    if (variant == 3) s.exact_containers = omega2::ExactContainers::all;
    const testing::HeuristicWalk walk = testing::check_heuristic_everywhere(p, s);
    states += walk.states;
    edges += walk.edges;
    if (variant == 3) REQUIRE(rel_equal(walk.optimum, optimum));
  }
}

double seconds_of(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

TEST_CASE("container groups over several key-places: Omega^2 plans them, equal to exact and flat-astar",
          "[omega2][groups][agreement]") {
  int total = 0, grouped = 0;
  long long omega2_expanded = 0, flat_expanded = 0;
  double rounds = 0;
  double omega2_s = 0, flat_s = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    Problem p = split_problem(seed);
    INFO(p.name);
    const omega2::Assumptions a = omega2::check_assumptions(compile(p));
    REQUIRE(a.hold());  // nothing the groups do not handle
    ++total;
    if (a.independent()) continue;  // every object and cell of c0 drew the same key-place
    ++grouped;
    CHECK(multi_keyplace_containers(p) == 1);
    Plan e = objsearch::plan(p, "exact");
    REQUIRE(e.status == Status::optimal);
    Plan f, w;
    flat_s += seconds_of([&] { f = objsearch::plan(p, "flat-astar"); });
    omega2_s += seconds_of([&] { w = objsearch::plan(p, "omega2-astar"); });
    check_plan(p, f);
    check_plan(p, w);
    REQUIRE(rel_equal(f.cost, e.cost));
    REQUIRE(w.fallback.empty());
    REQUIRE(rel_equal(w.cost, e.cost));
    flat_expanded += f.stats.expanded;
    omega2_expanded += w.stats.expanded;
    Plan ara = objsearch::plan(p, "omega2-arastar");
    check_plan(p, ara);
    REQUIRE(ara.fallback.empty());
    REQUIRE(rel_equal(ara.cost, e.cost));
    check_exhaustive_and_plain(p, e.cost);  // proven optimal with exact_containers=all
    // A*'s parallel rounds from the first expansion: the same cost.
    Plan parallel = objsearch::plan(p, "omega2-astar", {{"search_threads", 2.0}, {"parallel_after", 0.0}});
    check_plan(p, parallel);
    REQUIRE(rel_equal(parallel.cost, e.cost));
    rounds += parallel.stats.counters.at("parallel_rounds");
    // Dogar's baselines still need one key-place per container, and say why.
    CHECK_THROWS_WITH(objsearch::plan(p, "dogar-greedy"), Catch::Matchers::Contains("needs independent containers"));
  }
  WARN("container groups: " << grouped << " of " << total << " problems with a group over several key-places; "
                            << "omega2-astar equal to exact and flat-astar on all, proven optimal (exact_containers=all) on "
                            << grouped << "; expansions omega2-astar " << omega2_expanded << " (" << omega2_s
                            << " s) vs flat-astar " << flat_expanded << " (" << flat_s << " s); parallel rounds "
                            << rounds);
  CHECK(grouped >= 250);
  CHECK(rounds > 0);
}

TEST_CASE("container groups: the hierarchical heuristic is admissible and consistent at every reachable state",
          "[omega2][groups][heuristic]") {
  long long states = 0, edges = 0;
  int problems = 0;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    Problem p = split_problem(seed);
    INFO(p.name);
    if (omega2::check_assumptions(compile(p)).independent()) continue;
    ++problems;
    walk_four_settings(p, states, edges);
  }
  WARN("container groups, hierarchical heuristic: " << problems << " problems, " << states << " states, " << edges
                                                    << " edges checked");
  CHECK(problems >= 80);
}

TEST_CASE("a container group too large for its exact states falls back to the flat search and says so",
          "[omega2][groups]") {
  // c0 over two key-places tied to c1 by blocking: one group of 14 objects (over 12).
  generators::MultiContainerOptions o;
  o.num_containers = 2;
  o.num_objects = 14;
  o.num_viewpoints = 0;
  o.split_keyplaces = 2;
  o.cross_container_blocking = true;
  Problem p = generators::multi_container(1, o);
  const omega2::Assumptions a = omega2::check_assumptions(compile(p));
  CHECK(!a.hold());
  CHECK(a.summary().find("container group too large") != std::string::npos);
  CHECK(a.grouped_summary().find("blocking across containers") != std::string::npos);
  Plan w = objsearch::plan(p, "omega2-astar");
  check_plan(p, w);
  CHECK(w.fallback == "flat-astar");
  CHECK(w.fallback_reason.find("container group too large") != std::string::npos);
  CHECK(rel_equal(w.cost, objsearch::plan(p, "flat-astar").cost));
}

TEST_CASE("cells both open and occluded inside a container group: planned in the hierarchy, equal to exact and flat-astar",
          "[omega2][groups][mixed][agreement]") {
  int total = 0, mixed = 0, starts_inside = 0;
  for (std::uint64_t seed = 0; seed < 120; ++seed) {
    Problem p = mixed_problem(seed);
    INFO(p.name);
    const omega2::Assumptions a = omega2::check_assumptions(compile(p));
    REQUIRE(a.hold());  // every open view is at one of c0's key-places
    ++total;
    if (!has_mixed_cell(a)) continue;
    ++mixed;
    CHECK(multi_keyplace_containers(p) == 1);
    const Plan e = objsearch::plan(p, "exact");
    REQUIRE(e.status == Status::optimal);
    const Plan f = objsearch::plan(p, "flat-astar");
    REQUIRE(rel_equal(f.cost, e.cost));
    for (const std::string& name : {std::string("omega2-astar"), std::string("omega2-arastar")}) {
      const Plan w = objsearch::plan(p, name);
      check_plan(p, w);
      REQUIRE(w.fallback.empty());
      REQUIRE(rel_equal(w.cost, e.cost));
    }
    check_exhaustive_and_plain(p, e.cost);
  }
  // The same cells with the robot starting at a key-place with an open view:
  // seen at the start, as an open container's top is.
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    Problem p = mixed_problem(seed);
    if (!has_mixed_cell(omega2::check_assumptions(compile(p)))) continue;
    int from = -1;
    for (const Cell& c : p.cells)
      for (const View& v : c.views)
        if (v.occluders.empty() && c.views.size() > 1 && p.keyplaces[v.keyplace].kind == KeyplaceKind::Container)
          for (const View& u : c.views)
            if (!u.occluders.empty()) from = v.keyplace;
    if (from < 0) continue;
    p.start = from;
    INFO(p.name << " from " << p.keyplaces[from].id);
    ++starts_inside;
    const Plan e = objsearch::plan(p, "exact");
    const Plan w = objsearch::plan(p, "omega2-astar");
    check_plan(p, w);
    REQUIRE(w.fallback.empty());
    REQUIRE(rel_equal(w.cost, e.cost));
  }
  WARN("cells both open and occluded in a group: " << mixed << " of " << total << " problems, "
                                                  << starts_inside << " more starting at an open view");
  CHECK(mixed >= 60);
  CHECK(starts_inside >= 10);
}

TEST_CASE("cells both open and occluded in a group: the hierarchical heuristic is admissible and consistent",
          "[omega2][groups][mixed][heuristic]") {
  long long states = 0, edges = 0;
  int problems = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    Problem p = mixed_problem(seed);
    INFO(p.name);
    if (!has_mixed_cell(omega2::check_assumptions(compile(p)))) continue;
    ++problems;
    walk_four_settings(p, states, edges);
  }
  WARN("cells both open and occluded, hierarchical heuristic: " << problems << " problems, " << states << " states, "
                                                                << edges << " edges checked");
  CHECK(problems >= 20);
}

TEST_CASE("a cell both open and occluded still falls back when seen openly from a viewpoint",
          "[omega2][groups][mixed]") {
  // Open from a viewpoint: the viewpoint would have to join the group.
  {
    generators::MultiContainerOptions o;
    o.num_containers = 1;
    o.num_objects = 4;
    o.num_viewpoints = 1;
    o.split_keyplaces = 2;
    Problem p = generators::multi_container(3, o);
    int v = -1;
    for (int k = 0; k < static_cast<int>(p.keyplaces.size()); ++k)
      if (p.keyplaces[k].kind == KeyplaceKind::Viewpoint) v = k;
    REQUIRE(v >= 0);
    Cell* hidden = nullptr;
    for (Cell& c : p.cells)
      if (!c.views.front().occluders.empty()) hidden = &c;
    REQUIRE(hidden);
    hidden->views.push_back({v, {}});
    const omega2::Assumptions a = omega2::check_assumptions(compile(p));
    CHECK(a.summary().find("cell both open and occluded") != std::string::npos);
    CHECK(a.summary().find("open from viewpoint") != std::string::npos);
    Plan w = objsearch::plan(p, "omega2-astar");
    check_plan(p, w);
    CHECK(w.fallback == "flat-astar");
    CHECK(rel_equal(w.cost, objsearch::plan(p, "exact").cost));
  }
  // Open and occluded from one key-place only: compile drops the occluded
  // view (the open one shows the cell first), so it is an open cell.
  {
    generators::MultiContainerOptions o;
    o.num_containers = 1;
    o.num_objects = 3;
    o.num_viewpoints = 1;
    Problem p = generators::multi_container(5, o);
    Cell* hidden = nullptr;
    for (Cell& c : p.cells)
      if (!c.views.front().occluders.empty()) hidden = &c;
    REQUIRE(hidden);
    hidden->views.push_back({hidden->views.front().keyplace, {}});
    CHECK(omega2::check_assumptions(compile(p)).independent());
    Plan w = objsearch::plan(p, "omega2-astar");
    check_plan(p, w);
    CHECK(w.fallback.empty());
    CHECK(rel_equal(w.cost, objsearch::plan(p, "exact").cost));
  }
}
