#pragma once
// Omega^2's admissible heuristic over a Hierarchy (docs/omega2.md has the
// proofs): h_manip (the containers' Sidney blocks merged by ratio), h_nav
// (each unrevealed weight times the direct travel to it), and the tight
// relaxation R + L + M + X with the tour tables. Precomputed once per
// search; the search domain (domain.hpp) reads it. Internal to Omega^2.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "objsearch/planners/omega2/hierarchical.hpp"
#include "arrival_bound.hpp"
#include "pattern_bound.hpp"
#include "sidney.hpp"
#include "../tour_bound.hpp"

namespace objsearch::omega2::detail {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// A tour table of the tight bound and the open groups seen from several
/// key-places that it does not cover (every one when it is not built).
struct Tour {
  search_bounds::TourBound table;
  std::vector<int> uncovered;  ///< left to direct travel (M)
};

/// The tables the search and its heuristic share, built once per search.
class HierarchyBounds {
 public:
  /// `stop`: the tour tables shrink to fit its memory limit and are left
  /// out (direct travel instead) if it says stop while they are built.
  /// `arrival`: with the tight bound, also the first-arrival bound A;
  /// with it, `pattern_log2` > 0 adds the pattern bound P with a table of
  /// at most 2^pattern_log2 values.
  /// `joint`: whether to build the joint tour's table (automatic: where
  /// the open weight seen from containers' key-places is at least
  /// kJointTourShare of all the weight). `threads`: for the tables' builds
  /// (0: every core); the tables do not depend on it.
  HierarchyBounds(const Hierarchy& h, NavBound nav, int max_tour = 20, const Termination* stop = nullptr,
                  bool arrival = true, int pattern_log2 = kDefaultPatternLog2, JointTour joint = JointTour::on,
                  bool pattern_outside = true, bool pattern_second = true, int pattern_later = kDefaultPatternLater,
                  int threads = 1);
  static constexpr int kDefaultPatternLater = 3;

  static constexpr double kJointTourShare = 0.01;
  static constexpr int kDefaultPatternLog2 = 24;

  const Hierarchy& h() const { return h_; }
  /// Ratio of the next Sidney block of container c after p picks.
  double block_ratio(std::size_t c, int p) const {
    return blocks_[c][p].empty() ? kInf : blocks_[c][p].front().ratio;  // empty: a by-object container's relaxation shows nothing
  }
  /// The shortest way into k from any other key-place.
  double entry(int k) const { return entry_[k]; }

  /// Objects in the next Sidney block of container c after p picks.
  int block_steps(std::size_t c, int p) const { return blocks_[c][p].front().steps; }

  /// Whether container c still has weight to show at progress p (a plan
  /// index, or the state of a by-object container).
  bool has_work(std::size_t c, int p) const {
    const ContainerPlan& plan = h_.containers[c];
    return plan.by_object ? !by_object_[c].done[p] : p < static_cast<int>(plan.objects.size());
  }
  /// By-object container c in state p (with one key-place the removed set
  /// itself; a container group's index into its local_states): revealed
  /// weight, removed set, objects worth picking, shortest free grasp of
  /// local object o (negative: blocked), the state once o is picked (the
  /// robot at o's key-place; negative: not worth it).
  double object_revealed(std::size_t c, int p) const { return by_object_[c].revealed[p]; }
  std::uint64_t object_removed(std::size_t c, int p) const {
    return h_.containers[c].multi_keyplace() ? by_object_[c].removed[p] : static_cast<std::uint64_t>(p);
  }
  std::uint64_t object_relevant(std::size_t c, int p) const { return by_object_[c].relevant[p]; }
  double object_pick(std::size_t c, int p, int o) const {
    return by_object_[c].pick[static_cast<std::size_t>(p) * h_.containers[c].sub.size() + o];
  }
  int object_next(std::size_t c, int p, int o) const {
    return h_.containers[c].multi_keyplace() ? by_object_[c].after_pick[static_cast<std::size_t>(p) * h_.containers[c].sub.size() + o]
                                             : p | 1 << o;
  }
  /// The container group with key-place k (-1: none of several key-places)
  /// and its state once the robot arrives at k from state p.
  int group_at(int k) const { return group_at_[k]; }
  int after_arrival(int k, int p) const {
    const int c = group_at_[k];
    return by_object_[c].after_arrival[static_cast<std::size_t>(p) * h_.containers[c].keyplaces.size() + slot_at_[k]];
  }
  /// Weight of group c in state p whose occluders are gone as far as its
  /// relaxation knows (all objects common to its views) but which is not
  /// seen yet: only an arrival at one of its key-places can show it.
  double awaiting_arrival(std::size_t c, int p) const {
    return h_.containers[c].multi_keyplace() ? by_object_[c].pending[p] : 0.0;
  }
  /// Where the second progress byte of container c is kept (a container
  /// group has up to kMaxGroupStates states); -1 for one byte.
  int high_slot(std::size_t c) const { return high_slot_[c]; }
  bool has_wide() const { return has_wide_; }
  bool arrival_active() const { return arrival_.active(); }
  const PatternBound& pattern() const { return pattern_; }

