// The placement stage (docs/execution.md, "Placement"): after the picks,
// where each object goes and the seconds that adds to its grasps. The
// times must be known before the order is (Dogar Sec. 7), so a surface
// placement is judged against the whole search still to come: every cell
// unexplored, every other object unmoved, every other placement taken.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "objsearch/builder/placement.hpp"
#include "objsearch/error.hpp"
#include "objsearch/motion/swept_volume.hpp"
#include "objsearch/perception/scan.hpp"
#include "stages.hpp"

namespace objsearch::builder::detail {

using geometry::Vec3;

namespace {

/// The ball around a cell's centre that holds all of it: a voxel's
/// half-diagonal; for a target pose, the farthest corner of the target's
/// bounds from its origin (the centre is the pose's origin or the bounds'
/// centre, and both balls hold the target).
double cell_radius(const geometry::Scene& scene) {
  if (scene.cells.kind == geometry::CellModel::Kind::Voxels) return scene.cells.voxel_size * std::sqrt(3.0) / 2;
  const geometry::Aabb b = scene.target.local_bounds();
  double r = 0;
  for (int k = 0; k < 8; ++k)
    r = std::max(r, Vec3(k & 1 ? b.hi.x() : b.lo.x(), k & 2 ? b.hi.y() : b.lo.y(), k & 4 ? b.hi.z() : b.lo.z()).norm());
  return r;
}

/// The box a placed object keeps free: its bounding box grown by the
/// clearance (kept apart from its neighbours).
geometry::OrientedBox placed_box(const geometry::Shape& shape, const geometry::Pose& pose, double clearance) {
  geometry::OrientedBox box = bounding_box(shape, pose);
  box.size += Vec3::Constant(clearance);
  return box;
}

/// The world a placement is judged in. Without `state` (a surface place,
/// chosen before the order is known): the whole search still to come,
/// every cell unexplored, every object unmoved and standing. With it (a
/// place chosen when picking): the cells not explored, the objects not
/// moved (standing, their picks still to come), the moved ones where they
/// stand now, and the surface places of the objects not moved yet kept
/// free (each must stay a feasible fallback).
PlacementWorld placement_world(const geometry::Scene& scene, const perception::CellSet& cells,
                               const std::vector<perception::KeyplaceCamera>& kps, const std::vector<ObjectPicks>& picks,
                               const BuildOptions& options, const ExploredState* state = nullptr,
                               const std::vector<Placement>* bounds = nullptr) {
  PlacementWorld w;
  const double r = cell_radius(scene);
  if (!state) {
    for (const auto& c : cells.cells) w.unexplored.push_back({c.centre, r});
    w.unexplored_samples = cells.samples;
  } else {
    for (std::size_t c = 0; c < cells.cells.size(); ++c) {
      if (state->explored[c]) continue;
      const perception::Cell& cell = cells.cells[c];
      w.unexplored.push_back({cell.centre, r});
      w.unexplored_samples.insert(w.unexplored_samples.end(), cells.samples.begin() + cell.first_sample,
                                  cells.samples.begin() + cell.first_sample + cell.num_samples);
    }
  }
  group_samples(w);
  for (const auto& kp : kps)
    for (const auto& p : perception::scan_placements(scene, kp, options.occlusion.rig)) w.cameras.push_back(p.position);
  // Picks still to come: every object's (no state), or the unmoved ones'.
  std::vector<bool> to_come(scene.objects.size(), true);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const bool moved = state && state->moved[i];
    to_come[i] = !moved;
    if (!options.robot && !moved) {
      const SimpleSweep s = simple_sweep(scene, static_cast<int>(i), kps, options.simple);
      if (s.keyplace >= 0) w.sweeps.push_back(s.box);
    }
    if (state && static_cast<int>(i) == state->object) continue;  // in the gripper
    w.obstacles.push_back({std::make_shared<const geometry::CollisionShape>(scene.objects[i].shape),
                           moved ? state->stands[i] : scene.objects[i].pose});
  }
  for (const auto& st : scene.statics)
    w.obstacles.push_back({std::make_shared<const geometry::CollisionShape>(st.shape), st.pose});
  if (state && bounds)
    for (const Placement& b : *bounds)
      if (!state->moved[b.object]) {
        const geometry::OrientedBox box = placed_box(scene.objects[b.object].shape, b.pose, options.placement.clearance);
        w.obstacles.push_back({std::make_shared<const geometry::CollisionShape>(geometry::Shape::box(box.size)), box.pose});
      }
  if (options.robot) {
    // The arm's motions still to come (both ways, carrying on the way back) against the box.
    auto robot = std::make_shared<motion::SweptRobot>(*options.robot);
    auto carried = std::make_shared<std::vector<geometry::CollisionShape>>();
    for (const auto& o : scene.objects) carried->emplace_back(o.shape);
    const motion::SweptOptions swept = options.swept;
    w.meets_arm = [robot, carried, &scene, &kps, &picks, swept, to_come](const geometry::OrientedBox& box) {
      const geometry::CollisionShape shape(geometry::Shape::box(box.size));
      const std::vector<motion::SweptObstacle> obstacle{{&shape, box.pose, 0}};
      for (std::size_t i = 0; i < picks.size(); ++i) {
        if (picks[i].keyplace < 0 || !to_come[i]) continue;
        const Eigen::Vector3d base = keyplace_base(scene, kps[picks[i].keyplace]);
        for (const auto& m : picks[i].motions) {
          if (!motion::swept_hits(*robot, base, m.approach, obstacle, {}, swept).empty()) return true;
          const motion::Carried c{&(*carried)[i], m.object_in_tool};
          if (!motion::swept_hits(*robot, base, m.retreat, obstacle, c, swept).empty()) return true;
        }
      }
      return false;
    };
  }
  return w;
}

/// The object's box, its rotation kept, in the frame `frame` (rotation
/// only), about its origin: {lo, hi}.
std::pair<Vec3, Vec3> box_in_frame(const geometry::MovableObject& o, const Eigen::Matrix3d& frame) {
  const geometry::Aabb lb = o.shape.local_bounds();
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  const Eigen::Matrix3d rel = frame.transpose() * o.pose.linear();
  for (int k = 0; k < 8; ++k) {
    const Vec3 q = rel * Vec3(k & 1 ? lb.hi.x() : lb.lo.x(), k & 2 ? lb.hi.y() : lb.lo.y(), k & 4 ? lb.hi.z() : lb.lo.z());
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  return {lo, hi};
}

/// Nearest to `from` first (a stable sort: grid order among equals).
void nearest_first(std::vector<geometry::Pose>& poses, const Vec3& from) {
  std::stable_sort(poses.begin(), poses.end(), [&](const geometry::Pose& a, const geometry::Pose& b) {
    return (a.translation() - from).squaredNorm() < (b.translation() - from).squaredNorm();
  });
}

/// Candidate poses of object o on a surface: its rotation kept, resting on
/// the surface (lifted by the clearance), its box inside the rectangle, on
/// a grid; nearest to where it stood first.
std::vector<geometry::Pose> candidates(const geometry::MovableObject& o, const geometry::PlacementSurface& s,
                                       const PlacementOptions& opt) {
  const auto [lo, hi] = box_in_frame(o, s.pose.linear());
  std::vector<geometry::Pose> out;
  const double hx = s.size.x() / 2, hy = s.size.y() / 2;
  if (hi.x() - lo.x() > s.size.x() || hi.y() - lo.y() > s.size.y()) return out;
  for (double x = -hx - lo.x(); x <= hx - hi.x() + 1e-12; x += opt.grid_step)
    for (double y = -hy - lo.y(); y <= hy - hi.y() + 1e-12; y += opt.grid_step) {
      geometry::Pose p = o.pose;
      p.translation() = s.pose * Vec3(x, y, opt.clearance - lo.z());
      out.push_back(p);
    }
  nearest_first(out, o.pose.translation());
  return out;
}

std::vector<Placement> on_surfaces(const geometry::Scene& scene, const perception::CellSet& cells,
                                   const std::vector<perception::KeyplaceCamera>& kps,
                                   const std::vector<ObjectPicks>& picks, const BuildOptions& options) {
  const PlacementOptions& opt = options.placement;
  PlacementWorld world = placement_world(scene, cells, kps, picks, options);
  std::vector<Placement> out;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = scene.objects[i];
    if (picks[i].grasps.empty()) continue;  // never picked: never placed
    int rejected[4] = {0, 0, 0, 0};
    std::size_t tried = 0;
    bool done = false;
    for (const auto& s : scene.placement_surfaces) {
      for (const geometry::Pose& p : candidates(o, s, opt)) {
        ++tried;
        const geometry::OrientedBox box = placed_box(o.shape, p, opt.clearance);
        const int v = placement_violations(world, box, true);
        if (v != 0) {
          for (int b = 0; b < 4; ++b) rejected[b] += (v >> b) & 1;
          continue;
        }
        Placement pl;
        pl.object = static_cast<int>(i);
        pl.surface = s.id;
        pl.pose = p;
        // Carry there, set down, come back: straight lines at opt.speed.
        const double d = (p.translation() - o.pose.translation()).norm();
        pl.seconds.assign(picks[i].grasps.size(), 2 * d / opt.speed + opt.place_time);
        world.obstacles.push_back({std::make_shared<const geometry::CollisionShape>(geometry::Shape::box(box.size)), box.pose});
        out.push_back(std::move(pl));
        done = true;
        break;
      }
      if (done) break;
    }
    if (!done) {
      std::ostringstream m;
      m << (scene.source.empty() ? scene.name : scene.source) << ": placement_surfaces: no place for object '" << o.id
        << "' (" << tried << " candidate poses on " << scene.placement_surfaces.size()
        << " surfaces; rejected first for filling unexplored volume " << rejected[0] << ", occluding it " << rejected[1]
        << ", blocking a pick " << rejected[2] << ", meeting an object or static " << rejected[3]
        << "): add or enlarge a surface away from the containers and the robot's reach into them";
      throw Error(m.str());
    }
  }
  return out;
}

/// Candidate poses of object o in the explored space of its container: its
/// rotation kept, lifted by the clearance (as on a surface), moved within
/// the region of its container that holds its origin (its box inside the
/// region's rectangle), on a grid through its own pose; nearest first, none
/// farther than `reach`.
std::vector<geometry::Pose> in_container(const geometry::Scene& scene, const geometry::MovableObject& o,
                                         const PlacementOptions& opt, double reach) {
  std::vector<geometry::Pose> out;
  const int ci = scene.container_index(o.container);
  if (ci < 0) return out;
  for (const geometry::OrientedBox& region : scene.containers[ci].regions) {
    const Vec3 at = region.pose.inverse() * o.pose.translation();
    if ((at.cwiseAbs() - region.size / 2).maxCoeff() > 1e-9) continue;
    const auto [lo, hi] = box_in_frame(o, region.pose.linear());
    const double hx = region.size.x() / 2, hy = region.size.y() / 2;
    const int steps = static_cast<int>(std::ceil(reach / opt.grid_step));
    for (int i = -steps; i <= steps; ++i)
      for (int j = -steps; j <= steps; ++j) {
        const double x = at.x() + i * opt.grid_step, y = at.y() + j * opt.grid_step;
        if (x + lo.x() < -hx - 1e-12 || x + hi.x() > hx + 1e-12 || y + lo.y() < -hy - 1e-12 || y + hi.y() > hy + 1e-12)
          continue;
        geometry::Pose p = o.pose;
        p.translation() = region.pose * Vec3(x, y, at.z()) + opt.clearance * region.pose.linear().col(2);
        if ((p.translation() - o.pose.translation()).norm() <= reach + 1e-12) out.push_back(p);
      }
    break;
  }
  nearest_first(out, o.pose.translation());
  return out;
}

/// The paper's special case: put back where it was, after looking. Sound
/// only when the object hides nothing the robot has not seen by then
/// (every cell it occludes, alone, is seen from the key-place it is picked
/// at) and blocks nothing.
std::vector<Placement> put_back(const geometry::Scene& scene, const std::vector<std::vector<perception::CellView>>& views,
                                const std::vector<perception::KeyplaceCamera>& kps, const std::vector<ObjectPicks>& picks,
                                const BuildOptions& options) {
  const std::string where = scene.source.empty() ? scene.name : scene.source;
  const std::string why = " (Dogar Sec. 7: putting objects back is safe without accessibility relations and joint "
                          "occlusions; in other scenes explored space is re-used only beside placement surfaces, "
                          "whose places bound the times: name some in the scene)";
  for (std::size_t i = 0; i < picks.size(); ++i)
    for (const auto& g : picks[i].grasps)
      if (!g.blocked_by.empty())
        throw Error(where + ": placement 'explored': object '" + scene.objects[i].id + "' is blocked by '" +
                    scene.objects[g.blocked_by[0]].id + "', an accessibility relation" + why);
  for (std::size_t c = 0; c < views.size(); ++c)
    for (const auto& v : views[c]) {
      if (v.occluders.size() > 1)
        throw Error(where + ": placement 'explored': a cell is hidden jointly by '" + scene.objects[v.occluders[0]].id +
                    "' and '" + scene.objects[v.occluders[1]].id + "' from key-place '" + kps[v.keyplace].id + "'" + why);
      if (v.occluders.size() == 1 && picks[v.occluders[0]].keyplace != v.keyplace)
        throw Error(where + ": placement 'explored': '" + scene.objects[v.occluders[0]].id +
                    "' hides a cell from key-place '" + kps[v.keyplace].id +
                    "' but is picked elsewhere: put back, it would hide it again" + why);
    }
  std::vector<Placement> out;
  for (std::size_t i = 0; i < picks.size(); ++i) {
    if (picks[i].grasps.empty()) continue;
    Placement pl;
    pl.object = static_cast<int>(i);
    pl.pose = scene.objects[i].pose;
    // The arm retraces the grasp's motion; the simple manipulator's grasp
    // time (closing the gripper) is not paid again, the release is place_time.
    for (const auto& g : picks[i].grasps)
      pl.seconds.push_back(g.time - (options.robot ? 0.0 : options.simple.grasp_time) + options.placement.place_time);
    out.push_back(std::move(pl));
  }
  return out;
}

}  // namespace

