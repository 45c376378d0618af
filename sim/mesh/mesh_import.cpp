#include "singletrack/mesh_import.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <system_error>

#include "singletrack/number_format.hpp"
#include "singletrack/error.hpp"
#include "singletrack/limits.hpp"

namespace singletrack {

namespace fs = std::filesystem;

Transform identity_transform() {
  return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
}

Transform multiply(const Transform& a, const Transform& b) {
  Transform m{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[std::size_t(4 * r + k)] * b[std::size_t(4 * k + c)];
      m[std::size_t(4 * r + c)] = s;
    }
  return m;
}

std::array<double, 3> apply(const Transform& m, const float* p) {
  std::array<double, 3> out{};
  for (std::size_t r = 0; r < 3; ++r)
    out[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
  return out;
}

std::size_t ImportedScene::triangle_count() const {
  std::size_t n = 0;
  for (const MeshInstance& i : instances) n += meshes[i.mesh].triangle_count();
  return n;
}

namespace {

Transform from_assimp(const aiMatrix4x4& a) {
  return {a.a1, a.a2, a.a3, a.a4, a.b1, a.b2, a.b3, a.b4,
          a.c1, a.c2, a.c3, a.c4, a.d1, a.d2, a.d3, a.d4};
}

// The axis the file calls up, when asked to find out.
UpAxis detect_up(const aiScene& scene, const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".gltf" || ext == ".glb") return UpAxis::y;  // glTF 2.0 spec, sec. 3.4: +Y up
  int axis = -1;
  if (scene.mMetaData && scene.mMetaData->Get("UpAxis", axis))
    return axis == 1 ? UpAxis::y : UpAxis::z;
  return UpAxis::z;
}

}  // namespace

ImportedScene import_mesh_file(const fs::path& path, UpAxis up, const std::string& context_file,
                               const std::string& key) {
  const std::string name = path.filename().string();
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw InputError(context_file, key, path.string() + ": no such mesh file");
  const auto bytes = fs::file_size(path, ec);
  if (ec) throw InputError(context_file, key, path.string() + ": cannot read: " + ec.message());
  if (bytes > limits::kMaxMeshFileBytes)
    throw InputError(context_file, key,
                     name + " is " + std::to_string(bytes) + " bytes, over the limit of " +
                         std::to_string(limits::kMaxMeshFileBytes));

  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_FBX_CONVERT_TO_M, true);  // FBX is often in centimetres
  // Points and lines are not surfaces: drop them rather than guess.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_ValidateDataStructure |
                                           aiProcess_SortByPType | aiProcess_FindDegenerates);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw InputError(context_file, key,
                     name + ": cannot import: " + std::string(importer.GetErrorString()));

  ImportedScene out;
  out.up = up == UpAxis::file ? detect_up(*scene, path) : up;
  std::size_t total_triangles = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh& am = *scene->mMeshes[m];
    ImportedMesh mesh;
    mesh.name = am.mName.C_Str();
    if (am.mMaterialIndex < scene->mNumMaterials) {
      aiString mat_name;
      if (scene->mMaterials[am.mMaterialIndex]->Get(AI_MATKEY_NAME, mat_name) == AI_SUCCESS)
        mesh.material = mat_name.C_Str();
    }
    mesh.vertices.reserve(std::size_t(am.mNumVertices) * 3);
    for (unsigned v = 0; v < am.mNumVertices; ++v) {
      const aiVector3D& p = am.mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) ||
          std::fabs(p.x) > limits::kMaxMeshCoordinateM ||
          std::fabs(p.y) > limits::kMaxMeshCoordinateM ||
          std::fabs(p.z) > limits::kMaxMeshCoordinateM)
        throw InputError(context_file, key,
                         name + ": mesh '" + mesh.name + "' vertex " + std::to_string(v) +
                             " is not finite or beyond " +
                             io::format_double(limits::kMaxMeshCoordinateM) + " m");
      mesh.vertices.insert(mesh.vertices.end(), {p.x, p.y, p.z});
    }
    for (unsigned f = 0; f < am.mNumFaces; ++f) {
      const aiFace& face = am.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points/lines left after sorting
      for (unsigned k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= am.mNumVertices)
          throw InputError(context_file, key,
                           name + ": mesh '" + mesh.name + "' face " + std::to_string(f) +
                               " indexes vertex " + std::to_string(face.mIndices[k]) + " of " +
                               std::to_string(am.mNumVertices));
        mesh.indices.push_back(face.mIndices[k]);
      }
    }
    total_triangles += mesh.triangle_count();
    if (total_triangles > limits::kMaxMeshTriangles)
      throw InputError(
          context_file, key,
          name + ": more than " + std::to_string(limits::kMaxMeshTriangles) + " triangles");
    out.meshes.push_back(std::move(mesh));
  }

  // y-up files turn +y into +z: C (x, y, z) = (x, -z, y), a proper rotation, exact in floats.
  // Meshes and node transforms both go over, world = (C M C^-1)(C v), so each mesh's own frame
  // is z-up too (an obstacle mesh is written and placed in that frame).
  Transform root = identity_transform(), root_inverse = identity_transform();
  if (out.up == UpAxis::y) {
    root = {1, 0, 0, 0, 0, 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1};
    root_inverse = {1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1};
    for (ImportedMesh& mesh : out.meshes)
      for (std::size_t v = 0; v + 2 < mesh.vertices.size(); v += 3) {
        const float y = mesh.vertices[v + 1], z = mesh.vertices[v + 2];
        mesh.vertices[v + 1] = -z;
        mesh.vertices[v + 2] = y;
      }
  }

  // Walk the node tree without recursion, with a depth limit (a hostile file could nest deeply).
  struct Pending {
    const aiNode* node;
    Transform parent;
    int depth;
  };
  std::vector<Pending> stack{{scene->mRootNode, root, 0}};
  std::size_t instanced_triangles = 0;
  while (!stack.empty()) {
    const Pending p = stack.back();
    stack.pop_back();
    if (p.depth > limits::kMaxMeshNodeDepth)
      throw InputError(
          context_file, key,
          name + ": node tree deeper than " + std::to_string(limits::kMaxMeshNodeDepth));
    const Transform to_world = multiply(p.parent, from_assimp(p.node->mTransformation));
    for (double v : to_world)
      if (!std::isfinite(v))
        throw InputError(
            context_file, key,
            name + ": node '" + p.node->mName.C_Str() + "' has a non-finite transform");
    for (unsigned i = 0; i < p.node->mNumMeshes; ++i) {
      const unsigned m = p.node->mMeshes[i];
      if (m >= out.meshes.size())
        throw InputError(
            context_file, key,
            name + ": node '" + p.node->mName.C_Str() + "' names mesh " + std::to_string(m));
      instanced_triangles += out.meshes[m].triangle_count();
      if (instanced_triangles > limits::kMaxMeshTriangles)
        throw InputError(context_file, key,
                         name + ": more than " + std::to_string(limits::kMaxMeshTriangles) +
                             " triangles once nodes are instanced");
      out.instances.push_back({p.node->mName.C_Str(), m, multiply(to_world, root_inverse)});
    }
    for (unsigned c = p.node->mNumChildren; c-- > 0;)
      stack.push_back({p.node->mChildren[c], to_world, p.depth + 1});
  }
  if (out.triangle_count() == 0)
    throw InputError(context_file, key, name + ": the file holds no triangles");
  return out;
}

}  // namespace singletrack
