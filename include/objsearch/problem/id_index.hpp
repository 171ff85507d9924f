#pragma once
// Id -> index of a problem's objects and key-places, built once for work
// that looks up many ids (reading a file, resolving a plan's steps):
// Problem::object_index and keyplace_index scan, which is quadratic over
// 20,000 ids. The first of equal ids wins, as in a scan.
#include <string>
#include <unordered_map>

#include "objsearch/problem/problem.hpp"

namespace objsearch {

class IdIndex {
 public:
  explicit IdIndex(const Problem& p) {
    for (std::size_t i = 0; i < p.objects.size(); ++i) objects_.emplace(p.objects[i].id, static_cast<int>(i));
    for (std::size_t i = 0; i < p.keyplaces.size(); ++i) keyplaces_.emplace(p.keyplaces[i].id, static_cast<int>(i));
  }
  int object(const std::string& id) const { return find(objects_, id); }      ///< -1 when absent
  int keyplace(const std::string& id) const { return find(keyplaces_, id); }  ///< -1 when absent

 private:
  static int find(const std::unordered_map<std::string, int>& m, const std::string& id) {
    const auto it = m.find(id);
    return it == m.end() ? -1 : it->second;
  }
  std::unordered_map<std::string, int> objects_, keyplaces_;
};

}  // namespace objsearch
