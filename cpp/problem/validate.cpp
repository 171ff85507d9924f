#include "objsearch/problem/validate.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "objsearch/error.hpp"
#include "objsearch/search/termination.hpp"

namespace objsearch {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& where, const std::string& why) {
  throw Error(source + ": " + where + ": " + why);
}

std::string idx(const std::string& field, std::size_t i) { return field + "[" + std::to_string(i) + "]"; }

/// Checks indices, self-blocking and repeats; `where()` makes the field's
/// path only on a failure (a million cells: no strings built otherwise).
/// `stamp` (one entry per object) and `tick` find repeats in one pass.
template <class Where>
void check_object_list(const Problem& p, const std::vector<int>& list, int self, const std::string& source,
                       const Where& where, std::vector<unsigned>& stamp, unsigned& tick) {
  ++tick;
  for (std::size_t i = 0; i < list.size(); ++i) {
    int o = list[i];
    if (o < 0 || o >= static_cast<int>(p.objects.size()))
      fail(source, idx(where(), i), "names no object (index " + std::to_string(o) + ")");
    if (o == self) fail(source, idx(where(), i), "an object never blocks itself ('" + p.objects[o].id + "')");
    if (stamp[o] == tick) fail(source, idx(where(), i), "lists '" + p.objects[o].id + "' twice");
    stamp[o] = tick;
  }
}

}  // namespace

void validate_ids(const Problem& p, const std::string& source) {
  std::map<std::string, std::string> seen;  // id -> where it was first used
  auto add = [&](const std::string& id, const std::string& where) {
    if (id.empty()) fail(source, where + ".id", "must be a non-empty string");
    auto [it, fresh] = seen.emplace(id, where);
    if (!fresh) fail(source, where + ".id", "'" + id + "' is already the id of " + it->second +
                                               " (ids are unique across key-places and objects)");
  };
  for (std::size_t i = 0; i < p.keyplaces.size(); ++i) add(p.keyplaces[i].id, idx("keyplaces", i));
  for (std::size_t i = 0; i < p.objects.size(); ++i) add(p.objects[i].id, idx("objects", i));
}

