#include "objsearch/planners/dogar/astar.hpp"

#include <algorithm>
#include <limits>

#include "objsearch/error.hpp"
#include "objsearch/planners/detail/search_result.hpp"
#include "objsearch/random.hpp"
#include "objsearch/search/astar.hpp"

namespace objsearch::dogar {

namespace {

/// Precomputed data of the heuristics of one sub-problem.
class HeuristicModel {
 public:
  HeuristicModel(const SubProblem& sub, Heuristic kind) : sub_(sub), kind_(kind) {
    const int n = sub.size();
    // Rank: objects that hide little per second of picking come last in
    // Smith's order, so a joint group's weight put on them gives a larger
    // (still valid) bound. The rank is fixed, so the assignment is sticky:
    // a group keeps its object while that object remains (consistency).
    std::vector<double> alone(n, 0.0);
    for (const LocalGroup& g : sub.groups)
      if (g.views.size() == 1 && __builtin_popcountll(g.views[0]) == 1) alone[__builtin_ctzll(g.views[0])] += g.weight;
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return alone[a] / sub.min_time[a] < alone[b] / sub.min_time[b];
    });
    ranked_.resize(sub.groups.size());
    for (std::size_t g = 0; g < sub.groups.size(); ++g) {
      if (sub.groups[g].views.size() != 1) continue;
      for (int o : order)
        if (sub.groups[g].views[0] & bit(o)) ranked_[g].push_back(o);
    }
    weight_.assign(n, 0.0);
  }

  double operator()(Mask removed) const {
    if (kind_ == Heuristic::dogar) {
      double unrevealed = 0.0;
      for (std::size_t g = 0; g < sub_.groups.size(); ++g)
        if (!sub_.revealed(static_cast<int>(g), removed)) unrevealed += sub_.groups[g].weight;
      if (unrevealed == 0.0) return 0.0;
      double tmin = std::numeric_limits<double>::infinity();
      for (Mask b = sub_.all() & ~removed; b; b &= b - 1) tmin = std::min(tmin, sub_.min_time[__builtin_ctzll(b)]);
      return unrevealed * tmin;
    }
    double extra = 0.0;
    Mask jobs = 0;
    for (std::size_t g = 0; g < sub_.groups.size(); ++g) {
      const LocalGroup& group = sub_.groups[g];
      if (sub_.revealed(static_cast<int>(g), removed)) continue;
      if (group.views.size() == 1) {
        for (int o : ranked_[g])
          if (!(removed & bit(o))) {
            weight_[o] += group.weight;
            jobs |= bit(o);
            break;
          }
      } else {
        double tmin = std::numeric_limits<double>::infinity();
        for (Mask b = group.objects & ~removed; b; b &= b - 1)
          tmin = std::min(tmin, sub_.min_time[__builtin_ctzll(b)]);
        extra += group.weight * tmin;
      }
    }
    int k = 0;
    for (Mask b = jobs; b; b &= b - 1) job_[k++] = __builtin_ctzll(b);
    std::sort(job_, job_ + k, [&](int a, int b) {
      return weight_[a] * sub_.min_time[b] > weight_[b] * sub_.min_time[a];
    });
    double t = 0.0, h = extra;
    for (int i = 0; i < k; ++i) {
      int o = job_[i];
      t += sub_.min_time[o];
      h += weight_[o] * t;
      weight_[o] = 0.0;
    }
    return h;
  }

 private:
  const SubProblem& sub_;
  Heuristic kind_;
  std::vector<std::vector<int>> ranked_;
  mutable std::vector<double> weight_;
  mutable int job_[64];
};

/// The search space of Section 4.1: a state is the removed set; its
/// unrevealed weight and group count ride along (derived, not compared).
class PickDomain {
 public:
  struct State {
    Mask removed;
    double unrevealed;
    int left;
    bool operator==(const State& o) const { return removed == o.removed; }
  };
  using Action = int;