  /// Key-places all of whose open groups are seen once `visited` were.
  std::uint64_t close(std::uint64_t visited) const {
    std::uint64_t done = visited | initial_done_;
    for (int k = 0; k < h_.num_keyplaces; ++k) {
      if (done >> k & 1) continue;
      bool all = true;
      for (int g : nav_of_kp_[k])
        if (!(h_.nav[g].keyplaces & visited)) {
          all = false;
          break;
        }
      if (all) done |= std::uint64_t{1} << k;
    }
    return done;
  }
  /// Open weight seen once `done` grows to `later` (groups newly covered):
  /// only groups of the new key-places, each counted at the lowest of them.
  double nav_revealed(std::uint64_t done, std::uint64_t later) const {
    double w = 0;
    const std::uint64_t fresh = later & ~done;
    for (std::uint64_t b = fresh; b; b &= b - 1) {
      const int k = __builtin_ctzll(b);
      const std::uint64_t lower = fresh & ((std::uint64_t{1} << k) - 1);
      for (int g : nav_of_kp_[k]) {
        const std::uint64_t kps = h_.nav[g].keyplaces;
        if (!(kps & done) && !(kps & lower)) w += h_.nav[g].weight;
      }
    }
    return w;
  }
  double nav_unrevealed(std::uint64_t done) const {
    double w = 0;
    for (const NavGroup& g : h_.nav)
      if (!(g.keyplaces & done)) w += g.weight;
    return w;
  }
  std::uint64_t initial_done() const { return initial_done_; }
  std::uint64_t all_done() const { return all_done_; }

  /// h_manip: the optimal interleaving of the remaining container plans as
  /// chains with free travel: their Sidney blocks merged by ratio.
  template <class Progress>
  double h_manip(const Progress& progress) const {
    const Block* list[512];
    int n = 0;
    double w = 0;
    double cost = 0;
    for (std::size_t c = 0; c < h_.containers.size(); ++c) {
      int p = progress[c];
      // A by-object container's blocks carry its relaxed weight (see build_by_object).
      if (h_.containers[c].by_object) {
        for (const Block& b : blocks_[c][p]) w += b.gain;
      } else {
        w += suffix_weight_[c][p];
      }
      for (const Block& b : blocks_[c][p])
        if (n < 512) list[n++] = &b;
    }
    std::sort(list, list + n, [](const Block* a, const Block* b) { return a->ratio > b->ratio; });
    for (int i = 0; i < n; ++i) {
      cost += list[i]->internal + (w - list[i]->gain) * list[i]->time;
      w -= list[i]->gain;
    }
    return cost;
  }

  /// The blocks left at `progress` by ratio, highest first (idx into
  /// list), each tagged with its container's group (0-2, group_of(c)), and
  /// the weight left in all containers (w) and per group (wg), summed in
  /// container order: what h_manip_outside, manip_both and manip_between
  /// each walk in their own way.
  struct OrderedBlocks {
    const Block* list[512];
    std::uint8_t group[512];
    int idx[512];
    int n = 0;
    double w = 0, wg[3] = {0, 0, 0};
  };
  template <class Progress, class GroupOf>
  void order_blocks(const Progress& progress, GroupOf group_of, OrderedBlocks& o) const {
    for (std::size_t c = 0; c < h_.containers.size(); ++c) {
      const int p = progress[c];
      const std::uint8_t g = group_of(c);
      double wc = 0;
      if (h_.containers[c].by_object) {
        for (const Block& b : blocks_[c][p]) wc += b.gain;
      } else {
        wc = suffix_weight_[c][p];
      }
      o.w += wc;
      o.wg[g] += wc;
      for (const Block& b : blocks_[c][p])
        if (o.n < 512) o.group[o.n] = g, o.list[o.n++] = &b;
    }
    for (int i = 0; i < o.n; ++i) o.idx[i] = i;
    std::sort(o.idx, o.idx + o.n, [&o](int a, int b) { return o.list[a]->ratio > o.list[b]->ratio; });
  }

  /// h_manip's terms that involve weight or time outside the containers of
  /// `inside` (bit c: container c): the same ratio order, leaving out the
  /// internal cost of the inside containers and what their weight waits for
  /// their own blocks (the pattern bound counts those; docs/omega2.md, "P").
  template <class Progress>
  double h_manip_outside(const Progress& progress, std::uint32_t inside) const {
    double manip, outside;
    manip_both(progress, inside, manip, outside);
    return outside;
  }

