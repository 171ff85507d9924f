// What a build loses, in words: the share of the prior no plan can find and
// why (docs/motion.md, "What a build loses, and why an object cannot be
// picked").
#include "objsearch/builder/problem_builder.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include "stages.hpp"

namespace objsearch::builder {
namespace {

std::string percent(double part, double whole) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%", whole > 0 ? 100.0 * part / whole : 0.0);
  return buf;
}

bool nothing_pickable(const BuildReport& r) { return r.objects > 0 && r.objects_unpickable.size() == r.objects; }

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
  const bool none_pickable = nothing_pickable(*this);
  if (!(share_lost() > threshold) && !none_pickable) return {};
  return "warning: " +
         (none_pickable ? std::string("no object can be picked")
                        : percent(weight_unseen + weight_unreachable, weight_total) +
                              " of the prior's weight cannot be found") +
         "; " + loss_reasons();
}

std::string BuildReport::loss_reasons() const {
  // Reasons by count; "blocked" is a consequence of the others, so it is
  // the main reason only when nothing else is named.
  std::map<std::string, std::size_t> counts;
  for (const auto& r : unpickable_reasons) ++counts[r];
  std::vector<std::pair<std::string, std::size_t>> reasons(counts.begin(), counts.end());
  const std::string blocked = detail::kBlockedReason;
  std::stable_sort(reasons.begin(), reasons.end(), [&](const auto& a, const auto& b) {
    if ((a.first == blocked) != (b.first == blocked)) return b.first == blocked;
    return a.second > b.second;
  });
  auto counted = [](const std::pair<std::string, std::size_t>& r, const char* unit) {
    return r.first + " (" + std::to_string(r.second) + unit + ")";
  };
  const std::string camera = "camera cannot see (" + std::to_string(cells_unseen) + " cells, " +
                             percent(weight_unseen, weight_total) + " of the weight, seen from no key-place)";
  // The unseen weight is the main loss, or else the commonest pick failure.
  const bool camera_main = !nothing_pickable(*this) && weight_unseen >= weight_unreachable;
  std::vector<std::string> others;
  std::string main = "none found";
  if (camera_main) main = camera;
  else if (cells_unseen > 0) others.push_back(camera);
  for (std::size_t k = 0; k < reasons.size(); ++k) {
    if (k == 0 && !camera_main) main = counted(reasons[k], " objects");
    else others.push_back(counted(reasons[k], ""));
  }
  std::string out = "main reason: " + main;
  for (std::size_t k = 0; k < others.size(); ++k) out += (k == 0 ? "; also: " : ", ") + others[k];
  return out;
}

}  // namespace objsearch::builder
