// Static furniture from URDF: the link tree with every joint at zero, one
// StaticPart per collision geometry. Also the resource lookup that scene
// files and URDFs share (relative paths and package:// URIs).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "objsearch/error.hpp"
#include "objsearch/geometry/scene_io.hpp"
#include "urdf_common.hpp"

namespace objsearch::geometry {

namespace fs = std::filesystem;

namespace {

/// The folders of a ':'-separated environment variable (none when unset).
std::vector<fs::path> environment_paths(const char* name) {
  std::vector<fs::path> out;
  const char* value = std::getenv(name);
  if (!value) return out;
  std::string text(value);
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find(':', start), text.size());
    if (end > start) out.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

}  // namespace

std::string resolve_resource(const std::string& uri, const std::string& base_dir,
                             const std::vector<std::string>& search_paths, std::vector<std::string>* tried) {
  std::vector<fs::path> candidates;
  const std::string package = "package://", file = "file://";
  if (uri.rfind(package, 0) == 0) {
    // No ROS here to ask where a package lives: guess that it is a folder
    // next to (or above) the file, or that the URI is relative to one.
    const std::string body = uri.substr(package.size());
    const size_t slash = body.find('/');
    const std::string pkg = body.substr(0, slash);
    const std::string rest = slash == std::string::npos ? std::string() : body.substr(slash + 1);
    std::vector<fs::path> dirs;
    if (!base_dir.empty()) {
      fs::path d = fs::absolute(base_dir).lexically_normal();
      if (d.filename().empty() && d.has_relative_path()) d = d.parent_path();  // "a/b/" -> "a/b"
      for (int up = 0; up <= 3; ++up) {
        dirs.push_back(d);
        if (!d.has_relative_path()) break;  // reached the root
        d = d.parent_path();
      }
    }
    for (const std::string& s : search_paths) dirs.emplace_back(s);
    for (const fs::path& d : dirs) {
      candidates.push_back(d / pkg / rest);
      if (!rest.empty()) candidates.push_back(d / rest);
    }
    // Where ROS puts packages: ROS_PACKAGE_PATH entries hold package
    // folders (ROS 1), AMENT_PREFIX_PATH entries are install prefixes with
    // share/<package> (ROS 2).
    for (const fs::path& d : environment_paths("ROS_PACKAGE_PATH")) candidates.push_back(d / pkg / rest);
    for (const fs::path& d : environment_paths("AMENT_PREFIX_PATH")) candidates.push_back(d / "share" / pkg / rest);
  } else {
    const fs::path p(uri.rfind(file, 0) == 0 ? uri.substr(file.size()) : uri);
    if (p.is_absolute()) {
      candidates.push_back(p);
    } else {
      if (!base_dir.empty()) candidates.push_back(fs::path(base_dir) / p);
      for (const std::string& s : search_paths) candidates.push_back(fs::path(s) / p);
    }
  }
  if (tried) tried->clear();
  for (const fs::path& c : candidates) {
    const fs::path abs = fs::absolute(c).lexically_normal();
    if (tried) tried->push_back(abs.string());
    std::error_code ec;
    if (fs::is_regular_file(abs, ec)) return abs.string();
  }
  return {};
}

namespace urdf_detail {

Pose to_pose(const urdf::Pose& p) {
  Pose out = Pose::Identity();
  out.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  out.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return out;
}

Shape to_shape(const urdf::Geometry& g, const std::string& source, const std::string& link, const std::string& dir,
               const std::vector<std::string>& search_paths) {
  // urdfdom reads sizes without checking them: a zero or negative one would
  // make a shape FCL and the bounds treat as nothing.
  auto positive = [&](const char* what, double v) {
    if (!(v > 0) || !std::isfinite(v))
      throw Error(source + ": link '" + link + "': " + what + " must be positive, got " + std::to_string(v));
    return v;
  };
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      return Shape::box(Vec3(positive("box size x", b.dim.x), positive("box size y", b.dim.y),
                             positive("box size z", b.dim.z)));
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      return Shape::cylinder(positive("cylinder radius", c.radius), positive("cylinder length", c.length));
    }
    case urdf::Geometry::SPHERE:
      return Shape::sphere(positive("sphere radius", static_cast<const urdf::Sphere&>(g).radius));
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      std::vector<std::string> tried;
      const std::string found = resolve_resource(m.filename, dir, search_paths, &tried);
      if (found.empty()) {
        std::string list;
        for (const std::string& t : tried) list += (list.empty() ? "" : ", ") + t;
        throw Error(source + ": link '" + link + "': mesh '" + m.filename + "' not found; tried: " + list);
      }
      Shape s;
      s.kind = Shape::Kind::Mesh;
      s.mesh_path = found;
      s.scale = Vec3(m.scale.x, m.scale.y, m.scale.z);
      for (int i = 0; i < 3; ++i)  // negative mirrors (left and right parts share a mesh); zero flattens
        if (!(s.scale[i] != 0) || !std::isfinite(s.scale[i]))
          throw Error(source + ": link '" + link + "': mesh scale must be non-zero, got " + std::to_string(s.scale[i]));
      s.mesh = load_mesh(found, s.scale);
      return s;
    }
  }
  throw Error(source + ": link '" + link + "': unknown geometry type");
}

std::vector<GeometryElement> collision_geometry(const urdf::Link& link) {
  auto collisions = link.collision_array;
  if (collisions.empty() && link.collision) collisions.push_back(link.collision);
  std::vector<GeometryElement> out;
  for (const auto& c : collisions)
    if (c && c->geometry) out.push_back({c->geometry, c->origin});
  if (!out.empty()) return out;
  auto visuals = link.visual_array;
  if (visuals.empty() && link.visual) visuals.push_back(link.visual);
  for (const auto& v : visuals)
    if (v && v->geometry) out.push_back({v->geometry, v->origin});
  return out;
}

