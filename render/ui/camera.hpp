// The cameras of play: 3rd-person chase (the default), 1st person at the rider's head, and a
// free orbit around the bike for inspection. They follow the drawn (interpolated) pose.
#pragma once

#include "scene/renderer.hpp"
#include "singletrack/body.hpp"

namespace singletrack::render {

enum class CameraMode { chase, first_person, orbit };

class Camera {
 public:
  void cycle() { mode_ = CameraMode((int(mode_) + 1) % 3); }
  void set_mode(CameraMode m) { mode_ = m; }
  CameraMode mode() const { return mode_; }
  void orbit_by(float yaw_rad, float pitch_rad);
  // The view for this frame; `dt` eases the chase camera.
  View view(const BodyPose& pose, int width, int height, double dt);

 private:
  CameraMode mode_ = CameraMode::chase;
  bool placed_ = false;
  glm::vec3 eye_{0}, target_{0};
  float orbit_yaw_ = 0.6f, orbit_pitch_ = 0.35f;
};

// A camera that stays put (--view): z up on screen, or -- looking straight down or up -- the
// world's +y.
View fixed_view(glm::vec3 eye, glm::vec3 target, int width, int height);

}  // namespace singletrack::render
