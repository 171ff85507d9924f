// Robot files (objsearch.robot/1, docs/robot-format.md), read as strictly
// as scene files.
#include "objsearch/robot/robot_file.hpp"

#include <filesystem>

#include "../geometry/yaml_reader.hpp"
#include "objsearch/geometry/scene_io.hpp"

namespace objsearch::robot {
namespace {

namespace fs = std::filesystem;
using namespace geometry::yaml_detail;

constexpr const char* kFormat = "objsearch.robot/1";

class RobotFileReader : public YamlReader {
 public:
  using YamlReader::YamlReader;

  RobotFile read(const Node& root) {
    map(root, "", {"format", "urdf", "srdf", "group", "base_link", "tool_frame", "tool_offset", "camera_link",
                   "camera_axis", "head", "torso", "rest", "grasp", "speeds", "meshes"});
    const std::string format = text(req(root, "", "format"), "format");
    if (format != kFormat) fail(root["format"], "format", "expected '" + std::string(kFormat) + "', got '" + format + "'");
    RobotFile f;
    f.source = source_;
    f.urdf = resolve(req(root, "", "urdf"), "urdf", text(root["urdf"], "urdf"), "URDF");
    RobotOptions& o = f.options;
    o.search_paths = search_paths_;
    if (Node n = opt(root, "srdf"); n.IsDefined()) o.srdf = resolve(n, "srdf", text(n, "srdf"), "SRDF");
    string(root, "group", o.group);
    string(root, "base_link", o.base_link);
    string(root, "tool_frame", o.tool_frame);
    string(root, "camera_link", o.camera_link);
    if (Node n = opt(root, "tool_offset"); n.IsDefined()) o.tool_offset = pose(n, "tool_offset");
    if (Node n = opt(root, "camera_axis"); n.IsDefined()) o.camera_axis = axis(n, "camera_axis");
    if (Node n = opt(root, "head"); n.IsDefined()) {
      map(n, "head", {"pan", "tilt"});
      string(n, "pan", o.head_pan_joint, "head");
      string(n, "tilt", o.head_tilt_joint, "head");
    }
    string(root, "torso", o.torso_joint);
    if (Node n = opt(root, "rest"); n.IsDefined()) rest(n, o);
    if (Node n = opt(root, "grasp"); n.IsDefined()) grasp(n, o);
    if (Node n = opt(root, "speeds"); n.IsDefined()) speeds(n, o.speeds);
    if (Node n = opt(root, "meshes"); n.IsDefined()) {
      const std::string m = text(n, "meshes");
      if (m != "load" && m != "convex" && m != "skip")
        fail(n, "meshes", "expected 'load', 'convex' or 'skip', got '" + m + "'");
      o.load_meshes = m != "skip";
      o.convex_meshes = m == "convex";
    }
    if (!o.srdf.empty() || o.group.empty()) return f;
    fail(root["group"], "group", "a group needs an srdf");
  }

 private:
  void string(const Node& map, const char* key, std::string& out, const std::string& path = "") {
    if (Node n = opt(map, key); n.IsDefined()) {
      out = text(n, field(path, key));
      if (out.empty()) fail(n, field(path, key), "must not be empty");
    }
  }
  double positive(const Node& n, const std::string& path) {
    if (n.IsScalar() && n.Tag() == "!") fail(n, path, "expected a number, got a quoted string " + describe(n));
    const double v = number(n, path);
    if (!(v > 0) || !std::isfinite(v)) fail(n, path, "must be a positive number");
    return v;
  }
  /// x, y, z, -x, -y, -z or a list of three numbers.
  Vec3 axis(const Node& n, const std::string& path) {
    if (n.IsSequence()) {
      const Vec3 v = vec3(n, path);
      if (!(v.norm() > 1e-9)) fail(n, path, "must not be the zero vector");
      return v.normalized();
    }
    const std::string t = text(n, path);
    const bool minus = !t.empty() && t[0] == '-';
    const std::string a = minus ? t.substr(1) : t;
    Vec3 v = Vec3::Zero();
    if (a == "x") v = Vec3::UnitX();
    if (a == "y") v = Vec3::UnitY();
    if (a == "z") v = Vec3::UnitZ();
    if (v.isZero()) fail(n, path, "expected x, y, z (or -x, -y, -z) or [a, b, c], got '" + t + "'");
    return minus ? Vec3(-v) : v;
  }
  void rest(const Node& n, RobotOptions& o) {
    map(n, "rest", {"state", "joints"});
    string(n, "state", o.rest_state, "rest");
    if (Node j = opt(n, "joints"); j.IsDefined()) {
      map_any(j, "rest.joints");
      for (const auto& kv : j) {
        const std::string name = kv.first.Scalar();
        o.joint_values[name] = number(kv.second, "rest.joints." + name);
      }
    }
    if (!o.rest_state.empty() && o.srdf.empty()) fail(n, "rest.state", "a rest state needs an srdf");
  }
  void grasp(const Node& n, RobotOptions& o) {
    map(n, "grasp", {"approach_axis", "closing_axis", "opening"});
    if (Node a = opt(n, "approach_axis"); a.IsDefined()) o.approach_axis = axis(a, "grasp.approach_axis");
    if (Node c = opt(n, "closing_axis"); c.IsDefined()) o.closing_axis = axis(c, "grasp.closing_axis");
    if (std::abs(o.approach_axis.dot(o.closing_axis)) > 1e-6)
      fail(n, "grasp", "approach_axis and closing_axis must be at right angles");
    if (Node w = opt(n, "opening"); w.IsDefined()) o.gripper_opening = positive(w, "grasp.opening");
  }
  void speeds(const Node& n, RobotSpeeds& v) {
    map(n, "speeds", {"joint", "prismatic", "base", "head", "torso"});
    v.given = true;
    const std::pair<const char*, double*> fields[] = {
        {"joint", &v.joint}, {"prismatic", &v.prismatic}, {"base", &v.base}, {"head", &v.head}, {"torso", &v.torso}};
    for (const auto& [key, out] : fields)
      if (Node x = opt(n, key); x.IsDefined()) *out = positive(x, field("speeds", key));
  }
  void map_any(const Node& n, const std::string& path) {
    if (!n.IsMap()) fail(n, path, "expected a map of joint names to values, got " + describe(n));
  }
};

}  // namespace

bool is_robot_file(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".yaml" || ext == ".yml";
}

RobotFile read_robot_file(const std::string& path, const std::vector<std::string>& search_paths) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw Error(path + ": robot file not found or not readable");
  } catch (const YAML::Exception& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": not YAML: " + e.msg);
  }
  const std::string dir = fs::path(path).parent_path().string();
  return RobotFileReader(path, dir.empty() ? "." : dir, search_paths).read(root);
}

RobotModel load_robot(const RobotFile& file) {
  try {
    return RobotModel::load(file.urdf, file.options);
  } catch (const Error& e) {
    throw Error(file.source + ": " + e.what());
  }
}

}  // namespace objsearch::robot
