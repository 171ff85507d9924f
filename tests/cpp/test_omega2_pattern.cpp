// The pattern bound of Omega^2 (cpp/planners/omega2/pattern_bound.hpp,
// docs/omega2.md "P"): its table against brute force over every
// interleaving of the containers' blocks, and the whole heuristic with it
// against the exact cost-to-go of the space, exact and flat-astar.
#include <catch2/catch.hpp>
#include <map>
#include <set>
#include <vector>

#include "objsearch/objsearch.hpp"
#include "omega2_probe.hpp"
#include "plan_checks.hpp"
#include "planners/omega2/domain.hpp"

using namespace objsearch;
using testing::check_plan;
using testing::rel_equal;

namespace {

/// Several containers of a few objects each, some viewpoints: the pattern
/// holds every container, or (a small table) only the heaviest.
Problem pattern_problem(std::uint64_t seed) {
  generators::MultiContainerOptions o;
  o.num_containers = 3 + static_cast<int>(seed % 3);
  o.num_objects = o.num_containers * 2 + static_cast<int>(seed % 4);
  o.num_viewpoints = static_cast<int>(seed % 3);
  o.rooms_x = 3;
  if (seed % 2) o.container_weights = {8.0, 3.0, 1.0, 0.5};
  return generators::multi_container(seed, o);
}

}  // namespace

TEST_CASE("the pattern table is the best interleaving of the pattern's blocks", "[omega2][pattern]") {
  using namespace omega2::detail;
  long long compared = 0, compared_outside = 0, compared_others = 0;
  int partial = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Problem p = pattern_problem(seed);
    INFO(p.name);
    const CompiledProblem cp = compile(p);
    const omega2::Hierarchy h = omega2::build_hierarchy(cp, {}, Termination{}, omega2::ExactContainers::none);
    // Full tables, and small ones that keep only some containers.
    for (int log2 : {20, 5}) {
      const HierarchyBounds b(h, omega2::NavBound::tight, 20, nullptr, true, log2);
      // The same tables filled by two threads at once (PatternBound::backwards).
      const HierarchyBounds b2(h, omega2::NavBound::tight, 20, nullptr, true, log2, omega2::JointTour::on, true, true,
                               HierarchyBounds::kDefaultPatternLater, 2);
      const PatternBound& pat = b.pattern();
      REQUIRE(b2.pattern().mask() == pat.mask());
      if (!pat.active()) continue;
      partial += log2 == 5 && pat.mask() != (1u << h.containers.size()) - 1;
      const HierarchicalDomain d(b, true, false);
      // Every state the whole-block search reaches, up to a few hundred.
      std::vector<HState> stack{d.start()};
      std::set<std::vector<int>> seen;
      while (!stack.empty() && seen.size() < 300) {
        const HState s = stack.back();
        stack.pop_back();
        std::vector<int> progress;
        for (std::size_t c = 0; c < h.containers.size(); ++c) progress.push_back(d.progress(s, c));
        std::vector<int> key = progress;
        key.push_back(s.at);
        if (!seen.insert(key).second) continue;
        const double v = pat.value(s.at, progress);
        REQUIRE(v == Approx(pat.solve(s.at, progress)).epsilon(1e-12).margin(1e-9));
        REQUIRE(b2.pattern().value(s.at, progress) == v);
        ++compared;
        // The tables without P's heaviest containers, and Q (the same build
        // over other containers), against brute force too.
        std::vector<const PatternBound*> others{&b.second_pattern()};
        for (const PatternBound& t : b.later_patterns()) others.push_back(&t);
        for (const PatternBound* t : others)
          if (t->active()) {
            REQUIRE(t->value(s.at, progress) == Approx(t->solve(s.at, progress)).epsilon(1e-12).margin(1e-9));
            ++compared_others;
          }
        if (pat.outside_active()) {
          // The table with the first outside arrival, against brute force too.
          REQUIRE(pat.value_outside(s.at, progress) ==
                  Approx(pat.solve_outside(s.at, progress)).epsilon(1e-12).margin(1e-9));
          REQUIRE(b2.pattern().value_outside(s.at, progress) == pat.value_outside(s.at, progress));
          ++compared_outside;
        }
        d.successors(s, [&](const HState& t, const HAction&, double) { stack.push_back(t); });
      }
    }
  }
  WARN("pattern table against brute force: " << compared << " states (" << compared_outside
                                               << " with the first outside arrival); " << partial
                                               << " small tables kept only some containers; " << compared_others
                                               << " values of the tables without P's heaviest containers and of Q");
  CHECK(compared > 1000);
  CHECK(compared_outside > 500);
  CHECK(partial > 5);
  CHECK(compared_others > 1000);
}

