// The builder end to end with a robot: scene + robot -> problem. Dogar's
// Fig. 1/3 in 3D with the default robot, stage reuse, determinism, the
// unpickable-object rule, base times' triangle inequality.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include <nlohmann/json.hpp>

#include "objsearch/builder/problem_builder.hpp"
#include "objsearch/error.hpp"
#include "objsearch/problem/json.hpp"
#include "objsearch/problem/validate.hpp"
#include "../../cpp/builder/stages.hpp"

using namespace objsearch;
using geometry::Pose;
using geometry::Vec3;

namespace {

/// A 1.0 x 0.6 m table, top at 0.75 m, in front of the robot at y = -0.75;
/// `items` are boxes (lo, hi corners) standing on it.
geometry::Scene table_scene(const std::vector<std::pair<std::string, std::pair<Vec3, Vec3>>>& items) {
  geometry::Scene s;
  s.name = "table";
  geometry::StaticPart top;
  top.name = "table_top";
  top.shape = geometry::Shape::box(Vec3(1.0, 0.6, 0.04));
  top.pose.translation() = Vec3(0, 0, 0.73);
  s.statics.push_back(top);
  geometry::Container c;
  c.id = "table";
  geometry::OrientedBox region;
  region.pose.translation() = Vec3(0, 0, 0.75 + 0.175);
  region.size = Vec3(1.0, 0.6, 0.35);
  c.regions.push_back(region);
  s.containers.push_back(c);
  for (const auto& [id, box] : items) {
    geometry::MovableObject o;
    o.id = id;
    o.shape = geometry::Shape::box(box.second - box.first);
    o.pose.translation() = (box.first + box.second) / 2;
    o.container = "table";
    s.objects.push_back(o);
  }
  s.cells.kind = geometry::CellModel::Kind::Voxels;
  s.cells.voxel_size = 0.05;
  geometry::OrientedBox floor;
  floor.pose.translation() = Vec3(0, -1.2, 0);
  floor.size = Vec3(3, 1.6, 0.01);
  s.floor.areas.push_back(floor);
  s.start = Eigen::Vector3d(0, -1.6, M_PI / 2);
  return s;
}

builder::BuildOptions robot_options() {
  builder::BuildOptions o;
  o.robot = std::make_shared<const robot::RobotModel>(robot::RobotModel::default_robot());
  return o;
}

RunContext two_threads() {
  RunContext ctx;
  ctx.threads = 2;
  return ctx;
}

}  // namespace

TEST_CASE("with the default robot, a small box in front of a large one blocks it (Dogar Fig. 1/3 in 3D)",
          "[builder]") {
  // From the robot's side (-y) the small box stands right in front of the
  // large one: reaching the large one passes through it. The large one is
  // 0.16 m across (the fingers open 0.18 m).
  const geometry::Scene s = table_scene({{"large", {Vec3(-0.08, 0.0, 0.75), Vec3(0.08, 0.2, 1.0)}},
                                         {"small", {Vec3(-0.04, -0.16, 0.75), Vec3(0.04, -0.08, 0.87)}}});
  builder::ProblemBuilder b(s, robot_options(), two_threads());
  const Problem& p = b.problem();
  REQUIRE_NOTHROW(validate(p));
  const int large = p.object_index("large"), small = p.object_index("small");
  REQUIRE(large >= 0);
  REQUIRE(small >= 0);
  // Every grasp of the large box waits for the small one; the small one is
  // free (nothing stands in front of it and nothing it alone does not hide).
  for (const Grasp& g : p.objects[large].grasps)
    REQUIRE(std::find(g.blocked_by.begin(), g.blocked_by.end(), small) != g.blocked_by.end());
  bool small_free = false;
  for (const Grasp& g : p.objects[small].grasps)
    small_free = small_free || std::find(g.blocked_by.begin(), g.blocked_by.end(), large) == g.blocked_by.end();
  REQUIRE(small_free);
  // Pick times: the approach there and back at 30 deg/s plus the grasp time.
  for (const auto& o : p.objects)
    for (const Grasp& g : o.grasps) REQUIRE(g.time > robot_options().picks.grasp_and_place_time);
}

