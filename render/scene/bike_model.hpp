// The bike drawn from its model (BikeRig: make_models' glTF or an artist's with the same node
// names) posed every frame from the simulation's BodyPose, and the rider's bones posed onto it.
// The test sphere, which has no model, is drawn as a ball.
#pragma once

#include <memory>
#include <vector>

#include "gl/mesh.hpp"
#include "gl/shader.hpp"
#include "scene/bike_rig.hpp"
#include "scene/track_scene.hpp"
#include "singletrack/body.hpp"

namespace singletrack::render {

class RiderSkeleton;

class BikeModel {
 public:
  // `rig` null: the test sphere. The rider (skinned by the renderer) is posed onto the rig.
  BikeModel(std::unique_ptr<BikeRig> rig, const RiderSkeleton* rider);
  const RiderSkeleton* rider_skeleton() const { return rider_; }
  const BikeRig* rig() const { return rig_.get(); }
  // The rider model's bones posed for `pose` (empty without a rig or a rider).
  std::vector<glm::mat4> rider_bones(const BodyPose& pose) const;
  // Draws the bike at `pose` with the bound shader (lit or depth).
  void draw(Shader& shader, const BodyPose& pose, DrawStats& stats) const;

 private:
  std::unique_ptr<BikeRig> rig_;
  const RiderSkeleton* rider_ = nullptr;
  std::vector<std::unique_ptr<GpuMesh>> meshes_;  // one per rig mesh
  std::unique_ptr<GpuMesh> ball_;
};

}  // namespace singletrack::render
