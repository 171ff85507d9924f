#include "objsearch/keyplaces/keyplaces.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "../detail/parallel.hpp"
#include "objsearch/error.hpp"
#include "objsearch/geometry/collision.hpp"

namespace objsearch::keyplaces {
namespace {

using perception::CellSet;
using perception::KeyplaceCamera;
using perception::RayScene;
using Bits = std::vector<std::uint64_t>;

std::size_t count(const Bits& b) {
  std::size_t n = 0;
  for (auto w : b) n += __builtin_popcountll(w);
  return n;
}

/// Which of `cell_ids` the camera at `kp` sees, in any placement of the
/// rig's scan, with only static geometry in the way (objects are what the
/// robot removes; they do not limit coverage).
Bits seen_ignoring_objects(const geometry::Scene& scene, const CellSet& set, const std::vector<std::size_t>& cell_ids,
                           const KeyplaceCamera& kp, const RayScene& rays, int threads,
                           const perception::CameraRig& rig) {
  Bits seen((cell_ids.size() + 63) / 64, 0);
  std::vector<geometry::Vec3> ends;
  std::vector<std::uint32_t> first(cell_ids.size() + 1);
  std::vector<std::uint8_t> ok(cell_ids.size(), 0);
  for (const perception::CameraPlacement& cam : perception::scan_placements(scene, kp, rig)) {
    ends.clear();
    for (std::size_t j = 0; j < cell_ids.size(); ++j) {
      first[j] = static_cast<std::uint32_t>(ends.size());
      const perception::Cell& c = set.cells[cell_ids[j]];
      ok[j] = !(seen[j / 64] >> (j % 64) & 1) && perception::cell_in_view(scene.camera, cam, set, c);
      if (ok[j]) perception::append_facing_samples(set, c, cam.position, ends);
    }
    first[cell_ids.size()] = static_cast<std::uint32_t>(ends.size());
    perception::TraceResult r;
    rays.trace(&cam.position, 1, ends.data(), ends.size(), r, {}, threads);
    for (std::size_t j = 0; j < cell_ids.size(); ++j) {
      if (!ok[j]) continue;
      bool blocked = false;
      for (std::uint32_t s = first[j]; s < first[j + 1]; ++s) blocked = blocked || r.blocked[s];
      if (!blocked) seen[j / 64] |= std::uint64_t{1} << (j % 64);
    }
  }
  return seen;
}

/// How far the base at kp can back away from its container, on free floor
/// (5 cm steps), towards what its scan needs (perception::step_back_needed).
double free_step_back(const geometry::Scene& scene, const FreeFloor& floor, const KeyplaceCamera& kp,
                      const perception::CameraRig& rig) {
  const double needed = perception::step_back_needed(scene, kp, rig);
  if (!(needed > 0)) return 0.0;
  constexpr double kStep = 0.05;
  double ok = 0.0;
  for (double s = kStep;; s += kStep) {
    const double step = std::min(s, needed);
    const Eigen::Vector2d at = perception::stepped_back(scene, kp, step);
    if (!floor.free(at.x(), at.y())) break;
    ok = step;
    if (step >= needed) break;
  }
  return ok;
}

std::string where(const geometry::Scene& scene) {
  return scene.source.empty() ? "scene '" + scene.name + "'" : scene.source;
}


/// A candidate's reach score and the cutoff it was computed under: a value
/// at or under that cutoff may have been cut short (the true one is at most
/// the cutoff), so it stands only while the cutoff is no lower.
struct ReachScore {
  double value = -1.0;  ///< -1: not computed yet
  double cutoff = -1.0;
};

/// With real reachability: among the candidates in order of new coverage
/// (then grid order), the first whose reach score is 1, else the best
/// score among the first `reach_tests` with any new coverage. Scores are
/// cached in `scores` across a container's choices.
std::size_t reachable_choice(const KeyplaceOptions& options, const RunContext& ctx, int ci, const std::vector<KeyplaceCamera>& cand,
                             const std::vector<Bits>& seen, const Bits& covered, const geometry::Vec3& centre,
                             std::vector<ReachScore>& scores) {
  // Reach comes first (Omega^2: every object reachable): candidates that see
  // at least half the best new coverage are tried nearest the container
  // first, by coverage among equals.
  std::vector<std::pair<double, double>> key(cand.size());  // (gain, distance)
  std::vector<std::size_t> order;
  std::vector<char> eligible(cand.size(), 0);
  double max_gain = 0;
  for (std::size_t i = 0; i < cand.size(); ++i) {
    std::size_t gain = 0;
    for (std::size_t w = 0; w < covered.size(); ++w) gain += __builtin_popcountll(seen[i][w] & ~covered[w]);
    key[i] = {static_cast<double>(gain), std::hypot(cand[i].x - centre.x(), cand[i].y - centre.y())};
    max_gain = std::max(max_gain, key[i].first);
    if (gain > 0) order.push_back(i);
  }
  order.erase(std::remove_if(order.begin(), order.end(), [&](std::size_t i) { return key[i].first < 0.5 * max_gain; }),
              order.end());
  for (std::size_t i : order) eligible[i] = 1;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return key[a].second != key[b].second ? key[a].second < key[b].second : key[a].first > key[b].first;
  });
  // At most reach_tests of them, spread evenly from the nearest to the
  // farthest (an arm reaches some objects only from further back than
  // others: the nearest band alone can miss every position that reaches
  // them all).
  const std::size_t tests = std::min<std::size_t>(order.size(), static_cast<std::size_t>(std::max(0, options.reach_tests)));
  if (tests >= 2 && order.size() > tests) {
    std::vector<std::size_t> spread;
    for (std::size_t j = 0; j < tests; ++j) spread.push_back(order[j * (order.size() - 1) / (tests - 1)]);
    order = std::move(spread);
  }
  std::size_t best = cand.size();
  double best_score = -1;
  // Scores are computed a batch at a time in parallel (one per thread), then
  // read in order, so the choice does not depend on the thread count.
  const std::size_t batch = static_cast<std::size_t>(objsearch::detail::resolve_threads(ctx.threads));
  // The cutoff is the best score before the batch; a score cut short by it
  // is at most it, never chosen below, so the choice is the same.
  auto score_all = [&](const std::vector<std::size_t>& which, std::size_t r0, std::size_t r1) {
    const double cutoff = best_score;
    objsearch::detail::parallel_chunks(r1 - r0, 1, ctx.threads, [] {}, [&](std::size_t b, std::size_t e) {
      for (std::size_t r = r0 + b; r < r0 + e; ++r) {
        const std::size_t i = which[r];
        // A score cut short under a higher cutoff is no score here.
        if (scores[i].value < 0 || (scores[i].value <= scores[i].cutoff && scores[i].cutoff > cutoff))
          scores[i] = {options.reach_score(ci, cand[i].x, cand[i].y, cutoff), cutoff};
      }
    });
  };
  for (std::size_t r0 = 0; r0 < tests; r0 += batch) {
    const std::size_t r1 = std::min(tests, r0 + batch);
    score_all(order, r0, r1);
    for (std::size_t r = r0; r < r1; ++r) {
      const std::size_t i = order[r];
      if (scores[i].value >= 1.0 - 1e-12) return i;
      if (scores[i].value > best_score) best = i, best_score = scores[i].value;
    }
  }
  // The spread samples thousands of positions sparsely: from its best, climb
  // while one of the 16 positions two and four grid steps around reaches
  // more (Merom0's fridge: the spread's best reached 7 of 8 objects,
  // positions 0.15-0.25 m from it all 8).
  for (int round = 0; round < options.reach_climb && best < cand.size(); ++round) {
    std::vector<std::size_t> around;
    for (int ring : {2, 4})
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        if (!dx && !dy) continue;
        const double step = ring * options.grid_step;
        const double x = cand[best].x + dx * step, y = cand[best].y + dy * step;
        for (std::size_t i = 0; i < cand.size(); ++i)
          if (eligible[i] && std::abs(cand[i].x - x) < 0.25 * options.grid_step &&
              std::abs(cand[i].y - y) < 0.25 * options.grid_step) {
            around.push_back(i);
            break;
          }
      }
    score_all(around, 0, around.size());
    const std::size_t from = best;
    for (std::size_t i : around)
      if (scores[i].value > best_score + 1e-12) best = i, best_score = scores[i].value;
    if (best_score >= 1.0 - 1e-12 || best == from) break;
  }
  return best;
}

}  // namespace

