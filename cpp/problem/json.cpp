#include "objsearch/problem/json.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <array>
#include <map>
#include <set>
#include <sstream>
#include <unistd.h>

#include "objsearch/compressed_file.hpp"
#include "objsearch/error.hpp"
#include "objsearch/problem/id_index.hpp"
#include "objsearch/problem/validate.hpp"
#include "objsearch/search/termination.hpp"

namespace objsearch {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& source, const std::string& where, const std::string& why) {
  throw Error(source + ": " + where + ": " + why);
}

const char* type_name(const json& j) {
  return j.type_name();
}

const json& require(const json& obj, const char* key, const std::string& source, const std::string& where) {
  auto it = obj.find(key);
  if (it == obj.end()) fail(source, where, std::string("missing required field '") + key + "'");
  return *it;
}

void expect_object(const json& j, const std::string& source, const std::string& where) {
  if (!j.is_object()) fail(source, where, std::string("must be an object, not ") + type_name(j));
}
void expect_array(const json& j, const std::string& source, const std::string& where) {
  if (!j.is_array()) fail(source, where, std::string("must be an array, not ") + type_name(j));
}
std::string get_string(const json& j, const std::string& source, const std::string& where) {
  if (!j.is_string()) fail(source, where, std::string("must be a string, not ") + type_name(j));
  return j.get<std::string>();
}
double get_number(const json& j, const std::string& source, const std::string& where) {
  if (!j.is_number()) fail(source, where, std::string("must be a number, not ") + type_name(j));
  double v = j.get<double>();
  if (!std::isfinite(v)) fail(source, where, "must be a finite number");
  return v;
}
void reject_unknown_keys(const json& obj, std::initializer_list<const char*> known,
                         const std::string& source, const std::string& where) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool ok = false;
    for (const char* k : known) ok = ok || it.key() == k;
    if (!ok) fail(source, where + "." + it.key(), "unknown field (allowed: " + [&] {
      std::string s;
      for (const char* k : known) s += (s.empty() ? "" : ", ") + std::string(k);
      return s;
    }() + ")");
  }
}

std::vector<int> object_list(const json& j, const IdIndex& p, const std::string& source,
                             const std::string& where) {
  expect_array(j, source, where);
  std::vector<int> out;
  for (std::size_t i = 0; i < j.size(); ++i) {
    std::string at = where + "[" + std::to_string(i) + "]";
    std::string id = get_string(j[i], source, at);
    int o = p.object(id);
    if (o < 0) fail(source, at, "names no object ('" + id + "')");
    out.push_back(o);
  }
  return out;
}

int keyplace_ref(const json& j, const IdIndex& p, const std::string& source, const std::string& where) {
  std::string id = get_string(j, source, where);
  int k = p.keyplace(id);
  if (k < 0) fail(source, where, "names no key-place ('" + id + "')");
  return k;
}

std::vector<View> view_list(const json& views, const IdIndex& ids, const std::string& source, const std::string& at) {
  expect_array(views, source, at);
  std::vector<View> out;
  out.reserve(views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    std::string vat = at + "[" + std::to_string(v) + "]";
    expect_object(views[v], source, vat);
    reject_unknown_keys(views[v], {"keyplace", "occluders"}, source, vat);
    View view;
    view.keyplace = keyplace_ref(require(views[v], "keyplace", source, vat), ids, source, vat + ".keyplace");
    view.occluders = object_list(require(views[v], "occluders", source, vat), ids, source, vat + ".occluders");
    out.push_back(std::move(view));
  }
  return out;
}

void read_cell_list(const json& cells, const IdIndex& ids, const std::string& source, Problem& p) {
  expect_array(cells, source, "cells");
  p.cells.reserve(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if ((i & 4095) == 0) StopScope::poll(source.c_str());
    std::string at = "cells[" + std::to_string(i) + "]";
    expect_object(cells[i], source, at);
    reject_unknown_keys(cells[i], {"weight", "views"}, source, at);
    Cell c;
    c.weight = get_number(require(cells[i], "weight", source, at), source, at + ".weight");
    c.views = view_list(require(cells[i], "views", source, at), ids, source, at + ".views");
    p.cells.push_back(std::move(c));
  }
}

