// Scene files in YAML (docs/scene-format.md). Reading is strict: every map
// lists its allowed keys, every value its expected type, and a message
// names the file, line and field so a typo is found without a debugger.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "objsearch/atomic_file.hpp"
#include "objsearch/error.hpp"
#include "objsearch/geometry/scene_io.hpp"
#include "yaml_reader.hpp"

namespace objsearch::geometry {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "objsearch.scene/1";
using namespace yaml_detail;

class Reader : public yaml_detail::YamlReader {
 public:
  Reader(std::string source, std::string base_dir, const SceneLoadOptions& options)
      : YamlReader(std::move(source), std::move(base_dir), options.search_paths) {}

  Scene scene(const Node& root);
  /// A list of `objects` entries, as a scene file's.
  std::vector<MovableObject> objects(const Node& list_node);
  /// A list of corrections (corrections_from_yaml).
  std::vector<ObjectCorrection> corrections(const Node& list_node);
  /// Where a field came from, for validate_scene's messages.
  std::string where(const std::string& path) const;

 private:
  std::map<std::string, int> scene_lines_;  // statics renumbered as in Scene::statics

  Shape shape(const Node& n, const std::string& path);
  OrientedBox box(const Node& n, const std::string& path);
  std::vector<OrientedBox> boxes(const Node& n, const std::string& path);
  void statics(const Node& n, Scene& s);
  Container container(const Node& n, const std::string& path);
  MovableObject object(const Node& n, const std::string& path);
  Camera camera(const Node& n);
};

Shape Reader::shape(const Node& n, const std::string& path) {
  map(n, path, {"box", "cylinder", "sphere", "mesh", "scale"});
  const char* kinds[] = {"box", "cylinder", "sphere", "mesh"};
  int given = 0;
  for (const char* k : kinds) given += opt(n, k).IsDefined() ? 1 : 0;
  if (given != 1) fail(n, path, "expected exactly one of box, cylinder, sphere, mesh");
  if (opt(n, "scale").IsDefined() && !opt(n, "mesh").IsDefined()) fail(n, field(path, "scale"), "scale is only for mesh shapes");
  if (Node b = opt(n, "box"); b.IsDefined()) return Shape::box(vec3(b, field(path, "box")));
  if (Node s = opt(n, "sphere"); s.IsDefined()) return Shape::sphere(number(s, field(path, "sphere")));
  if (Node c = opt(n, "cylinder"); c.IsDefined()) {
    const std::string f = field(path, "cylinder");
    map(c, f, {"radius", "length"});
    return Shape::cylinder(number(req(c, f, "radius"), field(f, "radius")), number(req(c, f, "length"), field(f, "length")));
  }
  const Node m = opt(n, "mesh");
  const std::string f = field(path, "mesh");
  Shape s;
  s.kind = Shape::Kind::Mesh;
  if (Node sc = opt(n, "scale"); sc.IsDefined())
    s.scale = sc.IsSequence() ? vec3(sc, field(path, "scale")) : Vec3::Constant(number(sc, field(path, "scale")));
  if (!(s.scale.array() > 0).all()) fail(n, field(path, "scale"), "every scale factor must be positive");
  s.mesh_path = resolve(m, f, text(m, f), "mesh file");
  try {
    s.mesh = load_mesh(s.mesh_path, s.scale);
  } catch (const Error& e) {
    fail(m, f, e.what());
  }
  return s;
}

OrientedBox Reader::box(const Node& n, const std::string& path) {
  map(n, path, {"pose", "size"});
  OrientedBox b;
  if (Node p = opt(n, "pose"); p.IsDefined()) b.pose = pose(p, field(path, "pose"));
  b.size = vec3(req(n, path, "size"), field(path, "size"));
  return b;
}

std::vector<OrientedBox> Reader::boxes(const Node& n, const std::string& path) {
  std::vector<OrientedBox> out;
  for (size_t i = 0; i < list(n, path).size(); ++i) out.push_back(box(n[i], item(path, i)));
  return out;
}

void Reader::statics(const Node& n, Scene& s) {
  for (size_t i = 0; i < list(n, "statics").size(); ++i) {
    const Node e = n[i];
    const std::string path = item("statics", i);
    const size_t first = s.statics.size();
    if (e.IsMap() && opt(e, "urdf").IsDefined()) {
      map(e, path, {"urdf", "pose", "name"});
      const std::string f = field(path, "urdf");
      const std::string urdf = resolve(e["urdf"], f, text(e["urdf"], f), "URDF file");
      Pose p = Pose::Identity();
      if (Node pn = opt(e, "pose"); pn.IsDefined()) p = pose(pn, field(path, "pose"));
      std::string name = fs::path(urdf).stem().string();
      if (Node nn = opt(e, "name"); nn.IsDefined()) name = text(nn, field(path, "name"));
      // The URDF's meshes may also live next to the scene file.
      std::vector<std::string> dirs = search_paths_;
      if (!base_dir_.empty()) dirs.insert(dirs.begin(), base_dir_);
      try {
        for (StaticPart& part : load_static_urdf(urdf, p, dirs, name)) s.statics.push_back(std::move(part));
        s.files.push_back(urdf);
      } catch (const Error& err) {
        fail(e["urdf"], f, err.what());
      }
      // Every expanded part points back at the one entry.
      for (size_t k = first; k < s.statics.size(); ++k) scene_lines_[item("statics", k)] = line(e);
    } else {
      map(e, path, {"name", "shape", "pose"});
      StaticPart part;
      part.name = text(req(e, path, "name"), field(path, "name"));
      part.shape = shape(req(e, path, "shape"), field(path, "shape"));
      if (Node pn = opt(e, "pose"); pn.IsDefined()) part.pose = pose(pn, field(path, "pose"));
      s.statics.push_back(std::move(part));
      // Renumber this entry's fields as its index in Scene::statics.
      const std::string to = item("statics", first);
      for (auto it = lines_.lower_bound(path); it != lines_.end() && it->first.rfind(path, 0) == 0; ++it) {
        const std::string rest = it->first.substr(path.size());
        if (rest.empty() || rest[0] == '.' || rest[0] == '[') scene_lines_[to + rest] = it->second;
      }
    }
  }
}

Container Reader::container(const Node& n, const std::string& path) {
  map(n, path, {"id", "regions", "surfaces", "prior", "keyplaces"});
  Container c;
  c.id = text(req(n, path, "id"), field(path, "id"));
  if (Node r = opt(n, "regions"); r.IsDefined()) c.regions = boxes(r, field(path, "regions"));
  if (Node sf = opt(n, "surfaces"); sf.IsDefined()) {
    const std::string f = field(path, "surfaces");
    for (size_t i = 0; i < list(sf, f).size(); ++i) {
      const std::string g = item(f, i);
      map(sf[i], g, {"pose", "size"});
      SupportSurface s;
      if (Node p = opt(sf[i], "pose"); p.IsDefined()) s.pose = pose(p, field(g, "pose"));
      const auto v = numbers(req(sf[i], g, "size"), field(g, "size"), 2);
      s.size = Eigen::Vector2d(v[0], v[1]);
      c.surfaces.push_back(s);
    }
  }
  number(n, path, "prior", c.prior);
  if (Node k = opt(n, "keyplaces"); k.IsDefined()) c.keyplaces = integer(k, field(path, "keyplaces"));
  return c;
}

MovableObject Reader::object(const Node& n, const std::string& path) {
  map(n, path, {"id", "shape", "pose", "container", "hidden"});
  MovableObject o;
  o.id = text(req(n, path, "id"), field(path, "id"));
  o.shape = shape(req(n, path, "shape"), field(path, "shape"));
  o.pose = pose(req(n, path, "pose"), field(path, "pose"));
  o.container = text(req(n, path, "container"), field(path, "container"));
  if (Node h = opt(n, "hidden"); h.IsDefined()) o.hidden = boolean(h, field(path, "hidden"));
  return o;
}

std::vector<MovableObject> Reader::objects(const Node& n) {
  std::vector<MovableObject> out;
  for (size_t i = 0; i < list(n, "objects").size(); ++i) out.push_back(object(n[i], item("objects", i)));
  return out;
}

std::vector<ObjectCorrection> Reader::corrections(const Node& n) {
  std::vector<ObjectCorrection> out;
  for (size_t i = 0; i < list(n, "corrections").size(); ++i) {
    const Node e = n[i];
    const std::string path = item("corrections", i);
    map(e, path, {"id", "pose", "container", "missing"});
    ObjectCorrection c;
    c.id = text(req(e, path, "id"), field(path, "id"));
    if (Node m = opt(e, "missing"); m.IsDefined()) c.missing = boolean(m, field(path, "missing"));
    const Node p = opt(e, "pose");
    if (c.missing && (p.IsDefined() || opt(e, "container").IsDefined()))
      fail(e, path, "object '" + c.id + "' is missing: give no pose or container");
    if (c.missing) {
      out.push_back(std::move(c));
      continue;
    }
    if (!p.IsDefined()) fail(e, path, "object '" + c.id + "': give its pose (moved) or missing: true");
    // The scene format normalises a quaternion; an estimate that is not
    // unit is refused instead.
    if (p.IsMap())
      if (Node q = opt(p, "quat"); q.IsDefined()) {
        const auto v = numbers(q, field(field(path, "pose"), "quat"), 4);
        const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
        if (!(std::abs(norm - 1.0) <= 1e-6))
          fail(q, field(field(path, "pose"), "quat"),
               "object '" + c.id + "': expected a unit quaternion [w, x, y, z], its norm is " + std::to_string(norm));
      }
    c.pose = pose(p, field(path, "pose"));
    if (Node k = opt(e, "container"); k.IsDefined()) c.container = text(k, field(path, "container"));
    out.push_back(std::move(c));
  }
  return out;
}

Camera Reader::camera(const Node& n) {
  map(n, "camera", {"horizontal_fov", "vertical_fov", "intrinsics", "min_range", "max_range", "height", "tilt"});
  Camera c;
  const Node in = opt(n, "intrinsics");
  if (in.IsDefined()) {
    if (opt(n, "horizontal_fov").IsDefined() || opt(n, "vertical_fov").IsDefined())
      fail(in, "camera.intrinsics", "give horizontal_fov/vertical_fov or intrinsics, not both");
    map(in, "camera.intrinsics", {"fx", "fy", "width", "height"});
    double v[4];
    const char* keys[] = {"fx", "fy", "width", "height"};
    for (int i = 0; i < 4; ++i) {
      const std::string f = field("camera.intrinsics", keys[i]);
      v[i] = number(req(in, "camera.intrinsics", keys[i]), f);
      if (!(v[i] > 0) || !std::isfinite(v[i])) fail(in[keys[i]], f, "expected a positive number (pixels)");
    }
    // A pinhole of focal length f pixels sees width w over 2 atan(w / 2f).
    c.horizontal_fov = 2 * std::atan(v[2] / (2 * v[0]));
    c.vertical_fov = 2 * std::atan(v[3] / (2 * v[1]));
  }
  number(n, "camera", "horizontal_fov", c.horizontal_fov, kDeg);
  number(n, "camera", "vertical_fov", c.vertical_fov, kDeg);
  number(n, "camera", "min_range", c.min_range);
  number(n, "camera", "max_range", c.max_range);
  number(n, "camera", "height", c.height);
  number(n, "camera", "tilt", c.tilt, kDeg);
  return c;
}

Scene Reader::scene(const Node& root) {
  if (!root.IsDefined() || root.IsNull()) throw Error(source_ + ": the file is empty; expected a map with format: " + kFormat);
  map(root, "", {"format", "name", "statics", "containers", "objects", "target", "camera", "cells", "open_space",
                 "prior_bumps", "floor", "start", "robot", "placement_surfaces"});
  const std::string format = text(req(root, "", "format"), "format");
  if (format != kFormat) fail(root["format"], "format", "expected '" + std::string(kFormat) + "', got '" + format + "'");

  Scene s;
  s.source = source_;
  if (Node n = opt(root, "name"); n.IsDefined()) s.name = text(n, "name");
  if (Node n = opt(root, "statics"); n.IsDefined()) statics(n, s);
  if (Node n = opt(root, "containers"); n.IsDefined())
    for (size_t i = 0; i < list(n, "containers").size(); ++i) s.containers.push_back(container(n[i], item("containers", i)));
  if (Node n = opt(root, "objects"); n.IsDefined())
    for (size_t i = 0; i < list(n, "objects").size(); ++i) s.objects.push_back(object(n[i], item("objects", i)));
  if (Node n = opt(root, "placement_surfaces"); n.IsDefined())
    for (size_t i = 0; i < list(n, "placement_surfaces").size(); ++i) {
      const std::string f = item("placement_surfaces", i);
      map(n[i], f, {"id", "pose", "size"});
      PlacementSurface ps;
      ps.id = text(req(n[i], f, "id"), field(f, "id"));
      if (Node p = opt(n[i], "pose"); p.IsDefined()) ps.pose = pose(p, field(f, "pose"));
      const auto v = numbers(req(n[i], f, "size"), field(f, "size"), 2);
      ps.size = Eigen::Vector2d(v[0], v[1]);
      s.placement_surfaces.push_back(ps);
    }
  if (Node n = opt(root, "target"); n.IsDefined()) s.target = shape(n, "target");
  if (Node n = opt(root, "camera"); n.IsDefined()) s.camera = camera(n);
  if (Node n = opt(root, "cells"); n.IsDefined()) {
    map(n, "cells", {"model", "voxel_size", "xy_step", "yaw_steps", "samples_per_edge"});
    if (Node m = opt(n, "model"); m.IsDefined()) {
      const std::string model = text(m, "cells.model");
      if (model == "voxels")
        s.cells.kind = CellModel::Kind::Voxels;
      else if (model == "poses")
        s.cells.kind = CellModel::Kind::Poses;
      else
        fail(m, "cells.model", "expected voxels or poses, got '" + model + "'");
    }
    number(n, "cells", "voxel_size", s.cells.voxel_size);
    number(n, "cells", "xy_step", s.cells.xy_step);
    if (Node v = opt(n, "yaw_steps"); v.IsDefined()) s.cells.yaw_steps = integer(v, "cells.yaw_steps");
    if (Node v = opt(n, "samples_per_edge"); v.IsDefined()) s.cells.samples_per_edge = integer(v, "cells.samples_per_edge");
  }
  if (Node n = opt(root, "open_space"); n.IsDefined()) {
    map(n, "open_space", {"regions", "voxel_size", "prior", "viewpoint_min_gain"});
    if (Node r = opt(n, "regions"); r.IsDefined()) s.open_space.regions = boxes(r, "open_space.regions");
    number(n, "open_space", "voxel_size", s.open_space.voxel_size);
    number(n, "open_space", "prior", s.open_space.prior);
    number(n, "open_space", "viewpoint_min_gain", s.open_space.viewpoint_min_gain);
  }
  if (Node n = opt(root, "prior_bumps"); n.IsDefined()) {
    for (size_t i = 0; i < list(n, "prior_bumps").size(); ++i) {
      const std::string f = item("prior_bumps", i);
      map(n[i], f, {"object", "sigma", "amplitude"});
      PriorBump b;
      b.object = text(req(n[i], f, "object"), field(f, "object"));
      number(n[i], f, "sigma", b.sigma);
      number(n[i], f, "amplitude", b.amplitude);
      s.prior_bumps.push_back(b);
    }
  }
  if (Node n = opt(root, "floor"); n.IsDefined()) {
    map(n, "floor", {"areas", "robot_radius", "robot_height"});
    if (Node a = opt(n, "areas"); a.IsDefined()) s.floor.areas = boxes(a, "floor.areas");
    number(n, "floor", "robot_radius", s.floor.robot_radius);
    number(n, "floor", "robot_height", s.floor.robot_height);
  }
  if (Node n = opt(root, "start"); n.IsDefined()) {
    const auto v = numbers(n, "start", 3);
    s.start = Eigen::Vector3d(v[0], v[1], v[2] * kDeg);
  }
  if (Node n = opt(root, "robot"); n.IsDefined()) {
    if (n.IsScalar()) {
      const std::string k = text(n, "robot");
      if (k == "default") s.robot.kind = RobotSpec::Kind::Default;
      else if (k == "simple") s.robot.kind = RobotSpec::Kind::Simple;
      else fail(n, "robot", "expected default, simple, or a map {file} or {urdf, base_link, tool_frame, camera_link}; got '" + k + "'");
    } else if (Node f = opt(n, "file"); f.IsDefined()) {
      map(n, "robot", {"file"});
      s.robot.kind = RobotSpec::Kind::File;
      s.robot.urdf = resolve(f, "robot.file", text(f, "robot.file"), "robot file");
    } else {
      map(n, "robot", {"urdf", "base_link", "tool_frame", "camera_link"});
      s.robot.kind = RobotSpec::Kind::Urdf;
      s.robot.urdf = resolve(req(n, "robot", "urdf"), "robot.urdf", text(n["urdf"], "robot.urdf"), "robot URDF");
      if (Node v = opt(n, "base_link"); v.IsDefined()) s.robot.base_link = text(v, "robot.base_link");
      if (Node v = opt(n, "tool_frame"); v.IsDefined()) s.robot.tool_frame = text(v, "robot.tool_frame");
      if (Node v = opt(n, "camera_link"); v.IsDefined()) s.robot.camera_link = text(v, "robot.camera_link");
    }
  }
  for (const auto& [path, l] : lines_)
    if (path.rfind("statics", 0) != 0) scene_lines_[path] = l;
  s.files.insert(s.files.begin(), source_);
  auto mesh = [&](const Shape& shape) {
    if (shape.kind == Shape::Kind::Mesh) s.files.push_back(shape.mesh_path);
  };
  for (const auto& part : s.statics) mesh(part.shape);
  for (const auto& o : s.objects) mesh(o.shape);
  mesh(s.target);
  std::sort(s.files.begin() + 1, s.files.end());
  s.files.erase(std::unique(s.files.begin(), s.files.end()), s.files.end());
  return s;
}

std::string Reader::where(const std::string& path) const {
  // The field itself, else the nearest enclosing one that was in the file.
  std::string p = path;
  while (!p.empty()) {
    auto it = scene_lines_.find(p);
    if (it != scene_lines_.end()) return at(it->second);
    const size_t cut = p.find_last_of(".[");
    if (cut == std::string::npos) break;
    p = p.substr(0, cut);
  }
  return source_;
}

// ---- writing ---------------------------------------------------------------

// Shortest text that reads back as the same double (to_chars round trips).
std::string num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

class Writer {
 public:
  std::string scene(const Scene& s);

