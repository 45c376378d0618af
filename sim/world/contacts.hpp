// Contact queries on Bullet's manifolds.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <optional>

namespace singletrack {

// True if `body` has a contact point with a static object whose gap is at most max_gap (m).
bool touches_static(const btDiscreteDynamicsWorld& world, const btCollisionObject* body,
                    double max_gap);

// If `body` touches a static obstacle (not the terrain) within max_gap, the contact normal
// pointing from the obstacle towards the body.
std::optional<btVector3> obstacle_contact_normal(const btDiscreteDynamicsWorld& world,
                                                 const btCollisionObject* body, double max_gap);

}  // namespace singletrack
