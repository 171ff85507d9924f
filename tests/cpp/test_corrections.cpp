// Known objects found elsewhere or not there (docs/execution.md, "Moved and
// missing objects"): the builder's corrections against fresh builds of the
// scene as corrected, the session's state and replan against evaluate() and
// the exact planner, the errors, and a saved session's corrections.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include <nlohmann/json.hpp>

#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/geometry/scene_io.hpp"
#include "objsearch/objsearch.hpp"
#include "objsearch/problem/json.hpp"
#include "objsearch/robot/robot_model.hpp"
#include "objsearch/session/corrections.hpp"
#include "objsearch/session/hidden_simulate.hpp"
#include "plan_checks.hpp"

using namespace objsearch;
using namespace objsearch::session;
using Catch::Matchers::Contains;
using objsearch::testing::exact_optimum;
using objsearch::testing::joined;
using objsearch::testing::rel_equal;

namespace {

const std::string kTabletop = std::string(OBJSEARCH_DATA_DIR) + "/scenes/tabletop.yaml";
const std::string kFig13 = std::string(OBJSEARCH_DATA_DIR) + "/scenes/hidden-fig13.yaml";

// bottle1 put down in front of box0 and box1 (free table there): new
// blocks and occlusions; box1 gone: what it blocked and hid is free.
const std::string kMoveBottle1 = R"([{"id": "bottle1", "pose": {"xyz": [0.6, 0.05, 0.85]}}])";
const std::string kBox1Missing = R"([{"id": "box1", "missing": true}])";

geometry::MovableObject& object_of(geometry::Scene& s, const std::string& id) {
  auto it = std::find_if(s.objects.begin(), s.objects.end(), [&](const auto& o) { return o.id == id; });
  REQUIRE(it != s.objects.end());
  return *it;
}

/// The scene with the object erased: what a fresh build of "not there" is.
geometry::Scene without(geometry::Scene s, const std::string& id) {
  const auto n = s.objects.size();
  s.objects.erase(std::remove_if(s.objects.begin(), s.objects.end(), [&](const auto& o) { return o.id == id; }),
                  s.objects.end());
  REQUIRE(s.objects.size() + 1 == n);
  return s;
}

/// The session's plan from its cursor on, in `p`'s object indices (by id).
std::vector<Step> rest_in(const SearchSession& s, const Problem& p) {
  std::vector<Step> out;
  for (std::size_t i = s.plan_position(); i < s.plan().steps.size(); ++i) {
    const Step& st = s.plan().steps[i];
    REQUIRE(st.action == Step::Action::Pick);  // one key-place: picks only
    const int o = p.object_index(s.problem().objects[st.target].id);
    REQUIRE(o >= 0);
    out.push_back(Step::pick(o));
  }
  return out;
}

/// Checks the session just corrected: the cells it counts as seen are those
/// whose reveal time (evaluate() of the steps done, then the new plan, on
/// the corrected problem) is within the steps done, and the new plan's
/// expected time on the residual problem is the exact planner's optimum.
/// (When `history_legal` is false, the corrected object would have blocked
/// a pick already done: only the optimum is checked.)
void check_replan(SearchSession& s, bool history_legal = true) {
  REQUIRE(s.replan_pending());
  const Residual res = s.residual();
  const int replans = s.replans();
  s.next_step();
  CHECK(s.replans() == replans + 1);
  CHECK(rel_equal(evaluate(res.problem, rest_in(s, res.problem)).expected_time, exact_optimum(res.problem), 1e-9));
  if (!history_legal) return;
  // The picks that took an object away (a failed one changed nothing).
  std::vector<Step> steps;
  for (const DoneStep& d : s.history())
    if (!d.pick_failed) steps.push_back(Step::pick(d.target));
  const std::size_t n_done = steps.size();
  for (std::size_t i = s.plan_position(); i < s.plan().steps.size(); ++i) steps.push_back(s.plan().steps[i]);
  const Evaluation ev = evaluate(s.problem(), steps);
  double done = 0;
  for (std::size_t i = 0; i < n_done; ++i) done += ev.steps[i].duration;
  std::size_t agree = 0;
  for (std::size_t c = 0; c < s.problem().cells.size(); ++c) agree += (ev.reveal_time[c] <= done + 1e-9) == s.seen()[c];
  CHECK(agree == s.problem().cells.size());
}

}  // namespace

