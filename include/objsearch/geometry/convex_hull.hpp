#pragma once
// The convex hull of a mesh (Qhull): a robot's detailed link meshes collide
// as their hulls, which contain them (so no contact is missed) and cost a
// GJK distance instead of a BVH traversal.
#include "objsearch/geometry/mesh.hpp"

namespace objsearch::geometry {

/// The hull's outward triangles over the mesh's own vertices; throws Error
/// naming `what` when the points span no volume (fewer than 4 or flat).
TriangleMesh convex_hull(const TriangleMesh& mesh, const std::string& what);

}  // namespace objsearch::geometry
