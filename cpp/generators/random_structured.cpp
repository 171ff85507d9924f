#include "objsearch/generators/random_structured.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "objsearch/error.hpp"
#include "objsearch/problem/validate.hpp"

namespace objsearch::generators {

Problem random_structured(std::uint64_t seed, const RandomStructuredOptions& opt) {
  if (opt.num_objects < 1 || opt.num_objects > 64) throw Error("random_structured: num_objects must be in 1..64");
  if (!(opt.min_time > 0) || !(opt.max_time >= opt.min_time))
    throw Error("random_structured: need 0 < min_time <= max_time");
  Rng rng(seed * 0x2545F4914F6CDD1DULL + 17);
  const int n = opt.num_objects;
  Problem p;
  p.name = "random-structured-" + std::to_string(n) + (opt.connected ? "-connected" : "") + "-" + std::to_string(seed);
  p.keyplaces.push_back({"shelf", KeyplaceKind::Container});
  p.start = 0;
  p.travel_time = {{0.0}};
  // A random order: blocks go only from earlier to later objects (no cycles).
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  for (int i = n - 1; i > 0; --i) std::swap(order[i], order[rng.below(i + 1)]);
  for (int i = 0; i < n; ++i) {
    Object o;
    o.id = "o" + std::to_string(i);
    o.keyplace = 0;
    o.grasps.push_back({std::round(rng.uniform(opt.min_time, opt.max_time) * 100) / 100, {}});
    p.objects.push_back(o);
  }
  auto add_cell = [&](std::vector<int> occ) {
    std::sort(occ.begin(), occ.end());
    occ.erase(std::unique(occ.begin(), occ.end()), occ.end());
    Cell c;
    c.weight = std::round(rng.uniform(0.1, 10.0) * 1000) / 1000;
    c.views.push_back({0, occ});
    p.cells.push_back(c);
  };
  for (int pos = 0; pos < n; ++pos) {
    int o = order[pos];
    std::set<int> blockers;
    for (int q = 0; q < pos; ++q)
      if (rng.chance(opt.p_block)) blockers.insert(order[q]);
    bool linked = !blockers.empty();
    if (opt.connected && pos > 0 && !linked) {
      int other = order[rng.below(pos)];
      if (rng.chance(0.5)) {
        blockers.insert(other);
      } else {
        add_cell({o, other});
      }
    }
    p.objects[o].grasps[0].blocked_by.assign(blockers.begin(), blockers.end());
    if (!blockers.empty() && rng.chance(opt.p_grasps)) {
      // A slower grasp that avoids the blockers (partly or entirely).
      Grasp slow{std::round((p.objects[o].grasps[0].time + rng.uniform(1.0, 8.0)) * 100) / 100, {}};
      for (int b : blockers)
        if (rng.chance(0.3)) slow.blocked_by.push_back(b);
      p.objects[o].grasps.push_back(slow);
      p.objects[o].has_grasp_list = true;
    }
    int alone = rng.below(3);  // 0..2 cells hidden by o alone
    for (int k = 0; k < alone; ++k) add_cell({o});
  }
  int joint = static_cast<int>(opt.joint_cells * n + 0.5);
  for (int k = 0; k < joint && n >= 2; ++k) {
    int a = rng.below(n), b = rng.below(n);
    if (a == b) continue;
    std::vector<int> occ = {a, b};
    if (n >= 3 && rng.chance(0.3)) occ.push_back(rng.below(n));
    add_cell(occ);
  }
  if (p.cells.empty()) add_cell({rng.below(n)});
  for (Cell& c : p.cells)
    if (rng.chance(opt.p_multiview)) {
      std::vector<int> alt = {rng.below(n)};
      if (rng.chance(0.5)) alt.push_back(rng.below(n));
      std::sort(alt.begin(), alt.end());
      alt.erase(std::unique(alt.begin(), alt.end()), alt.end());
      c.views.push_back({0, alt});
    }
  validate(p, p.name);
  return p;
}

Problem side_by_side(const std::vector<Problem>& parts, const std::string& name) {
  Problem p;
  p.name = name;
  p.keyplaces.push_back({"shelf", KeyplaceKind::Container});
  p.travel_time = {{0.0}};
  for (std::size_t s = 0; s < parts.size(); ++s) {
    const Problem& part = parts[s];
    if (!part.single_keyplace()) throw Error("side_by_side: part " + std::to_string(s) + " has several key-places");
    const int offset = static_cast<int>(p.objects.size());
    for (Object o : part.objects) {
      o.id = "s" + std::to_string(s) + "_" + o.id;
      o.keyplace = 0;
      for (Grasp& g : o.grasps)
        for (int& b : g.blocked_by) b += offset;
      p.objects.push_back(o);
    }
    for (Cell c : part.cells) {
      for (View& v : c.views) {
        v.keyplace = 0;
        for (int& o : v.occluders) o += offset;
      }
      p.cells.push_back(c);
    }
  }
  validate(p, name);
  return p;
}

}  // namespace objsearch::generators
