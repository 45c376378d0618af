// Continuous collision for the vehicle's boxes. A fast fall or a crash at speed moves a body
// further in one step than its own thickness and it passes through the terrain (a thin
// heightfield) or a wall -- found by the chaos episodes at 40 m/s into a wall. Bullet sweeps a
// sphere along a step's motion once that motion passes the threshold: a body's centre gets past
// a face when a step moves it more than its half thickness, so that is where sweeping starts
// (at half of it the bicycle's 5 cm frame and fork swept every step from 6 m/s, 15 % of the
// step, without a hit: docs/PERFORMANCE.md).
#pragma once

#include <btBulletDynamicsCommon.h>

#include <algorithm>

#include "singletrack/heightmap.hpp"

namespace singletrack {

inline void enable_swept_collision(btRigidBody& body, const Vec3d& half_size_m) {
  const double thinnest = std::min({half_size_m.x, half_size_m.y, half_size_m.z});
  body.setCcdMotionThreshold(btScalar(thinnest));
  body.setCcdSweptSphereRadius(btScalar(0.9 * thinnest));
}

}  // namespace singletrack
