#include "objsearch/planners/dogar/random.hpp"

#include "objsearch/random.hpp"

namespace objsearch::dogar {

Plan random_plan(const CompiledProblem& cp, const NoOptions&, const RunContext& ctx) {
  require_single_keyplace(cp, "random");
  SubProblem sub = whole_problem(cp, "random");
  SplitMix64 rng{ctx.seed};
  Plan plan;
  Mask removed = 0;
  double unrevealed = sub.weight;
  std::size_t left = sub.groups.size();
  while (left > 0) {
    if (stop_requested(plan, ctx)) return plan;
    int accessible[64], k = 0;
    for (Mask b = sub.all() & ~removed; b; b &= b - 1) {
      int o = __builtin_ctzll(b);
      if (sub.pick_time(o, removed) >= 0) accessible[k++] = o;
    }
    int o = accessible[rng.next() % static_cast<std::uint64_t>(k)];
    ++plan.stats.expanded;
    plan.cost += unrevealed * sub.pick_time(o, removed);
    for (int g : sub.groups_of[o])
      if (!sub.revealed(g, removed) && sub.revealed(g, removed | bit(o))) {
        unrevealed -= sub.groups[g].weight;
        --left;
      }
    if (left == 0) unrevealed = 0.0;
    removed |= bit(o);
    plan.steps.push_back(Step::pick(sub.objects[o]));
  }
  plan.status = Status::feasible;
  return plan;
}

const Planner& random_planner() {
  static const PlannerEntry<NoOptions> entry(
      {"random", "Dogar et al.'s baseline: a seeded random accessible object at each step (the run's seed)"},
      ParameterSet<NoOptions>{}, &random_plan);
  return entry;
}

}  // namespace objsearch::dogar