TEST_CASE("corrections: a moved or missing object rebuilds what a fresh build of the corrected scene has",
          "[corrections]") {
  const geometry::Scene scene = geometry::load_scene(kTabletop);
  builder::ProblemBuilder b(scene);
  const std::string original = problem_to_json(b.problem());

  // Moved: the fresh build is the scene file's with the object at its new pose.
  const std::size_t before = b.stages_run().size();
  b.set_corrections(geometry::corrections_from_yaml(kMoveBottle1, "camera"));
  const std::string moved = problem_to_json(b.problem());
  CHECK(joined({b.stages_run().begin() + before, b.stages_run().end()}) == "cells views picks problem");
  geometry::Scene fresh = scene;
  object_of(fresh, "bottle1").pose.translation() = geometry::Vec3(0.6, 0.05, 0.85);
  CHECK(moved == problem_to_json(builder::build_problem(fresh)));
  CHECK(moved != original);
  // bottle1 now stands in front of box0: it must go first.
  const Problem& p = b.problem();
  const Object& box0 = p.objects[p.object_index("box0")];
  CHECK(box0.grasps[0].blocked_by == std::vector<int>{p.object_index("bottle1")});

  // Missing: the fresh build is the scene file's with the object deleted.
  b.set_corrections(geometry::corrections_from_yaml(kBox1Missing, "camera"));
  const std::string missing = problem_to_json(b.problem());
  CHECK(b.problem().object_index("box1") < 0);
  CHECK(missing == problem_to_json(builder::build_problem(without(scene, "box1"))));

  // Both at once, with a new container given (the same one: the scene has one).
  b.set_corrections(geometry::corrections_from_yaml(
      R"([{"id": "box1", "missing": true}, {"id": "bottle1", "pose": {"xyz": [0.6, 0.05, 0.85]}, "container": "table"}])",
      "camera"));
  geometry::Scene both = without(scene, "box1");
  object_of(both, "bottle1").pose.translation() = geometry::Vec3(0.6, 0.05, 0.85);
  CHECK(problem_to_json(b.problem()) == problem_to_json(builder::build_problem(both)));

  // None: the scene as it was.
  b.set_corrections({});
  CHECK(problem_to_json(b.problem()) == original);
}

TEST_CASE("corrections: kept through reveals, and of revealed objects too", "[corrections]") {
  const geometry::Scene scene = geometry::load_scene(kFig13);
  builder::ProblemBuilder b(scene);
  REQUIRE(b.hidden_objects().size() == 2);
  b.set_corrections(geometry::corrections_from_yaml(R"([{"id": "a", "missing": true}])", "camera"));
  b.set_revealed({b.hidden_objects()[0]});
  // Fresh: the file without 'a', with h1 not hidden and h2 left out.
  geometry::Scene fresh = without(scene, "a");
  fresh.objects.erase(std::remove_if(fresh.objects.begin(), fresh.objects.end(),
                                     [](const auto& o) { return o.id == "h2"; }),
                      fresh.objects.end());
  object_of(fresh, "h1").hidden = false;
  CHECK(problem_to_json(b.problem()) == problem_to_json(builder::build_problem(fresh)));
  CHECK(b.corrections().size() == 1);
  // The revealed h1 seen again elsewhere on the table (its place in the
  // scene's order kept: after the known objects).
  const std::string before_move = problem_to_json(b.problem());
  b.set_corrections(geometry::corrections_from_yaml(
      R"([{"id": "a", "missing": true}, {"id": "h1", "pose": {"xyz": [0.6, 0.45, 0.8]}}])", "camera"));
  object_of(fresh, "h1").pose.translation() = geometry::Vec3(0.6, 0.45, 0.8);
  CHECK(problem_to_json(b.problem()) == problem_to_json(builder::build_problem(fresh)));
  CHECK(problem_to_json(b.problem()) != before_move);
  CHECK_THROWS_WITH(b.set_corrections(geometry::corrections_from_yaml(R"([{"id": "h2", "missing": true}])", "c")),
                    Contains("object 'h2' is hidden and not revealed"));
}

