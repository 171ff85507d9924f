#pragma once
// The search problem of docs/problem-format.md (objsearch.problem/1) as
// plain C++ data. Names are resolved to indices at load; the JSON layer maps
// them back on write.
#include <cstddef>
#include <string>
#include <vector>

namespace objsearch {

enum class KeyplaceKind { Start, Container, Viewpoint };
const char* to_string(KeyplaceKind kind);

struct Keyplace {
  std::string id;
  KeyplaceKind kind = KeyplaceKind::Container;
};

/// One way to pick an object: its duration and the objects that must be gone.
struct Grasp {
  double time = 0.0;
  std::vector<int> blocked_by;  ///< object indices
};

struct Object {
  std::string id;
  int keyplace = -1;  ///< index of a container key-place
  /// One grasp for the `pick_time`/`blocked_by` form, one or more for the
  /// `grasps` form; `has_grasp_list` says which form the file used.
  std::vector<Grasp> grasps;
  bool has_grasp_list = false;

  /// The shortest grasp time (a lower bound on the pick's duration).
  double min_time() const;
};

struct View {
  int keyplace = -1;            ///< key-place index
  std::vector<int> occluders;  ///< object indices
};

struct Cell {
  double weight = 0.0;
  std::vector<View> views;
};

struct Problem {
  std::string name;
  std::vector<Keyplace> keyplaces;
  int start = 0;
  std::vector<std::vector<double>> travel_time;  ///< [from][to]
  std::vector<Object> objects;
  std::vector<Cell> cells;
  /// Unknown top-level keys (`meta`, ...), kept verbatim as a JSON object text.
  std::string extra_json = "{}";

  double total_weight() const;
  int keyplace_index(const std::string& id) const;  ///< -1 when absent
  int object_index(const std::string& id) const;    ///< -1 when absent
  /// True when the problem is Dogar's special case: one key-place.
  bool single_keyplace() const { return keyplaces.size() == 1; }
};

}  // namespace objsearch
