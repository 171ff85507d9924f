// The planners against each other and against the exhaustive solver.
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "objsearch/objsearch.hpp"
#include "plan_checks.hpp"

using namespace objsearch;

using testing::check_plan;
using testing::rel_equal;

namespace {

Problem load(const std::string& name) { return read_problem_file(std::string(OBJSEARCH_DATA_DIR) + "/problems/" + name); }

std::vector<std::string> step_names(const Problem& p, const Plan& plan) {
  std::vector<std::string> out;
  for (const Step& s : plan.steps)
    out.push_back(s.action == Step::Action::Move ? "move " + p.keyplaces[s.target].id : "pick " + p.objects[s.target].id);
  return out;
}

/// Theorem 1's conditions: every object accessible, no joint occlusion
/// (every view hides behind at most one object; one view per cell).
bool theorem1_holds(const Problem& p) {
  for (const Object& o : p.objects)
    for (const Grasp& g : o.grasps)
      if (!g.blocked_by.empty()) return false;
  for (const Cell& c : p.cells)
    if (c.views.size() != 1 || c.views[0].occluders.size() != 1) return false;
  return true;
}

double meta_optimal_cost(const Problem& p) {
  return nlohmann::json::parse(p.extra_json).at("meta").at("optimal_cost").get<double>();
}

bool has_alternative_views(const Problem& p) {
  for (const Cell& c : p.cells)
    if (c.views.size() > 1) return true;
  return false;
}

}  // namespace

TEST_CASE("paper examples give the paper's orders", "[planners][paper]") {
  // Figure 3 (accessibility) and Figure 4 (joint occlusion): greedy takes C
  // first; the optimum is A, B, C. Figure 12 with the semantic prior: K first.
  struct Case {
    const char* file;
    std::vector<std::string> optimal;
    std::vector<std::string> greedy;
  };
  for (const Case& c : {Case{"dogar-fig3-accessibility.json", {"pick A", "pick B", "pick C"}, {"pick C", "pick A", "pick B"}},
                        Case{"dogar-fig4-joint-occlusion.json", {"pick A", "pick B", "pick C"}, {"pick C", "pick A", "pick B"}},
                        Case{"dogar-fig12-semantic-prior.json", {"pick K", "pick A", "pick B"}, {}}}) {
    INFO(c.file);
    Problem p = load(c.file);
    for (const char* name : {"astar", "connected-components", "exact"}) {
      Plan plan = objsearch::plan(p, name);
      INFO(name);
      std::vector<std::string> got = step_names(p, plan);
      if (std::string(c.file) == "dogar-fig12-semantic-prior.json") {
        // A and B are interchangeable there (same pick time, mirror cells),
        // so K, B, A is as optimal as the paper's K, A, B: K must go first.
        REQUIRE(got.size() == 3);
        CHECK(got[0] == "pick K");
        std::swap(got[1], got[2]);
        CHECK((step_names(p, plan) == c.optimal || got == c.optimal));
      } else {
        CHECK(got == c.optimal);
      }
      check_plan(p, plan);
    }
    if (!c.greedy.empty()) CHECK(step_names(p, objsearch::plan(p, "greedy")) == c.greedy);
  }
}

TEST_CASE("the shared examples' optimal costs", "[planners][paper]") {
  for (const char* file : {"dogar-fig3-accessibility.json", "dogar-fig4-joint-occlusion.json",
                           "dogar-fig12-semantic-prior.json", "grasp-alternatives.json", "mobile-small.json",
                           "two-shelves.json"}) {
    INFO(file);
    Problem p = load(file);
    const double optimum = meta_optimal_cost(p);
    Plan e = objsearch::plan(p, "exact");
    CHECK(e.status == Status::optimal);
    CHECK(rel_equal(e.cost, optimum, 1e-6));
    check_plan(p, e);
    if (p.single_keyplace()) {
      CHECK(rel_equal(objsearch::plan(p, "astar").cost, optimum, 1e-6));
      CHECK(rel_equal(objsearch::plan(p, "connected-components").cost, optimum, 1e-6));
    }
  }
}

