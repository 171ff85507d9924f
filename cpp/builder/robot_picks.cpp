// Robot picks: for each object, OMPL pick motions from the first of its
// container's key-places where one exists, then the swept-volume check of
// each motion (links there and back, the object carried on the way out)
// against every other object and every cell still occluded from that
// key-place. Dogar Sec. 2.2: what the motion touches must be gone or seen
// first, so an object hit blocks the pick, and so does an occluded cell hit
// until one of its occluder sets from this key-place is gone (each view's
// set is enough to see the cell, so a motion through several such cells is
// one grasp per way of choosing a set for each; docs/motion.md).
#include <array>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <functional>
#include <map>
#include <optional>

#include "objsearch/geometry/collision.hpp"
#include "objsearch/motion/static_world.hpp"
#include "objsearch/random.hpp"
#include "../detail/parallel.hpp"
#include "stages.hpp"

namespace objsearch::builder::detail {

using geometry::Pose;
using geometry::Vec3;

Eigen::Vector3d keyplace_base(const geometry::Scene& scene, const perception::KeyplaceCamera& kp) {
  if (kp.container < 0) return {kp.x, kp.y, 0.0};
  const Vec3 c = perception::container_centre(scene, kp.container);
  return {kp.x, kp.y, std::atan2(c.y() - kp.y, c.x() - kp.x)};
}

namespace {

template <class T>
void put(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

void put_pose(std::string& out, const Pose& p) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) put(out, p.matrix()(r, c));
}

}  // namespace

std::string object_key(const geometry::MovableObject& o) {
  const geometry::Shape& s = o.shape;
  std::string out;
  put(out, static_cast<int>(s.kind));
  for (int a = 0; a < 3; ++a) put(out, s.size[a]), put(out, s.scale[a]);
  put(out, s.radius);
  put(out, s.length);
  put(out, s.convex);
  std::uint64_t h = 0xcbf29ce484222325ull;
  auto mix_bytes = [&h](const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ull;
  };
  if (!s.mesh.vertices.empty()) mix_bytes(s.mesh.vertices.data(), s.mesh.vertices.size() * sizeof(Vec3));
  if (!s.mesh.triangles.empty())
    mix_bytes(s.mesh.triangles.data(), s.mesh.triangles.size() * sizeof(s.mesh.triangles[0]));
  put(out, s.mesh.vertices.size());
  put(out, s.mesh.triangles.size());
  put(out, h);
  out += s.mesh_path;
  out += '\0';
  put_pose(out, o.pose);
  return out;
}

namespace {

/// At most this many ways to clear one motion's path (grasps per motion).
constexpr std::size_t kMaxBlockerSets = 4;

/// Independent, reproducible seeds per (object, key-place).
std::uint64_t mix(std::uint64_t a, std::uint64_t b) { return mix64(a * kGoldenGamma + b + 0x632BE59BD9B4E019ull); }

/// A key-place's seed stream from its id (FNV-1a), not its index: a second
/// key-place added to one container leaves every other pick as it was.
std::uint64_t id_stream(const std::string& id) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : id) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

/// The cells still occluded from key-place k, as swept obstacles tagged
/// n_objects + t, where t indexes `choices`: a cell's minimal occluder sets
/// from k (any one of them gone, the cell is seen from there), each sorted,
/// smallest first.
struct OccludedCells {
  std::vector<Pose> poses;
  std::vector<std::vector<std::vector<int>>> choices;
  std::vector<int> choice_of;  ///< per pose
  /// Voxel cells: per pose, its merged box's shape (empty: the cell shape).
  std::vector<const geometry::CollisionShape*> shapes;
  std::map<std::array<long long, 3>, geometry::CollisionShape> box_shapes;  ///< by size in voxels
  /// Voxel cells: per pose, its merged box's size in voxels.
  std::vector<std::array<long long, 3>> box_sizes;
  /// Per pose, its shape and pose as bytes (PickCache's obstacle key).
  std::vector<std::string> keys;

