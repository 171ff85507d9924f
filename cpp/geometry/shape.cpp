#include "objsearch/geometry/shape.hpp"

#include <algorithm>
#include <cmath>

namespace objsearch::geometry {

Shape Shape::box(const Vec3& size) {
  Shape s;
  s.kind = Kind::Box;
  s.size = size;
  return s;
}

Shape Shape::cylinder(double radius, double length) {
  Shape s;
  s.kind = Kind::Cylinder;
  s.radius = radius;
  s.length = length;
  return s;
}

Shape Shape::sphere(double radius) {
  Shape s;
  s.kind = Kind::Sphere;
  s.radius = radius;
  return s;
}

TriangleMesh Shape::triangles() const {
  switch (kind) {
    case Kind::Box: return box_mesh(size);
    case Kind::Cylinder: return cylinder_mesh(radius, length);
    case Kind::Sphere: return sphere_mesh(radius);
    case Kind::Mesh: return mesh;
  }
  return {};
}

Aabb Shape::local_bounds() const {
  switch (kind) {
    case Kind::Box: return {-size / 2, size / 2};
    case Kind::Cylinder: return {Vec3(-radius, -radius, -length / 2), Vec3(radius, radius, length / 2)};
    case Kind::Sphere: return {Vec3::Constant(-radius), Vec3::Constant(radius)};
    case Kind::Mesh: return mesh.bounds();
  }
  return {};
}

double Shape::width_along(const Vec3& d) const {
  switch (kind) {
    case Kind::Box: return size.x() * std::abs(d.x()) + size.y() * std::abs(d.y()) + size.z() * std::abs(d.z());
    case Kind::Cylinder: return 2.0 * radius * std::hypot(d.x(), d.y()) + length * std::abs(d.z());
    case Kind::Sphere: return 2.0 * radius;
    case Kind::Mesh: {
      if (mesh.vertices.empty()) return 0.0;
      double lo = mesh.vertices.front().dot(d), hi = lo;
      for (const Vec3& v : mesh.vertices) lo = std::min(lo, v.dot(d)), hi = std::max(hi, v.dot(d));
      return hi - lo;
    }
  }
  return 0.0;
}

const char* to_string(Shape::Kind kind) {
  switch (kind) {
    case Shape::Kind::Box: return "box";
    case Shape::Kind::Cylinder: return "cylinder";
    case Shape::Kind::Sphere: return "sphere";
    case Shape::Kind::Mesh: return "mesh";
  }
  return "?";
}

}  // namespace objsearch::geometry
