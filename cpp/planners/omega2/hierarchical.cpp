#include "objsearch/planners/omega2/hierarchical.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <memory>

#include "objsearch/error.hpp"
#include "objsearch/planners/detail/search_result.hpp"
#include "objsearch/planners/flat/flat.hpp"
#include "objsearch/search/astar.hpp"

namespace objsearch::omega2 {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One Sidney block of a chain suffix: a run of steps of largest
/// revealed-weight-per-second, with its internal cost.
struct Block {
  double ratio, time, gain, internal;
  int steps;  ///< objects in the block (container blocks); no initialiser: scratch arrays stay uninitialised
};

/// The precomputed model the search and its heuristic share.
class Model {
 public:
  Model(const Hierarchy& h, NavBound nav) : h_(h), nav_(nav) {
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
    for (std::size_t c = 0; c < h.containers.size(); ++c) {
      const ContainerPlan& plan = h.containers[c];
      const int m = static_cast<int>(plan.objects.size());
      blocks_[c].resize(m + 1);
      suffix_weight_[c].assign(m + 1, 0.0);
      for (int p = m - 1; p >= 0; --p) suffix_weight_[c][p] = suffix_weight_[c][p + 1] + plan.gain[p];
      for (int p = 0; p < m; ++p) {
        int i = p;
        while (i < m) {
          double v = 0, t = 0, best = -1;
          int best_end = i + 1;
          for (int j = i; j < m; ++j) {
            v += plan.gain[j];
            t += plan.time[j];
            if (v / t > best) {
              best = v / t;
              best_end = j + 1;
            }
          }
          Block b{best, 0, 0, 0, best_end - i};
          for (int j = i; j < best_end; ++j) {
            b.time += plan.time[j];
            b.gain += plan.gain[j];
          }
          double left = b.gain;
          for (int j = i; j < best_end; ++j) {
            b.internal += left * plan.time[j];
            left -= plan.gain[j];
          }
          blocks_[c][p].push_back(b);
          i = best_end;
        }
      }
    }
    single_open_.assign(K, 0.0);
    for (int g = 0; g < static_cast<int>(h.nav.size()); ++g) {
      if (__builtin_popcountll(h.nav[g].keyplaces) == 1) single_open_[__builtin_ctzll(h.nav[g].keyplaces)] += h.nav[g].weight;
      else multi_open_.push_back(g);
    }
    build_tour(nav);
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
  double block_ratio(std::size_t c, int p) const { return blocks_[c][p].front().ratio; }
  /// The shortest way into k from any other key-place.
  double entry(int k) const { return entry_[k]; }

  /// Objects in the next Sidney block of container c after p picks.
  int block_steps(std::size_t c, int p) const { return blocks_[c][p].front().steps; }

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
  /// Open weight seen once `done` grows to `later` (groups newly covered).
  double nav_revealed(std::uint64_t done, std::uint64_t later) const {
    double w = 0;
    for (const NavGroup& g : h_.nav)
      if (!(g.keyplaces & done) && (g.keyplaces & later)) w += g.weight;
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

  void build_tour(NavBound nav) {
    const int K = h_.num_keyplaces;
    std::uint64_t containers = 0;
    for (const ContainerPlan& c : h_.containers) containers |= std::uint64_t{1} << c.keyplace;
    std::uint64_t kps = 0;
    for (const NavGroup& g : h_.nav)
      if (!(g.keyplaces & containers)) kps |= g.keyplaces;
    for (int k = 0; k < K; ++k) tour_bit_[k] = -1;
    for (int k = 0; k < K; ++k)
      if (kps >> k & 1) {
        tour_bit_[k] = static_cast<int>(tour_kps_.size());
        tour_kps_.push_back(k);
      }
    const int m = static_cast<int>(tour_kps_.size());
    in_tour_group_.assign(h_.nav.size(), 0);
    if (nav != NavBound::tight || m == 0 || m > kMaxTour) return;
    tour_ = true;
    const std::size_t full = std::size_t{1} << m;
    // Weight and count of the tour groups inside each key-place set, then
    // the unrevealed ones of a visited set are those inside its complement.
    std::vector<double> inside(full, 0.0);
    std::vector<int> inside_count(full, 0);
    for (std::size_t g = 0; g < h_.nav.size(); ++g) {
      if (h_.nav[g].keyplaces & containers) continue;
      in_tour_group_[g] = 1;
      std::size_t mask = 0;
      for (std::uint64_t b = h_.nav[g].keyplaces; b; b &= b - 1) mask |= std::size_t{1} << tour_bit_[__builtin_ctzll(b)];
      inside[mask] += h_.nav[g].weight;
      inside_count[mask] += 1;
    }
    for (int i = 0; i < m; ++i)
      for (std::size_t set = 0; set < full; ++set)
        if (set >> i & 1) {
          inside[set] += inside[set ^ (std::size_t{1} << i)];
          inside_count[set] += inside_count[set ^ (std::size_t{1} << i)];
        }
    tour_left_.resize(full);
    tour_count_.resize(full);
    for (std::size_t set = 0; set < full; ++set) {
      tour_left_[set] = inside[(full - 1) ^ set];
      tour_count_[set] = inside_count[(full - 1) ^ set];
    }
    tour_cost_.assign(full * m, 0.0);
    // Distances between tour key-places, row-major, for a tight inner loop.
    std::vector<double> d(static_cast<std::size_t>(m) * m);
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) d[j * m + k] = h_.travel[tour_kps_[j]][tour_kps_[k]];
    std::vector<double> next_cost(m);
    for (std::size_t set = full; set-- > 0;) {
      if (tour_count_[set] == 0) continue;
      // The cost-to-go after stepping to each k outside the set, gathered
      // once per set (not once per (j, k)).
      for (int k = 0; k < m; ++k)
        next_cost[k] = (set >> k & 1) ? kInf : tour_cost_[(set | (std::size_t{1} << k)) * m + k];
      const double w = tour_left_[set];
      for (int j = 0; j < m; ++j) {
        if (!(set >> j & 1)) continue;
        const double* row = &d[static_cast<std::size_t>(j) * m];
        double best = kInf;
        for (int k = 0; k < m; ++k) best = std::min(best, w * row[k] + next_cost[k]);
        tour_cost_[set * m + j] = best;
      }
    }
  }

  /// The tour bound at (at, done).
  double tour_value(int at, std::uint64_t done) const {
    const int m = static_cast<int>(tour_kps_.size());
    std::size_t set = 0;
    for (int j = 0; j < m; ++j)
      if (done >> tour_kps_[j] & 1) set |= std::size_t{1} << j;
    if (tour_count_[set] == 0) return 0.0;
    if (tour_bit_[at] >= 0 && (set >> tour_bit_[at] & 1)) return tour_cost_[set * m + tour_bit_[at]];
    double best = kInf;
    for (int k = 0; k < m; ++k) {
      if (set >> k & 1) continue;
      std::size_t next = set | (std::size_t{1} << k);
      best = std::min(best, tour_left_[set] * h_.travel[at][tour_kps_[k]] + tour_cost_[next * m + k]);
    }
    return best;
  }

  /// h_manip: the optimal interleaving of the remaining container plans as
  /// chains with free travel: their Sidney blocks merged by ratio.
  template <class Progress>
  double h_manip(const Progress& progress) const {
    const Block* list[512];
    int n = 0;
    double w = 0;
    for (std::size_t c = 0; c < h_.containers.size(); ++c) {
      int p = progress[c];
      w += suffix_weight_[c][p];
      for (const Block& b : blocks_[c][p])
        if (n < 512) list[n++] = &b;
    }
    std::sort(list, list + n, [](const Block* a, const Block* b) { return a->ratio > b->ratio; });
    double cost = 0;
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
    // Key-places with weight of their own still to show.
    int container_of[64];
    double open[64];
    std::fill(container_of, container_of + 64, -1);
    std::uint64_t pending = 0;
    for (int k = 0; k < h_.num_keyplaces; ++k) {
      open[k] = (done >> k & 1) ? 0.0 : single_open_[k];
      if (open[k] > 0 && k != at) pending |= std::uint64_t{1} << k;  // a predecessor of entry legs either way
      if (tour_ && tour_bit_[k] >= 0) open[k] = 0.0;                   // its weight goes to the tour bound
    }
    for (std::size_t c = 0; c < h_.containers.size(); ++c) {
      int k = h_.containers[c].keyplace;
      if (suffix_weight_[c][progress[c]] > 0 || progress[c] < static_cast<int>(h_.containers[c].objects.size())) {
        container_of[k] = static_cast<int>(c);
        if (k != at) pending |= std::uint64_t{1} << k;
      }
    }
    Block heads[64];  // one entry leg per chain
    const Block* order[600];
    int nb = 0, nh = 0;
    auto push_chain = [&](int k) {
      Block head{0, 0, 0, 0, 0};
      bool has_head = false;
      if (k != at) {
        double e = h_.travel[at][k];
        for (std::uint64_t u = pending; u; u &= u - 1) {
          int j = __builtin_ctzll(u);
          if (j != k) e = std::min(e, h_.travel[j][k]);
        }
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
      if (!(tour_ && tour_bit_[k] >= 0 && container_of[k] < 0)) push_chain(k);
    }
    if (container_of[at] >= 0) push_chain(at);
    std::sort(order, order + nb, [](const Block* a, const Block* b) { return a->ratio > b->ratio; });
    double relaxed = 0, t = 0;
    for (int i = 0; i < nb; ++i) {
      relaxed += t * order[i]->gain + order[i]->internal;
      t += order[i]->time;
    }
    // Open groups seen from several key-places: direct travel to the nearest.
    for (int g : multi_open_)
      if (!(h_.nav[g].keyplaces & done) && !(tour_ && in_tour_group_[g])) relaxed += h_.nav[g].weight * nav_dist_[at][g];
    if (tour_) relaxed += tour_value(at, done);
    return std::max(base, relaxed);
  }

 private:
  const Hierarchy& h_;
  NavBound nav_;
  std::vector<std::vector<int>> nav_of_kp_;
  std::vector<std::vector<double>> nav_dist_;
  std::vector<std::vector<std::vector<Block>>> blocks_;
  std::vector<std::vector<double>> suffix_weight_;
  // The tour bound: exact minimum latency of revealing the open groups seen
  // only from non-container key-places (tour_kps_), travel only, by dynamic
  // programming over the visited subsets (when there are at most kMaxTour).
  static constexpr int kMaxTour = 20;
  std::vector<int> tour_kps_;
  int tour_bit_[64];
  std::vector<char> in_tour_group_;  ///< per open group: handled by the tour bound
  std::vector<double> tour_left_;    ///< unrevealed tour weight per visited subset
  std::vector<int> tour_count_;      ///< unrevealed tour groups per visited subset
  std::vector<double> tour_cost_;    ///< [subset * m + j]: cost-to-go standing at tour_kps_[j]
  bool tour_ = false;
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
      if (h_.containers[i].keyplace == s.at && s.progress[i] < h_.containers[i].objects.size()) c = static_cast<int>(i);
    if (c < 0) return -1;
    const double mine = m_.block_ratio(c, s.progress[c]);
    for (std::size_t i = 0; i < h_.containers.size(); ++i)
      if (static_cast<int>(i) != c && s.progress[i] < h_.containers[i].objects.size() &&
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
      for (int i = 0; i < s.progress[c]; ++i) left -= plan.gain[i];
      w += std::max(0.0, left);
    }
    return w;
  }
  bool is_goal(const State& s) const {
    if (s.done != m_.all_done()) return false;
    for (std::size_t c = 0; c < h_.containers.size(); ++c)
      if (s.progress[c] < h_.containers[c].objects.size()) return false;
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
      if (p >= static_cast<int>(plan.objects.size())) continue;
      if (forced >= 0 && static_cast<int>(c) != forced) continue;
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
    if (a.kind == 1)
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
  impl->h = build_hierarchy(problem, impl->cp, settings.intra, Termination{});
  impl->model = std::make_unique<Model>(impl->h, settings.nav);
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
  Hierarchy h = build_hierarchy(problem, cp, settings.intra, termination);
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
    Model model(h, settings.nav);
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
    Model model(h, settings.nav);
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
  // takes each container's objects in that container's own optimal order.
  // Cho et al.'s theorem says no better plan exists, but its proof assumes
  // what Dogar's Theorem 3 assumes, and it fails with alternative views
  // (docs/omega2.md). So the status claims feasibility, and lower_bound is
  // the flat heuristic at the start, a bound valid for every problem.
  plan.status = Status::feasible;
  plan.stats.extra["hierarchy_bound"] = r.solution.bound;
  plan.stats.extra["hierarchy_lower_bound"] = r.solution.lower_bound;
  plan.stats.lower_bound = std::min(plan.cost, flat::flat_heuristic(problem, flat::FlatHeuristic::general,
                                                                     problem.start, {}, {}));
  const bool intra_optimal = std::all_of(h.containers.begin(), h.containers.end(),
                                         [](const ContainerPlan& c) { return c.optimal; });
  plan.message = std::string(r.stop == StopReason::none && r.solution.bound <= 1.0 ? "optimal" : "bounded") +
                 " among plans that follow each container's own optimal order" +
                 (intra_optimal ? "" : " (some container plans were cut short)") +
                 "; not proven optimal overall (docs/omega2.md)" +
                 (r.stop != StopReason::none ? std::string("; stopped by ") + to_string(r.stop) : std::string());
  return plan;
}

}  // namespace objsearch::omega2