  OccludedCells() = default;
  OccludedCells(OccludedCells&&) = default;  // map nodes move with it: `shapes` stay valid
  OccludedCells& operator=(OccludedCells&&) = default;
  OccludedCells(const OccludedCells&) = delete;  // a copy's `shapes` would point into this one
  OccludedCells& operator=(const OccludedCells&) = delete;
};

/// The voxels of each choice merged into boxes of the same union: the
/// swept check then meets a few hundred obstacles, not tens of thousands.
void merge_voxel_cells(OccludedCells& oc, double voxel) {
  std::vector<std::vector<Pose>> by_choice(oc.choices.size());
  for (std::size_t c = 0; c < oc.poses.size(); ++c) by_choice[oc.choice_of[c]].push_back(oc.poses[c]);
  oc.poses.clear();
  oc.choice_of.clear();
  for (std::size_t ch = 0; ch < by_choice.size(); ++ch)
    for (const VoxelBox& b : merge_voxels(by_choice[ch], voxel)) {
      std::array<long long, 3> key;
      for (int i = 0; i < 3; ++i) key[i] = std::llround(b.size[i] / voxel);
      auto it = oc.box_shapes.find(key);
      if (it == oc.box_shapes.end()) it = oc.box_shapes.emplace(key, geometry::CollisionShape(geometry::Shape::box(b.size))).first;
      oc.poses.push_back(b.pose);
      oc.choice_of.push_back(static_cast<int>(ch));
      oc.shapes.push_back(&it->second);
      oc.box_sizes.push_back(key);
    }
}

/// Each cell obstacle's key: "c", its box in voxels (0 0 0: the cell's own
/// shape) and its pose.
void key_cells(OccludedCells& oc) {
  oc.keys.clear();
  for (std::size_t c = 0; c < oc.poses.size(); ++c) {
    std::string k = "c";
    const std::array<long long, 3> size = oc.box_sizes.empty() ? std::array<long long, 3>{0, 0, 0} : oc.box_sizes[c];
    for (long long v : size) put(k, v);
    put_pose(k, oc.poses[c]);
    oc.keys.push_back(std::move(k));
  }
}

/// swept_hits with a memo of which obstacles (by key) the path meets: only
/// the obstacles not in `met` are swept (each tagged on its own: whether
/// one is met does not depend on the others), then the tags of those met.
std::vector<int> memo_hits(const motion::SweptRobot& robot, const Eigen::Vector3d& base, const motion::JointPath& path,
                           const std::vector<motion::SweptObstacle>& obstacles, const std::vector<const std::string*>& keys,
                           const std::optional<motion::Carried>& carried, const motion::SweptOptions& options,
                           std::unordered_map<std::string, bool>* met) {
  if (!met) return motion::swept_hits(robot, base, path, obstacles, carried, options);
  std::vector<motion::SweptObstacle> fresh;
  std::vector<std::size_t> fresh_of;
  for (std::size_t o = 0; o < obstacles.size(); ++o)
    if (!met->count(*keys[o])) {
      fresh.push_back({obstacles[o].shape, obstacles[o].pose, static_cast<int>(fresh.size())});
      fresh_of.push_back(o);
    }
  if (!fresh.empty()) {
    std::vector<char> hit(fresh.size(), 0);
    for (int t : motion::swept_hits(robot, base, path, fresh, carried, options)) hit[t] = 1;
    for (std::size_t f = 0; f < fresh.size(); ++f) (*met)[*keys[fresh_of[f]]] = hit[f] != 0;
  }
  std::vector<int> out;
  for (std::size_t o = 0; o < obstacles.size(); ++o)
    if (met->at(*keys[o])) out.push_back(obstacles[o].tag);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

OccludedCells occluded_cells(const perception::CellSet& cells,
                             const std::vector<std::vector<perception::CellView>>& views, int k) {
  OccludedCells out;
  std::map<std::vector<std::vector<int>>, int> index;
  for (std::size_t c = 0; c < cells.cells.size(); ++c) {
    std::vector<std::vector<int>> sets;
    bool plain = false;
    for (const auto& v : views[c]) {
      if (v.keyplace != k) continue;
      if (v.occluders.empty()) plain = true;
      std::vector<int> s = v.occluders;
      std::sort(s.begin(), s.end());
      sets.push_back(std::move(s));
    }
    if (sets.empty() || plain) continue;  // not seen from here at all, or in plain view
    auto [it, fresh] = index.emplace(minimal_sets(std::move(sets)), static_cast<int>(out.choices.size()));
    if (fresh) out.choices.push_back(it->first);
    Pose p = Pose::Identity();
    p.translation() = cells.cells[c].centre;
    p.linear() = Eigen::AngleAxisd(cells.cells[c].yaw, Vec3::UnitZ()).toRotationMatrix();
    out.poses.push_back(p);
    out.choice_of.push_back(it->second);
  }
  return out;
}

}  // namespace

