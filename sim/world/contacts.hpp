// Contact queries on Bullet's manifolds.
#pragma once

#include <btBulletDynamicsCommon.h>

namespace singletrack {

// True if `body` has a contact point with a static object whose gap is at most max_gap (m).
bool touches_static(const btDiscreteDynamicsWorld& world, const btCollisionObject* body,
                    double max_gap);

}  // namespace singletrack