std::vector<Placement> plan_placements(const geometry::Scene& scene, const perception::CellSet& cells,
                                       const std::vector<perception::KeyplaceCamera>& kps,
                                       const std::vector<std::vector<perception::CellView>>& views,
                                       const std::vector<ObjectPicks>& picks, const BuildOptions& options) {
  const PlacementOptions& opt = options.placement;
  if (!(opt.speed > 0) || !std::isfinite(opt.speed)) throw Error("placement.speed: must be positive, got " + std::to_string(opt.speed));
  if (!(opt.place_time >= 0) || !std::isfinite(opt.place_time))
    throw Error("placement.place_time: must be >= 0, got " + std::to_string(opt.place_time));
  if (!(opt.grid_step > 0) || !std::isfinite(opt.grid_step))
    throw Error("placement.grid_step: must be positive, got " + std::to_string(opt.grid_step));
  if (!(opt.clearance >= 0) || !std::isfinite(opt.clearance))
    throw Error("placement.clearance: must be >= 0, got " + std::to_string(opt.clearance));
  // Explored beside surfaces: the surfaces' places bound the times, and
  // place_in_explored chooses when picking.
  if (opt.strategy == PlacementOptions::Strategy::explored && scene.placement_surfaces.empty())
    return put_back(scene, views, kps, picks, options);
  if (scene.placement_surfaces.empty()) return {};
  return on_surfaces(scene, cells, kps, picks, options);
}

