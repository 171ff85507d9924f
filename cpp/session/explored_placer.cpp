// A session's places chosen in explored space by its builder.
#include "objsearch/session/explored_placer.hpp"

#include <map>
#include <mutex>
#include <string>

#include "objsearch/error.hpp"
#include "objsearch/session/build_motions.hpp"

namespace objsearch::session {

builder::ExploredState explored_state(builder::ProblemBuilder& builder, const SearchSession& session,
                                      const Action& planned) {
  const Problem& p = session.problem();
  const Problem& bp = builder.problem();
  const geometry::Scene& scene = builder.scene();
  bool same = p.cells.size() == bp.cells.size() && p.objects.size() == bp.objects.size();
  for (std::size_t i = 0; same && i < p.objects.size(); ++i) same = p.objects[i].id == bp.objects[i].id;
  if (!same)
    throw Error("explored placement: the session's problem (" + std::to_string(p.objects.size()) + " objects, " +
                std::to_string(p.cells.size()) + " cells) is not its builder's (" + std::to_string(bp.objects.size()) +
                " objects, " + std::to_string(bp.cells.size()) + " cells): rebuild the placer with the builder "
                "that made the problem");
  std::vector<int> scene_of(p.objects.size());
  for (std::size_t i = 0; i < p.objects.size(); ++i) scene_of[i] = scene.object_index(p.objects[i].id);

  builder::ExploredState st;
  st.object = scene_of.at(planned.target);
  const std::size_t n = scene.objects.size();
  st.moved.assign(n, false);
  st.stands.resize(n);
  for (std::size_t i = 0; i < n; ++i) st.stands[i] = scene.objects[i].pose;
  std::vector<bool> removed = session.removed();
  removed[planned.target] = true;
  for (std::size_t i = 0; i < p.objects.size(); ++i)
    if (removed[i]) st.moved[scene_of[i]] = true;
  // Where the moved ones stand: their recorded poses, else the build's place.
  for (const builder::Placement& b : builder.placements()) st.stands[b.object] = b.pose;
  for (const DoneStep& d : session.history())
    if (d.kind == Action::Kind::pick && d.placed && d.target >= 0) st.stands[scene_of[d.target]] = pose_from_array(d.placed_pose);
  // Seen: by the session, at the start, or now, behind the object.
  const std::vector<int>& pc = builder.problem_cells();
  std::vector<bool> now(p.cells.size(), false);
  for (int c : visible_cells(p, session.keyplace(), removed)) now[c] = true;
  st.explored.assign(pc.size(), false);
  for (std::size_t i = 0; i < pc.size(); ++i)
    st.explored[i] = pc[i] == -1 || (pc[i] >= 0 && (session.seen()[pc[i]] || now[pc[i]]));
  return st;
}

namespace {

std::string state_key(const builder::ExploredState& st) {
  std::string k = std::to_string(st.object) + ':';
  for (bool b : st.explored) k += b ? '1' : '0';
  k += ':';
  for (std::size_t i = 0; i < st.moved.size(); ++i) {
    if (!st.moved[i]) continue;
    const PoseArray a = pose_array(st.stands[i]);
    k += std::to_string(i);
    for (double v : a) k.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  return k;
}

}  // namespace

Placer explored_placer(std::shared_ptr<builder::ProblemBuilder> builder) {
  if (!builder) throw Error("explored_placer: no builder");
  struct Memo {
    std::mutex mutex;
    std::map<std::string, PlacementChoice> chosen;
  };
  auto memo = std::make_shared<Memo>();
  return [builder, memo](const SearchSession& session, const Action& planned) {
    const builder::ExploredState st = explored_state(*builder, session, planned);
    const std::string key = state_key(st);
    std::lock_guard<std::mutex> lock(memo->mutex);
    if (auto it = memo->chosen.find(key); it != memo->chosen.end()) return it->second;
    const builder::Placement pl = builder->place_now(st);
    PlacementChoice c;
    c.surface = pl.surface;
    c.pose = pose_array(pl.pose);
    c.seconds = pl.seconds.front();
    memo->chosen.emplace(key, c);
    return c;
  };
}

}  // namespace objsearch::session
