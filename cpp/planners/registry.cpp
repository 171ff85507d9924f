#include <cmath>
#include <set>

#include "objsearch/error.hpp"
#include "objsearch/planners/dogar/astar.hpp"
#include "objsearch/planners/dogar/connected_components.hpp"
#include "objsearch/planners/dogar/greedy.hpp"
#include "objsearch/planners/dogar/random.hpp"
#include "objsearch/planners/exact/exact.hpp"
#include "objsearch/planners/flat/flat.hpp"
#include "objsearch/planners/omega2/baselines.hpp"
#include "objsearch/planners/omega2/hierarchical.hpp"
#include "objsearch/planners/planner.hpp"
#include "objsearch/problem/compiled.hpp"
#include "objsearch/problem/evaluate.hpp"

namespace objsearch {

const std::vector<PlannerInfo>& planner_list() {
  static const std::vector<PlannerInfo> list = {
      {"random", "Dogar et al.'s baseline: a seeded random accessible object at each step", true, false,
       {{"seed", "0", "random seed (non-negative integer)"}}},
      {"greedy", "Dogar et al. Sec. 3: largest utility V/T first (Definition 5)", true, false, {}},
      {"astar", "Dogar et al. Sec. 4: A* over removed sets; optimal", true, true,
       {{"heuristic", "smith", "'smith' (tighter, consistent) or 'dogar' (Sec. 4.2)"},
        {"prune_irrelevant", "1", "1: never pick objects that hide and block nothing still needed"},
        {"weight", "1", "heuristic weight; > 1 gives weighted A* (bounded suboptimal)"}}},
      {"connected-components",
       "Dogar et al. Sec. 5, Algorithm 1: A* per connected component, merged by collective utility", true,
       false,
       {{"heuristic", "smith", "heuristic of each component's A*"},
        {"prune_irrelevant", "1", "as for astar"}}},
      {"exact",
       "exhaustive memoised search for any problem (every key-place); at most 20 objects and 16 key-places",
       false, true, {{"max_states", "4000000", "state budget; past it the status is out_of_memory"}}},
      {"omega2-astar",
       "Cho et al.: A* over key-places with the containers' own plans, h = h_nav + h_manip; falls back to "
       "flat-astar when containers are not independent; containers with alternative grasps or views searched object by "
       "object (exact_containers); optimal among plans that take the others in their own order",
       false, false,
       {{"nav_bound", "tight", "'tight' or 'paper' (Sec. IV-B)"},
        {"whole_blocks", "1", "1: a container advances a whole Sidney block per step; 0: one object (the paper)"},
        {"max_tour_keyplaces", "20", "largest tour table of the tight bound (2^n x n entries; 2..24)"},
        {"exact_containers", "1",
         "containers searched object by object (up to 8 objects each): 1 those with alternative grasps or views, "
         "2 all (then a finished search proves optimality), 0 none (the paper's hierarchy)"}}},
      {"omega2-arastar", "Cho et al.: anytime ARA* over key-places, each improvement with its proven bound", false,
       false,
       {{"nav_bound", "tight", "'tight' or 'paper' (Sec. IV-B)"},
        {"whole_blocks", "1", "as for omega2-astar"},
        {"max_tour_keyplaces", "20", "as for omega2-astar"},
        {"exact_containers", "1", "as for omega2-astar"},
        {"initial_epsilon", "4", "ARA*'s first inflation"},
        {"epsilon_step", "0.2", "how much epsilon drops per iteration"}}},
      {"flat-omega2", "Cho et al.'s FLAT baseline: ARA* over objects and viewpoints, navigation-aware heuristic",
       false, true,
       {{"initial_epsilon", "4", "ARA*'s first inflation"}, {"epsilon_step", "0.2", "epsilon drop per iteration"}}},
      {"lin", "Lin et al. as in Cho et al.: ARA* over objects and viewpoints, heuristic ignoring navigation", false,
       true,
       {{"initial_epsilon", "4", "ARA*'s first inflation"}, {"epsilon_step", "0.2", "epsilon drop per iteration"}}},
      {"dogar-greedy", "Cho et al.'s baseline: Dogar's greedy merge of container plans with travel time added (independent containers)",
       false, false, {}},
      {"dogar-tsp", "Cho et al.'s baseline: least-time tour of the key-places, each container finished on arrival (independent "
       "containers)",
       false, false, {}},
      {"flat-astar",
       "A* over objects and key-places with an admissible heuristic valid for every problem of the format", false,
       true, {}},
  };
  return list;
}

namespace {

const PlannerInfo& find_planner(const std::string& name) {
  for (const PlannerInfo& info : planner_list())
    if (info.name == name) return info;
  std::string names;
  for (const PlannerInfo& info : planner_list()) names += (names.empty() ? "" : ", ") + info.name;
  throw Error("unknown planner '" + name + "' (planners: " + names + ")");
}

class SettingReader {
 public:
  SettingReader(const PlannerInfo& info, const Settings& settings) : info_(info), settings_(settings) {
    for (const auto& [key, value] : settings) {
      bool known = false;
      for (const PlannerSetting& s : info.settings) known = known || s.name == key;
      if (!known) {
        std::string names;
        for (const PlannerSetting& s : info.settings) names += (names.empty() ? "" : ", ") + s.name;
        throw Error("planner '" + info.name + "' has no setting '" + key + "'" +
                    (names.empty() ? " (it takes none)" : " (settings: " + names + ")"));
      }
    }
  }
  double number(const std::string& key, double fallback) const {
    auto it = settings_.find(key);
    if (it == settings_.end()) return fallback;
    if (const double* d = std::get_if<double>(&it->second)) return *d;
    throw Error("planner '" + info_.name + "': setting '" + key + "' must be a number");
  }
  std::string text(const std::string& key, const std::string& fallback) const {
    auto it = settings_.find(key);
    if (it == settings_.end()) return fallback;
    if (const std::string* s = std::get_if<std::string>(&it->second)) return *s;
    throw Error("planner '" + info_.name + "': setting '" + key + "' must be a string");
  }
  dogar::AStarSettings astar() const {
    dogar::AStarSettings s;
    try {
      s.heuristic = dogar::heuristic_from_string(text("heuristic", "smith"));
    } catch (const Error& e) {
      throw Error("planner '" + info_.name + "': setting 'heuristic': " + e.what());
    }
    s.prune_irrelevant = number("prune_irrelevant", 1.0) != 0.0;
    s.weight = number("weight", 1.0);
    if (!(s.weight >= 1.0) || !std::isfinite(s.weight))
      throw Error("planner '" + info_.name + "': setting 'weight' must be a number >= 1");
    return s;
  }