TEST_CASE("the builder reuses finished stages and is deterministic", "[builder]") {
  const geometry::Scene s = table_scene({{"a", {Vec3(-0.3, -0.1, 0.75), Vec3(-0.2, 0.0, 0.9)}},
                                         {"b", {Vec3(0.1, 0.05, 0.75), Vec3(0.2, 0.15, 0.95)}}});
  builder::ProblemBuilder b(s, robot_options(), two_threads());
  const std::string first = problem_to_json(b.problem());
  REQUIRE(b.stages_run() == std::vector<std::string>{"cells", "keyplaces", "views", "picks", "base", "problem"});
  // Asking again computes nothing.
  REQUIRE(problem_to_json(b.problem()) == first);
  REQUIRE(b.stages_run().size() == 6);
  // Only base settings changed: only base motions and the problem are redone.
  motion::BaseOptions slower = b.options().base;
  slower.speed = 0.1;
  b.set_base_options(slower);
  const Problem& q = b.problem();
  REQUIRE(b.stages_run() == std::vector<std::string>{"cells", "keyplaces", "views", "picks", "base", "problem",
                                                     "base", "problem"});
  const Problem p1 = problem_from_json(first);
  for (std::size_t a = 0; a < q.travel_time.size(); ++a)
    for (std::size_t c = 0; c < q.travel_time.size(); ++c)
      REQUIRE(q.travel_time[a][c] == Approx(2 * p1.travel_time[a][c]).margin(1e-9));
  // Pick settings changed: picks, base? no: picks and the problem.
  motion::PickOptions picks = b.options().picks;
  picks.grasp_and_place_time += 1.0;
  b.set_pick_options(picks, b.options().swept, b.options().simple);
  const Problem& r = b.problem();
  REQUIRE(b.stages_run().back() == "problem");
  REQUIRE(b.stages_run()[b.stages_run().size() - 2] == "picks");
  for (std::size_t i = 0; i < r.objects.size(); ++i)
    REQUIRE(r.objects[i].grasps[0].time == Approx(p1.objects[i].grasps[0].time + 1.0).margin(1e-9));
  // A fresh builder with the same seed gives the same bytes, on one thread too.
  RunContext one = two_threads();
  one.threads = 1;
  builder::ProblemBuilder again(s, robot_options(), one);
  REQUIRE(problem_to_json(again.problem()) == first);
}

TEST_CASE("objects that can never be picked leave the problem with the views that need them", "[builder]") {
  // Least fixed point over grasps: a and b block each other (a cycle), c
  // waits for a, d has no grasp, e is free, f waits for e.
  std::vector<builder::ObjectPicks> picks(6);
  for (auto& p : picks) p.keyplace = 0;
  picks[0].grasps = {{1.0, {1}}};
  picks[1].grasps = {{1.0, {0}}};
  picks[2].grasps = {{1.0, {0}}, {2.0, {4, 1}}};
  picks[3].keyplace = -1;
  picks[4].grasps = {{1.0, {}}};
  picks[5].grasps = {{1.0, {4}}};
  const std::vector<bool> stuck = builder::detail::unpickable_objects(picks);
  REQUIRE(stuck == std::vector<bool>{true, true, true, true, false, false});
  // One grasp out of the cycle frees both.
  picks[1].grasps.push_back({3.0, {4}});
  REQUIRE(builder::detail::unpickable_objects(picks) == std::vector<bool>{false, false, false, true, false, false});
}

TEST_CASE("a grasp slower than another and blocked by more is dropped", "[builder]") {
  // 0: 5 s after {1}; 1: 4 s after {1, 2} (faster, more blocked: kept);
  // 2: 6 s after {1, 3} (slower than 0 and a superset: dropped);
  // 3: 5 s after {1} (same as 0: the first is kept); 4: 7 s after {} (kept).
  const std::vector<Grasp> g = {{5, {1}}, {4, {1, 2}}, {6, {1, 3}}, {5, {1}}, {7, {}}};
  REQUIRE(builder::detail::dominated_grasps(g) == std::vector<bool>{false, false, true, true, false});
}

