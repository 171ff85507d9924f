// Mesh files through assimp: every mesh of every node, in the file's root
// frame, as one triangle soup.
#include <filesystem>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "objsearch/error.hpp"
#include "objsearch/geometry/scene_io.hpp"

namespace objsearch::geometry {

namespace {

Eigen::Matrix4d to_eigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3, m.d4;
  return out;
}

// Node transforms may hold scale (COLLADA units, glTF scale), so this is an
// affine map, not a Pose.
void collect(const aiScene& scene, const aiNode& node, const Eigen::Matrix4d& parent, const Vec3& scale,
             TriangleMesh& out) {
  const Eigen::Matrix4d world = parent * to_eigen(node.mTransformation);
  Eigen::Affine3d map(world);
  map = Eigen::Scaling(scale) * map;
  // A mirroring map turns counter-clockwise triangles clockwise: swap back.
  const bool mirrored = map.linear().determinant() < 0;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      out.vertices.push_back(map * Vec3(p.x, p.y, p.z));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines survive triangulation
      const int a = base + static_cast<int>(face.mIndices[0]);
      const int b = base + static_cast<int>(face.mIndices[1]);
      const int c = base + static_cast<int>(face.mIndices[2]);
      out.triangles.push_back(mirrored ? std::array<int, 3>{a, c, b} : std::array<int, 3>{a, b, c});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], world, scale, out);
}

}  // namespace

TriangleMesh load_mesh(const std::string& path, const Vec3& scale) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path + ": mesh file not found");
  Assimp::Importer importer;
  // Robot meshes (URDF) are Z-up whatever the COLLADA header says; take the
  // coordinates as written, like the ROS tools do.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw Error(path + ": assimp could not read the mesh: " + importer.GetErrorString());
  TriangleMesh out;
  collect(*scene, *scene->mRootNode, Eigen::Matrix4d::Identity(), scale, out);
  if (out.triangles.empty()) throw Error(path + ": the mesh has no triangles");
  return out;
}

}  // namespace objsearch::geometry