 private:
  const PlannerInfo& info_;
  const Settings& settings_;
};

}  // namespace

Plan plan(const Problem& problem, const std::string& planner, const Settings& settings,
          const Termination& termination_in, const ImprovementCallback& on_improvement) {
  const PlannerInfo& info = find_planner(planner);
  SettingReader read(info, settings);
  Termination termination = termination_in;
  termination.restart();
  CompiledProblem cp = compile(problem);
  Plan result;
  std::vector<Improvement> improvements;
  auto report = [&](const Improvement& imp) {
    improvements.push_back(imp);
    if (on_improvement) on_improvement(imp);
  };
  auto ara = [&]() {
    AraStarSettings a;
    a.initial_epsilon = read.number("initial_epsilon", 4.0);
    a.epsilon_step = read.number("epsilon_step", 0.2);
    if (!(a.initial_epsilon >= 1.0) || !(a.epsilon_step > 0.0))
      throw Error("planner '" + planner + "': need initial_epsilon >= 1 and epsilon_step > 0");
    return a;
  };
  if (planner == "omega2-astar" || planner == "omega2-arastar") {
    omega2::HierarchicalSettings hs;
    hs.anytime = planner == "omega2-arastar";
    if (hs.anytime) hs.arastar = ara();
    const std::string nav = read.text("nav_bound", "tight");
    if (nav == "tight") hs.nav = omega2::NavBound::tight;
    else if (nav == "paper") hs.nav = omega2::NavBound::paper;
    else throw Error("planner '" + planner + "': setting 'nav_bound' must be 'tight' or 'paper', not '" + nav + "'");
    hs.whole_blocks = read.number("whole_blocks", 1.0) != 0.0;
    const double tour = read.number("max_tour_keyplaces", 20.0);
    if (!(tour >= 2 && tour <= 24 && tour == static_cast<int>(tour)))
      throw Error("planner '" + planner + "': setting 'max_tour_keyplaces' must be an integer in 2..24, not " +
                  std::to_string(tour));
    hs.max_tour_keyplaces = static_cast<int>(tour);
    const double exact = read.number("exact_containers", 1.0);
    if (exact != 0 && exact != 1 && exact != 2)
      throw Error("planner '" + planner + "': setting 'exact_containers' must be 0, 1 or 2, not " + std::to_string(exact));
    hs.exact_containers = exact == 0   ? omega2::FlatContainers::none
                          : exact == 1 ? omega2::FlatContainers::alternatives
                                       : omega2::FlatContainers::all;
    omega2::Assumptions assumptions = omega2::check_assumptions(problem, cp);
    if (assumptions.hold()) {
      result = omega2::hierarchical_plan(problem, cp, hs, termination, report);
      result.stats.extra["assumptions_hold"] = 1.0;
    } else {
      flat::FlatSettings fs;
      fs.anytime = hs.anytime;
      fs.arastar = hs.arastar;
      fs.planner = planner;
      result = flat::flat_plan(problem, cp, fs, termination, report);
      result.stats.extra["assumptions_hold"] = 0.0;
      result.message = "containers are not independent: " + assumptions.summary() +
                       "; planned without the hierarchy (the flat search of flat-astar)" +
                       (result.message.empty() ? "" : "; " + result.message);
    }
  } else if (planner == "flat-omega2" || planner == "lin" || planner == "flat-astar") {
    flat::FlatSettings fs;
    fs.planner = planner;
    fs.anytime = planner != "flat-astar";
    if (fs.anytime) fs.arastar = ara();
    fs.heuristic = planner == "lin" ? flat::FlatHeuristic::manip : flat::FlatHeuristic::general;
    result = flat::flat_plan(problem, cp, fs, termination, report);
  } else if (planner == "dogar-greedy") {
    result = omega2::dogar_greedy(problem, cp, termination);
  } else if (planner == "dogar-tsp") {
    result = omega2::dogar_tsp(problem, cp, termination);
  } else if (planner == "random") {
    double seed = read.number("seed", 0.0);
    if (!(seed >= 0) || seed != std::floor(seed) || seed > 1.8e19)
      throw Error("planner 'random': setting 'seed' must be a non-negative integer");
    result = dogar::random_plan(problem, cp, {static_cast<std::uint64_t>(seed)}, termination);
  } else if (planner == "greedy") {
    result = dogar::greedy(problem, cp, termination);
  } else if (planner == "astar") {
    result = dogar::astar(problem, cp, read.astar(), termination);
  } else if (planner == "connected-components") {
    dogar::ComponentsSettings s;
    s.astar = read.astar();
    result = dogar::connected_components_plan(problem, cp, s, termination);
  } else if (planner == "exact") {
    double max_states = read.number("max_states", 4e6);
    if (!(max_states >= 1)) throw Error("planner 'exact': setting 'max_states' must be >= 1");
    result = exact::solve(problem, {static_cast<std::size_t>(max_states)}, termination);
  }
  result.planner = planner;
  result.improvements = std::move(improvements);
  result.stats.planning_time_s = termination.elapsed_s();
  if (!result.steps.empty()) {
    Evaluation ev = evaluate(problem, result.steps);
    result.steps = ev.steps;
    result.expected_time = result.cost / ev.total_weight;
  }
  return result;
}

}  // namespace objsearch
