#include "objsearch/planners/dogar/connected_components.hpp"

#include <algorithm>
#include <cmath>

#include "objsearch/planners/detail/search_result.hpp"

namespace objsearch::dogar {
namespace {

struct ComponentOrder {
  std::vector<int> objects;  ///< global indices, in the component's optimal order
  std::vector<double> gain;  ///< weight revealed by each step
  std::vector<double> time;  ///< duration of each step
  std::size_t next = 0;      ///< first object not merged yet
};

bool nearly_equal(double a, double b) { return std::fabs(a - b) <= 1e-12 * std::max(std::fabs(a), std::fabs(b)); }

/// Utility of the steps [from, from + len) of a component.
double utility(const ComponentOrder& c, std::size_t from, std::size_t len) {
  double v = 0.0, t = 0.0;
  for (std::size_t i = from; i < from + len; ++i) {
    v += c.gain[i];
    t += c.time[i];
  }
  return v / t;
}

/// Length of the best proper prefix of [from, from + len), 0 when len == 1.
std::size_t best_proper_prefix(const ComponentOrder& c, std::size_t from, std::size_t len) {
  std::size_t best = 0;
  double best_u = -1.0;
  for (std::size_t l = 1; l < len; ++l) {
    double u = utility(c, from, l);
    if (u > best_u && !nearly_equal(u, best_u)) {
      best = l;
      best_u = u;
    }
  }
  return best;
}

/// True when prefix a (of component ca) beats prefix b (of cb) on a tie of
/// their utilities, by footnote 2's recursive rule.
bool wins_tie(const ComponentOrder& ca, std::size_t la, const ComponentOrder& cb, std::size_t lb) {
  std::size_t pa = best_proper_prefix(ca, ca.next, la), pb = best_proper_prefix(cb, cb.next, lb);
  while (pa > 0 && pb > 0) {
    double ua = utility(ca, ca.next, pa), ub = utility(cb, cb.next, pb);
    if (!nearly_equal(ua, ub)) return ua > ub;
    pa = best_proper_prefix(ca, ca.next, pa);
    pb = best_proper_prefix(cb, cb.next, pb);
  }
  if ((pa > 0) != (pb > 0)) return pa > 0;
  return la < lb;
}

}  // namespace

Plan connected_components_plan(const CompiledProblem& cp, const ComponentsOptions& options, const RunContext& ctx) {
  require_single_keyplace(cp, "connected-components");
  std::vector<SubProblem> subs = connected_components(cp, "connected-components");
  Plan plan;
  std::vector<ComponentOrder> orders;
  std::size_t largest = 0;
  for (const SubProblem& sub : subs) {
    largest = std::max<std::size_t>(largest, sub.objects.size());
    Arrangement a = solve_subproblem(sub, options.astar, ctx.termination);
    detail::record_search_stats(plan, a.stats);
    if (a.stop != StopReason::none || !a.found) {
      plan.status = detail::status_without_solution(a.stop);
      plan.stop_reason = a.stop;
      plan.message = "a component of " + std::to_string(sub.objects.size()) + " objects was not solved";
      return plan;
    }
    ComponentOrder c;
    Mask removed = 0;
    for (int o : a.order) {
      c.objects.push_back(sub.objects[o]);
      c.time.push_back(sub.pick_time(o, removed));
      c.gain.push_back(sub.gain(o, removed));
      removed |= bit(o);
    }
    orders.push_back(std::move(c));
  }
  plan.stats.counters["components"] = static_cast<double>(subs.size());
  plan.stats.counters["largest_component"] = static_cast<double>(largest);

  double unrevealed = cp.total_weight;
  auto take = [&](ComponentOrder& c, std::size_t len) {
    for (std::size_t i = c.next; i < c.next + len; ++i) {
      plan.cost += unrevealed * c.time[i];
      unrevealed -= c.gain[i];
      plan.steps.push_back(Step::pick(c.objects[i]));
    }
    c.next += len;
  };
  // The merge scans every component per step (quadratic: 20,000 independent
  // objects take seconds), so it reads the clock too; stopped, it appends
  // what is left component by component: a complete plan, worse, said so.
  for (std::size_t merges = 0;; ++merges) {
    if ((merges & 63) == 63) {
      if (const StopReason stop = ctx.termination.check_now(); stop != StopReason::none) {
        for (ComponentOrder& c : orders) take(c, c.objects.size() - c.next);
        plan.status = Status::feasible;
        plan.stop_reason = stop;
        plan.message = std::string("stopped (") + to_string(stop) + ") while merging the components: the rest " +
                       "appended in component order, not by utility";
        return plan;
      }
    }
    int best_c = -1;
    std::size_t best_len = 0;
    double best_u = -1.0;
    for (std::size_t ci = 0; ci < orders.size(); ++ci) {
      const ComponentOrder& c = orders[ci];
      double v = 0.0, t = 0.0;
      for (std::size_t l = 1; c.next + l <= c.objects.size(); ++l) {
        v += c.gain[c.next + l - 1];
        t += c.time[c.next + l - 1];
        double u = v / t;
        bool better = best_c < 0 || (u > best_u && !nearly_equal(u, best_u)) ||
                      (nearly_equal(u, best_u) && wins_tie(c, l, orders[best_c], best_len));
        if (better) {
          best_c = static_cast<int>(ci);
          best_len = l;
          best_u = u;
        }
      }
    }
    if (best_c < 0) break;
    take(orders[best_c], best_len);
  }
  // Dogar et al. prove optimality only in part (Theorem 3 rests on an
  // unproven step), so the result claims no more than feasibility.
  plan.status = Status::feasible;
  plan.message = "not proven optimal: Dogar et al.'s Theorem 3 is a partial proof (docs/planners.md has what the tests found)";
  return plan;
}

const Planner& connected_components_planner() {
  static const PlannerEntry<ComponentsOptions> entry(
      {"connected-components",
       "Dogar et al. Sec. 5, Algorithm 1: A* per connected component, merged by collective utility"},
      [] {
        ParameterSet<ComponentsOptions> p;
        declare_astar_parameters(p, [](ComponentsOptions& o) -> AStarOptions& { return o.astar; });
        return p;
      }(),
      &connected_components_plan);
  return entry;
}

}  // namespace objsearch::dogar
