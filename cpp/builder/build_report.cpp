// What a build loses, in words: the share of the prior no plan can find and
// why (see docs/motion.md, "Why an object cannot be picked").
#include "objsearch/builder/problem_builder.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

namespace objsearch::builder {
namespace {

std::string percent(double part, double whole) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%", whole > 0 ? 100.0 * part / whole : 0.0);
  return buf;
}

const char* kBlocked = "blocked by objects that cannot be picked";

}  // namespace

double BuildReport::share_lost() const {
  return weight_total > 0 ? (weight_unseen + weight_unreachable) / weight_total : 0.0;
}

std::string BuildReport::loss_summary() const {
  return percent(weight_unseen + weight_unreachable, weight_total) + " of the prior's weight cannot be found (" +
         percent(weight_unseen, weight_total) + " seen from no key-place, " +
         percent(weight_unreachable, weight_total) + " behind objects that cannot be picked); " +
         std::to_string(objects_unpickable.size()) + " of " + std::to_string(objects) +
         " objects cannot be picked";
}

std::string BuildReport::loss_warning(double threshold) const {
  const bool none_pickable = objects > 0 && objects_unpickable.size() == objects;
  if (!(share_lost() > threshold) && !none_pickable) return {};
  return "warning: " +
         (none_pickable ? std::string("no object can be picked")
                        : percent(weight_unseen + weight_unreachable, weight_total) +
                              " of the prior's weight cannot be found") +
         "; " + loss_reasons();
}

std::string BuildReport::loss_reasons() const {
  const bool none_pickable = objects > 0 && objects_unpickable.size() == objects;
  // Reasons by count; "blocked" is a consequence of the others, so it is
  // the main reason only when nothing else is named.
  std::map<std::string, std::size_t> counts;
  for (const auto& r : unpickable_reasons) ++counts[r];
  std::vector<std::pair<std::string, std::size_t>> reasons(counts.begin(), counts.end());
  std::stable_sort(reasons.begin(), reasons.end(), [](const auto& a, const auto& b) {
    if ((a.first == kBlocked) != (b.first == kBlocked)) return b.first == kBlocked;
    return a.second > b.second;
  });
  const std::string camera = "camera cannot see (" + std::to_string(cells_unseen) + " cells, " +
                             percent(weight_unseen, weight_total) + " of the weight, seen from no key-place)";
  const bool camera_main = !none_pickable && weight_unseen >= weight_unreachable;
  std::string main;
  if (camera_main) main = camera;
  else if (!reasons.empty())
    main = reasons.front().first + " (" + std::to_string(reasons.front().second) + " objects)";
  std::string out = "main reason: " + (main.empty() ? std::string("none found") : main);
  std::string others = !camera_main && cells_unseen > 0 ? camera : "";
  for (const auto& [why, count] : reasons) {
    if (main.rfind(why, 0) == 0) continue;
    others += (others.empty() ? "" : ", ") + why + " (" + std::to_string(count) + ")";
  }
  if (!others.empty()) out += "; also: " + others;
  return out;
}

}  // namespace objsearch::builder