TEST_CASE("corrections: what cannot be corrected is refused, naming the object and why", "[corrections]") {
  builder::ProblemBuilder b(geometry::load_scene(kTabletop));
  const std::string original = problem_to_json(b.problem());
  auto refused = [&](const std::string& text) {
    b.set_corrections(geometry::corrections_from_yaml(text, "camera"));
  };
  auto moved_to = [](double x, double y, double z) {
    return R"([{"id": "bottle1", "pose": {"xyz": [)" + std::to_string(x) + ", " + std::to_string(y) + ", " +
           std::to_string(z) + "]}}]";
  };
  CHECK_THROWS_WITH(refused(R"([{"id": "mug", "missing": true}])"),
                    Contains("object 'mug' is not an object of the scene"));
  CHECK_THROWS_WITH(refused(R"([{"id": "box1", "missing": true}, {"id": "box1", "missing": true}])"),
                    Contains("object 'box1' is corrected twice"));
  CHECK_THROWS_WITH(refused(R"([{"id": "bottle1", "pose": {"xyz": [0.6, 0.05, 0.85]}, "container": "shelf"}])"),
                    Contains("object 'bottle1'") && Contains("'shelf' is not a container"));
  // Into the table top (its top face is at 0.75 m; the bottle's middle 0.85 stands on it).
  CHECK_THROWS_WITH(refused(moved_to(0.6, 0.05, 0.80)),
                    Contains("moved object 'bottle1'") && Contains("overlaps the static part 'table/top'"));
  // Onto box0.
  CHECK_THROWS_WITH(refused(moved_to(0.45, 0.22, 0.85)),
                    Contains("moved object 'bottle1'") && Contains("overlaps the object 'box0'"));
  // On the floor, clear of the table: the kept key-places never planned around it.
  CHECK_THROWS_WITH(refused(moved_to(3.0, 3.0, 0.1)),
                    Contains("moved object 'bottle1'") && Contains("outside every static's footprint"));
  // Bad poses: from the file format and from C++.
  CHECK_THROWS_WITH(refused(R"([{"id": "bottle1", "pose": {"xyz": [0.6, 0.05, 0.85], "quat": [2, 0, 0, 0]}}])"),
                    Contains("camera:1") && Contains("object 'bottle1': expected a unit quaternion"));
  CHECK_THROWS_WITH(refused(R"([{"id": "bottle1", "pose": {"xyz": [.nan, 0.05, 0.85]}}])"),
                    Contains("object 'bottle1': its pose is not finite"));
  CHECK_THROWS_WITH(refused(R"([{"id": "bottle1"}])"), Contains("object 'bottle1': give its pose"));
  CHECK_THROWS_WITH(refused(R"([{"id": "bottle1", "missing": true, "pose": {"xyz": [0, 0, 0]}}])"),
                    Contains("object 'bottle1' is missing: give no pose"));
  geometry::ObjectCorrection sheared{"bottle1", false, geometry::Pose::Identity(), ""};
  sheared.pose.translation() = geometry::Vec3(0.6, 0.05, 0.85);
  sheared.pose.linear()(0, 1) = 0.3;
  CHECK_THROWS_WITH(b.set_corrections({sheared}), Contains("object 'bottle1': its pose is not a rigid motion"));
  // Nothing changed.
  CHECK(b.corrections().empty());
  CHECK(problem_to_json(b.problem()) == original);
}

