#include "objsearch/geometry/convex_hull.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "objsearch/error.hpp"

namespace objsearch::geometry {

namespace {

struct Plane {
  Vec3 normal;    // unit, outward
  double offset;  // inside: normal . x <= offset
};

// One Qhull run over 3D points; `visit(qh)` reads its facets before they are
// freed. Returns Qhull's exit code (0: a hull with volume).
template <class Visit>
int run_qhull(const std::vector<Vec3>& pts, const char* flags, Visit visit) {
  std::vector<coordT> points;
  points.reserve(3 * pts.size());
  for (const Vec3& v : pts) points.insert(points.end(), {v.x(), v.y(), v.z()});
  qhT context;
  qhT* qh = &context;
  QHULL_LIB_CHECK
  qh_zero(qh, nullptr);
  std::string options = std::string("qhull ") + flags;
  // Errors go nowhere: a flat or degenerate input is reported by the caller.
  FILE* devnull = std::fopen("/dev/null", "w");
  const int code = qh_new_qhull(qh, 3, static_cast<int>(pts.size()), points.data(), False, options.data(),
                                nullptr, devnull);
  if (code == 0) visit(qh);
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (devnull) std::fclose(devnull);
  return code;
}

[[noreturn]] void no_volume(const std::string& what, int code) {
  throw Error(what + ": its vertices span no volume, so it has no convex hull (qhull code " + std::to_string(code) +
              ")");
}

// The hull's facets as planes (Qhull's merged facets, not triangles).
std::vector<Plane> hull_planes(const std::vector<Vec3>& pts, const std::string& what) {
  std::vector<Plane> planes;
  const int code = run_qhull(pts, "", [&](qhT* qh) {
    facetT* facet;
    FORALLfacets planes.push_back({Vec3(facet->normal[0], facet->normal[1], facet->normal[2]), -facet->offset});
  });
  if (code != 0 || planes.size() < 4) no_volume(what, code);
  return planes;
}

// The vertices of the bounded intersection of half-spaces that all hold
// `centre` strictly inside: Qhull's hull of the polar dual points
// n / (offset - n.centre); each dual facet m.p = 1 is the vertex centre + m.
std::vector<Vec3> intersection_vertices(const std::vector<Plane>& planes, const Vec3& centre) {
  std::vector<Vec3> dual;
  dual.reserve(planes.size());
  for (const Plane& p : planes) dual.push_back(p.normal / (p.offset - p.normal.dot(centre)));
  std::vector<Vec3> vertices;
  run_qhull(dual, "", [&](qhT* qh) {
    facetT* facet;
    FORALLfacets {
      const Vec3 m(facet->normal[0], facet->normal[1], facet->normal[2]);
      vertices.push_back(centre + m / -facet->offset);
    }
  });
  return vertices;
}

double excess(const Vec3& v, const std::vector<Plane>& planes, std::size_t* deepest) {
  double worst = -1e300;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const double e = planes[i].normal.dot(v) - planes[i].offset;
    if (e > worst) worst = e, *deepest = i;
  }
  return worst;
}

}  // namespace

TriangleMesh convex_hull(const TriangleMesh& mesh, const std::string& what) {
  if (mesh.vertices.size() < 4) throw Error(what + ": a convex hull needs 4 or more vertices");
  TriangleMesh out;
  // Qt: triangulated output.
  const int code = run_qhull(mesh.vertices, "Qt", [&](qhT* qh) {
    std::map<int, int> index;  // qhull point id -> hull vertex
    facetT* facet;
    FORALLfacets {
      int tri[3], k = 0;
      vertexT *vertex, **vertexp;
      FOREACHvertex_(facet->vertices) {
        const int id = qh_pointid(qh, vertex->point);
        auto [it, fresh] = index.emplace(id, static_cast<int>(out.vertices.size()));
        if (fresh) out.vertices.push_back(mesh.vertices[id]);
        if (k < 3) tri[k] = it->second;
        ++k;
      }
      if (k != 3) continue;
      // qhull's vertex order does not follow the orientation: flip inward ones.
      if (facet->toporient ^ qh_ORIENTclock) std::swap(tri[1], tri[2]);
      out.triangles.push_back({tri[0], tri[1], tri[2]});
    }
  });
  if (code != 0 || out.triangles.size() < 4) no_volume(what, code);
  return out;
}

TriangleMesh bounded_hull(const TriangleMesh& mesh, int max_vertices, const std::string& what) {
  if (max_vertices < 8) throw Error(what + ": a bounded hull needs at least 8 vertices (got " +
                                    std::to_string(max_vertices) + ")");
  TriangleMesh exact = convex_hull(mesh, what);
  if (static_cast<int>(exact.vertices.size()) <= max_vertices) return exact;
  const std::vector<Plane> facets = hull_planes(exact.vertices, what);
  Vec3 centre = Vec3::Zero();
  for (const Vec3& v : exact.vertices) centre += v;
  centre /= static_cast<double>(exact.vertices.size());

  // Start from the axis-aligned box of the hull (8 vertices), then add the
  // hull facet that the polytope's worst vertex violates most, while the
  // vertex count allows. Every plane supports the hull, so every polytope
  // on the way contains it.
  std::vector<Plane> planes;
  for (int axis = 0; axis < 3; ++axis)
    for (double sign : {1.0, -1.0}) {
      Vec3 n = Vec3::Zero();
      n[axis] = sign;
      double support = -1e300;
      for (const Vec3& v : exact.vertices) support = std::max(support, n.dot(v));
      planes.push_back({n, support});
    }
  std::vector<Vec3> best = intersection_vertices(planes, centre);
  std::vector<bool> used(facets.size(), false);
  for (;;) {
    double worst = 0;
    std::size_t add = facets.size();
    for (const Vec3& v : best) {
      std::size_t deepest = 0;
      const double e = excess(v, facets, &deepest);
      if (e > worst && !used[deepest]) worst = e, add = deepest;
    }
    if (add == facets.size() || worst < 1e-6) break;  // within a micrometre of the hull
    used[add] = true;
    planes.push_back(facets[add]);
    std::vector<Vec3> next = intersection_vertices(planes, centre);
    if (next.empty() || static_cast<int>(next.size()) > max_vertices) break;
    best = std::move(next);
  }
  return convex_hull(TriangleMesh{best, {}}, what);
}

}  // namespace objsearch::geometry