void validate(const Problem& p, const std::string& source) {
  const std::size_t K = p.keyplaces.size();
  const int n = static_cast<int>(p.objects.size());
  std::vector<unsigned> stamp(p.objects.size(), 0);  // for check_object_list's repeats
  unsigned tick = 0;
  if (K == 0) fail(source, "keyplaces", "must list at least one key-place");
  validate_ids(p, source);
  if (p.start < 0 || p.start >= static_cast<int>(K))
    fail(source, "start", "names no key-place (index " + std::to_string(p.start) + ")");

  // travel_time: square, finite, non-negative, zero diagonal, triangle inequality.
  if (p.travel_time.size() != K)
    fail(source, "travel_time", "must have one row per key-place (" + std::to_string(K) + "), not " +
                                    std::to_string(p.travel_time.size()));
  for (std::size_t i = 0; i < K; ++i) {
    if (p.travel_time[i].size() != K)
      fail(source, idx("travel_time", i), "must have one entry per key-place (" + std::to_string(K) +
                                              "), not " + std::to_string(p.travel_time[i].size()));
    for (std::size_t j = 0; j < K; ++j) {
      double t = p.travel_time[i][j];
      auto at = [&] { return idx(idx("travel_time", i), j); };
      if (!std::isfinite(t)) fail(source, at(), "must be finite");
      if (t < 0) fail(source, at(), "must be non-negative, not " + std::to_string(t));
      if (i == j && t != 0) fail(source, at(), "the diagonal must be zero, not " + std::to_string(t));
    }
  }
  // K^3 comparisons: j innermost, so both rows are read in order (with k
  // innermost, travel_time[k][j] walked a column: 1,500 key-places took 22 s
  // where this takes 6).
  auto breaks = [](double direct, double via) {
    const double larger = direct > via ? direct : via;  // std::max, but the loop below vectorises
    return direct > via + kTriangleSlack * larger;
  };
  for (std::size_t i = 0; i < K; ++i) {
    StopScope::poll(source.c_str());
    for (std::size_t k = 0; k < K; ++k) {
      const double* from_i = p.travel_time[i].data();
      const double* from_k = p.travel_time[k].data();
      const double to_k = from_i[k];
      int broken = 0;  // counted, not branched on (every value is finite here)
      for (std::size_t j = 0; j < K; ++j) broken += breaks(from_i[j], to_k + from_k[j]);
      if (broken == 0) continue;
      for (std::size_t j = 0; j < K; ++j)
        if (breaks(from_i[j], to_k + from_k[j]))
          fail(source, idx(idx("travel_time", i), j),
               "breaks the triangle inequality: " + std::to_string(from_i[j]) + " > " +
                   std::to_string(to_k + from_k[j]) + " via '" + p.keyplaces[k].id + "' (travel_time[" +
                   std::to_string(i) + "][" + std::to_string(k) + "] + travel_time[" +
                   std::to_string(k) + "][" + std::to_string(j) + "])");
    }
  }

  for (int i = 0; i < n; ++i) {
    const Object& o = p.objects[i];
    std::string at = idx("objects", i);
    if (o.keyplace < 0 || o.keyplace >= static_cast<int>(K))
      fail(source, at + ".keyplace", "names no key-place (index " + std::to_string(o.keyplace) + ")");
    if (p.keyplaces[o.keyplace].kind != KeyplaceKind::Container)
      fail(source, at + ".keyplace", "an object's key-place has kind container; '" +
                                         p.keyplaces[o.keyplace].id + "' is a " +
                                         to_string(p.keyplaces[o.keyplace].kind));
    if (o.grasps.empty()) fail(source, at + ".grasps", "must list at least one grasp");
    if (!o.has_grasp_list && o.grasps.size() != 1)
      fail(source, at, "the pick_time form has exactly one grasp");
    for (std::size_t g = 0; g < o.grasps.size(); ++g) {
      std::string gat = o.has_grasp_list ? idx(at + ".grasps", g) : at;
      const char* tname = o.has_grasp_list ? ".time" : ".pick_time";
      double t = o.grasps[g].time;
      if (!std::isfinite(t) || !(t > 0)) fail(source, gat + tname, "must be positive, not " + std::to_string(t));
      check_object_list(p, o.grasps[g].blocked_by, i, source, [&] { return gat + ".blocked_by"; }, stamp, tick);
    }
  }

  if (p.cells.empty()) fail(source, "cells", "must list at least one cell (there is nothing to search)");
  // Each value finite is not enough: sums must be too (every weight 1e308
  // adds up to inf, and an expected time to nan).
  double total = 0.0;
  for (const Cell& cell : p.cells) total += std::isfinite(cell.weight) && cell.weight > 0 ? cell.weight : 0.0;
  if (!std::isfinite(total))
    fail(source, "cells", "the weights add up past the range of a double; scale them down (only their ratios matter)");
  double longest = 0.0, picks = 0.0;
  for (const auto& row : p.travel_time)
    for (double t : row) longest = std::isfinite(t) ? std::max(longest, t) : longest;
  for (const Object& o : p.objects) {
    double slowest = 0.0;
    for (const Grasp& g : o.grasps) slowest = std::isfinite(g.time) ? std::max(slowest, g.time) : slowest;
    picks += slowest;
  }
  const double time_bound = picks + longest * static_cast<double>(p.objects.size() + K);
  if (!std::isfinite(time_bound))
    fail(source, "travel_time", "a plan's total time (drives and picks) would pass the range of a double; use smaller units");
  // And their product: a plan's cost is at most every weight times its whole time.
  if (!std::isfinite(total * time_bound))
    fail(source, "cells", "the weights times a plan's total time (its cost) would pass the range of a double; "
                          "scale the weights down (only their ratios matter)");
  for (std::size_t c = 0; c < p.cells.size(); ++c) {
    if ((c & 4095) == 0) StopScope::poll(source.c_str());
    const Cell& cell = p.cells[c];
    auto at = [&] { return idx("cells", c); };
    if (!std::isfinite(cell.weight) || !(cell.weight > 0))
      fail(source, at() + ".weight", "must be positive, not " + std::to_string(cell.weight));
    if (cell.views.empty()) fail(source, at() + ".views", "must list at least one view");
    for (std::size_t v = 0; v < cell.views.size(); ++v) {
      const View& view = cell.views[v];
      auto vat = [&] { return idx(at() + ".views", v); };
      if (view.keyplace < 0 || view.keyplace >= static_cast<int>(K))
        fail(source, vat() + ".keyplace", "names no key-place (index " + std::to_string(view.keyplace) + ")");
      check_object_list(p, view.occluders, -1, source, [&] { return vat() + ".occluders"; }, stamp, tick);
      if (view.keyplace == p.start && view.occluders.empty())
        fail(source, vat(), "the cell is revealed in the initial state (a view at the start '" +
                              p.keyplaces[p.start].id + "' without occluders) and cannot hide the target");
    }
  }

  // Completability: the objects that some plan can remove are the fixpoint of
  // "some grasp has all its blockers removable" (the robot can reach every
  // key-place). A cell needs a view whose occluders are all removable.
  std::vector<char> removable(n, 0);
  for (bool changed = true; changed;) {
    StopScope::poll(source.c_str());
    changed = false;
    for (int i = 0; i < n; ++i) {
      if (removable[i]) continue;
      for (const Grasp& g : p.objects[i].grasps)
        if (std::all_of(g.blocked_by.begin(), g.blocked_by.end(), [&](int b) { return removable[b]; })) {
          removable[i] = 1;
          changed = true;
          break;
        }
    }
  }
  for (std::size_t c = 0; c < p.cells.size(); ++c) {
    if ((c & 4095) == 0) StopScope::poll(source.c_str());
    bool ok = false;
    for (const View& v : p.cells[c].views)
      ok = ok || std::all_of(v.occluders.begin(), v.occluders.end(), [&](int o) { return removable[o]; });
    if (!ok) {
      std::string stuck;
      for (const View& v : p.cells[c].views)
        for (int o : v.occluders)
          if (!removable[o] && stuck.find("'" + p.objects[o].id + "'") == std::string::npos)
            stuck += (stuck.empty() ? "" : ", ") + ("'" + p.objects[o].id + "'");
      fail(source, idx("cells", c),
           "no plan can reveal this cell: its occluders " + stuck +
               " can never be picked (a cycle in blocked_by)");
    }
  }
}

}  // namespace objsearch