 private:
  YAML::Emitter e_;

  void str(const std::string& v) { e_ << YAML::DoubleQuoted << v; }
  void key(const char* k) { e_ << YAML::Key << k << YAML::Value; }
  void numbers(const double* v, int n) {
    e_ << YAML::Flow << YAML::BeginSeq;
    for (int i = 0; i < n; ++i) e_ << num(v[i]);
    e_ << YAML::EndSeq;
  }
  void vec3(const Vec3& v) { numbers(v.data(), 3); }
  // Lists of maps in block style, but an empty one as [] on the key's line.
  void begin_list(size_t size) {
    if (size == 0) e_ << YAML::Flow;
    e_ << YAML::BeginSeq;
  }
  void pose(const Pose& p) {
    e_ << YAML::Flow << YAML::BeginMap;
    key("xyz");
    vec3(p.translation());
    // A quaternion, not rpy: no gimbal lock and no degree conversion.
    if (!p.linear().isIdentity(0.0)) {
      Eigen::Quaterniond q(p.linear());
      if (q.w() < 0) q.coeffs() = -q.coeffs();
      const double wxyz[4] = {q.w(), q.x(), q.y(), q.z()};
      key("quat");
      numbers(wxyz, 4);
    }
    e_ << YAML::EndMap;
  }
  void shape(const Shape& s, const std::string& path) {
    e_ << YAML::Flow << YAML::BeginMap;
    switch (s.kind) {
      case Shape::Kind::Box: key("box"); vec3(s.size); break;
      case Shape::Kind::Cylinder:
        key("cylinder");
        e_ << YAML::Flow << YAML::BeginMap;
        key("radius");
        e_ << num(s.radius);
        key("length");
        e_ << num(s.length);
        e_ << YAML::EndMap;
        break;
      case Shape::Kind::Sphere: key("sphere"); e_ << num(s.radius); break;
      case Shape::Kind::Mesh:
        if (s.mesh_path.empty()) throw Error(path + ": a mesh shape without mesh_path cannot be written to a scene file");
        key("mesh");
        str(s.mesh_path);
        if (s.scale != Vec3::Ones()) {
          key("scale");
          vec3(s.scale);
        }
        break;
    }
    e_ << YAML::EndMap;
  }
  void boxes(const std::vector<OrientedBox>& bs) {
    begin_list(bs.size());
    for (const OrientedBox& b : bs) {
      e_ << YAML::Flow << YAML::BeginMap;
      key("pose");
      pose(b.pose);
      key("size");
      vec3(b.size);
      e_ << YAML::EndMap;
    }
    e_ << YAML::EndSeq;
  }
};

std::string Writer::scene(const Scene& s) {
  e_ << YAML::BeginMap;
  key("format");
  str(kFormat);
  key("name");
  str(s.name);

  key("statics");
  begin_list(s.statics.size());
  for (size_t i = 0; i < s.statics.size(); ++i) {
    e_ << YAML::BeginMap;
    key("name");
    str(s.statics[i].name);
    key("shape");
    shape(s.statics[i].shape, item("statics", i) + ".shape");
    key("pose");
    pose(s.statics[i].pose);
    e_ << YAML::EndMap;
  }
  e_ << YAML::EndSeq;

  key("containers");
  begin_list(s.containers.size());
  for (const Container& c : s.containers) {
    e_ << YAML::BeginMap;
    key("id");
    str(c.id);
    key("regions");
    boxes(c.regions);
    key("surfaces");
    begin_list(c.surfaces.size());
    for (const SupportSurface& f : c.surfaces) {
      e_ << YAML::Flow << YAML::BeginMap;
      key("pose");
      pose(f.pose);
      key("size");
      numbers(f.size.data(), 2);
      e_ << YAML::EndMap;
    }
    e_ << YAML::EndSeq;
    key("prior");
    e_ << num(c.prior);
    if (c.keyplaces > 0) {
      key("keyplaces");
      e_ << c.keyplaces;
    }
    e_ << YAML::EndMap;
  }
  e_ << YAML::EndSeq;

  key("objects");
  begin_list(s.objects.size());
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const MovableObject& o = s.objects[i];
    e_ << YAML::BeginMap;
    key("id");
    str(o.id);
    key("shape");
    shape(o.shape, item("objects", i) + ".shape");
    key("pose");
    pose(o.pose);
    key("container");
    str(o.container);
    if (o.hidden) {
      key("hidden");
      e_ << true;
    }
    e_ << YAML::EndMap;
  }
  e_ << YAML::EndSeq;

