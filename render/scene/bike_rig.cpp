#include "scene/bike_rig.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "singletrack/content_paths.hpp"
#include "singletrack/error.hpp"

namespace singletrack::render {

namespace {

// glTF (and assimp's output) is y up: (x, y, z) -> (x, -z, y) in Singletrack's z-up frame.
const glm::mat4 kZUp(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, 1, 0), glm::vec4(0, -1, 0, 0),
                     glm::vec4(0, 0, 0, 1));

glm::mat4 to_glm(const aiMatrix4x4& a) {
  glm::mat4 m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = a[unsigned(r)][unsigned(c)];
  return m;
}

glm::vec3 to_vec(const Vec3d& v) {
  return {v.x, v.y, v.z};
}

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// The rotation part of a transform, at the origin.
glm::mat4 rotation_of(const glm::mat4& m) {
  glm::mat4 r = m;
  r[3] = glm::vec4(0, 0, 0, 1);
  return r;
}

}  // namespace

BikeRig::BikeRig(const std::filesystem::path& file) {
  const std::string name = file.string();
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(name, aiProcess_Triangulate | aiProcess_ValidateDataStructure |
                                  aiProcess_GenSmoothNormals | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode)
    throw InputError(name, "model", std::string("cannot read: ") + importer.GetErrorString());

  std::size_t triangles = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    Mesh mesh;
    for (unsigned i = 0; i < in->mNumVertices; ++i) {
      const aiVector3D& p = in->mVertices[i];
      const aiVector3D n = in->mNormals ? in->mNormals[i] : aiVector3D(0, 1, 0);
      Vertex v;
      v.position = glm::vec3(kZUp * glm::vec4(p.x, p.y, p.z, 1));
      v.normal = glm::vec3(kZUp * glm::vec4(n.x, n.y, n.z, 0));
      v.uv = in->mTextureCoords[0]
                 ? glm::vec2(in->mTextureCoords[0][i].x, in->mTextureCoords[0][i].y)
                 : glm::vec2(0);
      if (!std::isfinite(v.position.x + v.position.y + v.position.z + v.normal.x + v.normal.y +
                         v.normal.z))
        throw InputError(name, "mesh " + std::string(in->mName.C_Str()),
                         "vertex " + std::to_string(i) + " is not finite");
      mesh.data.vertices.push_back(v);
    }
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      if (in->mFaces[f].mNumIndices != 3) continue;  // points and lines: nothing to draw
      for (int k = 0; k < 3; ++k) {
        const unsigned idx = in->mFaces[f].mIndices[k];
        if (idx >= in->mNumVertices)
          throw InputError(name, "mesh " + std::string(in->mName.C_Str()),
                           "face " + std::to_string(f) + " indexes past the vertices");
        mesh.data.indices.push_back(idx);
      }
    }
    triangles += mesh.data.indices.size() / 3;
    if (triangles > kMaxTriangles)
      throw InputError(name, "model", "more than " + std::to_string(kMaxTriangles) + " triangles");
    if (in->mMaterialIndex < scene->mNumMaterials) {
      aiColor4D c;
      const aiMaterial* material = scene->mMaterials[in->mMaterialIndex];
      if (material->Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS ||
          material->Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
        mesh.colour = {c.r, c.g, c.b, 1};
    }
    meshes_.push_back(std::move(mesh));
  }

  // The node tree, parents before children, in the z-up frame.
  const std::function<void(const aiNode*, int, int)> walk = [&](const aiNode* node, int parent,
                                                                int depth) {
    if (parts_.size() >= kMaxParts)
      throw InputError(name, "model", "more than " + std::to_string(kMaxParts) + " nodes");
    if (depth > 64) throw InputError(name, "model", "nodes nested deeper than 64");
    Part part;
    part.name = node->mName.C_Str();
    part.parent = parent;
    part.local = kZUp * to_glm(node->mTransformation) * glm::inverse(kZUp);
    if (!finite(part.local)) throw InputError(name, "node " + part.name, "transform is not finite");
    for (unsigned k = 0; k < node->mNumMeshes; ++k)
      if (node->mMeshes[k] < meshes_.size()) part.meshes.push_back(int(node->mMeshes[k]));
    const int index = int(parts_.size());
    parts_.push_back(std::move(part));
    bind_model_.push_back(parent >= 0 ? bind_model_[std::size_t(parent)] * parts_.back().local
                                      : parts_.back().local);
    for (unsigned c = 0; c < node->mNumChildren; ++c) walk(node->mChildren[c], index, depth + 1);
  };
  walk(scene->mRootNode, -1, 0);

  const auto need = [&](const char* n) {
    const int i = part(n);
    if (i < 0) throw InputError(name, std::string("node ") + n, "missing: a bike model needs it");
    return i;
  };
  frame_ = need("frame");
  fork_ = need("fork");
  front_ = need("front_wheel");
  rear_ = need("rear_wheel");
  seat_ = need("seat");
  grip_l_ = need("grip_l");
  grip_r_ = need("grip_r");
  swingarm_ = part("swingarm");
  crank_ = part("crank");
  foot_l_ = part("pedal_l") >= 0 ? part("pedal_l") : part("footpeg_l");
  foot_r_ = part("pedal_r") >= 0 ? part("pedal_r") : part("footpeg_r");
  if (foot_l_ < 0 || foot_r_ < 0)
    throw InputError(name, "node pedal_l",
                     "missing: a bike model needs pedal_l and pedal_r or "
                     "footpeg_l and footpeg_r");
}

