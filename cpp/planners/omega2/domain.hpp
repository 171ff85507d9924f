#pragma once
// Omega^2's search space (Cho et al. Sec. IV): actions are key-places
// (visit a viewpoint; go to a container and take the next block of its
// plan, or, for a container searched object by object, any object), with
// the heuristic of bounds.hpp. Internal to Omega^2; the tests walk it to
// check the heuristic.
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "bounds.hpp"
#include "objsearch/search/astar.hpp"
#include "objsearch/random.hpp"

namespace objsearch::omega2::detail {

/// Search state: where the robot is, which key-places have nothing open
/// left to show, and how far each container's plan has gone (a container
/// group of several key-places keeps its state index in two bytes, the
/// second after every container's first; HierarchyBounds::high_slot).
/// Packed in 32 bytes; the unrevealed weight rides along.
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
  std::int16_t object = -1;  ///< by-object container: the local object picked
};

class HierarchicalDomain {
 public:
  using State = HState;
  using Action = HAction;

  HierarchicalDomain(const HierarchyBounds& m, bool whole_blocks, bool stay)
      : m_(m), h_(m.h()), whole_blocks_(whole_blocks), stay_(stay) {}

  /// Stay dominance (docs/omega2.md): standing at container c whose next
  /// block reveals weight per second at least as fast as any loop away from
  /// c could (no faster than the best next block of another container, or
  /// than an arrival's open weight over the shortest way in), some optimal
  /// continuation takes that block now.
  int forced_container(const State& s) const {
    int c = -1;
    for (std::size_t i = 0; i < h_.containers.size(); ++i)
      if (h_.containers[i].keyplace == s.at && m_.has_work(i, progress(s, i))) c = static_cast<int>(i);
    // A by-object container here has no next block to take; another one's first
    // relaxed block bounds the ratio of any of its prefixes (build_by_object).
    if (c < 0 || h_.containers[c].by_object) return -1;
    const double mine = m_.block_ratio(c, s.progress[c]);
    for (std::size_t i = 0; i < h_.containers.size(); ++i)
      if (static_cast<int>(i) != c && m_.has_work(i, progress(s, i)) &&
          m_.block_ratio(i, progress(s, i)) > mine)
        return -1;
    double open[64] = {0};
    for (std::size_t g = 0; g < h_.nav.size(); ++g)
      if (!(h_.nav[g].keyplaces & s.done))
        for (std::uint64_t b = h_.nav[g].keyplaces; b; b &= b - 1) open[__builtin_ctzll(b)] += h_.nav[g].weight;
    // A container group's cells waiting only for an arrival: any detour
    // showing them enters one of its key-places (docs/omega2.md).
    for (std::size_t i = 0; i < h_.containers.size(); ++i)
      if (h_.containers[i].multi_keyplace())
        for (int k : h_.containers[i].keyplaces) open[k] += m_.awaiting_arrival(i, progress(s, i));
    for (int k = 0; k < h_.num_keyplaces; ++k)
      if (open[k] > 0 && k != s.at && !(open[k] <= mine * m_.entry(k))) return -1;
    return c;
  }

  State start() const {
    State s;
    std::memset(&s, 0, sizeof s);
    s.at = static_cast<std::uint8_t>(h_.start);
    s.done = m_.close(std::uint64_t{1} << h_.start);
    // A group cell seen openly from the start key-place is seen at once.
    if (const int c = m_.group_at(h_.start); c >= 0) set_progress(s, c, m_.after_arrival(h_.start, 0));
    s.unrevealed = unrevealed(s);
    return s;
  }
  /// Container c's progress: its plan index or by-object state.
  int progress(const State& s, std::size_t c) const {
    const int hi = m_.high_slot(c);
    return hi < 0 ? s.progress[c] : s.progress[c] | s.progress[hi] << 8;
  }
  void set_progress(State& s, std::size_t c, int p) const {
    s.progress[c] = static_cast<std::uint8_t>(p & 255);
    if (const int hi = m_.high_slot(c); hi >= 0) s.progress[hi] = static_cast<std::uint8_t>(p >> 8);
  }

