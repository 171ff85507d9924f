// The planner interface: typed parameters, the registry, plan(), and a
// planner added from outside (the example of docs/architecture.md).
#include <catch2/catch.hpp>

#include "objsearch/objsearch.hpp"
#include "objsearch/planners/dogar/single_keyplace.hpp"
#include "plan_checks.hpp"

using namespace objsearch;
using Catch::Matchers::Contains;

// ---- the example planner of docs/architecture.md, line for line ----------
namespace objsearch::dogar {
struct FirstFreeOptions {
  bool skip_irrelevant = true;  ///< never pick objects that hide and block nothing still needed
};
Plan first_free(const CompiledProblem& cp, const FirstFreeOptions& options, const RunContext& ctx) {
  require_single_keyplace(cp, "first-free");
  const SubProblem sub = whole_problem(cp, "first-free");
  Plan plan;
  Mask removed = 0;
  for (Mask left = sub.relevant(0); left; left = sub.relevant(removed)) {
    if (stop_requested(plan, ctx)) return plan;
    Mask candidates = options.skip_irrelevant ? left : sub.all() & ~removed;
    int o = -1;
    for (Mask b = candidates; b && o < 0; b &= b - 1)
      if (sub.pick_time(__builtin_ctzll(b), removed) >= 0) o = __builtin_ctzll(b);
    plan.steps.push_back(Step::pick(sub.objects[o]));
    removed |= bit(o);
  }
  plan.cost = evaluate(cp.problem(), plan.steps).cost;
  return plan;
}
const Planner& first_free_planner() {
  static const PlannerEntry<FirstFreeOptions> entry(
      {"first-free", "the first accessible object, in index order"},
      ParameterSet<FirstFreeOptions>{}.boolean("skip_irrelevant", &FirstFreeOptions::skip_irrelevant,
                                               "never pick objects that hide and block nothing still needed"),
      &first_free);
  return entry;
}
}  // namespace objsearch::dogar
// ---------------------------------------------------------------------------

namespace {

const PlannerInfo& info_of(const std::string& name) { return find_planner(name).info(); }

Problem structured(std::uint64_t seed, int n, bool connected, double joint_cells = 1.0) {
  generators::RandomStructuredOptions o;
  o.num_objects = n;
  o.connected = connected;
  o.joint_cells = joint_cells;
  if (joint_cells > 1.0) o.p_block = o.p_multiview = 0.0;
  return generators::random_structured(seed, o);
}

const ParameterInfo& parameter(const std::string& planner, const std::string& name) {
  for (const ParameterInfo& p : info_of(planner).parameters)
    if (p.name == name) return p;
  FAIL("planner " << planner << " has no parameter " << name);
  throw 0;
}

}  // namespace

TEST_CASE("a planner added from outside plans through plan() like a built-in one", "[planners][registry]") {
  static bool registered = false;
  if (!registered) register_planner(dogar::first_free_planner());
  registered = true;
  REQUIRE_THROWS_WITH(register_planner(dogar::first_free_planner()), Contains("'first-free' exists"));
  REQUIRE(planner_list().back().name == "first-free");
  const ParameterInfo& p = parameter("first-free", "skip_irrelevant");
  CHECK(p.type == ParameterType::boolean);
  CHECK(p.default_value == "true");
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const Problem prob = structured(seed, 2 + static_cast<int>(seed % 8), seed % 2 == 0);
    INFO(prob.name);
    const Plan exact = objsearch::plan(prob, "exact");
    for (double skip : {1.0, 0.0}) {
      const Plan ff = objsearch::plan(prob, "first-free", {{"skip_irrelevant", skip}});
      testing::check_plan(prob, ff);  // legal, complete, cost = evaluate()
      CHECK(ff.planner == "first-free");
      CHECK(ff.cost >= exact.cost * (1 - 1e-9));
    }
  }
  const Problem two = read_problem_file(std::string(OBJSEARCH_DATA_DIR) + "/problems/two-shelves.json");
  CHECK_THROWS_WITH(objsearch::plan(two, "first-free"), Contains("takes problems with one key-place"));
}

