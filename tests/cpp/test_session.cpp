// The search session and the problem-level simulator (docs/execution.md),
// checked against the exact planner, against evaluate() on the original
// problem, and against hand-made cases.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

#include <nlohmann/json.hpp>

#include "objsearch/objsearch.hpp"
#include "objsearch/session/search_session.hpp"
#include "objsearch/session/simulate.hpp"
#include "plan_checks.hpp"

using namespace objsearch;
using namespace objsearch::session;
using objsearch::testing::rel_equal;

namespace {

/// Small problems of every shape the planners take: Dogar's one key-place
/// (random structure with blocks, joint occlusions, second views and
/// grasps; tabletops) and several key-places (multi_container).
std::vector<Problem> small_problems(int count) {
  std::vector<Problem> out;
  for (int seed = 0; seed < count; ++seed) {
    const int n = 2 + seed % 7;  // 2..8 objects
    if (seed % 3 == 0) {
      generators::RandomStructuredOptions o;
      o.num_objects = n;
      o.p_grasps = 0.3;
      o.p_multiview = 0.2;
      out.push_back(generators::random_structured(seed, o));
    } else if (seed % 3 == 1) {
      generators::TabletopOptions o;
      o.num_objects = n;
      out.push_back(generators::tabletop(seed, o));
    } else {
      generators::MultiContainerOptions o;
      o.num_objects = n;
      o.num_containers = 2;
      o.num_viewpoints = 1;
      out.push_back(generators::multi_container(seed, o));
    }
  }
  return out;
}

/// The state after the first k steps of `steps`, by hand from the rules of
/// docs/problem-format.md: where the robot stands, what is removed, and the
/// cells whose reveal time (evaluate(), on the original problem) is within
/// those steps.
struct State {
  int at = 0;
  std::vector<bool> removed, seen;
  double now = 0.0;
};
State state_after(const Problem& p, const Evaluation& ev, std::size_t k) {
  State s;
  s.at = p.start;
  s.removed.assign(p.objects.size(), false);
  for (std::size_t i = 0; i < k; ++i) {
    if (ev.steps[i].action == Step::Action::Move) s.at = ev.steps[i].target;
    else s.removed[ev.steps[i].target] = true;
    s.now += ev.steps[i].duration;
  }
  // Seen after k steps: revealed by one of them (visible where the robot
  // stood after it, with what was removed by then).
  std::vector<bool> seen(p.cells.size(), false);
  {
    std::vector<bool> rem(p.objects.size(), false);
    int at = p.start;
    for (std::size_t i = 0; i < k; ++i) {
      if (ev.steps[i].action == Step::Action::Move) at = ev.steps[i].target;
      else rem[ev.steps[i].target] = true;
      for (int c : visible_cells(p, at, rem)) seen[c] = true;
    }
  }
  s.seen = seen;
  return s;
}

/// The old plan's remaining steps in the residual problem's indices.
std::vector<Step> translate(const std::vector<Step>& steps, std::size_t from, const Residual& r) {
  int objects = 0;
  for (const Step& s : steps) objects = std::max(objects, s.target + 1);
  for (int o : r.object_of) objects = std::max(objects, o + 1);
  std::vector<int> index(static_cast<std::size_t>(objects), -1);
  for (std::size_t i = 0; i < r.object_of.size(); ++i) index[r.object_of[i]] = static_cast<int>(i);
  std::vector<Step> out;
  for (std::size_t i = from; i < steps.size(); ++i) {
    if (steps[i].action == Step::Action::Move) {
      out.push_back(Step::move(steps[i].target));
    } else {
      REQUIRE(index[steps[i].target] >= 0);  // the rest of a plan picks only objects still there
      out.push_back(Step::pick(index[steps[i].target]));
    }
  }
  return out;
}

/// The conditional expected remaining time of a plan after its first k
/// steps, given the target was not seen in them: from the original
/// evaluation's reveal times alone.
double conditional_remaining(const Problem& p, const Evaluation& ev, const State& s) {
  double num = 0.0, den = 0.0;
  for (std::size_t c = 0; c < p.cells.size(); ++c)
    if (!s.seen[c]) {
      num += p.cells[c].weight * (ev.reveal_time[c] - s.now);
      den += p.cells[c].weight;
    }
  return num / den;
}

bool all_seen(const State& s) { return std::all_of(s.seen.begin(), s.seen.end(), [](bool b) { return b; }); }

}  // namespace

