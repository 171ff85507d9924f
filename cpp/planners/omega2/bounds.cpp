#include "bounds.hpp"

#include <functional>
#include <optional>

#include "../../detail/parallel.hpp"
#include "local_states.hpp"
#include "objsearch/error.hpp"

namespace objsearch::omega2::detail {

namespace {

/// Runs table builds on up to `threads` threads (0: every core), each with
/// its own copy of `stop` (its memory reading is not shared between threads).
void run_tables(const std::vector<std::function<void(const Termination*)>>& jobs, const Termination* stop,
                int threads) {
  objsearch::detail::parallel_chunks(jobs.size(), 1, threads, [] {}, [&](std::size_t begin, std::size_t end) {
    std::optional<Termination> own;
    if (stop) own.emplace(*stop);
    for (std::size_t j = begin; j < end; ++j) jobs[j](own ? &*own : nullptr);
  });
}

}  // namespace

HierarchyBounds::HierarchyBounds(const Hierarchy& h, NavBound nav, int max_tour, const Termination* stop,
                                 bool arrival, int pattern_log2, JointTour joint, bool pattern_outside,
                                 bool pattern_second, int pattern_later, int threads)
    : h_(h), nav_(nav), max_tour_(stop ? search_bounds::table_size_within(*stop, max_tour, 2) : max_tour) {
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
  // Container groups of several key-places: where each is, and the second
  // progress byte of each (after the containers' own).
  group_at_.assign(K, -1);
  slot_at_.assign(K, -1);
  keyplace_mask_.assign(h.containers.size(), 0);
  high_slot_.assign(h.containers.size(), -1);
  int next_slot = static_cast<int>(h.containers.size());
  for (std::size_t c = 0; c < h.containers.size(); ++c) {
    const ContainerPlan& plan = h.containers[c];
    for (std::size_t j = 0; j < plan.keyplaces.size(); ++j) {
      keyplace_mask_[c] |= std::uint64_t{1} << plan.keyplaces[j];
      if (plan.multi_keyplace()) group_at_[plan.keyplaces[j]] = static_cast<int>(c), slot_at_[plan.keyplaces[j]] = static_cast<int>(j);
    }
    if (plan.multi_keyplace()) high_slot_[c] = next_slot++, has_wide_ = true;
  }
  if (next_slot > kMaxContainers + 1) throw Error("Omega^2: the search state has no room for so many containers");
  // Sidney blocks of every suffix of every container plan.
  blocks_.resize(h.containers.size());
  suffix_weight_.resize(h.containers.size());
  by_object_.resize(h.containers.size());
  for (std::size_t c = 0; c < h.containers.size(); ++c) {
    const ContainerPlan& plan = h.containers[c];
    if (plan.by_object) {
      build_by_object(c);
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
  // The pattern tables (8 bytes a value) within a quarter of the memory
  // limit, as the tour tables keep within half of it (with its outside
  // variant two tables of P's size, Q a quarter of one, each later table one
  // more).
  if (stop && stop->memory_limit_bytes)
    while (pattern_log2 > 0 && (std::size_t{(pattern_outside ? 16u : 8u) + (pattern_second ? 2u : 0u) +
                                            8u * static_cast<unsigned>(std::clamp(pattern_later, 0, kMaxLater))}
                                << pattern_log2) > stop->memory_limit_bytes / 4)
      --pattern_log2;
  const bool patterns = nav == NavBound::tight && arrival && pattern_log2 > 0;
  const std::size_t budget = patterns ? std::size_t{1} << pattern_log2 : 0;
  // The tables are independent of each other but for the order below: the
  // tours on as many threads as `threads` allows, then P filled by those
  // threads at once, then P's outside variant the same way, then P's other
  // variants as jobs (each job polls its own copy of `stop`; the results
  // do not depend on the threads).
  const int all_threads = objsearch::detail::resolve_threads(threads);
  std::vector<std::function<void(const Termination*)>> first;
  std::vector<search_bounds::TourGroup> groups;  // the tours' open groups, read by their jobs
  if (nav == NavBound::tight) {
    std::uint64_t containers = 0;
    for (const ContainerPlan& c : h.containers) containers |= std::uint64_t{1} << c.keyplace;
    const std::uint64_t all = K == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << K) - 1;
    for (const NavGroup& g : h.nav) groups.push_back({g.keyplaces, g.weight});
    // Above max_tour_ key-places, the tables keep those carrying the most
    // open weight and leave the rest to direct travel.
    using search_bounds::choose_keyplaces;
    // The joint tour: every open group, containers' key-places included
    // (a container's inside seen on arrival is most of a home's weight).
    // With little open weight at the containers' key-places its table
    // (up to 2^20 x 20 entries, most of a generated domain's set-up time)
    // is left out under `automatic`: the relaxation with the viewpoint
    // tour then covers nearly the same groups (docs/omega2.md).
    double at_containers = 0, total = 0;
    for (const NavGroup& g : h.nav) {
      total += g.weight;
      if (g.keyplaces & containers) at_containers += g.weight;
    }
    for (const ContainerPlan& c : h.containers) total += c.weight;
    const bool with_joint =
        joint == JointTour::on || (joint == JointTour::automatic && at_containers >= kJointTourShare * total);
    // One tour alone is filled by the threads together; two, one each.
    const int tour_threads = with_joint ? 1 : all_threads;
    // The viewpoint tour: groups seen only from non-container key-places.
    first.push_back([this, &h, &groups, K, all, containers, tour_threads](const Termination* t) {
      viewpoint_tour_.table.build(K, h.travel, groups, choose_keyplaces(K, groups, all & ~containers, max_tour_),
                                  max_tour_, t, tour_threads);
    });
    if (with_joint)
      first.push_back([this, &h, &groups, K, all](const Termination* t) {
        joint_tour_.table.build(K, h.travel, groups, choose_keyplaces(K, groups, all, max_tour_), max_tour_, t);
      });
  }
  run_tables(first, stop, threads);
  // P, the largest table, then on every thread itself (its entries in an
  // order two threads can share; the same table).
  if (patterns)
    run_tables({[&](const Termination* t) { pattern_.build(h, blocks_, budget, t, 0, 2, all_threads); }}, stop, 1);
  for (Tour* tour : {&viewpoint_tour_, &joint_tour_})
    for (int g : multi_open_)
      if (!tour->table.covers(g)) tour->uncovered.push_back(g);
  if (nav == NavBound::tight && arrival) build_arrival();
  std::vector<std::function<void(const Termination*)>> variants;
  // P without its i + 1 heaviest containers, for i < pattern_later: tables
  // as large as P's, for the states after those are finished (kept up to
  // the first that is not built).
  std::vector<PatternBound> later;
  if (pattern_.active()) {
    later_drop_ = pattern_.containers();
    const int n = std::min(std::min(pattern_later, kMaxLater), static_cast<int>(later_drop_.size()));
    later.resize(n);
    std::uint32_t dropped = 0;
    for (int i = 0; i < n; ++i) {
      dropped |= std::uint32_t{1} << later_drop_[i];
      variants.push_back([this, &h, &later, i, dropped, budget](const Termination* t) {
        later[i].build(h, blocks_, budget, t, dropped, 2);
      });
    }
  }
  // Q: the chain containers P left out, as many as fit in a quarter of P's
  // budget (one is enough: V_Q still couples its travel and picks).
  if (pattern_second && pattern_.active() && pattern_log2 > 2)
    variants.push_back([this, &h, budget, mask = pattern_.mask()](const Termination* t) {
      second_.build(h, blocks_, budget / 4, t, mask, 1);
    });
  // P with the first outside arrival: the containers of one key-place
  // outside P that are first-arrival nodes, their weight at the start.
  outside_container_.assign(h.containers.size(), 0);
  if (pattern_outside && pattern_.active()) {
    std::vector<int> outside;
    double weight = 0;
    for (std::size_t c = 0; c < h.containers.size(); ++c) {
      const ContainerPlan& plan = h.containers[c];
      if ((pattern_.mask() >> c & 1) || plan.multi_keyplace() || arrival_.node_of(plan.keyplace) < 0) continue;
      outside_container_[c] = 1;
      weight += suffix_weight_[c][0];
      if (std::find(outside.begin(), outside.end(), plan.keyplace) == outside.end()) outside.push_back(plan.keyplace);
    }
    // As large as P, on every thread itself, before the others.
    run_tables({[&](const Termination* t) { pattern_.build_outside(outside, weight, t, all_threads); }}, stop, 1);
  }
  run_tables(variants, stop, threads);
  for (PatternBound& t : later) {
    if (!t.active()) break;
    later_.push_back(std::move(t));
  }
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

/// The first-arrival bound's nodes: the key-places of containers with one
/// key-place (the heaviest kMaxNodes of them: leaving weight out keeps a
/// bound valid), and where each open group's travel share is counted.
void HierarchyBounds::build_arrival() {
  const int K = h_.num_keyplaces;
  std::vector<double> weight(K, 0.0);
  for (const ContainerPlan& plan : h_.containers)
    if (!plan.multi_keyplace()) weight[plan.keyplace] += plan.weight + single_open_[plan.keyplace];
  std::vector<int> nodes;
  for (int k = 0; k < K; ++k)
    if (weight[k] > 0) nodes.push_back(k);
  std::stable_sort(nodes.begin(), nodes.end(), [&](int a, int b) { return weight[a] > weight[b]; });
  if (static_cast<int>(nodes.size()) > ArrivalBound::kMaxNodes) nodes.resize(ArrivalBound::kMaxNodes);
  std::sort(nodes.begin(), nodes.end());
  arrival_.build(K, h_.travel, nodes);
  nav_part_.assign(h_.nav.size(), kDirect);
  for (std::size_t g = 0; g < h_.nav.size(); ++g) {
    const std::uint64_t kps = h_.nav[g].keyplaces;
    if (viewpoint_tour_.table.covers(g)) nav_part_[g] = kTour;
    else if (__builtin_popcountll(kps) == 1 && arrival_.node_of(__builtin_ctzll(kps)) >= 0)
      nav_part_[g] = arrival_.node_of(__builtin_ctzll(kps));
  }
}

/// Tables of a by-object container over its removed sets: revealed weight,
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
void HierarchyBounds::build_by_object(std::size_t c) {
  const ContainerPlan& plan = h_.containers[c];
  const dogar::SubProblem& sub = plan.sub;
  const int n = sub.size();
  const std::size_t masks = std::size_t{1} << n;
  ObjectTables& f = by_object_[c];
  // The states: with one key-place every removed set (what is seen follows
  // from it), for a container group its exact states (local_states.hpp).
  const bool multi = plan.multi_keyplace();
  if (multi) {
    LocalStates ls = local_states(plan, kMaxGroupStates);
    if (!ls.complete) throw Error("Omega^2: a container group has more than " + std::to_string(kMaxGroupStates) + " states");
    f.removed = std::move(ls.removed);
    f.after_pick = std::move(ls.after_pick);
    f.after_arrival = std::move(ls.after_arrival);
    const std::uint64_t all = sub.groups.size() == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << sub.groups.size()) - 1;
    for (std::uint64_t seen : ls.seen) f.unseen.push_back(all & ~seen);
  }
  const std::size_t states = multi ? f.removed.size() : masks;
  f.revealed.assign(states, 0.0);
  f.relevant.assign(states, 0);
  f.done.assign(states, 0);
  f.pick.assign(states * n, -1.0);
  blocks_[c].assign(states, {});
  suffix_weight_[c].assign(states, 0.0);
  for (std::size_t state = 0; state < states; ++state) {
    const dogar::Mask removed = multi ? f.removed[state] : state;
    bool done = true;
    for (int g = 0; g < static_cast<int>(sub.groups.size()); ++g) {
      if (multi ? !(f.unseen[state] >> g & 1) : sub.revealed(g, removed)) f.revealed[state] += sub.groups[g].weight;
      else done = false;
    }
    f.done[state] = done;
    f.relevant[state] = multi ? worth_picking(sub, removed, f.unseen[state]) : sub.relevant(removed);
    for (int o = 0; o < n; ++o)
      if (!(removed >> o & 1)) f.pick[state * n + o] = sub.pick_time(o, removed);
    suffix_weight_[c][state] = std::max(0.0, plan.weight - f.revealed[state]);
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
  // A state's blocks are the relaxed optimum's from its removed set: the
  // relaxation sees a cell wherever the robot stands, so it needs no more.
  std::vector<double> gain, time;
  for (std::size_t state = 0; state < states; ++state) {
    const std::size_t mask = multi ? f.removed[state] : state;
    gain.clear();
    time.clear();
    for (std::size_t m = mask; next[m] >= 0; m |= std::size_t{1} << next[m]) {
      const std::size_t after = m | (std::size_t{1} << next[m]);
      gain.push_back(left[m] - left[after]);
      time.push_back(sub.min_time[next[m]]);
    }
    blocks_[c][state] = sidney_blocks(gain.data(), time.data(), static_cast<int>(gain.size()));
  }
  if (!multi) return;
  // Cells the relaxation has seen (their common occluders gone) that wait
  // for an arrival; and the direct travel to each cell's nearest view.
  f.pending.assign(states, 0.0);
  for (std::size_t state = 0; state < states; ++state)
    f.pending[state] = std::max(0.0, plan.weight - left[f.removed[state]] - f.revealed[state]);
  const int K = h_.num_keyplaces;
  const std::size_t G = sub.groups.size();
  f.view_dist.assign(K * G, kInf);
  for (int at = 0; at < K; ++at)
    for (std::size_t g = 0; g < G; ++g)
      for (int k : plan.view_keyplace[g]) f.view_dist[at * G + g] = std::min(f.view_dist[at * G + g], h_.travel[at][k]);
}

}  // namespace objsearch::omega2::detail