TEST_CASE("with the pattern bound: admissible, consistent, optimal", "[omega2][pattern]") {
  long long states = 0, edges = 0;
  int tighter = 0;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Problem p = pattern_problem(seed);
    INFO(p.name);
    REQUIRE(omega2::check_assumptions(compile(p)).hold());
    // Every container along its plan with the full table; the default
    // (containers with alternatives object by object) with a small one.
    for (auto [exact, log2] : {std::pair{omega2::ExactContainers::none, 24}, std::pair{omega2::ExactContainers::alternatives, 6}}) {
      omega2::HierarchicalOptions s;
      s.exact_containers = exact;
      s.pattern_bound = log2;
      const testing::HeuristicWalk walk = testing::check_heuristic_everywhere(p, s);
      states += walk.states;
      edges += walk.edges;
    }
    Plan e = objsearch::plan(p, "exact");
    Plan f = objsearch::plan(p, "flat-astar");
    Plan a = objsearch::plan(p, "omega2-astar", {{"exact_containers", std::string("all")}});
    Plan d = objsearch::plan(p, "omega2-astar");
    Plan ara = objsearch::plan(p, "omega2-arastar");
    Plan old = objsearch::plan(p, "omega2-astar", {{"pattern_bound", 0.0}});
    // Every term evaluated and the joint tour built: the same cost.
    Plan every = objsearch::plan(p, "omega2-astar", {{"term_probe", 0.0}, {"joint_tour", std::string("on")}});
    REQUIRE(rel_equal(d.cost, every.cost));
    // The tables built on one thread and on two: the same search.
    for (const int threads : {1, 2}) {
      RunContext ctx;
      ctx.threads = threads;
      const Plan t = objsearch::plan(p, "omega2-astar", {}, ctx);
      REQUIRE(t.cost == d.cost);
      REQUIRE(t.stats.expanded == d.stats.expanded);
      REQUIRE(t.stats.counters.at("start_bound") == d.stats.counters.at("start_bound"));
      REQUIRE(t.stats.counters.at("pattern_later") == d.stats.counters.at("pattern_later"));
    }
    check_plan(p, d);
    check_plan(p, ara);
    REQUIRE(e.status == Status::optimal);
    REQUIRE(a.status == Status::optimal);
    REQUIRE(rel_equal(f.cost, e.cost));
    REQUIRE(rel_equal(a.cost, e.cost));
    REQUIRE(rel_equal(d.cost, old.cost));  // the same optimum of the hierarchy as without the bound
    REQUIRE(rel_equal(ara.cost, d.cost));
    REQUIRE(d.cost >= e.cost * (1 - 1e-9));
    REQUIRE(d.stats.counters.at("start_bound") >= old.stats.counters.at("start_bound") * (1 - 1e-12));
    REQUIRE(d.stats.counters.at("start_bound") <= e.cost * (1 + 1e-9));
    tighter += d.stats.counters.at("start_bound") > old.stats.counters.at("start_bound") * (1 + 1e-9);
  }
  WARN("pattern bound: " << states << " states, " << edges << " edges checked; start bound tighter on " << tighter
                         << " of 40");
  CHECK(tighter > 12);
}

TEST_CASE("each term of the tight bound alone is admissible and consistent", "[omega2][pattern][terms]") {
  // The search may evaluate any subset of the terms (select_terms): each
  // term on its own is checked at every reachable state, with the joint
  // tour built, every container along its plan (the pattern table over as
  // many as fit) and by default; then the planner's own choice.
  using omega2::detail::HierarchyBounds;
  long long states = 0, edges = 0;
  int dropped = 0, probed = 0;
  std::map<std::uint32_t, int> walked;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Problem p = pattern_problem(seed);
    INFO(p.name);
    for (auto exact : {omega2::ExactContainers::none, omega2::ExactContainers::alternatives}) {
      omega2::HierarchicalOptions s;
      s.exact_containers = exact;
      s.joint_tour = omega2::JointTour::on;
      const testing::HierarchicalProbe full(p, s, HierarchyBounds::kAllTerms);
      for (std::uint32_t t : {HierarchyBounds::kTermBase, HierarchyBounds::kTermRelaxedViewpoint,
                              HierarchyBounds::kTermPattern, HierarchyBounds::kTermRelaxedJoint}) {
        if (!full.bounds().term_available(t)) continue;
        INFO("term " << t);
        const testing::HeuristicWalk walk = testing::check_heuristic_everywhere(p, s, t);
        states += walk.states;
        edges += walk.edges;
        ++walked[t];
      }
      // The planner's set-up (automatic joint tour, the probe's terms).
      omega2::HierarchicalOptions planner;
      planner.exact_containers = exact;
      const testing::HierarchicalProbe chosen(p, planner);
      ++probed;
      dropped += chosen.bounds().terms() != HierarchyBounds::kAllTerms;
      const testing::HeuristicWalk walk = testing::check_heuristic_everywhere(p, planner);
      states += walk.states;
      edges += walk.edges;
    }
  }
  WARN("terms alone: " << states << " states, " << edges << " edges checked; walked per term: base "
                       << walked[1] << ", relaxed (viewpoint tour) " << walked[2] << ", P " << walked[4]
                       << ", relaxed (joint tour) " << walked[8] << "; the probe left a term out on " << dropped
                       << " of " << probed);
  CHECK(walked[4] > 20);
  CHECK(walked[8] > 20);
}
