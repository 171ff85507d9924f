#include "objsearch/planners/omega2/hierarchical.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <memory>

#include "objsearch/error.hpp"
#include "objsearch/planners/detail/search_result.hpp"
#include "objsearch/planners/flat/flat.hpp"
#include "objsearch/search/astar.hpp"
#include "../tour_bound.hpp"

namespace objsearch::omega2 {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One Sidney block of a chain suffix: a run of steps of largest
/// revealed-weight-per-second, with its internal cost.
struct Block {
  double ratio, time, gain, internal;
  int steps;  ///< objects in the block (container blocks); no initialiser: scratch arrays stay uninitialised
};

/// The Sidney blocks of a chain of steps (gain and time each): repeatedly
/// the prefix of largest revealed weight per second.
std::vector<Block> sidney_blocks(const double* gain, const double* time, int m) {
  std::vector<Block> blocks;
  int i = 0;
  while (i < m) {
    double v = 0, t = 0, best = -1;
    int best_end = i + 1;
    for (int j = i; j < m; ++j) {
      v += gain[j];
      t += time[j];
      if (v / t > best) {
        best = v / t;
        best_end = j + 1;
      }
    }
    Block b{best, 0, 0, 0, best_end - i};
    for (int j = i; j < best_end; ++j) {
      b.time += time[j];
      b.gain += gain[j];
    }
    double left = b.gain;
    for (int j = i; j < best_end; ++j) {
      b.internal += left * time[j];
      left -= gain[j];
    }
    blocks.push_back(b);
    i = best_end;
  }
  return blocks;
}

/// A tour table of the tight bound and the open groups seen from several
/// key-places that it does not cover (every one when it is not built).
struct Tour {
  search_bounds::TourBound table;
  std::vector<int> uncovered;  ///< left to direct travel (M)
};

/// The precomputed model the search and its heuristic share.
class Model {
 public:
  Model(const Hierarchy& h, NavBound nav, int max_tour = 20) : h_(h), nav_(nav), max_tour_(max_tour) {
    const int K = h.num_keyplaces;
    nav_of_kp_.assign(K, {});
    for (int g = 0; g < static_cast<int>(h.nav.size()); ++g)
      for (int k = 0; k < K; ++k)
        if (h.nav[g].keyplaces >> k & 1) nav_of_kp_[k].push_back(g);
    // Nearest revealing key-place of each open group, from every key-place.
    nav_dist_.assign(K, std::vector<double>(h.nav.size(), 0.0));
    for (int a = 0; a < K; ++a)
      for (std::size_t g = 0; g < h.nav.size(); ++g) {
        double d = kInf;
        for (int k = 0; k < K; ++k)
          if (h.nav[g].keyplaces >> k & 1) d = std::min(d, h.travel[a][k]);
        nav_dist_[a][g] = d;
      }
    // Sidney blocks of every suffix of every container plan.
    blocks_.resize(h.containers.size());
    suffix_weight_.resize(h.containers.size());
    flat_.resize(h.containers.size());
    for (std::size_t c = 0; c < h.containers.size(); ++c) {
      const ContainerPlan& plan = h.containers[c];
      if (plan.flat) {
        build_flat(c);
        continue;
      }
      const int m = static_cast<int>(plan.objects.size());
      blocks_[c].resize(m + 1);
      suffix_weight_[c].assign(m + 1, 0.0);
      for (int p = m - 1; p >= 0; --p) suffix_weight_[c][p] = suffix_weight_[c][p + 1] + plan.gain[p];
      for (int p = 0; p < m; ++p) blocks_[c][p] = sidney_blocks(plan.gain.data() + p, plan.time.data() + p, m - p);
    }
    single_open_.assign(K, 0.0);
    for (int g = 0; g < static_cast<int>(h.nav.size()); ++g) {
      if (__builtin_popcountll(h.nav[g].keyplaces) == 1) single_open_[__builtin_ctzll(h.nav[g].keyplaces)] += h.nav[g].weight;
      else multi_open_.push_back(g);
    }
    if (nav == NavBound::tight) {
      // The viewpoint tour: groups seen only from non-container key-places.
      std::uint64_t containers = 0;
      for (const ContainerPlan& c : h.containers) containers |= std::uint64_t{1} << c.keyplace;
      const std::uint64_t all = K == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << K) - 1;
      std::vector<search_bounds::TourGroup> groups;
      for (const NavGroup& g : h.nav) groups.push_back({g.keyplaces, g.weight});
      // Above max_tour_ key-places, the tables keep the heaviest (containers
      // first for the joint one) and leave the rest to direct travel.
      using search_bounds::choose_keyplaces;
      viewpoint_tour_.table.build(K, h.travel, groups, choose_keyplaces(K, groups, all & ~containers, 0, max_tour_),
                                  max_tour_);
      // The joint tour: every open group, containers' key-places included
      // (a container's inside seen on arrival is most of a home's weight).
      joint_tour_.table.build(K, h.travel, groups, choose_keyplaces(K, groups, all, containers, max_tour_), max_tour_);
    }
    for (Tour* tour : {&viewpoint_tour_, &joint_tour_})
      for (int g : multi_open_)
        if (!tour->table.covers(g)) tour->uncovered.push_back(g);
    entry_.assign(K, kInf);
    for (int k = 0; k < K; ++k)
      for (int u = 0; u < K; ++u)
        if (u != k) entry_[k] = std::min(entry_[k], h.travel[u][k]);
    // Key-places whose open volume is all seen from the start.
    initial_done_ = 0;
    for (int k = 0; k < K; ++k)
      if (nav_of_kp_[k].empty()) initial_done_ |= std::uint64_t{1} << k;
    all_done_ = K == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << K) - 1;
  }

  const Hierarchy& h() const { return h_; }
  /// Ratio of the next Sidney block of container c after p picks.
  double block_ratio(std::size_t c, int p) const {
    return blocks_[c][p].empty() ? kInf : blocks_[c][p].front().ratio;  // empty: a flat container's relaxation shows nothing
  }
  /// The shortest way into k from any other key-place.
  double entry(int k) const { return entry_[k]; }

  /// Objects in the next Sidney block of container c after p picks.
  int block_steps(std::size_t c, int p) const { return blocks_[c][p].front().steps; }

  /// Whether container c still has weight to show at progress p (a plan
  /// index, or the removed set of a flat container).
  bool has_work(std::size_t c, int p) const {
    const ContainerPlan& plan = h_.containers[c];
    return plan.flat ? !flat_[c].done[p] : p < static_cast<int>(plan.objects.size());
  }
  /// Flat container c with removed set `mask`: revealed weight, objects
  /// worth picking, shortest free grasp of local object o (negative: blocked).
  double flat_revealed(std::size_t c, int mask) const { return flat_[c].revealed[mask]; }
  std::uint64_t flat_relevant(std::size_t c, int mask) const { return flat_[c].relevant[mask]; }
  double flat_pick(std::size_t c, int mask, int o) const {
    return flat_[c].pick[static_cast<std::size_t>(mask) * h_.containers[c].sub.size() + o];
  }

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
      // A flat container's blocks carry its relaxed weight (see build_flat).
      if (h_.containers[c].flat) {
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

  /// h_nav (Sec. IV-B): every unrevealed weight times the direct travel to
  /// its nearest revealing key-place.
  template <class Progress>
  double h_nav(int at, std::uint64_t done, const Progress& progress) const {
    double paper = 0;
    for (std::size_t g = 0; g < h_.nav.size(); ++g)
      if (!(h_.nav[g].keyplaces & done)) paper += h_.nav[g].weight * nav_dist_[at][g];
    for (std::size_t c = 0; c < h_.containers.size(); ++c)
      paper += suffix_weight_[c][progress[c]] * h_.travel[at][h_.containers[c].keyplace];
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
    const double base = h_manip(progress) + h_nav(at, done, progress);
    if (nav_ == NavBound::paper) return base;
    double best = std::max(base, relaxed(at, done, progress, viewpoint_tour_));
    if (joint_tour_.table.active()) best = std::max(best, relaxed(at, done, progress, joint_tour_));
    return best;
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
    for (std::size_t c = 0; c < h_.containers.size(); ++c) {
      int k = h_.containers[c].keyplace;
      if (suffix_weight_[c][progress[c]] > 0 || has_work(c, progress[c])) {
        container_of[k] = static_cast<int>(c);
        if (k != at) pending |= std::uint64_t{1} << k;
      }
    }
    Block heads[64];  // one entry leg per chain
    const Block* order[600];
    int nb = 0, nh = 0;
    // The shortest way into k from the robot or another pending key-place:
    // no route reaches its next pending key-place faster.
    auto entry_leg = [&](int k) {
      double e = h_.travel[at][k];
      for (std::uint64_t u = pending; u; u &= u - 1) {
        int j = __builtin_ctzll(u);
        if (j != k) e = std::min(e, h_.travel[j][k]);
      }
      return e;
    };
    auto push_chain = [&](int k) {
      Block head{0, 0, 0, 0, 0};
      bool has_head = false;
      if (k != at) {
        const double e = entry_leg(k);
        head = Block{0, e, open[k], open[k] * e, 0};
        has_head = true;
      }
      const int c = container_of[k];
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
    for (std::uint64_t u = pending; u; u &= u - 1) {
      int k = __builtin_ctzll(u);
      if (!(tour.bit(k) >= 0 && container_of[k] < 0)) push_chain(k);
    }
    if (container_of[at] >= 0) push_chain(at);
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
      const double e = entry_leg(v), sv = single_open_[v];
      for (std::size_t c = 0; c < h_.containers.size(); ++c)
        for (const Block& b : blocks_[c][progress[c]]) relaxed += std::min(b.gain * e, sv * b.time);
    }
    return relaxed;
  }

 private:
  /// Tables of a flat container over its removed sets: revealed weight,
  /// objects worth picking, shortest free grasps, and the blocks its bounds
  /// use. Those come from a relaxed container without alternatives: each
  /// object's pick lasts its shortest grasp and needs only the objects
  /// blocking every grasp; each group is seen once the objects common to
  /// all its views are gone. Every real order is an order of the relaxed
  /// container, no slower and revealing no later, so the relaxed
  /// container's optimal order from the removed set (dynamic programming
  /// over the 2^n sets), cut into Sidney blocks, bounds it as a container
  /// plan's blocks do: its first block's ratio is at least that of any
  /// prefix of real picks (stay dominance), and merged with the other
  /// chains by ratio it is the free-travel relaxation's optimum.
  void build_flat(std::size_t c) {
    const ContainerPlan& plan = h_.containers[c];
    const dogar::SubProblem& sub = plan.sub;
    const int n = sub.size();
    const std::size_t masks = std::size_t{1} << n;
    FlatTables& f = flat_[c];
    f.revealed.assign(masks, 0.0);
    f.relevant.assign(masks, 0);
    f.done.assign(masks, 0);
    f.pick.assign(masks * n, -1.0);
    blocks_[c].assign(masks, {});
    suffix_weight_[c].assign(masks, 0.0);
    for (std::size_t mask = 0; mask < masks; ++mask) {
      const dogar::Mask removed = mask;
      bool done = true;
      for (int g = 0; g < static_cast<int>(sub.groups.size()); ++g) {
        if (sub.revealed(g, removed)) f.revealed[mask] += sub.groups[g].weight;
        else done = false;
      }
      f.done[mask] = done;
      f.relevant[mask] = sub.relevant(removed);
      for (int o = 0; o < n; ++o)
        if (!(removed >> o & 1)) f.pick[mask * n + o] = sub.pick_time(o, removed);
      suffix_weight_[c][mask] = std::max(0.0, plan.weight - f.revealed[mask]);
    }
    // The relaxed container.
    std::vector<dogar::Mask> needs(n, ~dogar::Mask{0});
    for (int o = 0; o < n; ++o)
      for (const dogar::LocalGrasp& g : sub.grasps[o]) needs[o] &= g.blocked_by;
    std::vector<std::pair<dogar::Mask, double>> groups;
    for (const dogar::LocalGroup& g : sub.groups) {
      dogar::Mask common = ~dogar::Mask{0};
      for (dogar::Mask v : g.views) common &= v;
      groups.emplace_back(common, g.weight);
    }
    auto hidden = [&](dogar::Mask removed) {
      double w = 0;
      for (const auto& [m, wt] : groups)
        if (m & ~removed) w += wt;
      return w;
    };
    std::vector<double> best(masks, 0.0), left(masks);
    std::vector<int> next(masks, -1);
    for (std::size_t mask = masks; mask-- > 0;) {
      left[mask] = hidden(mask);
      if (!(left[mask] > 0)) continue;
      best[mask] = kInf;
      for (int o = 0; o < n; ++o) {
        if ((mask >> o & 1) || (needs[o] & ~mask)) continue;
        const double v = left[mask] * sub.min_time[o] + best[mask | (std::size_t{1} << o)];
        if (v < best[mask]) best[mask] = v, next[mask] = o;
      }
    }
    std::vector<double> gain, time;
    for (std::size_t mask = 0; mask < masks; ++mask) {
      gain.clear();
      time.clear();
      for (std::size_t m = mask; next[m] >= 0; m |= std::size_t{1} << next[m]) {
        const std::size_t after = m | (std::size_t{1} << next[m]);
        gain.push_back(left[m] - left[after]);
        time.push_back(sub.min_time[next[m]]);
      }
      blocks_[c][mask] = sidney_blocks(gain.data(), time.data(), static_cast<int>(gain.size()));
    }
  }

  struct FlatTables {
    std::vector<double> revealed, pick;
    std::vector<std::uint64_t> relevant;
    std::vector<char> done;
  };

  const Hierarchy& h_;
  NavBound nav_;
  std::vector<FlatTables> flat_;  ///< per container; empty unless flat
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
};

