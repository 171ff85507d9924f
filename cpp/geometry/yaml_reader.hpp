#pragma once
// Strict YAML reading shared by the scene and robot file readers: every map
// lists its allowed keys, every value its expected type, and a message
// names the file, line and field. Internal.
#include <cmath>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include "objsearch/error.hpp"
#include "objsearch/geometry/scene_io.hpp"
#include "objsearch/geometry/shape.hpp"

namespace objsearch::geometry::yaml_detail {

constexpr double kDeg = M_PI / 180.0;

using YAML::Node;
using Keys = std::initializer_list<const char*>;

inline std::string item(const std::string& list, size_t i) { return list + "[" + std::to_string(i) + "]"; }
inline std::string field(const std::string& map, const std::string& key) { return map.empty() ? key : map + "." + key; }

inline std::string describe(const Node& n) {
  if (!n.IsDefined() || n.IsNull()) return "nothing";
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list of " + std::to_string(n.size());
  const std::string& v = n.Scalar();  // a pasted mesh file should not fill the screen
  return "'" + (v.size() > 40 ? v.substr(0, 37) + "..." : v) + "'";
}

/// What yaml-cpp's parser says, as ours. It stops past its nesting limit
/// with the message of an unreadable file ("bad file"): named for what it is.
inline std::string parser_message(const YAML::ParserException& e) {
  if (const auto* deep = dynamic_cast<const YAML::DeepRecursion*>(&e))
    return "nested too deep (yaml-cpp stops at " + std::to_string(deep->depth()) + " levels)";
  return e.msg;
}

class YamlReader {
 public:
  YamlReader(std::string source, std::string base_dir, std::vector<std::string> search_paths)
      : source_(std::move(source)), base_dir_(std::move(base_dir)), search_paths_(std::move(search_paths)) {}

 protected:
  std::string source_, base_dir_;
  std::vector<std::string> search_paths_;
  std::map<std::string, int> lines_;  // field path (as in the file) -> 1-based line

  static int line(const Node& n) {
    if (!n.IsDefined()) return 0;
    const YAML::Mark m = n.Mark();
    return m.is_null() ? 0 : m.line + 1;
  }
  std::string at(int line) const { return line > 0 ? source_ + ":" + std::to_string(line) : source_; }
  [[noreturn]] void fail(const Node& n, const std::string& path, const std::string& what) const {
    throw Error(at(line(n)) + ": " + (path.empty() ? "" : path + ": ") + what);
  }
  void seen(const Node& n, const std::string& path) { lines_[path] = line(n); }

