// The vehicle's body frame on one of its rigid bodies: body coordinates (x forward of the rear
// tyre's ground contact at rest, y left, z up; vehicle_params.hpp) to world points. The rigid
// body sits at the part's centre of mass with its principal axes (vehicle/mass_properties.hpp),
// so a body point is its offset from that centre, turned into the principal axes, carried by
// the body's transform. A front assembly's body frame is the vehicle's with the bars straight.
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
  // com: the body's centre of mass in body coordinates; axes: its principal axes there (the
  // columns), identity for a body without a product of inertia.
  BodyFrame(const btRigidBody& body, const btVector3& com,
            const btMatrix3x3& axes = btMatrix3x3::getIdentity(), bool identity = true)
      : body_(body), com_(com), axes_(axes), identity_(identity) {}

  btVector3 point(double x, double y, double z) const {
    return body_.getWorldTransform() *
           local(btVector3(btScalar(x), btScalar(y), btScalar(z)) - com_);
  }
  btVector3 point(const btVector3& p) const { return point(p.x(), p.y(), p.z()); }
  // The body's axes in the world: columns forward, left, up.
  btMatrix3x3 basis() const {
    const btMatrix3x3& b = body_.getWorldTransform().getBasis();
    return identity_ ? b : b * axes_.transpose();
  }
  btVector3 up() const {
    return identity_ ? body_.getWorldTransform().getBasis().getColumn(2) : basis().getColumn(2);
  }
  // A body-coordinate offset (a direction, or a point less the centre of mass) in the rigid
  // body's own coordinates, and a body direction in the world.
  btVector3 local(const btVector3& v) const { return identity_ ? v : axes_.transpose() * v; }
  const btVector3& com() const { return com_; }
  btVector3 direction(const btVector3& v) const {
    return body_.getWorldTransform().getBasis() * local(v);
  }

 private:
  const btRigidBody& body_;
  btVector3 com_;
  btMatrix3x3 axes_;
  bool identity_;
};

}  // namespace singletrack
