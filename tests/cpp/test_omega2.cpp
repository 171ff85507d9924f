// Omega^2, its baselines and the general flat planner against exact.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <map>

#include "objsearch/objsearch.hpp"
#include "omega2_probe.hpp"
#include "plan_checks.hpp"

using namespace objsearch;

using testing::check_plan;
using testing::rel_equal;

namespace {

/// Alternative occluded views of a cell, or alternative grasps of an
/// object: where a container's best order depends on what else happens.
bool has_alternatives(const Problem& p) {
  for (const Cell& c : p.cells) {
    int occluded = 0;
    for (const View& v : c.views) occluded += !v.occluders.empty();
    if (occluded > 1) return true;
  }
  for (const Object& o : p.objects)
    if (o.grasps.size() > 1) return true;
  return false;
}

Problem small_problem(std::uint64_t seed) {
  generators::MultiContainerOptions o;
  o.num_containers = 2 + static_cast<int>(seed % 2);
  o.num_objects = std::min(10, o.num_containers + static_cast<int>(seed % 8));
  o.num_viewpoints = static_cast<int>(seed % 5);
  if (seed % 7 == 0) o.container_weights = {5.0, 1.0, 0.5};
  return generators::multi_container(seed, o);
}

}  // namespace

TEST_CASE("Omega^2 and the flat planners against exact on problems meeting the assumptions", "[omega2][agreement]") {
  int total = 0, omega2_optimal = 0, paper_optimal = 0, altviews = 0, by_object_containers = 0, lazy_same = 0,
      cheaper_incumbent = 0;
  double rounds = 0;
  std::map<std::string, double> worst;
  for (std::uint64_t seed = 0; seed < 1200; ++seed) {
    Problem p = small_problem(seed);
    INFO(p.name);
    REQUIRE(omega2::check_assumptions(compile(p)).hold());
    ++total;
    Plan e = objsearch::plan(p, "exact");
    REQUIRE(e.status == Status::optimal);
    for (const char* name : {"flat-astar", "flat-omega2", "lin"}) {
      Plan f = objsearch::plan(p, name);
      INFO(name);
      check_plan(p, f);
      REQUIRE(f.status == Status::optimal);
      REQUIRE(rel_equal(f.cost, e.cost));
    }
    Plan a = objsearch::plan(p, "omega2-astar");
    Plan ara = objsearch::plan(p, "omega2-arastar");
    check_plan(p, a);
    check_plan(p, ara);
    REQUIRE(a.fallback.empty());
    REQUIRE(a.space_bound == 1.0);
    REQUIRE(rel_equal(a.cost, ara.cost));  // both optimal in the hierarchy
    // The first-arrival bound (on by default) changes no optimum: without
    // it the same cost, and the start bound never higher.
    Plan before = objsearch::plan(p, "omega2-astar", {{"arrival_bound", 0.0}});
    REQUIRE(rel_equal(before.cost, a.cost));
    REQUIRE(before.stats.counters.at("start_bound") <= a.stats.counters.at("start_bound") * (1 + 1e-12));
    // Lazy evaluation of the bound (on by default) is the same search:
    // the same cost, and the same expansions save for ties.
    Plan eager = objsearch::plan(p, "omega2-astar", {{"lazy_heuristic", 0.0}});
    REQUIRE(rel_equal(eager.cost, a.cost));
    REQUIRE(eager.stats.counters.at("lazy_completed") == 0.0);
    lazy_same += eager.stats.expanded == a.stats.expanded;
    // So is the short ARA* for a cheaper incumbent (on by default): the same
    // cost, never more expansions (A* stops at the incumbent's cost).
    Plan first_only = objsearch::plan(p, "omega2-astar", {{"incumbent_expansions", 0.0}});
    REQUIRE(rel_equal(first_only.cost, a.cost));
    REQUIRE(a.stats.expanded <= first_only.stats.expanded);
    REQUIRE(a.stats.counters.at("incumbent_cost") >= e.cost * (1 - 1e-9));
    cheaper_incumbent += a.stats.counters.at("incumbent_cost") < a.stats.counters.at("first_plan_cost") * (1 - 1e-12);
    // A*'s parallel rounds from the first expansion (by default only past
    // 2,000): the same cost and proof.
    Plan parallel = objsearch::plan(p, "omega2-astar", {{"search_threads", 2.0}, {"parallel_after", 0.0}});
    REQUIRE(rel_equal(parallel.cost, a.cost));
    REQUIRE(parallel.space_bound == 1.0);
    check_plan(p, parallel);
    rounds += parallel.stats.counters.at("parallel_rounds");
    // So does the pattern bound (on by default).
    Plan no_pattern = objsearch::plan(p, "omega2-astar", {{"pattern_bound", 0.0}});
    REQUIRE(rel_equal(no_pattern.cost, a.cost));
    REQUIRE(no_pattern.stats.counters.at("start_bound") <= a.stats.counters.at("start_bound") * (1 + 1e-12));
    REQUIRE(a.cost >= e.cost * (1 - 1e-9));
    REQUIRE(a.lower_bound <= e.cost * (1 + 1e-9));  // a proven bound on the true optimum
    // Whole Sidney blocks and the stay dominance lose nothing within the
    // hierarchy: the plain search (one object per step, no pruning, the
    // paper's h_nav) reaches the same cost.
    omega2::HierarchicalOptions plain;
    plain.whole_blocks = false;
    plain.stay_dominance = false;
    plain.nav = omega2::NavBound::paper;
    Plan po = omega2::hierarchical_plan(compile(p), plain, {});
    REQUIRE(rel_equal(po.cost, a.cost));
    const bool alt = has_alternatives(p);
    altviews += alt;
    // Every container searched object by object (exact_containers=all;
    // none has more than 8 objects here): a proof, and it agrees with exact.
    Plan proof = objsearch::plan(p, "omega2-astar", {{"exact_containers", std::string("all")}});
    Plan proof_ara = objsearch::plan(p, "omega2-arastar", {{"exact_containers", std::string("all")}});
    Plan proof_parallel = objsearch::plan(p, "omega2-astar", {{"exact_containers", std::string("all")},
                                                              {"search_threads", 2.0}, {"parallel_after", 0.0}});
    REQUIRE(proof.status == Status::optimal);
    REQUIRE(proof_ara.status == Status::optimal);
    REQUIRE(proof_parallel.status == Status::optimal);
    REQUIRE(rel_equal(proof_parallel.cost, e.cost));
    REQUIRE(rel_equal(proof.cost, e.cost));
    REQUIRE(rel_equal(proof_ara.cost, e.cost));
    // Only the containers with alternatives object by object: checked, not
    // proven (the others follow their own plan, Cho et al.'s theorem).
    const omega2::Hierarchy hier =
        omega2::build_hierarchy(compile(p), {}, Termination{}, omega2::ExactContainers::alternatives);
    bool chain_with_alternatives = false;
    for (const omega2::ContainerPlan& c : hier.containers) {
      by_object_containers += c.by_object;
      chain_with_alternatives = chain_with_alternatives || (!c.by_object && omega2::has_alternatives(c.sub));
    }
    CHECK(!chain_with_alternatives);
    // The default (exact_containers=alternatives): a is that.
    REQUIRE((a.status == Status::feasible || a.status == Status::optimal));  // optimal: no chain with a choice left
    if (rel_equal(a.cost, e.cost)) ++omega2_optimal;
    else WARN("omega2 (alternatives only) not optimal on " << p.name << ": " << a.cost << " vs " << e.cost);
    CHECK(rel_equal(a.cost, e.cost));
    // The paper's hierarchy (every container along its own plan): Cho et
    // al.'s theorem fails only where a container has alternative occluded
    // views or alternative grasps (docs/omega2.md).
    omega2::HierarchicalOptions paper_hierarchy;
    paper_hierarchy.exact_containers = omega2::ExactContainers::none;
    Plan ph = omega2::hierarchical_plan(compile(p), paper_hierarchy, {});
    REQUIRE(ph.cost >= e.cost * (1 - 1e-9));
    if (rel_equal(ph.cost, e.cost)) {
      ++paper_optimal;
    } else {
      CHECK(alt);
    }
    for (const char* name : {"dogar-greedy", "dogar-tsp"}) {
      Plan b = objsearch::plan(p, name);
      check_plan(p, b);
      REQUIRE(b.cost >= e.cost * (1 - 1e-9));
      worst[name] = std::max(worst[name], b.cost / e.cost);
    }
  }
  WARN("omega2 agreement: " << total << " problems (" << altviews << " with alternative views or grasps, "
                            << by_object_containers << " containers object by object with exact_containers=alternatives); "
                            << "omega2 proven optimal on all, with exact_containers=alternatives optimal on " << omega2_optimal
                            << ", the paper's hierarchy on " << paper_optimal << "; worst dogar-greedy "
                            << worst["dogar-greedy"] << ", dogar-tsp " << worst["dogar-tsp"]
                            << "; lazy evaluation: the same expansions on " << lazy_same
                            << "; the short ARA* beat the first plan on " << cheaper_incumbent
                            << "; parallel rounds " << rounds);
  CHECK(total >= 1000);
  CHECK(rounds > 1000);
  CHECK(paper_optimal < total);  // the paper's hierarchy does lose on some: the comparison has teeth
}