FreeFloor::FreeFloor(const geometry::Scene& scene) : scene_(&scene) {
  auto add = [&](const geometry::Shape& shape, const geometry::Pose& pose) {
    geometry::Aabb b = geometry::transformed_bounds(shape.local_bounds(), pose);
    if (b.lo.z() < scene.floor.robot_height) obstacles_.push_back(b);
  };
  for (const auto& s : scene.statics) add(s.shape, s.pose);
  for (const auto& o : scene.objects) add(o.shape, o.pose);
  for (const auto& a : scene.floor.areas) bounds_.extend(a.bounds());
}

bool FreeFloor::free(double x, double y) const {
  bool on_floor = false;
  for (const auto& a : scene_->floor.areas) {
    const geometry::Vec3 local = a.pose.inverse() * geometry::Vec3(x, y, a.pose.translation().z());
    on_floor = on_floor || (std::abs(local.x()) <= a.size.x() / 2 && std::abs(local.y()) <= a.size.y() / 2);
  }
  if (!on_floor) return false;
  const double r = scene_->floor.robot_radius;
  for (const auto& b : obstacles_) {
    const double dx = x - std::clamp(x, b.lo.x(), b.hi.x()), dy = y - std::clamp(y, b.lo.y(), b.hi.y());
    if (dx * dx + dy * dy < r * r) return false;
  }
  return true;
}