/// Search state: where the robot is, which key-places have nothing open
/// left to show, and how far each container's plan has gone. Packed in 32
/// bytes; the unrevealed weight rides along.
struct HState {
  std::uint64_t done;
  std::uint8_t at;
  std::uint8_t progress[kMaxContainers + 1];
  double unrevealed;
  bool operator==(const HState& o) const { return std::memcmp(this, &o, 32) == 0; }
};
static_assert(sizeof(HState) == 40, "packed state");

struct HAction {
  std::int16_t kind = 0;   ///< 0 visit, 1 container step
  std::int16_t index = 0;  ///< key-place (visit) or container (step)
  std::int16_t count = 0;  ///< objects picked by a container step
  std::int16_t object = -1;  ///< flat container: the local object picked
};

class HierarchicalDomain {
 public:
  using State = HState;
  using Action = HAction;

  HierarchicalDomain(const Model& m, bool whole_blocks, bool stay) : m_(m), h_(m.h()), whole_blocks_(whole_blocks), stay_(stay) {}

  /// Stay dominance (docs/omega2.md): standing at container c whose next
  /// block reveals weight per second at least as fast as any loop away from
  /// c could (no faster than the best next block of another container, or
  /// than an arrival's open weight over the shortest way in), some optimal
  /// continuation takes that block now.
  int forced_container(const State& s) const {
    int c = -1;
    for (std::size_t i = 0; i < h_.containers.size(); ++i)
      if (h_.containers[i].keyplace == s.at && m_.has_work(i, s.progress[i])) c = static_cast<int>(i);
    // A flat container here has no next block to take; another one's first
    // relaxed block bounds the ratio of any of its prefixes (build_flat).
    if (c < 0 || h_.containers[c].flat) return -1;
    const double mine = m_.block_ratio(c, s.progress[c]);
    for (std::size_t i = 0; i < h_.containers.size(); ++i)
      if (static_cast<int>(i) != c && m_.has_work(i, s.progress[i]) &&
          m_.block_ratio(i, s.progress[i]) > mine)
        return -1;
    double open[64] = {0};
    for (std::size_t g = 0; g < h_.nav.size(); ++g)
      if (!(h_.nav[g].keyplaces & s.done))
        for (std::uint64_t b = h_.nav[g].keyplaces; b; b &= b - 1) open[__builtin_ctzll(b)] += h_.nav[g].weight;
    for (int k = 0; k < h_.num_keyplaces; ++k)
      if (open[k] > 0 && k != s.at && !(open[k] <= mine * m_.entry(k))) return -1;
    return c;
  }

