#pragma once
// One best-first engine for A*, weighted A* and ARA*.
//
// A planner supplies a small Domain:
//   using State  = ...;   // packed, trivially copyable, operator==
//   using Action = ...;   // what an edge does (for the solution path)
//   State start() const;
//   bool is_goal(const State&) const;
//   double heuristic(const State&) const;          // admissible lower bound
//   std::uint64_t hash(const State&) const;
//   template <class Emit> void successors(const State&, Emit&& emit) const;
//        // emit(const State& next, const Action& a, double cost)
//
// Nodes live in a pool addressed by index; OPEN is an indexed heap keyed by
// (g + eps*h, larger g first); a hash table maps states to node indices.
// improve(eps) is ARA*'s ImprovePath (Likhachev, Gordon, Thrun 2003): with
// reopen=false a closed node whose g improves goes to INCONS instead of OPEN.
// set_upper_bound(U) says a solution of cost U exists elsewhere (a plan from
// a cheaper planner). A new state with g + h at or above the incumbent (U,
// or the cheapest goal found so far) is not stored, a stored one is not put
// back on OPEN: no path through it is cheaper. The proven lower bound is
// min(incumbent, OPEN, INCONS), still valid for an admissible h.
//
// Lazy evaluation (Tolpin et al. 2013, "Towards rational deployment of
// multiple heuristics in A*"): a Domain that also has
//   bool lazy_heuristic() const;                     // use it
//   double cheap_heuristic(const State&) const;      // admissible, <= heuristic
// keys a new state by the cheap bound; heuristic() is computed only when the
// state reaches the top of OPEN, and the state goes back with its full key
// when that is higher. What is expanded, and in which order of full keys,
// is A*'s with heuristic(); most generated states never reach the top.
//
// Parallel rounds (set_threads(2), A* only: eps 1 with reopening): with a
// Domain that also has
//   void prepare_parallel_heuristic() const;  // after it, heuristic() may run on two threads
// (its memos one per search_slot, worker_slot.hpp, or shared safely),
// once `after` states are expanded each round pops the states at the top
// of OPEN until two are to be expanded (lazy: the states whose bound is to
// be completed on the way), and the caller's thread and a worker share
// the lookups and bounds of their successors (nothing the search keeps is
// written then); the results are stored in pop order after. The second
// state may be expanded before the first's successors give it a smaller
// g: it is then reopened, as A* does for an inconsistent bound, so the
// cost is still optimal. The run does not depend on the threads' timing
// (which thread evaluates a bound changes no value); a few more states
// are expanded than by one thread.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "objsearch/search/indexed_heap.hpp"
#include "objsearch/search/search_worker.hpp"
#include "objsearch/search/state_table.hpp"
#include "objsearch/search/stats.hpp"
#include "objsearch/search/termination.hpp"

namespace objsearch {

template <class Action>
struct SearchSolution {
  bool found = false;
  double cost = std::numeric_limits<double>::infinity();
  std::vector<Action> actions;
  /// Proven: cost <= bound * optimum (1 when optimal).
  double bound = std::numeric_limits<double>::infinity();
  /// Proven lower bound on the optimal cost.
  double lower_bound = 0.0;
};

namespace detail {
template <class D, class = void>
struct has_cheap_heuristic : std::false_type {};
template <class D>
struct has_cheap_heuristic<D, std::void_t<decltype(std::declval<const D&>().cheap_heuristic(
                                  std::declval<const typename D::State&>())),
                              decltype(std::declval<const D&>().lazy_heuristic())>> : std::true_type {};
template <class D, class = void>
struct has_parallel_heuristic : std::false_type {};
template <class D>
struct has_parallel_heuristic<D, std::void_t<decltype(std::declval<const D&>().prepare_parallel_heuristic())>>
    : std::true_type {};
}  // namespace detail

template <class Domain>
class BestFirstSearch {
 public:
  using State = typename Domain::State;
  using Action = typename Domain::Action;
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  struct Node {
    State state;
    double g;
    double h;
    double edge;  ///< cost of the edge from parent, when parent was set
    std::int32_t parent;
    Action action;
    bool closed;
    bool incons;
    bool partial;  ///< h is the cheap bound: heuristic() not computed yet
  };