  // Only when named: a scene without them writes as it did before.
  if (!s.placement_surfaces.empty()) {
    key("placement_surfaces");
    e_ << YAML::BeginSeq;
    for (const PlacementSurface& ps : s.placement_surfaces) {
      e_ << YAML::Flow << YAML::BeginMap;
      key("id");
      str(ps.id);
      key("pose");
      pose(ps.pose);
      key("size");
      numbers(ps.size.data(), 2);
      e_ << YAML::EndMap;
    }
    e_ << YAML::EndSeq;
  }

  key("target");
  shape(s.target, "target");

  // Angles in the file are degrees.
  key("camera");
  e_ << YAML::BeginMap;
  key("horizontal_fov");
  e_ << num(s.camera.horizontal_fov / kDeg);
  key("vertical_fov");
  e_ << num(s.camera.vertical_fov / kDeg);
  key("min_range");
  e_ << num(s.camera.min_range);
  key("max_range");
  e_ << num(s.camera.max_range);
  key("height");
  e_ << num(s.camera.height);
  key("tilt");
  e_ << num(s.camera.tilt / kDeg);
  e_ << YAML::EndMap;

  key("cells");
  e_ << YAML::BeginMap;
  key("model");
  e_ << (s.cells.kind == CellModel::Kind::Voxels ? "voxels" : "poses");
  key("voxel_size");
  e_ << num(s.cells.voxel_size);
  key("xy_step");
  e_ << num(s.cells.xy_step);
  key("yaw_steps");
  e_ << s.cells.yaw_steps;
  key("samples_per_edge");
  e_ << s.cells.samples_per_edge;
  e_ << YAML::EndMap;