/// A whole number in [lo, hi] (a JSON integer: 3.0 is refused).
std::int64_t get_count(const json& j, std::int64_t lo, std::int64_t hi, const std::string& source,
                       const std::string& where) {
  if (!j.is_number_integer()) fail(source, where, std::string("must be a whole number, not ") + type_name(j));
  const bool too_big = j.is_number_unsigned() && j.get<std::uint64_t>() > static_cast<std::uint64_t>(hi);
  const std::int64_t v = too_big ? hi + 1 : j.get<std::int64_t>();
  if (v < lo || v > hi) fail(source, where, "must be from " + std::to_string(lo) + " to " + std::to_string(hi));
  return v;
}

/// The compact form: `cell_views` lists each distinct view list once,
/// `cell_runs` gives [view list, weight, count] for consecutive cells.
void read_cell_runs(const json& root, const IdIndex& ids, const std::string& source, Problem& p) {
  const json& lists = require(root, "cell_views", source, "cell_views");
  expect_array(lists, source, "cell_views");
  std::vector<std::vector<View>> views;
  views.reserve(lists.size());
  for (std::size_t i = 0; i < lists.size(); ++i) {
    const std::string at = "cell_views[" + std::to_string(i) + "]";
    views.push_back(view_list(lists[i], ids, source, at));
    if (views.back().empty()) fail(source, at, "must list at least one view");
  }
  const json& runs = require(root, "cell_runs", source, "cell_runs");
  expect_array(runs, source, "cell_runs");
  // Counted before anything is allocated: a run of 10^15 cells is refused.
  std::vector<std::int64_t> counts(runs.size());
  std::int64_t total = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::string at = "cell_runs[" + std::to_string(r) + "]";
    if (!runs[r].is_array() || runs[r].size() != 3) fail(source, at, "must be [view list index, weight, count]");
    get_count(runs[r][0], 0, static_cast<std::int64_t>(views.size()) - 1, source, at + "[0]");
    counts[r] = get_count(runs[r][2], 1, kMaxCells, source, at + "[2]");
    total += counts[r];
    if (total > kMaxCells)
      fail(source, "cell_runs", "more than " + std::to_string(kMaxCells) + " cells in all (the format's limit)");
  }
  p.cells.reserve(static_cast<std::size_t>(total));
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::string at = "cell_runs[" + std::to_string(r) + "]";
    const std::size_t list = runs[r][0].get<std::size_t>();
    Cell c;
    c.weight = get_number(runs[r][1], source, at + "[1]");
    c.views = views[list];
    for (std::int64_t k = 0; k < counts[r]; ++k) {
      if ((p.cells.size() & 4095) == 0) StopScope::poll(source.c_str());
      p.cells.push_back(c);
    }
  }
}