TEST_CASE("corrections: the session takes them, replans the residual problem optimally, and refuses a picked "
          "object",
          "[corrections]") {
  const geometry::Scene scene = geometry::load_scene(kTabletop);
  builder::ProblemBuilder b(scene);
  SessionOptions o;
  o.planner = "connected-components";
  SearchSession s(b.problem(), o);
  // Two picks as planned (the first plan's).
  std::vector<std::string> picked;
  for (int i = 0; i < 2; ++i) {
    picked.push_back(s.next_step().target_id);
    s.observe({});
  }
  INFO("picked " << joined(picked));
  // A picked object cannot be corrected: it is in the robot's hands or put down.
  const std::string before = s.to_json();
  CHECK_THROWS_WITH(apply_corrections(s, b, R"([{"id": ")" + picked[0] + R"(", "missing": true}])"),
                    Contains("object '" + picked[0] + "' was picked by the search already"));
  CHECK(s.to_json() == before);
  CHECK(b.corrections().empty());
  // An error of the builder leaves both as they were too.
  CHECK_THROWS_WITH(apply_corrections(s, b, R"([{"id": "mug", "missing": true}])"), Contains("'mug'"));
  CHECK(s.to_json() == before);

  // The camera sees an object still standing elsewhere than the map had
  // it: in front of box2 (not picked yet), at the table's left front.
  std::string mover;
  for (const char* id : {"bottle1", "bottle2", "bottle0"})
    if (std::find(picked.begin(), picked.end(), id) == picked.end()) mover = id;
  REQUIRE(!mover.empty());
  REQUIRE(std::find(picked.begin(), picked.end(), "box2") == picked.end());
  INFO("moved " << mover);
  apply_corrections(s, b, R"([{"id": ")" + mover + R"(", "pose": {"xyz": [0.17, 0.15, 0.85]}}])");
  geometry::Scene fresh = scene;
  object_of(fresh, mover).pose.translation() = geometry::Vec3(0.17, 0.15, 0.85);
  CHECK(problem_to_json(s.problem()) == problem_to_json(builder::build_problem(fresh)));
  CHECK(s.corrected_objects().find("\"" + mover + "\"") != std::string::npos);
  const Problem& p = s.problem();
  CHECK(p.objects[p.object_index("box2")].grasps[0].blocked_by.size() == 2);  // box0 (gone) and the mover
  check_replan(s);

  // The next pick fails: the object is not there at all.
  const Action a = s.next_step();
  REQUIRE(a.kind == Action::Kind::pick);
  Observation failed;
  failed.pick_failed = true;
  s.observe(failed);
  apply_corrections(s, b, R"([{"id": ")" + a.target_id + R"(", "missing": true}])");
  CHECK(s.problem().object_index(a.target_id) < 0);
  // The failed pick stays in the history, by id; the earlier correction is kept.
  CHECK(s.history().back().target == -1);
  CHECK(s.history().back().gone_id == a.target_id);
  CHECK(s.corrected_objects().find("\"" + mover + "\"") != std::string::npos);
  geometry::Scene fresh2 = without(fresh, a.target_id);
  CHECK(problem_to_json(s.problem()) == problem_to_json(builder::build_problem(fresh2)));
  check_replan(s);
  // The rest of the search never names it.
  while (true) {
    const Action next = s.next_step();
    if (next.kind == Action::Kind::done) break;
    CHECK(next.target_id != a.target_id);
    s.observe({});
  }
  CHECK(s.finished());
}

TEST_CASE("corrections: replanning after a move beats going on with the old plan, which stays legal",
          "[corrections]") {
  // bottle1 found at the table's front right, after the first plan's two
  // picks: the old plan's rest can still be done, but is far from optimal.
  std::vector<double> expected;
  for (const bool replan : {true, false}) {
    INFO("replan " << replan);
    builder::ProblemBuilder b(geometry::load_scene(kTabletop));
    SessionOptions o;
    o.planner = "connected-components";
    o.replan = replan;
    SearchSession s(b.problem(), o);
    for (int i = 0; i < 2; ++i) {
      CHECK(s.next_step().target_id != "bottle1");
      s.observe({});
    }
    apply_corrections(s, b, R"([{"id": "bottle1", "pose": {"xyz": [0.9, 0.05, 0.85]}}])");
    CHECK(s.replan_pending() == replan);
    const Residual res = s.residual();
    s.next_step();
    expected.push_back(evaluate(res.problem, rest_in(s, res.problem)).expected_time);
    if (replan) CHECK(rel_equal(expected.back(), exact_optimum(res.problem), 1e-9));
  }
  CHECK(expected[1] > expected[0] * 1.2);
}

