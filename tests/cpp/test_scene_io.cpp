// Scene files (YAML), mesh files (assimp) and static URDFs (urdfdom):
// round trips, one message per kind of mistake, every mesh format, and a
// URDF's world poses computed by hand.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "objsearch/error.hpp"
#include "objsearch/geometry/scene_io.hpp"

using namespace objsearch;
using namespace objsearch::geometry;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

const std::string kData = OBJSEARCH_DATA_DIR;

// A scene with every section; relative paths start at the data folder.
const char* kSample = R"(format: objsearch.scene/1
name: kitchen corner
statics:
  - name: floor
    shape: {box: [4, 4, 0.02]}
    pose: {xyz: [0, 0, -0.01]}
  - urdf: furniture/shelf.urdf
    pose: {xyz: [1, 2, 0], rpy: [0, 0, 90]}
  - name: bin
    shape: {mesh: meshes/tray.dae, scale: 2}
    pose: {xyz: [-1, 0, 0], quat: [0.9238795325112867, 0, 0, 0.3826834323650898]}
containers:
  - id: shelf_top
    regions:
      - {pose: {xyz: [1, 2, 0.9], rpy: [0, 0, 90]}, size: [0.8, 0.4, 0.18]}
    surfaces:
      - {pose: {xyz: [1, 2, 0.81]}, size: [0.8, 0.4]}
    prior: 2
    keyplaces: 2
  - id: bin
    regions:
      - {pose: {xyz: [-1, 0, 0.1]}, size: [0.6, 0.4, 0.2]}
objects:
  - id: cereal
    shape: {box: [0.2, 0.07, 0.3]}
    pose: {xyz: [1.1, 2.0, 0.96], rpy: [10, 20, 30]}
    container: shelf_top
  - id: can
    shape: {cylinder: {radius: 0.033, length: 0.12}}
    pose: {xyz: [0.9, 2.1, 0.87]}
    container: shelf_top
  - id: ball
    shape: {sphere: 0.05}
    pose: {xyz: [-1, 0, 0.05]}
    container: bin
  - id: cup
    shape: {mesh: meshes/cube.gltf, scale: [0.08, 0.08, 0.1]}
    pose: {xyz: [-0.9, 0.1, 0.05]}
    container: bin
target: {cylinder: {radius: 0.02, length: 0.1}}
camera:
  intrinsics: {fx: 525, fy: 525, width: 640, height: 480}
  min_range: 0.2
  max_range: 3.5
  height: 1.3
  tilt: 20
cells: {model: poses, voxel_size: 0.03, xy_step: 0.05, yaw_steps: 4, samples_per_edge: 2}
open_space:
  regions:
    - {pose: {xyz: [0, 0, 0.5]}, size: [4, 4, 1]}
  voxel_size: 0.2
  prior: 0.05
  viewpoint_min_gain: 0.005
prior_bumps:
  - {object: cereal, sigma: 0.15, amplitude: 3}
floor:
  areas:
    - {size: [4, 4, 0.1]}
  robot_radius: 0.25
  robot_height: 1.4
start: [0.5, -1, 45]
)";

Scene sample() { return scene_from_yaml(kSample, kData + "/sample.yaml"); }

