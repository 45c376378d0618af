// The autopilot: a rider controller that follows a track's centerline (pure pursuit on the
// path ahead: the lean for the curvature it asks, phi = atan(v^2 kappa / g), seed 001 sec. 2.3)
// at a cruising speed the curvature and grip allow, by throttle and brakes; gears shift
// automatically. Selected in a scenario by an [autopilot] table.
#pragma once

#include <vector>

#include "singletrack/body.hpp"
#include "singletrack/track.hpp"

namespace singletrack {

struct AutopilotParams {
  double speed_mps = 10;         // cruising speed where the track allows it
  double lookahead_s = 0.9;      // pure pursuit looks this far ahead in time ...
  double lookahead_min_m = 4;    // ... but at least this far, m
  double max_lean_deg = 40;      // never asks for more lean, deg
  double lateral_accel_g = 0.5;  // corner speed limit: v^2 kappa at most this many g
  double speed_gain = 0.5;       // throttle per m/s of speed shortfall
  double brake_margin_mps = 1;   // brakes once this much over the target speed
};

class Autopilot {
 public:
  Autopilot(const Track& track, AutopilotParams params, double gravity_mps2);
  // The controls for this instant from the body's state.
  Controls control(const BodyState& state);
  double target_speed_mps() const { return target_speed_; }

 private:
  std::size_t advance(const Vec3d& p);  // the nearest centerline point, searched forwards
  const std::vector<Vec3d>& line_;
  bool closed_;
  AutopilotParams p_;
  double g_;
  std::size_t index_ = 0;
  bool located_ = false;
  double target_speed_ = 0;
};

}  // namespace singletrack