TEST_CASE("astar, connected-components and exact agree on 2,000 random problems", "[planners][agreement]") {
  int multiview_problems = 0, cc_optimal = 0, greedy_optimal = 0, theorem1 = 0, total = 0;
  double greedy_worst = 1.0;
  for (int family = 0; family < 2; ++family) {
    for (std::uint64_t seed = 0; seed < 1000; ++seed) {
      const int n = 2 + static_cast<int>(seed % 11);  // 2..12 objects
      Problem p;
      if (family == 0) {
        generators::RandomStructuredOptions o;
        o.num_objects = n;
        o.connected = seed % 3 == 0;
        o.p_block = seed % 5 == 0 ? 0.0 : 0.15;
        o.joint_cells = seed % 5 == 0 ? 0.0 : 1.0;
        o.p_multiview = seed % 5 == 0 ? 0.0 : 0.1;
        o.p_grasps = seed % 5 == 0 ? 0.0 : 0.2;
        p = generators::random_structured(seed, o);
      } else {
        generators::TabletopOptions o;
        o.num_objects = n;
        p = generators::tabletop(seed, o);
      }
      INFO(p.name);
      ++total;
      Plan e = objsearch::plan(p, "exact");
      REQUIRE(e.status == Status::optimal);
      check_plan(p, e);
      Plan a = objsearch::plan(p, "astar");
      REQUIRE(a.status == Status::optimal);
      REQUIRE(rel_equal(a.cost, e.cost));
      check_plan(p, a);
      Plan ad = objsearch::plan(p, "astar", {{"heuristic", std::string("dogar")}, {"prune_irrelevant", 0.0}});
      REQUIRE(rel_equal(ad.cost, e.cost));
      REQUIRE(ad.stats.expanded >= a.stats.expanded);
      Plan cc = objsearch::plan(p, "connected-components");
      check_plan(p, cc);
      REQUIRE(cc.cost >= e.cost * (1 - 1e-9));
      const bool multiview = has_alternative_views(p);
      multiview_problems += multiview;
      if (rel_equal(cc.cost, e.cost)) {
        ++cc_optimal;
      } else {
        // Dogar et al.'s claim, checked: it holds on every problem whose
        // cells have one view each; with alternative views it can fail.
        WARN("connected-components not optimal on " << p.name << ": " << cc.cost << " vs " << e.cost);
        CHECK(multiview);
      }
      Plan g = objsearch::plan(p, "greedy");
      check_plan(p, g);
      REQUIRE(g.cost >= e.cost * (1 - 1e-9));
      if (rel_equal(g.cost, e.cost)) ++greedy_optimal;
      greedy_worst = std::max(greedy_worst, g.cost / e.cost);
      if (theorem1_holds(p)) {
        ++theorem1;
        REQUIRE(rel_equal(g.cost, e.cost));
      }
      RunContext seeded;
      seeded.seed = seed;
      Plan r = objsearch::plan(p, "random", {}, seeded);
      check_plan(p, r);
      REQUIRE(r.cost >= e.cost * (1 - 1e-9));
    }
  }
  WARN("agreement: " << total << " problems (" << multiview_problems << " with alternative views); connected-components optimal on "
                     << cc_optimal << "; greedy optimal on " << greedy_optimal << " (worst ratio " << greedy_worst
                     << "); Theorem 1 problems " << theorem1);
  CHECK(theorem1 >= 100);
}

TEST_CASE("connected-components is not always optimal: a counterexample", "[planners][paper]") {
  // Found by the agreement test; docs/planners.md explains it. exact is the
  // independent referee; this pins the finding so a change to either shows.
  Problem p = load("cc-counterexample.json");
  Plan e = objsearch::plan(p, "exact"), a = objsearch::plan(p, "astar"), cc = objsearch::plan(p, "connected-components");
  CHECK(rel_equal(e.cost, 809.146, 1e-6));
  CHECK(rel_equal(a.cost, e.cost));
  CHECK(cc.cost > e.cost + 0.1);
  CHECK(cc.status == Status::feasible);
}
