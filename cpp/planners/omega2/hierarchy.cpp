#include "objsearch/planners/omega2/hierarchy.hpp"

#include <set>

#include "../disjoint_sets.hpp"
#include "local_states.hpp"
#include "objsearch/error.hpp"

namespace objsearch::omega2 {
namespace {

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& b : lines) s += (s.empty() ? "" : "; ") + b;
  return s;
}

bool occluded(const CellGroup& g) {
  for (const GroupView& v : g.views)
    if (!v.occluders.none()) return true;
  return false;
}

/// The container of one group's key-places: their objects, the cells
/// hidden behind them, and where each object is picked and each view seen.
ContainerPlan group_container(const CompiledProblem& cp, const std::vector<int>& keyplaces,
                              const std::vector<int>& of_keyplace) {
  const int group = of_keyplace[keyplaces.front()];
  std::vector<int> objects, groups;
  for (int o = 0; o < cp.num_objects; ++o)
    if (of_keyplace[cp.objects[o].keyplace] == group) objects.push_back(o);
  for (int g = 0; g < static_cast<int>(cp.groups.size()); ++g)
    if (occluded(cp.groups[g]) && of_keyplace[cp.groups[g].views.front().keyplace] == group) groups.push_back(g);
  ContainerPlan plan;
  plan.keyplace = keyplaces.front();
  plan.keyplaces = keyplaces;
  plan.sub = dogar::make_subproblem(cp, objects, groups, "omega2");
  plan.weight = plan.sub.weight;
  for (int o : objects) plan.object_keyplace.push_back(cp.objects[o].keyplace);
  for (int g : groups) {
    plan.view_keyplace.emplace_back();
    for (const GroupView& v : cp.groups[g].views) plan.view_keyplace.back().push_back(v.keyplace);
  }
  return plan;
}

}  // namespace

std::string Assumptions::summary() const { return join(broken); }
std::string Assumptions::grouped_summary() const { return join(grouped); }

ContainerGroups container_groups(const CompiledProblem& cp) {
  const int K = cp.num_keyplaces;
  objsearch::detail::DisjointSets sets(K);
  std::vector<char> used(K, 0);
  for (const CompiledObject& o : cp.objects) {
    used[o.keyplace] = 1;
    for (const CompiledGrasp& g : o.grasps)
      g.blocked_by.for_each([&](int b) { sets.unite(o.keyplace, cp.objects[b].keyplace); });
  }
  const Problem& p = cp.problem();
  for (const CellGroup& g : cp.groups) {
    if (!occluded(g)) continue;
    int first = -1;  // a key-place of an occluded view: where the cell joins
    for (const GroupView& v : g.views)
      if (!v.occluders.none()) first = v.keyplace;
    for (const GroupView& v : g.views) {
      // An open view at a container joins too: it is one more place the
      // cell may be seen, on arrival (check_assumptions refuses it elsewhere).
      if (v.occluders.none() && p.keyplaces[v.keyplace].kind != KeyplaceKind::Container) continue;
      used[v.keyplace] = 1;
      sets.unite(v.keyplace, first);
      v.occluders.for_each([&](int o) { sets.unite(v.keyplace, cp.objects[o].keyplace); });
    }
  }
  ContainerGroups groups;
  groups.of_keyplace.assign(K, -1);
  std::vector<int> of_root(K, -1);
  for (int k = 0; k < K; ++k) {
    if (!used[k]) continue;
    int& id = of_root[sets.find(k)];
    if (id < 0) {
      id = static_cast<int>(groups.keyplaces.size());
      groups.keyplaces.emplace_back();
    }
    groups.of_keyplace[k] = id;
    groups.keyplaces[id].push_back(k);
  }
  return groups;
}

