// A bike model's parts, without the GPU: the node tree of make_models' bicycle.glb and
// motocross.glb, or of an artist's glTF or FBX (y up, metres) with the same node names, posed
// every frame from the simulation's BodyPose.
//
// Model space is the vehicle file's body frame: x forward, y left, z up, the origin at the rear
// tyre's ground contact with the bike upright at rest. The nodes the pose moves:
//   frame                    the frame body; the model follows it
//   fork                     turns about its own z axis (the steering axis) by the steer angle
//   front_wheel, rear_wheel  sit at the simulation's hubs (the suspension) and spin about
//                            their own y axis (the axle)
//   swingarm                 (optional) turns about its y axis to keep its +x on the rear hub
//   crank                    (optional) turns about its y axis by the crank angle; pedal_l and
//                            pedal_r under it stay level
// and the points the rider is posed to: seat (his hip joint), grip_l and grip_r (under the fork,
// so they steer), pedal_l and pedal_r or footpeg_l and footpeg_r (his ankles).
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "gl/mesh.hpp"
#include "singletrack/body.hpp"

namespace singletrack::render {

class BikeRig {
 public:
  static constexpr std::size_t kMaxParts = 256;
  static constexpr std::size_t kMaxTriangles = 2'000'000;

  struct Part {
    std::string name;
    int parent = -1;          // index into parts(), -1: the root
    glm::mat4 local{1};       // bind transform in the parent's frame (z up)
    std::vector<int> meshes;  // indices into meshes()
  };
  struct Mesh {
    MeshData data;  // in its part's frame, z up
    glm::vec4 colour{0.7f, 0.7f, 0.7f, 1};
  };
  // Where the rider's hips, ankles and hands go (world).
  struct RiderTargets {
    glm::vec3 seat, foot_l, foot_r, grip_l, grip_r;
  };

  // Loads and checks a model; throws InputError naming the file and the reason (unreadable,
  // a required node missing, non-finite vertices, too many parts or triangles).
  explicit BikeRig(const std::filesystem::path& file);

  const std::vector<Part>& parts() const { return parts_; }
  const std::vector<Mesh>& meshes() const { return meshes_; }
  int part(const std::string& name) const;  // -1: none

  // Every part's world transform for `pose` (a single-track pose: two wheels).
  std::vector<glm::mat4> pose(const BodyPose& pose) const;
  RiderTargets rider_targets(const std::vector<glm::mat4>& posed) const;

 private:
  std::vector<Part> parts_;
  std::vector<Mesh> meshes_;
  std::vector<glm::mat4> bind_model_;  // each part's bind transform in model space
  int frame_ = -1, fork_ = -1, front_ = -1, rear_ = -1, swingarm_ = -1, crank_ = -1;
  int seat_ = -1, grip_l_ = -1, grip_r_ = -1, foot_l_ = -1, foot_r_ = -1;
};

// A rigid body's pose as a world transform.
glm::mat4 pose_matrix(const RigidPose& pose);

// The bike model for a vehicle: content/models/<stem of the vehicle name>.glb, .gltf or .fbx;
// a vehicle without its own model is drawn with the motocross model if its name says
// "motocross", else the bicycle's. Empty when neither is found.
std::optional<std::filesystem::path> find_bike_model(const std::string& vehicle);

}  // namespace singletrack::render