  State start() const {
    State s;
    std::memset(&s, 0, sizeof s);
    s.at = static_cast<std::uint8_t>(h_.start);
    s.done = m_.close(std::uint64_t{1} << h_.start);
    s.unrevealed = unrevealed(s);
    return s;
  }
  double unrevealed(const State& s) const {
    double w = m_.nav_unrevealed(s.done);
    for (std::size_t c = 0; c < h_.containers.size(); ++c) {
      const ContainerPlan& plan = h_.containers[c];
      double left = plan.weight;
      if (plan.flat) {
        left -= m_.flat_revealed(c, s.progress[c]);
      } else {
        for (int i = 0; i < s.progress[c]; ++i) left -= plan.gain[i];
      }
      w += std::max(0.0, left);
    }
    return w;
  }
  bool is_goal(const State& s) const {
    if (s.done != m_.all_done()) return false;
    for (std::size_t c = 0; c < h_.containers.size(); ++c)
      if (m_.has_work(c, s.progress[c])) return false;
    return true;
  }
  double heuristic(const State& s) const {
    return m_.heuristic(s.at, s.done, s.progress);
  }
  std::uint64_t hash(const State& s) const {
    std::uint64_t w[4];
    std::memcpy(w, &s, 32);
    return detail::mix64(w[0] ^ detail::mix64(w[1] ^ detail::mix64(w[2] ^ detail::mix64(w[3]))));
  }