TEST_CASE("corrections: a moved object that would have blocked a pick done already", "[corrections]") {
  // The map was wrong, or the object was moved during the search: either
  // way the picked object is gone and the search goes on from there.
  builder::ProblemBuilder b(geometry::load_scene(kTabletop));
  SessionOptions o;
  o.planner = "connected-components";
  SearchSession s(b.problem(), o);
  std::vector<std::string> picked;
  while (std::find(picked.begin(), picked.end(), "box0") == picked.end()) {
    picked.push_back(s.next_step().target_id);
    s.observe({});
  }
  std::string mover;
  for (const char* id : {"bottle1", "bottle2", "bottle0"})
    if (std::find(picked.begin(), picked.end(), id) == picked.end()) mover = id;
  REQUIRE(!mover.empty());
  apply_corrections(s, b, R"([{"id": ")" + mover + R"(", "pose": {"xyz": [0.6, 0.05, 0.85]}}])");
  const Problem& p = s.problem();
  CHECK(p.objects[p.object_index("box0")].grasps[0].blocked_by == std::vector<int>{p.object_index(mover)});
  CHECK(s.removed()[p.object_index("box0")]);
  check_replan(s, false);
}

TEST_CASE("corrections: the same problem again does not replan", "[corrections]") {
  builder::ProblemBuilder b(geometry::load_scene(kTabletop));
  SessionOptions o;
  o.planner = "connected-components";
  SearchSession s(b.problem(), o);
  s.next_step();
  s.observe({});
  s.update_problem(b.problem());
  CHECK(!s.replan_pending());
  apply_corrections(s, b, kBox1Missing);
  CHECK(s.replan_pending());
}

TEST_CASE("corrections: a session saved after them keeps them and loads rebuilt", "[corrections]") {
  const geometry::Scene scene = geometry::load_scene(kTabletop);
  builder::ProblemBuilder b(scene);
  SessionOptions o;
  o.planner = "connected-components";
  SearchSession s(b.problem(), o);
  const Action first = s.next_step();
  Observation failed;
  failed.pick_failed = true;
  s.observe(failed);
  // Not there (the failed pick stays in the history by id), and one moved.
  std::string mover = first.target_id == "bottle1" ? "bottle2" : "bottle1";
  apply_corrections(s, b, R"([{"id": ")" + first.target_id + R"(", "missing": true}])");
  apply_corrections(s, b, R"([{"id": ")" + mover + R"(", "pose": {"xyz": [0.6, 0.05, 0.85]}}])");
  s.next_step();
  const std::string tmp = (std::filesystem::temp_directory_path() / "objsearch-test-corrections.json").string();
  s.save(tmp);
  const std::string saved = SearchSession::saved_corrected_objects(tmp);
  CHECK(saved == s.corrected_objects());
  CHECK(saved.find("\"missing\":true") != std::string::npos);
  // A restart: a new builder of the scene with the file's corrections.
  builder::ProblemBuilder restarted(scene);
  restore_corrections(restarted, tmp);
  CHECK(restarted.corrections().size() == 2);
  const SearchSession back = SearchSession::load(restarted.problem(), tmp);
  CHECK(back.to_json() == s.to_json());
  CHECK(back.history().front().gone_id == first.target_id);
  // Only a failed pick may name an object the problem no longer has.
  nlohmann::json edited = nlohmann::json::parse(s.to_json());
  edited["history"][0]["pick_failed"] = false;
  CHECK_THROWS_WITH(SearchSession::from_json(restarted.problem(), edited.dump(), {}, "edited"),
                    Contains("edited: history[0].target") && Contains("only a failed pick may"));
  // Without them the problem is not the one saved.
  CHECK_THROWS_WITH(SearchSession::load(builder::ProblemBuilder(scene).problem(), tmp), Contains("fingerprint"));
  std::remove(tmp.c_str());
}

