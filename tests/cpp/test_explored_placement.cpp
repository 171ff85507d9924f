// Re-use of explored space (Dogar Sec. 7), chosen when picking: on random
// tabletops and shelves with a counter, a session runs its plan to the end
// and at every pick the scene with the objects where they then stand is
// checked with the project's own stages (cells, Embree occluder sets, the
// pick sweeps), not with the placement's test: the place fills no cell not
// yet explored, hides none from any key-place, blocks no pick still to come
// and meets nothing; it is never slower than the surface place the problem
// was planned with, and the session's times are the problem's less the
// difference (evaluate on the problem with those times).
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <memory>
#include <random>
#include <tuple>

#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/error.hpp"
#include "objsearch/generators/scenes.hpp"
#include "objsearch/motion/static_world.hpp"
#include "objsearch/perception/cells.hpp"
#include "objsearch/perception/occlusion.hpp"
#include "objsearch/planners/planner.hpp"
#include "objsearch/problem/evaluate.hpp"
#include "objsearch/robot/robot_model.hpp"
#include "objsearch/session/build_motions.hpp"
#include "objsearch/session/explored_placer.hpp"
#include "objsearch/session/simulate.hpp"
#include "../../cpp/builder/stages.hpp"
#include "placement_scenes.hpp"

using namespace objsearch;
using geometry::Pose;
using geometry::Vec3;

namespace {

using CellKey = std::tuple<double, double, double, double>;
CellKey key(const perception::Cell& c) { return {c.centre.x(), c.centre.y(), c.centre.z(), c.yaw}; }

struct Checked {
  std::size_t picks = 0, in_explored = 0;
};

/// The scene as it stands when `st.object` is put down at `pose`: every
/// moved object where it stands, the others where they were. Checked with
/// the build's own stages against the state's cells still unexplored and
/// picks still to come.
void check_state(builder::ProblemBuilder& b, const builder::ExploredState& st, const Pose& pose,
                 builder::detail::PickCache* robot_cache = nullptr) {
  geometry::Scene now = b.scene();
  const std::size_t n = now.objects.size();
  for (std::size_t i = 0; i < n; ++i)
    if (st.moved[i]) now.objects[i].pose = static_cast<int>(i) == st.object ? pose : st.stands[i];
  const perception::CellSet& cells = b.cells();
  // Penetration: every unexplored cell is still a free pose.
  const perception::CellSet cells_now = perception::make_cells(now);
  std::map<CellKey, int> free_now;
  for (std::size_t c = 0; c < cells_now.cells.size(); ++c) free_now[key(cells_now.cells[c])] = static_cast<int>(c);
  std::size_t filled = 0;
  for (std::size_t c = 0; c < cells.cells.size(); ++c)
    if (!st.explored[c] && !free_now.count(key(cells.cells[c]))) ++filled;
  CHECK(filled == 0);
  // Occlusion: no moved object is an occluder of an unexplored cell, from
  // any key-place (Embree on the scene as it stands).
  const auto& kps = b.keyplaces().keyplaces;
  const perception::RayScene rays = perception::make_ray_scene(now);
  const auto views_now = perception::compute_views(now, cells, kps, rays, b.options().occlusion);
  std::size_t hidden = 0, lost = 0;
  const auto& views = b.views();
  for (std::size_t c = 0; c < cells.cells.size(); ++c) {
    if (st.explored[c]) continue;
    for (const auto& v : views_now[c])
      for (int o : v.occluders) hidden += st.moved[o] ? 1 : 0;
    // Every key-place that saw it sees it still.
    for (const auto& v : views[c])
      lost += std::none_of(views_now[c].begin(), views_now[c].end(),
                           [&](const perception::CellView& w) { return w.keyplace == v.keyplace; });
  }
  CHECK(hidden == 0);
  CHECK(lost == 0);
  // Accessibility: the picks still to come are blocked by no moved object
  // (with a robot: its pick stage, the motions reused from the first build
  // by the builder's own cache, their sweeps against what moved).
  // The arm may not sweep a cell it has not seen (robot_picks): the cells
  // explored are in plain view now, the others as the scene now hides them.
  std::vector<std::vector<perception::CellView>> views_state = views_now;
  for (std::size_t c = 0; c < cells.cells.size(); ++c)
    if (st.explored[c]) {
      views_state[c].clear();
      for (std::size_t k = 0; k < kps.size(); ++k) views_state[c].push_back({static_cast<int>(k), {}});
    }
  builder::BuildReport scratch;
  const auto picks_now =
      robot_cache ? builder::detail::robot_picks(now, *b.options().robot, motion::StaticWorld(now), cells, kps,
                                                 views_state, b.options(), RunContext{}, scratch, robot_cache)
                  : builder::detail::simple_manipulator_picks(now, kps, b.options().simple);
  std::size_t blocked = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!st.moved[i])
      for (const auto& g : picks_now[i].grasps)
        for (int o : g.blocked_by) blocked += st.moved[o] ? 1 : 0;
  CHECK(blocked == 0);
  // Collision: the object at its place meets no object and no static part.
  const geometry::CollisionShape mine(now.objects[st.object].shape);
  for (std::size_t j = 0; j < n; ++j)
    if (static_cast<int>(j) != st.object) {
      INFO("meets " << now.objects[j].id);
      CHECK_FALSE(geometry::shapes_meet(mine, pose, geometry::CollisionShape(now.objects[j].shape), now.objects[j].pose));
    }
  for (const auto& s : now.statics) {
    INFO("meets " << s.name);
    CHECK_FALSE(geometry::shapes_meet(mine, pose, geometry::CollisionShape(s.shape), s.pose));
  }
}

