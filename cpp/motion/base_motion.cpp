#include "objsearch/motion/base_motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "../detail/parallel.hpp"
#include "objsearch/error.hpp"
#include "objsearch/keyplaces/keyplaces.hpp"
#include "ompl_support.hpp"

namespace objsearch::motion {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Vec2 = Eigen::Vector2d;

/// Is every point of a -> b, at `resolution` steps, free? `a` is assumed
/// free. Coarse points first (halving the stride), so a blocked segment is
/// usually rejected after a few checks.
bool segment_free(const keyplaces::FreeFloor& floor, const Vec2& a, const Vec2& b, double resolution) {
  if (!floor.free(b.x(), b.y())) return false;
  const double length = (b - a).norm();
  const auto n = static_cast<std::size_t>(std::ceil(length / resolution));
  if (n < 2) return true;
  std::size_t top = 1;
  while (top * 2 < n) top *= 2;
  for (std::size_t stride = top; stride >= 1; stride /= 2)
    for (std::size_t i = stride; i < n; i += stride) {
      if (stride != top && (i / stride) % 2 == 0) continue;  // checked at a coarser stride
      const Vec2 p = a + (b - a) * (static_cast<double>(i) / static_cast<double>(n));
      if (!floor.free(p.x(), p.y())) return false;
    }
  return true;
}

Vec2 point_of(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return Vec2(v->values[0], v->values[1]);
}

class SegmentValidator : public ob::MotionValidator {
 public:
  SegmentValidator(const ob::SpaceInformationPtr& si, const keyplaces::FreeFloor& floor, double resolution)
      : MotionValidator(si), floor_(floor), resolution_(resolution) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = segment_free(floor_, point_of(s1), point_of(s2), resolution_);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  // The last free point walking from s1 (RRTConnect and the simplifier
  // steps we use never ask for it; kept correct for completeness).
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const Vec2 a = point_of(s1), b = point_of(s2);
    const auto n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((b - a).norm() / resolution_)));
    for (std::size_t i = 1; i <= n; ++i) {
      const Vec2 p = a + (b - a) * (static_cast<double>(i) / static_cast<double>(n));
      if (!floor_.free(p.x(), p.y())) {
        last_valid.second = static_cast<double>(i - 1) / static_cast<double>(n);
        if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
        ++invalid_;
        return false;
      }
    }
    ++valid_;
    return true;
  }

 private:
  const keyplaces::FreeFloor& floor_;
  double resolution_;
};

double polyline_length(const std::vector<Vec2>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

/// Tightens a free polyline like a string: from the start, jumps to the
/// farthest following vertex that a free segment reaches (scanning forward
/// until the first blocked one), repeatedly. The result is free (every jump
/// is checked) and never longer (a jump replaces a sub-polyline by a
/// straight segment). Its vertices stay on the old path, and a forward pass
/// cannot cut a corner that follows a tangent to an obstacle (its jumps
/// start before the tangent point): a backward pass can.
std::vector<Vec2> pull_taut(const keyplaces::FreeFloor& floor, const std::vector<Vec2>& path, double resolution) {
  std::vector<Vec2> out{path.front()};
  for (std::size_t i = 0; i + 1 < path.size();) {
    std::size_t j = i + 1;  // the next vertex is reachable: that segment is on the free path
    while (j + 1 < path.size() && segment_free(floor, path[i], path[j + 1], resolution)) ++j;
    out.push_back(path[j]);
    i = j;
  }
  return out;
}

/// Splits every segment into pieces at most `piece` long.
std::vector<Vec2> subdivide(const std::vector<Vec2>& path, double piece) {
  std::vector<Vec2> dense{path.front()};
  for (std::size_t i = 1; i < path.size(); ++i) {
    const auto n = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((path[i] - path[i - 1]).norm() / piece)));
    for (std::size_t k = 1; k <= n; ++k)
      dense.push_back(k == n ? path[i] : path[i - 1] + (path[i] - path[i - 1]) * (static_cast<double>(k) / n));
  }
  return dense;
}

/// An elastic band: each interior vertex moves toward the midpoint of its
/// neighbours, as far as (halving up to 4 times) the two segments to them
/// stay free. The path only gets shorter (a vertex moved toward its
/// neighbours' midpoint shortens their two segments) and stays free.
void relax_band(const keyplaces::FreeFloor& floor, std::vector<Vec2>& path, int sweeps, double resolution) {
  for (int s = 0; s < sweeps; ++s) {
    bool moved = false;
    for (std::size_t i = 1; i + 1 < path.size(); ++i) {
      const Vec2 mid = 0.5 * (path[i - 1] + path[i + 1]);
      Vec2 step = mid - path[i];
      if (step.squaredNorm() < 1e-14) continue;
      for (int h = 0; h < 5; ++h, step *= 0.5) {
        const Vec2 p = path[i] + step;
        if (segment_free(floor, path[i - 1], p, resolution) && segment_free(floor, path[i + 1], p, resolution)) {
          path[i] = p;
          moved = true;
          break;
        }
      }
    }
    if (!moved) break;
  }
}

