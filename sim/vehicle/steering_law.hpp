// The handlebar angle from the target roll (seed 000 sec. 4.1, 4.5, eq. 3):
//   Rh = (Cs (Ac - At) + Cn Ac + Cy Ay) / v
// Ac the current roll, At the target roll (+ = right), Ay the angle from the velocity to the
// frame's heading (+ = velocity to the right of the heading), v the speed, floored at
// min_speed (eq. 3 divides by v: at a standstill the bars would swing without bound). The
// result is clamped to the steering lock and to `grip_limit_rad` (grip_steer_limit); + = bars
// to the right.
#pragma once

#include "vehicle/vehicle_params.hpp"

namespace singletrack {

double handlebar_angle(const SteeringParams& p, double roll_rad, double target_roll_rad,
                       double yaw_slip_rad, double speed_mps, double grip_limit_rad = 1e9);

// The most bar a rider uses at speed v: past it the front tyre only slides. The tightest turn
// the grip allows, r = v^2 / (mu g) (seed 001 sec. 2.3.2), needs a ground steer angle of L / r
// (sec. 2.3.1), and the tyre's force peaks at the slip angle mu / C (its linear rise saturating
// at mu, vehicle/tyre.hpp); their sum on the ground, over cos(lambda) at the bars. At walking
// pace it is far past the lock, at 12 m/s on dirt about 10 deg: eq. 3's countersteer into a
// quick change of lean turned the bars to the 35 deg lock there and washed the front out.
double grip_steer_limit(const SteeringParams& p, const TyreParams& tyre, double mu,
                        double gravity_mps2, double caster_rad, double speed_mps);

// The front wheel's steer angle on the ground, zeta = delta cos(lambda) (seed 001 sec. 2.3),
// lambda the steering axis' angle from the vertical.
double ground_steer_angle(double handlebar_rad, double caster_rad);

}  // namespace singletrack
