#include "domain.hpp"

namespace objsearch::omega2::detail {

std::vector<Step> to_steps(const Hierarchy& h, const std::vector<HAction>& actions) {
  std::vector<Step> steps;
  int at = h.start;
  std::vector<int> progress(h.containers.size(), 0);
  for (const HAction& a : actions) {
    // A by-object pick happens at its object's key-place (a container group has several).
    const int k = a.kind == 0                          ? a.index
                  : h.containers[a.index].by_object ? h.containers[a.index].object_keyplace[a.object]
                                                     : h.containers[a.index].keyplace;
    if (k != at) steps.push_back(Step::move(k));
    at = k;
    if (a.kind == 1 && h.containers[a.index].by_object)
      steps.push_back(Step::pick(h.containers[a.index].sub.objects[a.object]));
    else if (a.kind == 1)
      for (int i = 0; i < a.count; ++i) steps.push_back(Step::pick(h.containers[a.index].objects[progress[a.index]++]));
  }
  return steps;
}

}  // namespace objsearch::omega2::detail