Problem parse_problem(const json& root, const std::string& source) {
  expect_object(root, source, "(top level)");
  Problem p;
  std::string format = get_string(require(root, "format", source, "format"), source, "format");
  if (format != kProblemFormat)
    fail(source, "format", "must be '" + std::string(kProblemFormat) + "', not '" + format + "'");
  if (auto it = root.find("name"); it != root.end()) p.name = get_string(*it, source, "name");

  // Key-places and object ids first: everything else refers to them by name.
  const json& kps = require(root, "keyplaces", source, "keyplaces");
  expect_array(kps, source, "keyplaces");
  if (kps.empty()) fail(source, "keyplaces", "must list at least one key-place");
  for (std::size_t i = 0; i < kps.size(); ++i) {
    std::string at = "keyplaces[" + std::to_string(i) + "]";
    expect_object(kps[i], source, at);
    reject_unknown_keys(kps[i], {"id", "kind"}, source, at);
    Keyplace kp;
    kp.id = get_string(require(kps[i], "id", source, at), source, at + ".id");
    std::string kind = get_string(require(kps[i], "kind", source, at), source, at + ".kind");
    if (kind == "start") kp.kind = KeyplaceKind::Start;
    else if (kind == "container") kp.kind = KeyplaceKind::Container;
    else if (kind == "viewpoint") kp.kind = KeyplaceKind::Viewpoint;
    else fail(source, at + ".kind", "must be one of start, container, viewpoint, not '" + kind + "'");
    p.keyplaces.push_back(kp);
  }
  const json& objs = require(root, "objects", source, "objects");
  expect_array(objs, source, "objects");
  for (std::size_t i = 0; i < objs.size(); ++i) {
    std::string at = "objects[" + std::to_string(i) + "]";
    expect_object(objs[i], source, at);
    Object o;
    o.id = get_string(require(objs[i], "id", source, at), source, at + ".id");
    p.objects.push_back(o);
  }
  validate_ids(p, source);
  const IdIndex ids(p);

  p.start = keyplace_ref(require(root, "start", source, "start"), ids, source, "start");

  const json& tt = require(root, "travel_time", source, "travel_time");
  expect_array(tt, source, "travel_time");
  for (std::size_t i = 0; i < tt.size(); ++i) {
    std::string at = "travel_time[" + std::to_string(i) + "]";
    expect_array(tt[i], source, at);
    std::vector<double> row;
    for (std::size_t j = 0; j < tt[i].size(); ++j)
      row.push_back(get_number(tt[i][j], source, at + "[" + std::to_string(j) + "]"));
    p.travel_time.push_back(std::move(row));
  }

  for (std::size_t i = 0; i < objs.size(); ++i) {
    std::string at = "objects[" + std::to_string(i) + "]";
    const json& jo = objs[i];
    reject_unknown_keys(jo, {"id", "keyplace", "pick_time", "blocked_by", "grasps"}, source, at);
    Object& o = p.objects[i];
    o.keyplace = keyplace_ref(require(jo, "keyplace", source, at), ids, source, at + ".keyplace");
    bool has_pick = jo.contains("pick_time"), has_grasps = jo.contains("grasps");
    if (has_pick && has_grasps)
      fail(source, at, "give either pick_time (with blocked_by) or grasps, not both");
    if (has_grasps) {
      if (jo.contains("blocked_by"))
        fail(source, at + ".blocked_by", "an object with grasps lists blocked_by in each grasp");
      const json& gs = jo["grasps"];
      expect_array(gs, source, at + ".grasps");
      if (gs.empty()) fail(source, at + ".grasps", "must list at least one grasp");
      o.has_grasp_list = true;
      for (std::size_t g = 0; g < gs.size(); ++g) {
        std::string gat = at + ".grasps[" + std::to_string(g) + "]";
        expect_object(gs[g], source, gat);
        reject_unknown_keys(gs[g], {"time", "blocked_by"}, source, gat);
        Grasp grasp;
        grasp.time = get_number(require(gs[g], "time", source, gat), source, gat + ".time");
        if (auto it = gs[g].find("blocked_by"); it != gs[g].end())
          grasp.blocked_by = object_list(*it, ids, source, gat + ".blocked_by");
        o.grasps.push_back(std::move(grasp));
      }
    } else {
      if (!has_pick) fail(source, at, "missing required field 'pick_time' (or 'grasps')");
      Grasp grasp;
      grasp.time = get_number(jo["pick_time"], source, at + ".pick_time");
      if (auto it = jo.find("blocked_by"); it != jo.end())
        grasp.blocked_by = object_list(*it, ids, source, at + ".blocked_by");
      o.grasps.push_back(std::move(grasp));
    }
  }

  const bool has_list = root.contains("cells");
  if (has_list && (root.contains("cell_runs") || root.contains("cell_views")))
    fail(source, "cells", "give cells, or cell_views with cell_runs, not both");
  if (has_list || !root.contains("cell_runs")) read_cell_list(require(root, "cells", source, "cells"), ids, source, p);
  else read_cell_runs(root, ids, source, p);

  json extra = json::object();
  static const std::set<std::string> known = {"format", "name", "keyplaces", "start", "travel_time",
                                              "objects", "cells", "cell_views", "cell_runs"};
  for (auto it = root.begin(); it != root.end(); ++it)
    if (!known.count(it.key())) extra[it.key()] = it.value();
  p.extra_json = extra.dump();

  validate(p, source);
  return p;
}

