#include "objsearch/planners/flat/flat.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

#include "objsearch/error.hpp"
#include "objsearch/planners/detail/search_result.hpp"
#include "objsearch/search/astar.hpp"

namespace objsearch::flat {
namespace {

using u128 = unsigned __int128;
constexpr double kInf = std::numeric_limits<double>::infinity();

inline u128 obit(int i) { return u128{1} << i; }
inline int ctz128(u128 x) {
  std::uint64_t lo = static_cast<std::uint64_t>(x);
  return lo ? __builtin_ctzll(lo) : 64 + __builtin_ctzll(static_cast<std::uint64_t>(x >> 64));
}
template <class F>
inline void for_bits(u128 x, F&& f) {
  for (; x; x &= x - 1) f(ctz128(x));
}
u128 to_u128(const Bitset& b) {
  u128 m = 0;
  b.for_each([&](int o) { m |= obit(o); });
  return m;
}

struct FGroup {
  double weight;
  std::vector<std::pair<int, u128>> views;  ///< (key-place, occluders)
  u128 objects;                             ///< union of the views
  std::vector<int> ranked;                  ///< single view: occluders in rank order
};

struct FObject {
  int keyplace;
  std::vector<std::pair<double, u128>> grasps;  ///< shortest first
  double min_time;
};

class FlatModel {
 public:
  FlatModel(const CompiledProblem& cp, FlatHeuristic heuristic) : heuristic_(heuristic) {
    n_ = cp.num_objects;
    K_ = cp.num_keyplaces;
    travel_ = cp.travel_time;
    start_ = cp.start;
    for (const CompiledObject& o : cp.objects) {
      FObject fo{o.keyplace, {}, o.min_time};
      for (const CompiledGrasp& g : o.grasps) fo.grasps.emplace_back(g.time, to_u128(g.blocked_by));
      objects_.push_back(fo);
    }
    // Rank for the sticky assignment of joint groups (as in Dogar's astar).
    std::vector<double> alone(n_, 0.0);
    for (const CellGroup& g : cp.groups)
      if (g.views.size() == 1 && g.views[0].occluders.count() == 1)
        g.views[0].occluders.for_each([&](int o) { alone[o] += g.weight; });
    std::vector<int> order(n_);
    for (int i = 0; i < n_; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return alone[a] / objects_[a].min_time < alone[b] / objects_[b].min_time;
    });
    groups_at_.assign(K_, {});
    groups_of_.assign(n_, {});
    for (const CellGroup& g : cp.groups) {
      FGroup fg{g.weight, {}, 0, {}};
      for (const GroupView& v : g.views) {
        u128 m = to_u128(v.occluders);
        fg.views.emplace_back(v.keyplace, m);
        fg.objects |= m;
      }
      if (fg.views.size() == 1)
        for (int o : order)
          if (fg.views[0].second & obit(o)) fg.ranked.push_back(o);
      const int gi = static_cast<int>(groups_.size());
      for (const auto& [kp, occ] : fg.views) {
        if (groups_at_[kp].empty() || groups_at_[kp].back() != gi) groups_at_[kp].push_back(gi);
        for_bits(occ, [&](int o) {
          if (objects_[o].keyplace == kp && (groups_of_[o].empty() || groups_of_[o].back() != gi))
            groups_of_[o].push_back(gi);
        });
      }
      groups_.push_back(std::move(fg));
    }
    nav_dist_.assign(K_, std::vector<double>(groups_.size(), kInf));
    for (int a = 0; a < K_; ++a)
      for (std::size_t g = 0; g < groups_.size(); ++g)
        for (const auto& [kp, occ] : groups_[g].views) nav_dist_[a][g] = std::min(nav_dist_[a][g], travel_[a][kp]);
    weight_.assign(n_, 0.0);
  }

  int n_, K_, start_;
  std::vector<std::vector<double>> travel_;
  std::vector<FObject> objects_;
  std::vector<FGroup> groups_;
  std::vector<std::vector<int>> groups_at_, groups_of_;
  std::vector<std::vector<double>> nav_dist_;

  double pick_time(int o, u128 removed) const {
    for (const auto& [t, blocked] : objects_[o].grasps)
      if ((blocked & ~removed) == 0) return t;
    return -1.0;
  }
  bool view_free(const FGroup& g, int kp, u128 removed) const {
    for (const auto& [k, occ] : g.views)
      if (k == kp && (occ & ~removed) == 0) return true;
    return false;
  }

