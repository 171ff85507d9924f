#include "objsearch/geometry/shape.hpp"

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
