// Robot files (objsearch.robot/1, docs/robot-format.md), read as strictly
// as scene files.
#include "objsearch/robot/robot_file.hpp"

#include <filesystem>

#include "objsearch/atomic_file.hpp"

#include "../geometry/yaml_reader.hpp"
#include "urdf_mount.hpp"
#include "objsearch/geometry/scene_io.hpp"

namespace objsearch::robot {
namespace {

namespace fs = std::filesystem;
using namespace geometry::yaml_detail;

constexpr const char* kFormat = "objsearch.robot/1";

}  // namespace

namespace detail {
extern const char* const mobile_base_urdf;  // generated from data/robots/objsearch_base.urdf
extern const char* const gripper_urdf;      // generated from data/robots/objsearch_gripper.urdf
}  // namespace detail

namespace {

class RobotFileReader : public YamlReader {
 public:
  using YamlReader::YamlReader;

  RobotFile read(const Node& root) {
    map(root, "", {"format", "urdf", "srdf", "group", "base_link", "tool_frame", "tool_offset", "camera_link",
                   "camera_axis", "head", "torso", "rest", "grasp", "speeds", "meshes", "hull_vertices", "mount", "gripper"});
    const Node format_node = req(root, "", "format");
    const std::string format = text(format_node, "format");
    if (format != kFormat) fail(root["format"], "format", "expected '" + std::string(kFormat) + "', got '" + format + "'");
    RobotFile f;
    f.source = source_;
    const Node urdf = req(root, "", "urdf");
    f.urdf = resolve(urdf, "urdf", text(urdf, "urdf"), "URDF");
    RobotOptions& o = f.options;
    o.search_paths = search_paths_;
    if (Node n = opt(root, "srdf"); n.IsDefined()) o.srdf = resolve(n, "srdf", text(n, "srdf"), "SRDF");
    if (Node n = opt(root, "mount"); n.IsDefined()) f.mount = attachment(n, "mount", "base", kBuiltinBase);
    if (Node n = opt(root, "gripper"); n.IsDefined()) f.gripper = attachment(n, "gripper", "urdf", kBuiltinGripper);
    if (f.mount.given() && f.mount.urdf != kBuiltinBase && f.mount.at.empty())
      fail(n_or(root, "mount"), "mount.at", "name the base's link that carries the arm");
    if (f.gripper.given() && f.gripper.at.empty())
      fail(n_or(root, "gripper"), "gripper.at", "name the arm's link that carries the gripper (its flange)");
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
    if (Node n = opt(root, "hull_vertices"); n.IsDefined()) {
      const double v = number(n, "hull_vertices");
      if (!(v >= 8 && v <= 1e6 && v == static_cast<int>(v))) fail(n, "hull_vertices", "must be a whole number >= 8");
      if (!o.convex_meshes) fail(n, "hull_vertices", "needs meshes: convex");
      o.hull_vertices = static_cast<int>(v);
    }
    builtin_defaults(f);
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
  static Node n_or(const Node& map, const char* key) { return map[key]; }
  /// {base|urdf: built-in name or path, at: link, xyz, rpy | quat}.
  Attachment attachment(const Node& n, const std::string& path, const char* file_key, const char* builtin) {
    map(n, path, {file_key, "at", "xyz", "rpy", "quat"});
    Attachment a;
    const std::string name = text(req(n, path, file_key), field(path, file_key));
    a.urdf = name == builtin ? name : resolve(n[file_key], field(path, file_key), name, "URDF");
    string(n, "at", a.at, path);
    YAML::Node where(YAML::NodeType::Map);
    for (const char* k : {"xyz", "rpy", "quat"})
      if (n[k].IsDefined()) where[k] = n[k];
    a.origin = pose(where, path);
    return a;
  }
  /// The built-in base's frames and joints, where the file names none.
  static void builtin_defaults(RobotFile& f) {
    RobotOptions& o = f.options;
    if (f.mount.urdf == kBuiltinBase) {
      if (f.mount.at.empty()) f.mount.at = "mobile_arm_mount";
      if (o.base_link.empty()) o.base_link = "mobile_base_footprint";
      if (o.camera_link.empty()) o.camera_link = "mobile_head_camera";
      if (o.head_pan_joint.empty()) o.head_pan_joint = "mobile_head_pan_joint";
      if (o.head_tilt_joint.empty()) o.head_tilt_joint = "mobile_head_tilt_joint";
      if (o.torso_joint.empty()) o.torso_joint = "mobile_torso_lift_joint";
    }
    if (f.gripper.urdf == kBuiltinGripper) {
      if (o.tool_frame.empty()) o.tool_frame = "gripper_tool";
      if (!(o.gripper_opening > 0)) o.gripper_opening = 0.18;
    }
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
  } catch (const YAML::ParserException& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": not YAML: " + geometry::yaml_detail::parser_message(e));
  } catch (const YAML::Exception& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": not YAML: " + e.msg);
  }
  const std::string dir = fs::path(path).parent_path().string();
  return RobotFileReader(path, dir.empty() ? "." : dir, search_paths).read(root);
}

namespace {

detail::UrdfText attachment_text(const Attachment& a, const char* builtin, const char* builtin_xml) {
  if (a.urdf == builtin) return {builtin_xml, "", std::string(builtin) + " (built in)"};
  return detail::read_urdf_text(a.urdf);
}

}  // namespace

RobotModel load_robot(const RobotFile& file) {
  try {
    std::vector<std::string> files{file.source, file.urdf};
    for (const Attachment* a : {&file.mount, &file.gripper})
      if (a->given() && a->urdf != kBuiltinBase && a->urdf != kBuiltinGripper) files.push_back(a->urdf);
    if (!file.mount.given() && !file.gripper.given()) {
      RobotModel model = RobotModel::load(file.urdf, file.options);
      model.add_source_files(files);
      return model;
    }
    detail::UrdfText robot = detail::read_urdf_text(file.urdf);
    RobotOptions o = file.options;
    if (!o.srdf.empty() && o.srdf_links.empty()) o.srdf_links = detail::urdf_link_names(robot);
    // The joined robot is named after the robot file (ur5_mobile.yaml: ur5_mobile).
    const std::string name = fs::path(file.source).stem().string();
    if (file.gripper.given())
      robot = detail::mount_urdf(robot, file.gripper.at, attachment_text(file.gripper, kBuiltinGripper, detail::gripper_urdf),
                                 file.gripper.origin, name);
    if (file.mount.given())
      robot = detail::mount_urdf(attachment_text(file.mount, kBuiltinBase, detail::mobile_base_urdf), file.mount.at,
                                 robot, file.mount.origin, name);
    RobotModel model = RobotModel::from_string(robot.xml, robot.dir, o, robot.source);
    model.add_source_files(files);
    return model;
  } catch (const Error& e) {
    throw Error(file.source + ": " + e.what());
  }
}

namespace {

void emit_pose(YAML::Emitter& out, const Pose& p) {
  const Eigen::Quaterniond q(p.linear());
  out << YAML::Key << "xyz" << YAML::Value << YAML::Flow << YAML::BeginSeq << p.translation().x()
      << p.translation().y() << p.translation().z() << YAML::EndSeq;
  out << YAML::Key << "quat" << YAML::Value << YAML::Flow << YAML::BeginSeq << q.w() << q.x() << q.y() << q.z()
      << YAML::EndSeq;
}

void emit_vec(YAML::Emitter& out, const char* key, const Vec3& v) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginSeq << v.x() << v.y() << v.z() << YAML::EndSeq;
}

void emit_attachment(YAML::Emitter& out, const char* key, const char* file_key, const Attachment& a) {
  if (!a.given()) return;
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  out << YAML::Key << file_key << YAML::Value << a.urdf;
  if (!a.at.empty()) out << YAML::Key << "at" << YAML::Value << a.at;
  emit_pose(out, a.origin);
  out << YAML::EndMap;
}

}  // namespace