  /// manip_both(progress, P's mask, ...) and manip_between(progress, P's
  /// mask, Q's mask), cached per progress vector: the search meets the
  /// same container progress under many positions and sets of key-places
  /// done. At most kManipCacheEntries entries, then it starts again empty
  /// (about 140 bytes each).
  template <class Progress>
  void manip_cached(const Progress& progress, double& manip, double& outside, double& between,
                    const double** later_outside = nullptr) const {
    ProgressKey key{};
    for (std::size_t c = 0; c < h_.containers.size(); ++c)
      key.p[c] = static_cast<std::uint16_t>(progress[c]);
    ManipCache& cache = manip_caches_[search_slot];
    if (!(cache.has_last && cache.last_key == key)) {
      auto it = cache.map.find(key);
      if (it == cache.map.end()) {
        if (cache.map.size() >= kManipCacheEntries) cache.map.clear();
        ManipValues v;
        manip_both(progress, pattern_.mask(), v.manip, v.outside);
        v.between = second_.active() ? manip_between(progress, pattern_.mask(), second_.mask()) : 0.0;
        for (std::size_t i = 0; i < later_.size(); ++i) v.later_outside[i] = h_manip_outside(progress, later_[i].mask());
        it = cache.map.emplace(key, v).first;
      }
      cache.last_key = key;
      cache.last = it->second;
      cache.has_last = true;
    }
    manip = cache.last.manip;
    outside = cache.last.outside;
    between = cache.last.between;
    if (later_outside) *later_outside = cache.last.later_outside;
  }

  /// h_manip's pairs of blocks not both in `first` nor both in `second`
  /// (two disjoint sets of containers), each at its cheaper order, plus the
  /// internal cost of the blocks in neither: the pick times that the two
  /// patterns' tables leave out (docs/omega2.md, "P and Q"). With `second`
  /// empty, h_manip_outside(progress, first).
  template <class Progress>
  double manip_between(const Progress& progress, std::uint32_t first, std::uint32_t second) const {
    OrderedBlocks o;
    order_blocks(
        progress,
        [first, second](std::size_t c) -> std::uint8_t { return (first >> c & 1) ? 1 : (second >> c & 1) ? 2 : 0; },
        o);
    const Block* const* list = o.list;
    const std::uint8_t* group = o.group;
    const int* idx = o.idx;
    const int n = o.n;
    double w = o.w;
    double* wg = o.wg;
    double cost = 0;
    for (int k = 0; k < n; ++k) {
      const Block& b = *list[idx[k]];
      const std::uint8_t g = group[idx[k]];
      w -= b.gain;
      wg[g] -= b.gain;
      // The weight after b in the ratio order waits b's time, except that
      // of b's own pattern (its table counts it).
      cost += g == 0 ? b.internal + w * b.time : (w - wg[g]) * b.time;
    }
    return cost;
  }

  /// h_manip and h_manip_outside(progress, inside) from one ratio order.
  template <class Progress>
  void manip_both(const Progress& progress, std::uint32_t inside, double& manip, double& outside) const {
    OrderedBlocks o;
    order_blocks(progress, [inside](std::size_t c) -> std::uint8_t { return inside >> c & 1; }, o);
    const Block* const* list = o.list;
    const std::uint8_t* in = o.group;
    const int* idx = o.idx;
    const int n = o.n;
    double w = o.w, w_out = o.wg[0];
    manip = 0;
    outside = 0;
    for (int k = 0; k < n; ++k) {
      const Block& b = *list[idx[k]];
      manip += b.internal + (w - b.gain) * b.time;
      w -= b.gain;
      if (in[idx[k]]) {
        outside += w_out * b.time;
      } else {
        w_out -= b.gain;
        outside += b.internal + w * b.time;
      }
    }
  }

  /// arrival_travel(at, done, progress) and arrival_travel(at, done,
  /// progress, skip) in one pass over the weights.
  template <class Progress>
  void arrival_both(int at, std::uint64_t done, const Progress& progress, std::uint32_t skip, double& all,
                    double& without) const {
    double node_weight[ArrivalBound::kMaxNodes] = {0}, node_out[ArrivalBound::kMaxNodes] = {0};
    double direct = 0, direct_out = 0;
    for (std::size_t g = 0; g < h_.nav.size(); ++g) {
      if (h_.nav[g].keyplaces & done) continue;
      const int part = nav_part_[g];
      if (part >= 0) node_weight[part] += h_.nav[g].weight;
      else if (part == kDirect) direct += h_.nav[g].weight * nav_dist_[at][g];
    }
    for (int i = 0; i < ArrivalBound::kMaxNodes; ++i) node_out[i] = node_weight[i];
    direct_out = direct;
    for (std::size_t c = 0; c < h_.containers.size(); ++c) {
      const ContainerPlan& plan = h_.containers[c];
      const bool skipped = skip >> c & 1;
      const double left = suffix_weight_[c][progress[c]];
      if (!plan.multi_keyplace()) {
        const int node = arrival_.node_of(plan.keyplace);
        if (node >= 0) {
          node_weight[node] += left;
          if (!skipped) node_out[node] += left;
        } else {
          direct += left * h_.travel[at][plan.keyplace];
          if (!skipped) direct_out += left * h_.travel[at][plan.keyplace];
        }
        continue;
      }
      const ObjectTables& f = by_object_[c];
      const std::size_t G = plan.sub.groups.size();
      for (std::uint64_t b = f.unseen[progress[c]]; b; b &= b - 1) {
        const std::size_t g = __builtin_ctzll(b);
        direct += plan.sub.groups[g].weight * f.view_dist[at * G + g];
        if (!skipped) direct_out += plan.sub.groups[g].weight * f.view_dist[at * G + g];
      }
    }
    const search_bounds::TourBound& tour = viewpoint_tour_.table;
    const double t = tour.active() ? tour.value(at, done) : 0.0;
    all = arrival_.value(at, node_weight) + direct + t;
    without = arrival_.value(at, node_out) + direct_out + t;
  }