  key("open_space");
  e_ << YAML::BeginMap;
  key("regions");
  boxes(s.open_space.regions);
  key("voxel_size");
  e_ << num(s.open_space.voxel_size);
  key("prior");
  e_ << num(s.open_space.prior);
  key("viewpoint_min_gain");
  e_ << num(s.open_space.viewpoint_min_gain);
  e_ << YAML::EndMap;

  key("prior_bumps");
  begin_list(s.prior_bumps.size());
  for (const PriorBump& b : s.prior_bumps) {
    e_ << YAML::Flow << YAML::BeginMap;
    key("object");
    str(b.object);
    key("sigma");
    e_ << num(b.sigma);
    key("amplitude");
    e_ << num(b.amplitude);
    e_ << YAML::EndMap;
  }
  e_ << YAML::EndSeq;

  key("floor");
  e_ << YAML::BeginMap;
  key("areas");
  boxes(s.floor.areas);
  key("robot_radius");
  e_ << num(s.floor.robot_radius);
  key("robot_height");
  e_ << num(s.floor.robot_height);
  e_ << YAML::EndMap;

  key("start");
  const double start[3] = {s.start.x(), s.start.y(), s.start.z() / kDeg};
  numbers(start, 3);
  key("robot");
  if (s.robot.kind == RobotSpec::Kind::Urdf) {
    e_ << YAML::BeginMap;
    key("urdf");
    str(s.robot.urdf);
    if (!s.robot.base_link.empty()) key("base_link"), str(s.robot.base_link);
    if (!s.robot.tool_frame.empty()) key("tool_frame"), str(s.robot.tool_frame);
    if (!s.robot.camera_link.empty()) key("camera_link"), str(s.robot.camera_link);
    e_ << YAML::EndMap;
  } else if (s.robot.kind == RobotSpec::Kind::File) {
    e_ << YAML::BeginMap;
    key("file");
    str(s.robot.urdf);
    e_ << YAML::EndMap;
  } else {
    e_ << (s.robot.kind == RobotSpec::Kind::Simple ? "simple" : "default");
  }
  e_ << YAML::EndMap;
  if (!e_.good()) throw Error("scene_to_yaml: yaml-cpp emitter failed: " + e_.GetLastError());
  return std::string(e_.c_str()) + "\n";
}

}  // namespace

