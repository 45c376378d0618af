// The handlebar angle from the target roll (seed 000 sec. 4.1, 4.5, eq. 3):
//   Rh = (Cs (Ac - At) + Cn Ac + Cy Ay) / v
// Ac the current roll, At the target roll (+ = right), Ay the angle from the velocity to the
// frame's heading (+ = velocity to the right of the heading), v the speed, floored at
// min_speed (eq. 3 divides by v: at a standstill the bars would swing without bound). The
// result is clamped to the steering lock; + = bars to the right.
#pragma once

#include "vehicle/vehicle_params.hpp"

namespace singletrack {

double handlebar_angle(const SteeringParams& p, double roll_rad, double target_roll_rad,
                       double yaw_slip_rad, double speed_mps);

// The front wheel's steer angle on the ground, zeta = delta cos(lambda) (seed 001 sec. 2.3),
// lambda the steering axis' angle from the vertical.
double ground_steer_angle(double handlebar_rad, double caster_rad);

}  // namespace singletrack
