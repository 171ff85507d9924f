#include "objsearch/planners/omega2/hierarchical.hpp"

#include <algorithm>
#include <exception>
#include <optional>
#include <string>
#include <thread>

#include "domain.hpp"
#include "objsearch/planners/detail/arastar_parameters.hpp"
#include "objsearch/planners/detail/first_plan.hpp"
#include "objsearch/planners/detail/search_result.hpp"
#include "objsearch/planners/flat/flat.hpp"
#include "objsearch/search/astar.hpp"
#include "../../detail/parallel.hpp"

namespace objsearch::omega2 {
namespace {

using detail::HAction;
using detail::HierarchicalDomain;
using detail::HierarchyBounds;
using detail::kInf;

/// The admissible bound the search starts from and its parts
/// (bench/omega2_gap.py): h_manip, and the travel share of the first-arrival
/// bound (0 when it is off).
void record_start_bound(const HierarchyBounds& bounds, const HierarchicalDomain& domain, Plan& plan) {
  const auto s = domain.start();
  plan.stats.counters["start_bound"] = domain.heuristic(s);
  int p[kMaxContainers + 1] = {0};
  for (std::size_t c = 0; c < bounds.h().containers.size(); ++c) p[c] = domain.progress(s, c);
  plan.stats.counters["start_manip"] = bounds.h_manip(p);
  plan.stats.counters["start_arrival_travel"] = bounds.arrival_active() ? bounds.arrival_travel(s.at, s.done, p) : 0.0;
  // P's variants at the start (-1: not built), and Q's containers.
  const double terms[3] = {bounds.pattern_plain_term(s.at, s.done, p),
                           bounds.pattern_outside_term(s.at, s.done, p, bounds.h_manip_outside(p, bounds.pattern().mask())),
                           bounds.pair_term(s.at, s.done, p,
                                            bounds.manip_between(p, bounds.pattern().mask(), bounds.second_pattern().mask()))};
  const char* names[3] = {"start_pattern", "start_pattern_outside", "start_pattern_second"};
  for (int i = 0; i < 3; ++i) plan.stats.counters[names[i]] = terms[i] > -kInf ? terms[i] : -1.0;
  plan.stats.counters["pattern_second_mask"] = static_cast<double>(bounds.second_pattern().mask());
  plan.stats.counters["pattern_later"] = static_cast<double>(bounds.later_patterns().size());
}

/// The tight bound's terms the search evaluates (select_terms, domain.hpp):
/// recorded as counters (`terms`: bits of HierarchyBounds::terms;
/// `probe_expanded`: the probe's expansions, not in the plan's expansions).
void choose_terms(const HierarchicalOptions& o, const RunContext& ctx, HierarchyBounds& bounds,
                  const HierarchicalDomain& domain, Plan& plan) {
  long long expanded = 0;
  if (o.nav == NavBound::tight && o.term_probe > 0)
    bounds.set_terms(detail::select_terms(bounds, domain, o.term_probe, ctx.termination, &expanded));
  plan.stats.counters["terms"] = static_cast<double>(bounds.terms());
  plan.stats.counters["probe_expanded"] = static_cast<double>(expanded);
  plan.stats.counters["joint_tour"] = bounds.joint_tour_active() ? 1.0 : 0.0;
}

/// After the tables are built (`started`: when they began; in omega2-astar
/// with the first plan, which runs beside them): the terms the search
/// evaluates, the set-up's time (counter `tables_s`) and the start bound,
/// for both searches.
void set_up_search(const HierarchicalOptions& o, const RunContext& ctx, HierarchyBounds& bounds,
                   const HierarchicalDomain& domain, Plan& plan, double started) {
  choose_terms(o, ctx, bounds, domain, plan);
  plan.stats.counters["tables_s"] = ctx.termination.elapsed_s() - started;
  record_start_bound(bounds, domain, plan);
}

/// The first plan (HierarchicalOptions::pilot_expansions;
/// detail/first_plan.hpp) and its time. Not found only when the
/// termination stopped the descent itself.
struct FirstPlan {
  SearchResult<HAction> result;
  double seconds = 0;
};
template <class OnPlan>
FirstPlan run_first_plan(const HierarchicalDomain& domain, const HierarchicalOptions& o, const RunContext& ctx,
                         OnPlan&& on_plan) {
  const double started = ctx.termination.elapsed_s();
  FirstPlan f{objsearch::detail::first_plan(domain, o.pilot_expansions, ctx.termination, on_plan)};
  f.seconds = ctx.termination.elapsed_s() - started;
  return f;
}
/// Its counters (the plan's expansions stay the search's), and the plan.
SearchSolution<HAction> record_first_plan(FirstPlan&& f, Plan& plan) {
  plan.stats.counters["first_plan_s"] = f.seconds;
  plan.stats.counters["first_plan_cost"] = f.result.solution.found ? f.result.solution.cost : -1.0;
  plan.stats.counters["first_plan_expanded"] = static_cast<double>(f.result.stats.expanded);
  return std::move(f.result.solution);
}
template <class OnPlan>
SearchSolution<HAction> first_plan(const HierarchicalDomain& domain, const HierarchicalOptions& o,
                                   const RunContext& ctx, Plan& plan, OnPlan&& on_plan) {
  return record_first_plan(run_first_plan(domain, o, ctx, on_plan), plan);
}

/// The bounds the search runs on, as the options say.
HierarchyBounds search_bounds(const Hierarchy& h, const HierarchicalOptions& o, const RunContext& ctx) {
  return HierarchyBounds(h, o.nav, o.max_tour_keyplaces, &ctx.termination, o.arrival_bound,
                         o.whole_blocks ? o.pattern_bound : 0, o.joint_tour, o.pattern_outside, o.pattern_second,
                         o.pattern_later, ctx.threads);
}

/// A lower bound on the space's optimum at once: the tight heuristic at the
/// start without its tour tables (max_tour 0: no table, so no wait) and
/// without the pattern table (a fraction of a second on Merom1-sized
/// problems), or the paper's h_nav bound.
double quick_lower_bound(const Hierarchy& h, const HierarchicalOptions& o, const HierarchicalDomain& paper) {
  double lower = paper.heuristic(paper.start());
  if (o.nav == NavBound::tight && o.arrival_bound) {
    HierarchyBounds no_tables(h, NavBound::tight, 0, nullptr, true, 0);
    HierarchicalDomain d(no_tables, o.whole_blocks, o.stay_dominance);
    lower = std::max(lower, d.heuristic(d.start()));
  }
  return lower;
}

/// Omega^2-ARA*: the first plan at once (before it, a weighted A* took the
/// whole budget on the home Merom1 and returned none), then ARA* on the
/// tight heuristic (its tables, 2^viewpoints x viewpoints entries, can take
/// a fraction of a second to build); only cheaper plans (and the final
/// epsilon-1 one) are reported. ARA* does not prune with the first plan:
/// its own greedy first iterations, kept for the later ones, are what make
/// them fast (pruning with it took generated Merom1's median bound at 1 s
/// from 1.025 to 1.035).
SearchResult<HAction> anytime_search(const Hierarchy& h, const HierarchicalOptions& o, const RunContext& ctx,
                                     Plan& plan) {
  double reported = kInf;
  HierarchyBounds paper(h, NavBound::paper);
  HierarchicalDomain paper_domain(paper, o.whole_blocks, o.stay_dominance);
  double lower = -1.0;  // computed at the first plan, not before
  SearchSolution<HAction> first =
      first_plan(paper_domain, o, ctx, plan, [&](const SearchSolution<HAction>& sol) {
        if (lower < 0) lower = quick_lower_bound(h, o, paper_domain);
        objsearch::detail::report_first_plan(ctx, sol, lower, reported);
      });
  if (first.found) first.lower_bound = std::max(0.0, std::min(first.cost, lower));
  const double before_tables = ctx.termination.elapsed_s();
  HierarchyBounds bounds = search_bounds(h, o, ctx);
  HierarchicalDomain domain(bounds, o.whole_blocks, o.stay_dominance);
  set_up_search(o, ctx, bounds, domain, plan, before_tables);
  domain.set_lazy_heuristic(o.lazy_heuristic);
  SearchResult<HAction> r = arastar(domain, o.arastar, ctx.termination, [&](const AraStarIteration<HAction>& it) {
    if (!(it.cost < reported) && it.epsilon > 1.0) return;
    reported = std::min(reported, it.cost);
    ctx.improved(Improvement{it.time_s, it.cost, it.bound, it.epsilon, it.expanded});
  });
  objsearch::detail::keep_cheaper(std::move(first), r);
  return r;
}

/// A short ARA* on the search's own tables (its greedy first iterations
/// find good plans fast: generated Merom1 seed 4, 325 expansions,
/// 9,099,590 against the first plan's 9,202,488); `first` becomes its plan
/// when that is cheaper. Counters only: the plan's expansions stay A*'s.
void cheaper_incumbent(HierarchicalDomain& domain, const HierarchicalOptions& o, const RunContext& ctx, Plan& plan,
                       SearchSolution<HAction>& first) {
  const double started = ctx.termination.elapsed_s();
  Termination brief = ctx.termination;
  brief.max_expansions = brief.max_expansions < 0 ? o.incumbent_expansions
                                                  : std::min(brief.max_expansions, o.incumbent_expansions);
  domain.set_lazy_heuristic(false);  // as omega2-arastar (a stopped lazy search settles its top: work for nothing here)
  const SearchResult<HAction> ara = arastar(domain, o.arastar, brief, [](const AraStarIteration<HAction>&) {});
  plan.stats.counters["incumbent_cost"] = ara.solution.found ? ara.solution.cost : -1.0;
  plan.stats.counters["incumbent_expanded"] = static_cast<double>(ara.stats.expanded);
  plan.stats.counters["incumbent_s"] = ctx.termination.elapsed_s() - started;
  if (ara.solution.found && ara.solution.cost < first.cost) {
    first.cost = ara.solution.cost;
    first.actions = ara.solution.actions;
  }
}

/// Omega^2-A*: the first plan (made cheaper by a short ARA*), then A* for a
/// cheaper one (storing only what can beat it); when A* stops early, that
/// plan with its bound.
SearchResult<HAction> proof_search(const Hierarchy& h, const HierarchicalOptions& o, const RunContext& ctx,
                                   Plan& plan) {
  HierarchyBounds paper(h, NavBound::paper);
  HierarchicalDomain paper_domain(paper, o.whole_blocks, o.stay_dominance);
  const auto no_report = [](const SearchSolution<HAction>&) {};
  const double before_tables = ctx.termination.elapsed_s();
  // With threads to spare the first plan runs beside the tables (neither
  // reads what the other writes; each has its own bounds and termination).
  FirstPlan first_run;
  const auto pilot = [&] { first_run = run_first_plan(paper_domain, o, ctx, no_report); };
  std::optional<HierarchyBounds> built;
  if (objsearch::detail::resolve_threads(ctx.threads) >= 2) {
    std::exception_ptr error;
    std::thread beside([&] {
      try {
        pilot();
      } catch (...) {
        error = std::current_exception();
      }
    });
    try {
      built.emplace(search_bounds(h, o, ctx));
    } catch (...) {
      beside.join();
      throw;
    }
    beside.join();
    if (error) std::rethrow_exception(error);
  } else {
    pilot();
    built.emplace(search_bounds(h, o, ctx));
  }
  SearchSolution<HAction> first = record_first_plan(std::move(first_run), plan);
  HierarchyBounds& bounds = *built;
  HierarchicalDomain domain(bounds, o.whole_blocks, o.stay_dominance);
  set_up_search(o, ctx, bounds, domain, plan, before_tables);
  if (first.found && o.incumbent_expansions > 0) cheaper_incumbent(domain, o, ctx, plan, first);
  domain.set_lazy_heuristic(o.lazy_heuristic);
  const int threads = objsearch::detail::resolve_threads(o.search_threads > 0 ? o.search_threads : ctx.threads);
  SearchResult<HAction> r = astar(domain, ctx.termination, 1.0, first.found ? first.cost : kInf, threads,
                                  o.parallel_after);
  plan.stats.counters["search_threads"] = std::min(threads, 2);
  plan.stats.counters["parallel_rounds"] = static_cast<double>(r.stats.rounds);
  plan.stats.counters["lazy_completed"] = static_cast<double>(r.stats.completed);
  plan.stats.counters["discarded"] = static_cast<double>(r.stats.discarded);
  // Stopped early: the least f over OPEN (and the first plan's cost), a
  // lower bound on the space's optimum.
  plan.stats.counters["search_lower_bound"] = r.solution.found ? r.solution.cost : r.solution.lower_bound;
  if (first.found) {
    first.lower_bound = std::max(0.0, std::min(first.cost, domain.heuristic(domain.start())));
    // Finished without a cheaper plan: the first one is optimal.
    if (r.stop == StopReason::none && !r.solution.found) first.lower_bound = first.cost;
  }
  objsearch::detail::keep_cheaper(std::move(first), r);
  if (r.stop == StopReason::none && r.solution.found) r.solution.bound = 1.0;
  return r;
}

/// What the search proved, into the plan. The cost is within space_bound
/// of the best plan that takes the objects of each chain container (not
/// searched object by object) in that container's own optimal order. Cho
/// et al.'s theorem says no better plan exists; its proof assumes what
/// Dogar's Theorem 3 assumes, it fails with alternatives (which is why
/// those containers are searched object by object by default), and it is
/// unproven here without them (docs/omega2.md). When no chain has a choice
/// of order (every container by object, or with one object), the search
/// covered every plan: a finished A* is optimal. Otherwise the status
/// claims feasibility, and lower_bound is the flat search's heuristic at
/// the start, a bound valid for every problem.
void report_proof(const CompiledProblem& cp, const Hierarchy& h, const SearchResult<HAction>& r,
                  const Termination& termination, int threads, Plan& plan) {
  int by_object = 0, chains_with_alternatives = 0, groups = 0;
  bool intra_optimal = true, every_plan = true;
  for (const ContainerPlan& c : h.containers) {
    by_object += c.by_object;
    groups += c.multi_keyplace();
    if (!c.by_object) {
      intra_optimal = intra_optimal && c.optimal;
      chains_with_alternatives += has_alternatives(c.sub);
      every_plan = every_plan && c.sub.size() <= 1;
    }
  }
  const bool finished = r.stop == StopReason::none && r.solution.bound <= 1.0;
  plan.status = !every_plan ? Status::feasible : finished ? Status::optimal : Status::bounded;
  plan.space_bound = r.solution.bound;
  // The bound's tour table honours Ctrl-C and the memory limit, not the
  // clock: a run that ended at its time limit still gets the full bound.
  Termination bound_stop;
  bound_stop.cancel = termination.cancel;
  bound_stop.memory_limit_bytes = termination.memory_limit_bytes;
  bound_stop.restart();
  if (every_plan) {
    plan.lower_bound = r.solution.lower_bound;
    plan.bound = finished ? 1.0 : r.solution.bound;
  } else {
    plan.lower_bound =
        std::min(plan.cost, flat::heuristic_at(cp, flat::FlatHeuristic::general, cp.start, {}, {}, &bound_stop,
                                               objsearch::detail::resolve_threads(threads)));
  }
  plan.stats.counters["containers_by_object"] = by_object;  // container groups of several key-places among them
  plan.stats.counters["container_groups"] = groups;
  plan.message = std::string(finished ? "optimal" : "bounded") +
                 (every_plan ? std::string(" over every plan (every container searched object by object)")
                             : std::string(" among plans that take each chain container in its own optimal order")) +
                 (by_object && !every_plan
                      ? " (" + std::to_string(by_object) + " containers searched object by object)"
                      : std::string()) +
                 (groups ? "; " + std::to_string(groups) + " container group(s) over several key-places" : std::string()) +
                 (chains_with_alternatives ? "; " + std::to_string(chains_with_alternatives) +
                                                 " container(s) with alternatives follow their own order"
                                           : std::string()) +
                 (intra_optimal ? "" : " (some container plans were cut short)") +
                 (every_plan ? "" : "; not proven optimal overall (docs/omega2.md)");
}

/// The problem breaks the hierarchy's assumptions: the flat search plans
/// it (the same search as flat-astar, or flat-omega2 when anytime).
Plan fall_back(const CompiledProblem& cp, const HierarchicalOptions& o, const Assumptions& broken,
               const RunContext& ctx) {
  flat::FlatOptions fo;
  fo.anytime = o.anytime;
  fo.arastar = o.arastar;
  fo.pilot_expansions = o.pilot_expansions;
  Plan plan = flat::flat_search(cp, fo, ctx);
  plan.fallback = o.anytime ? "flat-omega2" : "flat-astar";
  plan.fallback_reason = broken.summary();
  plan.message = "containers are not independent: " + broken.summary() +
                 "; planned without the hierarchy (the flat search of flat-astar)" +
                 (plan.message.empty() ? "" : "; " + plan.message);
  return plan;
}

}  // namespace

Plan hierarchical_plan(const CompiledProblem& cp, const HierarchicalOptions& o, const RunContext& ctx) {
  const Assumptions assumptions = check_assumptions(cp);
  if (!assumptions.hold()) return fall_back(cp, o, assumptions, ctx);
  Plan plan;
  Hierarchy h = build_hierarchy(cp, o.intra, ctx.termination, o.exact_containers);
  SearchResult<HAction> r = o.anytime ? anytime_search(h, o, ctx, plan) : proof_search(h, o, ctx, plan);
  objsearch::detail::record_search_stats(plan, r.stats);
  plan.stats.expanded += h.intra_expansions;
  plan.stats.counters["containers"] = static_cast<double>(h.containers.size());
  plan.stop_reason = r.stop;
  if (!r.solution.found) {
    plan.status = objsearch::detail::status_without_solution(r.stop);
    return plan;
  }
  plan.steps = detail::to_steps(h, r.solution.actions);
  plan.cost = r.solution.cost;
  report_proof(cp, h, r, ctx.termination, ctx.threads, plan);
  return plan;
}

namespace {

ParameterSet<HierarchicalOptions> parameters(bool anytime) {
  ParameterSet<HierarchicalOptions> p;
  p.choice("nav_bound", &HierarchicalOptions::nav,
           std::vector<std::pair<std::string, NavBound>>{{"tight", NavBound::tight}, {"paper", NavBound::paper}},
           "h_nav of Sec. IV-B ('paper') or with the tour bounds ('tight')")
      .boolean("whole_blocks", &HierarchicalOptions::whole_blocks,
               "a container advances a whole Sidney block per step (false: one object, the paper)")
      .boolean("arrival_bound", &HierarchicalOptions::arrival_bound,
               "with nav_bound tight, also bound container weight by the order of first arrivals (docs/omega2.md)")
      .integer("pattern_bound", &HierarchicalOptions::pattern_bound, 0, 26,
               "with nav_bound tight, arrival_bound and whole_blocks, the heaviest containers solved exactly in "
               "a table of at most 2^n values (docs/omega2.md, \"P\"); 0: off")
      .integer("max_tour_keyplaces", &HierarchicalOptions::max_tour_keyplaces, 2, 24,
               "largest tour table of the tight bound (2^n x n entries)")
      .boolean("pattern_outside", &HierarchicalOptions::pattern_outside,
               "with the pattern bound, also its coupling with the first arrival at the containers outside it "
               "(docs/omega2.md)")
      .boolean("pattern_second", &HierarchicalOptions::pattern_second,
               "with the pattern bound, also a second pattern over the containers P leaves out, added to P's "
               "(docs/omega2.md, \"P and Q\")")
      .integer("pattern_later", &HierarchicalOptions::pattern_later, 0, 4,
               "with the pattern bound, also n tables built as P's without its 1..n heaviest containers, for the "
               "states after those are finished (docs/omega2.md, \"P after its heaviest containers\"); 0: none")
      .choice("joint_tour", &HierarchicalOptions::joint_tour,
              std::vector<std::pair<std::string, JointTour>>{
                  {"automatic", JointTour::automatic}, {"on", JointTour::on}, {"off", JointTour::off}},
              "with nav_bound tight, the joint tour's table: 'automatic' builds it where at least 1% of the "
              "weight is open volume seen from containers' key-places (docs/omega2.md)")
      .integer("pilot_expansions", &HierarchicalOptions::pilot_expansions, 0, 1000000000,
               "expansions of the pilot method that improves the greedy first plan (revealed weight per second); "
               "0: the greedy plan alone (docs/omega2.md, \"The first plan\")")
      .boolean("lazy_heuristic", &HierarchicalOptions::lazy_heuristic,
               "with nav_bound tight, key generated states by the bound's cheap part and complete it when one "
               "reaches the top of OPEN: the same expansions, fewer evaluations (docs/omega2.md)")
      .integer("term_probe", &HierarchicalOptions::term_probe, 0, 1000000,
               "with nav_bound tight, A* expansions of a probe that evaluates every term of the bound; the "
               "search leaves out the relaxations R + L + M + X the probe never found above the others; 0: "
               "every term (docs/omega2.md)")
      .choice("exact_containers", &HierarchicalOptions::exact_containers,
              std::vector<std::pair<std::string, ExactContainers>>{{"none", ExactContainers::none},
                                                                   {"alternatives", ExactContainers::alternatives},
                                                                   {"all", ExactContainers::all}},
              "containers searched object by object (up to 8 objects each): 'alternatives' those with alternative "
              "grasps or views, 'all' every one (then a finished search proves optimality), 'none' the paper's "
              "hierarchy");
  if (anytime)
    objsearch::detail::declare_arastar_parameters(p, [](HierarchicalOptions& o) -> AraStarOptions& { return o.arastar; });
  else
    p.integer("incumbent_expansions", &HierarchicalOptions::incumbent_expansions, 0, 1000000000,
              "expansions of a short ARA* before A*, for an incumbent cheaper than the first plan (A* stores only "
              "states that can beat it; docs/omega2.md, \"The incumbent\"); 0: the first plan alone")
        .integer("search_threads", &HierarchicalOptions::search_threads, 0, 64,
                 "A*'s threads (parallel rounds of two states, at most 2 used; the same cost and proof): 0 the "
                 "run context's, 1 one thread (docs/omega2.md, \"Two threads\")")
        .integer("parallel_after", &HierarchicalOptions::parallel_after, 0, 1000000000,
                 "expansions before A*'s parallel rounds start (small searches stay on one thread)");
  return p;
}

HierarchicalOptions anytime_preset() {
  HierarchicalOptions o;
  o.anytime = true;
  // Its second table, as large as P's, is built before the search starts:
  // with a second or so, the time it takes costs ARA* more than its bound
  // gives back (docs/benchmarks.md, the one-second table).
  o.pattern_outside = false;
  // Its proven bound is the least g + h over OPEN: cheap keys there lower
  // it (generated Merom1, 1 s: 2/10 within 1% lazy, 3/10 not).
  o.lazy_heuristic = false;
  // P's later tables and Q stay (omega2-astar's defaults): since the
  // first-arrival cache they pay for themselves within a second
  // (generated Merom1, 1 s: median proven bound 1.023 -> 1.011-1.013).
  return o;
}

}  // namespace

const Planner& omega2_astar_planner() {
  static const PlannerEntry<HierarchicalOptions> entry(
      {"omega2-astar",
       "Cho et al.: A* over key-places with the containers' own plans, h = h_nav + h_manip; containers with "
       "alternative grasps or views, and container groups over several key-places, searched object by object "
       "(exact_containers); falls back to flat-astar on what it cannot express (occluded viewpoint views, ...); "
       "optimal among plans that take the others in their own order",
       false, false},
      parameters(false), &hierarchical_plan);
  return entry;
}

const Planner& omega2_arastar_planner() {
  static const PlannerEntry<HierarchicalOptions> entry(
      {"omega2-arastar", "Cho et al.: anytime ARA* over key-places, each improvement with its proven bound", false,
       false, true},
      parameters(true), &hierarchical_plan, anytime_preset());
  return entry;
}

}  // namespace objsearch::omega2
