// The rider model (make_models' rider.glb, or an artist's with the same bone names) skinned on
// the GPU: up to four bone weights per vertex (seed 001 sec. 5.2, 7.4.1). The bones are posed
// each frame from the simulation by BikeModel (torso on the rider body, legs and arms by IK).
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <map>
#include <string>
#include <vector>

#include "gl/gl.hpp"
#include "gl/shader.hpp"

namespace singletrack::render {

// The skeleton of a rider model, without the GPU: bone names and bind positions (z up, m).
class RiderSkeleton {
 public:
  static constexpr int kMaxBones = 32;
  // Loads a skinned mesh's bones; throws std::runtime_error naming the file on failure.
  explicit RiderSkeleton(const std::filesystem::path& file);
  // Bone index by name (-1: none), and its bind-pose position.
  int bone(const std::string& name) const;
  glm::vec3 bind_position(int bone) const { return bind_[std::size_t(bone)]; }
  std::size_t bone_count() const { return bind_.size(); }

 protected:
  std::map<std::string, int> index_;
  std::vector<glm::vec3> bind_;
};

class RiderModel : public RiderSkeleton {
 public:
  // Loads and uploads; throws std::runtime_error naming the file on failure.
  explicit RiderModel(const std::filesystem::path& file);
  ~RiderModel();
  RiderModel(const RiderModel&) = delete;
  RiderModel& operator=(const RiderModel&) = delete;
  // Draws with the skinned shader bound; `world_of_bone[b]` is bone b's world transform.
  void draw(Shader& shader, const std::vector<glm::mat4>& world_of_bone) const;
  std::size_t triangles() const { return count_ / 3; }

 private:
  GLuint vao_ = 0, vbo_ = 0, ibo_ = 0;
  GLsizei count_ = 0;
  glm::vec4 colour_{0.8f, 0.1f, 0.1f, 1};
};

// The skinned variants of the lit and depth vertex shaders (same fragment shaders).
extern const char* const kSkinnedLitVs;
extern const char* const kSkinnedDepthVs;

}  // namespace singletrack::render