std::vector<ObjectPicks> robot_picks(const geometry::Scene& scene, const robot::RobotModel& robot,
                                     const motion::StaticWorld& world, const perception::CellSet& cells,
                                     const std::vector<perception::KeyplaceCamera>& kps,
                                     const std::vector<std::vector<perception::CellView>>& views,
                                     const BuildOptions& options, const RunContext& ctx, BuildReport& report,
                                     PickCache* cache) {
  using Clock = std::chrono::steady_clock;
  const int n = static_cast<int>(scene.objects.size());
  std::vector<geometry::CollisionShape> object_shapes;
  std::vector<std::string> object_keys, obstacle_keys;  // the object, and "o" + it as an obstacle
  for (const auto& o : scene.objects) {
    object_shapes.emplace_back(o.shape);
    object_keys.push_back(object_key(o));
    obstacle_keys.push_back("o" + object_keys.back());
  }
  // What a cell occupies: a voxel, or the target at its pose.
  const geometry::CollisionShape cell_shape(
      cells.kind == geometry::CellModel::Kind::Voxels
          ? geometry::Shape::box(Vec3::Constant(scene.cells.voxel_size))
          : scene.target);
  std::vector<OccludedCells> occluded(kps.size());
  for (std::size_t k = 0; k < kps.size(); ++k)
    if (kps[k].container >= 0) {
      occluded[k] = occluded_cells(cells, views, static_cast<int>(k));
      if (cells.kind == geometry::CellModel::Kind::Voxels) merge_voxel_cells(occluded[k], scene.cells.voxel_size);
      if (cache) key_cells(occluded[k]);
    }
  const motion::SweptRobot swept_robot(robot);
  std::vector<ObjectPicks> out(n);
  std::vector<double> swept_seconds(n, 0.0), ik_seconds(n, 0.0), ompl_seconds(n, 0.0);
  std::vector<std::size_t> planned_count(n, 0), reused_count(n, 0);

  // Object i's picks from key-place k (keyplace -1 when it has no motion
  // there), at most `max_grasps` motions, each swept against the others.
  // `world_key`: what plan_world holds besides the static parts (PickCache).
  auto pick_at = [&](int i, std::size_t k, int max_grasps, const std::function<const motion::StaticWorld&()>& plan_world,
                     const std::string& world_key) {
    ObjectPicks result;
    const auto& obj = scene.objects[i];
    const Eigen::Vector3d base = keyplace_base(scene, kps[k]);
    PickCache::Planned* planned = nullptr;
    if (cache) {
      const std::lock_guard<std::mutex> lock(cache->mutex);
      for (auto& p : cache->planned[{i, static_cast<int>(k), max_grasps}])
        if (p->object == object_keys[i] && p->world == world_key) planned = p.get();
    }
    std::vector<motion::PickMotion> motions;
    if (planned) {
      motions = planned->motions;
      result.failure = planned->failure;
      ++reused_count[i];
    } else {
      motion::PickOptions pick_options = options.picks;
      pick_options.max_grasps = max_grasps;
      const RunContext object_ctx =
          ctx.with_seed(mix(ctx.seed, static_cast<std::uint64_t>(i) * 1000003u + id_stream(kps[k].id)));
      motion::PickStats stats;
      motions = motion::plan_picks(robot, plan_world(), base, obj.shape, obj.pose, pick_options, object_ctx, &stats);
      ik_seconds[i] += stats.seconds_ik;
      ompl_seconds[i] += stats.seconds_ompl;
      result.failure = stats.failure;
      ++planned_count[i];
      if (cache) {
        auto p = std::make_unique<PickCache::Planned>();
        p->object = object_keys[i];
        p->world = world_key;
        p->motions = motions;
        p->failure = stats.failure;
        p->met.resize(motions.size());
        planned = p.get();
        const std::lock_guard<std::mutex> lock(cache->mutex);
        cache->planned[{i, static_cast<int>(k), max_grasps}].push_back(std::move(p));
      }
    }
    if (motions.empty()) return result;
    result.keyplace = static_cast<int>(k);
    const OccludedCells& oc = occluded[k];
    // Obstacles: every other object (tag j), and the occluded cells
    // (tag n + choice) that i alone does not hide.
    std::vector<motion::SweptObstacle> obstacles;
    std::vector<const std::string*> keys;  // with a cache
    for (int j = 0; j < n; ++j)
      if (j != i) {
        obstacles.push_back({&object_shapes[j], scene.objects[j].pose, j});
        keys.push_back(&obstacle_keys[j]);
      }
    for (std::size_t c = 0; c < oc.poses.size(); ++c) {
      const auto& sets = oc.choices[oc.choice_of[c]];
      if (sets.front().size() == 1 && std::count(sets.begin(), sets.end(), std::vector<int>{i})) continue;
      obstacles.push_back({oc.shapes.empty() ? &cell_shape : oc.shapes[c], oc.poses[c], n + oc.choice_of[c]});
      if (cache) keys.push_back(&oc.keys[c]);
    }
    std::vector<motion::PickMotion> per_grasp;
    for (std::size_t mi = 0; mi < motions.size(); ++mi) {
      const motion::PickMotion& m = motions[mi];
      const auto t0 = Clock::now();
      // The way in (the object still stands where it is: the gripper
      // closes around it at the end) and the way out, with the object.
      const motion::Carried carried{&object_shapes[i], m.object_in_tool};
      std::vector<int> hits = memo_hits(swept_robot, base, m.approach, obstacles, keys, {}, options.swept,
                                        planned ? &planned->met[mi][0] : nullptr);
      for (int h : memo_hits(swept_robot, base, m.retreat, obstacles, keys, carried, options.swept,
                             planned ? &planned->met[mi][1] : nullptr))
        hits.push_back(h);
      swept_seconds[i] += std::chrono::duration<double>(Clock::now() - t0).count();
      // One grasp per way to clear the motion's path, each with the motion.
      std::vector<int> objects_hit;
      std::vector<const std::vector<std::vector<int>>*> cells_hit;
      std::sort(hits.begin(), hits.end());
      hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
      for (int h : hits)
        if (h < n) objects_hit.push_back(h);
        else cells_hit.push_back(&oc.choices[h - n]);
      for (auto& way : blocker_sets(std::move(objects_hit), cells_hit, i, kMaxBlockerSets)) {
        Grasp g;
        g.time = m.time;
        g.blocked_by = std::move(way);
        result.grasps.push_back(std::move(g));
        per_grasp.push_back(m);
      }
    }
    motions = std::move(per_grasp);
    const std::vector<bool> dominated = dominated_grasps(result.grasps);
    std::vector<Grasp> kept;
    std::vector<motion::PickMotion> kept_motions;
    for (std::size_t a = 0; a < dominated.size(); ++a)
      if (!dominated[a]) {
        kept.push_back(std::move(result.grasps[a]));
        kept_motions.push_back(std::move(motions[a]));
      }
    result.grasps = std::move(kept);
    result.motions = std::move(kept_motions);
    return result;
  };
  // From the first of its container's key-places with a motion; with
  // `stuck` (objects that cannot be picked), the first whose motions do not
  // all wait on one of them, if any.
  auto pick_object = [&](int i, int max_grasps, const std::function<const motion::StaticWorld&()>& plan_world,
                         const std::string& world_key, const std::vector<bool>* stuck) {
    const int ci = scene.container_index(scene.objects[i].container);
    ObjectPicks first;
    for (std::size_t k = 0; k < kps.size(); ++k) {
      if (kps[k].container != ci) continue;
      ObjectPicks here = pick_at(i, k, max_grasps, plan_world, world_key);
      if (here.keyplace < 0) {
        // The most advanced failure over the key-places tried.
        if (first.keyplace < 0) first.failure = std::max(first.failure, here.failure);
        continue;
      }
      if (!stuck) return here;
      const bool frees = std::any_of(here.grasps.begin(), here.grasps.end(), [&](const Grasp& g) {
        return std::none_of(g.blocked_by.begin(), g.blocked_by.end(), [&](int b) { return (*stuck)[b]; });
      });
      if (frees) return here;
      if (first.keyplace < 0) first = std::move(here);
    }
    return first;
  };

  // Objects are independent and every OMPL query is seeded from (seed,
  // object, key-place id) alone, so the result does not depend on the threads.
  // `around`: plan around the objects that cannot be picked (none: the
  // static world alone).
  auto pick_all = [&](const std::vector<int>& which, int max_grasps, const std::vector<bool>* around,
                      const char* what) {
    ProgressCounter progress(ctx, what, which.size());
    objsearch::detail::parallel_chunks(which.size(), 1, ctx.threads, [] {}, [&](std::size_t b, std::size_t e) {
      for (std::size_t w = b; w < e; ++w) {
        const int i = which[w];
        if (around) {
          std::vector<int> obstacles;
          std::string world_key;
          for (int j = 0; j < n; ++j)
            if (j != i && (*around)[j]) {
              obstacles.push_back(j);
              world_key += object_keys[j];
            }
          // Built only when some pick is not in the cache.
          std::optional<motion::StaticWorld> around_world;
          auto plan_world = [&]() -> const motion::StaticWorld& {
            if (!around_world) around_world.emplace(scene, obstacles);
            return *around_world;
          };
          ObjectPicks again = pick_object(i, max_grasps, plan_world, world_key, around);
          if (again.keyplace >= 0) out[i] = std::move(again);  // else the first round's reason stands
        } else {
          out[i] = pick_object(i, max_grasps, [&]() -> const motion::StaticWorld& { return world; }, "", nullptr);
        }
        progress.step();
      }
    });
  };
  std::vector<int> all(n);
  for (int i = 0; i < n; ++i) all[i] = i;
  pick_all(all, options.picks.max_grasps, nullptr, "pick motions");
  // Objects with motions that wait for ever on each other (every kept
  // motion passes through a neighbour that cannot be picked): plan again
  // around every such neighbour, as if it were furniture, keeping more
  // motions. A motion through one of them could never be taken, so none
  // is lost; the new motions' swept volumes miss them (the swept check
  // below still decides what blocks what).
  if (options.picks.retry_grasps > options.picks.max_grasps) {
    const std::vector<bool> stuck = unpickable_objects(out);
    std::vector<int> blocked;
    for (int i = 0; i < n; ++i)
      if (stuck[i] && out[i].keyplace >= 0) blocked.push_back(i);
    report.objects_replanned = blocked.size();
    if (!blocked.empty())
      pick_all(blocked, options.picks.retry_grasps, &stuck, "pick motions (blocked objects)");
  }
  for (int i = 0; i < n; ++i) {
    report.seconds_swept += swept_seconds[i];
    report.seconds_pick_ik += ik_seconds[i];
    report.seconds_pick_ompl += ompl_seconds[i];
    report.pick_queries_planned += planned_count[i];
    report.pick_queries_reused += reused_count[i];
  }
  return out;
}