  /// h_nav (Sec. IV-B): every unrevealed weight times the direct travel to
  /// its nearest revealing key-place.
  template <class Progress>
  double h_nav(int at, std::uint64_t done, const Progress& progress) const {
    double paper = 0;
    for (std::size_t g = 0; g < h_.nav.size(); ++g)
      if (!(h_.nav[g].keyplaces & done)) paper += h_.nav[g].weight * nav_dist_[at][g];
    for (std::size_t c = 0; c < h_.containers.size(); ++c) {
      if (!h_.containers[c].multi_keyplace()) {
        paper += suffix_weight_[c][progress[c]] * h_.travel[at][h_.containers[c].keyplace];
        continue;
      }
      // A container group: each unseen cell group to the nearest of its views' key-places.
      const ObjectTables& f = by_object_[c];
      const std::size_t G = h_.containers[c].sub.groups.size();
      for (std::uint64_t b = f.unseen[progress[c]]; b; b &= b - 1) {
        const std::size_t g = __builtin_ctzll(b);
        paper += h_.containers[c].sub.groups[g].weight * f.view_dist[at * G + g];
      }
    }
    return paper;
  }

  /// The heuristic: h_manip + h_nav, or (tight) also the one-machine
  /// relaxation in which every key-place still to be reached is a chain:
  /// an entry leg (no shorter than the shortest way into it from the robot
  /// or another such key-place, carrying the open weight seen on arrival)
  /// followed by its container's remaining Sidney blocks. The chains' Sidney
  /// blocks merged by ratio give that relaxation's optimum (docs/omega2.md).
  template <class Progress>
  double heuristic(int at, std::uint64_t done, const Progress& progress) const {
    if (nav_ == NavBound::paper) return base_term(at, done, progress);
    double best = 0;
    if ((terms_ & kTermBase) && !((terms_ & kTermPattern) && pattern_.active() && arrival_.active()))
      best = base_term(at, done, progress);  // else with P below
    if (terms_ & kTermRelaxedViewpoint) best = std::max(best, relaxed(at, done, progress, viewpoint_tour_));
    if ((terms_ & kTermPattern) && pattern_.active()) {
      if ((terms_ & kTermBase) && arrival_.active()) {
        // Both at once: one ratio order for h_manip and h_out, one pass
        // over the weights for both first-arrival bounds (the same values
        // as base_term and pattern_term).
        double manip, outside, between, travel, travel_out;
        const double* later_outside = nullptr;
        manip_cached(progress, manip, outside, between, &later_outside);
        arrival_both(at, done, progress, pattern_.mask(), travel, travel_out);
        best = std::max(best, std::max(manip + travel, pattern_.value(at, progress) + outside + travel_out));
        best = std::max(best, pattern_outside_term(at, done, progress, outside));
        best = std::max(best, pair_term(at, done, progress, between));
        for (std::size_t i = 0; i < later_.size(); ++i)
          best = std::max(best, later_term(i, at, done, progress, later_outside[i]));
      } else {
        best = std::max(best, pattern_term(at, done, progress));
      }
    }
    if ((terms_ & kTermRelaxedJoint) && joint_tour_.table.active())
      best = std::max(best, relaxed(at, done, progress, joint_tour_));
    return best;
  }

  /// Before two search threads evaluate the bound (best_first.hpp): the
  /// first-arrival memo shared by both.
  void prepare_parallel() const { arrival_.share_memo(); }

  /// A lower bound on heuristic() that costs a fraction of it, for the
  /// search's lazy evaluation: with both h_manip + A and P, their max (one
  /// ratio order, one pass of the first-arrival bound) without P's other
  /// variants and the relaxations; otherwise heuristic() itself.
  template <class Progress>
  double cheap_heuristic(int at, std::uint64_t done, const Progress& progress) const {
    if (nav_ == NavBound::paper || !((terms_ & kTermBase) && (terms_ & kTermPattern) && pattern_.active() &&
                                     arrival_.active()))
      return heuristic(at, done, progress);
    double manip, outside, between, travel, travel_out;
    const double* later_outside = nullptr;
    manip_cached(progress, manip, outside, between, &later_outside);
    arrival_both(at, done, progress, pattern_.mask(), travel, travel_out);
    return std::max(manip + travel, pattern_.value(at, progress) + outside + travel_out);
  }

