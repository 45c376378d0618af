#include "vehicle/part_shape.hpp"

#include "vehicle/body_frame.hpp"

namespace singletrack {

PartShape::PartShape(const BodyPart& part, const MassProperties& body, const PrincipalAxes& axes)
    : box_(std::make_unique<btBoxShape>(to_bt(part.half_size_m))),
      box_in_body_(btTransform::getIdentity()) {
  // The same part alone (a prescribed frame without hubs, a rider): exactly the body's numbers.
  const MassProperties own = mass_properties(part);
  if (own.x == body.x && own.z == body.z && own.ixx == body.ixx && own.izz == body.izz &&
      own.ixz == body.ixz)
    return;
  // The part's centre from the body's, and its principal axes, both in body coordinates; the
  // rigid body's frame is the body's principal one (axes.axes' columns in body coordinates).
  const btVector3 offset(btScalar(own.x - body.x), 0, btScalar(own.z - body.z));
  const btMatrix3x3 to_body = axes.axes.transpose();
  box_in_body_ = btTransform(to_body * principal_axes(own).axes, to_body * offset);
  compound_ = std::make_unique<btCompoundShape>(false, 1);
  compound_->addChildShape(box_in_body_, box_.get());
}

btCollisionShape& PartShape::shape() const {
  return compound_ ? static_cast<btCollisionShape&>(*compound_) : *box_;
}

}  // namespace singletrack