  PickDomain(const SubProblem& sub, const AStarOptions& s) : sub_(sub), settings_(s), h_(sub, s.heuristic) {}

  State start() const { return State{0, sub_.weight, static_cast<int>(sub_.groups.size())}; }
  bool is_goal(const State& s) const { return s.left == 0; }
  double heuristic(const State& s) const { return h_(s.removed); }
  std::uint64_t hash(const State& s) const { return mix64(s.removed); }

  template <class Emit>
  void successors(const State& s, Emit&& emit) const {
    Mask candidates = settings_.prune_irrelevant ? sub_.relevant(s.removed) : (sub_.all() & ~s.removed);
    for (Mask b = candidates; b; b &= b - 1) {
      int o = __builtin_ctzll(b);
      double t = sub_.pick_time(o, s.removed);
      if (t < 0) continue;
      State next{s.removed | bit(o), s.unrevealed, s.left};
      for (int g : sub_.groups_of[o])
        if (!sub_.revealed(g, s.removed) && sub_.revealed(g, next.removed)) {
          next.unrevealed -= sub_.groups[g].weight;
          --next.left;
        }
      if (next.left == 0) next.unrevealed = 0.0;
      emit(next, o, s.unrevealed * t);
    }
  }

 private:
  const SubProblem& sub_;
  AStarOptions settings_;
  HeuristicModel h_;
};

}  // namespace

double heuristic_value(const SubProblem& sub, Heuristic heuristic, Mask removed) {
  return HeuristicModel(sub, heuristic)(removed);
}

Arrangement solve_subproblem(const SubProblem& sub, const AStarOptions& settings, const Termination& termination) {
  PickDomain domain(sub, settings);
  auto r = objsearch::astar(domain, termination, settings.weight);
  Arrangement a;
  a.found = r.solution.found;
  a.order = r.solution.actions;
  a.cost = r.solution.cost;
  a.lower_bound = r.solution.lower_bound;
  a.stop = r.stop;
  a.stats = r.stats;
  return a;
}

Plan astar(const CompiledProblem& cp, const AStarOptions& options, const RunContext& ctx) {
  require_single_keyplace(cp, "astar");
  SubProblem sub = whole_problem(cp, "astar");
  Arrangement a = solve_subproblem(sub, options, ctx.termination);
  Plan plan;
  detail::record_search_stats(plan, a.stats);
  plan.lower_bound = a.lower_bound;
  plan.stop_reason = a.stop;
  if (!a.found) {
    plan.status = detail::status_without_solution(a.stop);
    if (a.stop != StopReason::none) plan.message = "no solution before the stop";
    return plan;
  }
  if (a.stop == StopReason::none && options.weight == 1.0) {
    plan.status = Status::optimal;
    plan.bound = 1.0;
  } else {
    // Weighted A*, or stopped with an incumbent: the bound is what is proven.
    plan.status = Status::bounded;
    double bound = a.lower_bound > 0 ? a.cost / a.lower_bound : Plan::kNoBound;
    if (a.stop == StopReason::none) bound = std::min(bound, options.weight);
    plan.bound = std::max(1.0, bound);
    if (a.stop != StopReason::none) plan.message = "the best plan found before the stop";
  }
  for (int o : a.order) plan.steps.push_back(Step::pick(sub.objects[o]));
  plan.cost = a.cost;
  return plan;
}

const Planner& astar_planner() {
  static const PlannerEntry<AStarOptions> entry(
      {"astar", "Dogar et al. Sec. 4: A* over removed sets; optimal", true, true},
      [] {
        ParameterSet<AStarOptions> p;
        declare_astar_parameters(p, [](AStarOptions& o) -> AStarOptions& { return o; });
        p.number("weight", &AStarOptions::weight, 1.0, Plan::kNoBound,
                 "heuristic weight; > 1 gives weighted A* (bounded suboptimal)");
        return p;
      }(),
      &astar);
  return entry;
}

}  // namespace objsearch::dogar
