#include "objsearch/planners/dogar/single_keyplace.hpp"

#include <algorithm>
#include <numeric>

#include "../disjoint_sets.hpp"
#include "objsearch/error.hpp"
#include "objsearch/planners/detail/search_result.hpp"

namespace objsearch::dogar {

double SubProblem::pick_time(int o, Mask removed) const {
  for (const LocalGrasp& g : grasps[o])
    if ((g.blocked_by & ~removed) == 0) return g.time;
  return -1.0;
}

bool SubProblem::revealed(int group, Mask removed) const {
  for (Mask v : groups[group].views)
    if ((v & ~removed) == 0) return true;
  return false;
}

double SubProblem::gain(int o, Mask removed) const {
  double w = 0.0;
  for (int g : groups_of[o])
    if (!revealed(g, removed) && revealed(g, removed | bit(o))) w += groups[g].weight;
  return w;
}

Mask SubProblem::relevant(Mask removed) const {
  Mask need = 0;
  for (int g = 0; g < static_cast<int>(groups.size()); ++g)
    if (!revealed(g, removed)) need |= groups[g].objects;
  need &= ~removed;
  for (Mask frontier = need; frontier;) {
    Mask more = 0;
    for (Mask b = frontier; b; b &= b - 1) {
      int o = __builtin_ctzll(b);
      for (const LocalGrasp& g : grasps[o]) more |= g.blocked_by;
    }
    more &= ~removed & ~need;
    need |= more;
    frontier = more;
  }
  return need;
}

void require_single_keyplace(const CompiledProblem& cp, const std::string& planner) {
  if (cp.num_keyplaces == 1) return;
  throw Error("planner '" + planner + "' takes problems with one key-place (Dogar et al.'s setting); '" +
              cp.problem().name + "' has " + std::to_string(cp.num_keyplaces) + " key-places");
}

bool stop_requested(Plan& plan, const RunContext& ctx) {
  const StopReason stop = ctx.termination.check(plan.stats.expanded, 0);
  if (stop == StopReason::none) return false;
  plan.status = objsearch::detail::status_without_solution(stop);
  plan.stop_reason = stop;
  plan.steps.clear();
  return true;
}

SubProblem make_subproblem(const CompiledProblem& cp, const std::vector<int>& objects,
                    const std::vector<int>& groups, const std::string& planner) {
  if (objects.size() > 64)
    throw Error("planner '" + planner + "': " + std::to_string(objects.size()) +
                " interacting objects; it searches at most 64 at once");
  SubProblem sp;
  sp.objects = objects;
  // Global -> local index, -1 outside: a scratch kept -1 between calls, so
  // that 20,000 one-object components do not clear 20,000 entries each.
  thread_local std::vector<int> local;
  if (local.size() < static_cast<std::size_t>(cp.num_objects)) local.resize(cp.num_objects, -1);
  struct Reset {
    const std::vector<int>& objects;
    ~Reset() {
      for (int o : objects) local[o] = -1;
    }
  } reset{objects};
  for (std::size_t i = 0; i < objects.size(); ++i) local[objects[i]] = static_cast<int>(i);
  auto to_mask = [&](const Bitset& b) {
    Mask m = 0;
    b.for_each([&](int o) { m |= bit(local[o]); });
    return m;
  };
  for (int o : objects) {
    std::vector<LocalGrasp> gs;
    for (const CompiledGrasp& g : cp.objects[o].grasps) gs.push_back({g.time, to_mask(g.blocked_by)});
    sp.grasps.push_back(std::move(gs));
    sp.min_time.push_back(cp.objects[o].min_time);
  }
  sp.groups_of.resize(objects.size());
  for (int g : groups) {
    LocalGroup lg;
    lg.weight = cp.groups[g].weight;
    for (const GroupView& v : cp.groups[g].views) {
      Mask m = to_mask(v.occluders);
      lg.views.push_back(m);
      lg.objects |= m;
    }
    for (Mask b = lg.objects; b; b &= b - 1) sp.groups_of[__builtin_ctzll(b)].push_back(static_cast<int>(sp.groups.size()));
    sp.weight += lg.weight;
    sp.groups.push_back(std::move(lg));
  }
  return sp;
}

SubProblem whole_problem(const CompiledProblem& cp, const std::string& planner) {
  std::vector<int> objects(cp.num_objects), groups(cp.groups.size());
  std::iota(objects.begin(), objects.end(), 0);
  std::iota(groups.begin(), groups.end(), 0);
  return make_subproblem(cp, objects, groups, planner);
}

std::vector<SubProblem> connected_components(const CompiledProblem& cp, const std::string& planner) {
  const int n = cp.num_objects;
  objsearch::detail::DisjointSets sets(n);
  // Set-up with no partial result: polls the run's scope (registry.cpp).
  for (int o = 0; o < n; ++o) {
    if ((o & 4095) == 4095) StopScope::poll("connected components");
    for (const CompiledGrasp& g : cp.objects[o].grasps) g.blocked_by.for_each([&](int b) { sets.unite(o, b); });
  }
  for (const CellGroup& g : cp.groups) {
    int first = -1;
    for (const GroupView& v : g.views)
      v.occluders.for_each([&](int o) {
        if (first < 0) first = o;
        else sets.unite(first, o);
      });
  }
  // Components in order of their smallest object; groups go to the
  // component of their occluders (every group has one: none is revealed at
  // the start, and the only key-place is the start).
  std::vector<int> comp_of_root(n, -1);
  std::vector<std::vector<int>> objs, grps;
  for (int o = 0; o < n; ++o) {
    int r = sets.find(o);
    if (comp_of_root[r] < 0) {
      comp_of_root[r] = static_cast<int>(objs.size());
      objs.emplace_back();
      grps.emplace_back();
    }
    objs[comp_of_root[r]].push_back(o);
  }
  for (int g = 0; g < static_cast<int>(cp.groups.size()); ++g) {
    int any = -1;
    for (const GroupView& v : cp.groups[g].views)
      v.occluders.for_each([&](int o) { any = o; });
    if (any < 0) throw Error("planner '" + planner + "': a cell group has a view without occluders");
    grps[comp_of_root[sets.find(any)]].push_back(g);
  }
  std::vector<SubProblem> out;
  for (std::size_t c = 0; c < objs.size(); ++c) {
    if ((c & 4095) == 4095) StopScope::poll("connected components");
    if (!grps[c].empty()) out.push_back(make_subproblem(cp, objs[c], grps[c], planner));
  }
  return out;
}

}  // namespace objsearch::dogar