int BikeRig::part(const std::string& n) const {
  for (std::size_t i = 0; i < parts_.size(); ++i)
    if (parts_[i].name == n) return int(i);
  return -1;
}

std::vector<glm::mat4> BikeRig::pose(const BodyPose& pose) const {
  // Model space to world: the frame body's pose, less its centre of mass in the body frame.
  const glm::mat4 model_to_world =
      pose_matrix(pose.frame) * glm::translate(glm::mat4(1), -to_vec(pose.frame_com));
  const glm::mat4 world_to_model = glm::inverse(model_to_world);
  const std::size_t wheels = pose.wheels.size();
  const auto hub = [&](int w) {
    return wheels >= 2 ? to_vec(pose.wheels[std::size_t(w)].hub) : glm::vec3(0);
  };
  const auto spin = [&](int w) {
    return wheels >= 2 ? float(pose.wheels[std::size_t(w)].spin_angle_rad) : 0.0f;
  };
  const float crank = float(pose.crank_angle_rad);
  const glm::vec3 y(0, 1, 0), z(0, 0, 1);
  std::vector<glm::mat4> out(parts_.size());
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    const Part& p = parts_[i];
    const int self = int(i);
    const glm::mat4 parent = p.parent >= 0 ? out[std::size_t(p.parent)] : model_to_world;
    glm::mat4 local = p.local;
    if (self == fork_) {
      // Steer + = right: a turn clockwise seen from above the steering axis.
      local = local * glm::rotate(glm::mat4(1), -float(pose.steer_rad), z);
    } else if (self == swingarm_) {
      const glm::vec3 h =
          glm::vec3(glm::inverse(bind_model_[i]) * world_to_model * glm::vec4(hub(1), 1));
      local = local * glm::rotate(glm::mat4(1), std::atan2(-h.z, h.x), y);
    } else if (self == crank_) {
      local = local * glm::rotate(glm::mat4(1), crank, y);
    } else if (p.parent >= 0 && p.parent == crank_) {
      local = local * glm::rotate(glm::mat4(1), -crank, y);  // the pedals stay level
    }
    if (self == front_ || self == rear_) {
      // At the simulation's hub, turned with its parent (the fork steers), spinning forwards.
      const int w = self == front_ ? 0 : 1;
      out[i] = glm::translate(glm::mat4(1), hub(w)) * rotation_of(parent * local) *
               glm::rotate(glm::mat4(1), spin(w), y);
    } else {
      out[i] = parent * local;
    }
  }
  return out;
}

BikeRig::RiderTargets BikeRig::rider_targets(const std::vector<glm::mat4>& posed) const {
  const auto at = [&](int i) { return glm::vec3(posed[std::size_t(i)][3]); };
  return {at(seat_), at(foot_l_), at(foot_r_), at(grip_l_), at(grip_r_)};
}

glm::mat4 pose_matrix(const RigidPose& p) {
  const glm::quat q(float(p.qw), float(p.qx), float(p.qy), float(p.qz));
  return glm::translate(glm::mat4(1), glm::vec3(p.position.x, p.position.y, p.position.z)) *
         glm::mat4_cast(q);
}

std::optional<std::filesystem::path> find_bike_model(const std::string& vehicle) {
  const std::string stem = std::filesystem::path(vehicle).stem().string();
  const std::string fallback =
      stem.find("motocross") != std::string::npos ? "motocross" : "bicycle";
  // The search path's order first (an artist's model in SINGLETRACK_CONTENT_PATH or content/
  // before the build's generated one), then the format.
  for (const std::string& n : {stem, fallback})
    for (const auto& root : content_search_path())
      for (const char* ext : {".glb", ".gltf", ".fbx"}) {
        std::error_code ec;
        const auto p = root / "models" / (n + ext);
        if (std::filesystem::exists(p, ec)) return p;
      }
  return std::nullopt;
}

}  // namespace singletrack::render
