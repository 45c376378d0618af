#include "ui/camera.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>

namespace singletrack::render {

namespace {
constexpr float kChaseDistance = 4.5f, kChaseHeight = 1.8f;  // m behind and above
constexpr float kChaseStiffness = 6.0f;                      // 1/s: how fast it catches up
constexpr float kOrbitDistance = 6.0f;
}  // namespace

void Camera::orbit_by(float yaw, float pitch) {
  orbit_yaw_ += yaw;
  orbit_pitch_ = std::clamp(orbit_pitch_ + pitch, -0.2f, 1.4f);
}

View Camera::view(const BodyPose& pose, int width, int height, double dt) {
  const glm::vec3 at(pose.frame.position.x, pose.frame.position.y, pose.frame.position.z);
  const glm::quat q(float(pose.frame.qw), float(pose.frame.qx), float(pose.frame.qy),
                    float(pose.frame.qz));
  glm::vec3 fwd = q * glm::vec3(1, 0, 0);
  fwd.z = 0;
  fwd = glm::length(fwd) > 1e-3f ? glm::normalize(fwd) : glm::vec3(1, 0, 0);
  View v;
  v.width = width;
  v.height = height;
  switch (mode_) {
    case CameraMode::chase: {
      const glm::vec3 want_eye = at - fwd * kChaseDistance + glm::vec3(0, 0, kChaseHeight);
      const glm::vec3 want_target = at + fwd * 2.0f + glm::vec3(0, 0, 0.6f);
      const float k = placed_ ? 1.0f - std::exp(-kChaseStiffness * float(dt)) : 1.0f;
      eye_ += (want_eye - eye_) * k;
      target_ += (want_target - target_) * k;
      placed_ = true;
      v.eye = eye_, v.target = target_;
      break;
    }
    case CameraMode::first_person: {
      const glm::vec3 head =
          pose.has_rider
              ? glm::vec3(pose.rider.position.x, pose.rider.position.y, pose.rider.position.z)
              : at;
      v.eye = head + glm::vec3(0, 0, 0.55f) + fwd * 0.25f;
      v.target = v.eye + q * glm::vec3(10, 0, -1.2f);
      v.up = q * glm::vec3(0, 0, 1);
      v.fov_deg = 75;
      break;
    }
    case CameraMode::orbit:
      v.target = at + glm::vec3(0, 0, 0.8f);
      v.eye = v.target + kOrbitDistance * glm::vec3(std::cos(orbit_yaw_) * std::cos(orbit_pitch_),
                                                    std::sin(orbit_yaw_) * std::cos(orbit_pitch_),
                                                    std::sin(orbit_pitch_));
      break;
  }
  return v;
}

View fixed_view(glm::vec3 eye, glm::vec3 target, int width, int height) {
  View v;
  v.eye = eye;
  v.target = target;
  const glm::vec3 d = glm::normalize(target - eye);
  if (std::fabs(d.z) > 0.999f) v.up = glm::vec3(0, 1, 0);
  v.width = width;
  v.height = height;
  return v;
}

}  // namespace singletrack::render