  BestFirstSearch(const Domain& domain, const Termination& termination)
      : domain_(domain), term_(termination) {
    if constexpr (detail::has_cheap_heuristic<Domain>::value) lazy_ = domain_.lazy_heuristic();
    State s = domain_.start();
    std::int32_t n = add_node(s, domain_.hash(s));
    nodes_[n].g = 0.0;
    nodes_[n].h = domain_.heuristic(s);
    if (domain_.is_goal(s)) goal_ = n;
    open_.push_or_update(n, Key{eps_ * nodes_[n].h, 0.0});
  }

  /// A solution of cost `cost` is known outside this search: only cheaper
  /// ones are looked for (call before improve()).
  void set_upper_bound(double cost) { upper_ = std::min(upper_, cost); }

  /// Parallel rounds on `threads` threads (at most 2 are used), once
  /// `after` states are expanded; ignored unless the Domain allows it.
  void set_threads(int threads, long long after = 2000) {
    if constexpr (detail::has_parallel_heuristic<Domain>::value) threads_ = std::max(1, std::min(threads, 2));
    parallel_after_ = after;
  }

  /// ImprovePath at `eps`: expands until no OPEN key is below the incumbent
  /// (the goal's cost, or the upper bound). Returns why it stopped (none:
  /// finished).
  StopReason improve(double eps, bool reopen) {
    if (eps != eps_) rekey(eps);
    reopen_ = reopen;
    const bool parallel = threads_ > 1 && eps == 1.0 && reopen;
    StopReason stop = StopReason::none;
    while (!open_.empty()) {
      if (!(open_.top_key().f < incumbent())) break;
      if (parallel && stats_.expanded >= parallel_after_) {
        if ((stop = round()) != StopReason::none) break;
        continue;
      }
      stop = term_.check(stats_.expanded, memory_bytes(), growth_bytes());
      if (stop != StopReason::none) {
        settle_top();
        break;
      }
      std::int32_t n = open_.pop();
      if (nodes_[n].partial && complete_heuristic(n)) continue;  // back in OPEN with its full key, or out
      nodes_[n].closed = true;
      if (domain_.is_goal(nodes_[n].state)) continue;
      ++stats_.expanded;
      const State s = nodes_[n].state;
      const double gs = nodes_[n].g;
      domain_.successors(s, [&](const State& t, const Action& a, double cost) {
        ++stats_.generated;
        Child c;
        if (probe(gs, t, a, cost, c, stats_.evaluated)) relax(n, gs, c, false);
      });
    }
    worker_.reset();
    return stop;
  }

  /// ARA* between iterations: INCONS joins OPEN, CLOSED is emptied.
  void next_iteration() {
    for (std::int32_t m : incons_) {
      nodes_[m].incons = false;
      open_.push_or_update(m, Key{nodes_[m].g + eps_ * nodes_[m].h, nodes_[m].g});
    }
    incons_.clear();
    for (std::size_t k = 0; k < nodes_.size(); ++k)
      if (static_cast<std::int32_t>(k) != goal_ && nodes_[k].h != kInf) nodes_[k].closed = false;
  }

  /// The incumbent with its proven bound: lb = min(g_goal, min over OPEN and
  /// INCONS of g + h), valid for an admissible heuristic.
  SearchSolution<Action> solution() const {
    SearchSolution<Action> sol;
    // What is pruned has g + h >= the incumbent.
    double lb = incumbent();
    for (std::int32_t m : open_.items()) lb = std::min(lb, nodes_[m].g + nodes_[m].h);
    for (std::int32_t m : incons_) lb = std::min(lb, nodes_[m].g + nodes_[m].h);
    sol.lower_bound = lb == kInf ? 0.0 : lb;
    if (goal_ < 0) return sol;
    sol.found = true;
    // The path's own cost: an ancestor's g may have dropped since the goal's
    // g was set (ARA* leaves such nodes in INCONS), so the path can be
    // cheaper than g(goal), never dearer.
    sol.cost = 0.0;
    for (std::int32_t n = goal_; nodes_[n].parent >= 0; n = nodes_[n].parent) {
      sol.actions.push_back(nodes_[n].action);
      sol.cost += nodes_[n].edge;
    }
    std::reverse(sol.actions.begin(), sol.actions.end());
    sol.cost = std::min(sol.cost, nodes_[goal_].g);
    sol.lower_bound = std::min(sol.lower_bound, sol.cost);
    sol.bound = sol.lower_bound > 0 ? sol.cost / sol.lower_bound : (sol.cost == 0 ? 1.0 : kInf);
    if (sol.bound < 1.0) sol.bound = 1.0;
    return sol;
  }