TEST_CASE("problems breaking the assumptions: flat-astar is optimal, Omega^2 says what broke", "[omega2][agreement]") {
  int total = 0, omega2_matched = 0, fell_back = 0, grouped = 0;
  for (std::uint64_t seed = 0; seed < 600; ++seed) {
    generators::MultiContainerOptions o;
    o.num_containers = 2 + static_cast<int>(seed % 2);
    o.num_objects = std::min(9, o.num_containers + 1 + static_cast<int>(seed % 7));
    o.num_viewpoints = 1 + static_cast<int>(seed % 3);
    o.cross_container_blocking = seed % 3 == 0;
    o.occluded_viewpoint_views = seed % 3 == 1;
    o.shared_container_cells = seed % 3 == 2;
    Problem p = generators::multi_container(seed, o);
    INFO(p.name);
    omega2::Assumptions a = omega2::check_assumptions(compile(p));
    if (a.independent()) continue;
    ++total;
    const std::string broke = seed % 3 == 0 ? "blocking across containers"
                              : seed % 3 == 1 ? "occluded viewpoint view"
                                              : "cell seen from two key-places";
    // Blocking and cells across containers tie them into a container group,
    // which the hierarchy plans; an occluded viewpoint view sends the problem
    // to the flat search.
    const bool handled = seed % 3 != 1;
    CHECK(a.hold() == handled);
    CHECK((handled ? a.grouped_summary() : a.summary()).find(broke) != std::string::npos);
    Plan e = objsearch::plan(p, "exact");
    Plan f = objsearch::plan(p, "flat-astar");
    check_plan(p, f);
    REQUIRE(f.status == Status::optimal);
    REQUIRE(rel_equal(f.cost, e.cost));
    Plan w = objsearch::plan(p, "omega2-astar");
    check_plan(p, w);
    if (handled) {
      ++grouped;
      CHECK(w.fallback.empty());
    } else {
      ++fell_back;
      CHECK(w.message.find(broke) != std::string::npos);
      CHECK(w.fallback == "flat-astar");
      CHECK(w.fallback_reason.find(broke) != std::string::npos);
    }
    omega2_matched += rel_equal(w.cost, e.cost);
    CHECK_THROWS_WITH(objsearch::plan(p, "dogar-greedy"),
                      Catch::Matchers::Contains("needs independent containers") && Catch::Matchers::Contains(broke));
  }
  WARN("broken assumptions: " << total << " problems (" << grouped << " planned with container groups, " << fell_back
                              << " by the flat search); omega2 matched exact on " << omega2_matched);
  CHECK(total >= 400);
  CHECK(grouped >= 200);
  CHECK(omega2_matched == total);
}

