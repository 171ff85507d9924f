#include "objsearch/builder/problem_builder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "objsearch/error.hpp"
#include "objsearch/motion/static_world.hpp"
#include "objsearch/problem/validate.hpp"
#include "objsearch/robot/robot_file.hpp"
#include "scene_objects.hpp"
#include "stages.hpp"

namespace objsearch::builder {
namespace {

using geometry::Vec3;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string where(const geometry::Scene& s) { return s.source.empty() ? s.name : s.source; }

/// The problem's key-places in order, with their floor positions: the start,
/// then the key-places, except in Dogar's setting (one container key-place
/// and nothing else), where the robot starts at that key-place and never
/// drives (docs/problem-format.md). `offset` maps a key-place set index
/// to a problem index.
struct ProblemKeyplaces {
  std::vector<Keyplace> keyplaces;
  std::vector<Eigen::Vector2d> positions;
  int offset = 0;
};

ProblemKeyplaces problem_keyplaces(const geometry::Scene& scene, const std::vector<perception::KeyplaceCamera>& kps) {
  ProblemKeyplaces out;
  const bool dogar = kps.size() == 1 && kps[0].container >= 0;
  out.offset = dogar ? 0 : 1;
  if (!dogar) {
    out.keyplaces.push_back({"start", KeyplaceKind::Start});
    out.positions.emplace_back(scene.start.x(), scene.start.y());
  }
  for (const auto& k : kps) {
    out.keyplaces.push_back({k.id, k.container >= 0 ? KeyplaceKind::Container : KeyplaceKind::Viewpoint});
    out.positions.emplace_back(k.x, k.y);
  }
  return out;
}

}  // namespace

struct ProblemBuilder::Cache {
  /// The static world for arm checks: key-place screening and pick motions.
  std::shared_ptr<const motion::StaticWorld> world;
  const std::shared_ptr<const motion::StaticWorld>& static_world(const geometry::Scene& scene) {
    if (!world) world = std::make_shared<const motion::StaticWorld>(scene);
    return world;
  }
  std::optional<perception::CellSet> cells;
  std::optional<perception::RayScene> rays;
  std::optional<keyplaces::KeyplaceSet> keyplaces;
  std::optional<std::vector<std::vector<perception::CellView>>> views;
  std::optional<std::vector<ObjectPicks>> picks;
  /// What the picks stage reuses across reveals (robot picks only).
  std::unique_ptr<detail::PickCache> pick_cache = std::make_unique<detail::PickCache>();
  std::optional<std::vector<Placement>> placements;
  std::optional<motion::BaseMotions> base;
  std::optional<Problem> problem;
  std::vector<int> problem_cells;  ///< per cell: its problem index (-1, -2: dropped), with `problem`
};

ProblemBuilder::ProblemBuilder(geometry::Scene scene, BuildOptions options, RunContext ctx)
    : scene_(std::move(scene)), options_(std::move(options)), ctx_(std::move(ctx)), cache_(std::make_unique<Cache>()) {
  geometry::validate_scene(scene_);
  // What the robot does not know at the start is not in its problem.
  std::vector<geometry::MovableObject> known;
  for (auto& o : scene_.objects) (o.hidden ? hidden_ : known).push_back(std::move(o));
  scene_.objects = known;
  known_ = std::move(known);
  if (!options_.robot) return;
  const robot::RobotModel& robot = *options_.robot;
  // The base drives as a disc: the scene's, or the robot's own footprint
  // when that is wider.
  scene_.floor.robot_radius = std::max(scene_.floor.robot_radius, detail::footprint_radius(robot));
  // The robot's camera link sets the lens height perception uses (its
  // height with the arm at rest and the base on the floor); a head or a
  // torso makes it scan each container (perception/scan.hpp).
  if (robot.camera_link() >= 0) {
    const perception::CameraRig rig = detail::camera_rig(robot);
    scene_.camera.height = rig.rest_height;
    if (rig.scans()) options_.occlusion.rig = options_.keyplaces.rig = rig;
  }
  // A robot description's own speeds over the builder's defaults.
  if (robot.speeds().given) {
    options_.picks.joint_speed = robot.speeds().joint;
    options_.picks.prismatic_speed = robot.speeds().prismatic;
    options_.base.speed = robot.speeds().base;
  }
}

ProblemBuilder::~ProblemBuilder() = default;

void ProblemBuilder::set_pick_options(const motion::PickOptions& picks, const motion::SweptOptions& swept,
                                      const SimpleManipulatorOptions& simple) {
  options_.picks = picks;
  options_.swept = swept;
  options_.simple = simple;
  cache_->picks.reset();
  cache_->pick_cache = std::make_unique<detail::PickCache>();
  cache_->placements.reset();
  cache_->problem.reset();
}

void ProblemBuilder::set_placement_options(const PlacementOptions& placement) {
  options_.placement = placement;
  cache_->placements.reset();
  cache_->problem.reset();
}

void ProblemBuilder::set_base_options(const motion::BaseOptions& base) {
  options_.base = base;
  cache_->base.reset();
  cache_->problem.reset();
}

void ProblemBuilder::set_revealed(std::vector<geometry::MovableObject> objects) {
  set_objects(corrections_, std::move(objects));
}

void ProblemBuilder::set_corrections(std::vector<geometry::ObjectCorrection> corrections) {
  set_objects(std::move(corrections), revealed_);
}

void ProblemBuilder::set_objects(std::vector<geometry::ObjectCorrection> corrections,
                                 std::vector<geometry::MovableObject> revealed) {
  geometry::Scene next = scene_;
  next.objects = detail::corrected_objects(scene_, known_, hidden_, revealed, corrections);
  auto revealed_index = [&](const std::string& id) {
    for (std::size_t r = 0; r < revealed.size(); ++r)
      if (revealed[r].id == id) return static_cast<int>(r);
    return -1;
  };
  // validate_scene's size rule applies to what was hidden.
  for (auto& o : next.objects) o.hidden = revealed_index(o.id) >= 0;
  geometry::validate_scene(next);
  // The kept key-places and base motions were placed on the floor without
  // the revealed objects: one that adds to the floor's obstacles (below the
  // robot's height, outside every static's footprint) could stand on them.
  for (const auto& o : next.objects)
    if (const int r = revealed_index(o.id); r >= 0)
      detail::check_on_floor(scene_, o, "set_revealed: revealed object " + std::to_string(r) + " ('" + o.id + "')");
  for (auto& o : next.objects) o.hidden = false;
  scene_ = std::move(next);
  revealed_ = std::move(revealed);
  corrections_ = std::move(corrections);
  // Key-places and base motions stay; what reads the objects is redone
  // (the picks stage reusing, through pick_cache, what they do not change).
  cache_->cells.reset();
  cache_->rays.reset();
  cache_->views.reset();
  cache_->picks.reset();
  cache_->placements.reset();
  cache_->problem.reset();
}

const perception::RayScene& ProblemBuilder::rays() {
  if (!cache_->rays) {
    const auto t0 = Clock::now();
    cache_->rays.emplace(perception::make_ray_scene(scene_));
    report_.seconds_rays = seconds_since(t0);
  }
  return *cache_->rays;
}

std::vector<ObjectView> ProblemBuilder::object_views(int object) {
  if (object < 0 || object >= static_cast<int>(scene_.objects.size()))
    throw Error("object_views: object " + std::to_string(object) + " is not one of the scene's " +
                std::to_string(scene_.objects.size()));
  const auto& kps = keyplaces().keyplaces;
  const geometry::MovableObject& o = scene_.objects[object];
  // One cell of the object's surface samples: seen when all that face the
  // camera are (the target's rule, Dogar Sec. 6).
  perception::CellSet set;
  set.kind = geometry::CellModel::Kind::Poses;
  std::vector<Vec3> points, normals;
  perception::target_samples(o.shape, scene_.cells.samples_per_edge, points, normals);
  perception::Cell cell;
  cell.centre = o.pose.translation();
  cell.container = scene_.container_index(o.container);
  cell.weight = 1.0;
  cell.num_samples = static_cast<std::uint32_t>(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    set.samples.push_back(o.pose * points[i]);
    set.normals.push_back(o.pose.linear() * normals[i]);
  }
  set.cells.push_back(cell);
  RunContext quiet = ctx_;
  quiet.progress = nullptr;
  const auto views = perception::compute_views(scene_, set, kps, rays(), options_.occlusion, quiet);
  const int offset = problem_keyplaces(scene_, kps).offset;
  std::vector<ObjectView> out;
  for (const auto& v : views[0]) {
    ObjectView w{v.keyplace + offset, {}};
    for (int x : v.occluders)
      if (x != object) w.occluders.push_back(x);  // its own surface ends the rays
    out.push_back(std::move(w));
  }
  return out;
}

void ProblemBuilder::set_progress(ProgressCallback progress) { ctx_.progress = std::move(progress); }

void ProblemBuilder::set_termination(const Termination& termination) { ctx_.termination = termination; }

const perception::CellSet& ProblemBuilder::cells() {
  if (!cache_->cells) {
    const auto t0 = Clock::now();
    ctx_.report("cells", 0, 1);
    cache_->cells = perception::make_cells(scene_, options_.cells, ctx_);
    report_.seconds_cells = seconds_since(t0);
    report_.cells_dropped_colliding = cache_->cells->dropped_colliding;
    stages_run_.push_back("cells");
    ctx_.report("cells", 1, 1);
  }
  return *cache_->cells;
}

const keyplaces::KeyplaceSet& ProblemBuilder::keyplaces() {
  if (!cache_->keyplaces) {
    const perception::CellSet& c = cells();
    const perception::RayScene& ray_scene = rays();
    const auto t0 = Clock::now();
    keyplaces::KeyplaceOptions o = options_.keyplaces;
    o.open_min_gain = scene_.open_space.viewpoint_min_gain;
    if (options_.robot && !o.reach_score) {
      // Real reachability: the share of the container's objects with a grasp
      // that IK reaches from (x, y), facing the container.
      const robot::RobotModel& robot = *options_.robot;
      o.reach = detail::horizontal_reach(robot);
      std::shared_ptr<const motion::StaticWorld> world = cache_->static_world(scene_);
      o.reach_score = [this, &robot, world](int ci, double x, double y, double cutoff) {
        const perception::KeyplaceCamera kp{"", x, y, ci};
        const Eigen::Vector3d base = detail::keyplace_base(scene_, kp);
        int total = 0;
        for (const auto& obj : scene_.objects) total += scene_.container_index(obj.container) == ci ? 1 : 0;
        if (total == 0) return 1.0;
        int ok = 0, left = total;
        for (const auto& obj : scene_.objects) {
          if (scene_.container_index(obj.container) != ci) continue;
          --left;
          ok += detail::grasp_reachable(robot, *world, base, obj.shape, obj.pose, options_.picks) ? 1 : 0;
          // Even if every object left is reached, no better than the best so far.
          const double most = static_cast<double>(ok + left) / total;
          if (left > 0 && most <= cutoff) return most;
        }
        return static_cast<double>(ok) / total;
      };
    }
    cache_->keyplaces = keyplaces::compute_keyplaces(scene_, c, ray_scene, o, ctx_);
    report_.seconds_keyplaces = seconds_since(t0);
    report_.viewpoint_samples = cache_->keyplaces->viewpoint_samples;
    report_.open_uncovered = cache_->keyplaces->open_uncovered;
    report_.container_keyplaces = report_.viewpoints = 0;
    for (const auto& k : cache_->keyplaces->keyplaces) (k.container >= 0 ? report_.container_keyplaces : report_.viewpoints)++;
    stages_run_.push_back("keyplaces");
  }
  return *cache_->keyplaces;
}

const std::vector<std::vector<perception::CellView>>& ProblemBuilder::views() {
  if (!cache_->views) {
    const keyplaces::KeyplaceSet& kps = keyplaces();
    const perception::CellSet& c = cells();  // after a reveal, the key-places are kept and these not
    const perception::RayScene& ray_scene = rays();
    const auto t0 = Clock::now();
    perception::OcclusionStats stats;
    cache_->views = perception::compute_views(scene_, c, kps.keyplaces, ray_scene, options_.occlusion, ctx_, &stats);
    report_.seconds_views = seconds_since(t0);
    report_.seconds_trace = stats.trace_seconds;
    report_.segments = stats.segments;
    stages_run_.push_back("views");
  }
  return *cache_->views;
}

const std::vector<ObjectPicks>& ProblemBuilder::picks() {
  if (!cache_->picks) {
    const auto& v = views();
    const auto& kps = keyplaces().keyplaces;
    const auto t0 = Clock::now();
    report_.seconds_swept = report_.seconds_pick_ik = report_.seconds_pick_ompl = 0;
    report_.pick_queries_planned = report_.pick_queries_reused = 0;
    cache_->picks = options_.robot
                        ? detail::robot_picks(scene_, *options_.robot, *cache_->static_world(scene_), cells(), kps, v,
                                              options_, ctx_, report_, cache_->pick_cache.get())
                        : detail::simple_manipulator_picks(scene_, kps, options_.simple);
    report_.seconds_picks = seconds_since(t0);
    stages_run_.push_back("picks");
    if (!options_.robot) ctx_.report("pick motions", 1, 1);
  }
  return *cache_->picks;
}

const std::vector<Placement>& ProblemBuilder::placements() {
  if (!cache_->placements) {
    const auto& p = picks();
    const auto t0 = Clock::now();
    cache_->placements =
        detail::plan_placements(scene_, cells(), keyplaces().keyplaces, views(), p, options_);
    report_.seconds_placement = seconds_since(t0);
    // Only a stage that placed something is named (a scene without
    // surfaces runs as before).
    if (!cache_->placements->empty()) stages_run_.push_back("placements");
  }
  return *cache_->placements;
}

Placement ProblemBuilder::place_now(const ExploredState& state) {
  if (options_.placement.strategy != PlacementOptions::Strategy::explored || scene_.placement_surfaces.empty())
    throw Error(where(scene_) + ": place_now: placement is chosen when picking only with strategy 'explored' and "
                "placement_surfaces (strategy '" + std::string(to_string(options_.placement.strategy)) + "', " +
                std::to_string(scene_.placement_surfaces.size()) + " surfaces)");
  const auto& bounds = placements();
  return detail::place_in_explored(scene_, cells(), keyplaces().keyplaces, picks(), bounds, options_, state);
}

const std::vector<int>& ProblemBuilder::problem_cells() {
  problem();
  return cache_->problem_cells;
}

const motion::BaseMotions& ProblemBuilder::base_motions() {
  if (!cache_->base) {
    const auto& kps = keyplaces().keyplaces;
    const auto t0 = Clock::now();
    const ProblemKeyplaces pk = problem_keyplaces(scene_, kps);
    std::vector<std::string> names;
    for (const Keyplace& k : pk.keyplaces) names.push_back(k.id);
    cache_->base = motion::plan_base_motions(scene_, pk.positions, names, options_.base, ctx_);
    report_.seconds_base = seconds_since(t0);
    report_.base_closures = cache_->base->closures;
    stages_run_.push_back("base");
  }
  return *cache_->base;
}

const Problem& ProblemBuilder::problem() {
  if (cache_->problem) return *cache_->problem;
  const auto& kps = keyplaces().keyplaces;
  views();
  picks();
  placements();
  const auto& base = base_motions();
  ctx_.throw_if_stopped("problem");
  const auto t0 = Clock::now();
  const std::string source = where(scene_);

  Problem p;
  p.name = scene_.name;
  const ProblemKeyplaces pk = problem_keyplaces(scene_, kps);
  p.keyplaces = pk.keyplaces;
  p.start = 0;
  p.travel_time = base.times;
  add_scan_times(p, kps, pk.offset);
  std::vector<int> remap;
  assemble_objects(p, remap);
  assemble_cells(p, remap, pk.offset);
  if (p.cells.empty())
    throw Error(source + ": every cell is unseen from every key-place, in plain view at the start, or behind "
                         "objects that cannot be picked: nothing to search (" +
                report_.loss_summary() + "; " + report_.loss_reasons() + ")");
  report_.keyplace_positions = pk.positions;
  keep_base_paths(base, p.keyplaces.size());
  p.extra_json = meta_json(pk.positions);
  validate(p, source);
  report_.seconds_assemble = seconds_since(t0);
  stages_run_.push_back("problem");
  ctx_.report("done", 1, 1);
  cache_->problem = std::move(p);
  return *cache_->problem;
}

/// Scanning a container on arrival (perception/scan.hpp) takes time: it is
/// added to every drive into its key-place. (The triangle inequality still
/// holds: a detour through another key-place pays that one's scan too.)
void ProblemBuilder::add_scan_times(Problem& p, const std::vector<perception::KeyplaceCamera>& kps, int offset) {
  report_.scan_seconds.assign(p.keyplaces.size(), 0.0);
  for (std::size_t k = 0; k < kps.size(); ++k) {
    const double t =
        perception::scan_time(perception::scan_placements(scene_, kps[k], options_.occlusion.rig), options_.occlusion.rig);
    const std::size_t to = k + offset;
    report_.scan_seconds[to] = t;
    if (t <= 0) continue;
    for (std::size_t from = 0; from < p.keyplaces.size(); ++from)
      if (from != to) p.travel_time[from][to] += t;
  }
}

/// The route behind each travel time (the closure's detours joined).
void ProblemBuilder::keep_base_paths(const motion::BaseMotions& base, std::size_t k) {
  report_.base_paths.assign(k * k, {});
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = a + 1; b < k; ++b) report_.base_paths[a * k + b] = motion::base_route(base, a, b);
}