  double unrevealed(const State& s) const {
    double w = m_.nav_unrevealed(s.done);
    for (std::size_t c = 0; c < h_.containers.size(); ++c) {
      const ContainerPlan& plan = h_.containers[c];
      double left = plan.weight;
      if (plan.by_object) {
        left -= m_.object_revealed(c, progress(s, c));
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
      if (m_.has_work(c, progress(s, c))) return false;
    return true;
  }
  double heuristic(const State& s) const {
    if (!m_.has_wide()) return m_.heuristic(s.at, s.done, s.progress);
    int p[kMaxContainers + 1];
    for (std::size_t c = 0; c < h_.containers.size(); ++c) p[c] = progress(s, c);
    return m_.heuristic(s.at, s.done, p);
  }
  /// The search's lazy evaluation (best_first.hpp): cheap_heuristic at
  /// generation, heuristic() once a state reaches the top of OPEN.
  bool lazy_heuristic() const { return lazy_; }
  /// The bounds keep their memos per search_slot or shared safely: A*'s
  /// parallel rounds may evaluate them on two threads (best_first.hpp).
  void prepare_parallel_heuristic() const { m_.prepare_parallel(); }
  void set_lazy_heuristic(bool lazy) { lazy_ = lazy; }
  double cheap_heuristic(const State& s) const {
    if (!m_.has_wide()) return m_.cheap_heuristic(s.at, s.done, s.progress);
    int p[kMaxContainers + 1];
    for (std::size_t c = 0; c < h_.containers.size(); ++c) p[c] = progress(s, c);
    return m_.cheap_heuristic(s.at, s.done, p);
  }
  std::uint64_t hash(const State& s) const {
    std::uint64_t w[4];
    std::memcpy(w, &s, 32);
    return mix64(w[0] ^ mix64(w[1] ^ mix64(w[2] ^ mix64(w[3]))));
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
    // A container group's cells whose view at k is clear are seen now.
    if (const int c = m_.group_at(k); c >= 0) {
      const int p = progress(t, c), q = m_.after_arrival(k, p);
      if (q != p) {
        t.unrevealed -= m_.object_revealed(c, q) - m_.object_revealed(c, p);
        set_progress(t, c, q);
      }
    }
    return t;
  }
  /// Whether arriving at k shows a container group's cells.
  bool arrival_shows(const State& s, int k) const {
    const int c = m_.group_at(k);
    if (c < 0) return false;
    const int p = progress(s, c);
    return m_.after_arrival(k, p) != p;
  }

  template <class Emit>
  void successors(const State& s, Emit&& emit) const {
    const int forced = stay_ ? forced_container(s) : -1;
    for (int k = 0; k < h_.num_keyplaces && forced < 0; ++k) {
      if (k == s.at || ((s.done >> k & 1) && !arrival_shows(s, k))) continue;
      double cost;
      State t = arrive(s, k, cost);
      if (is_goal(t)) t.unrevealed = 0;
      emit(t, HAction{0, static_cast<std::int16_t>(k)}, cost);
    }
    for (std::size_t c = 0; c < h_.containers.size(); ++c) {
      const ContainerPlan& plan = h_.containers[c];
      const int p = progress(s, c);
      if (!m_.has_work(c, p)) continue;
      if (forced >= 0 && static_cast<int>(c) != forced) continue;
      if (plan.by_object) {
        // Any object worth picking now, one at a time, at its key-place.
        for (std::uint64_t b = m_.object_relevant(c, p) & ~m_.object_removed(c, p); b; b &= b - 1) {
          const int o = __builtin_ctzll(b);
          const double tp = m_.object_pick(c, p, o);
          if (tp < 0) continue;
          double cost = 0;
          const int kp = plan.object_keyplace[o];
          State t = kp == s.at ? s : arrive(s, kp, cost);
          const int r = progress(t, c), q = m_.object_next(c, r, o);  // r: after what the arrival showed
          if (q < 0) continue;  // the arrival showed what o would: not worth picking any more
          cost += t.unrevealed * tp;
          t.unrevealed -= m_.object_revealed(c, q) - m_.object_revealed(c, r);
          set_progress(t, c, q);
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
  const HierarchyBounds& m_;
  const Hierarchy& h_;
  bool whole_blocks_;
  bool stay_;
  bool lazy_ = false;
};

/// Which terms of the tight bound the search evaluates (docs/omega2.md,
/// "Which terms the search evaluates"): A* with every term for
/// `expansions` expansions, counting at how many evaluated states each term
/// is above all the others; the two relaxations R + L + M + X (the dearest
/// terms to evaluate) are left out where they never are. h_manip + A (or
/// h_nav) and P stay. Any subset of the terms is admissible and consistent
/// (each term is), so the choice changes the search's speed, not the cost
/// it returns. `expanded`: the probe's expansions.
class TermProbe {
 public:
  using State = HState;
  using Action = HAction;
  TermProbe(const HierarchyBounds& b, const HierarchicalDomain& d) : b_(b), d_(d) {}
  State start() const { return d_.start(); }
  bool is_goal(const State& s) const { return d_.is_goal(s); }
  std::uint64_t hash(const State& s) const { return d_.hash(s); }
  template <class Emit>
  void successors(const State& s, Emit&& emit) const {
    d_.successors(s, emit);
  }
  double heuristic(const State& s) const {
    int p[kMaxContainers + 1] = {0};
    for (std::size_t c = 0; c < b_.h().containers.size(); ++c) p[c] = d_.progress(s, c);
    double v[4];
    b_.term_values(s.at, s.done, p, v);
    const double best = std::max(std::max(v[0], v[1]), std::max(v[2], v[3]));
    for (int i = 0; i < 4; ++i) {
      double others = -std::numeric_limits<double>::infinity();
      for (int j = 0; j < 4; ++j)
        if (j != i) others = std::max(others, v[j]);
      if (v[i] > others * (1 + 1e-9) + 1e-9) ++wins_[i];
    }
    return best;
  }
  /// States at which term i (bit 1 << i of HierarchyBounds::terms) was above every other.
  long long wins(int i) const { return wins_[i]; }

 private:
  const HierarchyBounds& b_;
  const HierarchicalDomain& d_;
  mutable long long wins_[4] = {0, 0, 0, 0};
};

inline std::uint32_t select_terms(const HierarchyBounds& b, const HierarchicalDomain& d, long long expansions,
                                  const Termination& outer, long long* expanded = nullptr) {
  TermProbe probe(b, d);
  Termination t;
  t.max_expansions = expansions;
  t.cancel = outer.cancel;
  t.restart();
  const auto r = astar(probe, t);
  if (expanded) *expanded = r.stats.expanded;
  std::uint32_t terms = HierarchyBounds::kTermBase | HierarchyBounds::kTermPattern;
  if (probe.wins(1) > 0) terms |= HierarchyBounds::kTermRelaxedViewpoint;
  if (probe.wins(3) > 0) terms |= HierarchyBounds::kTermRelaxedJoint;
  return terms;
}

/// The plan's steps from the search's actions.
std::vector<Step> to_steps(const Hierarchy& h, const std::vector<HAction>& actions);

}  // namespace objsearch::omega2::detail