  /// h at a state; `is_revealed(g)` answers for each group.
  template <class Revealed>
  double heuristic(int at, u128 removed, Revealed&& is_revealed) const {
    double nav = 0.0, extra = 0.0;
    u128 jobs = 0;
    for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
      if (is_revealed(gi)) continue;
      const FGroup& g = groups_[gi];
      if (heuristic_ == FlatHeuristic::general) nav += g.weight * nav_dist_[at][gi];
      bool free_view = false;
      for (const auto& [kp, occ] : g.views) free_view = free_view || (occ & ~removed) == 0;
      if (free_view) continue;  // no pick needed before it is seen
      if (g.views.size() == 1) {
        for (int o : g.ranked)
          if (!(removed & obit(o))) {
            weight_[o] += g.weight;
            jobs |= obit(o);
            break;
          }
      } else {
        double tmin = kInf;
        for_bits(g.objects & ~removed, [&](int o) { tmin = std::min(tmin, objects_[o].min_time); });
        extra += g.weight * tmin;
      }
    }
    int k = 0;
    int job[kMaxObjects];
    for_bits(jobs, [&](int o) { job[k++] = o; });
    std::sort(job, job + k, [&](int a, int b) {
      return weight_[a] * objects_[b].min_time > weight_[b] * objects_[a].min_time;
    });
    double t = 0.0, h = extra + nav;
    for (int i = 0; i < k; ++i) {
      t += objects_[job[i]].min_time;
      h += weight_[job[i]] * t;
      weight_[job[i]] = 0.0;
    }
    return h;
  }

 private:
  FlatHeuristic heuristic_;
  mutable std::vector<double> weight_;
};

struct FAction {
  std::int16_t kind = 0;  ///< 0 visit key-place, 1 pick object
  std::int16_t index = 0;
};

template <int W>
struct FState {
  std::uint64_t words[W];  ///< [0, 2): removed objects; [2, W): revealed groups
  std::int32_t at;
  std::int32_t left;       ///< unrevealed groups (derived)
  double unrevealed;       ///< derived
  bool operator==(const FState& o) const { return at == o.at && std::memcmp(words, o.words, sizeof words) == 0; }
  u128 removed() const { return (u128{words[1]} << 64) | words[0]; }
  void set_removed(u128 r) {
    words[0] = static_cast<std::uint64_t>(r);
    words[1] = static_cast<std::uint64_t>(r >> 64);
  }
  bool revealed(std::size_t g) const { return words[2 + (g >> 6)] >> (g & 63) & 1; }
  void reveal(std::size_t g) { words[2 + (g >> 6)] |= std::uint64_t{1} << (g & 63); }
};

template <int W>
class FlatDomain {
 public:
  using State = FState<W>;
  using Action = FAction;

  explicit FlatDomain(const FlatModel& m) : m_(m) {}

  State start() const {
    State s;
    std::memset(&s, 0, sizeof s);
    s.at = m_.start_;
    s.left = static_cast<int>(m_.groups_.size());
    for (const FGroup& g : m_.groups_) s.unrevealed += g.weight;
    reveal_at(s, s.at, -1);
    return s;
  }
  bool is_goal(const State& s) const { return s.left == 0; }
  double heuristic(const State& s) const {
    return m_.heuristic(s.at, s.removed(), [&](std::size_t g) { return s.revealed(g); });
  }
  std::uint64_t hash(const State& s) const {
    std::uint64_t h = detail::mix64(static_cast<std::uint64_t>(s.at) + 0x9e37);
    for (int i = 0; i < W; ++i) h = detail::mix64(h ^ s.words[i]);
    return h;
  }

  /// Reveals what the robot sees at kp; with only >= 0, just the groups whose
  /// views name that object (after a pick).
  double reveal_at(State& s, int kp, int only) const {
    const std::vector<int>& list = only >= 0 ? m_.groups_of_[only] : m_.groups_at_[kp];
    const u128 removed = s.removed();
    double w = 0.0;
    for (int g : list) {
      if (s.revealed(g) || !m_.view_free(m_.groups_[g], kp, removed)) continue;
      s.reveal(g);
      w += m_.groups_[g].weight;
      --s.left;
    }
    s.unrevealed = s.left == 0 ? 0.0 : s.unrevealed - w;
    return w;
  }

  u128 relevant(const State& s) const {
    const u128 removed = s.removed();
    u128 need = 0;
    for (std::size_t g = 0; g < m_.groups_.size(); ++g)
      if (!s.revealed(g)) need |= m_.groups_[g].objects;
    need &= ~removed;
    for (u128 frontier = need; frontier;) {
      u128 more = 0;
      for_bits(frontier, [&](int o) {
        for (const auto& [t, blocked] : m_.objects_[o].grasps) more |= blocked;
      });
      more &= ~removed & ~need;
      need |= more;
      frontier = more;
    }
    return need;
  }