/// Objects that can never be picked leave the problem (remap[i] = -1); the
/// others keep their possible grasps (a grasp waiting on a stuck object is
/// impossible).
void ProblemBuilder::assemble_objects(Problem& p, std::vector<int>& remap) {
  const auto& picks_ = *cache_->picks;
  const std::vector<bool> stuck = detail::unpickable_objects(picks_);
  const std::size_t n = scene_.objects.size();
  const int offset = problem_keyplaces(scene_, cache_->keyplaces->keyplaces).offset;
  remap.assign(n, -1);
  report_.objects = n;
  report_.objects_unpickable.clear();
  report_.unpickable_reasons.clear();
  for (std::size_t i = 0; i < n; ++i) {
    if (stuck[i]) {
      report_.objects_unpickable.push_back(scene_.objects[i].id);
      report_.unpickable_reasons.push_back(picks_[i].keyplace >= 0 ? detail::kBlockedReason
                                           : picks_[i].failure != motion::PickFailure::none
                                               ? to_string(picks_[i].failure)
                                               : "no pick from its container's key-places");
      continue;
    }
    remap[i] = static_cast<int>(p.objects.size());
    Object o;
    o.id = scene_.objects[i].id;
    o.keyplace = picks_[i].keyplace + offset;
    p.objects.push_back(std::move(o));
  }
  report_.grasps = 0;
  report_.pick_motions.clear();
  report_.placements.clear();
  std::vector<const Placement*> placed(n, nullptr);
  for (const Placement& pl : *cache_->placements) placed[pl.object] = &pl;
  const auto& kps = cache_->keyplaces->keyplaces;
  for (std::size_t i = 0; i < n; ++i) {
    if (remap[i] < 0) continue;
    Object& o = p.objects[remap[i]];
    // With a robot, motions[k] is the motion behind grasps[k].
    const bool with_motions = picks_[i].motions.size() == picks_[i].grasps.size() && !picks_[i].motions.empty();
    for (std::size_t k = 0; k < picks_[i].grasps.size(); ++k) {
      const Grasp& g = picks_[i].grasps[k];
      Grasp h;
      h.time = g.time;
      // Every pick ends with its placement (Dogar Sec. 7): its time is the pick's.
      if (placed[i]) h.time += placed[i]->seconds[k];
      bool possible = true;
      for (int b : g.blocked_by) {
        possible = possible && remap[b] >= 0;
        if (remap[b] >= 0) h.blocked_by.push_back(remap[b]);
      }
      if (!possible) continue;
      if (with_motions)
        report_.pick_motions.push_back({remap[i], static_cast<int>(o.grasps.size()),
                                        detail::keyplace_base(scene_, kps[picks_[i].keyplace]), picks_[i].motions[k]});
      if (placed[i]) {
        if (o.grasps.empty())
          report_.placements.push_back({remap[i], placed[i]->surface, placed[i]->pose, {}});
        report_.placements.back().seconds.push_back(placed[i]->seconds[k]);
      }
      o.grasps.push_back(std::move(h));
    }
    o.has_grasp_list = o.grasps.size() > 1;
    report_.grasps += o.grasps.size();
  }
}

