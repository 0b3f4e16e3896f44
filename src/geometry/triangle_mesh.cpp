// geometry/triangle_mesh: reading a user's mesh file through assimp, and its
// placement into the body frame (see the header). The checks are in
// mesh_check.cpp. The one file that includes assimp.
#include "geometry/triangle_mesh.hpp"

#include <algorithm>
#include <cctype>
#include <cfenv>
#include <filesystem>
#include <fstream>
#include <Eigen/Geometry>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "core/error.hpp"
#include "geometry/mesh_topology.hpp"

namespace tumble::geometry {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw InputError(path + ": " + what); }

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

// Every triangle of every mesh the scene's node tree places, in file
// coordinates (STL and OBJ scenes have identity node transforms, but a
// future format may not). Points and lines are skipped.
void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             std::vector<Eigen::Vector3d>& corners) {
  const aiMatrix4x4 to_file = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (int k = 0; k < 3; ++k) {
        const aiVector3D v = to_file * mesh.mVertices[face.mIndices[k]];
        corners.emplace_back(v.x, v.y, v.z);
      }
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], to_file, corners);
}

}  // namespace

TriangleMesh read_mesh_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) fail(path, "no such mesh file");
  if (!fs::is_regular_file(st)) fail(path, "not a regular file (a mesh file was expected)");
  if (!std::ifstream(path, std::ios::binary)) fail(path, "cannot be opened for reading");
  if (fs::file_size(path, ec) == 0) fail(path, "the mesh file is empty");
  const std::string ext = lower_extension(path);
  // assimp reads many more formats; these are the ones tumble tests.
  if (ext != ".stl" && ext != ".obj")
    fail(path, "unknown mesh format '" + ext + "': tumble reads STL (ASCII or binary, .stl) and OBJ (.obj)");

  Assimp::Importer importer;
  // Triangulate splits polygons (OBJ faces). JoinIdenticalVertices merges
  // only vertices whose every attribute agrees; an STL's per-facet normals
  // keep its corners apart, hence the merge by position below. No step that
  // fixes normals or winding: orientation is judged by check_mesh and made
  // irrelevant by the winding-number sign of make_mesh_solid.
  // assimp's own arithmetic may divide 0 by 0 (JoinIdenticalVertices on an
  // empty mesh does): harmless inside it, but a trapping caller (the test
  // main enables FE_INVALID) would die. Traps are held off for the call and
  // the caller's floating-point environment restored after.
  std::fenv_t caller_fp;
  std::feholdexcept(&caller_fp);
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
  std::fesetenv(&caller_fp);
  if (!scene || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) || !scene->mRootNode)
    fail(path, "not a readable " + std::string(ext == ".stl" ? "STL" : "OBJ") + " file (assimp: " +
                   importer.GetErrorString() + ")");

  std::vector<Eigen::Vector3d> corners;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), corners);
  if (corners.empty()) fail(path, "the file holds no triangles");
  for (std::size_t k = 0; k < corners.size(); ++k)
    if (!corners[k].allFinite())
      fail(path, "triangle " + std::to_string(k / 3) + " has a corner with a non-finite coordinate");

  // Exact-position merge, vertices numbered in order of first use.
  const std::vector<int> id = detail::position_ids(corners);
  std::vector<int> number(corners.size(), -1);
  TriangleMesh mesh;
  mesh.triangles.resize(corners.size() / 3);
  for (std::size_t k = 0; k < corners.size(); ++k) {
    int& n = number[id[k]];
    if (n < 0) {
      n = static_cast<int>(mesh.vertices.size());
      mesh.vertices.push_back(corners[k]);
    }
    mesh.triangles[k / 3][k % 3] = n;
  }
  return mesh;
}

TriangleMesh placed(const TriangleMesh& mesh, const MeshPlacement& placement) {
  constexpr double deg = 3.14159265358979323846 / 180.0;
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(placement.rotation_deg.z() * deg, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(placement.rotation_deg.y() * deg, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(placement.rotation_deg.x() * deg, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  TriangleMesh out = mesh;
  for (auto& v : out.vertices) v = r * (placement.scale * v) + placement.translation;
  return out;
}

}  // namespace tumble::geometry