  /// The terms of the tight bound's max (bits of terms()): h_manip + A (or
  /// h_nav), R + L + M + X with the viewpoint tour, P, R + L + M + X with
  /// the joint tour. Each alone is admissible and consistent, so is the max
  /// of any of them (docs/omega2.md, "Which terms the search evaluates");
  /// the search evaluates those select_terms (domain.hpp) keeps.
  static constexpr std::uint32_t kTermBase = 1, kTermRelaxedViewpoint = 2, kTermPattern = 4, kTermRelaxedJoint = 8,
                                 kAllTerms = 15;
  std::uint32_t terms() const { return terms_; }
  void set_terms(std::uint32_t terms) { terms_ = terms; }
  /// Whether term t (a bit) exists here: the relaxation with the joint
  /// tour needs its table, P its table.
  bool term_available(std::uint32_t t) const {
    if (nav_ == NavBound::paper) return t == kTermBase;
    if (t == kTermPattern) return pattern_.active();
    if (t == kTermRelaxedJoint) return joint_tour_.table.active();
    return true;
  }
  /// Every available term's value (-infinity where not available), in the
  /// order of the bits.
  template <class Progress>
  void term_values(int at, std::uint64_t done, const Progress& progress, double out[4]) const {
    out[0] = base_term(at, done, progress);
    out[1] = term_available(kTermRelaxedViewpoint) ? relaxed(at, done, progress, viewpoint_tour_) : -kInf;
    out[2] = term_available(kTermPattern) ? pattern_term(at, done, progress) : -kInf;
    out[3] = term_available(kTermRelaxedJoint) ? relaxed(at, done, progress, joint_tour_) : -kInf;
  }

  /// h_manip + A (h_manip + h_nav without the first-arrival bound).
  template <class Progress>
  double base_term(int at, std::uint64_t done, const Progress& progress) const {
    // The first-arrival bound is never below h_manip + h_nav (each of its
    // travel parts is at least direct travel; docs/omega2.md), so with it
    // h_nav need not be computed.
    return h_manip(progress) + (arrival_.active() ? arrival_travel(at, done, progress) : h_nav(at, done, progress));
  }
  /// Whether the joint tour's table was built (joint_tour in the
  /// constructor: HierarchicalOptions::joint_tour).
  bool joint_tour_active() const { return joint_tour_.table.active(); }

  /// The pattern bound (docs/omega2.md, "P"): P's container weight by the
  /// table (P's picks and travel), the pick times it leaves out by
  /// h_manip_outside, every other weight's travel share by the
  /// first-arrival bound without P's container weight.
  template <class Progress>
  double pattern_term(int at, std::uint64_t done, const Progress& progress) const {
    const double outside = h_manip_outside(progress, pattern_.mask());
    const double between = second_.active() ? manip_between(progress, pattern_.mask(), second_.mask()) : 0.0;
    double best = std::max(pattern_.value(at, progress) + outside + arrival_travel(at, done, progress, pattern_.mask()),
                           pattern_outside_term(at, done, progress, outside));
    best = std::max(best, pair_term(at, done, progress, between));
    for (std::size_t i = 0; i < later_.size(); ++i)
      best = std::max(best, later_term(i, at, done, progress, h_manip_outside(progress, later_[i].mask())));
    return best;
  }

  /// P once its heaviest containers are done (docs/omega2.md, "P after its
  /// heaviest containers"): table i is P's construction without P's i + 1
  /// heaviest containers (so it takes the next ones in); the same term as
  /// P's first variant over it. `later_outside`: h_manip_outside for it.
  template <class Progress>
  double later_term(std::size_t i, int at, std::uint64_t done, const Progress& progress, double later_outside) const {
    return later_[i].value(at, progress) + later_outside + arrival_travel(at, done, progress, later_[i].mask());
  }
  const std::vector<PatternBound>& later_patterns() const { return later_; }
  static constexpr int kMaxLater = 4;

  /// P's first variant alone (-infinity without P).
  template <class Progress>
  double pattern_plain_term(int at, std::uint64_t done, const Progress& progress) const {
    if (!pattern_.active()) return -kInf;
    return pattern_.value(at, progress) + h_manip_outside(progress, pattern_.mask()) +
           arrival_travel(at, done, progress, pattern_.mask());
  }

  /// P and Q added (docs/omega2.md, "P and Q"): Q a second pattern over
  /// chain containers outside P, so V_Q couples their travel and picks as
  /// V_P does P's; the pick times neither table counts (pairs of blocks
  /// not inside one pattern: `between`, manip_between), and the travel
  /// share of every other weight by the first-arrival bound without P's
  /// and Q's container weight. -infinity when Q is not built.
  template <class Progress>
  double pair_term(int at, std::uint64_t done, const Progress& progress, double between) const {
    if (!second_.active() || !pattern_.active()) return -kInf;
    return pattern_.value(at, progress) + second_.value(at, progress) + between +
           arrival_travel(at, done, progress, pattern_.mask() | second_.mask());
  }
  const PatternBound& second_pattern() const { return second_; }