  bool has_incons() const { return !incons_.empty(); }

  const SearchStats& stats() {
    stats_.nodes = nodes_.size();
    stats_.memory_bytes = memory_bytes();
    stats_.time_s = term_.elapsed_s();
    return stats_;
  }
  std::size_t memory_bytes() const {
    return nodes_.capacity() * sizeof(Node) + table_.memory_bytes() + open_.memory_bytes() +
           incons_.capacity() * sizeof(std::int32_t);
  }
  /// What the growths that are near would add (growth_bytes.hpp).
  std::size_t growth_bytes() const {
    return detail::vector_growth_bytes(nodes_) + table_.growth_bytes() + open_.growth_bytes() +
           detail::vector_growth_bytes(incons_);
  }

 private:
  struct Key {
    double f;
    double g;
    bool operator<(const Key& o) const { return f < o.f || (f == o.f && g > o.g); }
  };

  double incumbent() const { return goal_ >= 0 ? std::min(upper_, nodes_[goal_].g) : upper_; }

  double cheap_heuristic(const State& s) const {
    if constexpr (detail::has_cheap_heuristic<Domain>::value) return domain_.cheap_heuristic(s);
    else return domain_.heuristic(s);
  }
  /// Lazy, stopped: the lower bound read off OPEN is its least key, which may
  /// be a cheap one; the whole bound of the states at the top, at most
  /// kSettle of them, makes it the least whole key where it can.
  static constexpr int kSettle = 4096;
  void settle_top() {
    for (int budget = kSettle; lazy_ && budget > 0 && !open_.empty(); --budget) {
      const std::int32_t n = open_.top();
      if (!nodes_[n].partial) return;
      open_.pop();
      if (!complete_heuristic(n)) open_.push_or_update(n, Key{nodes_[n].g + eps_ * nodes_[n].h, nodes_[n].g});
    }
  }
  /// The full heuristic of node n, just popped with its cheap key: whether
  /// the node went back to OPEN with a higher key, or out of it (a dead
  /// end, or no better than the upper bound); false: expand it now.
  bool complete_heuristic(std::int32_t n) { return apply_heuristic(n, domain_.heuristic(nodes_[n].state)); }
  bool apply_heuristic(std::int32_t n, double h) {
    Node& node = nodes_[n];
    node.partial = false;
    ++stats_.completed;
    if (!(h > node.h)) return false;
    node.h = h;
    if (h == kInf || node.g + h >= incumbent()) return true;
    open_.push_or_update(n, Key{node.g + eps_ * h, node.g});
    return true;
  }

