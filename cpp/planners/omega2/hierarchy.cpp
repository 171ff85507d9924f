#include "objsearch/planners/omega2/hierarchy.hpp"

#include <set>

#include "objsearch/error.hpp"

namespace objsearch::omega2 {

std::string Assumptions::summary() const {
  std::string s;
  for (const std::string& b : broken) s += (s.empty() ? "" : "; ") + b;
  return s;
}

Assumptions check_assumptions(const CompiledProblem& cp) {
  const Problem& p = cp.problem();
  Assumptions a;
  std::set<std::string> seen;  // one line per kind of break
  auto broke = [&](const std::string& kind, const std::string& detail) {
    if (seen.insert(kind).second) a.broken.push_back(kind + " (" + detail + ")");
  };
  for (const CellGroup& g : cp.groups) {
    bool open = false, occluded = false;
    for (const GroupView& v : g.views) (v.occluders.none() ? open : occluded) = true;
    const std::string cell = "cells[" + std::to_string(g.cells.front()) + "]";
    if (open && occluded) broke("cell both open and occluded", cell);
    if (!occluded) continue;
    int kp = -1;
    for (const GroupView& v : g.views) {
      if (v.occluders.none()) continue;
      if (p.keyplaces[v.keyplace].kind != KeyplaceKind::Container)
        broke("occluded viewpoint view", cell + " at '" + p.keyplaces[v.keyplace].id + "'");
      if (kp >= 0 && kp != v.keyplace) broke("cell seen from two key-places", cell);
      kp = v.keyplace;
      v.occluders.for_each([&](int o) {
        if (p.objects[o].keyplace != v.keyplace)
          broke("occluder from another container", cell + " behind '" + p.objects[o].id + "'");
      });
    }
  }
  for (std::size_t o = 0; o < p.objects.size(); ++o)
    for (const Grasp& g : p.objects[o].grasps)
      for (int b : g.blocked_by)
        if (p.objects[b].keyplace != p.objects[o].keyplace)
          broke("blocking across containers", "'" + p.objects[b].id + "' blocks '" + p.objects[o].id + "'");
  if (static_cast<int>(p.keyplaces.size()) > kMaxKeyplaces)
    broke("too many key-places", std::to_string(p.keyplaces.size()) + " > " + std::to_string(kMaxKeyplaces));
  return a;
}

bool has_alternatives(const dogar::SubProblem& sub) {
  for (const auto& grasps : sub.grasps)
    if (grasps.size() > 1) return true;
  for (const dogar::LocalGroup& g : sub.groups)
    if (g.views.size() > 1) return true;
  return false;
}

Hierarchy build_hierarchy(const CompiledProblem& cp, const dogar::AStarOptions& options,
                          const Termination& termination, ExactContainers exact) {
  const Problem& p = cp.problem();
  Hierarchy h;
  h.num_keyplaces = cp.num_keyplaces;
  h.start = cp.start;
  h.travel = cp.travel_time;
  h.total_weight = cp.total_weight;
  std::vector<std::vector<int>> objects(cp.num_keyplaces), groups(cp.num_keyplaces);
  for (int o = 0; o < cp.num_objects; ++o) objects[cp.objects[o].keyplace].push_back(o);
  for (int g = 0; g < static_cast<int>(cp.groups.size()); ++g) {
    const CellGroup& group = cp.groups[g];
    if (group.views.front().occluders.none()) {
      NavGroup nav{group.weight, 0};
      for (const GroupView& v : group.views) nav.keyplaces |= std::uint64_t{1} << v.keyplace;
      h.nav.push_back(nav);
    } else {
      groups[group.views.front().keyplace].push_back(g);
    }
  }
  int containers = 0;
  for (int k = 0; k < cp.num_keyplaces; ++k) {
    if (groups[k].empty()) continue;
    if (++containers > kMaxContainers)
      throw Error("Omega^2: more than " + std::to_string(kMaxContainers) + " containers with hidden cells");
    dogar::SubProblem sub = dogar::make_subproblem(cp, objects[k], groups[k], "omega2");
    dogar::Arrangement a = dogar::solve_subproblem(sub, options, termination);
    h.intra_expansions += a.stats.expanded;
    if (!a.found && a.stop != StopReason::none)  // plan() turns it into a plan that says so
      throw Stopped(a.stop, "Omega^2: stopped (" + std::string(to_string(a.stop)) + ") before the plan of container '" +
                                p.keyplaces[k].id + "' was found");
    if (!a.found) throw Error("Omega^2: container '" + p.keyplaces[k].id + "' has no plan");
    ContainerPlan plan;
    plan.keyplace = k;
    plan.weight = sub.weight;
    plan.optimal = a.stop == StopReason::none;
    dogar::Mask removed = 0;
    for (int o : a.order) {
      plan.objects.push_back(sub.objects[o]);
      plan.time.push_back(sub.pick_time(o, removed));
      plan.gain.push_back(sub.gain(o, removed));
      removed |= dogar::bit(o);
    }
    plan.by_object = sub.size() <= kMaxByObjectContainer &&
                     (exact == ExactContainers::all ||
                      (exact == ExactContainers::alternatives && has_alternatives(sub)));
    plan.sub = std::move(sub);
    h.containers.push_back(std::move(plan));
  }
  return h;
}

}  // namespace objsearch::omega2