/// nlohmann's parser recurses once per level: a file nesting 75,000 arrays
/// overflows the stack. The format needs 5 levels; refuse past kMaxDepth
/// before parsing (strings skipped, so brackets inside them do not count).
constexpr int kMaxDepth = 256;

void check_depth(const std::string& text, const std::string& source) {
  int depth = 0, line = 1;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '\n') ++line;
    if (in_string) {
      if (ch == '\\') ++i;
      else if (ch == '"') in_string = false;
      continue;
    }
    if (ch == '"') in_string = true;
    else if (ch == '[' || ch == '{') {
      if (++depth > kMaxDepth)
        throw Error(source + ": line " + std::to_string(line) + ": nested deeper than " + std::to_string(kMaxDepth) +
                    " arrays and objects (the format needs 5)");
    } else if (ch == ']' || ch == '}') {
      --depth;
    }
  }
}

/// nlohmann's DOM parser with a poll every 64k values: Ctrl-C and a time
/// limit reach a long parse (a 120 MB problem). Not json::parse's callback:
/// with one, every closed object scans its parent for discarded values, so a
/// parse of n cells took n^2 steps (810k cells: minutes).
class PollingDomParser : public nlohmann::detail::json_sax_dom_parser<json> {
 public:
  PollingDomParser(json& root, const std::string& source)
      : nlohmann::detail::json_sax_dom_parser<json>(root, true), source_(source) {}
  bool start_object(std::size_t n) { return tick() && json_sax_dom_parser::start_object(n); }
  bool start_array(std::size_t n) { return tick() && json_sax_dom_parser::start_array(n); }
  bool number_float(json::number_float_t v, const json::string_t& s) {
    return tick() && json_sax_dom_parser::number_float(v, s);
  }
  bool string(json::string_t& v) { return tick() && json_sax_dom_parser::string(v); }

 private:
  bool tick() {
    if ((++events_ & 0xFFFF) == 0) StopScope::poll(source_.c_str());
    return true;
  }
  const std::string& source_;
  std::size_t events_ = 0;
};

json parse_text(const std::string& text, const std::string& source) {
  check_depth(text, source);
  try {
    json root;
    PollingDomParser sax(root, source);
    json::sax_parse(text, &sax);
    return root;
  } catch (const json::out_of_range& e) {
    // A number past the range of doubles (1e400, a 400-digit integer).
    std::string what = e.what();
    auto pos = what.find("] ");
    throw Error(source + ": not valid here: " + (pos == std::string::npos ? what : what.substr(pos + 2)) +
                " (past the range of a double)");
  } catch (const json::parse_error& e) {
    // nlohmann's message carries line and column.
    std::string what = e.what();
    auto pos = what.find("parse error");
    throw Error(source + ": not valid JSON: " + (pos == std::string::npos ? what : what.substr(pos)));
  }
}

std::string read_text_file(const std::string& path, const char* what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a folder, not a " + std::string(what) + " file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open " + what + " file");
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string bytes = ss.str();
  // Compressed or not, whatever the name: gzip's magic cannot start JSON.
  return is_gzip(bytes) ? gunzip(bytes, path) : bytes;
}

json names(const Problem& p, const std::vector<int>& objects) {
  json a = json::array();
  for (int o : objects) a.push_back(p.objects[o].id);
  return a;
}

json views_json(const Problem& p, const std::vector<View>& views) {
  json out = json::array();
  for (const View& v : views)
    out.push_back({{"keyplace", p.keyplaces.at(v.keyplace).id}, {"occluders", names(p, v.occluders)}});
  return out;
}

bool same_views(const std::vector<View>& a, const std::vector<View>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].keyplace != b[i].keyplace || a[i].occluders != b[i].occluders) return false;
  return true;
}