  /// P with the first outside arrival (docs/omega2.md): the weight W_o of
  /// the first-arrival nodes outside P waits, in the restricted problem,
  /// for the travel up to the first arrival at any of them (the table of
  /// PatternBound::build_outside, built for W_o at the start, W_max; the
  /// chord V_P + (W_o / W_max) (V' - V_P) of that concave function of the
  /// weight, or V_P with the robot standing at one of them), and after it
  /// for the first-arrival order among them from the best first one; the
  /// open weight's travel by the first-arrival bound over its own weights;
  /// h_out as in P. -infinity when off or when no outside weight is left.
  /// `outside`: h_manip_outside(progress, P's mask).
  template <class Progress>
  double pattern_outside_term(int at, std::uint64_t done, const Progress& progress, double outside) const {
    if (!pattern_.outside_active()) return -kInf;
    double node_open[ArrivalBound::kMaxNodes] = {0}, node_o[ArrivalBound::kMaxNodes] = {0};
    double direct = 0, w_o = 0;
    bool standing = false;
    for (std::size_t g = 0; g < h_.nav.size(); ++g) {
      if (h_.nav[g].keyplaces & done) continue;
      const int part = nav_part_[g];
      if (part >= 0) node_open[part] += h_.nav[g].weight;
      else if (part == kDirect) direct += h_.nav[g].weight * nav_dist_[at][g];
    }
    for (std::size_t c = 0; c < h_.containers.size(); ++c) {
      const ContainerPlan& plan = h_.containers[c];
      if (pattern_.mask() >> c & 1) continue;
      const double left = suffix_weight_[c][progress[c]];
      if (outside_container_[c]) {
        const int node = arrival_.node_of(plan.keyplace);
        node_o[node] += left;
        w_o += left;
        standing = standing || (left > 0 && plan.keyplace == at);
        continue;
      }
      if (!plan.multi_keyplace()) {
        const int node = arrival_.node_of(plan.keyplace);
        if (node >= 0) node_open[node] += left;
        else direct += left * h_.travel[at][plan.keyplace];
        continue;
      }
      const ObjectTables& f = by_object_[c];
      const std::size_t G = plan.sub.groups.size();
      for (std::uint64_t b = f.unseen[progress[c]]; b; b &= b - 1) {
        const std::size_t g = __builtin_ctzll(b);
        direct += plan.sub.groups[g].weight * f.view_dist[at * G + g];
      }
    }
    if (!(w_o > 0)) return -kInf;
    const double vp = pattern_.value(at, progress);
    const double coupled =
        standing ? vp : vp + std::min(1.0, w_o / pattern_.outside_weight()) * (pattern_.value_outside(at, progress) - vp);
    const double onward = standing ? arrival_.value(at, node_o) : arrival_.onward_min(node_o);
    const search_bounds::TourBound& tour = viewpoint_tour_.table;
    return coupled + outside + arrival_.value(at, node_open) + direct + onward + (tour.active() ? tour.value(at, done) : 0.0);
  }

  /// The travel share of every unrevealed weight (docs/omega2.md, "A"):
  /// the containers' weight (and the open weight seen only from their
  /// key-places) by the order of first arrivals (arrival_bound.hpp), the
  /// open groups the viewpoint tour covers by that tour, the rest by direct
  /// travel. Each weight is counted once; with h_manip (the manipulation
  /// share) it bounds the cost.
  /// `skip` (bit c): leave container c's weight out.
  template <class Progress>
  double arrival_travel(int at, std::uint64_t done, const Progress& progress, std::uint32_t skip = 0) const {
    double node_weight[ArrivalBound::kMaxNodes] = {0};
    double direct = 0;
    for (std::size_t g = 0; g < h_.nav.size(); ++g) {
      if (h_.nav[g].keyplaces & done) continue;
      const int part = nav_part_[g];
      if (part >= 0) node_weight[part] += h_.nav[g].weight;
      else if (part == kDirect) direct += h_.nav[g].weight * nav_dist_[at][g];
    }
    for (std::size_t c = 0; c < h_.containers.size(); ++c) {
      const ContainerPlan& plan = h_.containers[c];
      if (skip >> c & 1) continue;
      const double left = suffix_weight_[c][progress[c]];
      if (!plan.multi_keyplace()) {
        const int node = arrival_.node_of(plan.keyplace);
        if (node >= 0) node_weight[node] += left;
        else direct += left * h_.travel[at][plan.keyplace];
        continue;
      }
      const ObjectTables& f = by_object_[c];
      const std::size_t G = plan.sub.groups.size();
      for (std::uint64_t b = f.unseen[progress[c]]; b; b &= b - 1) {
        const std::size_t g = __builtin_ctzll(b);
        direct += plan.sub.groups[g].weight * f.view_dist[at * G + g];
      }
    }
    const search_bounds::TourBound& tour = viewpoint_tour_.table;
    return arrival_.value(at, node_weight) + direct + (tour.active() ? tour.value(at, done) : 0.0);
  }

