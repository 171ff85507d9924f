#pragma once
// The convex hull of a mesh (Qhull): a robot's detailed link meshes collide
// as their hulls, which contain them (so no contact is missed) and cost a
// GJK distance instead of a BVH traversal.
#include "objsearch/geometry/mesh.hpp"

namespace objsearch::geometry {

/// The hull's outward triangles over the mesh's own vertices; throws Error
/// naming `what` when the points span no volume (fewer than 4 or flat).
TriangleMesh convex_hull(const TriangleMesh& mesh, const std::string& what);

/// A convex polytope of at most `max_vertices` (>= 8) vertices that contains
/// the mesh: its hull when that is small enough, else the hull's bounding
/// box cut by the hull's own facet planes, deepest cut first, while the
/// count allows. Collision cost (GJK support search) falls with the count;
/// the price is a surface up to a few mm outside the hull.
TriangleMesh bounded_hull(const TriangleMesh& mesh, int max_vertices, const std::string& what);

}  // namespace objsearch::geometry
