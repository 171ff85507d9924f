// The registry: the list of planner entries, and plan() by name.
#include <mutex>

#include "objsearch/error.hpp"
#include "objsearch/planners/detail/search_result.hpp"
#include "objsearch/planners/dogar/astar.hpp"
#include "objsearch/planners/dogar/connected_components.hpp"
#include "objsearch/planners/dogar/greedy.hpp"
#include "objsearch/planners/dogar/random.hpp"
#include "objsearch/planners/exact/exact.hpp"
#include "objsearch/planners/flat/flat.hpp"
#include "objsearch/planners/omega2/baselines.hpp"
#include "objsearch/planners/omega2/hierarchical.hpp"
#include "objsearch/planners/planner.hpp"
#include "objsearch/problem/evaluate.hpp"

namespace objsearch {
namespace {

/// The built-in planners, in the order `objsearch planners` lists them.
const std::vector<const Planner*>& builtin() {
  static const std::vector<const Planner*> list = {
      &dogar::random_planner(),
      &dogar::greedy_planner(),
      &dogar::astar_planner(),
      &dogar::connected_components_planner(),
      &exact::exact_planner(),
      &omega2::omega2_astar_planner(),
      &omega2::omega2_arastar_planner(),
      &flat::flat_omega2_planner(),
      &flat::lin_planner(),
      &omega2::dogar_greedy_planner(),
      &omega2::dogar_tsp_planner(),
      &flat::flat_astar_planner(),
  };
  return list;
}

std::mutex& registered_mutex() {
  static std::mutex m;
  return m;
}
std::vector<const Planner*>& registered() {
  static std::vector<const Planner*> list;
  return list;
}

/// An Error out of a planner, worded with the planner's name.
Error named(const std::string& planner, const Error& e) {
  const std::string what = e.what();
  return what.rfind("planner '", 0) == 0 ? e : Error("planner '" + planner + "': " + what);
}

}  // namespace

std::vector<const Planner*> planners() {
  std::vector<const Planner*> all = builtin();
  std::lock_guard<std::mutex> lock(registered_mutex());
  all.insert(all.end(), registered().begin(), registered().end());
  return all;
}

std::vector<PlannerInfo> planner_list() {
  std::vector<PlannerInfo> out;
  for (const Planner* p : planners()) out.push_back(p->info());
  return out;
}

const Planner& find_planner(const std::string& name) {
  const std::vector<const Planner*> all = planners();
  for (const Planner* p : all)
    if (p->info().name == name) return *p;
  std::string names;
  for (const Planner* p : all) names += (names.empty() ? "" : ", ") + p->info().name;
  throw Error("unknown planner '" + name + "' (planners: " + names + ")");
}

void register_planner(const Planner& planner) {
  for (const Planner* p : planners())
    if (p->info().name == planner.info().name)
      throw Error("register_planner: a planner named '" + planner.info().name + "' exists");
  std::lock_guard<std::mutex> lock(registered_mutex());
  registered().push_back(&planner);
}

Plan plan(const Problem& problem, const std::string& name, const ParameterValues& settings,
          const RunContext& ctx_in) {
  const Planner& planner = find_planner(name);
  const PlannerInfo& info = planner.info();
  planner.check(settings);
  if (info.single_keyplace_only && !problem.single_keyplace()) {
    std::string multi;
    for (const Planner* p : planners())
      if (!p->info().single_keyplace_only) multi += (multi.empty() ? "" : ", ") + p->info().name;
    throw Error("planner '" + name + "' takes problems with one key-place (Dogar et al.'s setting); '" +
                problem.name + "' has " + std::to_string(problem.keyplaces.size()) + " key-places: use one of " +
                multi);
  }
  RunContext ctx = ctx_in;
  ctx.termination.restart();
  std::vector<Improvement> improvements;
  ctx.on_improvement = [&](const Improvement& imp) {
    improvements.push_back(imp);
    ctx_in.improved(imp);
  };
  // Compiling and a planner's own set-up (work with no partial result)
  // poll this run's clock and flag through the scope: a stop there is a
  // plan with no steps that says why, like a search stopped before a goal.
  Plan result;
  try {
    const StopScope scope(&ctx.termination);
    const CompiledProblem cp = compile(problem);
    result = planner.run(cp, settings, ctx);
  } catch (const Stopped& stopped) {
    result = Plan{};
    result.status = detail::status_without_solution(stopped.reason());
    result.stop_reason = stopped.reason();
    result.message = stopped.what();
  } catch (const Error& e) {
    throw named(name, e);
  }
  result.planner = name;
  result.improvements = std::move(improvements);
  result.stats.planning_time_s = ctx.termination.elapsed_s();
  if (result.status == Status::optimal) result.bound = 1.0;
  if (result.bound == Plan::kNoBound && result.lower_bound > 0 && !result.steps.empty())
    result.bound = std::max(1.0, result.cost / result.lower_bound);
  if (!result.steps.empty()) {
    Evaluation ev = evaluate(problem, result.steps);
    result.steps = ev.steps;
    result.expected_time = result.cost / ev.total_weight;
  }
  return result;
}

}  // namespace objsearch