std::vector<KeyplaceCamera> container_keyplaces(const geometry::Scene& scene, const CellSet& cells,
                                                const RayScene& rays, const KeyplaceOptions& options,
                                                const RunContext& ctx) {
  const FreeFloor floor(scene);
  std::vector<KeyplaceCamera> out;
  for (std::size_t ci = 0; ci < scene.containers.size(); ++ci) {
    const auto& container = scene.containers[ci];
    ctx.throw_if_stopped("container key-places");
    ctx.report("container key-places", ci, scene.containers.size());
    // Cells to score by: every cell of the container, or an even stride.
    std::vector<std::size_t> mine;
    for (std::size_t i = 0; i < cells.cells.size(); ++i)
      if (cells.cells[i].container == static_cast<int>(ci)) mine.push_back(i);
    std::vector<std::size_t> sample;
    const std::size_t stride = std::max<std::size_t>(1, mine.size() / std::max(1, options.score_samples));
    for (std::size_t j = 0; j < mine.size(); j += stride) sample.push_back(mine[j]);
    // Candidates: free grid positions with every region corner in reach.
    geometry::Aabb box;
    std::vector<geometry::Vec3> corners;
    for (const auto& r : container.regions) {
      box.extend(r.bounds());
      for (int k = 0; k < 8; ++k) corners.push_back(r.corner(k));
    }
    const geometry::Vec3 centre = perception::container_centre(scene, static_cast<int>(ci));
    std::vector<KeyplaceCamera> cand;
    const double step = options.grid_step;
    for (double x = std::floor((box.lo.x() - options.reach) / step) * step; x <= box.hi.x() + options.reach; x += step)
      for (double y = std::floor((box.lo.y() - options.reach) / step) * step; y <= box.hi.y() + options.reach; y += step) {
        bool reach = true;
        if (options.reach_score) {  // some point of the footprint within reach; IK decides later
          const double dx = std::max({box.lo.x() - x, 0.0, x - box.hi.x()});
          const double dy = std::max({box.lo.y() - y, 0.0, y - box.hi.y()});
          reach = std::hypot(dx, dy) <= options.reach;
        } else {
          for (const auto& c : corners) reach = reach && std::hypot(c.x() - x, c.y() - y) <= options.reach;
        }
        if (!reach || !floor.free(x, y)) continue;
        KeyplaceCamera kp{container.id, x, y, static_cast<int>(ci)};
        kp.step_back = free_step_back(scene, floor, kp, options.rig);
        cand.push_back(kp);
      }
    if (cand.empty())
      throw Error(where(scene) + ": container '" + container.id + "': no free floor position within reach " +
                  std::to_string(options.reach) + " m of all its region corners (robot radius " +
                  std::to_string(scene.floor.robot_radius) + " m)");
    if (sample.empty()) {  // nothing to see: the free position nearest to it
      auto best = std::min_element(cand.begin(), cand.end(), [&](const auto& a, const auto& b) {
        return std::hypot(a.x - centre.x(), a.y - centre.y()) < std::hypot(b.x - centre.x(), b.y - centre.y());
      });
      out.push_back(*best);
      continue;
    }
    std::vector<Bits> seen(cand.size());
    objsearch::detail::parallel_chunks(cand.size(), 1, ctx.threads, [] {}, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) seen[i] = seen_ignoring_objects(scene, cells, sample, cand[i], rays, 1, options.rig);
    });
    // Greedy cover of the sampled cells; ties go to the position nearest
    // the container's centre, then grid order.
    Bits covered((sample.size() + 63) / 64, 0);
    std::vector<ReachScore> reach_scores(cand.size());
    int added = 0;
    for (;;) {
      std::size_t best = cand.size(), best_gain = 0;
      double best_dist = 1e300;
      for (std::size_t i = 0; i < cand.size(); ++i) {
        std::size_t gain = 0;
        for (std::size_t w = 0; w < covered.size(); ++w) gain += __builtin_popcountll(seen[i][w] & ~covered[w]);
        const double dist = std::hypot(cand[i].x - centre.x(), cand[i].y - centre.y());
        if (gain > best_gain || (gain == best_gain && gain > 0 && dist < best_dist - 1e-12)) {
          best = i;
          best_gain = gain;
          best_dist = dist;
        }
      }
      if (best == cand.size()) break;
      if (added > 0 && best_gain < options.container_min_gain * sample.size()) break;
      if (options.reach_score) {
        best = reachable_choice(options, ctx, static_cast<int>(ci), cand, seen, covered, centre, reach_scores);
        if (best == cand.size()) break;
      }
      KeyplaceCamera kp = cand[best];
      if (added > 0) kp.id = container.id + "#" + std::to_string(added + 1);
      out.push_back(kp);
      ++added;
      for (std::size_t w = 0; w < covered.size(); ++w) covered[w] |= seen[best][w];
      if (count(covered) >= options.container_coverage * sample.size()) break;
      const int most = container.keyplaces > 0 ? container.keyplaces : options.max_per_container;
      if (most > 0 && added >= most) break;
    }
    if (added == 0)
      throw Error(where(scene) + ": container '" + container.id + "': no free position within reach sees its inside");
  }
  return out;
}