/// `root` (without cells) with `cell_views` and `cell_runs` added; the runs
/// are written one to a line (nlohmann would give each number its own).
std::string with_cell_runs(const Problem& p, json root, int indent) {
  std::vector<const std::vector<View>*> lists;  // distinct, in order of first use
  std::map<std::vector<int>, int> index_of;     // a view list as [kp, n, occluders..., kp, ...]
  std::vector<std::array<double, 3>> runs;      // [list, weight, count]
  const std::vector<View>* last = nullptr;
  int last_index = -1;
  for (const Cell& c : p.cells) {
    if (!last || !same_views(c.views, *last)) {
      std::vector<int> key;
      for (const View& v : c.views) {
        key.push_back(v.keyplace);
        key.push_back(static_cast<int>(v.occluders.size()));
        key.insert(key.end(), v.occluders.begin(), v.occluders.end());
      }
      auto [it, added] = index_of.emplace(std::move(key), static_cast<int>(lists.size()));
      if (added) lists.push_back(&c.views);
      last = &c.views;
      last_index = it->second;
    }
    if (!runs.empty() && runs.back()[0] == last_index && runs.back()[1] == c.weight) runs.back()[2] += 1;
    else runs.push_back({static_cast<double>(last_index), c.weight, 1});
  }
  json views = json::array();
  for (const auto* l : lists) views.push_back(views_json(p, *l));
  root["cell_views"] = std::move(views);
  std::string text = root.dump(indent);
  const std::string nl = indent >= 0 ? "\n" : "", pad = indent >= 0 ? std::string(indent, ' ') : "";
  std::string out = text.substr(0, text.rfind('}'));
  while (!out.empty() && out.back() == '\n') out.pop_back();
  out += "," + nl + pad + "\"cell_runs\":" + (indent >= 0 ? " [" : "[") + nl;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    out += pad + pad + "[" + std::to_string(static_cast<long long>(runs[r][0])) + "," + json(runs[r][1]).dump() + "," +
           std::to_string(static_cast<long long>(runs[r][2])) + "]";
    out += (r + 1 < runs.size() ? "," : "") + nl;
  }
  out += pad + "]" + nl + "}";
  return out;
}

}  // namespace

Problem problem_from_json(const std::string& text, const std::string& source) {
  return parse_problem(parse_text(text, source), source);
}

Problem read_problem_file(const std::string& path) {
  return problem_from_json(read_text_file(path, "problem"), path);
}

std::string problem_to_json(const Problem& p, int indent, CellEncoding cells) {
  json root = json::object();
  root["format"] = kProblemFormat;
  root["name"] = p.name;
  json kps = json::array();
  for (const Keyplace& k : p.keyplaces) kps.push_back({{"id", k.id}, {"kind", to_string(k.kind)}});
  root["keyplaces"] = kps;
  root["start"] = p.keyplaces.at(p.start).id;
  root["travel_time"] = p.travel_time;
  json objs = json::array();
  for (const Object& o : p.objects) {
    json jo = {{"id", o.id}, {"keyplace", p.keyplaces.at(o.keyplace).id}};
    if (o.has_grasp_list) {
      json gs = json::array();
      for (const Grasp& g : o.grasps) gs.push_back({{"time", g.time}, {"blocked_by", names(p, g.blocked_by)}});
      jo["grasps"] = gs;
    } else {
      jo["pick_time"] = o.grasps.at(0).time;
      jo["blocked_by"] = names(p, o.grasps.at(0).blocked_by);
    }
    objs.push_back(jo);
  }
  root["objects"] = objs;
  if (cells == CellEncoding::List) {
    json list = json::array();
    for (const Cell& c : p.cells) list.push_back({{"weight", c.weight}, {"views", views_json(p, c.views)}});
    root["cells"] = std::move(list);
  }
  json extra = json::parse(p.extra_json.empty() ? "{}" : p.extra_json);
  for (auto it = extra.begin(); it != extra.end(); ++it) root[it.key()] = it.value();
  if (cells == CellEncoding::List) return root.dump(indent);
  return with_cell_runs(p, std::move(root), indent);
}

