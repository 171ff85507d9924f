#include "objsearch/generators/tabletop.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "objsearch/error.hpp"
#include "objsearch/generators/random_structured.hpp"
#include "objsearch/problem/validate.hpp"

namespace objsearch::generators {
namespace {

struct Shape {
  bool disc;
  double cx, cy, r;           // disc
  double x0, y0, x1, y1;      // bounding box (exact for rectangles)
};

Shape make_disc(double cx, double cy, double r) { return {true, cx, cy, r, cx - r, cy - r, cx + r, cy + r}; }
Shape make_rect(double cx, double cy, double hx, double hy) {
  return {false, cx, cy, 0, cx - hx, cy - hy, cx + hx, cy + hy};
}

double clamp(double v, double lo, double hi) { return std::max(lo, std::min(hi, v)); }

/// Does the rectangle [x0,x1]x[y0,y1] meet the shape?
bool rect_meets(const Shape& s, double x0, double y0, double x1, double y1) {
  if (s.disc) {
    double dx = s.cx - clamp(s.cx, x0, x1), dy = s.cy - clamp(s.cy, y0, y1);
    return dx * dx + dy * dy <= s.r * s.r;
  }
  return s.x0 <= x1 && x0 <= s.x1 && s.y0 <= y1 && y0 <= s.y1;
}

bool shapes_meet(const Shape& a, const Shape& b, double gap) {
  if (a.disc && b.disc) {
    double dx = a.cx - b.cx, dy = a.cy - b.cy, r = a.r + b.r + gap;
    return dx * dx + dy * dy <= r * r;
  }
  if (a.disc) return rect_meets(a, b.x0 - gap, b.y0 - gap, b.x1 + gap, b.y1 + gap);
  return rect_meets(b, a.x0 - gap, a.y0 - gap, a.x1 + gap, a.y1 + gap);
}

/// Does the segment p -> q cross the shape's interior?
bool segment_meets(const Shape& s, double px, double py, double qx, double qy) {
  double dx = qx - px, dy = qy - py;
  if (s.disc) {
    double len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? clamp(((s.cx - px) * dx + (s.cy - py) * dy) / len2, 0.0, 1.0) : 0.0;
    double ex = px + t * dx - s.cx, ey = py + t * dy - s.cy;
    return ex * ex + ey * ey < s.r * s.r;
  }
  // Liang-Barsky clipping against the open rectangle.
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {px - s.x0, s.x1 - px, py - s.y0, s.y1 - py};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] <= 0) return false;
      continue;
    }
    double t = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
  }
  return t1 - t0 > 1e-12;
}

bool try_build(Rng& rng, const TabletopOptions& o, std::uint64_t seed, Problem& out) {
  const int n = o.num_objects;
  std::vector<Shape> shapes;
  for (int i = 0; i < n; ++i) {
    bool bottle = i % 2 == 0;
    double hx = bottle ? o.bottle_radius : o.box_x / 2, hy = bottle ? o.bottle_radius : o.box_y / 2;
    bool placed = false;
    for (int attempt = 0; attempt < 2000 && !placed; ++attempt) {
      double cx = rng.uniform(hx, o.width - hx), cy = rng.uniform(hy, o.depth - hy);
      Shape s = bottle ? make_disc(cx, cy, hx) : make_rect(cx, cy, hx, hy);
      placed = std::none_of(shapes.begin(), shapes.end(), [&](const Shape& t) { return shapes_meet(s, t, 0.01); });
      if (placed) shapes.push_back(s);
    }
    if (!placed) return false;
  }

  Problem p;
  p.name = "tabletop-" + std::to_string(n) + "-" + std::to_string(seed);
  p.keyplaces.push_back({"table", KeyplaceKind::Container});
  p.start = 0;
  p.travel_time = {{0.0}};
  for (int i = 0; i < n; ++i) {
    Object obj;
    obj.id = (i % 2 == 0 ? "bottle" : "box") + std::to_string(i / 2);
    obj.keyplace = 0;
    obj.grasps.push_back({0.0, {}});
    p.objects.push_back(obj);
  }

  // Target poses: a grid of squares clear of every object; occluders are
  // the objects crossing any sight line to the centre or a corner.
  const double h = o.target_size / 2;
  struct Pose {
    double x, y;
    std::vector<int> occluders;
  };
  std::vector<Pose> poses;
  for (double y = h; y <= o.depth - h + 1e-9; y += o.grid)
    for (double x = h; x <= o.width - h + 1e-9; x += o.grid) {
      if (std::any_of(shapes.begin(), shapes.end(), [&](const Shape& s) { return rect_meets(s, x - h, y - h, x + h, y + h); }))
        continue;
      std::set<int> occ;
      const double pts[5][2] = {{x, y}, {x - h, y - h}, {x + h, y - h}, {x - h, y + h}, {x + h, y + h}};
      for (const auto& pt : pts)
        for (int i = 0; i < n; ++i)
          if (segment_meets(shapes[i], o.camera_x, o.camera_y, pt[0], pt[1])) occ.insert(i);
      if (occ.empty()) continue;  // seen from the start: it cannot hide the target
      poses.push_back({x, y, std::vector<int>(occ.begin(), occ.end())});
    }
  if (poses.empty()) return false;

  // The gripper's corridor: from its rest line straight to the object's
  // front face, as wide as the object plus a margin. Objects in it, and the
  // occluders of hidden poses in it (the arm may not enter unseen space),
  // block the pick.
  for (int i = 0; i < n; ++i) {
    const Shape& s = shapes[i];
    double x0 = s.x0 - o.gripper_margin, x1 = s.x1 + o.gripper_margin;
    double y0 = o.gripper_rest_y, y1 = s.y0;
    std::set<int> blockers;
    for (int j = 0; j < n; ++j)
      if (j != i && rect_meets(shapes[j], x0, y0, x1, y1)) blockers.insert(j);
    for (const Pose& pose : poses)
      if (pose.x + h > x0 && pose.x - h < x1 && pose.y + h > y0 && pose.y - h < y1)
        for (int b : pose.occluders)
          if (b != i) blockers.insert(b);
    Grasp& g = p.objects[i].grasps[0];
    g.blocked_by.assign(blockers.begin(), blockers.end());
    g.time = std::round((2.0 * (s.y0 - o.gripper_rest_y) / o.gripper_speed + o.grasp_time) * 1000) / 1000;
  }
  for (const Pose& pose : poses) {
    Cell c;
    c.weight = 1.0;
    c.views.push_back({0, pose.occluders});
    p.cells.push_back(c);
  }
  try {
    validate(p, p.name);
  } catch (const Error&) {
    return false;  // a cycle of blocks: redraw
  }
  out = std::move(p);
  return true;
}

}  // namespace

Problem tabletop(std::uint64_t seed, const TabletopOptions& options) {
  if (options.num_objects < 1 || options.num_objects > 64) throw Error("tabletop: num_objects must be in 1..64");
  Rng rng(seed * 0x9E3779B97F4A7C15ULL + 0xABCDEF);
  Problem p;
  for (int attempt = 0; attempt < 1000; ++attempt)
    if (try_build(rng, options, seed, p)) return p;
  throw Error("tabletop: no valid scene of " + std::to_string(options.num_objects) + " objects after 1000 draws");
}

}  // namespace objsearch::generators
