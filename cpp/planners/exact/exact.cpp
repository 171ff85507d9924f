#include "objsearch/planners/exact/exact.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "objsearch/error.hpp"
#include "objsearch/planners/detail/search_result.hpp"

namespace objsearch::exact {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Memo {
  double cost_to_go;
  int action;  ///< >= 0: pick object; < 0: visit key-place -(action + 1); n/a at the goal
};

class Solver {
 public:
  Solver(const Problem& p, const ExactOptions& s, const Termination& t)
      : p_(p), settings_(s), term_(t), n_(static_cast<int>(p.objects.size())),
        words_((p.cells.size() + 63) / 64) {}

  struct State {
    int at;
    std::uint32_t removed;
    std::vector<std::uint64_t> revealed;
  };

  State start() {
    State s{p_.start, 0, std::vector<std::uint64_t>(words_, 0)};
    reveal(s);
    return s;
  }

  /// Reveals what the robot sees at s.at; returns the weight revealed.
  double reveal(State& s) const {
    double w = 0.0;
    for (std::size_t c = 0; c < p_.cells.size(); ++c) {
      if (s.revealed[c >> 6] >> (c & 63) & 1) continue;
      for (const View& v : p_.cells[c].views) {
        if (v.keyplace != s.at) continue;
        bool free = std::all_of(v.occluders.begin(), v.occluders.end(),
                                [&](int o) { return s.removed >> o & 1; });
        if (free) {
          s.revealed[c >> 6] |= std::uint64_t{1} << (c & 63);
          w += p_.cells[c].weight;
          break;
        }
      }
    }
    return w;
  }

  double unrevealed(const State& s) const {
    double w = 0.0;
    for (std::size_t c = 0; c < p_.cells.size(); ++c)
      if (!(s.revealed[c >> 6] >> (c & 63) & 1)) w += p_.cells[c].weight;
    return w;
  }

  bool complete(const State& s) const {
    for (std::size_t c = 0; c < p_.cells.size(); ++c)
      if (!(s.revealed[c >> 6] >> (c & 63) & 1)) return false;
    return true;
  }

  double pick_time(int o, std::uint32_t removed) const {
    double best = -1.0;
    for (const Grasp& g : p_.objects[o].grasps)
      if (std::all_of(g.blocked_by.begin(), g.blocked_by.end(), [&](int b) { return removed >> b & 1; }))
        if (best < 0 || g.time < best) best = g.time;
    return best;
  }

  std::string key(const State& s) const {
    std::string k(sizeof(int) + sizeof(std::uint32_t) + words_ * 8, '\0');
    std::memcpy(&k[0], &s.at, sizeof(int));
    std::memcpy(&k[sizeof(int)], &s.removed, sizeof(std::uint32_t));
    if (words_) std::memcpy(&k[sizeof(int) + sizeof(std::uint32_t)], s.revealed.data(), words_ * 8);
    return k;
  }

  /// Minimum cost from s to completion; the step costs use the unrevealed
  /// weight at the start of each step, exactly as docs/problem-format.md
  /// defines. Once stopped() (state budget, time, cancel) the value is
  /// meaningless and the recursion unwinds.
  double solve(const State& s) {
    if (complete(s)) return 0.0;
    std::string k = key(s);
    if (auto it = memo_.find(k); it != memo_.end()) return it->second.cost_to_go;
    if (memo_.size() >= settings_.max_states) stop_ = StopReason::memory;
    else stop_ = term_.check(static_cast<long long>(memo_.size()), 0, rehash_bytes());
    if (stopped()) return kInf;
    const double w = unrevealed(s);
    Memo best{kInf, 0};
    // Visit: drive to k and reveal something by arriving.
    for (int kp = 0; kp < static_cast<int>(p_.keyplaces.size()); ++kp) {
      if (kp == s.at) continue;
      State t = s;
      t.at = kp;
      if (reveal(t) <= 0.0) continue;
      double c = w * p_.travel_time[s.at][kp] + solve(t);
      if (stopped()) return kInf;
      if (c < best.cost_to_go) best = Memo{c, -(kp + 1)};
    }
    // Pick: drive to the object's key-place when elsewhere, then pick it.
    for (int o = 0; o < n_; ++o) {
      if (s.removed >> o & 1) continue;
      double tp = pick_time(o, s.removed);
      if (tp < 0) continue;
      State t = s;
      double c = 0.0;
      if (p_.objects[o].keyplace != s.at) {
        c += w * p_.travel_time[s.at][p_.objects[o].keyplace];
        t.at = p_.objects[o].keyplace;
        reveal(t);
      }
      c += unrevealed(t) * tp;
      t.removed |= std::uint32_t{1} << o;
      reveal(t);
      c += solve(t);
      if (stopped()) return kInf;
      if (c < best.cost_to_go) best = Memo{c, o};
    }
    memo_[k] = best;
    return best.cost_to_go;
  }

