// The bike and its rider, built from simple procedural parts and posed every frame from the
// simulation's BodyPose: wheels spin at their spin angle, the fork and bars turn with the steer
// angle, the hubs sit where the suspension puts them, the cranks turn with the crank angle, and
// the rider's legs reach the pedals by two-bone IK, hands on the bars, torso on the rider body.
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "gl/mesh.hpp"
#include "gl/shader.hpp"
#include "scene/track_scene.hpp"
#include "singletrack/body.hpp"

namespace singletrack::render {

// Two-bone IK in a plane: the knee (or elbow) for a hip at `root` reaching `target` with bone
// lengths a and b, bending towards `bend` (a direction). Unreachable targets stretch the limb
// straight towards them.
glm::vec3 two_bone_joint(glm::vec3 root, glm::vec3 target, float a, float b, glm::vec3 bend);

class RiderSkeleton;

// The rider's bones posed for `pose`: world transform per bone (bind orientation turned onto the
// posed segment), the legs by two-bone IK onto the pedals with the skeleton's own bone lengths,
// the hands on the grips, the torso on the rider body leant towards the bars.
std::vector<glm::mat4> rider_bones(const RiderSkeleton& skeleton, const BodyPose& pose);

class BikeModel {
 public:
  // With a rider model the rider is drawn skinned (by the renderer, from rider_bones()); without
  // one, from procedural parts.
  explicit BikeModel(bool motocross, const RiderSkeleton* rider = nullptr);
  const RiderSkeleton* rider_skeleton() const { return rider_model_; }
  // The rider model's bones posed for `pose`: world transform per bone (bind orientation turned
  // onto the posed segment), the legs by two-bone IK onto the pedals with the model's own bone
  // lengths, the hands on the grips.
  std::vector<glm::mat4> rider_bones(const BodyPose& pose) const {
    return render::rider_bones(*rider_model_, pose);
  }
  // Draws the body at `pose`; `lit` false draws depth only.
  void draw(Shader& shader, const BodyPose& pose, DrawStats& stats) const;
  // Where the pedals are for a pose (world), for the IK tests.
  static void pedal_positions(const BodyPose& pose, glm::vec3& left, glm::vec3& right);
  // Where the feet end up after IK (world).
  static void foot_positions(const BodyPose& pose, glm::vec3& left, glm::vec3& right);

 private:
  void part(Shader& shader, const GpuMesh& mesh, const glm::mat4& m, const glm::vec4& colour,
            DrawStats& stats) const;
  void limb(Shader& shader, glm::vec3 a, glm::vec3 b, float radius, const glm::vec4& colour,
            DrawStats& stats) const;
  bool motocross_;
  const RiderSkeleton* rider_model_ = nullptr;
  std::unique_ptr<GpuMesh> tube_, tyre_, box_, ball_;
};

}  // namespace singletrack::render