Assumptions check_assumptions(const CompiledProblem& cp) {
  const Problem& p = cp.problem();
  Assumptions a;
  std::set<std::string> seen;  // one line per kind of break
  auto broke = [&](std::vector<std::string>& into, const std::string& kind, const std::string& detail) {
    if (seen.insert(kind).second) into.push_back(kind + " (" + detail + ")");
  };
  for (const CellGroup& g : cp.groups) {
    bool open = false, hidden = false;
    for (const GroupView& v : g.views) (v.occluders.none() ? open : hidden) = true;
    const std::string cell = "cells[" + std::to_string(g.cells.front()) + "]";
    if (!hidden) continue;
    if (open) {
      // Seen openly from a container, it is a cell of that container's group
      // whose view there has no occluders (seen on arrival; compile drops
      // occluded views at the same key-place, so the group has two or more).
      // From a viewpoint it would make the viewpoint part of the group: not built.
      const GroupView* outside = nullptr;
      for (const GroupView& v : g.views)
        if (v.occluders.none() && p.keyplaces[v.keyplace].kind != KeyplaceKind::Container) outside = &v;
      if (outside)
        broke(a.broken, "cell both open and occluded", cell + " open from viewpoint '" + p.keyplaces[outside->keyplace].id + "'");
      else
        broke(a.grouped, "cell open from one container, occluded from another", cell);
    }
    int kp = -1;
    for (const GroupView& v : g.views) {
      if (v.occluders.none()) continue;
      if (p.keyplaces[v.keyplace].kind != KeyplaceKind::Container)
        broke(a.broken, "occluded viewpoint view", cell + " at '" + p.keyplaces[v.keyplace].id + "'");
      if (kp >= 0 && kp != v.keyplace) broke(a.grouped, "cell seen from two key-places", cell);
      kp = v.keyplace;
      v.occluders.for_each([&](int o) {
        if (p.objects[o].keyplace != v.keyplace)
          broke(a.grouped, "occluder from another container", cell + " behind '" + p.objects[o].id + "'");
      });
    }
  }
  for (std::size_t o = 0; o < p.objects.size(); ++o)
    for (const Grasp& g : p.objects[o].grasps)
      for (int b : g.blocked_by)
        if (p.objects[b].keyplace != p.objects[o].keyplace)
          broke(a.grouped, "blocking across containers", "'" + p.objects[b].id + "' blocks '" + p.objects[o].id + "'");
  if (static_cast<int>(p.keyplaces.size()) > kMaxKeyplaces)
    broke(a.broken, "too many key-places", std::to_string(p.keyplaces.size()) + " > " + std::to_string(kMaxKeyplaces));
  // A container group of several key-places is searched object by object
  // over its exact states: it must fit. (Only when the rest holds: the
  // groups mean nothing otherwise.)
  if (a.broken.empty() && !a.grouped.empty()) {
    const ContainerGroups groups = container_groups(cp);
    for (const std::vector<int>& kps : groups.keyplaces) {
      if (kps.size() < 2) continue;
      std::string where;
      for (int k : kps) where += (where.empty() ? "'" : ", '") + p.keyplaces[k].id + "'";
      const ContainerPlan plan = group_container(cp, kps, groups.of_keyplace);
      if (plan.sub.size() > kMaxGroupObjects || plan.sub.groups.size() > 64) {
        broke(a.broken, "container group too large",
              where + ": " + std::to_string(plan.sub.size()) + " objects, " + std::to_string(plan.sub.groups.size()) +
                  " cell groups (at most " + std::to_string(kMaxGroupObjects) + " and 64)");
      } else if (!detail::local_states(plan, kMaxGroupStates).complete) {
        broke(a.broken, "container group too large",
              where + ": more than " + std::to_string(kMaxGroupStates) + " states");
      }
    }
  }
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
  for (const CellGroup& group : cp.groups) {
    if (occluded(group)) continue;
    NavGroup nav{group.weight, 0};
    for (const GroupView& v : group.views) nav.keyplaces |= std::uint64_t{1} << v.keyplace;
    h.nav.push_back(nav);
  }
  // Containers in order of their (first) key-place; one per container group.
  const ContainerGroups groups = container_groups(cp);
  int slots = 0;  // progress bytes of the search state: two for a group of several key-places
  for (int k = 0; k < cp.num_keyplaces; ++k) {
    const int id = groups.of_keyplace[k];
    if (id < 0 || groups.keyplaces[id].front() != k) continue;
    ContainerPlan plan = group_container(cp, groups.keyplaces[id], groups.of_keyplace);
    if (plan.sub.groups.empty()) continue;
    slots += plan.multi_keyplace() ? 2 : 1;
    if (static_cast<int>(h.containers.size()) + 1 > kMaxContainers || slots > kMaxContainers + 1)
      throw Error("Omega^2: more than " + std::to_string(kMaxContainers) + " containers with hidden cells");
    if (plan.multi_keyplace()) {
      if (plan.sub.size() > kMaxGroupObjects)
        throw Error("Omega^2: container group at '" + p.keyplaces[k].id + "' has more than " +
                    std::to_string(kMaxGroupObjects) + " objects");
      plan.by_object = true;  // no plan of its own: where a cell is seen depends on where the robot stands
      h.containers.push_back(std::move(plan));
      continue;
    }
    dogar::Arrangement a = dogar::solve_subproblem(plan.sub, options, termination);
    h.intra_expansions += a.stats.expanded;
    if (!a.found && a.stop != StopReason::none)  // plan() turns it into a plan that says so
      throw Stopped(a.stop, "Omega^2: stopped (" + std::string(to_string(a.stop)) + ") before the plan of container '" +
                                p.keyplaces[k].id + "' was found");
    if (!a.found) throw Error("Omega^2: container '" + p.keyplaces[k].id + "' has no plan");
    plan.optimal = a.stop == StopReason::none;
    dogar::Mask removed = 0;
    for (int o : a.order) {
      plan.objects.push_back(plan.sub.objects[o]);
      plan.time.push_back(plan.sub.pick_time(o, removed));
      plan.gain.push_back(plan.sub.gain(o, removed));
      removed |= dogar::bit(o);
    }
    plan.by_object = plan.sub.size() <= kMaxByObjectContainer &&
                     (exact == ExactContainers::all ||
                      (exact == ExactContainers::alternatives && has_alternatives(plan.sub)));
    h.containers.push_back(std::move(plan));
  }
  return h;
}

}  // namespace objsearch::omega2