  /// R + L + M (docs/omega2.md) with `tour` as L: the open groups it covers
  /// go to it, the other open weight rides on the chains' entry legs (seen
  /// only from one key-place) or on direct travel (M).
  template <class Progress>
  double relaxed(int at, std::uint64_t done, const Progress& progress, const Tour& with) const {
    const search_bounds::TourBound& tour = with.table;
    // Key-places with weight of their own still to show.
    int container_of[64];
    double open[64];
    std::fill(container_of, container_of + 64, -1);
    std::uint64_t pending = 0;
    for (int k = 0; k < h_.num_keyplaces; ++k) {
      open[k] = (done >> k & 1) ? 0.0 : single_open_[k];
      if (open[k] > 0 && k != at) pending |= std::uint64_t{1} << k;  // a predecessor of entry legs either way
      if (tour.bit(k) >= 0) open[k] = 0.0;                             // its weight goes to the tour bound
    }
    // A container group with work left is one chain whatever the robot
    // does: its key-places one node, entered by the first arrival at any of
    // them (docs/omega2.md).
    std::uint64_t group_nodes = 0;
    for (std::size_t c = 0; c < h_.containers.size(); ++c) {
      const ContainerPlan& plan = h_.containers[c];
      if (!(suffix_weight_[c][progress[c]] > 0 || has_work(c, progress[c]))) continue;
      int k = plan.keyplace;
      if (plan.multi_keyplace()) {
        for (int j : plan.keyplaces) container_of[j] = static_cast<int>(c);
        group_nodes |= keyplace_mask_[c];
        pending |= keyplace_mask_[c] & ~(std::uint64_t{1} << at);
        continue;
      }
      container_of[k] = static_cast<int>(c);
      if (k != at) pending |= std::uint64_t{1} << k;
    }
    Block heads[64];  // one entry leg per chain
    const Block* order[600];
    int nb = 0, nh = 0;
    // The shortest way into k from the robot or another pending key-place:
    // no route reaches its next pending key-place faster.
    // (A group's node: from outside its key-places.)
    auto entry_leg = [&](int k, std::uint64_t node) {
      double e = h_.travel[at][k];
      for (std::uint64_t u = pending & ~node; u; u &= u - 1) e = std::min(e, h_.travel[__builtin_ctzll(u)][k]);
      return e;
    };
    auto push_chain = [&](int k) {
      Block head{0, 0, 0, 0, 0};
      bool has_head = false;
      const int c = container_of[k];
      if ((group_nodes >> k & 1) && !(keyplace_mask_[c] >> at & 1)) {
        // The group's node away from the robot: the shortest way into any of
        // its key-places, carrying their open weight and its cells waiting
        // only for an arrival. (With the robot there: no entry leg, and that
        // weight is left out.)
        const std::uint64_t node = keyplace_mask_[c];
        double e = kInf, w = awaiting_arrival(c, progress[c]);
        for (int j : h_.containers[c].keyplaces) {
          e = std::min(e, entry_leg(j, node));
          w += open[j];
        }
        head = Block{0, e, w, w * e, 0};
        has_head = true;
      } else if (k != at && !(group_nodes >> k & 1)) {
        const double e = entry_leg(k, std::uint64_t{1} << k);
        head = Block{0, e, open[k], open[k] * e, 0};
        has_head = true;
      }
      const std::vector<Block>* tail = c >= 0 ? &blocks_[c][progress[c]] : nullptr;
      std::size_t i = 0;
      if (has_head) {
        // Merge the entry with the blocks after it while that raises its ratio.
        auto ratio = [](const Block& b) { return b.time > 0 ? b.gain / b.time : std::numeric_limits<double>::infinity(); };
        while (tail && i < tail->size() && ratio(head) <= ratio((*tail)[i])) {
          const Block& b = (*tail)[i++];
          head.internal += b.internal + head.time * b.gain;
          head.time += b.time;
          head.gain += b.gain;
        }
        head.ratio = ratio(head);
        heads[nh] = head;
        order[nb++] = &heads[nh++];
      }
      if (tail)
        for (; i < tail->size() && nb < 600; ++i) order[nb++] = &(*tail)[i];
    };
    for (std::uint64_t u = pending & ~group_nodes; u; u &= u - 1) {
      int k = __builtin_ctzll(u);
      if (!(tour.bit(k) >= 0 && container_of[k] < 0)) push_chain(k);
    }
    if (container_of[at] >= 0 && !(group_nodes >> at & 1)) push_chain(at);
    // Each group's node once, at its first key-place.
    for (std::size_t c = 0; c < h_.containers.size(); ++c)
      if (keyplace_mask_[c] & group_nodes) push_chain(h_.containers[c].keyplace);
    std::sort(order, order + nb, [](const Block* a, const Block* b) { return a->ratio > b->ratio; });
    double relaxed = 0, t = 0;
    for (int i = 0; i < nb; ++i) {
      relaxed += t * order[i]->gain + order[i]->internal;
      t += order[i]->time;
    }
    // Open groups seen from several key-places: direct travel to the nearest.
    for (int g : with.uncovered)
      if (!(h_.nav[g].keyplaces & done)) relaxed += h_.nav[g].weight * nav_dist_[at][g];
    if (tour.active()) relaxed += tour.value(at, done);
    // Blocks against the tour's own key-places (docs/omega2.md, "X"): the
    // tour bound counts travel only and the chains skip those key-places'
    // legs, so for a container block b and a key-place v outside the
    // chains whose exclusive weight s_v is unrevealed, either v comes
    // first (b's weight waits at least v's entry leg) or b does (s_v waits
    // b's manipulation time); each pair costs at least the smaller.
    for (std::uint64_t u = pending; u; u &= u - 1) {
      const int v = __builtin_ctzll(u);
      if (!(tour.bit(v) >= 0 && container_of[v] < 0) || !(single_open_[v] > 0)) continue;
      const double e = entry_leg(v, std::uint64_t{1} << v), sv = single_open_[v];
      for (std::size_t c = 0; c < h_.containers.size(); ++c)
        for (const Block& b : blocks_[c][progress[c]]) relaxed += std::min(b.gain * e, sv * b.time);
    }
    return relaxed;
  }