/// RRTConnect then simplification from a to b; empty when no path is found
/// within `plan_iterations`.
std::vector<Vec2> plan_pair(const keyplaces::FreeFloor& floor, double robot_radius, const Vec2& a, const Vec2& b,
                            const BaseOptions& options, std::uint64_t seed, const RunContext& ctx) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, floor.bounds().lo.x());
  bounds.setHigh(0, floor.bounds().hi.x());
  bounds.setLow(1, floor.bounds().lo.y());
  bounds.setHigh(1, floor.bounds().hi.y());
  space->setBounds(bounds);
  detail::seed_samplers(*space, stream_seed(seed, 0));
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&floor](const ob::State* s) {
    const Vec2 p = point_of(s);
    return floor.free(p.x(), p.y());
  });
  si->setMotionValidator(std::make_shared<SegmentValidator>(si, floor, options.check_resolution));
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  start[0] = a.x(), start[1] = a.y();
  goal[0] = b.x(), goal[1] = b.y();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  og::RRTConnect planner(si);
  planner.setProblemDefinition(pdef);
  planner.setNearestNeighbors<ompl::NearestNeighborsLinear>();  // see ompl_support.hpp
  detail::BoundedQuery query(options.plan_iterations, options.plan_safety_time, ctx);
  const bool solved = planner.solve(query.condition()) == ob::PlannerStatus::EXACT_SOLUTION;
  if (query.safety_tripped())
    throw Error("plan_base_motions: an OMPL query ran past the safety limit of " +
                std::to_string(options.plan_safety_time) + " s before its " + std::to_string(options.plan_iterations) +
                " iterations (a result cut by the clock would depend on the machine): raise plan_safety_time");
  if (!solved) {
    ctx.throw_if_stopped("base motions");
    return {};
  }
  og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
  detail::SeededSimplifier simplifier(si, stream_seed(seed, 1));
  // Fixed work, no clock (ompl_support.hpp): OMPL's short-cuts take the
  // path into the right corridor; random short-cuts then stall a few percent
  // above the shortest (RRTConnect's vertices stay where they were), so the
  // path is tightened by rounds of an elastic band and string pulling, until a
  // round gains under 0.1%, at most 4 rounds (within 0.5% of the tangent-arc
  // optimum in the door test over 50 seeds, 0.1% on average; 8 rounds reach
  // 0.13% worst at 1.8x the cost). None of this changes the path's
  // homotopy class: a detour RRTConnect took stays (the closure fixes what a
  // key-place on a better route can).
  detail::simplify_fixed(simplifier, path, 20, 10, 5);
  std::vector<Vec2> out;
  for (const ob::State* s : path.getStates()) out.push_back(point_of(s));
  out.front() = a;  // the simplifier keeps the end states; make it exact
  out.back() = b;
  const double piece = std::max(robot_radius / 3, 2 * options.check_resolution);  // band vertex spacing
  double length = polyline_length(out);
  for (int r = 0; r < 4; ++r) {
    std::vector<Vec2> band = subdivide(out, piece);
    relax_band(floor, band, 3, options.check_resolution);
    for (int d = 0; d < 2; ++d) {  // both ways: see pull_taut
      std::reverse(band.begin(), band.end());
      band = pull_taut(floor, band, options.check_resolution);
    }
    const double shorter = polyline_length(band);
    if (shorter < length) out = std::move(band);
    if (!(shorter < length * (1 - 1e-3))) break;
    length = shorter;
  }
  return out;
}

std::string where(const geometry::Scene& scene) {
  return scene.source.empty() ? "scene '" + scene.name + "'" : scene.source;
}

}  // namespace