/// Cells that some key-place sees, with the views that remain possible
/// (those needing a stuck object go, like the static world they are part
/// of now). A cell in plain view at the start cannot hide the target; one
/// left without views cannot be searched. Both are counted, not kept.
void ProblemBuilder::assemble_cells(Problem& p, const std::vector<int>& remap, int offset) {
  const perception::CellSet& cells_ = *cache_->cells;
  const auto& views_ = *cache_->views;
  report_.weight_total = report_.weight_unseen = report_.weight_seen_at_start = report_.weight_unreachable = 0;
  report_.cells_unseen = report_.cells_seen_at_start = report_.cells_unreachable = 0;
  report_.cell_centres.clear();
  report_.cell_occluded.clear();
  report_.containers.assign(scene_.containers.size() + 1, {});
  for (std::size_t c = 0; c < scene_.containers.size(); ++c) report_.containers[c].id = scene_.containers[c].id;
  report_.containers.back().id = "open space";
  cache_->problem_cells.assign(cells_.cells.size(), -2);
  for (std::size_t i = 0; i < cells_.cells.size(); ++i) {
    const double w = cells_.cells[i].weight;
    const int ci = cells_.cells[i].container;
    BuildReport::ContainerWeights& where = report_.containers[ci < 0 ? scene_.containers.size() : ci];
    report_.weight_total += w;
    where.total += w;
    if (views_[i].empty()) {
      ++report_.cells_unseen;
      report_.weight_unseen += w;
      where.unseen += w;
      continue;
    }
    Cell c;
    c.weight = w;
    bool seen_at_start = false;
    for (const auto& v : views_[i]) {
      View view{v.keyplace + offset, {}};
      bool possible = true;
      for (int o : v.occluders) {
        possible = possible && remap[o] >= 0;
        if (remap[o] >= 0) view.occluders.push_back(remap[o]);
      }
      if (!possible) continue;
      seen_at_start = seen_at_start || (view.keyplace == p.start && view.occluders.empty());
      c.views.push_back(std::move(view));
    }
    if (seen_at_start) {
      cache_->problem_cells[i] = -1;
      ++report_.cells_seen_at_start;
      report_.weight_seen_at_start += w;
      continue;
    }
    if (c.views.empty()) {
      ++report_.cells_unreachable;
      report_.weight_unreachable += w;
      where.unreachable += w;
      continue;
    }
    cache_->problem_cells[i] = static_cast<int>(p.cells.size());
    p.cells.push_back(std::move(c));
    report_.cell_centres.push_back(cells_.cells[i].centre);
    bool hidden = true;
    for (const View& v : p.cells.back().views) hidden = hidden && !v.occluders.empty();
    report_.cell_occluded.push_back(hidden);
  }
  report_.weight_total += cells_.dropped_colliding_weight;
  report_.cells = p.cells.size();
}

