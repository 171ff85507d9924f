#pragma once
// Scene files: YAML read and written with yaml-cpp (docs/scene-format.md).
// Meshes are read with assimp (OBJ, STL, PLY, DAE, glTF, ...), static
// furniture URDFs with urdfdom. Errors name the file, line and field, and
// what was expected; a missing mesh names every path tried.
#include <functional>
#include <string>
#include <vector>

#include "objsearch/geometry/scene.hpp"

namespace objsearch::geometry {

struct SceneLoadOptions {
  /// Extra folders for relative mesh paths and `package://` URIs (after the
  /// scene file's own folder).
  std::vector<std::string> search_paths;
};

Scene load_scene(const std::string& path, const SceneLoadOptions& options = {});
Scene scene_from_yaml(const std::string& text, const std::string& source_name,
                      const SceneLoadOptions& options = {});
/// Objects as a scene file's `objects` entries (a YAML list; JSON is YAML),
/// read with the same rules and messages (`source_name` before the line):
/// what a robot saw, for ProblemBuilder::set_revealed. Not validated
/// against a scene (set_revealed does that).
std::vector<MovableObject> objects_from_yaml(const std::string& text, const std::string& source_name,
                                             const SceneLoadOptions& options = {});
/// Corrections of known objects (a YAML or JSON list): `{id, pose,
/// container?}` for an object found elsewhere (the pose as a scene file's;
/// a quaternion must be unit, to 1e-6: a robot's estimate that is not is a
/// bug, not a rounding) or `{id, missing: true}` for one not there. Messages
/// as objects_from_yaml's. Checked against a scene by set_corrections.
std::vector<ObjectCorrection> corrections_from_yaml(const std::string& text, const std::string& source_name);
/// Writes atomically (temporary file, then rename). Mesh shapes are written
/// by path, URDF parts as the parts they expanded to.
void save_scene(const Scene& scene, const std::string& path);
std::string scene_to_yaml(const Scene& scene);

/// Reads a mesh file with assimp, triangulated, vertices scaled.
TriangleMesh load_mesh(const std::string& path, const Vec3& scale = Vec3::Ones());

/// Reads a URDF with urdfdom and returns one static part per collision
/// geometry (visual when a link has none), posed in the world with the
/// joints at zero. `package://pkg/...` and relative URIs are resolved
/// against the URDF's folder and then `search_paths`.
std::vector<StaticPart> load_static_urdf(const std::string& path, const Pose& pose,
                                         const std::vector<std::string>& search_paths,
                                         const std::string& name_prefix);

/// Finds a resource named in a scene or URDF: an absolute path, a path
/// relative to `base_dir` and then to each of `search_paths`, or a
/// `package://pkg/rest` URI (tried as `<dir>/pkg/rest` and `<dir>/rest` for dir in
/// `base_dir`, its parents up to 3 levels, then `search_paths`). Returns the
/// absolute path of the first existing file; otherwise returns "" and, when
/// `tried` is given, fills it with every path tried, in order.
std::string resolve_resource(const std::string& uri, const std::string& base_dir,
                             const std::vector<std::string>& search_paths,
                             std::vector<std::string>* tried = nullptr);

/// validate_scene with a locator: `where(field)` gives the text put before a
/// field path in a message ("scene.yaml:12"), so the YAML loader can name
/// the line a bad value came from. validate_scene(scene) uses scene.source.
void validate_scene(const Scene& scene, const std::function<std::string(const std::string& field)>& where);

}  // namespace objsearch::geometry