TEST_CASE("the hierarchical heuristic is admissible and consistent at every reachable state", "[omega2][heuristic]") {
  long long states = 0, edges = 0;
  for (std::uint64_t seed = 0; seed < 250; ++seed) {
    Problem p = small_problem(seed);
    INFO(p.name);
    // The third setting caps the tour tables at 2 key-places, so they keep
    // the heaviest and leave the rest to direct travel (as on big homes).
    for (int variant = 0; variant < 3; ++variant) {
      for (bool blocks : {true, false}) {
        if (variant == 2 && !blocks) continue;
        omega2::HierarchicalOptions s;
        s.nav = variant == 1 ? omega2::NavBound::paper : omega2::NavBound::tight;
        s.whole_blocks = blocks;
        if (variant == 2) s.max_tour_keyplaces = 2;
        const testing::HeuristicWalk walk = testing::check_heuristic_everywhere(p, s);
        states += walk.states;
        edges += walk.edges;
      }
    }
  }
  WARN("hierarchical heuristic: " << states << " states, " << edges << " edges checked");
}

TEST_CASE("the flat heuristic is admissible and consistent at every reachable state", "[omega2][heuristic]") {
  long long states = 0, edges = 0;
  for (std::uint64_t seed = 0; seed < 120; ++seed) {
    generators::MultiContainerOptions o;
    o.num_containers = 2;
    o.num_objects = 2 + static_cast<int>(seed % 5);
    o.num_viewpoints = static_cast<int>(seed % 3);
    o.cross_container_blocking = seed % 4 == 1;
    o.occluded_viewpoint_views = seed % 4 == 2;
    o.shared_container_cells = seed % 4 == 3;
    Problem p = generators::multi_container(seed, o);
    INFO(p.name);
    CompiledProblem cp = compile(p);
    const int n = cp.num_objects, G = static_cast<int>(cp.groups.size());
    // Brute force over (key-place, removed, revealed groups) with the flat
    // macro-actions, straight from the compiled groups.
    struct S {
      int at;
      unsigned removed;
      std::vector<char> rev;
    };
    auto key = [](const S& s) { return std::to_string(s.at) + ":" + std::to_string(s.removed) + ":" + std::string(s.rev.begin(), s.rev.end()); };
    auto reveal = [&](S& s) {
      for (int g = 0; g < G; ++g) {
        if (s.rev[g]) continue;
        for (const GroupView& v : cp.groups[g].views) {
          bool free = v.keyplace == s.at;
          v.occluders.for_each([&](int ob) { free = free && (s.removed >> ob & 1); });
          if (free) s.rev[g] = 1;
        }
      }
    };
    auto left = [&](const S& s) {
      double w = 0;
      for (int g = 0; g < G; ++g)
        if (!s.rev[g]) w += cp.groups[g].weight;
      return w;
    };
    auto succ = [&](const S& s) {
      std::vector<std::pair<S, double>> out;
      const double w = left(s);
      for (int k = 0; k < cp.num_keyplaces; ++k) {
        if (k == s.at) continue;
        S t = s;
        t.at = k;
        reveal(t);
        if (t.rev != s.rev) out.push_back({t, w * cp.travel_time[s.at][k]});
      }
      for (int ob = 0; ob < n; ++ob) {
        if (s.removed >> ob & 1) continue;
        Bitset removed(n);
        for (int j = 0; j < n; ++j)
          if (s.removed >> j & 1) removed.set(j);
        double tp = cp.pick_time(ob, removed);
        if (tp < 0) continue;
        S t = s;
        double c = 0;
        if (cp.objects[ob].keyplace != s.at) {
          c += w * cp.travel_time[s.at][cp.objects[ob].keyplace];
          t.at = cp.objects[ob].keyplace;
          reveal(t);
        }
        c += left(t) * tp;
        t.removed |= 1u << ob;
        reveal(t);
        out.push_back({t, c});
      }
      return out;
    };
    std::map<std::string, double> memo;
    std::function<double(const S&)> solve = [&](const S& s) -> double {
      if (left(s) <= 0) return 0.0;
      auto it = memo.find(key(s));
      if (it != memo.end()) return it->second;
      double best = INFINITY;
      for (const auto& [t, c] : succ(s)) best = std::min(best, c + solve(t));
      return memo[key(s)] = best;
    };
    auto h = [&](const S& s, flat::FlatHeuristic kind) {
      std::vector<int> removed, revealed;
      for (int j = 0; j < n; ++j)
        if (s.removed >> j & 1) removed.push_back(j);
      for (int g = 0; g < G; ++g)
        if (s.rev[g]) revealed.push_back(g);
      return flat::heuristic_at(compile(p), kind, s.at, removed, revealed);
    };
    S start{cp.start, 0, std::vector<char>(G, 0)};
    reveal(start);
    REQUIRE(rel_equal(solve(start), objsearch::plan(p, "exact").cost));
    std::vector<S> stack = {start};
    std::map<std::string, bool> seen;
    while (!stack.empty()) {
      S s = stack.back();
      stack.pop_back();
      if (seen[key(s)] || left(s) <= 0) continue;
      seen[key(s)] = true;
      ++states;
      for (auto kind : {flat::FlatHeuristic::general, flat::FlatHeuristic::manip}) {
        double hs = h(s, kind);
        REQUIRE(hs <= solve(s) * (1 + 1e-9) + 1e-9);
        for (const auto& [t, c] : succ(s)) {
          ++edges;
          REQUIRE(hs <= c + h(t, kind) + 1e-9 * (1 + hs));
        }
      }
      for (const auto& [t, c] : succ(s)) stack.push_back(t);
    }
  }
  WARN("flat heuristic: " << states << " states, " << edges << " edges checked");
}

