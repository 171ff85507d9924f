#include "objsearch/planners/flat/flat.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

#include "objsearch/error.hpp"
#include "objsearch/planners/detail/arastar_parameters.hpp"
#include "objsearch/planners/detail/first_plan.hpp"
#include "objsearch/planners/detail/search_result.hpp"
#include "objsearch/random.hpp"
#include "objsearch/search/astar.hpp"
#include "../../detail/parallel.hpp"
#include "../tour_bound.hpp"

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
  /// `stop`: the tour table fits its memory limit and is left out if it
  /// says stop while the table is built; `threads` fill it (the same table).
  FlatModel(const CompiledProblem& cp, FlatHeuristic heuristic, const Termination* stop = nullptr, int threads = 1)
      : heuristic_(heuristic), max_tour_(stop ? search_bounds::table_size_within(*stop, kMaxTour, 1) : kMaxTour) {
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
    if (heuristic_ == FlatHeuristic::general && K_ <= 64) build_tour(stop, threads);
  }
  FlatModel(const FlatModel&) = delete;  // tour_ points into travel_
  FlatModel& operator=(const FlatModel&) = delete;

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
  ///
  /// Every unrevealed group's reveal time is the travel before it plus the
  /// manipulation before it, so the cost-to-go is the sum of a travel share
  /// and a manipulation share per group. general = h_pick + L: h_pick (the
  /// Smith bound, travel free) bounds the manipulation shares; L the travel
  /// shares, per group one of
  ///  - T, the joint travel tour (tour_bound.hpp) over the open groups it
  ///    covers whose key-places are all outside `done` (tour_done),
  ///  - for a group with one occluded view (its pick job j is h_pick's):
  ///    the legs into the arrivals still due, with the pick-arrival pairs X
  ///    (job_travel),
  ///  - for any other group: direct travel to its nearest view.
  /// The shares are of disjoint groups, and X's other branch charges open
  /// groups for pick time, which neither h_pick nor L counts. Without the
  /// tour (more than 64 key-places) L is direct travel for every group.
  /// manip = h_pick alone.
  template <class Revealed>
  double heuristic(int at, u128 removed, Revealed&& is_revealed) const {
    const bool general = heuristic_ == FlatHeuristic::general;
    const bool split = general && tour_ok_;
    const std::uint64_t done = split ? tour_done(at, is_revealed) : 0;
    double travel = 0.0, extra = 0.0;
    u128 jobs = 0;
    double exclusive[64];     // s_v: unrevealed weight seen only from v, free now
    std::uint64_t due = 0;    // arrivals still due: v != at seen alone by an unrevealed group
    if (split) std::fill(exclusive, exclusive + K_, 0.0);
    n_job_groups_ = 0;
    for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
      if (is_revealed(gi)) continue;
      const FGroup& g = groups_[gi];
      bool free_view = false;
      for (const auto& [kp, occ] : g.views) free_view = free_view || (occ & ~removed) == 0;
      const int only = split ? single_kp_[gi] : -1;
      if (only >= 0 && only != at) due |= std::uint64_t{1} << only;
      if (free_view) {  // no pick needed before it is seen
        if (only >= 0 && only != at) exclusive[only] += g.weight;
        // Tour groups have an unoccluded view, so they all pass here.
        const bool in_tour = split && in_tour_[gi] && !(mask_[gi] & done);
        if (general && !in_tour) travel += g.weight * nav_dist_[at][gi];
        continue;
      }
      int job = -1;
      if (g.views.size() == 1) {
        for (int o : g.ranked)
          if (!(removed & obit(o))) {
            weight_[o] += g.weight;
            jobs |= obit(o);
            job = o;
            break;
          }
      } else {
        double tmin = kInf;
        for_bits(g.objects & ~removed, [&](int o) { tmin = std::min(tmin, objects_[o].min_time); });
        extra += g.weight * tmin;
      }
      if (!general) continue;
      if (split && job >= 0) job_group_[n_job_groups_++] = JobGroup{static_cast<int>(gi), job, only};
      else travel += g.weight * nav_dist_[at][gi];
    }
    if (split) {
      if (tour_.active()) travel += tour_.value(at, done);
      if (n_job_groups_ > 0) travel += job_travel(at, due, exclusive);
    }
    int k = 0;
    int job[kMaxObjects];
    for_bits(jobs, [&](int o) { job[k++] = o; });
    std::sort(job, job + k, [&](int a, int b) {
      return weight_[a] * objects_[b].min_time > weight_[b] * objects_[a].min_time;
    });
    double t = 0.0, h = extra + travel;
    for (int i = 0; i < k; ++i) {
      t += objects_[job[i]].min_time;
      h += weight_[job[i]] * t;
      weight_[job[i]] = 0.0;
    }
    return h;
  }

 private:
  /// The tour table over the open groups (those with an unoccluded view,
  /// revealed on the first arrival at any of their key-places) whose being
  /// revealed tour_done can read off the state: groups seen from one
  /// key-place, and groups seen from several each of which has a witness
  /// (a group seen only from there with no occluder). Groups with the same
  /// key-places are merged; if they use more than kMaxTour key-places, the
  /// ones with most weight of their own are kept and the groups reaching
  /// beyond them are left to direct travel.
  void build_tour(const Termination* stop, int threads) {
    tour_ok_ = true;
    const int G = static_cast<int>(groups_.size());
    mask_.assign(G, 0);
    single_kp_.assign(G, -1);
    in_tour_.assign(G, 0);
    visit_marks_.assign(K_, {});
    std::vector<char> witness(K_, 0), open(G, 0);
    std::vector<double> own(K_, 0.0);
    for (int g = 0; g < G; ++g) {
      for (const auto& [kp, occ] : groups_[g].views) {
        mask_[g] |= std::uint64_t{1} << kp;
        open[g] = open[g] || occ == 0;
      }
      if (__builtin_popcountll(mask_[g]) != 1) continue;
      const int v = __builtin_ctzll(mask_[g]);
      single_kp_[g] = v;
      own[v] += groups_[g].weight;
      if (open[g] && !witness[v]) {
        witness[v] = 1;
        visit_marks_[v] = {g};  // revealed exactly once the robot has stood at v
      }
    }
    for (int g = 0; g < G; ++g)
      if (single_kp_[g] >= 0 && !witness[single_kp_[g]]) visit_marks_[single_kp_[g]].push_back(g);
    std::uint64_t used = 0;
    for (int g = 0; g < G; ++g) {
      bool ok = open[g];
      if (ok && single_kp_[g] < 0)
        for (std::uint64_t b = mask_[g]; b; b &= b - 1) ok = ok && witness[__builtin_ctzll(b)];
      in_tour_[g] = ok;
      if (ok) used |= mask_[g];
    }
    std::uint64_t allowed = used;
    if (__builtin_popcountll(used) > max_tour_) {
      std::vector<int> kps;
      for (std::uint64_t b = used; b; b &= b - 1) kps.push_back(__builtin_ctzll(b));
      std::stable_sort(kps.begin(), kps.end(), [&](int a, int b) { return own[a] > own[b]; });
      allowed = 0;
      for (int i = 0; i < max_tour_; ++i) allowed |= std::uint64_t{1} << kps[i];
    }
    std::vector<search_bounds::TourGroup> merged;
    for (int g = 0; g < G; ++g) {
      if (!in_tour_[g]) continue;
      if (mask_[g] & ~allowed) {
        in_tour_[g] = 0;
        continue;
      }
      auto it = std::find_if(merged.begin(), merged.end(),
                             [&](const search_bounds::TourGroup& m) { return m.keyplaces == mask_[g]; });
      if (it == merged.end()) merged.push_back({mask_[g], groups_[g].weight});
      else it->weight += groups_[g].weight;
    }
    if (!tour_.build(K_, travel_, merged, allowed, max_tour_, stop, threads))
      std::fill(in_tour_.begin(), in_tour_.end(), 0);
    job_group_.assign(G, JobGroup{0, 0, 0});
  }

  /// The tour's `done` set at a state: `at` and every key-place v with a
  /// revealed group seen only from v.
  ///  - A bound: TourBound::value needs every covered group with no
  ///    key-place in `done` to be unrevealed. A revealed group seen only
  ///    from v was revealed with the robot at v, so v is in `done`; a
  ///    covered group seen from several was revealed with the robot at one
  ///    of them, whose witness was revealed on that arrival, so that
  ///    key-place is in `done`. The groups the table then counts need the
  ///    robot to arrive at one of their key-places (none is `at`), and their
  ///    travel before it is no less than the table's route.
  ///  - Consistent: along an edge ending at k, `done` loses at most the old
  ///    `at` and gains at most k (a pick at `at` reveals only groups seen
  ///    from `at`), so the new value is at least the table's value at k
  ///    with `done` + k, which is at least the old value minus the counted
  ///    weight times the leg (the table's recursion); that weight is
  ///    unrevealed, so the leg's cost pays for it. Groups leaving the count
  ///    (their key-place joins `done`) go to direct travel, which the table
  ///    never undercuts.
  template <class Revealed>
  std::uint64_t tour_done(int at, Revealed&& is_revealed) const {
    std::uint64_t done = std::uint64_t{1} << at;
    for (int v = 0; v < K_; ++v)
      for (int g : visit_marks_[v])
        if (is_revealed(static_cast<std::size_t>(g))) {
          done |= std::uint64_t{1} << v;
          break;
        }
    return done;
  }

  /// The travel share of the job groups (one occluded view, at key-place c;
  /// pick job j, min pick time p_j), with the pairs X (docs/omega2.md).
  /// Events: the first arrivals at the key-places still due (E: v != at
  /// seen alone by an unrevealed group; the robot must get there). Between
  /// consecutive events the robot travels at least the entry leg
  /// e_v = min over u in E + at, u != v, of travel(u, v), and these
  /// stretches are disjoint. A group of job j is revealed after j's pick at
  /// c, so its travel share is at least the legs of the arrivals before
  /// j's pick plus the stretch into c from the last event: e_c when c is
  /// in E (that arrival precedes the reveal), else
  /// f(c) = min over u in E + at of travel(u, c). For each arrival v with
  /// s_v > 0 (weight seen only from v with a free view: revealed on that
  /// arrival, outside h_pick) either v comes before j's pick (j's groups
  /// not at v wait e_v) or after (s_v waits the pick, at least p_j,
  /// manipulation time h_pick does not charge to s_v): min of the two.
  /// Pairs of distinct (j, v) charge distinct stretches or picks to
  /// distinct groups. Per job the larger of that and direct travel.
  /// Taking E as every arrival still due (not just those with s_v > 0)
  /// keeps it consistent: a pick never adds to E (only a free view would,
  /// and the brute force in tests/cpp/test_omega2.cpp catches that one).
  double job_travel(int at, std::uint64_t due, const double* exclusive) const {
    double entry[64], into[64];
    const std::uint64_t from = due | (std::uint64_t{1} << at);
    for (std::uint64_t b = due; b; b &= b - 1) {
      const int v = __builtin_ctzll(b);
      double e = kInf;
      for (std::uint64_t u = from & ~(std::uint64_t{1} << v); u; u &= u - 1) e = std::min(e, travel_[__builtin_ctzll(u)][v]);
      entry[v] = e;
    }
    std::sort(job_group_.begin(), job_group_.begin() + n_job_groups_, [](const JobGroup& x, const JobGroup& y) {
      return x.job != y.job ? x.job < y.job : x.keyplace < y.keyplace;
    });
    std::uint64_t into_known = 0;
    double total = 0.0;
    for (int i = 0; i < n_job_groups_;) {
      const int o = job_group_[i].job;
      double w = 0.0, direct = 0.0, least = 0.0;
      double own[64];  // weight of o's groups at each arrival due (their own leg is in `least`)
      std::uint64_t touched = 0;
      for (; i < n_job_groups_ && job_group_[i].job == o; ++i) {
        const int gi = job_group_[i].group, c = job_group_[i].keyplace;
        const double gw = groups_[gi].weight;
        if (!(into_known >> c & 1)) {
          into_known |= std::uint64_t{1} << c;
          if (due >> c & 1) {
            into[c] = entry[c];
          } else {
            double f = travel_[at][c];
            for (std::uint64_t u = due; u; u &= u - 1) f = std::min(f, travel_[__builtin_ctzll(u)][c]);
            into[c] = f;
          }
        }
        w += gw;
        direct += gw * nav_dist_[at][gi];
        least += gw * into[c];
        if (due >> c & 1) {
          if (!(touched >> c & 1)) own[c] = 0.0;
          touched |= std::uint64_t{1} << c;
          own[c] += gw;
        }
      }
      const double p = objects_[o].min_time;
      double pairs = least;
      for (std::uint64_t b = due; b; b &= b - 1) {
        const int v = __builtin_ctzll(b);
        if (!(exclusive[v] > 0)) continue;
        const double waiting = (touched >> v & 1) ? w - own[v] : w;
        pairs += std::min(waiting * entry[v], exclusive[v] * p);
      }
      total += std::max(direct, pairs);
    }
    return total;
  }

  struct JobGroup {
    int group, job, keyplace;
  };
  static constexpr int kMaxTour = 20;  ///< key-places of the tour table (2^20 x 20 entries at most)
  FlatHeuristic heuristic_;
  int max_tour_;  ///< kMaxTour, or fewer to fit a memory limit
  mutable std::vector<double> weight_;
  bool tour_ok_ = false;                       ///< the general heuristic with at most 64 key-places
  std::vector<std::uint64_t> mask_;            ///< per group: its key-places
  std::vector<int> single_kp_;                 ///< per group: its only key-place, or -1
  std::vector<char> in_tour_;                  ///< per group: counted by the tour table
  std::vector<std::vector<int>> visit_marks_;  ///< per key-place: groups whose reveal puts it in `done`
  search_bounds::TourBound tour_;              ///< points into travel_: the model is not copied
  mutable std::vector<JobGroup> job_group_;    ///< scratch: the job groups of one state
  mutable int n_job_groups_ = 0;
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
    std::uint64_t h = mix64(static_cast<std::uint64_t>(s.at) + 0x9e37);
    for (int i = 0; i < W; ++i) h = mix64(h ^ s.words[i]);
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
Plan run(const FlatModel& model, const FlatOptions& options, const RunContext& ctx) {
  FlatDomain<W> domain(model);
  // The admissible bound the search starts from (bench/omega2_gap.py
  // measures it against proven optima).
  const double start_bound = domain.heuristic(domain.start());
  // The first plan (docs/omega2.md, "The first plan"), reported at once by
  // the anytime planners; A* looks only for cheaper ones.
  double reported = kInf;
  const SearchResult<FAction> fp =
      detail::first_plan(domain, options.pilot_expansions, ctx.termination, [&](const SearchSolution<FAction>& sol) {
        if (options.anytime) detail::report_first_plan(ctx, sol, start_bound, reported);
      });
  SearchSolution<FAction> first = fp.solution;
  if (first.found) first.lower_bound = std::max(0.0, std::min(first.cost, start_bound));
  SearchResult<FAction> r;
  if (options.anytime) {
    r = arastar(domain, options.arastar, ctx.termination, [&](const AraStarIteration<FAction>& it) {
      if (!(it.cost < reported) && it.epsilon > 1.0) return;
      reported = std::min(reported, it.cost);
      ctx.improved(Improvement{it.time_s, it.cost, it.bound, it.epsilon, it.expanded});
    });
  } else {
    r = astar(domain, ctx.termination, 1.0, first.found ? first.cost : kInf);
    // Finished without a cheaper plan: the first one is optimal.
    if (first.found && r.stop == StopReason::none && !r.solution.found) first.lower_bound = first.cost;
  }
  detail::keep_cheaper(std::move(first), r);
  if (!options.anytime && r.stop == StopReason::none && r.solution.found) r.solution.bound = 1.0;
  Plan plan;
  detail::record_search_stats(plan, r.stats);
  plan.stats.counters["start_bound"] = start_bound;
  plan.stats.counters["first_plan_cost"] = fp.solution.found ? fp.solution.cost : -1.0;
  plan.stats.counters["first_plan_expanded"] = static_cast<double>(fp.stats.expanded);
  plan.stop_reason = r.stop;
  if (!r.solution.found) {
    plan.status = detail::status_without_solution(r.stop);
    return plan;
  }
  plan.steps = to_steps(model, r.solution.actions);
  plan.cost = r.solution.cost;
  plan.lower_bound = r.solution.lower_bound;
  if (r.stop == StopReason::none && r.solution.bound <= 1.0) {
    plan.status = Status::optimal;
    plan.bound = 1.0;
  } else {
    plan.status = Status::bounded;
    plan.bound = r.solution.bound;
  }
  return plan;
}

}  // namespace