  /// A successor as evaluated before it is stored: `found` its node
  /// (kEmpty: new, with bound h).
  struct Child {
    State state;
    Action action;
    double cost;
    std::uint64_t hash;
    std::int32_t found;
    bool ok;  ///< a parallel round's probe said store it
    double h;
  };
  /// Successor t of a state of cost gs, looked up and (when new) bounded;
  /// false when it cannot beat the incumbent or its stored g. Writes only c
  /// and `evaluated`, so two threads may probe at once.
  bool probe(double gs, const State& t, const Action& a, double cost, Child& c, long long& evaluated) const {
    const double gt = gs + cost;
    if (gt >= incumbent()) return false;  // cannot beat the incumbent
    c.hash = domain_.hash(t);
    c.found = table_.find(c.hash, [&](std::int32_t k) { return nodes_[k].state == t; });
    if (c.found == detail::StateTable::kEmpty) {
      c.h = lazy_ ? cheap_heuristic(t) : domain_.heuristic(t);
      ++evaluated;
    } else if (!(gt < nodes_[c.found].g)) {
      return false;
    }
    c.state = t;
    c.action = a;
    c.cost = cost;
    return true;
  }
  /// Stores probed child c of node n (cost gs when probed); `recheck`: it
  /// was probed in a parallel round, and may have been stored since (by
  /// this round: its hash is then among added_).
  void relax(std::int32_t n, double gs, const Child& c, bool recheck) {
    const double gt = gs + c.cost;
    if (gt >= incumbent()) return;
    std::int32_t m = c.found;
    if (m == detail::StateTable::kEmpty && recheck &&
        std::find(added_.begin(), added_.end(), c.hash) != added_.end())
      m = table_.find(c.hash, [&](std::int32_t k) { return nodes_[k].state == c.state; });
    if (m == detail::StateTable::kEmpty) {
      // Cannot beat the incumbent, nor ever be expanded: not stored (met
      // again, it is evaluated again).
      if (gt + c.h >= incumbent()) {
        ++stats_.discarded;
        return;
      }
      m = add_node(c.state, c.hash);
      if (recheck) added_.push_back(c.hash);
      nodes_[m].h = c.h;
      nodes_[m].partial = lazy_;
    } else if (!(gt < nodes_[m].g)) {
      return;
    }
    Node& node = nodes_[m];
    node.g = gt;
    node.edge = c.cost;
    node.parent = n;
    node.action = c.action;
    if (domain_.is_goal(c.state)) {
      if (goal_ < 0 || gt < nodes_[goal_].g) goal_ = m;
      node.closed = true;  // goals are never expanded
      node.h = 0.0;
      node.partial = false;
      return;
    }
    if (node.h == kInf) return;  // dead end
    // Cannot beat the incumbent (h admissible); not in OPEN, so it is
    // reached again only with a smaller g.
    if (gt + node.h >= incumbent()) return;
    if (node.closed && !reopen_) {
      if (!node.incons) {
        node.incons = true;
        incons_.push_back(m);
      }
      return;
    }
    if (node.closed) {
      node.closed = false;
      ++stats_.reopened;
    }
    open_.push_or_update(m, Key{gt + eps_ * node.h, gt});
  }