/// The problem's `meta`: what it was built from and what was left out.
std::string ProblemBuilder::meta_json(const std::vector<Eigen::Vector2d>& positions) const {
  nlohmann::json meta = {
      {"built_from", where(scene_)},
      {"cell_model", scene_.cells.kind == geometry::CellModel::Kind::Voxels ? "voxels" : "poses"},
      {"cells", report_.cells},
      {"cells_dropped_colliding", report_.cells_dropped_colliding},
      {"cells_unseen", report_.cells_unseen},
      {"cells_seen_at_start", report_.cells_seen_at_start},
      {"cells_unreachable", report_.cells_unreachable},
      {"weight_seen_at_start", report_.weight_seen_at_start},
      {"weight_unseen", report_.weight_unseen},
      {"weight_unreachable", report_.weight_unreachable},
      {"objects_unpickable", report_.objects_unpickable},
      {"open_space_uncovered", report_.open_uncovered},
      {"seed", ctx_.seed},
      {"robot", options_.robot ? options_.robot->name() : std::string("simple-manipulator")},
      {"motion_model", options_.robot ? "OMPL pick motions (RRTConnect + simplification), certified swept-volume "
                                        "accessibility, OMPL base motions"
                                      : "simple manipulator (straight gripper), OMPL base motions"},
      {"keyplace_positions", nlohmann::json::array()}};
  for (const auto& q : positions) meta["keyplace_positions"].push_back({q.x(), q.y()});
  return nlohmann::json{{"meta", meta}}.dump();
}