TEST_CASE("corrections: with a robot, the rebuild reuses what it can and equals a fresh build",
          "[corrections][corrections_robot]") {
  // The tabletop with the default robot: its one key-place does not depend
  // on the objects, so a fresh build is the reference here too.
  const geometry::Scene scene = geometry::load_scene(kTabletop);
  builder::BuildOptions options;
  options.robot = std::make_shared<const robot::RobotModel>(robot::RobotModel::default_robot());
  RunContext ctx;
  ctx.threads = 2;
  builder::ProblemBuilder b(scene, options, ctx);
  b.problem();
  const std::size_t n = scene.objects.size();
  // Moved: only its own pick is planned again (its pose is in the cache's key).
  b.set_corrections(geometry::corrections_from_yaml(kMoveBottle1, "camera"));
  geometry::Scene moved = scene;
  object_of(moved, "bottle1").pose.translation() = geometry::Vec3(0.6, 0.05, 0.85);
  CHECK(problem_to_json(b.problem()) == problem_to_json(builder::build_problem(moved, options, ctx)));
  CHECK(b.report().pick_queries_planned == 1);
  CHECK(b.report().pick_queries_reused == n - 1);
  // Missing box0 (scene index 1): the objects after it move up one index,
  // and their seeds with it, so they are planned again as a fresh build
  // plans them; bottle0, before it, is reused.
  b.set_corrections(geometry::corrections_from_yaml(R"([{"id": "box0", "missing": true}])", "camera"));
  CHECK(problem_to_json(b.problem()) == problem_to_json(builder::build_problem(without(scene, "box0"), options, ctx)));
  CHECK(b.report().pick_queries_reused == 1);
}

// The simulator's world differs from the map (docs/execution.md, "The
// simulator"): bottle1 stands at the table's back left (its mapped place,
// back right, is in view from the start, its new one is not), box1 is not
// there at all.
namespace {

const std::string kWorld =
    R"([{"id": "bottle1", "pose": {"xyz": [0.3, 0.5, 0.85]}}, {"id": "box1", "missing": true}])";

/// The scene with these corrections made by hand: what a fresh build of them is.
geometry::Scene applied(geometry::Scene s, const std::vector<geometry::ObjectCorrection>& corrections) {
  for (const geometry::ObjectCorrection& c : corrections) {
    if (c.missing) s = without(s, c.id);
    else object_of(s, c.id).pose = c.pose;
  }
  return s;
}

/// Is scene object `id` entirely in view from the problem's start with nothing in front (a fresh build)?
bool in_plain_view_at_start(const geometry::Scene& s, const std::string& id) {
  builder::ProblemBuilder b(s);
  const int start = b.problem().start;
  int index = -1;
  for (std::size_t i = 0; i < b.scene().objects.size(); ++i)
    if (b.scene().objects[i].id == id) index = static_cast<int>(i);
  REQUIRE(index >= 0);
  for (const builder::ObjectView& v : b.object_views(index))
    if (v.keyplace == start && v.occluders.empty()) return true;
  return false;
}

}  // namespace

TEST_CASE("the simulator's world: the truth and the robot's problems are fresh builds of what they describe",
          "[corrections]") {
  const geometry::Scene scene = geometry::load_scene(kTabletop);
  const auto world = geometry::corrections_from_yaml(kWorld, "world");
  HiddenWorld w(scene, {}, {}, world);
  CHECK(problem_to_json(w.truth()) == problem_to_json(builder::build_problem(applied(scene, world))));
  // From the start the camera sees bottle1's mapped place (with box1 gone)
  // but not bottle1 where it is: it reports bottle1 missing, nothing of box1.
  REQUIRE(in_plain_view_at_start(without(scene, "box1"), "bottle1"));
  REQUIRE_FALSE(in_plain_view_at_start(applied(scene, world), "bottle1"));
  const std::vector<geometry::ObjectCorrection> first = start_corrections(w);
  REQUIRE(first.size() == 1);
  CHECK(first[0].id == "bottle1");
  CHECK(first[0].missing);
  CHECK(problem_to_json(start_problem(w)) == problem_to_json(builder::build_problem(without(scene, "bottle1"))));
  CHECK(problem_to_json(w.known({}, world)) == problem_to_json(w.truth()));
  CHECK(problem_to_json(w.known({})) == problem_to_json(builder::build_problem(scene)));

  // What the world may not say, naming the entry.
  CHECK_THROWS_WITH(HiddenWorld(geometry::load_scene(kFig13), {}, {},
                                geometry::corrections_from_yaml(R"([{"id": "h1", "missing": true}])", "w")),
                    Contains("world[0]: object 'h1' is hidden: the world corrects the map"));
  CHECK_THROWS_WITH(HiddenWorld(scene, {}, {}, geometry::corrections_from_yaml(R"([{"id": "mug", "missing": true}])", "w")),
                    Contains("'mug'"));
}