  // `n` must be a map whose keys are all in `allowed`, none twice.
  void map(const Node& n, const std::string& path, Keys allowed) {
    if (!n.IsMap()) fail(n, path, "expected a map, got " + describe(n));
    seen(n, path);
    std::vector<std::string> keys;
    for (const auto& kv : n) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : describe(kv.first);
      bool ok = false;
      for (const char* a : allowed) ok = ok || key == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(kv.first, field(path, key), "unknown key; allowed here: " + list);
      }
      for (const std::string& k : keys)
        if (k == key) fail(kv.first, field(path, key), "key given twice");
      keys.push_back(key);
    }
  }
  static Node opt(const Node& map, const char* key) { return map[key]; }
  Node req(const Node& map, const std::string& path, const char* key) const {
    Node n = map[key];
    if (!n.IsDefined()) fail(map, path, std::string("missing required key '") + key + "'");
    return n;
  }
  const Node& list(const Node& n, const std::string& path) {
    if (!n.IsSequence()) fail(n, path, "expected a list, got " + describe(n));
    seen(n, path);
    return n;
  }

  double number(const Node& n, const std::string& path) {
    seen(n, path);
    // yaml-cpp converts "0.5" (quoted: a string) as readily as 0.5.
    if (n.IsScalar() && n.Tag() == "!") fail(n, path, "expected a number, got the quoted string " + describe(n));
    if (n.IsScalar()) {
      try {
        return n.as<double>();
      } catch (const YAML::Exception&) {
      }
    }
    fail(n, path, "expected a number, got " + describe(n));
  }
  void number(const Node& map, const std::string& path, const char* key, double& out, double unit = 1.0) {
    const Node n = opt(map, key);
    if (n.IsDefined()) out = number(n, field(path, key)) * unit;
  }
  int integer(const Node& n, const std::string& path) {
    seen(n, path);
    if (n.IsScalar()) {
      try {
        return n.as<int>();
      } catch (const YAML::Exception&) {
      }
    }
    fail(n, path, "expected a whole number, got " + describe(n));
  }
  /// true or false, unquoted (not YAML 1.1's yes/no/on/off).
  bool boolean(const Node& n, const std::string& path) {
    seen(n, path);
    if (n.IsScalar() && n.Tag() != "!" && (n.Scalar() == "true" || n.Scalar() == "false")) return n.Scalar() == "true";
    fail(n, path, "expected true or false, got " + describe(n));
  }
  std::string text(const Node& n, const std::string& path) {
    seen(n, path);
    if (!n.IsScalar()) fail(n, path, "expected a string, got " + describe(n));
    return n.Scalar();
  }
  std::vector<double> numbers(const Node& n, const std::string& path, size_t count) {
    if (!n.IsSequence() || n.size() != count)
      fail(n, path, "expected a list of " + std::to_string(count) + " numbers, got " + describe(n));
    seen(n, path);
    std::vector<double> out;
    for (size_t i = 0; i < count; ++i) out.push_back(number(n[i], item(path, i)));
    return out;
  }
  Vec3 vec3(const Node& n, const std::string& path) {
    const auto v = numbers(n, path, 3);
    return Vec3(v[0], v[1], v[2]);
  }

  /// xyz (m) with rpy (degrees, URDF's fixed-axis order) or quat [w, x, y, z].
  Pose pose(const Node& n, const std::string& path);
  /// A file named by a path or package:// URI; fails with every path tried.
  std::string resolve(const Node& n, const std::string& path, const std::string& uri, const char* what);
};

inline Pose YamlReader::pose(const Node& n, const std::string& path) {
  map(n, path, {"xyz", "rpy", "quat"});
  Pose p = Pose::Identity();
  if (Node xyz = opt(n, "xyz"); xyz.IsDefined()) p.translation() = vec3(xyz, field(path, "xyz"));
  const Node rpy = opt(n, "rpy"), quat = opt(n, "quat");
  if (rpy.IsDefined() && quat.IsDefined()) fail(n, path, "give rpy or quat, not both");
  if (rpy.IsDefined()) {
    // URDF convention: roll about x, then pitch about y, then yaw about z (fixed axes).
    const Vec3 a = vec3(rpy, field(path, "rpy")) * kDeg;
    p.linear() = (Eigen::AngleAxisd(a.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(a.y(), Vec3::UnitY()) *
                  Eigen::AngleAxisd(a.x(), Vec3::UnitX()))
                     .toRotationMatrix();
  }
  if (quat.IsDefined()) {
    const auto q = numbers(quat, field(path, "quat"), 4);
    const Eigen::Quaterniond e(q[0], q[1], q[2], q[3]);
    if (!(e.norm() > 1e-9)) fail(quat, field(path, "quat"), "expected a non-zero quaternion [w, x, y, z]");
    p.linear() = e.normalized().toRotationMatrix();
  }
  return p;
}

inline std::string YamlReader::resolve(const Node& n, const std::string& path, const std::string& uri, const char* what) {
  std::vector<std::string> tried;
  std::vector<std::string> dirs = search_paths_;
  const std::string found = resolve_resource(uri, base_dir_, dirs, &tried);
  if (found.empty()) {
    std::string list;
    for (const std::string& t : tried) list += (list.empty() ? "" : ", ") + t;
    fail(n, path, std::string(what) + " '" + uri + "' not found; tried: " + (list.empty() ? "(no folder to look in)" : list));
  }
  return found;
}

}  // namespace objsearch::geometry::yaml_detail