  /// Moves to k: cost, and the state on arrival.
  State arrive(const State& s, int k, double& cost) const {
    State t = s;
    cost = s.unrevealed * h_.travel[s.at][k];
    t.at = static_cast<std::uint8_t>(k);
    std::uint64_t done = m_.close(s.done | (std::uint64_t{1} << k));
    if (done != s.done) {
      t.done = done;
      t.unrevealed -= m_.nav_revealed(s.done, done);
    }
    return t;
  }

  template <class Emit>
  void successors(const State& s, Emit&& emit) const {
    const int forced = stay_ ? forced_container(s) : -1;
    for (int k = 0; k < h_.num_keyplaces && forced < 0; ++k) {
      if (k == s.at || (s.done >> k & 1)) continue;
      double cost;
      State t = arrive(s, k, cost);
      if (is_goal(t)) t.unrevealed = 0;
      emit(t, HAction{0, static_cast<std::int16_t>(k)}, cost);
    }
    for (std::size_t c = 0; c < h_.containers.size(); ++c) {
      const ContainerPlan& plan = h_.containers[c];
      int p = s.progress[c];
      if (!m_.has_work(c, p)) continue;
      if (forced >= 0 && static_cast<int>(c) != forced) continue;
      if (plan.flat) {
        // Any object worth picking now, one at a time.
        for (std::uint64_t b = m_.flat_relevant(c, p) & ~static_cast<std::uint64_t>(p); b; b &= b - 1) {
          const int o = __builtin_ctzll(b);
          const double tp = m_.flat_pick(c, p, o);
          if (tp < 0) continue;
          double cost = 0;
          State t = plan.keyplace == s.at ? s : arrive(s, plan.keyplace, cost);
          cost += t.unrevealed * tp;
          const int q = p | (1 << o);
          t.unrevealed -= m_.flat_revealed(c, q) - m_.flat_revealed(c, p);
          t.progress[c] = static_cast<std::uint8_t>(q);
          if (is_goal(t)) t.unrevealed = 0;
          emit(t, HAction{1, static_cast<std::int16_t>(c), 1, static_cast<std::int16_t>(o)}, cost);
        }
        continue;
      }
      // Whole Sidney blocks: leaving a container inside one is never needed
      // (docs/omega2.md has the exchange argument).
      const int count = whole_blocks_ ? m_.block_steps(c, p) : 1;
      double cost = 0;
      State t = plan.keyplace == s.at ? s : arrive(s, plan.keyplace, cost);
      for (int i = p; i < p + count; ++i) {
        cost += t.unrevealed * plan.time[i];
        t.unrevealed -= plan.gain[i];
      }
      t.progress[c] = static_cast<std::uint8_t>(p + count);
      if (is_goal(t)) t.unrevealed = 0;
      emit(t, HAction{1, static_cast<std::int16_t>(c), static_cast<std::int16_t>(count)}, cost);
    }
  }

