// Hidden objects (Dogar et al. Sec. 9, docs/execution.md): the scene format,
// the builder's reveal, the session's problem update, and Fig. 13 from a 3D
// scene, checked against fresh builds, evaluate() and the exact planner.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/geometry/scene_io.hpp"
#include "objsearch/objsearch.hpp"
#include "objsearch/problem/json.hpp"
#include "objsearch/robot/robot_model.hpp"
#include "objsearch/session/hidden_simulate.hpp"
#include "plan_checks.hpp"

using namespace objsearch;
using namespace objsearch::session;
using Catch::Matchers::Contains;
using objsearch::testing::exact_optimum;
using objsearch::testing::joined;
using objsearch::testing::rel_equal;

namespace {

const std::string kFig13 = std::string(OBJSEARCH_DATA_DIR) + "/scenes/hidden-fig13.yaml";

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

/// The plan of `ids` (object ids, one key-place) on `p`, evaluated.
double expected_time_of(const Problem& p, const std::vector<std::string>& ids) {
  std::vector<Step> steps;
  for (const auto& id : ids) {
    REQUIRE(p.object_index(id) >= 0);
    steps.push_back(Step::pick(p.object_index(id)));
  }
  return evaluate(p, steps).expected_time;
}

}  // namespace

TEST_CASE("hidden objects: the scene format", "[hidden]") {
  const geometry::Scene s = geometry::load_scene(kFig13);
  std::vector<std::string> hidden;
  for (const auto& o : s.objects)
    if (o.hidden) hidden.push_back(o.id);
  CHECK(joined(hidden) == "h1 h2");
  const geometry::Scene back = geometry::scene_from_yaml(geometry::scene_to_yaml(s), "back.yaml");
  REQUIRE(back.objects.size() == s.objects.size());
  for (std::size_t i = 0; i < s.objects.size(); ++i) CHECK(back.objects[i].hidden == s.objects[i].hidden);

  // One hidden object larger than the target along one axis is refused with
  // the file, line, object and both sizes.
  const std::string text = read_text(kFig13);
  const std::string big = replace_once(text, "shape: {box: [0.05, 0.05, 0.1]}\n    pose: {xyz: [0.72",
                                       "shape: {box: [0.05, 0.07, 0.1]}\n    pose: {xyz: [0.72");
  CHECK_THROWS_WITH(geometry::scene_from_yaml(big, "big.yaml"),
                    Contains("big.yaml:38: objects[4].hidden: object 'h1' is hidden but not smaller than the target") &&
                        Contains("0.05 x 0.07 x 0.1 m") && Contains("0.06 x 0.06 x 0.12 m"));
  // The same object, not hidden, is any size.
  CHECK_NOTHROW(geometry::scene_from_yaml(replace_once(big, "hidden: true\n  - id: \"h2\"", "hidden: false\n  - id: \"h2\""),
                                          "big.yaml"));
  CHECK_THROWS_WITH(geometry::scene_from_yaml(replace_once(text, "hidden: true", "hidden: yes"), "yes.yaml"),
                    Contains("yes.yaml:38: objects[4].hidden: expected true or false"));
  // A prior that leans on a hidden object is refused.
  CHECK_THROWS_WITH(geometry::scene_from_yaml(text + "prior_bumps: [{object: h1}]\n", "bump.yaml"),
                    Contains("prior_bumps[0].object: 'h1' is hidden"));
}