TEST_CASE("ARA*: reported costs never rise, bounds hold, epsilon 1 is optimal", "[omega2][arastar]") {
  int runs = 0, multi = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    Problem p = small_problem(seed);
    INFO(p.name);
    const double hier_opt = objsearch::plan(p, "omega2-astar").cost;
    const double opt = objsearch::plan(p, "exact").cost;
    for (const char* name : {"omega2-arastar", "flat-omega2", "lin"}) {
      std::vector<Improvement> seen;
      RunContext ctx;
      ctx.on_improvement = [&](const Improvement& i) { seen.push_back(i); };
      Plan r = objsearch::plan(p, name, {{"initial_epsilon", 3.0}, {"epsilon_step", 0.5}}, ctx);
      INFO(name);
      REQUIRE(!seen.empty());
      REQUIRE(seen.size() == r.improvements.size());
      const double reference = std::string(name) == "omega2-arastar" ? hier_opt : opt;
      for (std::size_t i = 0; i < seen.size(); ++i) {
        CHECK(seen[i].cost <= seen[i].bound * reference * (1 + 1e-9));
        CHECK(seen[i].bound >= 1.0);
        // The final epsilon-1 report may be another plan of the same cost,
        // summed in another order: equal up to float rounding.
        if (i > 0) CHECK(seen[i].cost <= seen[i - 1].cost * (1 + 1e-12));
      }
      multi += seen.size() > 1;
      CHECK(seen.back().epsilon == 1.0);
      CHECK(rel_equal(seen.back().cost, reference));
      CHECK(rel_equal(r.cost, reference));
      ++runs;
    }
  }
  CHECK(multi > 10);  // some runs improve more than once
}

