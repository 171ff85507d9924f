// The placement stage (docs/execution.md, "Placement"): after the picks,
// where each object goes and the seconds that adds to its grasps. The
// times must be known before the order is (Dogar Sec. 7), so a surface
// placement is judged against the whole search still to come: every cell
// unexplored, every other object unmoved, every other placement taken.
#include <algorithm>
#include <cmath>
#include <sstream>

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

/// The world of a surface placement: the whole search still to come.
PlacementWorld surface_world(const geometry::Scene& scene, const perception::CellSet& cells,
                             const std::vector<perception::KeyplaceCamera>& kps, const std::vector<ObjectPicks>& picks,
                             const BuildOptions& options) {
  PlacementWorld w;
  const double r = cell_radius(scene);
  for (const auto& c : cells.cells) w.unexplored.push_back({c.centre, r});
  w.unexplored_samples = cells.samples;
  group_samples(w);
  for (const auto& kp : kps)
    for (const auto& p : perception::scan_placements(scene, kp, options.occlusion.rig)) w.cameras.push_back(p.position);
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (!options.robot) {
      const SimpleSweep s = simple_sweep(scene, static_cast<int>(i), kps, options.simple);
      if (s.keyplace >= 0) w.sweeps.push_back(s.box);
    }
    w.obstacles.push_back({std::make_shared<const geometry::CollisionShape>(scene.objects[i].shape), scene.objects[i].pose});
  }
  for (const auto& st : scene.statics)
    w.obstacles.push_back({std::make_shared<const geometry::CollisionShape>(st.shape), st.pose});
  if (options.robot) {
    // The arm's motions (both ways, carrying on the way back) against the box.
    auto robot = std::make_shared<motion::SweptRobot>(*options.robot);
    auto carried = std::make_shared<std::vector<geometry::CollisionShape>>();
    for (const auto& o : scene.objects) carried->emplace_back(o.shape);
    const motion::SweptOptions swept = options.swept;
    w.meets_arm = [robot, carried, &scene, &kps, &picks, swept](const geometry::OrientedBox& box) {
      const geometry::CollisionShape shape(geometry::Shape::box(box.size));
      const std::vector<motion::SweptObstacle> obstacle{{&shape, box.pose, 0}};
      for (std::size_t i = 0; i < picks.size(); ++i) {
        if (picks[i].keyplace < 0) continue;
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

/// Candidate poses of object o on a surface: its rotation kept, resting on
/// the surface (lifted by the clearance), its box inside the rectangle, on
/// a grid; nearest to where it stood first.
std::vector<geometry::Pose> candidates(const geometry::MovableObject& o, const geometry::PlacementSurface& s,
                                       const PlacementOptions& opt) {
  const geometry::Aabb lb = o.shape.local_bounds();
  // The object's box in the surface frame, about its origin.
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  const Eigen::Matrix3d rel = s.pose.linear().transpose() * o.pose.linear();
  for (int k = 0; k < 8; ++k) {
    const Vec3 q = rel * Vec3(k & 1 ? lb.hi.x() : lb.lo.x(), k & 2 ? lb.hi.y() : lb.lo.y(), k & 4 ? lb.hi.z() : lb.lo.z());
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  std::vector<geometry::Pose> out;
  const double hx = s.size.x() / 2, hy = s.size.y() / 2;
  if (hi.x() - lo.x() > s.size.x() || hi.y() - lo.y() > s.size.y()) return out;
  for (double x = -hx - lo.x(); x <= hx - hi.x() + 1e-12; x += opt.grid_step)
    for (double y = -hy - lo.y(); y <= hy - hi.y() + 1e-12; y += opt.grid_step) {
      geometry::Pose p = o.pose;
      p.translation() = s.pose * Vec3(x, y, opt.clearance - lo.z());
      out.push_back(p);
    }
  const Vec3 from = o.pose.translation();
  std::stable_sort(out.begin(), out.end(), [&](const geometry::Pose& a, const geometry::Pose& b) {
    return (a.translation() - from).squaredNorm() < (b.translation() - from).squaredNorm();
  });
  return out;
}

std::vector<Placement> on_surfaces(const geometry::Scene& scene, const perception::CellSet& cells,
                                   const std::vector<perception::KeyplaceCamera>& kps,
                                   const std::vector<ObjectPicks>& picks, const BuildOptions& options) {
  const PlacementOptions& opt = options.placement;
  PlacementWorld world = surface_world(scene, cells, kps, picks, options);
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
        geometry::OrientedBox box = bounding_box(o.shape, p);
        box.size += Vec3::Constant(opt.clearance);  // kept apart from its neighbours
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

/// The paper's special case: put back where it was, after looking. Sound
/// only when the object hides nothing the robot has not seen by then
/// (every cell it occludes, alone, is seen from the key-place it is picked
/// at) and blocks nothing.
std::vector<Placement> put_back(const geometry::Scene& scene, const std::vector<std::vector<perception::CellView>>& views,
                                const std::vector<perception::KeyplaceCamera>& kps, const std::vector<ObjectPicks>& picks,
                                const BuildOptions& options) {
  const std::string where = scene.source.empty() ? scene.name : scene.source;
  const std::string why = " (Dogar Sec. 7: putting objects back is safe without accessibility relations and joint "
                          "occlusions; other scenes need placement surfaces: strategy 'surfaces')";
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
  if (opt.strategy == PlacementOptions::Strategy::explored) return put_back(scene, views, kps, picks, options);
  if (scene.placement_surfaces.empty()) return {};
  return on_surfaces(scene, cells, kps, picks, options);
}

}  // namespace objsearch::builder::detail