TEST_CASE("the residual problem's optimum is the optimal plan's conditional remaining time", "[session][residual]") {
  int states = 0;
  for (const Problem& p : small_problems(60)) {
    INFO(p.name);
    const Plan e = objsearch::plan(p, "exact");
    REQUIRE(e.status == Status::optimal);
    const Evaluation ev = evaluate(p, e.steps);
    for (std::size_t k = 0; k < e.steps.size(); ++k) {
      INFO("after " << k << " steps");
      const State s = state_after(p, ev, k);
      if (all_seen(s)) break;
      const Residual r = residual_problem(p, s.at, s.removed, s.seen);
      const double expected = conditional_remaining(p, ev, s);
      // The old plan's suffix on the residual problem: the same number (the
      // residual problem keeps what the rest of the search costs).
      const Evaluation suffix = evaluate(r.problem, translate(ev.steps, k, r));
      CHECK(rel_equal(suffix.expected_time, expected, 1e-9));
      // Bellman: an optimal plan's suffix is optimal for its residual problem.
      const Plan re = objsearch::plan(r.problem, "exact");
      REQUIRE(re.status == Status::optimal);
      CHECK(rel_equal(re.expected_time, expected, 1e-9));
      ++states;
    }
  }
  WARN("residual check: " << states << " states along exact plans");
  CHECK(states > 150);
}

TEST_CASE("replanning from the current state is never worse than continuing a plan", "[session][residual]") {
  // The old plans are greedy's and random's (often not optimal): at every
  // state along them, the exact plan of the residual problem costs at most
  // what the rest of the old plan costs, and strictly less somewhere.
  int states = 0, better = 0;
  for (const Problem& p : small_problems(45)) {
    if (!p.single_keyplace()) continue;  // greedy and random take Dogar's setting
    for (const char* old_planner : {"greedy", "random"}) {
      INFO(p.name << " " << old_planner);
      const Plan old = objsearch::plan(p, old_planner);
      const Evaluation ev = evaluate(p, old.steps);
      for (std::size_t k = 0; k < old.steps.size(); ++k) {
        const State s = state_after(p, ev, k);
        if (all_seen(s)) break;
        const Residual r = residual_problem(p, s.at, s.removed, s.seen);
        const double continuing = conditional_remaining(p, ev, s);
        const Plan re = objsearch::plan(r.problem, "exact");
        REQUIRE(re.status == Status::optimal);
        CHECK(re.expected_time <= continuing * (1 + 1e-9) + 1e-12);
        better += re.expected_time < continuing * (1 - 1e-6);
        ++states;
      }
    }
  }
  WARN("replanning check: " << states << " states along greedy and random plans, exact strictly better at "
                              << better);
  CHECK(states > 100);
  CHECK(better > 0);
}

