#include "scene/bike_model.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "scene/rider_model.hpp"
#include "scene/rider_pose.hpp"

namespace singletrack::render {

namespace {
// The test sphere's drawn size and colour (it has no model).
constexpr float kBallRadiusM = 0.3f;
const glm::vec4 kBallColour(0.8f, 0.3f, 0.1f, 1);
}  // namespace

BikeModel::BikeModel(std::unique_ptr<BikeRig> rig, const RiderSkeleton* rider)
    : rig_(std::move(rig)), rider_(rider) {
  if (rig_)
    for (const BikeRig::Mesh& m : rig_->meshes())
      meshes_.push_back(std::make_unique<GpuMesh>(m.data));
  ball_ = std::make_unique<GpuMesh>(sphere_mesh(1.0f, 8, glm::vec3(1)));
}

std::vector<glm::mat4> BikeModel::rider_bones(const BodyPose& pose) const {
  if (!rig_ || !rider_ || pose.wheels.size() < 2) return {};
  return render::rider_bones(*rider_, rig_->rider_targets(rig_->pose(pose)), pose);
}

void BikeModel::draw(Shader& shader, const BodyPose& pose, DrawStats& stats) const {
  shader.set("u_textured", 0);
  if (!rig_ || pose.wheels.size() < 2) {
    shader.set("u_model",
               pose_matrix(pose.frame) * glm::scale(glm::mat4(1), glm::vec3(kBallRadiusM)));
    shader.set("u_colour", kBallColour);
    ball_->draw();
    ++stats.draw_calls;
    stats.triangles += ball_->triangles();
    return;
  }
  const std::vector<glm::mat4> posed = rig_->pose(pose);
  for (std::size_t i = 0; i < posed.size(); ++i)
    for (int m : rig_->parts()[i].meshes) {
      shader.set("u_model", posed[i]);
      shader.set("u_colour", rig_->meshes()[std::size_t(m)].colour);
      meshes_[std::size_t(m)]->draw();
      ++stats.draw_calls;
      stats.triangles += meshes_[std::size_t(m)]->triangles();
    }
}

}  // namespace singletrack::render