 private:
  const Model& m_;
  const Hierarchy& h_;
  bool whole_blocks_;
  bool stay_;
};

std::vector<Step> to_steps(const Hierarchy& h, const std::vector<HAction>& actions) {
  std::vector<Step> steps;
  int at = h.start;
  std::vector<int> progress(h.containers.size(), 0);
  for (const HAction& a : actions) {
    int k = a.kind == 0 ? a.index : h.containers[a.index].keyplace;
    if (k != at) steps.push_back(Step::move(k));
    at = k;
    if (a.kind == 1 && h.containers[a.index].flat)
      steps.push_back(Step::pick(h.containers[a.index].sub.objects[a.object]));
    else if (a.kind == 1)
      for (int i = 0; i < a.count; ++i) steps.push_back(Step::pick(h.containers[a.index].objects[progress[a.index]++]));
  }
  return steps;
}

struct ProbeImpl {
  Problem problem;
  CompiledProblem cp;
  Hierarchy h;
  std::unique_ptr<Model> model;
  std::unique_ptr<HierarchicalDomain> domain;
};

HState to_hstate(const HierarchicalDomain& d, const HierarchicalProbe::State& s) {
  HState t;
  std::memset(&t, 0, sizeof t);
  t.at = static_cast<std::uint8_t>(s.at);
  t.done = s.done;
  for (std::size_t c = 0; c < s.progress.size(); ++c) t.progress[c] = static_cast<std::uint8_t>(s.progress[c]);
  t.unrevealed = d.unrevealed(t);
  return t;
}