TEST_CASE("defaults come from the options structs, one source for each", "[planners][registry]") {
  CHECK(parameter("omega2-arastar", "initial_epsilon").default_value ==
        detail::number_text(AraStarOptions{}.initial_epsilon));
  CHECK(parameter("flat-omega2", "epsilon_step").default_value == detail::number_text(AraStarOptions{}.epsilon_step));
  CHECK(parameter("omega2-astar", "max_tour_keyplaces").default_value ==
        std::to_string(omega2::HierarchicalOptions{}.max_tour_keyplaces));
  CHECK(parameter("omega2-astar", "exact_containers").default_value == "alternatives");
  CHECK(parameter("omega2-astar", "exact_containers").choices ==
        std::vector<std::string>{"none", "alternatives", "all"});
  CHECK(parameter("astar", "heuristic").default_value == "smith");
  CHECK(parameter("exact", "max_states").default_value == std::to_string(exact::ExactOptions{}.max_states));
  // Entries that share a run differ only in what their preset fixes.
  CHECK(info_of("omega2-arastar").anytime);
  CHECK_FALSE(info_of("omega2-astar").anytime);
  CHECK(info_of("lin").parameters.size() == 3);  // the first plan's pilot, then ARA*'s two
  CHECK(info_of("flat-astar").parameters.size() == 1);
  CHECK(parameter("flat-astar", "pilot_expansions").default_value ==
        detail::number_text(static_cast<double>(flat::FlatOptions{}.pilot_expansions)));
  CHECK(parameter("omega2-astar", "pilot_expansions").default_value ==
        detail::number_text(static_cast<double>(omega2::HierarchicalOptions{}.pilot_expansions)));
  CHECK(info_of("random").parameters.empty());  // its seed is the run's
}

TEST_CASE("settings are parsed by their declared type and range", "[planners][registry]") {
  const Problem p = read_problem_file(std::string(OBJSEARCH_DATA_DIR) + "/problems/default.json");
  CHECK_THROWS_WITH(objsearch::plan(p, "astar", {{"depth", 3.0}}),
                    Contains("planner 'astar' has no setting 'depth' (settings: heuristic, prune_irrelevant, weight)"));
  CHECK_THROWS_WITH(objsearch::plan(p, "greedy", {{"depth", 3.0}}), Contains("(it takes none)"));
  CHECK_THROWS_WITH(objsearch::plan(p, "astar", {{"weight", 0.5}}), Contains("setting 'weight' must be >= 1"));
  CHECK_THROWS_WITH(objsearch::plan(p, "astar", {{"weight", std::string("big")}}),
                    Contains("setting 'weight' must be a number, not 'big'"));
  CHECK_THROWS_WITH(objsearch::plan(p, "astar", {{"heuristic", std::string("manhattan")}}),
                    Contains("setting 'heuristic' must be one of smith, dogar, not 'manhattan'"));
  CHECK_THROWS_WITH(objsearch::plan(p, "astar", {{"prune_irrelevant", 2.0}}), Contains("must be true or false"));
  CHECK_THROWS_WITH(objsearch::plan(p, "exact", {{"max_states", 1.5}}), Contains("must be an integer"));
  const Problem two = read_problem_file(std::string(OBJSEARCH_DATA_DIR) + "/problems/two-shelves.json");
  CHECK_THROWS_WITH(objsearch::plan(two, "omega2-astar", {{"max_tour_keyplaces", 30.0}}),
                    Contains("must be an integer 2..24"));
  CHECK_THROWS_WITH(objsearch::plan(two, "omega2-astar", {{"exact_containers", 2.0}}),
                    Contains("must be one of none, alternatives, all, not a number"));
  // Accepted spellings of a boolean, and a named choice.
  CHECK(objsearch::plan(p, "astar", {{"prune_irrelevant", std::string("false")}}).status == Status::optimal);
  CHECK(objsearch::plan(two, "omega2-astar", {{"exact_containers", std::string("all")}}).status == Status::optimal);
}

TEST_CASE("plans carry typed proofs and stop reasons", "[planners][registry]") {
  const Problem p = read_problem_file(std::string(OBJSEARCH_DATA_DIR) + "/problems/default.json");
  const Plan a = objsearch::plan(p, "astar");
  CHECK(a.status == Status::optimal);
  CHECK(a.bound == 1.0);
  CHECK(a.lower_bound == Approx(a.cost));
  CHECK(a.stop_reason == StopReason::none);
  CHECK(a.fallback.empty());
  const Plan w = objsearch::plan(p, "astar", {{"weight", 3.0}});
  CHECK(w.status == Status::bounded);
  CHECK(w.bound >= 1.0);
  CHECK(w.bound <= 3.0);
  CHECK(w.cost <= w.bound * a.cost * (1 + 1e-9));
  const Plan cc = objsearch::plan(p, "connected-components");
  CHECK(cc.status == Status::feasible);
  CHECK(cc.bound == Plan::kNoBound);
  CHECK(cc.stats.counters.count("components") == 1);
  // A search stopped by its expansion budget says so in the typed field.
  const Problem hard = structured(1, 30, true, 2.0);
  RunContext ctx;
  ctx.termination.max_expansions = 50;
  const Plan cut = objsearch::plan(hard, "astar", {{"heuristic", std::string("dogar")}}, ctx);
  CHECK(cut.stop_reason == StopReason::expansions);
  CHECK((cut.status == Status::timeout || cut.status == Status::bounded));
  const Plan ex = objsearch::plan(structured(3, 12, true), "exact", {{"max_states", 5.0}});
  CHECK(ex.status == Status::out_of_memory);
  CHECK(ex.stop_reason == StopReason::memory);
  CHECK(ex.steps.empty());
}
