// Indicators the HUD shows (seed 001 sec. 2.7 and 3.3), computed in the simulation.
#pragma once

#include <btBulletDynamicsCommon.h>

namespace singletrack {

struct IndicatorColour {
  double r = 0, g = 0, b = 0;  // 0..1
};

// Green at 0 (fresh, safe), through yellow at 0.5, to red at 1 and beyond.
IndicatorColour indicator_colour(double value);

// How close a turn is to sliding out: the friction the tyres must supply to hold the present
// motion, over what the surface gives. The ground must push with a = (centripetal acceleration
// towards the turn's centre) + g up; the part of that in the ground's plane over the part along
// its normal is the friction coefficient needed. 1 = at the limit; banking that leans with the
// turn lowers it (seed 001 sec. 2.4.1: it is below 1 exactly between v_min and v_max).
// lateral_accel: the horizontal centripetal acceleration vector, m/s^2.
double lean_danger(const btVector3& lateral_accel, const btVector3& ground_normal, double g,
                   double mu);

}  // namespace singletrack
