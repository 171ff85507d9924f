#pragma once
// An independent referee for the ray caster: plain Moller-Trumbore in
// double precision over every triangle. A hit whose barycentric margin or
// segment parameter is within `eps` of a boundary is "ambiguous": float
// (Embree) and double may rightly disagree on it, so tests skip segments
// with one and count them.
#include <cmath>
#include <set>
#include <vector>

#include "objsearch/geometry/mesh.hpp"

namespace objsearch::testing {

struct BruteHits {
  std::set<int> objects;
  bool blocked = false;
  bool ambiguous = false;
};

/// 1: hit, 0: miss, -1: too close to call.
inline int segment_triangle(const geometry::Vec3& o, const geometry::Vec3& d, const geometry::Vec3& a,
                            const geometry::Vec3& b, const geometry::Vec3& c, double eps) {
  const geometry::Vec3 e1 = b - a, e2 = c - a;
  const geometry::Vec3 p = d.cross(e2);
  const double det = e1.dot(p);
  const double scale = e1.norm() * e2.norm() * d.norm();
  if (std::abs(det) <= 1e-12 * scale) return 0;  // parallel: no transversal hit
  const double inv = 1.0 / det;
  const geometry::Vec3 s = o - a;
  const double u = s.dot(p) * inv;
  const geometry::Vec3 q = s.cross(e1);
  const double v = d.dot(q) * inv;
  const double t = e2.dot(q) * inv;
  const double w = 1 - u - v;
  const double m = std::min({u, v, w});
  if (m < -eps || t < -eps || t > 1 + eps) return 0;
  if (m < eps || t < eps || t > 1 - eps) return -1;
  return 1;
}

inline BruteHits brute_force_segment(const std::vector<geometry::TriangleMesh>& objects,
                                     const geometry::TriangleMesh& statics, const geometry::Vec3& from,
                                     const geometry::Vec3& to, double eps = 1e-5) {
  BruteHits out;
  const geometry::Vec3 d = to - from;
  auto scan = [&](const geometry::TriangleMesh& m, int who) {
    for (const auto& tri : m.triangles) {
      int r = segment_triangle(from, d, m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]], eps);
      if (r < 0) out.ambiguous = true;
      if (r > 0) {
        if (who < 0) out.blocked = true;
        else out.objects.insert(who);
      }
    }
  };
  for (std::size_t i = 0; i < objects.size(); ++i) scan(objects[i], static_cast<int>(i));
  scan(statics, -1);
  return out;
}

}  // namespace objsearch::testing