Plan flat_search(const CompiledProblem& cp, const FlatOptions& options, const RunContext& ctx) {
  if (cp.num_objects > kMaxObjects)
    throw Error("the flat search takes at most " + std::to_string(kMaxObjects) + " objects; this problem has " +
                std::to_string(cp.num_objects));
  const std::size_t G = cp.groups.size();
  if (G > static_cast<std::size_t>(kMaxGroups))
    throw Error("the flat search takes at most " + std::to_string(kMaxGroups) + " cell groups; this problem has " +
                std::to_string(G));
  FlatModel model(cp, options.heuristic, &ctx.termination, objsearch::detail::resolve_threads(ctx.threads));
  const std::size_t words = 2 + (G + 63) / 64;
  if (words <= 4) return run<4>(model, options, ctx);
  if (words <= 8) return run<8>(model, options, ctx);
  if (words <= 16) return run<16>(model, options, ctx);
  return run<32>(model, options, ctx);
}

double heuristic_at(const CompiledProblem& cp, FlatHeuristic heuristic, int at, const std::vector<int>& removed,
                    const std::vector<int>& revealed_groups, const Termination* stop, int threads) {
  FlatModel model(cp, heuristic, stop, threads);
  u128 r = 0;
  for (int o : removed) r |= obit(o);
  std::vector<char> rev(cp.groups.size(), 0);
  for (int g : revealed_groups) rev[g] = 1;
  return model.heuristic(at, r, [&](std::size_t g) { return rev[g] != 0; });
}