TEST_CASE("a session without surprises executes its plan step by step", "[session]") {
  for (const Problem& p : small_problems(24)) {
    INFO(p.name);
    SessionOptions o;
    o.planner = "exact";
    SearchSession s(p, o);
    const Plan e = objsearch::plan(p, "exact");
    REQUIRE(rel_equal(s.plan().expected_time, e.expected_time));
    const Evaluation ev = evaluate(p, s.plan().steps);
    std::size_t k = 0;
    while (true) {
      const Action a = s.next_step();
      const Action again = s.next_step();  // polling twice: the same action
      CHECK(again.kind == a.kind);
      CHECK(again.target == a.target);
      if (a.kind == Action::Kind::done) {
        CHECK(a.done_reason == "exhausted");
        break;
      }
      REQUIRE(k < ev.steps.size());
      CHECK((a.kind == Action::Kind::move) == (ev.steps[k].action == Step::Action::Move));
      CHECK(a.target == ev.steps[k].target);
      CHECK(rel_equal(a.duration, ev.steps[k].duration));
      s.observe({});
      ++k;
      const State st = state_after(p, ev, k);
      CHECK(s.keyplace() == st.at);
      CHECK(s.removed() == st.removed);
      CHECK(s.seen() == st.seen);
      CHECK(rel_equal(s.elapsed(), st.now));
    }
    CHECK(k == static_cast<std::size_t>(ev.complete_after) + 1);
    CHECK(s.replans() == 0);
    CHECK(s.finished());
    CHECK_FALSE(s.found());
    CHECK_THROWS_WITH(s.observe({}), Catch::Contains("the search is over"));
  }
}

TEST_CASE("a failed pick is planned again from the state it left", "[session][replan]") {
  int failures = 0;
  for (const Problem& p : small_problems(30)) {
    INFO(p.name);
    SessionOptions o;
    o.planner = "exact";
    SearchSession s(p, o);
    bool failed = false;
    while (!s.finished()) {
      const Action a = s.next_step();
      if (a.kind == Action::Kind::pick && !failed) {
        const Residual before = s.residual();
        // Continuing the old plan after the failure: the same pick again,
        // then the rest, on the residual problem of the state it left.
        std::vector<Step> retry{Step::pick(a.target)};
        const auto rest = std::vector<Step>(s.plan().steps.begin() + static_cast<long>(s.plan_position()),
                                            s.plan().steps.end());
        const Evaluation cont = evaluate(before.problem, translate(rest, 0, before));
        s.observe({false, true, -1.0});
        failed = true;
        ++failures;
        CHECK(s.replan_pending());
        const Action b = s.next_step();
        CHECK(s.replans() == 1);
        // The failure changed nothing but the clock: the new plan is an
        // optimal plan of the same residual problem, as good as the old rest.
        CHECK(rel_equal(s.plan().expected_time, cont.expected_time, 1e-9));
        CHECK(rel_equal(s.plan().expected_time, objsearch::plan(before.problem, "exact").expected_time, 1e-9));
        (void)b;
        (void)retry;
        continue;
      }
      s.observe({});
    }
  }
  CHECK(failures > 10);
}

TEST_CASE("without replanning a failed pick is tried again", "[session][replan]") {
  const Problem p = read_problem_file(std::string(OBJSEARCH_DATA_DIR) + "/problems/two-shelves.json");
  SessionOptions o;
  o.planner = "exact";
  o.replan = false;
  SearchSession s(p, o);
  Action a = s.next_step();
  while (a.kind != Action::Kind::pick) {
    s.observe({});
    a = s.next_step();
  }
  s.observe({false, true, 5.0});
  const Action b = s.next_step();
  CHECK(b.kind == Action::Kind::pick);
  CHECK(b.target == a.target);
  CHECK(s.replans() == 0);
  CHECK(s.history().back().pick_failed);
  CHECK(s.history().back().duration == 5.0);
}

TEST_CASE("the simulated time to find is the plan's reveal time of the target's cell", "[session][simulate]") {
  for (const Problem& p : small_problems(24)) {
    INFO(p.name);
    const Plan e = objsearch::plan(p, "exact");
    const Evaluation ev = evaluate(p, e.steps);
    SessionOptions o;
    o.planner = "exact";
    double mean = 0.0;
    for (std::size_t c = 0; c < p.cells.size(); ++c) {
      const SimulatedSearch r = simulate_search(p, e, static_cast<int>(c), o);
      REQUIRE(r.found);
      CHECK(rel_equal(r.time_to_find, ev.reveal_time[c]));
      CHECK(r.replans == 0);
      mean += p.cells[c].weight * r.time_to_find;
    }
    // Averaged over the prior exactly: the plan's expected time.
    CHECK(rel_equal(mean / p.total_weight(), e.expected_time, 1e-9));
  }
}

