#include "objsearch/problem/compiled.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "objsearch/search/termination.hpp"

namespace objsearch {

double CompiledProblem::pick_time(int o, const Bitset& removed) const {
  for (const CompiledGrasp& g : objects[o].grasps)
    if (g.blocked_by.subset_of(removed)) return g.time;
  return -1.0;
}

CompiledProblem compile(const Problem& p) {
  CompiledProblem cp;
  cp.source = &p;
  const int n = static_cast<int>(p.objects.size());
  cp.num_objects = n;
  cp.num_keyplaces = static_cast<int>(p.keyplaces.size());
  cp.start = p.start;
  cp.travel_time = p.travel_time;
  cp.total_weight = p.total_weight();
  for (const Object& o : p.objects) {
    CompiledObject co;
    co.keyplace = o.keyplace;
    for (const Grasp& g : o.grasps) {
      CompiledGrasp cg{g.time, Bitset(n)};
      for (int b : g.blocked_by) cg.blocked_by.set(b);
      co.grasps.push_back(std::move(cg));
    }
    std::stable_sort(co.grasps.begin(), co.grasps.end(),
                     [](const CompiledGrasp& a, const CompiledGrasp& b) { return a.time < b.time; });
    co.min_time = co.grasps.front().time;
    cp.objects.push_back(std::move(co));
  }

  // Canonical key of a cell: its normalised views, sorted.
  using Key = std::vector<std::pair<int, Bitset>>;
  std::map<Key, int> group_of;
  for (std::size_t c = 0; c < p.cells.size(); ++c) {
    if ((c & 4095) == 0) StopScope::poll("compile");
    Key views;
    for (const View& v : p.cells[c].views) {
      Bitset occ(n);
      for (int o : v.occluders) occ.set(o);
      views.emplace_back(v.keyplace, std::move(occ));
    }
    std::sort(views.begin(), views.end());
    views.erase(std::unique(views.begin(), views.end()), views.end());
    Key kept;
    for (std::size_t i = 0; i < views.size(); ++i) {
      bool dominated = false;
      for (std::size_t j = 0; j < views.size() && !dominated; ++j)
        dominated = j != i && views[j].first == views[i].first &&
                    views[j].second.subset_of(views[i].second) && !(views[j].second == views[i].second);
      if (!dominated) kept.push_back(views[i]);
    }
    auto [it, fresh] = group_of.emplace(kept, static_cast<int>(cp.groups.size()));
    if (fresh) {
      CellGroup g;
      for (auto& [kp, occ] : kept) g.views.push_back(GroupView{kp, occ});
      cp.groups.push_back(std::move(g));
    }
    CellGroup& g = cp.groups[it->second];
    g.weight += p.cells[c].weight;
    g.cells.push_back(static_cast<int>(c));
  }
  return cp;
}

}  // namespace objsearch