namespace {

ParameterSet<FlatOptions> parameters(bool anytime) {
  ParameterSet<FlatOptions> p;
  p.integer("pilot_expansions", &FlatOptions::pilot_expansions, 0, 1000000000,
            "expansions of the pilot method that improves the greedy first plan (revealed weight per second); "
            "0: the greedy plan alone (docs/omega2.md, \"The first plan\")");
  if (anytime) detail::declare_arastar_parameters(p, [](FlatOptions& o) -> AraStarOptions& { return o.arastar; });
  return p;
}

FlatOptions preset(bool anytime, FlatHeuristic heuristic) {
  FlatOptions o;
  o.anytime = anytime;
  o.heuristic = heuristic;
  return o;
}

}  // namespace

const Planner& flat_astar_planner() {
  static const PlannerEntry<FlatOptions> entry(
      {"flat-astar",
       "A* over objects and key-places with an admissible heuristic valid for every problem of the format", false,
       true},
      parameters(false), &flat_search, preset(false, FlatHeuristic::general));
  return entry;
}

const Planner& flat_omega2_planner() {
  static const PlannerEntry<FlatOptions> entry(
      {"flat-omega2", "Cho et al.'s FLAT baseline: ARA* over objects and viewpoints, navigation-aware heuristic",
       false, true, true},
      parameters(true), &flat_search, preset(true, FlatHeuristic::general));
  return entry;
}

const Planner& lin_planner() {
  static const PlannerEntry<FlatOptions> entry(
      {"lin", "Lin et al. as in Cho et al.: ARA* over objects and viewpoints, heuristic ignoring navigation", false,
       true, true},
      parameters(true), &flat_search, preset(true, FlatHeuristic::manip));
  return entry;
}

}  // namespace objsearch::flat
