#include "objsearch/generators/scenes.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "objsearch/error.hpp"
#include "objsearch/generators/random_structured.hpp"

namespace objsearch::generators {
namespace {

using geometry::Container;
using geometry::MovableObject;
using geometry::OrientedBox;
using geometry::Pose;
using geometry::Scene;
using geometry::Shape;
using geometry::StaticPart;
using geometry::SupportSurface;
using geometry::Vec3;
using Vec2 = Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kWallThickness = 0.10;
constexpr double kWallHeight = 2.5;
constexpr double kDoorWidth = 0.9;
constexpr double kWallGap = 0.01;  ///< furniture stands this far off a wall
constexpr double kSlack = 1e-8;    ///< extra gap for random placements, so tidying keeps the gap

/// A translation and a yaw; quarter turns are exact (no 1e-16 in the files).
Pose pose_at(const Vec3& t, double yaw = 0.0) {
  Pose p = Pose::Identity();
  p.translate(t);
  const double quarters = yaw / (kPi / 2);
  if (std::abs(quarters - std::round(quarters)) < 1e-12) {
    const int q = ((static_cast<int>(std::lround(quarters)) % 4) + 4) % 4;
    const double c[4] = {1, 0, -1, 0}, s[4] = {0, 1, 0, -1};
    p.linear() << c[q], -s[q], 0, s[q], c[q], 0, 0, 0, 1;
  } else {
    p.rotate(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
  }
  return p;
}

/// Rounds to a nanometre: sums like 0.7 - 0.65 come out as 0.05, not
/// 0.050000000000000044, in the written files.
double tidy(double v) { return std::round(v * 1e9) / 1e9; }
Vec3 tidy(const Vec3& v) { return v.unaryExpr([](double x) { return tidy(x); }); }
void tidy(Pose& p) { p.translation() = tidy(Vec3(p.translation())); }
void tidy(OrientedBox& b) {
  tidy(b.pose);
  b.size = tidy(b.size);
}

/// Tidies the fixed parts (statics, containers, floor, open space) before
/// objects are placed on them, so objects rest on the tidied surfaces.
void tidy_fixed(Scene& s) {
  for (StaticPart& p : s.statics) {
    tidy(p.pose);
    p.shape.size = tidy(p.shape.size);
  }
  for (Container& c : s.containers) {
    for (OrientedBox& r : c.regions) tidy(r);
    for (SupportSurface& t : c.surfaces) {
      tidy(t.pose);
      t.size = Vec2(tidy(t.size.x()), tidy(t.size.y()));
    }
  }
  for (OrientedBox& a : s.floor.areas) tidy(a);
  for (OrientedBox& r : s.open_space.regions) tidy(r);
}

OrientedBox box_at(const Vec3& centre, const Vec3& size) {
  OrientedBox b;
  b.pose = pose_at(centre);
  b.size = size;
  return b;
}

// ---- household items --------------------------------------------------------

/// An upright primitive: a cylinder (radius a, height h) or a box
/// (a x b x h). Sizes after the YCB objects Omega^2 spawns, rounded.
struct Item {
  const char* name;
  bool round;
  double a, b, h;
  Shape shape() const { return round ? Shape::cylinder(a, h) : Shape::box(Vec3(a, b, h)); }
};

const std::vector<Item>& ycb_items() {
  static const std::vector<Item> items = {
      {"cracker_box", false, 0.16, 0.06, 0.21}, {"sugar_box", false, 0.09, 0.04, 0.175},
      {"meat_can", false, 0.10, 0.05, 0.08},    {"pudding_box", false, 0.11, 0.09, 0.035},
      {"mustard", true, 0.04, 0, 0.19},         {"bleach", true, 0.045, 0, 0.25},
      {"soup_can", true, 0.034, 0, 0.10},       {"coffee_can", true, 0.051, 0, 0.14},
      {"chips_can", true, 0.038, 0, 0.25},      {"mug", true, 0.04, 0, 0.08},
      {"bowl", true, 0.08, 0, 0.055},           {"pitcher", true, 0.07, 0, 0.24},
  };
  return items;
}

/// The catalogue item named `name` (a name missing from it is a bug).
const Item& ycb(const std::string& name) {
  for (const Item& i : ycb_items())
    if (name == i.name) return i;
  throw Error("scene generator: no item '" + name + "' in the catalogue");
}

// ---- footprints on a support surface ---------------------------------------

/// An upright object seen from above, in its surface's frame.
struct Footprint {
  Item item;
  Vec2 centre;
  double yaw;
  Vec2 half() const { return item.round ? Vec2(item.a, item.a) : Vec2(item.a / 2, item.b / 2); }
  /// Half extents of its axis-aligned bounds in the surface frame.
  Vec2 reach() const {
    if (item.round) return half();
    const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
    const Vec2 h = half();
    return Vec2(c * h.x() + s * h.y(), s * h.x() + c * h.y());
  }
};

double rect_distance(const Footprint& rect, const Vec2& p) {
  const Eigen::Rotation2Dd to_local(-rect.yaw);
  const Vec2 q = (to_local * (p - rect.centre)).cwiseAbs() - rect.half();
  return q.cwiseMax(0.0).norm();
}

/// Separating-axis test of two rectangles, `gap` apart on some axis.
bool rects_clear(const Footprint& a, const Footprint& b, double gap) {
  for (const Footprint* f : {&a, &b})
    for (int k = 0; k < 2; ++k) {
      const double t = f->yaw + k * kPi / 2;
      const Vec2 axis(std::cos(t), std::sin(t));
      auto radius = [&](const Footprint& g) {
        const Vec2 h = g.half();
        return h.x() * std::abs(std::cos(g.yaw - t)) + h.y() * std::abs(std::sin(g.yaw - t));
      };
      if (std::abs(axis.dot(b.centre - a.centre)) >= radius(a) + radius(b) + gap) return true;
    }
  return false;
}

bool footprints_clear(const Footprint& a, const Footprint& b, double gap) {
  if (a.item.round && b.item.round) return (a.centre - b.centre).norm() >= a.item.a + b.item.a + gap;
  if (a.item.round) return rect_distance(b, a.centre) >= a.item.a + gap;
  if (b.item.round) return rect_distance(a, b.centre) >= b.item.a + gap;
  return rects_clear(a, b, gap);
}

/// A placed item: which level (region and surface index) and where on it.
struct Placed {
  int level;
  Footprint where;
};

bool clear_of(const std::vector<Placed>& placed, int level, const Footprint& f, double gap) {
  return std::all_of(placed.begin(), placed.end(), [&](const Placed& p) {
    return p.level != level || footprints_clear(p.where, f, gap);
  });
}

bool fits_level(const Container& c, int level, const Item& item, double gap) {
  return item.h <= c.regions[level].size.z() - gap;
}

/// Puts `item` at a uniform random position (and, for boxes, yaw) on a
/// random level it fits under; false after `attempts` overlapping draws.
bool place_random(Rng& rng, const Container& c, const Item& item, double wanted_gap, int attempts,
                  std::vector<Placed>& placed) {
  const double gap = wanted_gap + kSlack;
  std::vector<int> levels;
  for (int k = 0; k < static_cast<int>(c.surfaces.size()); ++k)
    if (fits_level(c, k, item, gap)) levels.push_back(k);
  if (levels.empty()) return false;
  for (int attempt = 0; attempt < attempts; ++attempt) {
    const int level = levels[rng.below(static_cast<int>(levels.size()))];
    Footprint f{item, Vec2::Zero(), item.round ? 0.0 : rng.uniform(0.0, kPi)};
    const Vec2 room = c.surfaces[level].size / 2 - f.reach() - Vec2::Constant(gap);
    if ((room.array() < 0).any()) continue;
    f.centre = Vec2(rng.uniform(-room.x(), room.x()), rng.uniform(-room.y(), room.y()));
    if (clear_of(placed, level, f, gap)) {
      placed.push_back({level, f});
      return true;
    }
  }
  return false;
}

/// A hand-placed item: `x` from the level's centre line, `y` back from its
/// front edge (the robot's side), yaw in degrees.
struct HandPlaced {
  Item item;
  int level;
  double x, y, yaw_deg;
};

/// Hand placements are checked like random ones: a bad table is a bug.
std::vector<Placed> place_by_hand(const Container& c, const std::vector<HandPlaced>& list, double gap) {
  std::vector<Placed> placed;
  for (const HandPlaced& h : list) {
    const Vec2 half = c.surfaces.at(h.level).size / 2;
    Footprint f{h.item, Vec2(h.x, -half.y() + h.y), h.yaw_deg * kPi / 180};
    const bool inside = ((f.centre.cwiseAbs() + f.reach()).array() <= (half - Vec2::Constant(gap)).array() + 1e-12).all();
    if (!inside || !fits_level(c, h.level, h.item, gap) || !clear_of(placed, h.level, f, gap))
      throw Error(std::string("scene generator: hand-placed ") + h.item.name + " in '" + c.id + "' does not fit");
    placed.push_back({h.level, f});
  }
  return placed;
}

/// Turns placements into scene objects, named "<prefix><item><n>".
void add_objects(Scene& s, const Container& c, const std::vector<Placed>& placed, const std::string& prefix) {
  for (const Placed& p : placed) {
    const Footprint& f = p.where;
    int n = 0;
    const std::string stem = prefix + f.item.name;
    while (s.object_index(stem + std::to_string(n)) >= 0) ++n;
    MovableObject o;
    o.id = stem + std::to_string(n);
    o.shape = f.item.shape();
    o.pose = c.surfaces[p.level].pose * pose_at(Vec3(f.centre.x(), f.centre.y(), f.item.h / 2), f.yaw);
    tidy(o.pose);  // moves it < 1 nm: place_random keeps kSlack spare
    o.container = c.id;
    s.objects.push_back(o);
  }
}

// ---- furniture ---------------------------------------------------------------
// Built in its own frame: x across its width (centred), y = 0 at its front
// (the open side), +y into it, z up from the floor. Regions and surfaces are
// index-aligned: surface k is the board under region k.

struct Furniture {
  std::vector<StaticPart> parts;
  std::vector<OrientedBox> regions;
  std::vector<SupportSurface> surfaces;
  double depth = 0.0;  ///< back face's y

  void part(const std::string& name, const Vec3& centre, const Vec3& size) {
    parts.push_back({name, Shape::box(size), pose_at(centre)});
    depth = std::max(depth, centre.y() + size.y() / 2);
  }
  void level(const Vec3& floor_centre, double width, double length, double height) {
    regions.push_back(box_at(floor_centre + Vec3(0, 0, height / 2), Vec3(width, length, height)));
    SupportSurface s;
    s.pose = pose_at(floor_centre);
    s.size = Vec2(width, length);
    surfaces.push_back(s);
  }
};

/// A case of shelf levels: bookshelf, cabinet or fridge.
struct CaseSpec {
  double width = 0.8;  ///< inside, between the side walls
  double depth = 0.35; ///< inside, front opening to back wall
  std::vector<double> levels{0.30, 0.30};  ///< clear height of each level, bottom up
  double wall = 0.02;  ///< sides, back and top
  double board = 0.02; ///< boards between levels
  double base = 0.08;  ///< plinth under the lowest level
  double frame = 0.0;  ///< face frame (stiles and a rail over each level); 0: none
  double closed_top = 0.0;  ///< a closed compartment above the levels (a freezer), height
};

Furniture make_case(const CaseSpec& c) {
  Furniture f;
  const double front = c.frame > 0 ? 0.02 : 0.0;  // face frame depth
  const double yc = front + c.depth / 2;
  f.part("base", Vec3(0, yc, c.base / 2), Vec3(c.width, c.depth, c.base));
  double z = c.base;
  for (size_t i = 0; i < c.levels.size(); ++i) {
    const double h = c.levels[i];
    f.level(Vec3(0, yc, z), c.width, c.depth, h);
    if (c.frame > 0)
      f.part("rail" + std::to_string(i), Vec3(0, front / 2, z + h - c.frame / 2),
             Vec3(c.width - 2 * c.frame, front, c.frame));
    z += h;
    const bool last = i + 1 == c.levels.size();
    const double t = last ? c.wall : c.board;
    f.part(last ? "top" : "board" + std::to_string(i), Vec3(0, yc, z + t / 2), Vec3(c.width, c.depth, t));
    z += t;
  }
  if (c.closed_top > 0) {
    f.part("freezer", Vec3(0, yc, z + c.closed_top / 2), Vec3(c.width, c.depth, c.closed_top));
    z += c.closed_top;
    f.part("lid", Vec3(0, yc, z + c.wall / 2), Vec3(c.width, c.depth, c.wall));
    z += c.wall;
  }
  const double length = front + c.depth + c.wall;
  for (int side : {-1, 1})
    f.part(side < 0 ? "left" : "right", Vec3(side * (c.width + c.wall) / 2, length / 2, z / 2), Vec3(c.wall, length, z));
  f.part("back", Vec3(0, front + c.depth + c.wall / 2, z / 2), Vec3(c.width, c.wall, z));
  if (c.frame > 0)
    for (int side : {-1, 1})
      f.part(side < 0 ? "stile_left" : "stile_right", Vec3(side * (c.width - c.frame) / 2, front / 2, z / 2),
             Vec3(c.frame, front, z));
  return f;
}

/// A table: top and four square legs; the region is `region_height` above the top.
Furniture make_table(double width, double depth, double height, double thickness, double leg, double region_height) {
  Furniture f;
  f.part("top", Vec3(0, depth / 2, height - thickness / 2), Vec3(width, depth, thickness));
  const double leg_h = height - thickness;
  for (int i = 0; i < 4; ++i) {
    const double x = (i & 1 ? 1 : -1) * (width / 2 - leg), y = i & 2 ? depth - leg : leg;
    f.part("leg" + std::to_string(i), Vec3(x, y, leg_h / 2), Vec3(leg, leg, leg_h));
  }
  f.level(Vec3(0, depth / 2, height), width, depth, region_height);
  return f;
}

/// A kitchen counter: a solid body with the region over its top.
Furniture make_counter(double width, double depth, double height, double region_height) {
  Furniture f;
  f.part("body", Vec3(0, depth / 2, height / 2), Vec3(width, depth, height));
  f.level(Vec3(0, depth / 2, height), width, depth, region_height);
  return f;
}

CaseSpec bookshelf_spec(int levels) {
  CaseSpec c;
  c.levels.assign(levels, 0.30);
  return c;
}

CaseSpec cabinet_spec() {
  CaseSpec c;
  c.depth = 0.40;
  c.frame = 0.04;
  return c;
}

/// Insulated walls, glass shelves, the compressor under the lowest shelf.
CaseSpec fridge_spec() {
  CaseSpec c;
  c.width = 0.60;
  c.depth = 0.45;
  c.levels = {0.30, 0.30, 0.30};
  c.wall = 0.05;
  c.board = 0.01;
  c.base = 0.10;
  c.closed_top = 0.45;
  return c;
}

/// Adds the furniture's statics and its container, placed by `where`.
void install(Scene& s, const Furniture& f, const std::string& id, const Pose& where, double prior) {
  for (const StaticPart& p : f.parts) s.statics.push_back({id + "/" + p.name, p.shape, where * p.pose});
  Container c;
  c.id = id;
  c.prior = prior;
  for (OrientedBox r : f.regions) {
    r.pose = where * r.pose;
    c.regions.push_back(r);
  }
  for (SupportSurface t : f.surfaces) {
    t.pose = where * t.pose;
    c.surfaces.push_back(t);
  }
  s.containers.push_back(c);
}

// ---- common scene parts --------------------------------------------------------

geometry::CellModel pose_cells(double xy_step, int yaw_steps) {
  geometry::CellModel m;
  m.kind = geometry::CellModel::Kind::Poses;
  m.xy_step = xy_step;
  m.yaw_steps = yaw_steps;
  return m;
}

/// A floor area: its x-y rectangle matters, the thin z extent is nominal.
OrientedBox floor_area(double x0, double y0, double x1, double y1) {
  return box_at(Vec3((x0 + x1) / 2, (y0 + y1) / 2, 0.005), Vec3(x1 - x0, y1 - y0, 0.01));
}

/// Dogar 6.2 scenes: the furniture at the origin facing -y, a 3 x 3 m floor
/// in front, the robot 1 m back. The camera sees every level from there.
Scene single_furniture_scene(const std::string& name, const Furniture& f, const std::vector<HandPlaced>& items,
                             double gap) {
  Scene s;
  s.name = name;
  install(s, f, name, Pose::Identity(), 1.0);
  tidy_fixed(s);
  const Container& c = s.containers.back();
  add_objects(s, c, place_by_hand(c, items, gap), "");
  s.cells = pose_cells(0.02, 4);
  s.camera.height = 1.2;
  s.camera.vertical_fov = 1.0;
  s.floor.areas.push_back(floor_area(-1.5, -3.0, 1.5, 0.0));
  s.start = Eigen::Vector3d(0.0, -1.0, kPi / 2);
  s.robot.kind = geometry::RobotSpec::Kind::Simple;  // Dogar Sec. 6.2's setting
  return s;
}

// ---- homes -------------------------------------------------------------------

/// A rectangle between wall centre lines.
struct Room {
  double x0, y0, x1, y1;
};

enum class Wall { North, South, East, West };

/// A house as a grid of rooms: `xs` and `ys` are the wall centre lines.
/// Every wall between two rooms has a centred doorway.
struct Grid {
  std::vector<double> xs, ys;
  Room room(int i, int j) const { return {xs[i], ys[j], xs[i + 1], ys[j + 1]}; }
  int cols() const { return static_cast<int>(xs.size()) - 1; }
  int rows() const { return static_cast<int>(ys.size()) - 1; }
};

/// A wall piece along x (horizontal) or y from `a` to `b` at `at`.
void wall_piece(Scene& s, const std::string& name, bool along_x, double at, double a, double b) {
  if (b - a < 1e-9) return;
  const double mid = (a + b) / 2, len = b - a;
  const Vec3 centre = along_x ? Vec3(mid, at, kWallHeight / 2) : Vec3(at, mid, kWallHeight / 2);
  const Vec3 size = along_x ? Vec3(len, kWallThickness, kWallHeight) : Vec3(kWallThickness, len, kWallHeight);
  s.statics.push_back({name, Shape::box(size), pose_at(centre)});
}

/// A wall segment from `a` to `b`, split around a centred doorway if `door`.
void wall_segment(Scene& s, const std::string& name, bool along_x, double at, double a, double b, bool door) {
  if (!door) return wall_piece(s, name, along_x, at, a, b);
  const double mid = (a + b) / 2;
  wall_piece(s, name + "a", along_x, at, a, mid - kDoorWidth / 2);
  wall_piece(s, name + "b", along_x, at, mid + kDoorWidth / 2, b);
}

/// Walls along y (constant x) run the full length of their segment; walls
/// along x fit between them, so no two pieces overlap.
void build_walls(Scene& s, const Grid& g) {
  const double h = kWallThickness / 2;
  for (int i = 0; i <= g.cols(); ++i)
    for (int j = 0; j < g.rows(); ++j) {
      const bool inner = i > 0 && i < g.cols();
      const double a = g.ys[j] - (j == 0 ? h : 0), b = g.ys[j + 1] + (j + 1 == g.rows() ? h : 0);
      wall_segment(s, "wall_x" + std::to_string(i) + "_" + std::to_string(j), false, g.xs[i], a, b, inner);
    }
  for (int j = 0; j <= g.rows(); ++j)
    for (int i = 0; i < g.cols(); ++i) {
      const bool inner = j > 0 && j < g.rows();
      wall_segment(s, "wall_y" + std::to_string(j) + "_" + std::to_string(i), true, g.ys[j], g.xs[i] + h,
                   g.xs[i + 1] - h, inner);
    }
}

/// Floor areas to the wall centre lines (the walls' footprints are taken
/// out by the free-floor rule), open space over each room's inside.
void add_rooms(Scene& s, const Grid& g, const HomeSceneOptions& o) {
  const double h = kWallThickness / 2;
  for (int j = 0; j < g.rows(); ++j)
    for (int i = 0; i < g.cols(); ++i) {
      const Room r = g.room(i, j);
      s.floor.areas.push_back(floor_area(r.x0, r.y0, r.x1, r.y1));
      s.open_space.regions.push_back(box_at(Vec3((r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2, o.open_height / 2),
                                            Vec3(r.x1 - r.x0 - 2 * h, r.y1 - r.y0 - 2 * h, o.open_height)));
    }
}

/// The pose of furniture `depth` deep, backed against a room's wall,
/// facing into the room; `along` is its centre from the room's lower
/// corner along that wall (x for north/south, y for east/west walls), or
/// from the upper corner when negative.
Pose against(const Room& r, Wall wall, double along, double depth) {
  const bool along_x = wall == Wall::North || wall == Wall::South;
  if (along < 0) along += along_x ? r.x1 - r.x0 : r.y1 - r.y0;
  const double back = kWallThickness / 2 + kWallGap + depth;  // wall centre line to the furniture's front
  switch (wall) {
    case Wall::North: return pose_at(Vec3(r.x0 + along, r.y1 - back, 0), 0.0);
    case Wall::South: return pose_at(Vec3(r.x0 + along, r.y0 + back, 0), kPi);
    case Wall::East: return pose_at(Vec3(r.x1 - back, r.y0 + along, 0), -kPi / 2);
    case Wall::West: return pose_at(Vec3(r.x0 + back, r.y0 + along, 0), kPi / 2);
  }
  return Pose::Identity();
}

enum class Kind { Bookshelf2, Bookshelf3, Cabinet, Fridge, Table, Counter };

Furniture make(Kind k) {
  switch (k) {
    case Kind::Bookshelf2: return make_case(bookshelf_spec(2));
    case Kind::Bookshelf3: return make_case(bookshelf_spec(3));
    case Kind::Cabinet: return make_case(cabinet_spec());
    case Kind::Fridge: return make_case(fridge_spec());
    case Kind::Table: return make_table(1.0, 0.6, 0.75, 0.04, 0.05, 0.30);
    case Kind::Counter: return make_counter(1.0, 0.6, 0.90, 0.30);
  }
  return {};
}

/// One piece of furniture of a home: where it stands, its prior, how many
/// objects it holds.
struct Piece {
  std::string id;
  Kind kind;
  int col, row;
  Wall wall;
  double along;
  double prior;
  int objects;
};

struct Domain {
  std::string name;
  Grid grid;
  std::vector<Piece> pieces;  ///< container 0 first (the priors follow Omega^2's order)
};

// Rooms are 4-5 m, furniture stands 0.9 m from a room corner (clear of the
// centred doorways) and never two pieces at one corner, which leaves at
// least 0.8 m of free floor in front of each.
const std::vector<Domain>& domains() {
  using K = Kind;
  using W = Wall;
  static const std::vector<Domain> list = {
      {"pomaria2",
       {{0, 4.5, 8.5, 12.5}, {0, 4.5}},
       {{"kitchen_cabinet", K::Cabinet, 0, 0, W::North, 0.9, 14.8, 8},
        {"pantry_shelf", K::Bookshelf2, 0, 0, W::East, 0.9, 9.6, 8},
        {"living_bookshelf", K::Bookshelf3, 2, 0, W::North, -0.9, 1.0, 8}}},
      {"merom0",
       {{0, 4.5, 9.0}, {0, 4.0, 8.5}},
       {{"kitchen_counter", K::Counter, 0, 0, W::North, 0.9, 1.0, 8},
        {"fridge", K::Fridge, 0, 0, W::West, 0.9, 1.0, 8},
        {"living_bookshelf", K::Bookshelf2, 1, 1, W::North, -0.9, 1.0, 8},
        {"dining_table", K::Table, 0, 1, W::West, -0.9, 1.0, 8}}},
      {"benevolence2",
       {{0, 4.0, 8.5, 12.5}, {0, 4.5, 8.5}},
       {{"kitchen_cabinet", K::Cabinet, 0, 0, W::South, -0.9, 1.0, 7},
        {"study_shelf", K::Bookshelf2, 2, 1, W::North, 0.9, 1.0, 7},
        {"bedroom_table", K::Table, 1, 1, W::East, -0.9, 1.0, 7}}},
      {"merom1",
       {{0, 4.5, 9.0, 13.0}, {0, 4.5, 9.0}},
       {{"kitchen_counter", K::Counter, 0, 0, W::North, 0.9, 28.0, 8},
        {"fridge", K::Fridge, 0, 0, W::West, 0.9, 10.0, 8},
        {"kitchen_cabinet", K::Cabinet, 0, 0, W::South, -0.9, 2.35, 8},
        {"dining_table", K::Table, 1, 0, W::North, 0.9, 1.0, 8},
        {"dining_cabinet", K::Cabinet, 1, 0, W::East, 0.9, 1.0, 8},
        {"living_bookshelf", K::Bookshelf2, 2, 0, W::North, -0.9, 1.0, 7},
        {"living_table", K::Table, 2, 0, W::South, 0.9, 1.0, 7},
        {"study_shelf", K::Bookshelf2, 0, 1, W::North, 0.9, 1.0, 7},
        {"bedroom_shelf", K::Bookshelf2, 1, 1, W::West, -0.9, 1.0, 7},
        {"bath_cabinet", K::Cabinet, 2, 1, W::East, 0.9, 1.0, 7}}},
  };
  return list;
}

const Domain& find_domain(const std::string& name) {
  for (const Domain& d : domains())
    if (d.name == name) return d;
  std::string known;
  for (const Domain& d : domains()) known += (known.empty() ? "" : ", ") + d.name;
  throw Error("home_scene: unknown domain '" + name + "' (known: " + known + ")");
}

/// The home without objects: walls, rooms, furniture, camera, cells.
Scene home_shell(const Domain& d, const HomeSceneOptions& o) {
  Scene s;
  s.name = "home-" + d.name;
  build_walls(s, d.grid);
  add_rooms(s, d.grid, o);
  for (const Piece& p : d.pieces) {
    const Furniture f = make(p.kind);
    install(s, f, p.id, against(d.grid.room(p.col, p.row), p.wall, p.along, f.depth), p.prior);
    s.containers.back().keyplaces = o.keyplaces_per_container;
  }
  tidy_fixed(s);
  s.cells.kind = geometry::CellModel::Kind::Voxels;
  s.cells.voxel_size = o.voxel_size;
  s.open_space.voxel_size = o.open_voxel_size;
  s.open_space.prior = o.open_prior;
  // Low shelves and high counters from ~1 m away; viewpoints see across a room.
  s.camera.height = 1.2;
  s.camera.horizontal_fov = 1.2;
  s.camera.vertical_fov = 1.0;
  s.camera.max_range = 6.0;
  const Room first = d.grid.room(0, 0);
  s.start = Eigen::Vector3d((first.x0 + first.x1) / 2, (first.y0 + first.y1) / 2, 0.0);
  return s;
}

/// Fills every container; false if one cannot take its objects.
bool fill_home(Rng& rng, const Domain& d, const HomeSceneOptions& o, Scene& s) {
  const std::vector<Item>& items = ycb_items();
  for (size_t k = 0; k < d.pieces.size(); ++k) {
    const Container& c = s.containers[k];
    std::vector<Placed> placed;
    for (int n = 0; n < d.pieces[k].objects; ++n) {
      const Item& item = items[rng.below(static_cast<int>(items.size()))];
      if (!place_random(rng, c, item, o.gap, 200, placed)) return false;
    }
    add_objects(s, c, placed, c.id + "/");
  }
  return true;
}

/// The internal seed of redraw `attempt` (0 first): distinct streams per seed.
std::uint64_t internal_seed(std::uint64_t seed, int attempt) {
  return seed * 0x2545F4914F6CDD1DULL + 0x9E3779B97F4A7C15ULL * static_cast<std::uint64_t>(attempt + 1);
}

constexpr int kRedraws = 100;

}  // namespace

// ---- tabletop -------------------------------------------------------------------

Scene tabletop_scene(std::uint64_t seed, const TabletopSceneOptions& o) {
  if (o.num_objects < 0) throw Error("tabletop_scene: num_objects must be >= 0");
  if (!(o.region_height > std::max(o.bottle_height, o.box_size.z()) + o.gap))
    throw Error("tabletop_scene: region_height must exceed the objects' height plus gap");
  const Item bottle{"bottle", true, o.bottle_radius, 0, o.bottle_height};
  const Item box{"box", false, o.box_size.x(), o.box_size.y(), o.box_size.z()};
  // The table's frame has its front edge's left corner at the origin, as in
  // the 2D generator (generators/tabletop.hpp): the top spans [0, width] x [0, depth].
  const Pose where = pose_at(Vec3(o.width / 2, 0, 0));
  const Furniture table = make_table(o.width, o.depth, o.table_height, o.top_thickness, o.leg_size, o.region_height);
  for (int attempt = 0; attempt < kRedraws; ++attempt) {
    Scene s;
    s.name = "tabletop-" + std::to_string(o.num_objects) + "-" + std::to_string(seed);
    install(s, table, "table", where, 1.0);
    s.floor.areas.push_back(floor_area(-0.8, -o.standoff - 1.2, o.width + 0.8, 0.0));
    tidy_fixed(s);
    const Container& c = s.containers.back();
    Rng rng(internal_seed(seed, attempt));
    std::vector<Placed> placed;
    bool ok = true;
    for (int i = 0; i < o.num_objects && ok; ++i) ok = place_random(rng, c, i % 2 == 0 ? bottle : box, o.gap, 2000, placed);
    if (!ok) continue;
    add_objects(s, c, placed, "");
    s.target = Shape::box(o.target_size);
    s.cells = pose_cells(o.xy_step, o.yaw_steps);
    // Dogar's camera looks at the table from the front: from 1 m back (the
    // default standoff) an 80 deg field of view spans the front corners.
    s.camera.height = 1.2;
    s.camera.horizontal_fov = 1.4;
    s.start = Eigen::Vector3d(o.width / 2, -o.standoff, kPi / 2);
    s.robot.kind = geometry::RobotSpec::Kind::Simple;  // Dogar Sec. 6: the straight-line gripper
    return s;
  }
  throw Error("tabletop_scene: cannot place " + std::to_string(o.num_objects) + " objects on the table (seed " +
              std::to_string(seed) + ")");
}

// ---- Dogar Section 6.2 --------------------------------------------------------------

// Hand placements mimic the clutter of Dogar's Fig. 10: tall items at the
// back, small ones in front hiding them and the space behind. Positions:
// x from the level's centre, y back from its front edge, yaw in degrees.

Scene shelf_scene() {
  const std::vector<HandPlaced> list = {
      {ycb("cracker_box"), 0, -0.22, 0.25, 0},  {ycb("sugar_box"), 0, 0.05, 0.28, 0},
      {ycb("mug"), 0, -0.20, 0.08, 0},          {ycb("soup_can"), 0, 0.25, 0.10, 0},
      {ycb("chips_can"), 1, -0.25, 0.20, 0},    {ycb("meat_can"), 1, 0.10, 0.12, 15},
      {ycb("coffee_can"), 2, 0.00, 0.20, 0},    {ycb("bowl"), 2, -0.26, 0.12, 0},
  };
  return single_furniture_scene("shelf", make_case(bookshelf_spec(3)), list, 0.005);
}

Scene cabinet_scene() {
  const std::vector<HandPlaced> list = {
      {ycb("cracker_box"), 0, 0.15, 0.32, 0},   {ycb("coffee_can"), 0, -0.20, 0.30, 0},
      {ycb("soup_can"), 0, -0.12, 0.10, 0},     {ycb("mustard"), 0, 0.18, 0.12, 0},
      {ycb("pitcher"), 1, -0.22, 0.25, 0},      {ycb("sugar_box"), 1, 0.12, 0.30, 10},
      {ycb("meat_can"), 1, 0.05, 0.10, -20},
  };
  return single_furniture_scene("cabinet", make_case(cabinet_spec()), list, 0.005);
}

Scene fridge_scene() {
  // Fridge contents as household boxes and bottles (Dogar Fig. 12: a ketchup
  // bottle in front of two large food containers).
  const Item milk{"milk", false, 0.095, 0.095, 0.25}, juice{"juice", false, 0.09, 0.06, 0.24};
  const Item food{"food_box", false, 0.18, 0.12, 0.10}, ketchup{"ketchup", true, 0.035, 0, 0.19};
  const Item jar{"jar", true, 0.045, 0, 0.12}, yoghurt{"yoghurt", true, 0.04, 0, 0.07};
  const Item butter{"butter", false, 0.12, 0.07, 0.05};
  const std::vector<HandPlaced> list = {
      {milk, 0, -0.20, 0.30, 0},   {juice, 0, 0.05, 0.33, 0},   {jar, 0, 0.20, 0.12, 0},
      {food, 1, -0.15, 0.30, 0},   {food, 1, 0.15, 0.30, 0},    {ketchup, 1, 0.00, 0.10, 0},
      {butter, 2, -0.15, 0.12, 0}, {yoghurt, 2, 0.12, 0.10, 0}, {jar, 2, 0.05, 0.32, 0},
  };
  return single_furniture_scene("fridge", make_case(fridge_spec()), list, 0.005);
}

// ---- homes ------------------------------------------------------------------------

std::vector<std::string> home_domains() {
  std::vector<std::string> names;
  for (const Domain& d : domains()) names.push_back(d.name);
  return names;
}

Scene home_scene(const std::string& domain, std::uint64_t seed, const HomeSceneOptions& o) {
  const Domain& d = find_domain(domain);
  for (int attempt = 0; attempt < kRedraws; ++attempt) {
    Scene s = home_shell(d, o);
    s.name += "-" + std::to_string(seed);
    Rng rng(internal_seed(seed, attempt));
    if (fill_home(rng, d, o, s)) return s;
  }
  throw Error("home_scene: cannot fill the containers of '" + domain + "' (seed " + std::to_string(seed) + ")");
}

}  // namespace objsearch::generators
