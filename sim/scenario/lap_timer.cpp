#include "singletrack/lap_timer.hpp"

#include <algorithm>
#include <cmath>

namespace singletrack {

LapTimer::LapTimer(const Track& track)
    : gates_(track.checkpoints), closed_(track.centerline_closed) {
  for (std::size_t i = 1; i < track.centerline.size(); ++i) {
    const Vec3d &a = track.centerline[i - 1], &b = track.centerline[i];
    lap_length_m_ += std::hypot(b.x - a.x, b.y - a.y, b.z - a.z);
  }
}

void LapTimer::update(double t, const Vec3d& from, const Vec3d& to, std::vector<LapEvent>& events) {
  if (gates_.empty() || state_.finished) return;
  if (std::hypot(to.x - from.x, to.y - from.y) > kMaxStepM) return;
  const StartPose& g = gates_[std::size_t(state_.next_checkpoint)];
  const double hx = std::cos(g.heading_rad), hy = std::sin(g.heading_rad);
  const double before = (from.x - g.x) * hx + (from.y - g.y) * hy;
  const double after = (to.x - g.x) * hx + (to.y - g.y) * hy;
  if (!(before < 0.0 && after >= 0.0)) return;
  // Where the step crosses the gate's line, and whether that is within the gate.
  const double f = before / (before - after);
  const double cx = from.x + (to.x - from.x) * f - g.x, cy = from.y + (to.y - from.y) * f - g.y;
  if (std::fabs(-hy * cx + hx * cy) > kGateHalfWidthM) return;
  const double when = t;  // the step's end: the timing resolution is one step
  const double split = when - state_.lap_start_s;
  state_.last_split_s = split;
  const bool last_gate = state_.next_checkpoint + 1 == int(gates_.size());
  events.push_back({"checkpoint", split});
  if (!last_gate) {
    ++state_.next_checkpoint;
    return;
  }
  if (!closed_) {
    state_.finished = true;
    events.push_back({"finish", when});
    return;
  }
  ++state_.laps;
  state_.last_lap_s = split;
  state_.best_lap_s = std::isnan(state_.best_lap_s) ? split : std::min(state_.best_lap_s, split);
  state_.lap_times_s.push_back(split);
  state_.lap_start_s = when;
  state_.next_checkpoint = 0;
  events.push_back({"lap", split});
}

}  // namespace singletrack
