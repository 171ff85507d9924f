#pragma once
// A scene: what perception reads. Static world, containers, movable
// objects, the target's shape, the camera, the cell model and the prior.
// Field-by-field meaning and the YAML form: docs/scene-format.md.
#include <string>
#include <vector>

#include "objsearch/geometry/shape.hpp"

namespace objsearch::geometry {

/// An oriented box: `pose` puts its centre and axes, `size` its full extents.
struct OrientedBox {
  Pose pose = Pose::Identity();
  Vec3 size = Vec3::Zero();
  bool contains(const Vec3& p, double margin = 0.0) const;
  Aabb bounds() const;
  /// Corner k (0..7) in world coordinates: bit 0, 1, 2 of k pick +x, +y, +z.
  Vec3 corner(int k) const;
};

/// Fixed geometry: walls, floor, furniture (one part per link geometry when
/// it came from a URDF).
struct StaticPart {
  std::string name;
  Shape shape;
  Pose pose = Pose::Identity();
};

/// A rectangle the target can rest on: `pose` is its centre with z along the
/// surface normal, `size` its x and y extents.
struct SupportSurface {
  Pose pose = Pose::Identity();
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
};

struct Container {
  std::string id;
  /// Where the target may lie inside it (voxel cells fill these boxes).
  std::vector<OrientedBox> regions;
  /// Where the target may rest (pose cells sample these).
  std::vector<SupportSurface> surfaces;
  /// Prior density multiplier of its cells (weight = prior x volume or area).
  double prior = 1.0;
  /// At most this many key-places see and reach it (0: the builder's
  /// KeyplaceOptions::max_per_container). More than one lets a robot reach a
  /// deep or wide container from two sides.
  int keyplaces = 0;
};

struct MovableObject {
  std::string id;
  Shape shape;
  Pose pose = Pose::Identity();
  std::string container;  ///< id of the container it stands in
  /// Hidden from the robot at the start (Dogar et al. Sec. 9): not in the
  /// problem a build makes until revealed (ProblemBuilder::set_revealed).
  /// It must fit in the target's bounding box (validate_scene).
  bool hidden = false;
};

/// A known object found elsewhere than the scene had it, or not there at
/// all (docs/execution.md, "Moved and missing objects"): what a robot's
/// camera corrects, for ProblemBuilder::set_corrections.
struct ObjectCorrection {
  std::string id;        ///< a known object of the scene
  bool missing = false;  ///< not there: it leaves the scene
  Pose pose = Pose::Identity();  ///< moved: where it is (ignored when missing)
  std::string container;  ///< moved: the container it is in now; "": the one it had
};

/// A camera on the robot. At a container key-place it aims at the
/// container's centre; at a viewpoint key-place it turns a full circle
/// (every yaw), keeping its tilt.
struct Camera {
  double horizontal_fov = 1.0472;  ///< radians (60 deg)
  double vertical_fov = 0.7854;    ///< radians (45 deg)
  double min_range = 0.1;          ///< metres
  double max_range = 4.0;          ///< metres
  double height = 1.2;             ///< lens height above the floor, metres
  double tilt = 0.35;              ///< downward tilt at viewpoints, radians
};

struct CellModel {
  enum class Kind { Voxels, Poses };
  Kind kind = Kind::Voxels;
  double voxel_size = 0.02;   ///< Voxels: edge length, metres
  double xy_step = 0.02;      ///< Poses: grid step on each support surface
  int yaw_steps = 8;          ///< Poses: yaw samples over [0, pi) or [0, 2 pi)
  int samples_per_edge = 3;   ///< Poses: target surface sample density
};

/// Voxels of the open space (outside containers) that viewpoints reveal.
struct OpenSpace {
  std::vector<OrientedBox> regions;
  double voxel_size = 0.1;
  double prior = 0.01;  ///< density multiplier of open-space cells
  /// A viewpoint is kept only if it sees at least this share of the open
  /// voxels anew (docs/perception.md, "How many viewpoints"); 0: a full cover.
  double viewpoint_min_gain = 0.01;
};

/// Dogar Section 8: prior density near a named object,
/// multiplied by 1 + amplitude * exp(-d^2 / (2 sigma^2)).
struct PriorBump {
  std::string object;
  double sigma = 0.1;
  double amplitude = 1.0;
};

/// Where the robot may stand.
struct Floor {
  /// The free floor is the union of these boxes (their x-y extents) minus
  /// the footprint of every static part below `robot_height`.
  std::vector<OrientedBox> areas;
  double robot_radius = 0.3;
  double robot_height = 1.5;
};

/// Where picked objects may be put down (Dogar Sec. 7's fixed placement:
/// a counter, another shelf): `pose` is the rectangle's centre with z along
/// its normal (upright), `size` its x and y extents. No cell is made on it;
/// docs/execution.md, "Placement", says how objects are laid out on it.
struct PlacementSurface {
  std::string id;
  Pose pose = Pose::Identity();
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
};

/// Which robot searches the scene (docs/scene-format.md).
struct RobotSpec {
  enum class Kind { Default, Simple, Urdf, File };
  Kind kind = Kind::Default;  ///< our mobile manipulator, Dogar's simple manipulator, a URDF, or a robot file
  std::string urdf;           ///< Urdf: the file; File: the robot file (resolved when read from a scene file)
  std::string base_link, tool_frame, camera_link;  ///< Urdf: its arm chain ("" : the model's rule)
};

struct Scene {
  std::string name;
  std::string source;  ///< file it was read from, for messages
  /// Every file read to make it, resolved: the scene file, the URDFs its
  /// statics come from, every mesh (a cache keyed on their bytes is exact).
  std::vector<std::string> files;
  std::vector<StaticPart> statics;
  std::vector<Container> containers;
  std::vector<MovableObject> objects;
  std::vector<PlacementSurface> placement_surfaces;  ///< optional; empty: none named
  Shape target = Shape::box(Vec3(0.05, 0.05, 0.1));
  Camera camera;
  CellModel cells;
  OpenSpace open_space;
  std::vector<PriorBump> prior_bumps;
  Floor floor;
  /// Robot start on the floor: x, y, yaw.
  Eigen::Vector3d start = Eigen::Vector3d::Zero();
  RobotSpec robot;

  int container_index(const std::string& id) const;  ///< -1 when absent
  int object_index(const std::string& id) const;     ///< -1 when absent
};

/// Limits validate_scene holds a scene to, so that a typo in a step fails
/// at once with the number instead of exhausting memory.
constexpr double kMaxCells = 50e6;  ///< container cells, and open-space voxels (Merom1: 1.75 million)
constexpr int kMaxSamplesPerEdge = 64;

/// Checks references and values (ids unique, objects name containers,
/// positive sizes, names valid UTF-8, the cell counts within kMaxCells,
/// ...); throws objsearch::Error naming the field.
void validate_scene(const Scene& scene);

}  // namespace objsearch::geometry