TEST_CASE("the simulator's world: every search finds the target; at each correction the problem, the cells seen "
          "and the replan checked",
          "[corrections]") {
  const geometry::Scene scene = geometry::load_scene(kTabletop);
  HiddenWorld w(scene, {}, {}, geometry::corrections_from_yaml(kWorld, "world"));
  const Problem& start = start_problem(w);
  const Plan first = objsearch::plan(start, "connected-components");
  SessionOptions o;
  o.planner = "connected-components";
  // Every cell of the world once: a search that counted a cell seen which
  // the world still hides would end without the target.
  int cell = -1, moved = 0, missing = 0;
  double last = -1;
  for (int c = 0; c < static_cast<int>(w.truth().cells.size()); ++c) {
    const HiddenSearch r = simulate_hidden_search(w, first, c, o);
    INFO("cell " << c);
    CHECK(r.found);
    CHECK(r.pick_failures == 0);  // each mapped place is seen empty before its pick
    for (const Reveal& v : r.reveals) {
      moved += static_cast<int>(v.moved.size());
      missing += static_cast<int>(v.missing.size());
      CHECK(v.objects.empty());
    }
    if (r.time_to_find > last) last = r.time_to_find, cell = c;
  }
  CHECK(moved > 0);
  CHECK(missing > 0);

  // The search of the cell found last, driven here: at each of the
  // simulator's corrections the camera does show it (HiddenWorld::sight),
  // the session's problem is a fresh build of the map so corrected, and
  // the cells it counts as seen and its new plan are checked (check_replan:
  // evaluate() on the corrected problem, the exact planner).
  const HiddenSearch r = simulate_hidden_search(w, first, cell, o);
  REQUIRE(!r.reveals.empty());
  std::vector<geometry::ObjectCorrection> reports = start_corrections(w);
  auto report = [&](const geometry::ObjectCorrection& c) {
    auto same = std::find_if(reports.begin(), reports.end(), [&](const auto& x) { return x.id == c.id; });
    if (same != reports.end()) *same = c;
    else reports.push_back(c);
  };
  auto entry = [&](const std::string& id) {
    for (std::size_t c = 0; c < w.world().size(); ++c)
      if (w.world()[c].id == id) return c;
    FAIL("no world entry " << id);
    return std::size_t{0};
  };
  SearchSession s(start, first, o);
  std::vector<std::string> gone;
  std::size_t event = 0;
  while (true) {
    const Action a = s.next_step();
    if (a.kind == Action::Kind::done) break;
    REQUIRE(a.kind == Action::Kind::pick);  // one key-place
    gone.push_back(a.target_id);
    Observation obs;
    obs.target_found = w.target_seen(cell, s.keyplace(), gone);
    s.observe(obs);
    if (s.finished()) break;
    if (event == r.reveals.size() || r.reveals[event].step != static_cast<int>(s.history().size())) continue;
    const Reveal& v = r.reveals[event++];
    INFO("correction after step " << v.step);
    for (const std::string& id : v.moved) {
      CHECK(w.sight(entry(id), s.keyplace(), gone) == HiddenWorld::kSeen);
      report(w.world()[entry(id)]);
    }
    for (const std::string& id : v.missing) {
      CHECK(w.sight(entry(id), s.keyplace(), gone) != HiddenWorld::kNothing);
      geometry::ObjectCorrection m;
      m.id = id;
      m.missing = true;
      report(m);
    }
    s.update_problem(w.known({}, reports));
    CHECK(problem_to_json(s.problem()) == problem_to_json(builder::build_problem(applied(scene, reports))));
    check_replan(s);
  }
  CHECK(event == r.reveals.size());
  CHECK(s.found());
  CHECK(rel_equal(s.elapsed(), r.time_to_find, 1e-12));
}

