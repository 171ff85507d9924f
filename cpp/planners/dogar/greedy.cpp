#include "objsearch/planners/dogar/greedy.hpp"

namespace objsearch::dogar {

Plan greedy(const CompiledProblem& cp, const NoOptions&, const RunContext& ctx) {
  require_single_keyplace(cp, "greedy");
  SubProblem sub = whole_problem(cp, "greedy");
  Plan plan;
  Mask removed = 0;
  double unrevealed = sub.weight;
  std::size_t left = sub.groups.size();
  while (left > 0) {
    if (stop_requested(plan, ctx)) return plan;
    int best = -1;
    double best_u = -1.0, best_v = -1.0, best_t = 0.0;
    for (Mask b = sub.relevant(removed); b; b &= b - 1) {
      int o = __builtin_ctzll(b);
      double t = sub.pick_time(o, removed);
      if (t < 0) continue;
      double v = sub.gain(o, removed), u = v / t;
      if (u > best_u || (u == best_u && v > best_v)) {
        best = o;
        best_u = u;
        best_v = v;
        best_t = t;
      }
    }
    ++plan.stats.expanded;
    plan.cost += unrevealed * best_t;
    for (int g : sub.groups_of[best])
      if (!sub.revealed(g, removed) && sub.revealed(g, removed | bit(best))) --left;
    removed |= bit(best);
    unrevealed = left == 0 ? 0.0 : unrevealed - best_v;
    plan.steps.push_back(Step::pick(sub.objects[best]));
  }
  plan.status = Status::feasible;
  return plan;
}

const Planner& greedy_planner() {
  static const PlannerEntry<NoOptions> entry(
      {"greedy", "Dogar et al. Sec. 3: largest utility V/T first (Definition 5)"}, ParameterSet<NoOptions>{}, &greedy);
  return entry;
}

}  // namespace objsearch::dogar