// ---- entry points ----------------------------------------------------------

namespace {

/// `read(reader, root)` on the YAML of `text`; YAML errors with their line.
template <class Read>
auto read_yaml(const std::string& text, const std::string& source, const std::string& base_dir,
               const SceneLoadOptions& options, Read&& read) {
  Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw Error(source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + parser_message(e));
  }
  Reader reader(source, base_dir, options);
  try {
    return read(reader, root);
  } catch (const YAML::Exception& e) {  // a yaml-cpp surprise, still with a place
    throw Error(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

Scene parse(const std::string& text, const std::string& source, const std::string& base_dir,
            const SceneLoadOptions& options) {
  return read_yaml(text, source, base_dir, options, [](Reader& reader, const Node& root) {
    Scene scene = reader.scene(root);
    validate_scene(scene, [&](const std::string& f) { return reader.where(f); });
    return scene;
  });
}

}  // namespace

Scene scene_from_yaml(const std::string& text, const std::string& source_name, const SceneLoadOptions& options) {
  // Relative paths start at source_name's folder; a bare name has none, and
  // then only the search paths are tried (never the working directory).
  return parse(text, source_name, fs::path(source_name).parent_path().string(), options);
}

Scene load_scene(const std::string& path, const SceneLoadOptions& options) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw Error(path + ": cannot open scene file: no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open scene file: " + std::strerror(errno));
  std::stringstream text;
  text << in.rdbuf();
  const fs::path p(path);
  return parse(text.str(), path, p.has_parent_path() ? p.parent_path().string() : std::string("."), options);
}

std::vector<MovableObject> objects_from_yaml(const std::string& text, const std::string& source_name,
                                             const SceneLoadOptions& options) {
  return read_yaml(text, source_name, fs::path(source_name).parent_path().string(), options,
                   [](Reader& reader, const Node& root) { return reader.objects(root); });
}

std::vector<ObjectCorrection> corrections_from_yaml(const std::string& text, const std::string& source_name) {
  return read_yaml(text, source_name, "", {}, [](Reader& reader, const Node& root) { return reader.corrections(root); });
}

std::string scene_to_yaml(const Scene& scene) { return Writer().scene(scene); }

void save_scene(const Scene& scene, const std::string& path) {
  // Build the text first: a scene that cannot be written leaves no file.
  const std::string text = scene_to_yaml(scene);
  write_text_file_atomic(path, text);
}

}  // namespace objsearch::geometry