TEST_CASE("the simulator's world: all of it in view from the start, the simulated mean is the plan's expected time",
          "[corrections]") {
  // bottle1 at the table's front: in view from the start, so the first
  // plan is planned on the world itself and never changes; the prior's
  // mean of the time to find over every cell is its expected time.
  const geometry::Scene scene = geometry::load_scene(kTabletop);
  HiddenWorld w(scene, {}, {}, geometry::corrections_from_yaml(kMoveBottle1, "world"));
  const Problem& start = start_problem(w);
  REQUIRE(start_corrections(w).size() == 1);
  REQUIRE(problem_to_json(start) == problem_to_json(w.truth()));
  const Plan first = objsearch::plan(start, "connected-components");
  SessionOptions o;
  o.planner = "connected-components";
  double weighted = 0, total = 0;
  for (int c = 0; c < static_cast<int>(w.truth().cells.size()); ++c) {
    const HiddenSearch r = simulate_hidden_search(w, first, c, o);
    CHECK(r.found);
    CHECK(r.reveals.empty());
    weighted += w.truth().cells[c].weight * r.time_to_find;
    total += w.truth().cells[c].weight;
  }
  CHECK(rel_equal(weighted / total, first.expected_time, 1e-9));
}

TEST_CASE("the simulator's world: an object seen where the map has another, and a pick that finds nothing",
          "[corrections]") {
  SessionOptions o;
  o.planner = "connected-components";
  {
    // bottle1 stands where the map has box1, which is not there: box1's
    // place is never seen empty, and bottle1 seen there says box1 is gone.
    geometry::Scene scene = geometry::load_scene(kTabletop);
    const geometry::Vec3 at = object_of(scene, "box1").pose.translation();
    HiddenWorld w(scene, {}, {},
                  geometry::corrections_from_yaml(R"([{"id": "box1", "missing": true}, {"id": "bottle1", "pose": {"xyz": [)" +
                                                      std::to_string(at.x()) + ", " + std::to_string(at.y()) + R"(, 0.85]}}])",
                                                  "world"));
    CHECK(w.displaces(0).empty());
    CHECK(w.displaces(1) == std::vector<std::size_t>{0});
    const Plan first = objsearch::plan(start_problem(w), "connected-components");
    for (int c = 0; c < static_cast<int>(w.truth().cells.size()); ++c) {
      const HiddenSearch r = simulate_hidden_search(w, first, c, o);
      INFO("cell " << c);
      CHECK(r.found);
      for (const Reveal& v : r.reveals)  // never one without the other
        CHECK((std::count(v.moved.begin(), v.moved.end(), "bottle1") ==
               std::count(v.missing.begin(), v.missing.end(), "box1")));
    }
  }
  {
    // chips_can0 at the shelf's back is never entirely in view: the robot
    // learns that it is not there when a pick of it closes on nothing.
    HiddenWorld w(geometry::load_scene(std::string(OBJSEARCH_DATA_DIR) + "/scenes/shelf.yaml"), {}, {},
                  geometry::corrections_from_yaml(R"([{"id": "chips_can0", "missing": true}])", "world"));
    REQUIRE(start_corrections(w).empty());
    const Plan first = objsearch::plan(start_problem(w), "connected-components");
    int failed = 0;
    for (int c = 0; c < static_cast<int>(w.truth().cells.size()); ++c) {
      const HiddenSearch r = simulate_hidden_search(w, first, c, o);
      INFO("cell " << c);
      CHECK(r.found);
      CHECK(r.pick_failures <= 1);
      failed += r.pick_failures;
      // A failed pick is chips_can0's, reported missing right after it.
      int reported = 0;
      for (const Reveal& v : r.reveals) reported += static_cast<int>(std::count(v.missing.begin(), v.missing.end(), "chips_can0"));
      CHECK(reported == r.pick_failures);
    }
    CHECK(failed > 0);
  }
}
