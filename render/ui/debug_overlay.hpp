// The debug overlay (key D): contact points, suspension, tyre force vectors, the probe rays and
// their hits drawn over the scene; target vs actual roll; a live graph of speed, roll and steer.
#pragma once

#include <deque>

#include "scene/renderer.hpp"
#include "singletrack/body.hpp"

namespace singletrack::render {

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
