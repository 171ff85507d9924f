// Corrections of known objects, from a robot's camera to the session
// (include/objsearch/session/corrections.hpp).
#include "objsearch/session/corrections.hpp"

#include <array>
#include <map>

#include <nlohmann/json.hpp>

#include "objsearch/error.hpp"
#include "objsearch/geometry/scene_io.hpp"
#include "objsearch/session/build_motions.hpp"

namespace objsearch::session {

using nlohmann::json;

namespace {

json parsed_list(const std::string& text, const std::string& where) {
  if (text.empty()) return json::array();
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw Error(where + ": not JSON: " + e.what());
  }
  if (!j.is_array()) throw Error(where + ": must be a list of corrections");
  for (std::size_t i = 0; i < j.size(); ++i)
    if (!j[i].is_object() || !j[i].contains("id") || !j[i]["id"].is_string())
      throw Error(where + "[" + std::to_string(i) + "]: must be an entry with an id");
  return j;
}

using CellKey = std::array<double, 4>;

/// Where each of the builder's problem cells is (centre, yaw): the same
/// target pose in two builds of one scene is the same cell.
std::vector<CellKey> problem_cell_keys(builder::ProblemBuilder& builder) {
  const std::vector<int>& pc = builder.problem_cells();
  const perception::CellSet& cells = builder.cells();
  std::vector<CellKey> out(builder.problem().cells.size());
  for (std::size_t b = 0; b < pc.size(); ++b)
    if (pc[b] >= 0) {
      const perception::Cell& c = cells.cells[b];
      out[pc[b]] = {c.centre.x(), c.centre.y(), c.centre.z(), c.yaw};
    }
  return out;
}

}  // namespace

void apply_corrections(SearchSession& session, builder::ProblemBuilder& builder, const std::string& entries,
                       bool moved_during_search) {
  const json given = parsed_list(entries, "corrections");
  const Problem& p = session.problem();
  for (const json& e : given) {
    const std::string id = e["id"].get<std::string>();
    const int o = p.object_index(id);
    // A picked object was carried away (and put down): the scene has no
    // pose of it to correct, and the session has counted it gone.
    if (o >= 0 && session.removed()[o])
      throw Error("corrections: object '" + id +
                  "' was picked by the search already: it is not where the scene had it, and nothing stands "
                  "behind it any more (correct only objects still standing)");
  }
  json merged = parsed_list(session.corrected_objects(), "the session's corrections");
  for (const json& e : given) {
    bool replaced = false;
    for (json& m : merged)
      if (m["id"] == e["id"]) m = e, replaced = true;
    if (!replaced) merged.push_back(e);
  }
  const std::string text = merged.dump();
  const std::vector<geometry::ObjectCorrection> before = builder.corrections();
  std::map<CellKey, int> old_cells;
  if (moved_during_search) {
    const std::vector<CellKey> keys = problem_cell_keys(builder);
    for (std::size_t c = 0; c < keys.size(); ++c) old_cells.emplace(keys[c], static_cast<int>(c));
  }
  builder.set_corrections(geometry::corrections_from_yaml(text, "corrections"));
  try {
    Problem updated = builder.problem();
    if (moved_during_search) {
      std::vector<int> cell_of_old;
      for (const CellKey& k : problem_cell_keys(builder)) {
        const auto it = old_cells.find(k);
        cell_of_old.push_back(it == old_cells.end() ? -1 : it->second);
      }
      session.update_problem_moved(std::move(updated), cell_of_old, motions_from_report(builder.report()));
    } else {
      session.update_problem(std::move(updated), motions_from_report(builder.report()));
    }
  } catch (...) {
    builder.set_corrections(before);  // checked before: it fits
    throw;
  }
  session.set_corrected_objects(text);
}

void restore_corrections(builder::ProblemBuilder& builder, const std::string& session_path) {
  const std::string text = SearchSession::saved_corrected_objects(session_path);
  builder.set_corrections(text.empty() ? std::vector<geometry::ObjectCorrection>{}
                                       : geometry::corrections_from_yaml(text, session_path + ": corrected"));
}

}  // namespace objsearch::session