TEST_CASE("a motion through cells with several occluder sets is one grasp per way to clear it", "[builder]") {
  // Object 3's motion meets object 5 and two occluded cells: one seen once
  // {1} or {2, 3} is gone, the other once {2} or {4} is. By hand: {1, 2, 5},
  // {1, 4, 5}, {2, 3, 5}; 3 is the object itself, so {2, 5}, which makes
  // {1, 2, 5} redundant: {2, 5} and {1, 4, 5}.
  const std::vector<std::vector<int>> a{{1}, {2, 3}}, b{{2}, {4}};
  using Ways = std::vector<std::vector<int>>;
  CHECK(builder::detail::blocker_sets({5}, {&a, &b}, 3, 16) == Ways{{2, 5}, {1, 4, 5}});
  // Capped at one way per step: the smallest first, each still clears both.
  CHECK(builder::detail::blocker_sets({5}, {&a, &b}, 3, 1) == Ways{{1, 2, 5}});
  CHECK(builder::detail::blocker_sets({5, 5}, {}, 3, 4) == Ways{{5}});
}

TEST_CASE("the ways to clear a motion are the minimal sets a brute force finds", "[builder]") {
  // Random cells over 6 objects against every subset: a way must hold the
  // objects hit and, with the object itself, one set of each cell.
  std::mt19937 rng(7);
  for (int round = 0; round < 300; ++round) {
    const int i = static_cast<int>(rng() % 6);
    std::vector<int> objects;
    for (int o = 0; o < 6; ++o)
      if (rng() % 5 == 0) objects.push_back(o);
    std::vector<std::vector<std::vector<int>>> cells(rng() % 4);
    for (auto& cell : cells) {
      std::vector<std::vector<int>> sets(1 + rng() % 3);
      for (auto& s : sets) {
        for (int o = 0; o < 6; ++o)
          if (rng() % 3 == 0) s.push_back(o);
        if (s.empty()) s.push_back(static_cast<int>(rng() % 6));
      }
      cell = builder::detail::minimal_sets(sets);
    }
    std::vector<const std::vector<std::vector<int>>*> hit;
    for (const auto& c : cells) hit.push_back(&c);
    std::vector<std::vector<int>> valid;
    for (int mask = 0; mask < 64; ++mask) {
      if (mask >> i & 1) continue;
      const int with_i = mask | 1 << i;
      bool ok = std::all_of(objects.begin(), objects.end(), [&](int o) { return o == i || (mask >> o & 1); });
      for (const auto& c : cells)
        ok = ok && std::any_of(c.begin(), c.end(), [&](const std::vector<int>& s) {
               return std::all_of(s.begin(), s.end(), [&](int o) { return with_i >> o & 1; });
             });
      if (!ok) continue;
      std::vector<int> way;
      for (int o = 0; o < 6; ++o)
        if (mask >> o & 1) way.push_back(o);
      valid.push_back(way);
    }
    INFO("round " << round);
    CHECK(builder::detail::blocker_sets(objects, hit, i, 1000) == builder::detail::minimal_sets(valid));
  }
}