std::shared_ptr<const robot::RobotModel> robot_for(const geometry::RobotSpec& spec,
                                                   const std::vector<std::string>& search_paths) {
  switch (spec.kind) {
    case geometry::RobotSpec::Kind::Simple: return nullptr;
    case geometry::RobotSpec::Kind::Default: return std::make_shared<const robot::RobotModel>(robot::RobotModel::default_robot());
    case geometry::RobotSpec::Kind::File:
      return std::make_shared<const robot::RobotModel>(robot::load_robot(robot::read_robot_file(spec.urdf, search_paths)));
    case geometry::RobotSpec::Kind::Urdf: {
      robot::RobotOptions o;
      o.base_link = spec.base_link;
      o.tool_frame = spec.tool_frame;
      o.camera_link = spec.camera_link;
      o.search_paths = search_paths;
      return std::make_shared<const robot::RobotModel>(robot::RobotModel::load(spec.urdf, o));
    }
  }
  return nullptr;
}

std::shared_ptr<const robot::RobotModel> robot_named(const std::string& name, const geometry::Scene& scene,
                                                     const std::vector<std::string>& search_paths) {
  geometry::RobotSpec spec = scene.robot;
  if (name == "simple") spec.kind = geometry::RobotSpec::Kind::Simple;
  else if (name == "default") spec.kind = geometry::RobotSpec::Kind::Default;
  else if (name.empty()) throw Error("robot: the name is empty (scene, default, simple or a URDF file)");
  else if (name != "scene")
    spec = {robot::is_robot_file(name) ? geometry::RobotSpec::Kind::File : geometry::RobotSpec::Kind::Urdf, name, "", "", ""};
  return robot_for(spec, search_paths);
}

Problem build_problem(const geometry::Scene& scene, const BuildOptions& options, const RunContext& ctx,
                      BuildReport* report) {
  ProblemBuilder b(scene, options, ctx);
  Problem p = b.problem();
  if (report) *report = b.report();
  return p;
}

}  // namespace objsearch::builder
