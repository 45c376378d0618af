// The debug overlay (key D): contact points, suspension, tyre force vectors, the probe rays and
// their hits drawn over the scene; the rider's steer torque and the stabiliser assist's torques
// (when it is on) as arrows; target vs actual roll; a live graph of speed, roll and steer.
#pragma once

#include <deque>
#include <glm/glm.hpp>
#include <vector>

#include "scene/renderer.hpp"
#include "singletrack/body.hpp"

namespace singletrack::render {

// A torque drawn as an arrow in the world: where it starts and ends, m.
struct TorqueArrow {
  enum class Kind { steer, assist_roll, assist_pitch } kind;
  glm::vec3 from, to;
};
// Scales of the torque arrows, m per N m: the rider's bar torques are tens of N m, the assist's
// hundreds.
constexpr float kSteerArrowMPerNm = 0.05f;
constexpr float kAssistArrowMPerNm = 0.002f;

// The steer torque at the front hub, pointing to the side the bars are pushed (+ = right); the
// assist's roll torque above the frame, pointing to the side it pushes the bike's top; its pitch
// torque at the frame's front, up for nose up. Zero torques draw nothing (the assist off).
std::vector<TorqueArrow> torque_arrows(const BodyPose& pose);

class DebugOverlay {
 public:
  // Records this frame's values for the graphs (the last kHistory frames).
  void record(double speed_mps, double roll_rad, const BodyPose& pose);
  // Inside an ImGui frame.
  void draw(const BodyPose& pose, const View& view) const;
  static constexpr std::size_t kHistory = 600;  // frames: 10 s at 60 fps

 private:
  std::deque<float> speed_, roll_, steer_;
};

}  // namespace singletrack::render
