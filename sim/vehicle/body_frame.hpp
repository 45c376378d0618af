// The vehicle's body frame on the frame's rigid body: body coordinates (x forward of the rear
// tyre's ground contact at rest, y left, z up; vehicle_params.hpp) to world points. The rigid
// body sits at the frame's centre of mass, so a body point is its offset from that centre
// carried by the body's transform.
#pragma once

#include <btBulletDynamicsCommon.h>

namespace singletrack {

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