  std::vector<Step> extract(State s) {
    std::vector<Step> steps;
    while (!complete(s)) {
      const Memo& m = memo_.at(key(s));
      if (m.action < 0) {
        int kp = -m.action - 1;
        steps.push_back(Step::move(kp));
        s.at = kp;
        reveal(s);
      } else {
        int o = m.action;
        if (p_.objects[o].keyplace != s.at) {
          steps.push_back(Step::move(p_.objects[o].keyplace));
          s.at = p_.objects[o].keyplace;
          reveal(s);
        }
        steps.push_back(Step::pick(o));
        s.removed |= std::uint32_t{1} << o;
        reveal(s);
      }
    }
    return steps;
  }

  std::size_t states() const { return memo_.size(); }
  /// What the memo's next rehash would add (its bucket array, twice as
  /// long, beside the old one) once it is near: the memory limit counts
  /// it before, not after.
  std::size_t rehash_bytes() const {
    const double full = memo_.max_load_factor() * static_cast<double>(memo_.bucket_count());
    return static_cast<double>(memo_.size()) * 1.125 >= full ? 2 * memo_.bucket_count() * sizeof(void*) : 0;
  }
  bool stopped() const { return stop_ != StopReason::none; }
  StopReason stop() const { return stop_; }

 private:
  const Problem& p_;
  ExactOptions settings_;
  const Termination& term_;
  StopReason stop_ = StopReason::none;
  int n_;
  std::size_t words_;
  std::unordered_map<std::string, Memo> memo_;
};

}  // namespace

Plan solve(const CompiledProblem& cp, const ExactOptions& options, const RunContext& ctx) {
  const Problem& problem = cp.problem();
  if (static_cast<int>(problem.objects.size()) > kMaxObjects ||
      static_cast<int>(problem.keyplaces.size()) > kMaxKeyplaces)
    throw Error("planner 'exact': '" + problem.name + "' has " + std::to_string(problem.objects.size()) +
                " objects and " + std::to_string(problem.keyplaces.size()) + " key-places; exact solves at most " +
                std::to_string(kMaxObjects) + " objects and " + std::to_string(kMaxKeyplaces) +
                " key-places (its state space grows as 2^objects x key-places x revealed sets)");
  Solver solver(problem, options, ctx.termination);
  Plan plan;
  Solver::State s = solver.start();
  const double cost = solver.solve(s);
  plan.stats.expanded = static_cast<long long>(solver.states());
  if (solver.stopped()) {
    plan.status = detail::status_without_solution(solver.stop());
    plan.stop_reason = solver.stop();
    if (solver.stop() == StopReason::memory)
      plan.message = "exact: state budget of " + std::to_string(options.max_states) + " states exhausted";
    return plan;
  }
  plan.cost = cost;
  plan.steps = solver.extract(s);
  plan.status = Status::optimal;
  plan.lower_bound = plan.cost;
  plan.bound = 1.0;
  return plan;
}

const Planner& exact_planner() {
  static const PlannerEntry<ExactOptions> entry(
      {"exact",
       "exhaustive memoised search for any problem (every key-place); at most 20 objects and 16 key-places", false,
       true},
      ParameterSet<ExactOptions>{}.integer("max_states", &ExactOptions::max_states, 1, 1'000'000'000'000LL,
                                           "state budget; past it the status is out_of_memory"),
      &solve);
  return entry;
}

}  // namespace objsearch::exact
