// The world of a scene with hidden objects: the robot's problems per
// revealed set, the truth, and perfect perception from the scene.
#include "objsearch/session/hidden_world.hpp"

#include <algorithm>
#include <chrono>

#include "objsearch/error.hpp"
#include "objsearch/session/simulate.hpp"

namespace objsearch::session {

HiddenWorld::HiddenWorld(geometry::Scene scene, builder::BuildOptions options, RunContext ctx)
    : builder_(std::move(scene), std::move(options), std::move(ctx)) {
  const auto& hidden = builder_.hidden_objects();
  for (const auto& o : hidden) hidden_ids_.push_back(o.id);
  builder_.set_revealed(hidden);
  truth_ = builder_.problem();
  const std::size_t first = builder_.scene().objects.size() - hidden.size();
  for (std::size_t h = 0; h < hidden.size(); ++h) {
    std::vector<View> views;
    for (const builder::ObjectView& v : builder_.object_views(static_cast<int>(first + h))) {
      View w{v.keyplace, {}};
      bool possible = true;
      for (int x : v.occluders) {
        const int o = truth_.object_index(builder_.scene().objects[x].id);
        possible = possible && o >= 0;
        w.occluders.push_back(o);
      }
      if (possible) views.push_back(std::move(w));
    }
    hidden_views_.push_back(std::move(views));
  }
}

const Problem& HiddenWorld::known(const std::vector<bool>& revealed) {
  if (revealed.size() != hidden_ids_.size())
    throw Error("HiddenWorld: " + std::to_string(revealed.size()) + " flags for " +
                std::to_string(hidden_ids_.size()) + " hidden objects");
  auto it = known_.find(revealed);
  if (it != known_.end()) return it->second;
  std::vector<geometry::MovableObject> objects;
  for (std::size_t h = 0; h < revealed.size(); ++h)
    if (revealed[h]) objects.push_back(builder_.hidden_objects()[h]);
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t before = builder_.stages_run().size();
  builder_.set_revealed(std::move(objects));
  Problem p = builder_.problem();
  build_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++builds_;
  build_stages_.emplace_back(builder_.stages_run().begin() + static_cast<long>(before), builder_.stages_run().end());
  // The session carries its state over by key-place id: they must stay.
  bool same = p.keyplaces.size() == truth_.keyplaces.size();
  for (std::size_t k = 0; same && k < p.keyplaces.size(); ++k) same = p.keyplaces[k].id == truth_.keyplaces[k].id;
  if (!same) throw Error("HiddenWorld: internal: a reveal changed the key-places");
  return known_.emplace(revealed, std::move(p)).first->second;
}

std::vector<bool> HiddenWorld::removed_in_truth(const std::vector<std::string>& removed) const {
  std::vector<bool> out(truth_.objects.size(), false);
  for (const std::string& id : removed) {
    const int o = truth_.object_index(id);
    if (o >= 0) out[o] = true;
  }
  return out;
}

std::vector<bool> HiddenWorld::revealed_at_start() const {
  std::vector<bool> out(hidden());
  for (std::size_t h = 0; h < hidden(); ++h) out[h] = visible(h, truth_.start, {});
  return out;
}

bool HiddenWorld::visible(std::size_t h, int at, const std::vector<std::string>& removed) const {
  const std::vector<bool> gone = removed_in_truth(removed);
  for (const View& v : hidden_views_.at(h))
    if (v.keyplace == at && std::all_of(v.occluders.begin(), v.occluders.end(), [&](int o) { return gone[o]; }))
      return true;
  return false;
}

bool HiddenWorld::target_seen(int cell, int at, const std::vector<std::string>& removed) const {
  return cell_visible(truth_, cell, at, removed_in_truth(removed));
}

}  // namespace objsearch::session