BaseMotions plan_base_motions(const geometry::Scene& scene, const std::vector<Eigen::Vector2d>& points,
                              const std::vector<std::string>& names, const BaseOptions& options,
                              const RunContext& ctx) {
  const std::size_t n = points.size();
  if (names.size() != n)
    throw Error("plan_base_motions: " + std::to_string(n) + " points but " + std::to_string(names.size()) +
                " names");
  if (!(options.speed > 0) || !(options.plan_safety_time > 0) || !(options.check_resolution > 0) ||
      options.plan_iterations < 1)
    throw Error("plan_base_motions: speed, plan_iterations, plan_safety_time and check_resolution must be positive");
  const keyplaces::FreeFloor floor(scene);
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(points[i].x()) || !std::isfinite(points[i].y()) || !floor.free(points[i].x(), points[i].y())) {
      std::ostringstream msg;
      msg << "plan_base_motions: key-place '" << names[i] << "' at (" << points[i].x() << ", " << points[i].y()
          << ") is not on the free floor of " << where(scene) << " (robot radius " << scene.floor.robot_radius
          << " m)";
      throw Error(msg.str());
    }

  const double inf = std::numeric_limits<double>::infinity();
  BaseMotions out;
  out.lengths.assign(n, std::vector<double>(n, 0.0));
  out.paths.assign(n * n, {});
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) pairs.emplace_back(a, b);
  std::vector<std::uint8_t> kind(pairs.size(), 0);  // 1 straight, 2 planned, 3 planning failed

  const detail::QuietOmpl quiet;
  ProgressCounter progress(ctx, "base motions", pairs.size());
  objsearch::detail::parallel_chunks(
      pairs.size(), 1, ctx.threads, [] {},
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
          const auto [a, b] = pairs[k];
          std::vector<Vec2> path;
          if (segment_free(floor, points[a], points[b], options.check_resolution)) {
            path = {points[a], points[b]};
            kind[k] = 1;
          } else {
            // Each pair its own seed: the result does not depend on the
            // order pairs are planned in, nor on the thread count.
            path = plan_pair(floor, scene.floor.robot_radius, points[a], points[b], options, stream_seed(ctx.seed, k),
                             ctx);
            kind[k] = path.empty() ? 3 : 2;
          }
          const double length = path.empty() ? inf : polyline_length(path);
          out.lengths[a][b] = out.lengths[b][a] = length;
          out.paths[a * n + b] = std::move(path);
          progress.step();
        }
      });
  for (auto k : kind) {
    out.straight += k == 1;
    out.planned += k >= 2;
    out.failed += k == 3;
  }

  // Metric closure (Floyd-Warshall). Symmetric updates keep it symmetric.
  std::vector<std::vector<double>> closed = out.lengths;
  for (std::size_t m = 0; m < n; ++m)
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = 0; b < n; ++b)
        if (closed[a][m] + closed[m][b] < closed[a][b]) closed[a][b] = closed[a][m] + closed[m][b];
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      if (closed[a][b] == inf)
        throw Error("plan_base_motions: no base motion between key-places '" + names[a] + "' and '" + names[b] +
                    "' in " + where(scene) + " (RRTConnect found none within " +
                    std::to_string(options.plan_iterations) + " iterations, nor does a path through other key-places exist)");
      // Rounding can shave an ulp off a collinear detour; count real ones.
      if (closed[a][b] < out.lengths[a][b] * (1.0 - 1e-9)) ++out.closures;
    }
  out.lengths = std::move(closed);
  out.times.assign(n, std::vector<double>(n, 0.0));
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) out.times[a][b] = out.lengths[a][b] / options.speed;
  return out;
}

namespace {

// The closure's lengths are sums of planned paths' lengths, so a shortened
// pair splits at a point m with lengths[a][m] + lengths[m][b] == lengths[a][b]
// (up to rounding); `depth` bounds the splits against ties at zero length.
void append_route(const BaseMotions& bm, std::size_t a, std::size_t b, int depth, std::vector<Eigen::Vector2d>& out) {
  const std::size_t n = bm.lengths.size();
  const double want = bm.lengths[a][b];
  const double tol = 1e-9 * std::max(1.0, want);
  std::vector<Eigen::Vector2d> direct = bm.paths[std::min(a, b) * n + std::max(a, b)];
  if (a > b) std::reverse(direct.begin(), direct.end());
  if (!direct.empty() && polyline_length(direct) <= want + tol) {
    out.insert(out.end(), direct.begin() + (out.empty() ? 0 : 1), direct.end());
    return;
  }
  if (depth > static_cast<int>(n))
    throw Error("base_route: no planned paths add up to the length between points " + std::to_string(a) + " and " +
                std::to_string(b));
  for (std::size_t m = 0; m < n; ++m) {
    if (m == a || m == b || bm.lengths[a][m] + bm.lengths[m][b] > want + tol) continue;
    append_route(bm, a, m, depth + 1, out);
    append_route(bm, m, b, depth + 1, out);
    return;
  }
  throw Error("base_route: no planned paths add up to the length between points " + std::to_string(a) + " and " +
              std::to_string(b));
}

}  // namespace

std::vector<Eigen::Vector2d> base_route(const BaseMotions& motions, std::size_t a, std::size_t b) {
  const std::size_t n = motions.lengths.size();
  if (a >= n || b >= n || motions.paths.size() != n * n)
    throw Error("base_route: points " + std::to_string(a) + ", " + std::to_string(b) + " out of " + std::to_string(n));
  std::vector<Eigen::Vector2d> out;
  if (a != b) append_route(motions, a, b, 0, out);
  return out;
}

}  // namespace objsearch::motion
