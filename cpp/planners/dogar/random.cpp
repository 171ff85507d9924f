#include "objsearch/planners/dogar/random.hpp"

namespace objsearch::dogar {
namespace {

/// splitmix64: a small, portable generator.
struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
};

}  // namespace

Plan random_plan(const Problem& problem, const CompiledProblem& cp, const RandomSettings& settings,
                 const Termination& termination) {
  require_single_keyplace(problem, "random");
  SubProblem sub = whole_problem(cp, "random");
  SplitMix rng{settings.seed};
  Plan plan;
  Mask removed = 0;
  double unrevealed = sub.weight;
  std::size_t left = sub.groups.size();
  while (left > 0) {
    if (termination.check(plan.stats.expanded, 0) != StopReason::none) {
      plan.status = Status::cancelled;
      plan.steps.clear();
      return plan;
    }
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

}  // namespace objsearch::dogar