TEST_CASE("simulated pick failures are replanned and still find the target", "[session][simulate]") {
  int replans = 0;
  for (const Problem& p : small_problems(12)) {
    const Plan e = objsearch::plan(p, "exact");
    const Evaluation ev = evaluate(p, e.steps);
    SessionOptions o;
    o.planner = "exact";
    SimulationOptions so;
    so.pick_failure = 0.3;
    for (std::size_t c = 0; c < p.cells.size(); c += 3) {
      const SimulatedSearch r = simulate_search(p, e, static_cast<int>(c), o, so, c);
      REQUIRE(r.found);
      CHECK(r.replans == r.pick_failures);  // every failure before the target was seen is one replan
      // A failed pick only adds time: never found earlier than without failures.
      CHECK(r.time_to_find >= ev.reveal_time[c] - 1e-9);
      replans += r.replans;
    }
  }
  CHECK(replans > 0);
  const Problem p = small_problems(1)[0];
  const Plan e = objsearch::plan(p, "exact");
  CHECK_THROWS_WITH(simulate_search(p, e, static_cast<int>(p.cells.size()), {}),
                    Catch::Contains("is not one of the problem's"));
  SimulationOptions bad;
  bad.pick_failure = 1.0;
  CHECK_THROWS_WITH(simulate_search(p, e, 0, {}, bad), Catch::Contains("pick_failure must be in [0, 1)"));
}

