// Whether what a wheel's ray met is ground the tyre rolls on (the raycast wheel of
// ARCHITECTURE.md). The ray runs along the suspension axis from a wheel radius above the mount
// (so that a hard landing that drives the hub below the surface still finds the ground), and
// two things it can meet are not under the tyre:
// - a surface steeper than kMaxContactAngleDeg to the wheel's plane: the tyre's front or side
//   against a wall or a step, which the crash rules' probes and the bodies' collisions deal with
//   (taken as ground, a wall met at 36 m/s gave the rigid stop 345 kN and the friction circle
//   three quarters of it along a direction the wall's plane left undefined: the frame flew off
//   at 55 m/s and through the terrain -- chaos episode 1281);
// - a surface above the hub with the suspension fully compressed: beside the wheel, not under
//   it (a barrier's top, met by the ray's start reaching over it -- chaos episode 590, 87 kJ
//   "stored" in the bump stop).
#pragma once

#include "vehicle/vehicle_params.hpp"

namespace singletrack {

// Beyond any lean a tyre holds (~55 deg), deg.
inline constexpr double kMaxContactAngleDeg = 75.0;

enum class WheelGround {
  rolling,       // the tyre is on it
  out_of_reach,  // nothing within the suspension's length: in the air
  too_steep,     // a wall's or a step's face
  beside_wheel,  // above the hub at full bump
};

// cos_to_up: the surface normal's cosine to the frame's up axis; spring_length_m: the
// suspension's length if the tyre stood on the surface (full length: just touching).
WheelGround wheel_ground(const WheelParams& p, double cos_to_up, double spring_length_m);

}  // namespace singletrack