KeyplaceSet compute_keyplaces(const geometry::Scene& scene, const CellSet& cells, const RayScene& rays,
                              const KeyplaceOptions& options, const RunContext& ctx) {
  KeyplaceSet result;
  result.keyplaces = container_keyplaces(scene, cells, rays, options, ctx);
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < cells.cells.size(); ++i)
    if (cells.cells[i].container < 0) open.push_back(i);
  if (open.empty()) return result;
  const std::size_t words = (open.size() + 63) / 64;
  auto bit = [](const Bits& b, std::size_t j) { return (b[j / 64] >> (j % 64)) & 1u; };
  // What container key-places already see of the open space.
  Bits base(words, 0);
  for (const auto& kp : result.keyplaces) {
    Bits s = seen_ignoring_objects(scene, cells, open, kp, rays, ctx.threads, options.rig);
    for (std::size_t w = 0; w < words; ++w) base[w] |= s[w];
  }
  // Dual sampling: draw an uncovered voxel, sample base positions in range
  // that see it, keep the one that sees the most uncovered voxels.
  const FreeFloor floor(scene);
  std::mt19937_64 rng(ctx.seed);
  Bits covered = base, hopeless(words, 0);
  std::vector<KeyplaceCamera> samples;
  std::vector<Bits> sample_seen;
  const double range = scene.camera.max_range;
  for (int round = 0; round < options.max_rounds; ++round) {
    std::vector<std::size_t> pool;
    for (std::size_t j = 0; j < open.size(); ++j)
      if (!bit(covered, j) && !bit(hopeless, j)) pool.push_back(j);
    const double uncovered = static_cast<double>(open.size() - count(covered)) / open.size();
    ctx.throw_if_stopped("viewpoint sampling");
    ctx.report("viewpoint sampling", static_cast<std::size_t>((1 - uncovered) * 1000), 1000);
    if (pool.empty() || 1 - uncovered >= options.open_coverage) break;
    const std::size_t target = pool[std::uniform_int_distribution<std::size_t>(0, pool.size() - 1)(rng)];
    const geometry::Vec3 p = cells.cells[open[target]].centre;
    std::vector<KeyplaceCamera> cand;
    std::uniform_real_distribution<double> u(0, 1);
    for (int attempt = 0; attempt < 40 * options.candidates_per_voxel &&
                          static_cast<int>(cand.size()) < options.candidates_per_voxel; ++attempt) {
      const double r = range * std::sqrt(u(rng)), a = 2 * M_PI * u(rng);
      const double x = p.x() + r * std::cos(a), y = p.y() + r * std::sin(a);
      if (!floor.free(x, y)) continue;
      KeyplaceCamera kp{"viewpoint", x, y, -1};
      if (bit(seen_ignoring_objects(scene, cells, {open[target]}, kp, rays, 1, options.rig), 0)) cand.push_back(kp);
    }
    if (cand.empty()) {
      hopeless[target / 64] |= std::uint64_t{1} << (target % 64);
      continue;
    }
    // Score candidates on the still-uncovered voxels only; the winner's
    // full coverage (for the set cover) is traced once.
    std::vector<std::size_t> uncovered_cells;
    for (std::size_t j : pool) uncovered_cells.push_back(open[j]);
    std::vector<std::size_t> gains(cand.size());
    objsearch::detail::parallel_chunks(cand.size(), 1, ctx.threads, [] {}, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) gains[i] = count(seen_ignoring_objects(scene, cells, uncovered_cells, cand[i], rays, 1, options.rig));
    });
    const std::size_t best = static_cast<std::size_t>(std::max_element(gains.begin(), gains.end()) - gains.begin());
    Bits full = seen_ignoring_objects(scene, cells, open, cand[best], rays, ctx.threads, options.rig);
    for (std::size_t w = 0; w < words; ++w) covered[w] |= full[w];
    samples.push_back(cand[best]);
    sample_seen.push_back(std::move(full));
  }
  result.viewpoint_samples = samples.size();
  // Set cover over the samples: greedy, most newly covered first.
  Bits chosen_cover = base;
  std::vector<bool> used(samples.size(), false);
  int index = 0;
  for (;;) {
    std::size_t best = samples.size(), best_gain = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (used[i]) continue;
      std::size_t gain = 0;
      for (std::size_t w = 0; w < words; ++w) gain += __builtin_popcountll(sample_seen[i][w] & ~chosen_cover[w]);
      if (gain > best_gain) best = i, best_gain = gain;
    }
    if (best == samples.size() || best_gain < options.open_min_gain * open.size()) break;
    used[best] = true;
    for (std::size_t w = 0; w < words; ++w) chosen_cover[w] |= sample_seen[best][w];
    KeyplaceCamera kp = samples[best];
    kp.id = "viewpoint" + std::to_string(index++);
    result.keyplaces.push_back(kp);
  }
  result.open_uncovered = static_cast<double>(open.size() - count(chosen_cover)) / open.size();
  return result;
}

}  // namespace objsearch::keyplaces
