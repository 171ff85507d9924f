#include "objsearch/problem/problem.hpp"

#include <algorithm>

namespace objsearch {

const char* to_string(KeyplaceKind kind) {
  switch (kind) {
    case KeyplaceKind::Start: return "start";
    case KeyplaceKind::Container: return "container";
    case KeyplaceKind::Viewpoint: return "viewpoint";
  }
  return "?";
}

double Object::min_time() const {
  double t = grasps.empty() ? 0.0 : grasps.front().time;
  for (const Grasp& g : grasps) t = std::min(t, g.time);
  return t;
}

double Problem::total_weight() const {
  double w = 0.0;
  for (const Cell& c : cells) w += c.weight;
  return w;
}

int Problem::keyplace_index(const std::string& id) const {
  for (std::size_t i = 0; i < keyplaces.size(); ++i)
    if (keyplaces[i].id == id) return static_cast<int>(i);
  return -1;
}

int Problem::object_index(const std::string& id) const {
  for (std::size_t i = 0; i < objects.size(); ++i)
    if (objects[i].id == id) return static_cast<int>(i);
  return -1;
}

}  // namespace objsearch
