#include "objsearch/problem/evaluate.hpp"

#include <algorithm>
#include <utility>
#include <vector>

#include "objsearch/error.hpp"

namespace objsearch {

Evaluation evaluate(const Problem& p, const std::vector<Step>& steps) {
  const std::size_t n = p.objects.size(), C = p.cells.size();
  Evaluation ev;
  ev.total_weight = p.total_weight();
  ev.reveal_time.assign(C, -1.0);
  std::vector<char> removed(n, 0);
  int at = p.start;
  double now = 0.0, unrevealed = ev.total_weight;
  std::size_t left = C;

  // A view is ready once its occluders are all removed; a cell is revealed
  // when the robot stands at a ready view's key-place. Kept incrementally
  // (each removal readies the views it was the last occluder of) so that a
  // plan of 20,000 steps over 20,000 cells is not a scan of every cell per
  // step; the cells revealed in one step are summed in index order, as a
  // scan would.
  std::vector<std::pair<int, int>> view_of;  // (cell, view) per view id
  std::vector<int> missing;                  // occluders not yet removed, per view id
  std::vector<std::vector<int>> views_with(n), ready(p.keyplaces.size());
  for (std::size_t c = 0; c < C; ++c)
    for (std::size_t v = 0; v < p.cells[c].views.size(); ++v) {
      const View& view = p.cells[c].views[v];
      const int id = static_cast<int>(view_of.size());
      view_of.emplace_back(static_cast<int>(c), static_cast<int>(v));
      std::vector<int> occluders = view.occluders;
      std::sort(occluders.begin(), occluders.end());
      occluders.erase(std::unique(occluders.begin(), occluders.end()), occluders.end());
      for (int o : occluders)
        if (o >= 0 && static_cast<std::size_t>(o) < n) views_with[o].push_back(id);
      missing.push_back(static_cast<int>(occluders.size()));
      if (occluders.empty() && view.keyplace >= 0 && static_cast<std::size_t>(view.keyplace) < ready.size())
        ready[view.keyplace].push_back(id);
    }
  auto remove = [&](int o) {
    removed[o] = 1;
    for (int id : views_with[o])
      if (--missing[id] == 0) {
        const int k = p.cells[view_of[id].first].views[view_of[id].second].keyplace;
        if (k >= 0 && static_cast<std::size_t>(k) < ready.size()) ready[k].push_back(id);
      }
  };
  std::vector<int> now_revealed;
  auto reveal_here = [&]() {
    now_revealed.clear();
    for (int id : ready[at]) {
      const int c = view_of[id].first;
      if (ev.reveal_time[c] >= 0) continue;
      ev.reveal_time[c] = now;
      now_revealed.push_back(c);
    }
    ready[at].clear();  // each of them has revealed its cell
    std::sort(now_revealed.begin(), now_revealed.end());
    double w = 0.0;
    for (int c : now_revealed) w += p.cells[c].weight;
    left -= now_revealed.size();
    unrevealed = left == 0 ? 0.0 : unrevealed - w;  // no drift once complete
    return w;
  };
  reveal_here();  // a valid problem reveals nothing here; a hand-built one may

  for (std::size_t i = 0; i < steps.size(); ++i) {
    Step s = steps[i];
    std::string where = "steps[" + std::to_string(i) + "]";
    if (s.action == Step::Action::Move) {
      if (s.target < 0 || s.target >= static_cast<int>(p.keyplaces.size()))
        throw Error(where + ": move names no key-place (index " + std::to_string(s.target) + ")");
      if (s.target == at)
        throw Error(where + ": cannot move to '" + p.keyplaces[at].id + "': the robot is already there");
      s.duration = p.travel_time[at][s.target];
      at = s.target;
    } else {
      if (s.target < 0 || s.target >= static_cast<int>(n))
        throw Error(where + ": pick names no object (index " + std::to_string(s.target) + ")");
      const Object& o = p.objects[s.target];
      if (removed[s.target]) throw Error(where + ": cannot pick '" + o.id + "': it was already removed");
      if (o.keyplace != at)
        throw Error(where + ": cannot pick '" + o.id + "' at '" + p.keyplaces[at].id +
                    "': it is picked from '" + p.keyplaces[o.keyplace].id + "'");
      double best = -1.0;
      for (const Grasp& g : o.grasps)
        if (std::all_of(g.blocked_by.begin(), g.blocked_by.end(), [&](int b) { return removed[b]; }))
          if (best < 0 || g.time < best) best = g.time;
      if (best < 0) {
        std::string blockers;
        for (const Grasp& g : o.grasps)
          for (int b : g.blocked_by)
            if (!removed[b] && blockers.find("'" + p.objects[b].id + "'") == std::string::npos)
              blockers += (blockers.empty() ? "" : ", ") + ("'" + p.objects[b].id + "'");
        throw Error(where + ": cannot pick '" + o.id + "': blocked by " + blockers);
      }
      s.duration = best;
      remove(s.target);
    }
    ev.cost += unrevealed * s.duration;
    now += s.duration;
    s.revealed = reveal_here();
    if (left == 0 && ev.complete_after < 0) ev.complete_after = static_cast<int>(i);
    ev.steps.push_back(s);
  }
  if (left > 0) {
    std::size_t first = 0;
    while (ev.reveal_time[first] >= 0) ++first;
    throw Error("the plan is incomplete: " + std::to_string(left) + " of " + std::to_string(C) +
                " cells are never revealed (first: cells[" + std::to_string(first) + "])");
  }
  ev.expected_time = ev.cost / ev.total_weight;
  return ev;
}

}  // namespace objsearch
