// The generated models (make_models, <build>/content/models/) load through assimp: the rider
// with his skeleton, every vertex skinned by at most four weights summing to 1; the bikes with
// their named parts, wheels the size the vehicle files say.
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <map>
#include <set>

#include "singletrack/content_paths.hpp"

namespace singletrack {
namespace {

const aiScene* load(Assimp::Importer& importer, const std::string& name) {
  const auto path = find_content("models/" + name);
  EXPECT_TRUE(path) << name;
  if (!path) return nullptr;
  return importer.ReadFile(path->string(), aiProcess_Triangulate | aiProcess_ValidateDataStructure |
                                               aiProcess_LimitBoneWeights);
}

TEST(Models, TheRiderHasHisSkeletonAndCleanSkinWeights) {
  Assimp::Importer importer;
  const aiScene* scene = load(importer, "rider.glb");
  ASSERT_TRUE(scene) << importer.GetErrorString();
  std::set<std::string> bones;
  std::size_t vertices = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (!mesh->HasBones()) continue;
    std::vector<double> sum(mesh->mNumVertices, 0.0);
    std::vector<int> count(mesh->mNumVertices, 0);
    for (unsigned b = 0; b < mesh->mNumBones; ++b) {
      const aiBone* bone = mesh->mBones[b];
      bones.insert(bone->mName.C_Str());
      for (unsigned w = 0; w < bone->mNumWeights; ++w) {
        if (bone->mWeights[w].mWeight <= 0) continue;
        sum[bone->mWeights[w].mVertexId] += bone->mWeights[w].mWeight;
        ++count[bone->mWeights[w].mVertexId];
      }
    }
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      ASSERT_NEAR(sum[v], 1.0, 1e-4) << "vertex " << v;
      ASSERT_LE(count[v], 4) << "vertex " << v;
      ASSERT_GE(count[v], 1) << "vertex " << v;
    }
    vertices += mesh->mNumVertices;
  }
  EXPECT_GT(vertices, 500u);
  for (const char* b : {"pelvis", "spine", "chest", "head", "thigh_l", "shin_l", "foot_l",
                        "thigh_r", "shin_r", "upper_arm_l", "forearm_l", "hand_r"})
    EXPECT_TRUE(bones.count(b)) << b;
  // The skeleton's nodes: the shin hangs below the thigh by the thigh's length.
  const aiNode* thigh = scene->mRootNode->FindNode("thigh_l");
  const aiNode* shin = scene->mRootNode->FindNode("shin_l");
  ASSERT_TRUE(thigh && shin);
  EXPECT_EQ(shin->mParent, thigh);
  const aiVector3D t =
      aiVector3D(shin->mTransformation.a4, shin->mTransformation.b4, shin->mTransformation.c4);
  EXPECT_NEAR(t.Length(), 0.45, 1e-4);  // content/generators/models.toml: hip 0.95, knee 0.5
}

TEST(Models, TheBikesHaveTheirPartsAndWheelSizes) {
  for (const auto& [name, radius] : std::vector<std::pair<std::string, double>>{
           {"bicycle.glb", 0.335}, {"motocross.glb", 0.36}}) {
    Assimp::Importer importer;
    const aiScene* scene = load(importer, name);
    ASSERT_TRUE(scene) << importer.GetErrorString();
    for (const char* part :
         {"frame", "seat", "fork", "front_wheel", "rear_wheel", "grip_l", "grip_r"})
      EXPECT_TRUE(scene->mRootNode->FindNode(part)) << name << " " << part;
    // The front wheel's tyre spans its diameter in its own frame.
    const aiNode* wheel = scene->mRootNode->FindNode("front_wheel");
    ASSERT_TRUE(wheel && wheel->mNumMeshes > 0);
    float lo = 1e9f, hi = -1e9f;
    for (unsigned k = 0; k < wheel->mNumMeshes; ++k) {
      const aiMesh* m = scene->mMeshes[wheel->mMeshes[k]];
      for (unsigned v = 0; v < m->mNumVertices; ++v)
        lo = std::min(lo, m->mVertices[v].x), hi = std::max(hi, m->mVertices[v].x);
    }
    EXPECT_NEAR(0.5 * (hi - lo), radius, 0.005) << name;
  }
}

}  // namespace
}  // namespace singletrack