HierarchicalProbe::State from_hstate(const HState& s, std::size_t containers) {
  HierarchicalProbe::State t{s.at, s.done, {}};
  for (std::size_t c = 0; c < containers; ++c) t.progress.push_back(s.progress[c]);
  return t;
}

}  // namespace

HierarchicalProbe make_probe(const Problem& problem, const HierarchicalSettings& settings) {
  auto impl = std::make_shared<ProbeImpl>();
  impl->problem = problem;
  impl->cp = compile(problem);
  Assumptions a = check_assumptions(problem, impl->cp);
  if (!a.hold()) throw Error("Omega^2 probe: assumptions broken: " + a.summary());
  impl->h = build_hierarchy(problem, impl->cp, settings.intra, Termination{}, settings.exact_containers);
  impl->model = std::make_unique<Model>(impl->h, settings.nav, settings.max_tour_keyplaces);
  impl->domain = std::make_unique<HierarchicalDomain>(*impl->model, settings.whole_blocks, settings.stay_dominance);
  HierarchicalProbe probe;
  probe.impl = impl;
  return probe;
}

double HierarchicalProbe::heuristic(const State& s) const {
  auto* p = static_cast<ProbeImpl*>(impl.get());
  return p->domain->heuristic(to_hstate(*p->domain, s));
}

std::vector<std::pair<HierarchicalProbe::State, double>> HierarchicalProbe::successors(const State& s) const {
  auto* p = static_cast<ProbeImpl*>(impl.get());
  std::vector<std::pair<State, double>> out;
  p->domain->successors(to_hstate(*p->domain, s), [&](const HState& t, const HAction&, double cost) {
    out.emplace_back(from_hstate(t, p->h.containers.size()), cost);
  });
  return out;
}

HierarchicalProbe::State HierarchicalProbe::start() const {
  auto* p = static_cast<ProbeImpl*>(impl.get());
  return from_hstate(p->domain->start(), p->h.containers.size());
}

bool HierarchicalProbe::is_goal(const State& s) const {
  auto* p = static_cast<ProbeImpl*>(impl.get());
  return p->domain->is_goal(to_hstate(*p->domain, s));
}