TEST_CASE("built travel times obey the triangle inequality", "[builder]") {
  // Two tables 2.5 m apart with a wall half-way between them: a start and
  // two container key-places, and a detour.
  geometry::Scene s = table_scene({{"a", {Vec3(-0.3, -0.1, 0.75), Vec3(-0.2, 0.0, 0.9)}}});
  const geometry::Scene other = table_scene({{"b", {Vec3(-0.3, -0.1, 0.75), Vec3(-0.2, 0.0, 0.9)}}});
  const Vec3 shift(2.5, 0, 0);
  geometry::StaticPart top = other.statics[0];
  top.name = "table2_top";
  top.pose.pretranslate(shift);
  s.statics.push_back(top);
  geometry::StaticPart wall;
  wall.name = "wall";
  wall.shape = geometry::Shape::box(Vec3(0.1, 1.0, 2.0));
  wall.pose.translation() = Vec3(1.25, -1.0, 1.0);
  s.statics.push_back(wall);
  geometry::Container c = other.containers[0];
  c.id = "table2";
  c.regions[0].pose.pretranslate(shift);
  s.containers.push_back(c);
  geometry::MovableObject moved = other.objects[0];
  moved.container = "table2";
  moved.pose.pretranslate(shift);
  s.objects.push_back(moved);
  s.floor.areas[0].pose.translation() = Vec3(1.25, -1.2, 0);
  s.floor.areas[0].size = Vec3(5.5, 1.6, 0.01);
  s.start = Eigen::Vector3d(1.25, -1.85, M_PI / 2);
  builder::ProblemBuilder b(s, robot_options(), two_threads());
  const Problem& p = b.problem();
  const std::size_t n = p.travel_time.size();
  REQUIRE(n == 3);
  // Arriving at a key-place includes its scan: the drives themselves are
  // symmetric.
  const std::vector<double>& scan = b.report().scan_seconds;
  REQUIRE(scan.size() == n);
  CHECK(scan[0] == 0.0);  // the start scans nothing
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t c = 0; c < n; ++c) {
      if (a != c) REQUIRE(p.travel_time[a][c] - scan[c] == Approx(p.travel_time[c][a] - scan[a]).margin(1e-12));
      for (std::size_t m = 0; m < n; ++m) REQUIRE(p.travel_time[a][c] <= p.travel_time[a][m] + p.travel_time[m][c] + 1e-9);
    }
}


#include "objsearch/generators/scenes.hpp"
#include "objsearch/geometry/collision.hpp"

TEST_CASE("blocked_by holds every object the arm meets on the way in, and the arm or the held object on the way out",
          "[builder]") {
  // An independent dense walk (1 mrad joint steps, FCL) of every kept pick
  // motion of a built problem: the arm's links against each other object on
  // the way in (the object still stands where it is) and, on the way out,
  // the links and the object held in the tool. Every object met must be in
  // that grasp's blocked_by: a motion is never offered as free when it hits.
  geometry::Scene scene = generators::shelf_scene();
  builder::ProblemBuilder b(scene, robot_options(), two_threads());
  const Problem& p = b.problem();
  const builder::BuildReport& report = b.report();
  const robot::RobotModel& robot = *b.options().robot;
  const geometry::Scene& s = b.scene();
  std::vector<geometry::CollisionShape> objects;
  for (const auto& o : s.objects) objects.emplace_back(o.shape);
  std::vector<std::vector<geometry::CollisionShape>> links(robot.links().size());
  for (std::size_t l = 0; l < links.size(); ++l)
    for (const auto& sh : robot.links()[l].shapes) links[l].emplace_back(sh);
  auto scene_index = [&](const std::string& id) {
    for (std::size_t j = 0; j < s.objects.size(); ++j)
      if (s.objects[j].id == id) return static_cast<int>(j);
    return -1;
  };
  int walked = 0, met = 0;
  std::vector<Pose> poses;
  for (const auto& pm : report.pick_motions) {
    const std::string& id = p.objects[pm.object].id;
    const int i = scene_index(id);
    REQUIRE(i >= 0);
    std::set<std::string> blockers;
    for (int q : p.objects[pm.object].grasps[pm.grasp].blocked_by) blockers.insert(p.objects[q].id);
    const geometry::CollisionShape held(s.objects[i].shape);
    for (const motion::JointPath* path : {&pm.motion.approach, &pm.motion.retreat}) {
      const bool holding = path == &pm.motion.retreat;
      for (std::size_t w = 1; w < path->size(); ++w) {
        const Eigen::VectorXd &a = (*path)[w - 1], &c = (*path)[w];
        const int steps = std::max(1, static_cast<int>(std::ceil((c - a).cwiseAbs().maxCoeff() / 1e-3)));
        for (int k = 0; k <= steps; ++k) {
          const Eigen::VectorXd q = a + (c - a) * (static_cast<double>(k) / steps);
          robot.link_poses(pm.base, q, poses);
          const Pose held_pose = robot.tool_pose(pm.base, q) * pm.motion.object_in_tool;
          for (std::size_t j = 0; j < s.objects.size(); ++j) {
            if (static_cast<int>(j) == i || p.object_index(s.objects[j].id) < 0) continue;  // itself; left the problem
            bool hit = holding && geometry::shapes_meet(held, held_pose, objects[j], s.objects[j].pose);
            for (int l : robot.arm_links())
              for (std::size_t sh = 0; sh < links[l].size() && !hit; ++sh)
                hit = geometry::shapes_meet(links[l][sh], poses[l] * robot.links()[l].shape_poses[sh], objects[j],
                                            s.objects[j].pose);
            ++walked;
            if (!hit) continue;
            ++met;
            INFO(id << " grasp " << pm.grasp << (holding ? " on the way out" : " on the way in") << " meets "
                    << s.objects[j].id);
            CHECK(blockers.count(s.objects[j].id) == 1);
          }
        }
      }
    }
  }
  INFO(walked << " object checks, " << met << " contacts");
  CHECK(walked > 1000);
  CHECK(met > 0);  // the cabinet's objects stand in each other's way
}

