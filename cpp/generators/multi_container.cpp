#include "objsearch/generators/multi_container.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "objsearch/error.hpp"
#include "objsearch/generators/random_structured.hpp"
#include "objsearch/generators/tabletop.hpp"
#include "objsearch/problem/validate.hpp"

namespace objsearch::generators {
namespace {

struct Point {
  double x, y;
  int room;
};

/// Travel distances over a grid of rooms joined by doors in every shared
/// wall: straight lines inside a room, through door points between rooms
/// (Floyd-Warshall over key-places and doors, so the triangle inequality holds).
std::vector<std::vector<double>> room_distances(const std::vector<Point>& kps, const MultiContainerOptions& o) {
  std::vector<Point> nodes = kps;
  std::vector<std::pair<int, int>> door_rooms;  // a door touches two rooms
  const int rx = o.rooms_x, ry = o.rooms_y;
  const double s = o.room_size;
  for (int j = 0; j < ry; ++j)
    for (int i = 0; i < rx; ++i) {
      int r = j * rx + i;
      if (i + 1 < rx) {
        nodes.push_back({(i + 1) * s, (j + 0.5) * s, -1});
        door_rooms.push_back({r, r + 1});
      }
      if (j + 1 < ry) {
        nodes.push_back({(i + 0.5) * s, (j + 1) * s, -1});
        door_rooms.push_back({r, r + rx});
      }
    }
  const std::size_t K = kps.size(), N = nodes.size();
  auto rooms_of = [&](std::size_t n) -> std::pair<int, int> {
    return n < K ? std::make_pair(nodes[n].room, nodes[n].room) : door_rooms[n - K];
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> d(N, std::vector<double>(N, inf));
  for (std::size_t a = 0; a < N; ++a)
    for (std::size_t b = 0; b < N; ++b) {
      auto [a1, a2] = rooms_of(a);
      auto [b1, b2] = rooms_of(b);
      if (a == b) d[a][b] = 0;
      else if (a1 == b1 || a1 == b2 || a2 == b1 || a2 == b2)
        d[a][b] = std::hypot(nodes[a].x - nodes[b].x, nodes[a].y - nodes[b].y);
    }
  for (std::size_t k = 0; k < N; ++k)
    for (std::size_t a = 0; a < N; ++a)
      for (std::size_t b = 0; b < N; ++b) d[a][b] = std::min(d[a][b], d[a][k] + d[k][b]);
  std::vector<std::vector<double>> t(K, std::vector<double>(K, 0.0));
  for (std::size_t a = 0; a < K; ++a)
    for (std::size_t b = 0; b < K; ++b) t[a][b] = a == b ? 0.0 : d[a][b] / o.base_speed;
  return t;
}

Point random_point(Rng& rng, int room, const MultiContainerOptions& o) {
  const int i = room % o.rooms_x, j = room / o.rooms_x;
  const double m = 0.5;
  return {rng.uniform(i * o.room_size + m, (i + 1) * o.room_size - m),
          rng.uniform(j * o.room_size + m, (j + 1) * o.room_size - m), room};
}

std::vector<int> objects_per_container(const MultiContainerOptions& o) {
  std::vector<int> counts(o.num_containers, o.num_objects / o.num_containers);
  for (int c = 0; c < o.num_objects % o.num_containers; ++c) ++counts[c];
  for (int n : counts)
    if (n > o.objects_per_container)
      throw Error("multi_container: " + std::to_string(o.num_objects) + " objects do not fit in " +
                  std::to_string(o.num_containers) + " containers of " + std::to_string(o.objects_per_container));
  return counts;
}

bool try_build(Rng& rng, std::uint64_t seed, const MultiContainerOptions& o, Problem& out) {
  const int rooms = o.rooms_x * o.rooms_y;
  Problem p;
  p.name = "multi-container-" + std::to_string(o.num_containers) + "c" + std::to_string(o.num_objects) + "o" +
           std::to_string(o.num_viewpoints) + "v" +
           (o.split_keyplaces > 1 ? "-split" + std::to_string(o.split_keyplaces) : std::string()) + "-" +
           std::to_string(seed);
  std::vector<Point> where;
  p.keyplaces.push_back({"start", KeyplaceKind::Start});
  where.push_back(random_point(rng, 0, o));
  for (int c = 0; c < o.num_containers; ++c) {
    p.keyplaces.push_back({"c" + std::to_string(c), KeyplaceKind::Container});
    where.push_back(random_point(rng, rng.below(rooms), o));
  }
  for (int v = 0; v < o.num_viewpoints; ++v) {
    p.keyplaces.push_back({"v" + std::to_string(v), KeyplaceKind::Viewpoint});
    where.push_back(random_point(rng, (v + 1) % rooms, o));
  }
  // c0's further key-places, in its room (after the others: the draws
  // above do not change).
  std::vector<int> c0_keyplaces = {1};
  for (int i = 1; i < o.split_keyplaces; ++i) {
    c0_keyplaces.push_back(static_cast<int>(p.keyplaces.size()));
    p.keyplaces.push_back({"c0" + std::string(1, static_cast<char>('a' + i)), KeyplaceKind::Container});
    where.push_back(random_point(rng, where[1].room, o));
  }
  p.start = 0;
  p.travel_time = room_distances(where, o);

  // Containers: their objects and the cells hidden behind them.
  const std::vector<int> counts = objects_per_container(o);
  std::vector<std::vector<int>> members(o.num_containers);
  for (int c = 0; c < o.num_containers; ++c) {
    const int kp = 1 + c;
    const double prior = c < static_cast<int>(o.container_weights.size()) ? o.container_weights[c] : 1.0;
    const int offset = static_cast<int>(p.objects.size());
    Problem inner;
    if (o.tabletop_containers) {
      TabletopOptions t;
      t.num_objects = counts[c];
      inner = tabletop(rng.next(), t);
    } else {
      RandomStructuredOptions r;
      r.num_objects = counts[c];
      r.p_block = c == 0 && o.split_keyplaces > 1 ? 0.35 : 0.2;
      r.joint_cells = 0.6;
      r.p_multiview = 0.1;
      r.p_grasps = 0.1;
      r.min_time = 3.0;
      r.max_time = 12.0;
      inner = random_structured(rng.next(), r);
    }
    for (Object obj : inner.objects) {
      obj.id = "c" + std::to_string(c) + "_" + obj.id;
      obj.keyplace = kp;
      for (Grasp& g : obj.grasps)
        for (int& b : g.blocked_by) b += offset;
      members[c].push_back(static_cast<int>(p.objects.size()));
      p.objects.push_back(obj);
    }
    for (Cell cell : inner.cells) {
      cell.weight *= prior * (o.tabletop_containers ? 1.0 : 0.1);
      for (View& v : cell.views) {
        v.keyplace = kp;
        for (int& oc : v.occluders) oc += offset;
      }
      p.cells.push_back(cell);
    }
    // Seen as soon as the robot arrives: the open top of the container.
    p.cells.push_back({prior * 0.05, {{kp, {}}}});
    if (c == 0 && o.split_keyplaces > 1) {
      const int m = static_cast<int>(c0_keyplaces.size());
      auto any_keyplace = [&] { return c0_keyplaces[rng.below(m)]; };
      for (int obj : members[0]) p.objects[obj].keyplace = any_keyplace();
      for (std::size_t i = p.cells.size() - inner.cells.size() - 1; i + 1 < p.cells.size(); ++i) {
        Cell& cell = p.cells[i];
        for (View& v : cell.views) v.keyplace = any_keyplace();
        // Sometimes also seen from another of c0's key-places, behind other objects.
        if (rng.chance(0.5)) {
          View second = cell.views.front();
          const int first = second.keyplace;
          while (second.keyplace == first) second.keyplace = any_keyplace();
          if (!second.occluders.empty()) second.occluders.erase(second.occluders.begin() + rng.below(static_cast<int>(second.occluders.size())));
          second.occluders.push_back(members[0][rng.below(static_cast<int>(members[0].size()))]);
          cell.views.push_back(second);
        }
        // Sometimes also seen openly from another of c0's key-places (at the
        // second view's, that view is then moot: compile drops it).
        if (o.split_open_views > 0 && rng.chance(o.split_open_views)) {
          View open{cell.views.front().keyplace, {}};
          while (open.keyplace == cell.views.front().keyplace) open.keyplace = any_keyplace();
          cell.views.push_back(open);
        }
      }
      for (int i = 1; i < m; ++i) p.cells.push_back({prior * 0.05, {{c0_keyplaces[i], {}}}});
    }
  }
  // Open volume seen from the viewpoints, some also from a neighbour.
  const int K = static_cast<int>(p.keyplaces.size());
  for (int v = 0; v < o.num_viewpoints; ++v) {
    const int kp = 1 + o.num_containers + v;
    const int cells = o.tabletop_containers ? 40 : 3;
    for (int k = 0; k < cells; ++k) {
      Cell cell{o.viewpoint_weight, {{kp, {}}}};
      if (rng.chance(0.3)) {
        int other = 1 + rng.below(K - 1);
        if (other != kp && where[other].room == where[kp].room) cell.views.push_back({other, {}});
      }
      p.cells.push_back(cell);
    }
  }

  // Deliberate breaks of Omega^2's assumptions.
  const int n = static_cast<int>(p.objects.size());
  if (o.cross_container_blocking && o.num_containers >= 2 && n >= 2) {
    int a = members[0][rng.below(static_cast<int>(members[0].size()))];
    int b = members[1][rng.below(static_cast<int>(members[1].size()))];
    for (Grasp& g : p.objects[b].grasps) g.blocked_by.push_back(a);
    for (Grasp& g : p.objects[a].grasps)
      g.blocked_by.erase(std::remove_if(g.blocked_by.begin(), g.blocked_by.end(),
                                        [&](int x) { return p.objects[x].keyplace == p.objects[b].keyplace; }),
                         g.blocked_by.end());
  }
  if (o.occluded_viewpoint_views && o.num_viewpoints >= 1 && n >= 1) {
    for (Cell& cell : p.cells)
      if (p.keyplaces[cell.views[0].keyplace].kind == KeyplaceKind::Viewpoint && rng.chance(0.5))
        cell.views[0].occluders.push_back(rng.below(n));
  }
  if (o.shared_container_cells && o.num_containers >= 2) {
    int added = 0;
    for (Cell& cell : p.cells) {
      int kp = cell.views[0].keyplace;
      if (p.keyplaces[kp].kind != KeyplaceKind::Container || cell.views[0].occluders.empty() || !rng.chance(0.3)) continue;
      int other = kp == 1 ? 2 : 1;
      const auto& m = members[other - 1];
      cell.views.push_back({other, {m[rng.below(static_cast<int>(m.size()))]}});
      ++added;
    }
    if (added == 0) return false;
  }
  for (Cell& cell : p.cells)
    for (View& v : cell.views) {
      std::sort(v.occluders.begin(), v.occluders.end());
      v.occluders.erase(std::unique(v.occluders.begin(), v.occluders.end()), v.occluders.end());
    }
  for (Object& obj : p.objects)
    for (Grasp& g : obj.grasps) {
      std::sort(g.blocked_by.begin(), g.blocked_by.end());
      g.blocked_by.erase(std::unique(g.blocked_by.begin(), g.blocked_by.end()), g.blocked_by.end());
    }
  try {
    validate(p, p.name);
  } catch (const Error&) {
    return false;
  }
  out = std::move(p);
  return true;
}

}  // namespace

Problem multi_container(std::uint64_t seed, const MultiContainerOptions& options) {
  if (options.num_containers < 1 || options.num_containers > 20) throw Error("multi_container: 1..20 containers");
  if (options.num_objects < options.num_containers) throw Error("multi_container: at least one object per container");
  if (options.split_keyplaces < 1 || options.split_keyplaces > 3) throw Error("multi_container: split_keyplaces 1..3");
  Rng rng(seed * 0xD1B54A32D192ED03ULL + 99);
  Problem p;
  for (int attempt = 0; attempt < 200; ++attempt)
    if (try_build(rng, seed, options, p)) return p;
  throw Error("multi_container: no valid problem after 200 draws");
}

std::vector<std::string> omega2_domains() { return {"pomaria2", "merom0", "benevolence2", "merom1"}; }

MultiContainerOptions omega2_domain_options(const std::string& domain) {
  MultiContainerOptions o;
  o.tabletop_containers = true;
  o.viewpoint_weight = 0.01;
  if (domain == "pomaria2") {
    o.num_objects = 24, o.num_containers = 3, o.num_viewpoints = 7;
    o.container_weights = {14.8, 9.6, 1.0};
    o.rooms_x = 3, o.rooms_y = 2;
  } else if (domain == "merom0") {
    o.num_objects = 32, o.num_containers = 4, o.num_viewpoints = 11;
    o.rooms_x = 3, o.rooms_y = 3;
  } else if (domain == "benevolence2") {
    o.num_objects = 21, o.num_containers = 3, o.num_viewpoints = 19;
    o.rooms_x = 3, o.rooms_y = 3;
  } else if (domain == "merom1") {
    o.num_objects = 75, o.num_containers = 10, o.num_viewpoints = 18;
    o.container_weights = {28.0, 10.0, 2.35};
    o.rooms_x = 4, o.rooms_y = 3;
  } else {
    throw Error("unknown Omega^2 domain '" + domain + "' (pomaria2, merom0, benevolence2, merom1)");
  }
  return o;
}

}  // namespace objsearch::generators
