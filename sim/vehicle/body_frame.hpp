// The vehicle's body frame on the frame's rigid body: body coordinates (x forward of the rear
// tyre's ground contact at rest, y left, z up; vehicle_params.hpp) to world points. The rigid
// body sits at the frame's centre of mass, so a body point is its offset from that centre
// carried by the body's transform.
#pragma once

#include <btBulletDynamicsCommon.h>

#include "singletrack/heightmap.hpp"

namespace singletrack {

// Our vectors (doubles) and Bullet's: a float from Bullet goes to a double and back exactly.
inline btVector3 to_bt(const Vec3d& v) {
  return btVector3(btScalar(v.x), btScalar(v.y), btScalar(v.z));
}
inline Vec3d to_vec(const btVector3& v) {
  return {v.x(), v.y(), v.z()};
}

class BodyFrame {
 public:
  // frame_com: the frame body's centre of mass in body coordinates.
  BodyFrame(const btRigidBody& frame, const btVector3& frame_com)
      : frame_(frame), com_(frame_com) {}

  btVector3 point(double x, double y, double z) const {
    return frame_.getWorldTransform() * (btVector3(btScalar(x), btScalar(y), btScalar(z)) - com_);
  }
  btVector3 point(const btVector3& p) const { return point(p.x(), p.y(), p.z()); }
  btVector3 up() const { return frame_.getWorldTransform().getBasis().getColumn(2); }

 private:
  const btRigidBody& frame_;
  btVector3 com_;
};

}  // namespace singletrack
