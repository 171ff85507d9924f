#include "objsearch/planners/omega2/baselines.hpp"

#include <algorithm>
#include <limits>

#include "objsearch/error.hpp"
#include "objsearch/problem/evaluate.hpp"

namespace objsearch::omega2 {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Hierarchy require_hierarchy(const CompiledProblem& cp, const std::string& planner, const Termination& termination) {
  // Dogar's merge needs each container's own plan: one key-place each.
  Assumptions a = check_assumptions(cp);
  if (!a.independent())
    throw Error("planner '" + planner + "' needs independent containers; '" + cp.problem().name + "' breaks: " +
                a.summary() + (a.broken.empty() || a.grouped.empty() ? "" : "; ") + a.grouped_summary() +
                " (flat-astar and exact take any problem)");
  return build_hierarchy(cp, dogar::AStarOptions{}, termination);
}

/// Where the robot is and what it has seen, stepping through a hierarchy.
struct Walk {
  const Hierarchy& h;
  int at;
  std::uint64_t visited;
  std::vector<int> progress;
  std::vector<Step> steps;

  explicit Walk(const Hierarchy& hierarchy)
      : h(hierarchy), at(hierarchy.start), visited(std::uint64_t{1} << hierarchy.start),
        progress(hierarchy.containers.size(), 0) {}

  /// Open weight that arriving at k would reveal now.
  double open_gain(int k) const {
    double w = 0;
    for (const NavGroup& g : h.nav)
      if (!(g.keyplaces & visited) && (g.keyplaces >> k & 1)) w += g.weight;
    return w;
  }
  bool nav_done() const {
    for (const NavGroup& g : h.nav)
      if (!(g.keyplaces & visited)) return false;
    return true;
  }
  bool done() const {
    for (std::size_t c = 0; c < h.containers.size(); ++c)
      if (progress[c] < static_cast<int>(h.containers[c].objects.size())) return false;
    return nav_done();
  }
  void go(int k) {
    if (k == at) return;
    steps.push_back(Step::move(k));
    at = k;
    visited |= std::uint64_t{1} << k;
  }
  void take(std::size_t c, int count) {
    go(h.containers[c].keyplace);
    for (int i = 0; i < count; ++i) steps.push_back(Step::pick(h.containers[c].objects[progress[c]++]));
  }
};

Plan finish(const Problem& p, std::vector<Step> steps) {
  Plan plan;
  Evaluation ev = evaluate(p, steps);
  plan.steps = std::move(steps);
  plan.cost = ev.cost;
  plan.status = Status::feasible;
  return plan;
}

/// Shortest open path from `from` through every target (Held-Karp).
std::vector<int> exact_tour(const std::vector<std::vector<double>>& d, int from, const std::vector<int>& targets) {
  const int m = static_cast<int>(targets.size());
  const std::size_t full = std::size_t{1} << m;
  std::vector<double> best(full * m, kInf);
  std::vector<int> parent(full * m, -1);
  for (int i = 0; i < m; ++i) best[(std::size_t{1} << i) * m + i] = d[from][targets[i]];
  for (std::size_t set = 1; set < full; ++set)
    for (int last = 0; last < m; ++last) {
      double b = best[set * m + last];
      if (!(set >> last & 1) || b == kInf) continue;
      for (int next = 0; next < m; ++next) {
        if (set >> next & 1) continue;
        std::size_t to = set | (std::size_t{1} << next);
        double c = b + d[targets[last]][targets[next]];
        if (c < best[to * m + next]) {
          best[to * m + next] = c;
          parent[to * m + next] = last;
        }
      }
    }
  int last = 0;
  for (int i = 1; i < m; ++i)
    if (best[(full - 1) * m + i] < best[(full - 1) * m + last]) last = i;
  std::vector<int> tour;
  for (std::size_t set = full - 1; last >= 0;) {
    tour.push_back(targets[last]);
    int prev = parent[set * m + last];
    set &= ~(std::size_t{1} << last);
    last = prev;
  }
  std::reverse(tour.begin(), tour.end());
  return tour;
}

double path_length(const std::vector<std::vector<double>>& d, int from, const std::vector<int>& tour) {
  double len = 0;
  int at = from;
  for (int k : tour) {
    len += d[at][k];
    at = k;
  }
  return len;
}

/// Nearest neighbour, then 2-opt moves until none shortens the open path.
std::vector<int> heuristic_tour(const std::vector<std::vector<double>>& d, int from, std::vector<int> left) {
  std::vector<int> tour;
  int at = from;
  while (!left.empty()) {
    auto it = std::min_element(left.begin(), left.end(), [&](int a, int b) { return d[at][a] < d[at][b]; });
    at = *it;
    tour.push_back(at);
    left.erase(it);
  }
  for (bool better = true; better;) {
    better = false;
    for (std::size_t i = 0; i + 1 < tour.size(); ++i)
      for (std::size_t j = i + 1; j < tour.size(); ++j) {
        std::vector<int> t = tour;
        std::reverse(t.begin() + i, t.begin() + j + 1);
        if (path_length(d, from, t) < path_length(d, from, tour) - 1e-12) {
          tour = std::move(t);
          better = true;
        }
      }
  }
  return tour;
}

}  // namespace