TEST_CASE("merge_voxels: boxes cover exactly the voxels' union, without overlap", "[builder][voxels]") {
  using builder::detail::merge_voxels;
  const double v = 0.01;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    // Random voxels of a 9 x 7 x 5 grid, dense or sparse, on a grid turned
    // about z and shifted (as a rotated container's region is).
    const double yaw = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    const double density = std::uniform_real_distribution<double>(0.05, 1.0)(rng);
    Pose frame = Pose::Identity();
    frame.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
    frame.translation() = Vec3(1.234, -0.567, 0.3);
    std::set<std::array<int, 3>> cells;
    std::vector<Pose> voxels;
    for (int x = 0; x < 9; ++x)
      for (int y = 0; y < 7; ++y)
        for (int z = 0; z < 5; ++z)
          if (std::uniform_real_distribution<double>(0, 1)(rng) < density) {
            cells.insert({x, y, z});
            Pose p = frame;
            p.translation() = frame * (Vec3(x, y, z) * v);
            voxels.push_back(p);
          }
    std::shuffle(voxels.begin(), voxels.end(), rng);
    const auto boxes = merge_voxels(voxels, v);
    double volume = 0;
    for (const auto& b : boxes) {
      volume += b.size.prod();
      CHECK(b.pose.linear().isApprox(frame.linear(), 1e-12));
    }
    CHECK(volume == Approx(cells.size() * v * v * v));
    // Each grid point of the 11 x 9 x 7 block around: inside a box iff it is a voxel, and in one box only.
    for (int x = -1; x < 10; ++x)
      for (int y = -1; y < 8; ++y)
        for (int z = -1; z < 6; ++z) {
          const Vec3 p = frame * (Vec3(x, y, z) * v);
          int inside = 0;
          for (const auto& b : boxes) {
            const Vec3 local = b.pose.inverse() * p;
            inside += (local.cwiseAbs() - b.size / 2).maxCoeff() < 1e-9 ? 1 : 0;
          }
          CHECK(inside == (cells.count({x, y, z}) ? 1 : 0));
        }
    if (density == 1.0 || cells.size() == 9 * 7 * 5) CHECK(boxes.size() == 1);
  }
  // A full block is one box; a voxel off the grid stays alone.
  std::vector<Pose> block;
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 3; ++y) {
      Pose p = Pose::Identity();
      p.translation() = Vec3(x * v, y * v, 0);
      block.push_back(p);
    }
  REQUIRE(merge_voxels(block, v).size() == 1);
  CHECK(merge_voxels(block, v)[0].size.isApprox(Vec3(0.04, 0.03, 0.01)));
  CHECK(merge_voxels(block, v)[0].pose.translation().isApprox(Vec3(0.015, 0.01, 0)));
  // A voxel a third of a voxel off the others' lattice is a grid of its
  // own: it stays alone, the other 11 still merge.
  block[5].translation().x() += 0.3 * v;
  const auto apart = merge_voxels(block, v);
  CHECK(apart.size() < 12);
  CHECK(std::count_if(apart.begin(), apart.end(), [&](const builder::detail::VoxelBox& b) {
          return b.pose.translation().isApprox(block[5].translation()) && b.size.isApprox(Vec3::Constant(v));
        }) == 1);
  double volume = 0;
  for (const auto& b : apart) volume += b.size.prod();
  CHECK(volume == Approx(12 * v * v * v));
}