TEST_CASE("hidden objects: the builder sets them aside and a reveal rebuilds only what reads the objects",
          "[hidden]") {
  const geometry::Scene s = geometry::load_scene(kFig13);
  builder::ProblemBuilder b(s);
  REQUIRE(b.hidden_objects().size() == 2);
  const std::string known = problem_to_json(b.problem());
  // Independent: a fresh build of the scene without the hidden objects.
  geometry::Scene without = s;
  without.objects.erase(std::remove_if(without.objects.begin(), without.objects.end(),
                                       [](const geometry::MovableObject& o) { return o.hidden; }),
                        without.objects.end());
  CHECK(known == problem_to_json(builder::build_problem(without)));

  for (std::size_t h = 0; h <= 2; ++h) {
    INFO("revealed: " << h);
    const std::vector<geometry::MovableObject> revealed(b.hidden_objects().begin(), b.hidden_objects().begin() + h);
    const std::size_t before = b.stages_run().size();
    b.set_revealed(revealed);
    const std::string got = problem_to_json(b.problem());
    const std::vector<std::string> stages(b.stages_run().begin() + before, b.stages_run().end());
    CHECK(joined(stages) == "cells views picks problem");  // key-places and base motions kept
    // Independent: a fresh build of the scene with those objects not hidden.
    geometry::Scene plain = without;
    for (const auto& o : revealed) plain.objects.push_back(o), plain.objects.back().hidden = false;
    CHECK(got == problem_to_json(builder::build_problem(plain)));
  }
  CHECK(b.problem().object_index("h1") >= 0);
  // A revealed object must fit in the target too.
  geometry::MovableObject big = b.hidden_objects()[0];
  big.id = "big";
  big.shape = geometry::Shape::box(geometry::Vec3(0.2, 0.05, 0.05));
  CHECK_THROWS_WITH(b.set_revealed({big}), Contains("object 'big' is hidden but not smaller than the target"));
  // One on the floor, beside every static: the kept key-places and base
  // motions never planned around it.
  geometry::MovableObject on_floor = b.hidden_objects()[0];
  on_floor.id = "on_floor";
  geometry::Aabb room;
  for (const auto& st : s.statics) room.extend(geometry::transformed_bounds(st.shape.local_bounds(), st.pose));
  on_floor.pose.translation() = geometry::Vec3(room.hi.x() + 1.0, room.hi.y() + 1.0, 0.05);
  CHECK_THROWS_WITH(b.set_revealed({on_floor}), Contains("revealed object 0 ('on_floor')") &&
                                                    Contains("outside every static's footprint"));
}

TEST_CASE("hidden objects: with a robot, a reveal replans only the new objects' picks and equals a fresh build",
          "[hidden][hidden_robot]") {
  // Dogar's tabletop with the default robot and two small boxes a robot
  // might find: h1 right in front of box0 (box0's motions, kept from the
  // first build, now meet it: box0 must wait), h2 behind box1 (its own pick
  // waits on the objects in front; it hides cells behind it).
  geometry::Scene s = geometry::load_scene(std::string(OBJSEARCH_DATA_DIR) + "/scenes/tabletop.yaml");
  const std::size_t visible = s.objects.size();
  for (const auto& [id, x, y] : {std::tuple<const char*, double, double>{"h1", 0.45, 0.10}, {"h2", 0.53, 0.45}}) {
    geometry::MovableObject o;
    o.id = id;
    o.shape = geometry::Shape::box(geometry::Vec3(0.04, 0.04, 0.08));
    o.pose.translation() = geometry::Vec3(x, y, 0.79);
    o.container = "table";
    o.hidden = true;
    s.objects.push_back(o);
  }
  builder::BuildOptions options;
  options.robot = std::make_shared<const robot::RobotModel>(robot::RobotModel::default_robot());
  RunContext ctx;
  ctx.threads = 2;
  builder::ProblemBuilder b(s, options, ctx);
  geometry::Scene without = s;
  without.objects.resize(visible);
  CHECK(problem_to_json(b.problem()) == problem_to_json(builder::build_problem(without, options, ctx)));
  const std::size_t first_planned = b.report().pick_queries_planned;
  CHECK(first_planned >= visible);
  CHECK(b.report().pick_queries_reused == 0);

  // Two then one: the second reveal's set is a subset, so it plans nothing.
  for (const std::size_t h : {std::size_t{1}, std::size_t{2}, std::size_t{1}}) {
    INFO("revealed: " << h);
    const std::vector<geometry::MovableObject> revealed(b.hidden_objects().begin(), b.hidden_objects().begin() + h);
    const std::size_t before = b.stages_run().size();
    b.set_revealed(revealed);
    const std::string got = problem_to_json(b.problem());
    const std::vector<std::string> stages(b.stages_run().begin() + before, b.stages_run().end());
    CHECK(joined(stages) == "cells views picks problem");
    // Independent: a fresh build of the scene with those objects not hidden.
    geometry::Scene plain = without;
    for (const auto& o : revealed) plain.objects.push_back(o), plain.objects.back().hidden = false;
    builder::BuildReport fresh_report;
    const std::string fresh = problem_to_json(builder::build_problem(plain, options, ctx, &fresh_report));
    CHECK(got == fresh);
    // h1 is in box0's way out (so the check above covers a kept motion
    // swept against a new object).
    const Problem& rebuilt = b.problem();
    const int box0 = rebuilt.object_index("box0"), h1 = rebuilt.object_index("h1");
    REQUIRE(box0 >= 0);
    REQUIRE(h1 >= 0);
    for (const Grasp& g : rebuilt.objects[box0].grasps)
      CHECK(std::count(g.blocked_by.begin(), g.blocked_by.end(), h1) == 1);
    // The known objects' motions come from the first build; a fresh build
    // plans every object (the table has one key-place: one query each).
    CHECK(fresh_report.pick_queries_planned == visible + h);
    CHECK(b.report().pick_queries_reused >= visible);
    CHECK(b.report().pick_queries_planned + b.report().pick_queries_reused == fresh_report.pick_queries_planned +
                                                                                  fresh_report.pick_queries_reused);
  }
  // The last reveal (h1 again) reused everything.
  CHECK(b.report().pick_queries_planned == 0);
}