 private:
  /// The tables of by-object container c (bounds.cpp says why they bound it).
  void build_by_object(std::size_t c);
  void build_arrival();

  struct ObjectTables {
    std::vector<double> revealed, pick;
    std::vector<std::uint64_t> relevant;
    std::vector<char> done;
    // A container group of several key-places only: per state.
    std::vector<std::uint64_t> removed, unseen;  ///< objects gone; local groups not seen
    std::vector<std::int32_t> after_pick, after_arrival;  ///< local_states' tables
    std::vector<double> pending;    ///< see awaiting_arrival()
    std::vector<double> view_dist;  ///< [at * groups + g]: direct travel to g's nearest view
  };

  const Hierarchy& h_;
  NavBound nav_;
  std::uint32_t terms_ = kAllTerms;
  std::vector<char> outside_container_;  ///< per container: a first-arrival node outside P (pattern_outside_term)
  // manip_cached's cache: per progress vector (a container group's index
  // takes two bytes, hence 16 bits a container), h_manip and h_out.
  struct ProgressKey {
    std::uint16_t p[kMaxContainers + 1];
    bool operator==(const ProgressKey& o) const { return std::memcmp(p, o.p, sizeof p) == 0; }
  };
  struct ProgressHash {
    std::size_t operator()(const ProgressKey& k) const {
      std::uint64_t w[6] = {0};
      std::memcpy(w, k.p, sizeof k.p);
      std::uint64_t h = 0x9E3779B97F4A7C15ULL;
      for (std::uint64_t x : w) h = (h ^ x) * 0xff51afd7ed558ccdULL, h ^= h >> 32;
      return static_cast<std::size_t>(h);
    }
  };
  static constexpr std::size_t kManipCacheEntries = std::size_t{1} << 18;
  struct ManipValues {
    double manip = 0, outside = 0, between = 0, later_outside[kMaxLater] = {0};
  };
  // One per search thread (worker_slot.hpp), the last lookup in front (a
  // state's successors that move between key-places share their progress).
  struct alignas(64) ManipCache {  // a cache line each: the threads write their own
    std::unordered_map<ProgressKey, ManipValues, ProgressHash> map;
    ProgressKey last_key{};
    ManipValues last;
    bool has_last = false;
  };
  mutable ManipCache manip_caches_[kSearchSlots];
  // The first-arrival bound and, per open group, where its travel share is
  // counted there: a node's weight (>= 0), the viewpoint tour, or direct travel.
  static constexpr int kTour = -1, kDirect = -2;
  ArrivalBound arrival_;
  std::vector<int> nav_part_;
  PatternBound pattern_;
  std::vector<PatternBound> later_;  ///< P without its heaviest containers (later_term)
  std::vector<int> later_drop_;      ///< P's containers, heaviest first: table i leaves out the first i + 1
  PatternBound second_;  ///< Q: a second pattern over chain containers outside P (pair_term)
  std::vector<ObjectTables> by_object_;  ///< per container; empty unless searched object by object
  std::vector<std::vector<int>> nav_of_kp_;
  std::vector<std::vector<double>> nav_dist_;
  std::vector<std::vector<std::vector<Block>>> blocks_;
  std::vector<std::vector<double>> suffix_weight_;
  // The tour bounds (tour_bound.hpp): the viewpoint tour covers the open
  // groups seen only from non-container key-places, the joint tour every
  // open group; above max_tour_ key-places each keeps the heaviest.
  int max_tour_;
  Tour viewpoint_tour_, joint_tour_;
  std::vector<double> entry_;        ///< shortest way into each key-place
  std::vector<double> single_open_;  ///< open weight seen only from each key-place
  std::vector<int> multi_open_;      ///< open groups seen from several key-places
  std::uint64_t initial_done_ = 0, all_done_ = 0;
  std::vector<int> group_at_, slot_at_;    ///< per key-place: its container group of several key-places, its slot
  std::vector<std::uint64_t> keyplace_mask_;  ///< per container: its key-places
  std::vector<int> high_slot_;
  bool has_wide_ = false;
};

}  // namespace objsearch::omega2::detail