Plan dogar_greedy(const CompiledProblem& cp, const NoOptions&, const RunContext& ctx) {
  Hierarchy h = require_hierarchy(cp, "dogar-greedy", ctx.termination);
  Walk w(h);
  while (!w.done()) {
    double best_u = -1;
    int best_kp = -1, best_c = -1, best_len = 0;
    for (int k = 0; k < h.num_keyplaces; ++k) {
      if (k == w.at) continue;
      double v = w.open_gain(k), t = h.travel[w.at][k];
      if (v <= 0) continue;
      double u = t > 0 ? v / t : kInf;
      if (u > best_u) best_u = u, best_kp = k, best_c = -1;
    }
    for (std::size_t c = 0; c < h.containers.size(); ++c) {
      const ContainerPlan& plan = h.containers[c];
      int k = plan.keyplace;
      double v = k == w.at ? 0.0 : w.open_gain(k), t = h.travel[w.at][k];
      for (int i = w.progress[c]; i < static_cast<int>(plan.objects.size()); ++i) {
        v += plan.gain[i];
        t += plan.time[i];
        double u = v / t;
        if (u > best_u) best_u = u, best_kp = -1, best_c = static_cast<int>(c), best_len = i + 1 - w.progress[c];
      }
    }
    if (best_c >= 0) w.take(best_c, best_len);
    else w.go(best_kp);
  }
  Plan plan = finish(cp.problem(), w.steps);
  plan.stats.expanded = static_cast<long long>(w.steps.size());
  return plan;
}

Plan dogar_tsp(const CompiledProblem& cp, const NoOptions&, const RunContext& ctx) {
  Hierarchy h = require_hierarchy(cp, "dogar-tsp", ctx.termination);
  std::vector<int> targets;
  std::uint64_t seen = 0;
  for (const ContainerPlan& c : h.containers) seen |= std::uint64_t{1} << c.keyplace;
  for (const NavGroup& g : h.nav) seen |= g.keyplaces;
  for (int k = 0; k < h.num_keyplaces; ++k)
    if ((seen >> k & 1) && k != h.start) targets.push_back(k);
  const bool exact = static_cast<int>(targets.size()) <= kExactTourKeyplaces;
  std::vector<int> tour = targets.empty() ? std::vector<int>{}
                          : exact         ? exact_tour(h.travel, h.start, targets)
                                          : heuristic_tour(h.travel, h.start, targets);
  Walk w(h);
  // A container at the start is finished first (Dogar's setting: the only
  // key-place is the start, and the tour is empty).
  for (std::size_t c = 0; c < h.containers.size(); ++c)
    if (h.containers[c].keyplace == h.start) w.take(c, static_cast<int>(h.containers[c].objects.size()));
  for (int k : tour) {
    if (w.done()) break;
    bool container = false;
    for (std::size_t c = 0; c < h.containers.size(); ++c)
      if (h.containers[c].keyplace == k) {
        container = true;
        w.take(c, static_cast<int>(h.containers[c].objects.size()) - w.progress[c]);
      }
    if (!container && w.open_gain(k) > 0) w.go(k);
  }
  Plan plan = finish(cp.problem(), w.steps);
  plan.stats.counters["tour_length_s"] = path_length(h.travel, h.start, tour);
  plan.stats.counters["tour_exact"] = exact ? 1.0 : 0.0;
  plan.message = exact ? "exact least-time tour (Held-Karp)" : "heuristic tour: nearest neighbour + 2-opt";
  return plan;
}

const Planner& dogar_greedy_planner() {
  static const PlannerEntry<NoOptions> entry(
      {"dogar-greedy",
       "Cho et al.'s baseline: Dogar's greedy merge of container plans with travel time added (independent "
       "containers)",
       false},
      ParameterSet<NoOptions>{}, &dogar_greedy);
  return entry;
}

const Planner& dogar_tsp_planner() {
  static const PlannerEntry<NoOptions> entry(
      {"dogar-tsp",
       "Cho et al.'s baseline: least-time tour of the key-places, each container finished on arrival (independent "
       "containers)",
       false},
      ParameterSet<NoOptions>{}, &dogar_tsp);
  return entry;
}

}  // namespace objsearch::omega2
