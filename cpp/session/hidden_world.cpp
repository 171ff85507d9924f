// The world of a scene with hidden objects: the robot's problems per
// revealed set, the truth, and perfect perception from the scene.
#include "objsearch/session/hidden_world.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>

#include "objsearch/error.hpp"
#include "objsearch/session/simulate.hpp"

namespace objsearch::session {

namespace {

/// A key for the problem cache: the corrections, in order, exactly.
std::string key_of(const std::vector<geometry::ObjectCorrection>& corrected) {
  std::string key;
  char buf[32];
  for (const geometry::ObjectCorrection& c : corrected) {
    key += c.id + (c.missing ? "|missing|" : "|") + c.container + "|";
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) {
        std::snprintf(buf, sizeof buf, "%.17g,", c.pose.matrix()(i, j));
        key += buf;
      }
    key += ";";
  }
  return key;
}

int scene_index(const geometry::Scene& scene, const std::string& id) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].id == id) return static_cast<int>(i);
  throw Error("HiddenWorld: internal: no object '" + id + "' in the scene");
}

}  // namespace

HiddenWorld::HiddenWorld(geometry::Scene scene, builder::BuildOptions options, RunContext ctx,
                         std::vector<geometry::ObjectCorrection> world)
    : builder_(std::move(scene), std::move(options), std::move(ctx)), world_(std::move(world)) {
  const auto& hidden = builder_.hidden_objects();
  for (const auto& o : hidden) hidden_ids_.push_back(o.id);
  for (std::size_t c = 0; c < world_.size(); ++c)
    if (std::find(hidden_ids_.begin(), hidden_ids_.end(), world_[c].id) != hidden_ids_.end())
      throw Error("world[" + std::to_string(c) + "]: object '" + world_[c].id +
                  "' is hidden: the world corrects the map, and a hidden object is where the scene has it");
  builder_.set_revealed(hidden);
  // Key-places from the map with every hidden object, as without a world
  // (the corrections below keep them); the world checked whole first.
  if (!world_.empty()) {
    builder_.keyplaces();
    builder_.set_corrections(world_);
  }
  // Each corrected object's mapped place, with every other object where the
  // world has it: seen empty where the object's surface there would be seen.
  // (A place another object fills in the world is never seen empty: the
  // robot finds out when it tries the pick.)
  auto views_by_id = [&](int object) {
    std::vector<std::pair<int, std::vector<std::string>>> out;
    for (const builder::ObjectView& v : builder_.object_views(object)) {
      std::vector<std::string> ids;
      for (int x : v.occluders) ids.push_back(builder_.scene().objects[x].id);
      out.emplace_back(v.keyplace, std::move(ids));
    }
    return out;
  };
  empty_views_.resize(world_.size());
  seen_views_.resize(world_.size());
  for (std::size_t c = 0; c < world_.size(); ++c) {
    std::vector<geometry::ObjectCorrection> others = world_;
    others.erase(others.begin() + static_cast<long>(c));
    try {
      builder_.set_corrections(std::move(others));
    } catch (const Error&) {
      continue;
    }
    empty_views_[c] = views_by_id(scene_index(builder_.scene(), world_[c].id));
  }
  // Which mapped places each moved object fills: with it where the world
  // has it and every other corrected object gone but one, that one's
  // mapped place overlaps it.
  displaces_.resize(world_.size());
  for (std::size_t c = 0; c < world_.size(); ++c) {
    if (world_[c].missing) continue;
    for (std::size_t d = 0; d < world_.size(); ++d) {
      if (d == c) continue;
      std::vector<geometry::ObjectCorrection> only{world_[c]};
      for (std::size_t e = 0; e < world_.size(); ++e)
        if (e != c && e != d) {
          geometry::ObjectCorrection gone;
          gone.id = world_[e].id;
          gone.missing = true;
          only.push_back(gone);
        }
      try {
        builder_.set_corrections(std::move(only));
      } catch (const Error&) {
        displaces_[c].push_back(d);
      }
    }
  }
  if (!world_.empty()) builder_.set_corrections(world_);
  truth_ = builder_.problem();
  for (std::size_t c = 0; c < world_.size(); ++c)
    if (!world_[c].missing) seen_views_[c] = views_by_id(scene_index(builder_.scene(), world_[c].id));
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

const Problem& HiddenWorld::known(const std::vector<bool>& revealed) { return known(revealed, {}); }

const Problem& HiddenWorld::known(const std::vector<bool>& revealed,
                                  const std::vector<geometry::ObjectCorrection>& corrected) {
  if (revealed.size() != hidden_ids_.size())
    throw Error("HiddenWorld: " + std::to_string(revealed.size()) + " flags for " +
                std::to_string(hidden_ids_.size()) + " hidden objects");
  auto key = std::make_pair(revealed, key_of(corrected));
  auto it = known_.find(key);
  if (it != known_.end()) return it->second;
  std::vector<geometry::MovableObject> objects;
  for (std::size_t h = 0; h < revealed.size(); ++h)
    if (revealed[h]) objects.push_back(builder_.hidden_objects()[h]);
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t before = builder_.stages_run().size();
  if (!world_.empty()) builder_.set_corrections(corrected);  // a subset of the world's: fits beside every object
  builder_.set_revealed(std::move(objects));
  Problem p = builder_.problem();
  build_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++builds_;
  build_stages_.emplace_back(builder_.stages_run().begin() + static_cast<long>(before), builder_.stages_run().end());
  // The session carries its state over by key-place id: they must stay.
  bool same = p.keyplaces.size() == truth_.keyplaces.size();
  for (std::size_t k = 0; same && k < p.keyplaces.size(); ++k) same = p.keyplaces[k].id == truth_.keyplaces[k].id;
  if (!same) throw Error("HiddenWorld: internal: a reveal changed the key-places");
  return known_.emplace(std::move(key), std::move(p)).first->second;
}

HiddenWorld::Sight HiddenWorld::sight(std::size_t c, int at, const std::vector<std::string>& removed) const {
  const std::set<std::string> gone(removed.begin(), removed.end());
  auto clear = [&](const std::vector<std::pair<int, std::vector<std::string>>>& views) {
    for (const auto& [k, occluders] : views)
      if (k == at && std::all_of(occluders.begin(), occluders.end(), [&](const std::string& id) { return gone.count(id); }))
        return true;
    return false;
  };
  if (clear(seen_views_.at(c))) return kSeen;
  if (clear(empty_views_.at(c))) return kEmpty;
  return kNothing;
}

geometry::ObjectCorrection HiddenWorld::correction(std::size_t c, Sight seen) const {
  const geometry::ObjectCorrection& w = world_.at(c);
  if (seen == kSeen || w.missing) return w;
  geometry::ObjectCorrection gone;
  gone.id = w.id;
  gone.missing = true;
  return gone;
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