Placement place_in_explored(const geometry::Scene& scene, const perception::CellSet& cells,
                            const std::vector<perception::KeyplaceCamera>& kps, const std::vector<ObjectPicks>& picks,
                            const std::vector<Placement>& bounds, const BuildOptions& options,
                            const ExploredState& state) {
  const std::string where = (scene.source.empty() ? scene.name : scene.source) + ": place_now: ";
  const std::size_t n = scene.objects.size();
  if (state.object < 0 || state.object >= static_cast<int>(n))
    throw Error(where + "object " + std::to_string(state.object) + " is not one of the scene's " + std::to_string(n));
  if (state.explored.size() != cells.cells.size() || state.moved.size() != n || state.stands.size() != n)
    throw Error(where + "the state has " + std::to_string(state.explored.size()) + " cells, " +
                std::to_string(state.moved.size()) + " moved flags and " + std::to_string(state.stands.size()) +
                " poses; the build has " + std::to_string(cells.cells.size()) + " cells and " + std::to_string(n) +
                " objects");
  const geometry::MovableObject& o = scene.objects[state.object];
  if (!state.moved[state.object]) throw Error(where + "'" + o.id + "' is being put down: it must be marked moved");
  const Placement* bound = nullptr;
  for (const Placement& b : bounds)
    if (b.object == state.object) bound = &b;
  if (!bound) throw Error(where + "'" + o.id + "' has no place in the build (it is never picked)");
  const PlacementOptions& opt = options.placement;
  const double bound_s = *std::min_element(bound->seconds.begin(), bound->seconds.end());
  // 2 d / speed + place_time <= the bound.
  const double reach = std::max(0.0, (bound_s - opt.place_time) * opt.speed / 2);
  const PlacementWorld world = placement_world(scene, cells, kps, picks, options, &state, &bounds);
  for (const geometry::Pose& p : in_container(scene, o, opt, reach)) {
    if (placement_violations(world, placed_box(o.shape, p, opt.clearance), true) != 0) continue;
    Placement pl;
    pl.object = state.object;
    pl.pose = p;
    const double d = (p.translation() - o.pose.translation()).norm();
    pl.seconds.assign(bound->seconds.size(), std::min(bound_s, 2 * d / opt.speed + opt.place_time));
    return pl;
  }
  if (const int v = placement_violations(world, placed_box(o.shape, bound->pose, opt.clearance)); v != 0)
    throw Error(where + "'" + o.id + "': its place on surface '" + bound->surface + "' breaks constraint bits " +
                std::to_string(v) + " in this state (an object put down elsewhere than chosen?): no place keeps the "
                "problem's time");
  return *bound;
}

}  // namespace objsearch::builder::detail
