#include "objsearch/geometry/convex_hull.hpp"

#include <cstdio>
#include <map>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include "objsearch/error.hpp"

namespace objsearch::geometry {

TriangleMesh convex_hull(const TriangleMesh& mesh, const std::string& what) {
  if (mesh.vertices.size() < 4) throw Error(what + ": a convex hull needs 4 or more vertices");
  std::vector<coordT> points;
  points.reserve(3 * mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) points.insert(points.end(), {v.x(), v.y(), v.z()});
  qhT context;
  qhT* qh = &context;
  QHULL_LIB_CHECK
  qh_zero(qh, nullptr);
  // Qt: triangulated output; no output file, errors to nowhere (a flat or
  // degenerate mesh is reported below, as an Error).
  char options[] = "qhull Qt";
  FILE* devnull = std::fopen("/dev/null", "w");
  const int code = qh_new_qhull(qh, 3, static_cast<int>(mesh.vertices.size()), points.data(), False, options,
                                nullptr, devnull);
  TriangleMesh out;
  if (code == 0) {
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
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (devnull) std::fclose(devnull);
  if (code != 0 || out.triangles.size() < 4)
    throw Error(what + ": its vertices span no volume, so it has no convex hull (qhull code " + std::to_string(code) +
                ")");
  return out;
}

}  // namespace objsearch::geometry