Plan hierarchical_plan(const Problem& problem, const CompiledProblem& cp, const HierarchicalSettings& settings,
                       const Termination& termination, const ImprovementCallback& on_improvement) {
  Plan plan;
  Hierarchy h = build_hierarchy(problem, cp, settings.intra, termination, settings.exact_containers);
  SearchResult<HAction> r;
  if (settings.anytime) {
    // A first solution fast: weighted A* at the first epsilon with the
    // paper's h_nav, which needs no tour table. The tight heuristic's table
    // (2^viewpoints x viewpoints entries) can take a fraction of a second to
    // build; ARA* then starts on it, and only cheaper solutions (and the
    // final epsilon-1 one) are reported after the quick one.
    double reported = kInf;
    SearchSolution<HAction> quick;
    if (settings.nav == NavBound::tight) {
      Model fast(h, NavBound::paper);
      HierarchicalDomain fast_domain(fast, settings.whole_blocks, settings.stay_dominance);
      auto q = astar(fast_domain, termination, std::max(1.0, settings.arastar.initial_epsilon));
      detail::record_search_stats(plan, q.stats);
      if (q.solution.found) {
        quick = q.solution;
        quick.bound = std::min(quick.bound, std::max(1.0, settings.arastar.initial_epsilon));
        reported = quick.cost;
        if (on_improvement)
          on_improvement(Improvement{termination.elapsed_s(), quick.cost, quick.bound,
                                     settings.arastar.initial_epsilon, q.stats.expanded});
      }
    }
    Model model(h, settings.nav, settings.max_tour_keyplaces);
    HierarchicalDomain domain(model, settings.whole_blocks, settings.stay_dominance);
    r = arastar(domain, settings.arastar, termination, [&](const AraStarIteration<HAction>& it) {
      if (!(it.cost < reported) && it.epsilon > 1.0) return;
      reported = std::min(reported, it.cost);
      Improvement imp{it.time_s, it.cost, it.bound, it.epsilon, it.expanded};
      if (on_improvement) on_improvement(imp);
    });
    if (quick.found && (!r.solution.found || quick.cost < r.solution.cost)) {
      quick.lower_bound = std::max(quick.lower_bound, r.solution.lower_bound);
      quick.bound = std::min(quick.bound, quick.lower_bound > 0 ? quick.cost / quick.lower_bound : kInf);
      r.solution = quick;
    }
  } else {
    Model model(h, settings.nav, settings.max_tour_keyplaces);
    HierarchicalDomain domain(model, settings.whole_blocks, settings.stay_dominance);
    r = astar(domain, termination);
  }
  detail::record_search_stats(plan, r.stats);
  plan.stats.expanded += h.intra_expansions;
  plan.stats.extra["containers"] = static_cast<double>(h.containers.size());
  if (!r.solution.found) {
    plan.status = detail::status_without_solution(r.stop);
    return plan;
  }
  plan.steps = to_steps(h, r.solution.actions);
  plan.cost = r.solution.cost;
  // What is proven: the cost is within hierarchy_bound of the best plan that
  // takes the objects of each chain container (not flat) in that
  // container's own optimal order. Cho et al.'s theorem says no better plan
  // exists; its proof assumes what Dogar's Theorem 3 assumes, it fails with
  // alternatives (which is why those containers are flat by default), and
  // it is unproven here without them (docs/omega2.md). When no chain has a
  // choice of order (every container flat, or with one object), the search
  // covered every plan: a finished A* is optimal. Otherwise the status
  // claims feasibility, and lower_bound is the flat heuristic at the
  // start, a bound valid for every problem.
  int flat_containers = 0, chains_with_alternatives = 0;
  bool intra_optimal = true, every_plan = true;
  for (const ContainerPlan& c : h.containers) {
    flat_containers += c.flat;
    if (!c.flat) {
      intra_optimal = intra_optimal && c.optimal;
      chains_with_alternatives += has_alternatives(c.sub);
      every_plan = every_plan && c.sub.size() <= 1;
    }
  }
  const bool finished = r.stop == StopReason::none && r.solution.bound <= 1.0;
  plan.status = !every_plan ? Status::feasible : finished ? Status::optimal : Status::bounded;
  plan.stats.extra["hierarchy_bound"] = r.solution.bound;
  plan.stats.extra["hierarchy_lower_bound"] = r.solution.lower_bound;
  plan.stats.lower_bound = every_plan ? r.solution.lower_bound
                                      : std::min(plan.cost, flat::flat_heuristic(cp, flat::FlatHeuristic::general,
                                                                                 cp.start, {}, {}));
  plan.stats.extra["flat_containers"] = flat_containers;
  plan.message = std::string(finished ? "optimal" : "bounded") +
                 (every_plan ? std::string(" over every plan (every container searched object by object)")
                             : std::string(" among plans that take each chain container in its own optimal order")) +
                 (flat_containers && !every_plan
                      ? " (" + std::to_string(flat_containers) + " containers searched object by object)"
                      : std::string()) +
                 (chains_with_alternatives ? "; " + std::to_string(chains_with_alternatives) +
                                                 " container(s) with alternatives follow their own order"
                                           : std::string()) +
                 (intra_optimal ? "" : " (some container plans were cut short)") +
                 (every_plan ? "" : "; not proven optimal overall (docs/omega2.md)") +
                 (r.stop != StopReason::none ? std::string("; stopped by ") + to_string(r.stop) : std::string());
  return plan;
}

}  // namespace objsearch::omega2
