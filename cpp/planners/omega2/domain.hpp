#pragma once
// Omega^2's search space (Cho et al. Sec. IV): actions are key-places
// (visit a viewpoint; go to a container and take the next block of its
// plan, or, for a container searched object by object, any object), with
// the heuristic of bounds.hpp. Internal to Omega^2; the tests walk it to
// check the heuristic.
#include <cstdint>
#include <cstring>
#include <vector>

#include "bounds.hpp"
#include "objsearch/random.hpp"

namespace objsearch::omega2::detail {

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
      if (h_.containers[i].keyplace == s.at && m_.has_work(i, s.progress[i])) c = static_cast<int>(i);
    // A by-object container here has no next block to take; another one's first
    // relaxed block bounds the ratio of any of its prefixes (build_by_object).
    if (c < 0 || h_.containers[c].by_object) return -1;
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
      if (plan.by_object) {
        left -= m_.object_revealed(c, s.progress[c]);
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
      if (plan.by_object) {
        // Any object worth picking now, one at a time.
        for (std::uint64_t b = m_.object_relevant(c, p) & ~static_cast<std::uint64_t>(p); b; b &= b - 1) {
          const int o = __builtin_ctzll(b);
          const double tp = m_.object_pick(c, p, o);
          if (tp < 0) continue;
          double cost = 0;
          State t = plan.keyplace == s.at ? s : arrive(s, plan.keyplace, cost);
          cost += t.unrevealed * tp;
          const int q = p | (1 << o);
          t.unrevealed -= m_.object_revealed(c, q) - m_.object_revealed(c, p);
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
  const HierarchyBounds& m_;
  const Hierarchy& h_;
  bool whole_blocks_;
  bool stay_;
};

/// The plan's steps from the search's actions.
std::vector<Step> to_steps(const Hierarchy& h, const std::vector<HAction>& actions);

}  // namespace objsearch::omega2::detail