std::string robot_file_text(const RobotFile& file) {
  const RobotOptions& o = file.options;
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kFormat;
  out << YAML::Key << "urdf" << YAML::Value << file.urdf;
  emit_attachment(out, "mount", "base", file.mount);
  emit_attachment(out, "gripper", "urdf", file.gripper);
  const std::pair<const char*, const std::string*> names[] = {
      {"srdf", &o.srdf},           {"group", &o.group},           {"base_link", &o.base_link},
      {"tool_frame", &o.tool_frame}, {"camera_link", &o.camera_link}, {"torso", &o.torso_joint}};
  for (const auto& [key, value] : names)
    if (!value->empty()) out << YAML::Key << key << YAML::Value << *value;
  if (!o.tool_offset.isApprox(Pose::Identity(), 0.0)) {
    out << YAML::Key << "tool_offset" << YAML::Value << YAML::BeginMap;
    emit_pose(out, o.tool_offset);
    out << YAML::EndMap;
  }
  emit_vec(out, "camera_axis", o.camera_axis);
  if (!o.head_pan_joint.empty() || !o.head_tilt_joint.empty()) {
    out << YAML::Key << "head" << YAML::Value << YAML::BeginMap;
    if (!o.head_pan_joint.empty()) out << YAML::Key << "pan" << YAML::Value << o.head_pan_joint;
    if (!o.head_tilt_joint.empty()) out << YAML::Key << "tilt" << YAML::Value << o.head_tilt_joint;
    out << YAML::EndMap;
  }
  if (!o.rest_state.empty() || !o.joint_values.empty()) {
    out << YAML::Key << "rest" << YAML::Value << YAML::BeginMap;
    if (!o.rest_state.empty()) out << YAML::Key << "state" << YAML::Value << o.rest_state;
    if (!o.joint_values.empty()) {
      out << YAML::Key << "joints" << YAML::Value << YAML::BeginMap;
      for (const auto& [joint, value] : o.joint_values) out << YAML::Key << joint << YAML::Value << value;
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::Key << "grasp" << YAML::Value << YAML::BeginMap;
  emit_vec(out, "approach_axis", o.approach_axis);
  emit_vec(out, "closing_axis", o.closing_axis);
  if (o.gripper_opening > 0) out << YAML::Key << "opening" << YAML::Value << o.gripper_opening;
  out << YAML::EndMap;
  if (o.speeds.given) {
    out << YAML::Key << "speeds" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "joint" << YAML::Value << o.speeds.joint << YAML::Key << "prismatic" << YAML::Value
        << o.speeds.prismatic << YAML::Key << "base" << YAML::Value << o.speeds.base << YAML::Key << "head"
        << YAML::Value << o.speeds.head << YAML::Key << "torso" << YAML::Value << o.speeds.torso;
    out << YAML::EndMap;
  }
  out << YAML::Key << "meshes" << YAML::Value << (!o.load_meshes ? "skip" : o.convex_meshes ? "convex" : "load");
  if (o.hull_vertices > 0) out << YAML::Key << "hull_vertices" << YAML::Value << o.hull_vertices;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void write_robot_file(const RobotFile& file, const std::string& path) {
  write_text_file_atomic(path, robot_file_text(file));
}

}  // namespace objsearch::robot