TEST_CASE("the first plan (Omega^2 and flat): never dearer than the greedy descent, and returned with its bound when the "
          "search stops",
          "[omega2][first_plan]") {
  int runs = 0, pilot_better = 0, first_optimal = 0, stopped_runs = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    Problem p = small_problem(seed);
    INFO(p.name);
    const double opt = objsearch::plan(p, "exact").cost;
    for (const char* name : {"omega2-astar", "omega2-arastar", "flat-astar", "flat-omega2"}) {
      INFO(name);
      const Plan greedy = objsearch::plan(p, name, {{"pilot_expansions", 0.0}});
      const Plan full = objsearch::plan(p, name);
      const double descent = greedy.stats.counters.at("first_plan_cost");
      const double first = full.stats.counters.at("first_plan_cost");
      REQUIRE(descent >= opt * (1 - 1e-9));
      REQUIRE(first <= descent * (1 + 1e-12));
      pilot_better += first < descent * (1 - 1e-9);
      first_optimal += rel_equal(first, opt);
      ++runs;
      // The search stopped early (the fewest expansions that let every
      // container's own plan finish, which max_expansions limits too): the
      // first plan or a cheaper one comes back, legal, costed as evaluate()
      // does, with proven bounds that hold.
      for (long long limit = 2; limit <= 64; limit *= 2) {
        RunContext ctx;
        ctx.termination.max_expansions = limit;
        const Plan stopped = objsearch::plan(p, name, {}, ctx);
        if (!stopped.stats.counters.count("first_plan_cost")) continue;  // a container's own plan did not finish
        if (stopped.stop_reason == StopReason::none) break;
        ++stopped_runs;
        REQUIRE(!stopped.steps.empty());
        check_plan(p, stopped);
        CHECK(stopped.cost <= first * (1 + 1e-12));
        CHECK(stopped.lower_bound <= opt * (1 + 1e-9));
        CHECK(stopped.cost <= stopped.bound * opt * (1 + 1e-9));
        if (!rel_equal(stopped.cost, opt)) CHECK(stopped.status != Status::optimal);
        break;
      }
    }
  }
  WARN("first plan: " << runs << " runs, the pilot below the descent on " << pilot_better << ", optimal on "
                      << first_optimal << "; stopped searches " << stopped_runs);
  CHECK(stopped_runs > 200);
  CHECK(pilot_better > 40);        // the pilot does improve the descent
  CHECK(first_optimal < runs);     // and the searches still have work to do
}