  /// One state of a parallel round: its bound to complete (lazy), or its
  /// successors (raw_ and probed_ [first, first + count)).
  struct Item {
    std::int32_t node = -1;
    bool complete = false;
    double g = 0, h = 0;
    std::size_t first = 0, count = 0;
  };
  /// A successor generated in a round, probed by either thread.
  struct Raw {
    State state;
    Action action;
    double cost;
    double g;  ///< its parent's g
  };
  /// Pops states (each after a termination check) until two are to be
  /// expanded (at most kRound), generates their successors, then both
  /// threads take the round's tasks (a bound to complete, a successor to
  /// probe) from a shared counter, each writing only its task's result;
  /// the results are stored in pop order after. Tasks as small as one
  /// successor keep the threads even (a first-arrival table missing from
  /// the memo costs as much as many successors).
  static constexpr int kRound = 8;
  static constexpr std::size_t kChunk = 4;  ///< tasks taken at once
  StopReason round() {
    StopReason stop = StopReason::none;
    int count = 0, expansions = 0;
    raw_.clear();
    added_.clear();
    tasks_.clear();
    while (count < kRound && expansions < 2 && !open_.empty() && open_.top_key().f < incumbent()) {
      if ((stop = term_.check(stats_.expanded, memory_bytes(), growth_bytes())) != StopReason::none) break;
      const std::int32_t n = open_.pop();
      Item& it = items_[count];
      it.node = n;
      it.complete = nodes_[n].partial;
      it.g = nodes_[n].g;
      it.first = raw_.size();
      if (it.complete) {
        tasks_.push_back(-1 - count);
      } else {
        nodes_[n].closed = true;
        if (domain_.is_goal(nodes_[n].state)) continue;
        ++stats_.expanded;
        ++expansions;
        const double inc = incumbent();
        domain_.successors(nodes_[n].state, [&](const State& t, const Action& a, double cost) {
          ++stats_.generated;
          if (it.g + cost >= inc) return;  // cannot beat the incumbent
          tasks_.push_back(static_cast<std::int32_t>(raw_.size()));
          raw_.push_back(Raw{t, a, cost, it.g});
        });
      }
      it.count = raw_.size() - it.first;
      ++count;
    }
    probed_.resize(raw_.size());
    next_task_.store(0, std::memory_order_relaxed);
    evaluated_[0] = evaluated_[1] = 0;
    auto run = [this](int thread) {
      const std::size_t n = tasks_.size();
      long long evaluated = 0;
      for (std::size_t k; (k = next_task_.fetch_add(kChunk, std::memory_order_relaxed)) < n;)
        for (std::size_t j = k; j < std::min(n, k + kChunk); ++j) {
          const std::int32_t t = tasks_[j];
          if (t < 0) {
            Item& it = items_[-1 - t];
            it.h = domain_.heuristic(nodes_[it.node].state);
          } else {
            const Raw& r = raw_[t];
            probed_[t].ok = probe(r.g, r.state, r.action, r.cost, probed_[t], evaluated);
          }
        }
      evaluated_[thread] = evaluated;
    };
    if (tasks_.size() > 1) {
      ++stats_.rounds;
      if (!worker_) {
        if constexpr (detail::has_parallel_heuristic<Domain>::value) domain_.prepare_parallel_heuristic();
        worker_ = std::make_unique<detail::SearchWorker>();
      }
      worker_->post([&run] { run(1); });
      std::exception_ptr mine;  // the worker still reads the round's data: wait for it first
      try {
        run(0);
      } catch (...) {
        mine = std::current_exception();
      }
      worker_->wait();
      if (mine) std::rethrow_exception(mine);
    } else {
      run(0);
    }
    stats_.evaluated += evaluated_[0] + evaluated_[1];
    for (int i = 0; i < count; ++i) {
      const Item& it = items_[i];
      if (it.complete) {
        // Not above the cheap key: expanded when it is next on top.
        const Node& node = nodes_[it.node];
        if (!apply_heuristic(it.node, it.h)) open_.push_or_update(it.node, Key{node.g + eps_ * node.h, node.g});
        continue;
      }
      for (std::size_t c = it.first; c < it.first + it.count; ++c)
        if (probed_[c].ok) relax(it.node, it.g, probed_[c], true);
    }
    if (stop != StopReason::none) settle_top();
    return stop;
  }

  std::int32_t add_node(const State& s, std::uint64_t hash) {
    std::int32_t n = static_cast<std::int32_t>(nodes_.size());
    nodes_.push_back(Node{s, kInf, 0.0, 0.0, -1, Action{}, false, false, false});
    table_.insert(hash, n);
    return n;
  }

  void rekey(double eps) {
    eps_ = eps;
    const std::vector<std::int32_t> items = open_.items();
    for (std::int32_t m : items) open_.push_or_update(m, Key{nodes_[m].g + eps_ * nodes_[m].h, nodes_[m].g});
  }

  const Domain& domain_;
  const Termination& term_;
  std::vector<Node> nodes_;
  detail::StateTable table_;
  detail::IndexedHeap<Key> open_;
  std::vector<std::int32_t> incons_;
  std::int32_t goal_ = -1;
  double upper_ = kInf;  ///< set_upper_bound's
  double eps_ = 1.0;
  bool lazy_ = false;
  bool reopen_ = true;  ///< improve()'s
  int threads_ = 1;
  long long parallel_after_ = 0;
  // A parallel round's work (round()).
  Item items_[kRound];
  std::vector<Raw> raw_;
  std::vector<std::int32_t> tasks_;
  std::vector<Child> probed_;
  std::vector<std::uint64_t> added_;  ///< hashes of the states this round stored
  alignas(64) std::atomic<std::size_t> next_task_{0};
  long long evaluated_[2] = {0, 0};
  std::unique_ptr<detail::SearchWorker> worker_;  ///< parallel rounds' second thread
  SearchStats stats_;
};

}  // namespace objsearch
