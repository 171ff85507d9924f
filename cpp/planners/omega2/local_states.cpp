#include "local_states.hpp"

#include <algorithm>
#include <unordered_map>

namespace objsearch::omega2::detail {

dogar::Mask worth_picking(const dogar::SubProblem& sub, dogar::Mask removed, std::uint64_t unseen) {
  dogar::Mask need = 0;
  for (std::uint64_t b = unseen; b; b &= b - 1) need |= sub.groups[__builtin_ctzll(b)].objects;
  need &= ~removed;
  for (dogar::Mask frontier = need; frontier;) {
    dogar::Mask more = 0;
    for (dogar::Mask b = frontier; b; b &= b - 1)
      for (const dogar::LocalGrasp& g : sub.grasps[__builtin_ctzll(b)]) more |= g.blocked_by;
    more &= ~removed & ~need;
    need |= more;
    frontier = more;
  }
  return need;
}

LocalStates local_states(const ContainerPlan& plan, int cap) {
  const dogar::SubProblem& sub = plan.sub;
  const int n = sub.size(), m = static_cast<int>(plan.keyplaces.size());
  const int G = static_cast<int>(sub.groups.size());
  auto slot_of = [&](int k) {
    return static_cast<int>(std::find(plan.keyplaces.begin(), plan.keyplaces.end(), k) - plan.keyplaces.begin());
  };
  std::vector<int> object_slot(n);
  for (int o = 0; o < n; ++o) object_slot[o] = slot_of(plan.object_keyplace[o]);
  std::vector<std::vector<int>> view_slot(G);
  for (int g = 0; g < G; ++g)
    for (int k : plan.view_keyplace[g]) view_slot[g].push_back(slot_of(k));
  const std::uint64_t all = G == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << G) - 1;
  // Standing at `slot` with `removed` gone: every view there that is clear.
  auto look = [&](dogar::Mask removed, std::uint64_t seen, int slot) {
    for (int g = 0; g < G; ++g) {
      if (seen >> g & 1) continue;
      for (std::size_t v = 0; v < view_slot[g].size(); ++v)
        if (view_slot[g][v] == slot && (sub.groups[g].views[v] & ~removed) == 0) {
          seen |= std::uint64_t{1} << g;
          break;
        }
    }
    return seen;
  };
  struct KeyHash {
    std::size_t operator()(const std::pair<dogar::Mask, std::uint64_t>& k) const {
      return std::hash<std::uint64_t>()(k.first * 0x9E3779B97F4A7C15ULL ^ k.second);
    }
  };
  std::unordered_map<std::pair<dogar::Mask, std::uint64_t>, int, KeyHash> index;
  LocalStates ls;
  auto add = [&](dogar::Mask removed, std::uint64_t seen) -> int {
    auto [it, fresh] = index.emplace(std::make_pair(removed, seen), ls.size());
    if (fresh) {
      if (ls.size() >= cap) {
        ls.complete = false;
        return -1;
      }
      ls.removed.push_back(removed);
      ls.seen.push_back(seen);
    }
    return it->second;
  };
  add(0, 0);
  for (int i = 0; i < ls.size() && ls.complete; ++i) {
    const dogar::Mask removed = ls.removed[i];
    const std::uint64_t seen = ls.seen[i];
    for (int j = 0; j < m; ++j) ls.after_arrival.push_back(add(removed, look(removed, seen, j)));
    const dogar::Mask worth = worth_picking(sub, removed, all & ~seen);
    for (int o = 0; o < n; ++o) {
      if (!(worth >> o & 1) || sub.pick_time(o, removed) < 0) {
        ls.after_pick.push_back(-1);
        continue;
      }
      const int j = object_slot[o];
      const dogar::Mask after = removed | dogar::bit(o);
      ls.after_pick.push_back(add(after, look(after, seen, j)));  // what was clear before still is
    }
  }
  return ls;
}

}  // namespace objsearch::omega2::detail