std::vector<std::vector<int>> minimal_sets(std::vector<std::vector<int>> sets) {
  std::sort(sets.begin(), sets.end(), [](const std::vector<int>& a, const std::vector<int>& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  std::vector<std::vector<int>> out;
  for (auto& s : sets) {
    const bool covered = std::any_of(out.begin(), out.end(), [&](const std::vector<int>& k) {
      return std::includes(s.begin(), s.end(), k.begin(), k.end());
    });
    if (!covered) out.push_back(std::move(s));
  }
  return out;
}

std::vector<std::vector<int>> blocker_sets(std::vector<int> objects,
                                           const std::vector<const std::vector<std::vector<int>>*>& cells, int i,
                                           std::size_t cap) {
  std::sort(objects.begin(), objects.end());
  objects.erase(std::unique(objects.begin(), objects.end()), objects.end());
  std::vector<std::vector<int>> ways{objects};
  for (const auto* sets : cells) {
    std::vector<std::vector<int>> next;
    for (const auto& way : ways)
      for (const auto& s : *sets) {
        std::vector<int> u;
        std::set_union(way.begin(), way.end(), s.begin(), s.end(), std::back_inserter(u));
        next.push_back(std::move(u));
      }
    ways = minimal_sets(std::move(next));
    if (ways.size() > cap) ways.resize(cap);
  }
  for (auto& way : ways) way.erase(std::remove(way.begin(), way.end(), i), way.end());
  return minimal_sets(std::move(ways));
}

std::vector<bool> dominated_grasps(const std::vector<Grasp>& grasps) {
  std::vector<bool> dominated(grasps.size(), false);
  for (std::size_t a = 0; a < grasps.size(); ++a)
    for (std::size_t b = 0; b < grasps.size() && !dominated[a]; ++b) {
      if (a == b || dominated[b]) continue;
      const Grasp &ga = grasps[a], &gb = grasps[b];
      const bool subset = std::includes(ga.blocked_by.begin(), ga.blocked_by.end(), gb.blocked_by.begin(),
                                        gb.blocked_by.end());
      const bool same = ga.blocked_by == gb.blocked_by && ga.time == gb.time;
      if (subset && gb.time <= ga.time && (!same || b < a)) dominated[a] = true;
    }
  return dominated;
}

std::vector<bool> unpickable_objects(const std::vector<ObjectPicks>& picks) {
  const std::size_t n = picks.size();
  std::vector<bool> pickable(n, false);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (pickable[i] || picks[i].keyplace < 0) continue;
      for (const auto& g : picks[i].grasps) {
        bool free = true;
        for (int b : g.blocked_by) free = free && pickable[b];
        if (free) {
          pickable[i] = changed = true;
          break;
        }
      }
    }
  }
  std::vector<bool> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = !pickable[i];
  return out;
}

}  // namespace objsearch::builder::detail

namespace objsearch::builder::detail {

double horizontal_reach(const robot::RobotModel& robot) {
  return robot.arm_base_pose(Eigen::Vector3d::Zero()).translation().head<2>().norm() + robot.arm_reach();
}

bool grasp_reachable(const robot::RobotModel& robot, const motion::StaticWorld& world, const Eigen::Vector3d& base,
                     const geometry::Shape& object, const geometry::Pose& object_pose,
                     const motion::PickOptions& options) {
  motion::PickOptions screen = options;
  screen.ik.restarts = std::min(screen.ik.restarts, 4);  // a screening test: plan_picks tries harder
  return motion::has_free_grasp(robot, world, base, object, object_pose, screen);
}

}  // namespace objsearch::builder::detail