void write_problem_file(const Problem& problem, const std::string& path, CellEncoding cells) {
  const std::string text = problem_to_json(problem, 1, cells) + "\n";
  write_text_file_atomic(path, has_gz_suffix(path) ? gzip(text) : text);
}


std::string plan_to_json(const Problem& p, const Plan& plan, int indent) {
  json root = json::object();
  root["format"] = kPlanFormat;
  root["planner"] = plan.planner;
  root["status"] = to_string(plan.status);
  json steps = json::array();
  for (const Step& s : plan.steps) {
    json js;
    if (s.action == Step::Action::Move) {
      js["action"] = "move";
      js["keyplace"] = p.keyplaces.at(s.target).id;
    } else {
      js["action"] = "pick";
      js["object"] = p.objects.at(s.target).id;
    }
    js["duration"] = s.duration;
    js["revealed"] = s.revealed;
    steps.push_back(js);
  }
  root["steps"] = steps;
  root["cost"] = plan.cost;
  root["expected_time"] = plan.expected_time;
  json stats = {{"planning_time_s", plan.stats.planning_time_s},
                {"expanded", plan.stats.expanded},
                {"generated", plan.stats.generated},
                {"nodes", plan.stats.nodes},
                {"memory_bytes", plan.stats.memory_bytes}};
  if (plan.lower_bound >= 0) stats["lower_bound"] = plan.lower_bound;
  if (std::isfinite(plan.bound)) stats["bound"] = plan.bound;
  if (std::isfinite(plan.space_bound)) stats["space_bound"] = plan.space_bound;
  for (const auto& [k, v] : plan.stats.counters) stats[k] = v;
  root["stats"] = stats;
  if (plan.stop_reason != StopReason::none) root["stop_reason"] = to_string(plan.stop_reason);
  if (!plan.fallback.empty()) root["fallback"] = {{"planner", plan.fallback}, {"reason", plan.fallback_reason}};
  if (!plan.message.empty()) root["message"] = plan.message;
  return root.dump(indent);
}

Plan plan_from_json(const Problem& p, const std::string& text, const std::string& source) {
  json root = parse_text(text, source);
  expect_object(root, source, "(top level)");
  std::string format = get_string(require(root, "format", source, "format"), source, "format");
  if (format != kPlanFormat)
    fail(source, "format", "must be '" + std::string(kPlanFormat) + "', not '" + format + "'");
  Plan plan;
  if (auto it = root.find("planner"); it != root.end()) plan.planner = get_string(*it, source, "planner");
  if (auto it = root.find("status"); it != root.end()) {
    const std::string status = get_string(*it, source, "status");  // names source and field itself
    try {
      plan.status = status_from_string(status);
    } catch (const Error& e) {
      fail(source, "status", e.what());
    }
  }
  const json& steps = require(root, "steps", source, "steps");
  expect_array(steps, source, "steps");
  const IdIndex ids(p);
  for (std::size_t i = 0; i < steps.size(); ++i) {
    std::string at = "steps[" + std::to_string(i) + "]";
    expect_object(steps[i], source, at);
    std::string action = get_string(require(steps[i], "action", source, at), source, at + ".action");
    if (action == "move") {
      plan.steps.push_back(Step::move(keyplace_ref(require(steps[i], "keyplace", source, at), ids, source, at + ".keyplace")));
    } else if (action == "pick") {
      std::string at_o = at + ".object";
      std::string id = get_string(require(steps[i], "object", source, at), source, at_o);
      int o = ids.object(id);
      if (o < 0) fail(source, at_o, "names no object ('" + id + "')");
      plan.steps.push_back(Step::pick(o));
    } else {
      fail(source, at + ".action", "must be 'move' or 'pick', not '" + action + "'");
    }
  }
  if (auto it = root.find("cost"); it != root.end()) plan.cost = get_number(*it, source, "cost");
  if (auto it = root.find("expected_time"); it != root.end())
    plan.expected_time = get_number(*it, source, "expected_time");
  return plan;
}

Plan read_plan_file(const Problem& problem, const std::string& path) {
  return plan_from_json(problem, read_text_file(path, "plan"), path);
}

}  // namespace objsearch