namespace {

/// Collects console_bridge's lines (urdfdom's only channel for its reasons).
class Collect : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) lines.push_back(text);
  }
  std::vector<std::string> lines;
};

/// urdfdom's TinyXML recurses once per element: a file nesting 100,000
/// elements overflows the stack. A URDF needs 5 levels; refuse past
/// kMaxDepth before parsing (comments, declarations, CDATA and quoted
/// attribute values skipped, so a '<' or '>' inside them does not count).
constexpr int kMaxDepth = 256;

void check_depth(const std::string& xml, const std::string& source) {
  int depth = 0, line = 1;
  auto skip_to = [&](std::size_t& i, const char* end) {
    const std::size_t at = xml.find(end, i);
    const std::size_t stop = at == std::string::npos ? xml.size() : at + std::char_traits<char>::length(end);
    for (; i < stop; ++i) line += xml[i] == '\n';
    --i;
  };
  for (std::size_t i = 0; i < xml.size(); ++i) {
    if (xml[i] == '\n') ++line;
    if (xml[i] != '<') continue;
    if (xml.compare(i, 4, "<!--") == 0) skip_to(i, "-->");
    else if (xml.compare(i, 9, "<![CDATA[") == 0) skip_to(i, "]]>");
    else if (xml.compare(i, 2, "<!") == 0 || xml.compare(i, 2, "<?") == 0) skip_to(i, ">");
    else if (xml.compare(i, 2, "</") == 0) --depth;
    else {  // a start tag: to its '>', past quoted values; "/>" closes it again
      char quote = 0;
      std::size_t j = i + 1;
      for (; j < xml.size() && (quote || xml[j] != '>'); ++j) {
        if (xml[j] == '\n') ++line;
        if (quote) quote = xml[j] == quote ? 0 : quote;
        else if (xml[j] == '"' || xml[j] == '\'') quote = xml[j];
      }
      if (xml[j - 1] != '/' && ++depth > kMaxDepth)
        throw Error(source + ": line " + std::to_string(line) + ": nested deeper than " + std::to_string(kMaxDepth) +
                    " XML elements (a URDF needs 5)");
      i = j;
    }
  }
}

}  // namespace

urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& xml, const std::string& source) {
  check_depth(xml, source);
  // The handler is process-wide: one parse at a time.
  static std::mutex mutex;
  Collect collect;
  urdf::ModelInterfaceSharedPtr model;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    struct Use {  // the previous handler back however the parse ends
      explicit Use(Collect& c) { console_bridge::useOutputHandler(&c); }
      ~Use() { console_bridge::restorePreviousOutputHandler(); }
    } use(collect);
    model = urdf::parseURDF(xml);
  }
  if (model && model->getRoot()) {
    // urdfdom keeps the last of two joints into one link and drops the
    // other, which can leave a loop (a -> b -> c -> b) behind a valid root.
    for (const auto& [name, joint] : model->joints_) {
      const urdf::LinkConstSharedPtr child = model->getLink(joint->child_link_name);
      if (child && child->parent_joint && child->parent_joint->name != name)
        throw Error(source + ": link '" + child->name + "' is the child of two joints ('" + name + "' and '" +
                    child->parent_joint->name + "'): a URDF is a tree");
    }
    return model;
  }
  std::string why;
  for (const std::string& line : collect.lines) {
    std::string one = line;
    while (!one.empty() && (one.back() == '\n' || one.back() == ' ')) one.pop_back();
    why += (why.empty() ? "" : "; ") + one;
  }
  throw Error(source + ": urdfdom could not parse the URDF" + (why.empty() ? std::string() : ": " + why));
}

}  // namespace urdf_detail

namespace {

using urdf_detail::to_pose;

struct Walker {
  const urdf::ModelInterface& model;
  std::string path;  // the URDF, for messages
  std::string dir;   // its folder, where relative meshes start
  const std::vector<std::string>& search_paths;
  std::string prefix;
  std::vector<StaticPart> parts;

  void walk(const urdf::Link& link, const Pose& world) {
    const auto elements = urdf_detail::collision_geometry(link);
    for (size_t i = 0; i < elements.size(); ++i) {
      StaticPart part;
      part.name = (prefix.empty() ? "" : prefix + "/") + link.name + "/" + std::to_string(i);
      part.shape = urdf_detail::to_shape(*elements[i].geometry, path, link.name, dir, search_paths);
      part.pose = world * to_pose(elements[i].origin);
      parts.push_back(std::move(part));
    }
    // Joints at zero: a revolute or prismatic joint adds only its origin.
    for (const auto& joint : link.child_joints) {
      urdf::LinkConstSharedPtr child = model.getLink(joint->child_link_name);
      if (child) walk(*child, world * to_pose(joint->parent_to_joint_origin_transform));
    }
  }
};

}  // namespace

std::vector<StaticPart> load_static_urdf(const std::string& path, const Pose& pose,
                                         const std::vector<std::string>& search_paths,
                                         const std::string& name_prefix) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": URDF file not found or not readable");
  std::stringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf_detail::parse_urdf(text.str(), path);
  Walker w{*model, path, fs::path(path).parent_path().string(), search_paths, name_prefix, {}};
  if (w.dir.empty()) w.dir = ".";
  w.walk(*model->getRoot(), pose);
  return std::move(w.parts);
}

}  // namespace objsearch::geometry
