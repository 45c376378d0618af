#include "scene/rider_model.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cstddef>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>

#include "singletrack/error.hpp"

namespace singletrack::render {

const char* const kSkinnedLitVs = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 4) in vec4 a_joints;
layout(location = 5) in vec4 a_weights;
uniform mat4 u_bones[32];
uniform mat4 u_view_proj, u_light_vp;
out vec3 v_world, v_normal, v_colour;
out vec2 v_uv;
out vec4 v_light;
void main() {
  mat4 skin = a_weights.x * u_bones[int(a_joints.x)] + a_weights.y * u_bones[int(a_joints.y)] +
              a_weights.z * u_bones[int(a_joints.z)] + a_weights.w * u_bones[int(a_joints.w)];
  vec4 w = skin * vec4(a_position, 1.0);
  v_world = w.xyz;
  v_normal = mat3(skin) * a_normal;
  v_uv = vec2(0.0);
  v_colour = vec3(1.0);
  v_light = u_light_vp * w;
  gl_Position = u_view_proj * w;
})";

const char* const kSkinnedDepthVs = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 4) in vec4 a_joints;
layout(location = 5) in vec4 a_weights;
uniform mat4 u_bones[32];
uniform mat4 u_light_vp;
void main() {
  mat4 skin = a_weights.x * u_bones[int(a_joints.x)] + a_weights.y * u_bones[int(a_joints.y)] +
              a_weights.z * u_bones[int(a_joints.z)] + a_weights.w * u_bones[int(a_joints.w)];
  gl_Position = u_light_vp * skin * vec4(a_position, 1.0);
})";

namespace {
struct SkinnedVertex {
  glm::vec3 position, normal;
  glm::vec4 joints{0}, weights{0};
};
// glTF is y-up: (x, y, z) -> (x, -z, y), as everywhere else.
glm::vec3 z_up(const aiVector3D& v) {
  return {v.x, -v.z, v.y};
}
}  // namespace

RiderSkeleton::RiderSkeleton(const std::filesystem::path& file) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_ValidateDataStructure);
  if (!scene) throw InputError(file.string(), "model", importer.GetErrorString());
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!mesh->HasBones()) continue;
    if (mesh->mNumBones > unsigned(kMaxBones))
      throw InputError(file.string(), "model", "more than 32 bones");
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      index_[mesh->mBones[b]->mName.C_Str()] = int(b);
      aiMatrix4x4 bind = mesh->mBones[b]->mOffsetMatrix;
      bind.Inverse();
      bind_.push_back(z_up(aiVector3D(bind.a4, bind.b4, bind.c4)));
    }
    return;
  }
  throw InputError(file.string(), "model", "no skinned mesh");
}

RiderModel::RiderModel(const std::filesystem::path& file) : RiderSkeleton(file) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_ValidateDataStructure |
                                           aiProcess_LimitBoneWeights);
  if (!scene) throw InputError(file.string(), "model", importer.GetErrorString());
  const aiMesh* mesh = nullptr;
  for (unsigned m = 0; m < scene->mNumMeshes && !mesh; ++m)
    if (scene->mMeshes[m]->HasBones()) mesh = scene->mMeshes[m];
  if (!mesh) throw InputError(file.string(), "model", "no skinned mesh");
  if (mesh->mNumBones > unsigned(kMaxBones))
    throw InputError(file.string(), "model", "more than 32 bones");
  std::vector<SkinnedVertex> v(mesh->mNumVertices);
  std::vector<int> used(mesh->mNumVertices, 0);
  for (unsigned i = 0; i < mesh->mNumVertices; ++i) {
    v[i].position = z_up(mesh->mVertices[i]);
    v[i].normal = mesh->mNormals ? z_up(mesh->mNormals[i]) : glm::vec3(0, 0, 1);
  }
  // (The skeleton's bones, read above, are in the same order as the mesh's.)
  for (unsigned b = 0; b < mesh->mNumBones; ++b) {
    const aiBone* bone = mesh->mBones[b];
    for (unsigned w = 0; w < bone->mNumWeights; ++w) {
      const unsigned id = bone->mWeights[w].mVertexId;
      if (id >= v.size() || used[id] >= 4) continue;
      v[id].joints[used[id]] = float(b);
      v[id].weights[used[id]] = bone->mWeights[w].mWeight;
      ++used[id];
    }
  }
  if (mesh->mMaterialIndex < scene->mNumMaterials) {
    aiColor4D c;
    if (scene->mMaterials[mesh->mMaterialIndex]->Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS)
      colour_ = {c.r, c.g, c.b, c.a};
  }
  std::vector<std::uint32_t> idx;
  for (unsigned f = 0; f < mesh->mNumFaces; ++f)
    if (mesh->mFaces[f].mNumIndices == 3)
      for (int k = 0; k < 3; ++k) idx.push_back(mesh->mFaces[f].mIndices[k]);
  count_ = GLsizei(idx.size());
  glGenVertexArrays(1, &vao_);
  glBindVertexArray(vao_);
  glGenBuffers(1, &vbo_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(v.size() * sizeof(SkinnedVertex)), v.data(),
               GL_STATIC_DRAW);
  glGenBuffers(1, &ibo_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(idx.size() * 4), idx.data(), GL_STATIC_DRAW);
  const auto attrib = [](GLuint i, GLint n, std::size_t offset) {
    glEnableVertexAttribArray(i);
    glVertexAttribPointer(i, n, GL_FLOAT, GL_FALSE, sizeof(SkinnedVertex),
                          reinterpret_cast<const void*>(offset));
  };
  attrib(0, 3, offsetof(SkinnedVertex, position));
  attrib(1, 3, offsetof(SkinnedVertex, normal));
  attrib(4, 4, offsetof(SkinnedVertex, joints));
  attrib(5, 4, offsetof(SkinnedVertex, weights));
  glBindVertexArray(0);
}

RiderModel::~RiderModel() {
  glDeleteBuffers(1, &ibo_);
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
}

int RiderSkeleton::bone(const std::string& name) const {
  const auto it = index_.find(name);
  return it == index_.end() ? -1 : it->second;
}

void RiderModel::draw(Shader& shader, const std::vector<glm::mat4>& world_of_bone) const {
  // Skinning matrix: the bone's world transform after undoing its bind position.
  std::vector<glm::mat4> skin(std::size_t(kMaxBones), glm::mat4(1));
  for (std::size_t b = 0; b < bind_.size() && b < world_of_bone.size(); ++b)
    skin[b] = world_of_bone[b] * glm::translate(glm::mat4(1), -bind_[b]);
  shader.set_array("u_bones", skin);
  shader.set("u_colour", colour_);
  shader.set("u_textured", 0);
  glBindVertexArray(vao_);
  glDrawElements(GL_TRIANGLES, count_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace singletrack::render