TEST_CASE("hidden objects: a session saved after a reveal keeps the revealed objects and loads rebuilt", "[hidden]") {
  // The robot's map: Fig. 13 without h1 and h2; the camera reports h1 as a
  // scene-format entry (its pose as in the file).
  geometry::Scene map = geometry::load_scene(kFig13);
  map.objects.erase(std::remove_if(map.objects.begin(), map.objects.end(),
                                   [](const geometry::MovableObject& o) { return o.hidden; }),
                    map.objects.end());
  const std::string seen =
      R"([{"id": "h1", "shape": {"box": [0.05, 0.05, 0.1]}, "pose": {"xyz": [0.72, 0.45, 0.8]}, "container": "table"}])";
  const std::vector<geometry::MovableObject> h1 = geometry::objects_from_yaml(seen, "camera");
  REQUIRE(h1.size() == 1);
  CHECK(h1[0].id == "h1");
  CHECK(h1[0].pose.translation().isApprox(geometry::Vec3(0.72, 0.45, 0.8)));
  CHECK_THROWS_WITH(geometry::objects_from_yaml(R"([{"id": "x"}])", "camera"),
                    Contains("camera:1: objects[0]") && Contains("shape"));

  builder::ProblemBuilder b(map);
  SessionOptions o;
  o.planner = "connected-components";
  SearchSession s(b.problem(), o);
  for (int i = 0; i < 2; ++i) {
    s.next_step();
    s.observe({});
  }
  b.set_revealed(h1);
  s.update_problem(b.problem());
  s.set_revealed_objects(seen);
  s.next_step();
  const std::string tmp = (std::filesystem::temp_directory_path() / "objsearch-test-hidden-session.json").string();
  s.save(tmp);
  // A restart: the file names the objects; a new builder of the map with
  // them gives the problem the file was saved for.
  const std::string again = SearchSession::saved_revealed_objects(tmp);
  CHECK(again == s.revealed_objects());  // compact JSON of the same list
  CHECK(again.find("\"h1\"") != std::string::npos);
  builder::ProblemBuilder restarted(map);
  restarted.set_revealed(geometry::objects_from_yaml(again, tmp));
  const SearchSession back = SearchSession::load(restarted.problem(), tmp);
  CHECK(back.to_json() == s.to_json());
  CHECK(back.revealed_objects() == s.revealed_objects());
  // Without the objects, the problem is not the one saved.
  CHECK_THROWS_WITH(SearchSession::load(builder::ProblemBuilder(map).problem(), tmp), Contains("fingerprint"));
  CHECK_THROWS_WITH(s.set_revealed_objects(R"({"id": "h1"})"), Contains("must be a list"));
  std::remove(tmp.c_str());
}