/// Runs the plan to the end (the target nowhere), checking every pick.
Checked run_and_check(const geometry::Scene& scene, std::shared_ptr<const robot::RobotModel> robot = nullptr) {
  builder::BuildOptions options;
  options.placement.strategy = builder::PlacementOptions::Strategy::explored;
  options.robot = robot;
  auto b = std::make_shared<builder::ProblemBuilder>(scene, options);
  builder::detail::PickCache cache;
  if (robot) {  // the first build's motions, for the checks' pick stages
    builder::BuildReport scratch;
    builder::detail::robot_picks(b->scene(), *robot, motion::StaticWorld(b->scene()), b->cells(),
                                 b->keyplaces().keyplaces, b->views(), b->options(), RunContext{}, scratch, &cache);
  }
  const Problem& problem = b->problem();
  const session::StepMotions motions = session::motions_from_report(b->report());
  REQUIRE(motions.placements.size() == problem.objects.size());
  const Plan initial = plan(problem, "greedy");
  session::SearchSession s(problem, initial, {}, motions);
  s.set_placer(session::explored_placer(b));
  Checked out;
  Problem actual = problem;  // the grasp times the session charged
  while (true) {
    const session::Action a = s.next_step();
    if (a.kind == session::Action::Kind::done) break;
    if (a.kind == session::Action::Kind::pick) {
      REQUIRE(a.placement_chosen);
      CHECK(a.placement_time <= a.placement_bound + 1e-12);
      const builder::ExploredState st = session::explored_state(*b, s, a);
      INFO("pick " << a.target_id << " at step " << a.step);
      check_state(*b, st, session::pose_from_array(a.placement_pose), robot ? &cache : nullptr);
      ++out.picks;
      out.in_explored += a.placement_surface.empty() ? 1 : 0;
      for (Grasp& g : actual.objects[a.target].grasps) g.time -= a.placement_bound - a.placement_time;
    }
    s.observe({});
  }
  // The session's clock is the plan's on the problem with the chosen times.
  const Evaluation e = evaluate(actual, initial.steps);
  double until_all_seen = 0;
  for (int i = 0; i <= e.complete_after; ++i) until_all_seen += e.steps[i].duration;
  CHECK(s.elapsed() == Approx(until_all_seen).epsilon(1e-12));
  CHECK(e.expected_time <= evaluate(problem, initial.steps).expected_time + 1e-12);
  return out;
}

}  // namespace

TEST_CASE("explored space re-used when picking: no new relation, never slower than the surface (random scenes)",
          "[placement][explored]") {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Checked all;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    geometry::Scene s = generators::tabletop_scene(seed);
    s.placement_surfaces.push_back(testing::counter_strip(0.7, -0.15 - 0.3 * u(rng), 0.75, 2.4 + 0.6 * u(rng), 0.3));
    INFO("tabletop seed " << seed);
    const Checked c = run_and_check(s);
    all.picks += c.picks;
    all.in_explored += c.in_explored;
  }
  for (int k = 0; k < 3; ++k) {
    geometry::Scene s = testing::random_shelf_subset(rng, u, 0.7);
    s.placement_surfaces.push_back(testing::counter_strip(0.7, -0.2 - 0.2 * u(rng), 0.3 + 0.4 * u(rng), 2.2, 0.3));
    INFO("shelf variant " << k);
    const Checked c = run_and_check(s);
    all.picks += c.picks;
    all.in_explored += c.in_explored;
  }
  WARN("picks " << all.picks << ", in explored space " << all.in_explored);
  CHECK(all.picks > 20);
  CHECK(all.in_explored > 5);
}

TEST_CASE("with a robot, a place chosen when picking blocks none of the arm's motions still to come (the shelf)",
          "[placement][explored]") {
  geometry::Scene s = generators::shelf_scene();
  s.placement_surfaces.push_back(testing::counter_strip(0.7, -0.35, 0.5, 2.4, 0.3));
  const Checked c = run_and_check(s, std::make_shared<const robot::RobotModel>(robot::RobotModel::default_robot()));
  CHECK(c.picks == s.objects.size());
  CHECK(c.in_explored >= 6);
}