// A fresh folder per test, removed at the end.
struct TempDir {
  fs::path path;
  TempDir() {
    static int n = 0;
    path = fs::temp_directory_path() / ("objsearch_scene_io_" + std::to_string(::getpid()) + "_" + std::to_string(n++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = path / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
};

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool near(const Pose& a, const Pose& b, double tol = 1e-12) { return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff() <= tol; }
bool near(const Vec3& a, const Vec3& b, double tol = 1e-12) { return (a - b).cwiseAbs().maxCoeff() <= tol; }

Pose make_pose(const Vec3& xyz, const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity()) {
  Pose p = Pose::Identity();
  p.translation() = xyz;
  p.linear() = rotation;
  return p;
}
Eigen::Matrix3d rz(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }
Eigen::Matrix3d rx(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }

void check_same(const Shape& a, const Shape& b) {
  CHECK(a.kind == b.kind);
  CHECK(near(a.size, b.size, 0));
  CHECK(a.radius == b.radius);
  CHECK(a.length == b.length);
  CHECK(a.mesh_path == b.mesh_path);
  CHECK(near(a.scale, b.scale, 0));
  CHECK(a.mesh.triangles == b.mesh.triangles);
  CHECK(a.mesh.vertices == b.mesh.vertices);
}

void check_same(const OrientedBox& a, const OrientedBox& b) {
  CHECK(near(a.pose, b.pose));
  CHECK(near(a.size, b.size, 0));
}

template <class T>
void check_all(const std::vector<T>& a, const std::vector<T>& b) {
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) check_same(a[i], b[i]);
}

// Lengths come back exactly; rotations and angles (degrees in the file,
// quaternions for poses) to 1e-12.
void check_same(const Scene& a, const Scene& b) {
  CHECK(a.name == b.name);
  REQUIRE(a.statics.size() == b.statics.size());
  for (size_t i = 0; i < a.statics.size(); ++i) {
    INFO("statics[" << i << "]");
    CHECK(a.statics[i].name == b.statics[i].name);
    check_same(a.statics[i].shape, b.statics[i].shape);
    CHECK(near(a.statics[i].pose, b.statics[i].pose));
  }
  REQUIRE(a.containers.size() == b.containers.size());
  for (size_t i = 0; i < a.containers.size(); ++i) {
    const Container &x = a.containers[i], &y = b.containers[i];
    CHECK(x.id == y.id);
    check_all(x.regions, y.regions);
    REQUIRE(x.surfaces.size() == y.surfaces.size());
    for (size_t j = 0; j < x.surfaces.size(); ++j) {
      CHECK(near(x.surfaces[j].pose, y.surfaces[j].pose));
      CHECK(x.surfaces[j].size == y.surfaces[j].size);
    }
    CHECK(x.prior == y.prior);
    CHECK(x.keyplaces == y.keyplaces);
  }
  REQUIRE(a.objects.size() == b.objects.size());
  for (size_t i = 0; i < a.objects.size(); ++i) {
    CHECK(a.objects[i].id == b.objects[i].id);
    check_same(a.objects[i].shape, b.objects[i].shape);
    CHECK(near(a.objects[i].pose, b.objects[i].pose));
    CHECK(a.objects[i].container == b.objects[i].container);
  }
  check_same(a.target, b.target);
  CHECK(a.camera.horizontal_fov == Approx(b.camera.horizontal_fov).epsilon(1e-14));
  CHECK(a.camera.vertical_fov == Approx(b.camera.vertical_fov).epsilon(1e-14));
  CHECK(a.camera.min_range == b.camera.min_range);
  CHECK(a.camera.max_range == b.camera.max_range);
  CHECK(a.camera.height == b.camera.height);
  CHECK(a.camera.tilt == Approx(b.camera.tilt).epsilon(1e-14));
  CHECK(a.cells.kind == b.cells.kind);
  CHECK(a.cells.voxel_size == b.cells.voxel_size);
  CHECK(a.cells.xy_step == b.cells.xy_step);
  CHECK(a.cells.yaw_steps == b.cells.yaw_steps);
  CHECK(a.cells.samples_per_edge == b.cells.samples_per_edge);
  check_all(a.open_space.regions, b.open_space.regions);
  CHECK(a.open_space.voxel_size == b.open_space.voxel_size);
  CHECK(a.open_space.prior == b.open_space.prior);
  CHECK(a.open_space.viewpoint_min_gain == b.open_space.viewpoint_min_gain);
  REQUIRE(a.prior_bumps.size() == b.prior_bumps.size());
  for (size_t i = 0; i < a.prior_bumps.size(); ++i) {
    CHECK(a.prior_bumps[i].object == b.prior_bumps[i].object);
    CHECK(a.prior_bumps[i].sigma == b.prior_bumps[i].sigma);
    CHECK(a.prior_bumps[i].amplitude == b.prior_bumps[i].amplitude);
  }
  check_all(a.floor.areas, b.floor.areas);
  CHECK(a.floor.robot_radius == b.floor.robot_radius);
  CHECK(a.floor.robot_height == b.floor.robot_height);
  CHECK(a.start.x() == b.start.x());
  CHECK(a.start.y() == b.start.y());
  CHECK(a.start.z() == Approx(b.start.z()).epsilon(1e-14));
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// 1-based line of the first line holding `needle`.
int line_of(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  REQUIRE(at != std::string::npos);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

// A small valid scene to break one line at a time.
const char* kSmall = R"(format: objsearch.scene/1
containers:
  - id: shelf
    regions:
      - {pose: {xyz: [0, 0, 1]}, size: [0.8, 0.4, 0.3]}
objects:
  - id: box
    shape: {box: [0.1, 0.1, 0.1]}
    pose: {xyz: [0, 0, 1]}
    container: shelf
camera: {horizontal_fov: 60, vertical_fov: 45, min_range: 0.1, max_range: 4}
cells: {model: voxels, voxel_size: 0.05}
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("a scene file reads with units converted and URDF parts expanded", "[scene_io]") {
  const Scene s = sample();
  CHECK(s.name == "kitchen corner");
  CHECK(s.source == kData + "/sample.yaml");
  REQUIRE(s.statics.size() == 7);  // floor, five shelf parts, bin
  CHECK(s.statics[1].name == "shelf/base/0");
  CHECK(s.statics[6].name == "bin");
  CHECK(s.containers[0].keyplaces == 2);
  CHECK(s.containers[1].keyplaces == 0);  // not given: the builder's setting
  CHECK(s.statics[6].shape.kind == Shape::Kind::Mesh);
  CHECK(s.statics[6].shape.mesh_path == fs::path(kData + "/meshes/tray.dae").lexically_normal().string());
  CHECK(near(s.statics[6].shape.mesh.bounds().hi, Vec3(0.3, 0.2, 0.2), 1e-6));
  CHECK(near(s.statics[6].pose, make_pose(Vec3(-1, 0, 0), rz(M_PI / 4)), 1e-12));
  // rpy in degrees, URDF order: R = Rz(yaw) Ry(pitch) Rx(roll).
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(30 * M_PI / 180, Vec3::UnitZ()) *
                             Eigen::AngleAxisd(20 * M_PI / 180, Vec3::UnitY()) *
                             Eigen::AngleAxisd(10 * M_PI / 180, Vec3::UnitX()))
                                .toRotationMatrix();
  CHECK(near(s.objects[0].pose, make_pose(Vec3(1.1, 2.0, 0.96), r)));
  CHECK(s.objects[1].shape.kind == Shape::Kind::Cylinder);
  CHECK(s.objects[2].shape.radius == 0.05);
  CHECK(s.open_space.viewpoint_min_gain == 0.005);  // the example's, not the default 0.01
  CHECK(near(s.objects[3].shape.mesh.bounds().lo, Vec3(-0.04, -0.04, -0.05), 1e-7));
  // Intrinsics: fov = 2 atan(size / 2f).
  CHECK(s.camera.horizontal_fov == Approx(2 * std::atan(320.0 / 525)));
  CHECK(s.camera.vertical_fov == Approx(2 * std::atan(240.0 / 525)));
  CHECK(s.camera.tilt == Approx(20 * M_PI / 180));
  CHECK(s.cells.kind == CellModel::Kind::Poses);
  CHECK(s.cells.yaw_steps == 4);
  CHECK(s.start.z() == Approx(M_PI / 4));
  CHECK(s.container_index("bin") == 1);
  CHECK(s.container_index("nope") == -1);
  CHECK(s.object_index("cup") == 3);
  CHECK(s.object_index("bin") == -1);
}

TEST_CASE("defaults fill what the file leaves out", "[scene_io]") {
  const Scene s = scene_from_yaml("format: objsearch.scene/1\n", "min.yaml");
  const Scene d;
  CHECK(s.statics.empty());
  CHECK(s.camera.horizontal_fov == d.camera.horizontal_fov);
  CHECK(s.cells.voxel_size == d.cells.voxel_size);
  CHECK(s.target.kind == Shape::Kind::Box);
  const Scene t = scene_from_yaml(kSmall, "small.yaml");
  CHECK(t.camera.horizontal_fov == Approx(M_PI / 3));
  CHECK(t.camera.height == d.camera.height);
}

TEST_CASE("scenes survive a YAML round trip", "[scene_io]") {
  const Scene s = sample();
  const std::string once = scene_to_yaml(s);
  const Scene back = scene_from_yaml(once, "round-trip.yaml");
  check_same(s, back);
  CHECK(back.source == "round-trip.yaml");

  SECTION("a scene built in code, with awkward numbers and rotations") {
    Scene c;
    c.name = "null";  // a string YAML would read as null if written plain
    c.containers.push_back({"a:b", {{make_pose(Vec3(0.1, 1.0 / 3, 1e-9), rx(0.3) * rz(-2.9)), Vec3(0.7, 0.1, 0.2)}},
                            {{make_pose(Vec3(1, 2, 3), rz(M_PI)), Eigen::Vector2d(0.3, 0.1)}}, 0.0});
    MovableObject o;
    o.id = "#1";
    o.shape = Shape::box(Vec3(0.1, 0.2, std::nextafter(0.3, 1.0)));
    o.pose = make_pose(Vec3(-0.0, 5e-300, 123456789.123456789), Eigen::Quaterniond(0.1, 0.7, -0.3, 0.2).normalized().toRotationMatrix());
    o.container = "a:b";
    c.objects.push_back(o);
    c.camera.horizontal_fov = 1.2345678901234567;
    c.camera.tilt = -0.1;
    c.start = Eigen::Vector3d(1e-3, -2, 3.1);
    const Scene d = scene_from_yaml(scene_to_yaml(c), "code.yaml");
    check_same(c, d);
  }

  SECTION("save_scene and load_scene") {
    TempDir dir;
    const std::string path = (dir.path / "saved.yaml").string();
    save_scene(s, path);
    check_same(s, load_scene(path));
    save_scene(back, path);  // overwrites
    check_same(s, load_scene(path));
    // Only the file itself: no temporary left beside it.
    CHECK(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()) == 1);
  }
}

TEST_CASE("save_scene writes all or nothing", "[scene_io]") {
  TempDir dir;
  const std::string path = (dir.path / "keep.yaml").string();
  const Scene s = scene_from_yaml(kSmall, "small.yaml");
  save_scene(s, path);
  const std::string before = read(path);

  Scene bad = s;
  bad.objects[0].shape.kind = Shape::Kind::Mesh;  // a mesh with no file behind it
  CHECK_THROWS_WITH(save_scene(bad, path), Contains("objects[0].shape") && Contains("mesh_path"));
  CHECK(read(path) == before);
  CHECK(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()) == 1);

  CHECK_THROWS_WITH(save_scene(s, (dir.path / "no/such/dir/x.yaml").string()), Contains("no/such/dir/x.yaml"));
  CHECK_FALSE(fs::exists(dir.path / "no"));
}

TEST_CASE("every kind of mistake names the file, the line and the field", "[scene_io]") {
  struct Case {
    std::string text, at, fragment;  // at: text on the line the message must name
    std::vector<std::string> expect;
  };
  const std::string small = kSmall;
  const std::vector<Case> cases = {
      {replaced(small, "horizontal_fov: 60,", "horizontal_fov: 60],"), "60]", "", {"not valid YAML"}},
      {replaced(small, "format: objsearch.scene/1", "name: x"), "name: x", "", {"missing required key 'format'"}},
      {replaced(small, "objsearch.scene/1", "objsearch.scene/2"), "format:", "format", {"expected 'objsearch.scene/1'"}},
      {small + "colour: red\n", "colour", "colour", {"unknown key", "allowed here: format, name, statics"}},
      {replaced(small, "    container: shelf", "    container: shelf\n    colour: red"), "colour", "objects[0].colour",
       {"unknown key", "allowed here: id, shape, pose, container"}},
      {replaced(small, "pose: {xyz: [0, 0, 1]}\n    container", "pose: {xyz: [0, 1]}\n    container"), "xyz: [0, 1]",
       "objects[0].pose.xyz", {"expected a list of 3 numbers, got a list of 2"}},
      {replaced(small, "min_range: 0.1", "min_range: near"), "min_range", "camera.min_range",
       {"expected a number, got 'near'"}},
      {replaced(small, "    container: shelf\n", ""), "- id: box", "objects[0]", {"missing required key 'container'"}},
      {replaced(small, "{box: [0.1, 0.1, 0.1]}", "{box: [0.1, 0.1, 0.1], sphere: 1}"), "sphere: 1", "objects[0].shape",
       {"exactly one of box, cylinder, sphere, mesh"}},
      {replaced(small, "model: voxels", "model: cubes"), "model: cubes", "cells.model", {"expected voxels or poses"}},
      {replaced(small, "voxel_size: 0.05}", "voxel_size: 0.05, yaw_steps: 2.5}"), "yaw_steps", "cells.yaw_steps",
       {"expected a whole number"}},
      {replaced(small, "    container: shelf", "    container: shelf\n    id: again"), "id: again", "objects[0].id",
       {"key given twice"}},
      {replaced(small, "container: shelf", "container: shelf9"), "shelf9", "objects[0].container",
       {"'shelf9' is not a container id"}},
      {replaced(small, "id: box", "id: shelf"), "id: shelf\n    shape", "objects[0].id", {"'shelf' is used twice"}},
      {replaced(small, "size: [0.8, 0.4, 0.3]", "size: [0.8, -0.4, 0.3]"), "-0.4", "containers[0].regions[0].size",
       {"must be positive"}},
      {replaced(small, "horizontal_fov: 60", "horizontal_fov: 400"), "400", "camera.horizontal_fov",
       {"must be in (0, 360] degrees"}},
      {replaced(small, "max_range: 4", "max_range: 0.05"), "max_range", "camera.max_range",
       {"must be greater than min_range"}},
      {replaced(small, "voxel_size: 0.05", "voxel_size: 0"), "voxel_size", "cells.voxel_size", {"must be positive"}},
      {small + "open_space: {prior: -1}\n", "open_space", "open_space.prior", {"must be >= 0"}},
      {replaced(small, "size: [0.8, 0.4, 0.3]}", "size: [0.8, 0.4, 0.3]}\n    keyplaces: 1.5"), "keyplaces",
       "containers[0].keyplaces", {"expected a whole number"}},
      {replaced(small, "size: [0.8, 0.4, 0.3]}", "size: [0.8, 0.4, 0.3]}\n    keyplaces: -1"), "keyplaces",
       "containers[0].keyplaces", {"must be >= 0"}},
      {small + "open_space: {viewpoint_min_gain: 1.5}\n", "open_space", "open_space.viewpoint_min_gain", {"at most 1"}},
      {small + "prior_bumps:\n  - {object: ghost}\n", "ghost", "prior_bumps[0].object", {"'ghost' is not an object id"}},
      {replaced(small, "camera: {horizontal_fov: 60,", "camera: {intrinsics: {fx: 1, fy: 1, width: 2, height: 2}, horizontal_fov: 60,"),
       "intrinsics", "camera.intrinsics", {"not both"}},
      {replaced(small, "{box: [0.1, 0.1, 0.1]}", "{mesh: nothere.obj}"), "nothere", "objects[0].shape.mesh",
       {"mesh file 'nothere.obj' not found", "tried: " + kData + "/nothere.obj, /extra/place/nothere.obj"}},
      {replaced(small, "{box: [0.1, 0.1, 0.1]}", "{mesh: meshes/make_meshes.py}"), "make_meshes", "objects[0].shape.mesh",
       {"assimp could not read the mesh"}},
      {replaced(small, "{xyz: [0, 0, 1]}\n    container", "{xyz: [0, 0, 1], quat: [0, 0, 0, 0]}\n    container"),
       "quat", "objects[0].pose.quat", {"non-zero quaternion"}},
      {"- just\n- a list\n", "just", "", {"expected a map, got a list of 2"}},
      // Limits checked before anything is allocated (a typo in a step).
      {replaced(small, "voxel_size: 0.05", "voxel_size: 0.00001"), "voxel_size", "cells.voxel_size",
       {"would make about 9.6e+13 cells, past the limit of 5e+07"}},
      {replaced(small, "voxel_size: 0.05}", "voxel_size: 0.05, samples_per_edge: 1000000}"), "samples_per_edge",
       "cells.samples_per_edge", {"past the limit of 64"}},
      {replaced(small, "id: box", "id: box\xff"), "id: box", "objects[0].id", {"is not valid UTF-8"}},
      {replaced(small, "min_range: 0.1", "min_range: \"0.1\""), "min_range", "camera.min_range",
       {"expected a number, got the quoted string"}},
      {replaced(small, "id: box", "id: \xed\xa0\x80"), "id: \xed", "objects[0].id", {"is not valid UTF-8"}},  // a surrogate
  };
  SceneLoadOptions options;
  options.search_paths = {"/extra/place"};
  for (const Case& c : cases) {
    INFO(c.text);
    const std::string msg = error_of([&] { scene_from_yaml(c.text, kData + "/errs.yaml", options); });
    INFO(msg);
    CHECK_THAT(msg, Contains(kData + "/errs.yaml:" + std::to_string(line_of(c.text, c.at)) + ": " + c.fragment));
    for (const std::string& e : c.expect) CHECK_THAT(msg, Contains(e));
    CHECK(msg.find('\n') == std::string::npos);  // one line
  }
}

TEST_CASE("load_scene names a missing file and validate_scene names the source", "[scene_io]") {
  CHECK_THROWS_WITH(load_scene("/no/such/scene.yaml"), Contains("/no/such/scene.yaml") && Contains("cannot open"));
  Scene s = scene_from_yaml(kSmall, "small.yaml");
  s.source = "generated";
  s.objects[0].container = "nowhere";
  CHECK_THROWS_WITH(validate_scene(s), Contains("generated: objects[0].container: 'nowhere' is not a container id"));
  s.objects[0].container = "shelf";
  s.prior_bumps.push_back({"box", 0.0, 1.0});
  CHECK_THROWS_WITH(validate_scene(s), Contains("prior_bumps[0].sigma: must be positive"));
}

TEST_CASE("meshes load in every format with the same triangles", "[scene_io]") {
  for (const std::string ext : {"obj", "stl", "ply", "dae", "gltf"}) {
    INFO(ext);
    const TriangleMesh cube = load_mesh(kData + "/meshes/cube." + ext);
    CHECK(cube.triangles.size() == 12);
    CHECK(near(cube.bounds().lo, Vec3::Constant(-0.5), 1e-7));
    CHECK(near(cube.bounds().hi, Vec3::Constant(0.5), 1e-7));
    // DAE and glTF trays sit under a node transform that lifts them 5 cm.
    const TriangleMesh tray = load_mesh(kData + "/meshes/tray." + ext);
    CHECK(tray.triangles.size() == 10);
    CHECK(near(tray.bounds().lo, Vec3(-0.15, -0.1, 0), 1e-7));
    CHECK(near(tray.bounds().hi, Vec3(0.15, 0.1, 0.1), 1e-7));
  }
}

TEST_CASE("mesh scale applies per axis and mirroring keeps the winding", "[scene_io]") {
  auto volume = [](const TriangleMesh& m) {
    double v = 0;
    for (const auto& t : m.triangles) v += m.vertices[t[0]].dot(m.vertices[t[1]].cross(m.vertices[t[2]])) / 6;
    return v;
  };
  const TriangleMesh m = load_mesh(kData + "/meshes/cube.obj", Vec3(2, 3, 4));
  CHECK(near(m.bounds().hi, Vec3(1, 1.5, 2), 1e-7));
  CHECK(volume(m) == Approx(24));
  CHECK(volume(load_mesh(kData + "/meshes/cube.ply", Vec3(-1, 1, 1))) == Approx(1));  // outward, not inside out
}

TEST_CASE("mesh errors name the file and the reason", "[scene_io]") {
  TempDir dir;
  CHECK_THROWS_WITH(load_mesh("/no/such/mesh.stl"), Contains("/no/such/mesh.stl") && Contains("not found"));
  const std::string junk = dir.write("junk.stl", "this is not a mesh\n");
  CHECK_THROWS_WITH(load_mesh(junk), Contains(junk) && Contains("assimp"));
  const std::string lines = dir.write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n");
  CHECK_THROWS_WITH(load_mesh(lines), Contains(lines));
}

TEST_CASE("a static URDF lands in the world as computed by hand", "[scene_io]") {
  const Pose place = make_pose(Vec3(1, 2, 0), rz(M_PI / 2));
  const auto parts = load_static_urdf(kData + "/furniture/shelf.urdf", place, {}, "shelf");
  REQUIRE(parts.size() == 5);
  CHECK(parts[0].name == "shelf/base/0");
  CHECK(parts[1].name == "shelf/base/1");
  // Children in URDF order: drawer (then its knob), lamp.
  CHECK(parts[2].name == "shelf/drawer/0");
  CHECK(parts[3].name == "shelf/knob/0");
  CHECK(parts[4].name == "shelf/lamp/0");

  // Top board: place * (0, 0, 0.8).
  CHECK(parts[0].shape.kind == Shape::Kind::Box);
  CHECK(near(parts[0].shape.size, Vec3(0.8, 0.4, 0.02), 0));
  CHECK(near(parts[0].pose, make_pose(Vec3(1, 2, 0.8), rz(M_PI / 2))));
  // Leg: Rz(90) takes (0.38, 0.18) to (-0.18, 0.38).
  CHECK(parts[1].shape.kind == Shape::Kind::Cylinder);
  CHECK(parts[1].shape.radius == 0.02);
  CHECK(parts[1].shape.length == 0.8);
  CHECK(near(parts[1].pose, make_pose(Vec3(0.82, 2.38, 0.4), rz(M_PI / 2))));
  // Drawer (prismatic at zero): origin (0.1, 0, 0.3) turned to (0, 0.1), yaw 90 + 90.
  CHECK(parts[2].shape.kind == Shape::Kind::Mesh);
  CHECK(parts[2].shape.mesh_path == fs::path(kData + "/meshes/tray.stl").lexically_normal().string());
  CHECK(parts[2].shape.mesh.triangles.size() == 10);
  CHECK(near(parts[2].pose, make_pose(Vec3(1, 2.1, 0.3), rz(M_PI))));
  // Knob (visual only): drawer * (0.2, 0, 0.05 + 0.01); yaw 180 sends x to -x.
  CHECK(parts[3].shape.kind == Shape::Kind::Sphere);
  CHECK(parts[3].shape.radius == 0.03);
  CHECK(near(parts[3].pose, make_pose(Vec3(0.8, 2.1, 0.36), rz(M_PI))));
  // Lamp: base * (0, 0, 0.81) Rx(90) * (0, 0, 0.1); Rx(90) sends z to -y,
  // Rz(90) sends -y to +x.
  CHECK(parts[4].shape.mesh_path == fs::path(kData + "/meshes/cube.obj").lexically_normal().string());
  CHECK(near(parts[4].shape.scale, Vec3(0.1, 0.2, 0.3), 0));
  CHECK(near(parts[4].shape.mesh.bounds().hi, Vec3(0.05, 0.1, 0.15), 1e-7));
  CHECK(near(parts[4].pose, make_pose(Vec3(1.1, 2, 0.81), rz(M_PI / 2) * rx(M_PI / 2))));

  // The same parts through a scene file.
  const Scene s = sample();
  for (size_t i = 0; i < parts.size(); ++i) {
    CHECK(s.statics[1 + i].name == parts[i].name);
    CHECK(near(s.statics[1 + i].pose, parts[i].pose));
  }
}

TEST_CASE("a URDF mesh that is not found lists every path tried", "[scene_io]") {
  TempDir dir;
  const std::string urdf = dir.write("deep/er/thing.urdf", R"(<robot name="thing"><link name="l"><collision>
    <geometry><mesh filename="package://nopkg/m/x.stl"/></geometry></collision></link></robot>)");
  const std::string msg = error_of([&] { load_static_urdf(urdf, Pose::Identity(), {"/extra"}, "t"); });
  const fs::path d = fs::path(urdf).parent_path();
  CHECK_THAT(msg, Contains(urdf) && Contains("link 'l'") && Contains("package://nopkg/m/x.stl"));
  for (const fs::path& tried : {d / "nopkg/m/x.stl", d / "m/x.stl", d.parent_path() / "nopkg/m/x.stl",
                                d.parent_path().parent_path() / "m/x.stl", fs::path("/extra/nopkg/m/x.stl"),
                                fs::path("/extra/m/x.stl")})
    CHECK_THAT(msg, Contains(tried.string()));

  // In a scene, the message also has the scene's line.
  const std::string scene = "format: objsearch.scene/1\nstatics:\n  - urdf: " + urdf + "\n";
  CHECK_THAT(error_of([&] { scene_from_yaml(scene, "s.yaml"); }),
             Contains("s.yaml:3: statics[0].urdf: ") && Contains(d.string() + "/m/x.stl"));
  CHECK_THROWS_WITH(load_static_urdf(dir.write("bad.urdf", "<robot name='x'><link></robot>"), Pose::Identity(), {}, "b"),
                    Contains("bad.urdf") && Contains("could not parse"));
}

TEST_CASE("resources resolve next to the file first, then on the search paths", "[scene_io]") {
  TempDir dir;
  const std::string a = dir.write("a/m.obj", "x"), b = dir.write("b/m.obj", "x"), pkg = dir.write("b/pkg/sub/n.obj", "x");
  CHECK(resolve_resource("m.obj", (dir.path / "a").string(), {(dir.path / "b").string()}) == a);
  CHECK(resolve_resource("m.obj", (dir.path / "c").string(), {(dir.path / "b").string()}) == b);
  CHECK(resolve_resource(a, "", {}) == a);
  CHECK(resolve_resource("package://pkg/sub/n.obj", (dir.path / "b" / "x" / "y").string(), {}) == pkg);
  std::vector<std::string> tried;
  CHECK(resolve_resource("gone.obj", (dir.path / "a").string(), {"/s"}, &tried).empty());
  CHECK(tried == std::vector<std::string>{(dir.path / "a/gone.obj").string(), "/s/gone.obj"});
}

TEST_CASE("oriented boxes contain and bound", "[scene_io]") {
  const OrientedBox b{make_pose(Vec3(1, 0, 0), rz(M_PI / 2)), Vec3(2, 1, 1)};
  CHECK(b.contains(Vec3(1, 0.9, 0)));       // long side now along y
  CHECK_FALSE(b.contains(Vec3(1.9, 0, 0)));
  CHECK(b.contains(Vec3(1.55, 0, 0), 0.1));  // within the margin
  CHECK(near(b.bounds().lo, Vec3(0.5, -1, -0.5)));
  CHECK(near(b.bounds().hi, Vec3(1.5, 1, 0.5)));
}

TEST_CASE("the example in docs/scene-format.md loads", "[scene_io]") {
  const std::string doc = read(kData + "/../docs/scene-format.md");
  const std::string open = "```yaml\nformat: objsearch.scene/1\n";
  const size_t at = doc.rfind(open);
  REQUIRE(at != std::string::npos);
  const size_t from = at + 8, to = doc.find("```", from);
  const Scene s = scene_from_yaml(doc.substr(from, to - from), kData + "/doc-example.yaml");
  CHECK(s.statics.size() == 7);
  CHECK(s.objects.size() == 2);
  check_same(s, scene_from_yaml(scene_to_yaml(s), "again.yaml"));
}