std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST_CASE("hidden objects: Fig. 13 from a 3D scene, each replan checked against the exact planner", "[hidden]") {
  HiddenWorld w(geometry::load_scene(kFig13));
  REQUIRE(w.hidden() == 2);
  const std::vector<bool> none(2, false);
  REQUIRE(w.revealed_at_start() == none);
  const Problem& start = start_problem(w);
  CHECK(start.objects.size() == 4);
  const Plan first = objsearch::plan(start, "connected-components");
  CHECK(rel_equal(first.expected_time, exact_optimum(start), 1e-9));
  SessionOptions o;
  o.planner = "connected-components";
  // The target where it is found last, so that every reveal happens.
  int cell = -1;
  double last = -1;
  for (int c = 0; c < static_cast<int>(w.truth().cells.size()); ++c) {
    const double t = simulate_hidden_search(w, first, c, o).time_to_find;
    if (t > last) last = t, cell = c;
  }
  const HiddenSearch r = simulate_hidden_search(w, first, cell, o);
  std::printf("Fig. 13 (%s, target in truth cell %d): first plan %s\n", kFig13.c_str(), cell, joined(r.first_plan).c_str());
  for (const Reveal& v : r.reveals)
    std::printf("  after step %d revealed %s: plan was %s, replanned %s\n", v.step, joined(v.objects).c_str(),
                joined(v.plan_before).c_str(), joined(v.plan_after).c_str());
  REQUIRE(r.reveals.size() == 2);
  CHECK(r.found);
  // As in the paper: the first reveal after two actions, the next after one more.
  CHECK(r.reveals[0].step == 2);
  CHECK(r.reveals[1].step == 3);

  // The same search driven here, step by step, with the world's perception;
  // at each reveal the session's new plan against the exact planner on the
  // residual problem of what it now knows, and the cells it counts as seen
  // against evaluate() of the steps done on the rebuilt problem.
  SearchSession s(w.known(none), first, o);
  std::vector<bool> revealed = none;
  std::size_t reveal = 0;
  std::vector<std::string> gone;
  while (true) {
    const Action a = s.next_step();
    if (a.kind == Action::Kind::done) break;
    if (a.kind == Action::Kind::pick) gone.push_back(a.target_id);
    Observation obs;
    obs.target_found = w.target_seen(cell, s.keyplace(), gone);
    s.observe(obs);
    if (s.finished()) break;
    std::vector<std::string> newly;
    for (std::size_t h = 0; h < w.hidden(); ++h)
      if (!revealed[h] && w.visible(h, s.keyplace(), gone)) revealed[h] = true, newly.push_back(w.hidden_id(h));
    if (newly.empty()) continue;
    INFO("reveal " << reveal);
    REQUIRE(reveal < r.reveals.size());
    const Reveal& v = r.reveals[reveal++];
    CHECK(v.objects == newly);
    CHECK(v.step == static_cast<int>(s.history().size()));
    s.update_problem(w.known(revealed));
    const Residual res = s.residual();
    s.next_step();  // the replan (the step stays pending: the loop's next_step returns it again)
    std::vector<std::string> rest;
    for (std::size_t i = s.plan_position(); i < s.plan().steps.size(); ++i)
      rest.push_back(s.problem().objects[s.plan().steps[i].target].id);
    CHECK(rest == v.plan_after);
    const double optimum = exact_optimum(res.problem);
    CHECK(rel_equal(expected_time_of(res.problem, rest), optimum, 1e-9));
    // Going on with the old plan, the new object after it:
    const double appended = expected_time_of(res.problem, v.plan_before + v.objects);
    if (reveal == 1) {  // as good: the new object is simply appended
      CHECK(rest == v.plan_before + v.objects);
      CHECK(rel_equal(appended, optimum, 1e-9));
    } else {  // worse: the order changes
      CHECK(rest != v.plan_before + v.objects);
      CHECK(appended > optimum * (1 + 1e-6));
    }
    // Seen: the cells of the rebuilt problem whose reveal time, for the steps
    // done and then the new plan, is within the steps done.
    std::vector<Step> steps;
    double done = 0;
    for (const DoneStep& d : s.history()) {
      steps.push_back(Step::pick(d.target));
      done += d.duration;
    }
    for (std::size_t i = s.plan_position(); i < s.plan().steps.size(); ++i) steps.push_back(s.plan().steps[i]);
    const Evaluation ev = evaluate(s.problem(), steps);
    std::size_t agree = 0;
    for (std::size_t c = 0; c < s.problem().cells.size(); ++c) agree += (ev.reveal_time[c] <= done + 1e-9) == s.seen()[c];
    CHECK(agree == s.problem().cells.size());
  }
  CHECK(reveal == 2);
  CHECK(s.found());
  CHECK(s.elapsed() == Approx(r.time_to_find).epsilon(1e-12));
}

TEST_CASE("hidden objects: Fig. 13 explored", "[.explore]") {
  HiddenWorld w(geometry::load_scene(kFig13));
  const Problem& start = start_problem(w);
  std::printf("start problem: %zu objects, %zu cells; truth %zu cells\n", start.objects.size(), start.cells.size(),
              w.truth().cells.size());
  for (std::size_t h = 0; h < w.hidden(); ++h) std::printf("hidden %s at start visible %d\n", w.hidden_id(h).c_str(),
                                                          int(w.revealed_at_start()[h]));
  const Plan first = objsearch::plan(start, "connected-components");
  SessionOptions o;
  o.planner = "connected-components";
  double worst = -1;
  int worst_cell = -1;
  for (int c = 0; c < static_cast<int>(w.truth().cells.size()); ++c) {
    const HiddenSearch r = simulate_hidden_search(w, first, c, o);
    if (r.time_to_find > worst) worst = r.time_to_find, worst_cell = c;
  }
  const HiddenSearch r = simulate_hidden_search(w, first, worst_cell, o);
  std::printf("cell %d time %g; first plan: %s\n", worst_cell, r.time_to_find, joined(r.first_plan).c_str());
  for (const Reveal& v : r.reveals)
    std::printf("after step %d revealed %s: before %s, after %s\n", v.step, joined(v.objects).c_str(),
                joined(v.plan_before).c_str(), joined(v.plan_after).c_str());
}