  template <class Emit>
  void successors(const State& s, Emit&& emit) const {
    for (int k = 0; k < m_.K_; ++k) {
      if (k == s.at) continue;
      State t = s;
      t.at = k;
      if (reveal_at(t, k, -1) <= 0.0) continue;  // a drive that shows nothing is never needed alone
      emit(t, FAction{0, static_cast<std::int16_t>(k)}, s.unrevealed * m_.travel_[s.at][k]);
    }
    const u128 removed = s.removed();
    for_bits(relevant(s), [&](int o) {
      const double tp = m_.pick_time(o, removed);
      if (tp < 0) return;
      State t = s;
      double cost = 0.0;
      const int kp = m_.objects_[o].keyplace;
      if (kp != s.at) {
        cost += s.unrevealed * m_.travel_[s.at][kp];
        t.at = kp;
        reveal_at(t, kp, -1);
      }
      cost += t.unrevealed * tp;
      t.set_removed(removed | obit(o));
      reveal_at(t, kp, o);
      emit(t, FAction{1, static_cast<std::int16_t>(o)}, cost);
    });
  }

 private:
  const FlatModel& m_;
};

std::vector<Step> to_steps(const FlatModel& m, const std::vector<FAction>& actions) {
  std::vector<Step> steps;
  int at = m.start_;
  for (const FAction& a : actions) {
    int kp = a.kind == 0 ? a.index : m.objects_[a.index].keyplace;
    if (kp != at) steps.push_back(Step::move(kp));
    at = kp;
    if (a.kind == 1) steps.push_back(Step::pick(a.index));
  }
  return steps;
}

template <int W>
Plan run(const FlatModel& model, const FlatSettings& settings, const Termination& termination,
         const omega2::ImprovementCallback& on_improvement) {
  FlatDomain<W> domain(model);
  SearchResult<FAction> r;
  if (settings.anytime) {
    r = arastar(domain, settings.arastar, termination, [&](const AraStarIteration<FAction>& it) {
      if (on_improvement) on_improvement(omega2::Improvement{it.time_s, it.cost, it.bound, it.epsilon, it.expanded});
    });
  } else {
    r = astar(domain, termination);
  }
  Plan plan;
  detail::record_search_stats(plan, r.stats);
  if (!r.solution.found) {
    plan.status = detail::status_without_solution(r.stop);
    return plan;
  }
  plan.steps = to_steps(model, r.solution.actions);
  plan.cost = r.solution.cost;
  plan.stats.lower_bound = r.solution.lower_bound;
  if (r.stop == StopReason::none && r.solution.bound <= 1.0) {
    plan.status = Status::optimal;
  } else {
    plan.status = Status::bounded;
    plan.stats.extra["bound"] = r.solution.bound;
    if (r.stop != StopReason::none) plan.message = std::string("stopped by ") + to_string(r.stop);
  }
  return plan;
}

}  // namespace

Plan flat_plan(const Problem& problem, const CompiledProblem& cp, const FlatSettings& settings,
               const Termination& termination, const omega2::ImprovementCallback& on_improvement) {
  if (cp.num_objects > kMaxObjects)
    throw Error("planner '" + settings.planner + "': " + std::to_string(cp.num_objects) +
                " objects; the flat search takes at most " + std::to_string(kMaxObjects));
  const std::size_t G = cp.groups.size();
  if (G > static_cast<std::size_t>(kMaxGroups))
    throw Error("planner '" + settings.planner + "': " + std::to_string(G) + " cell groups; at most " +
                std::to_string(kMaxGroups));
  (void)problem;
  FlatModel model(cp, settings.heuristic);
  const std::size_t words = 2 + (G + 63) / 64;
  if (words <= 4) return run<4>(model, settings, termination, on_improvement);
  if (words <= 8) return run<8>(model, settings, termination, on_improvement);
  if (words <= 16) return run<16>(model, settings, termination, on_improvement);
  return run<32>(model, settings, termination, on_improvement);
}

double flat_heuristic(const Problem& problem, FlatHeuristic heuristic, int at, const std::vector<int>& removed,
                      const std::vector<int>& revealed_groups) {
  CompiledProblem cp = compile(problem);
  FlatModel model(cp, heuristic);
  u128 r = 0;
  for (int o : removed) r |= obit(o);
  std::vector<char> rev(cp.groups.size(), 0);
  for (int g : revealed_groups) rev[g] = 1;
  return model.heuristic(at, r, [&](std::size_t g) { return rev[g] != 0; });
}

}  // namespace objsearch::flat