TEST_CASE("the four domain generators have the paper's shapes", "[omega2][domains]") {
  struct Shape {
    const char* name;
    int objects, containers, viewpoints;
  };
  for (Shape s : {Shape{"pomaria2", 24, 3, 7}, Shape{"merom0", 32, 4, 11}, Shape{"benevolence2", 21, 3, 19},
                  Shape{"merom1", 75, 10, 18}}) {
    INFO(s.name);
    Problem p = generators::multi_container(3, generators::omega2_domain_options(s.name));
    CHECK(static_cast<int>(p.objects.size()) == s.objects);
    int containers = 0, viewpoints = 0;
    for (const Keyplace& k : p.keyplaces) {
      containers += k.kind == KeyplaceKind::Container;
      viewpoints += k.kind == KeyplaceKind::Viewpoint;
    }
    CHECK(containers == s.containers);
    CHECK(viewpoints == s.viewpoints);
    std::map<int, int> per;
    for (const Object& o : p.objects) ++per[o.keyplace];
    for (const auto& [kp, count] : per) CHECK(count <= 8);
    CHECK(omega2::check_assumptions(compile(p)).hold());
    // 0.2 m/s over rooms of 5 m: neighbouring key-places are seconds to a minute apart.
    CHECK(p.travel_time[0][1] > 1.0);
  }
  CHECK_THROWS_WITH(generators::omega2_domain_options("pomaria3"), Catch::Matchers::Contains("unknown Omega^2 domain"));
}