TEST_CASE("a saved session loads and continues as the original does", "[session][save]") {
  const auto dir = std::filesystem::temp_directory_path() / "objsearch-test-session";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  for (const Problem& p : small_problems(9)) {
    INFO(p.name);
    SessionOptions o;
    o.planner = "exact";
    SearchSession a(p, o);
    // Two steps, the second a failed pick when it is a pick, then save with
    // a step pending (the robot restarts in the middle of a step).
    for (int i = 0; i < 2 && !a.finished(); ++i) {
      const Action x = a.next_step();
      a.observe({false, x.kind == Action::Kind::pick && i == 1, -1.0});
    }
    if (a.finished()) continue;
    a.next_step();
    const std::string path = (dir / "state.json").string();
    a.save(path);
    SearchSession b = SearchSession::load(p, path);
    CHECK(b.to_json() == a.to_json());
    while (!a.finished()) {
      const Action x = a.next_step(), y = b.next_step();
      REQUIRE(x.kind == y.kind);
      REQUIRE(x.target == y.target);
      a.observe({});
      b.observe({});
    }
    CHECK(b.finished());
    CHECK(b.elapsed() == a.elapsed());
    CHECK(b.seen() == a.seen());
  }
  // Another problem: refused, naming both.
  const auto ps = small_problems(2);
  SearchSession s(ps[0]);
  const std::string path = (dir / "other.json").string();
  s.save(path);
  CHECK_THROWS_WITH(SearchSession::load(ps[1], path), Catch::Contains("not for the problem given"));
  // A broken file: the field named.
  std::string text = s.to_json();
  const auto at = text.find("\"keyplace\"");
  text.replace(at, std::string("\"keyplace\"").size(), "\"keyplace_\"");
  CHECK_THROWS_WITH(SearchSession::from_json(ps[0], text, {}, "x.json"), Catch::Contains("x.json: keyplace: missing"));
  CHECK_THROWS_WITH(SearchSession::from_json(ps[0], "{", {}, "x.json"), Catch::Contains("x.json: not JSON"));
  // A failed save leaves nothing behind.
  CHECK_THROWS(s.save((dir / "no-such-dir" / "s.json").string()));
  CHECK_FALSE(std::filesystem::exists(dir / "no-such-dir"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("session misuse is a clear error", "[session][errors]") {
  const Problem p = read_problem_file(std::string(OBJSEARCH_DATA_DIR) + "/problems/two-shelves.json");
  SessionOptions o;
  o.planner = "no-such";
  CHECK_THROWS_WITH(SearchSession(p, o), Catch::Contains("unknown planner 'no-such'"));
  o.planner = "connected-components";
  CHECK_THROWS_WITH(SearchSession(p, o), Catch::Contains("takes problems with one key-place"));
  SearchSession s(p);
  CHECK(s.options().planner == "omega2-arastar");  // the default for several key-places
  CHECK_THROWS_WITH(s.observe({}), Catch::Contains("no step is pending"));
  const Action a = s.next_step();
  REQUIRE(a.kind == Action::Kind::move);
  CHECK_THROWS_WITH(s.observe({false, true, -1.0}), Catch::Contains("not a pick"));
  CHECK_THROWS_WITH(s.observe({false, false, std::numeric_limits<double>::infinity()}),
                    Catch::Contains("duration must be a finite"));
  StepMotions m;
  m.keyplaces = 2;
  m.base_paths.resize(4);
  CHECK_THROWS_WITH(SearchSession(p, SessionOptions{}, m), Catch::Contains("the motions are for 2 key-places"));
}

TEST_CASE("actions carry the motions of their step", "[session][motions]") {
  const Problem p = read_problem_file(std::string(OBJSEARCH_DATA_DIR) + "/problems/two-shelves.json");
  const std::size_t k = p.keyplaces.size();
  StepMotions m;
  m.keyplaces = k;
  m.base_paths.resize(k * k);
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = a + 1; b < k; ++b)
      m.base_paths[a * k + b] = {{double(a), 0.0}, {0.5, 0.5}, {double(b), 1.0}};
  for (std::size_t o = 0; o < p.objects.size(); ++o)
    for (std::size_t g = 0; g < p.objects[o].grasps.size(); ++g) {
      PickMotionData d;
      d.object = static_cast<int>(o);
      d.grasp = static_cast<int>(g);
      d.approach = {{0.0, 0.0}, {double(o), double(g)}};
      d.time = p.objects[o].grasps[g].time;
      m.picks.push_back(d);
    }
  SessionOptions o;
  o.planner = "exact";
  SearchSession s(p, o, m);
  int at = p.start;
  while (!s.finished()) {
    const Action a = s.next_step();
    REQUIRE(a.has_motion);
    if (a.kind == Action::Kind::move) {
      REQUIRE(a.base_path.size() == 3);
      // From here to there: reversed when driving from the higher index.
      CHECK(a.base_path.front()[0] == double(at));
      CHECK(a.base_path.back()[0] == double(a.target));
      CHECK(a.base_path.front()[1] == (at > a.target ? 1.0 : 0.0));
      at = a.target;
    } else {
      CHECK(a.pick_motion.object == a.target);
      CHECK(a.pick_motion.grasp == a.grasp);
      CHECK(a.pick_motion.time == a.duration);
    }
    s.observe({});
  }
}

namespace {

/// `p` with its objects in reverse order (ids kept; every index remapped):
/// the same world, told another way.
Problem objects_reversed(const Problem& p) {
  Problem q = p;
  const int n = static_cast<int>(p.objects.size());
  auto re = [n](std::vector<int> v) {
    for (int& o : v) o = n - 1 - o;
    std::sort(v.begin(), v.end());
    return v;
  };
  for (int o = 0; o < n; ++o) {
    q.objects[n - 1 - o] = p.objects[o];
    for (Grasp& g : q.objects[n - 1 - o].grasps) g.blocked_by = re(g.blocked_by);
  }
  for (Cell& c : q.cells)
    for (View& v : c.views) v.occluders = re(v.occluders);
  return q;
}

std::vector<std::string> removed_ids(const SearchSession& s) {
  std::vector<std::string> out;
  for (std::size_t o = 0; o < s.removed().size(); ++o)
    if (s.removed()[o]) out.push_back(s.problem().objects[o].id);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("a problem update carries the state over by id and replans from it", "[session][update]") {
  int states = 0;
  for (const Problem& p : small_problems(30)) {
    INFO(p.name);
    const Problem q = objects_reversed(p);
    SessionOptions o;
    o.planner = "exact";
    SearchSession s(p, o);
    while (!s.finished()) {
      // Updated here to the same world with its objects reordered: the state
      // is the same by id, the cells seen (replayed in q) the same cells,
      // and the new plan as good as the old plan's rest (exact both ways).
      SearchSession u = s;
      u.update_problem(q);
      CHECK(u.problem().keyplaces[u.keyplace()].id == s.problem().keyplaces[s.keyplace()].id);
      CHECK(removed_ids(u) == removed_ids(s));
      CHECK(u.seen() == s.seen());
      CHECK(u.replan_pending());
      CHECK(u.problem_updates() == 1);
      const Residual before = s.residual(), after = u.residual();
      u.next_step();
      CHECK(u.replans() == s.replans() + 1);
      const Evaluation rest = evaluate(after.problem, translate(u.plan().steps, u.plan_position(), after));
      CHECK(rel_equal(rest.expected_time, objsearch::plan(before.problem, "exact").expected_time, 1e-9));
      ++states;
      const Action a = s.next_step();
      if (a.kind == Action::Kind::done) break;
      if (s.history().empty()) {
        // Without replanning the old plan goes on (it is legal in q).
        SessionOptions keep = o;
        keep.replan = false;
        SearchSession k(p, s.plan(), keep);
        k.update_problem(q);
        CHECK_FALSE(k.replan_pending());
        CHECK(k.next_step().target_id == a.target_id);
      }
      s.observe(Observation{});
    }
  }
  CHECK(states > 100);
}

TEST_CASE("a problem update that does not fit is a clear error", "[session][update][errors]") {
  generators::TabletopOptions o;
  o.num_objects = 4;
  const Problem p = generators::tabletop(3, o);
  SearchSession s(p);
  s.next_step();
  CHECK_THROWS_WITH(s.update_problem(p), Catch::Contains("a step is pending: observe it first"));
  s.observe(Observation{});
  Problem gone = p;
  const int picked = s.history()[0].target;
  gone.objects[picked].id = "somewhere-else";
  CHECK_THROWS_WITH(s.update_problem(gone),
                    Catch::Contains("object '" + p.objects[picked].id + "' (picked) is not in the updated problem"));
  Problem renamed = p;
  renamed.keyplaces[0].id = "elsewhere";
  CHECK_THROWS_WITH(s.update_problem(renamed), Catch::Contains("key-place '" + p.keyplaces[0].id + "' is not in the"));
  // Motions of another build: refused before anything changes.
  StepMotions wrong;
  wrong.keyplaces = p.keyplaces.size() + 1;
  wrong.base_paths.resize(wrong.keyplaces * wrong.keyplaces);
  const auto history_before = s.history().size();
  const Action next_before = s.next_step();
  s.observe(Observation{});
  const Problem reordered = objects_reversed(p);
  REQUIRE(reordered.objects.front().id != p.objects.front().id);
  CHECK_THROWS_WITH(s.update_problem(reordered, wrong),
                    Catch::Contains("pass the BuildReport of the build that made this problem"));
  CHECK(s.problem_updates() == 0);  // the state as it was
  CHECK(s.problem().objects.front().id == p.objects.front().id);
  CHECK(s.history().size() == history_before + 1);
  CHECK(s.history().back().target == next_before.target);
  while (!s.finished()) {
    if (s.next_step().kind == Action::Kind::done) break;
    s.observe(Observation{});
  }
  CHECK_THROWS_WITH(s.update_problem(p), Catch::Contains("the search is over"));
}

namespace {

/// Two shelves; X stands at shelf a in front of cell 0 (old map), Y at
/// shelf b in front of cell 2. `moved`: X stands in front of cell 3
/// instead, and the place it left is cell 4.
Problem two_shelves(bool moved) {
  Problem p;
  p.name = "two-shelves";
  p.keyplaces = {{"start", KeyplaceKind::Start}, {"a", KeyplaceKind::Container}, {"b", KeyplaceKind::Container}};
  p.travel_time = {{0, 1, 1}, {1, 0, 1}, {1, 1, 0}};
  p.objects = {{"X", 1, {{1.0, {}}}, false}, {"Y", 2, {{1.0, {}}}, false}};
  auto cell = [](int kp, std::vector<int> occluders) { return Cell{1.0, {View{kp, std::move(occluders)}}}; };
  p.cells = {cell(1, moved ? std::vector<int>{} : std::vector<int>{0}), cell(1, {}), cell(2, {1}),
             cell(1, moved ? std::vector<int>{0} : std::vector<int>{})};
  if (moved) p.cells.push_back(cell(1, {}));
  return p;
}

}  // namespace

TEST_CASE("an object moved at an unknown moment: only cells whose views it leaves alone keep their state",
          "[session]") {
  const Problem old = two_shelves(false), updated = two_shelves(true);
  Plan initial;
  initial.steps = {Step::move(1), Step::move(2), Step::pick(1), Step::move(1), Step::pick(0)};
  auto drive = [&](int steps) {
    SearchSession s(old, initial);
    for (int i = 0; i < steps; ++i) {
      s.next_step();
      s.observe({});
    }
    return s;
  };
  // At b after a visit to a (X still in front of cell 0): cells 1 and 3 seen.
  SearchSession replayed = drive(2), moved = drive(2);
  CHECK(replayed.seen() == std::vector<bool>{false, true, false, true});
  // The map wrong from the start: the visit to a showed cells 0, 1 and 4, not 3.
  replayed.update_problem(updated);
  CHECK(replayed.seen() == std::vector<bool>{true, true, false, false, true});
  // Moved at an unknown moment: cell 1 keeps its state (its views are the
  // same); cells 0 and 3 (views changed) and 4 (new) only if in view from b: no.
  const std::vector<int> cell_of_old{0, 1, 2, 3, -1};
  moved.update_problem_moved(updated, cell_of_old);
  CHECK(moved.seen() == std::vector<bool>{false, true, false, false, false});
  CHECK(moved.replan_pending());
  // A later replay (a reveal) counts only the states from the move's report
  // on: from b nothing of shelf a, so cell 1 too is searched again. Saved
  // and loaded, the same.
  SearchSession loaded = SearchSession::from_json(updated, moved.to_json());
  CHECK(nlohmann::json::parse(moved.to_json())["moved_since"] == 2);
  moved.update_problem(updated);
  loaded.update_problem(updated);
  CHECK(moved.seen() == std::vector<bool>(5, false));
  CHECK(loaded.seen() == moved.seen());
  // Back at a (after picking Y at b), the same correction: in view now.
  SearchSession back = drive(4);
  back.update_problem_moved(updated, cell_of_old);
  CHECK(back.seen() == std::vector<bool>{true, true, true, false, true});
  // A misfit is refused, the session unchanged.
  SearchSession bad = drive(2);
  CHECK_THROWS_WITH(bad.update_problem_moved(updated, {0, 1, 2}), Catch::Contains("cell_of_old has 3 entries"));
  CHECK_THROWS_WITH(bad.update_problem_moved(updated, {0, 0, 2, 3, -1}), Catch::Contains("given twice"));
  CHECK(bad.seen() == std::vector<bool>{false, true, false, true});
}
