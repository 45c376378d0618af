// The stabiliser (seed 000 sec. 4.3): an angular motor that pulls the frame towards target
// angles with a spring, a damper and a torque limit per axis; yaw is left free. Each axis can be
// switched off to show the raw, unplayable model of seed 000 sec. 3.3.
//
// Roll is pulled towards the target roll through a washout: the spring acts on the part of the
// roll error that is new, and forgets a standing error over washout_length_m of travel. In a
// steady turn its torque fades to zero, so the lean there is the force balance of seed 001 sec.
// 2.3.2 and not the stabiliser's (a steady stabiliser torque would let the bike hold any lean at
// any radius); standing still nothing is forgotten and the spring holds the bike up.
// Pitch is pulled towards the terrain's pitch plus the rider's lean, with a bounded torque so a
// real pitch-over under hard braking or a wheelie under thrust can still happen; it acts only
// while a wheel is off the ground (on both wheels the ground sets the pitch).
#pragma once

#include "vehicle/vehicle_params.hpp"

namespace singletrack {

// Spring-damper torque about one axis, clamped to the axis' limit; zero when switched off.
double stabiliser_torque(const StabiliserAxis& axis, double target_rad, double angle_rad,
                         double rate_rad_s);

// The roll axis: stabiliser_torque about the frame's forward axis, faded by cos(pitch). The roll
// is measured about that axis; as it turns towards the vertical (the nose steeply up or down) a
// torque about it turns the bike about the vertical instead of leaning it -- a bicycle stood on
// its tail was spun up to 17 rad/s by it (a chaos episode). On a 10 % grade the fade is 0.5 %.
double roll_stabiliser_torque(const StabiliserAxis& roll, double error_rad, double rate_rad_s,
                              double pitch_rad);

// The roll spring's washed-out error: call once per step with the current error.
class RollWashout {
 public:
  explicit RollWashout(double length_m) : length_m_(length_m) {}
  // Returns the error the spring acts on: error minus its slowly following memory, which
  // follows at a rate of speed / length (per second).
  double update(double error_rad, double speed_mps, double dt);

 private:
  double length_m_;
  double memory_rad_ = 0.0;
};

}  // namespace singletrack
