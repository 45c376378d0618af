#include "vehicle/front_assembly.hpp"

#include <algorithm>
#include <cmath>

#include "singletrack/angles.hpp"
#include "vehicle/swept_collision.hpp"

namespace singletrack {

namespace {
// The front body's friction against the ground and obstacles when it touches them (as the
// frame's; Bullet multiplies it by the surface's).
constexpr float kFrontFriction = 0.6f;

// A rotation matrix's angle about a known unit axis: sin from its skew part, cos from its trace.
double angle_about(const btMatrix3x3& r, const btVector3& axis) {
  const btVector3 skew(r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]);
  const double s = 0.5 * double(skew.dot(axis));
  const double c = 0.5 * (double(r[0][0] + r[1][1] + r[2][2]) - 1.0);
  return std::atan2(s, c);
}
}  // namespace

SteeringAxis steering_axis(const VehicleParams& p) {
  const double lambda = p.caster_rad();
  return {btVector3(btScalar(p.steering.wheelbase_m + p.trail_m()), 0, 0),
          btVector3(btScalar(std::sin(lambda)), 0, btScalar(-std::cos(lambda)))};
}

double rider_steer_torque(const FrontAssemblyParams& a, double target, double steer, double rate) {
  const double t =
      a.arm_stiffness_nm_per_rad * (target - steer) - a.arm_damping_nm_s_per_rad * rate;
  return std::clamp(t, -a.arm_max_torque_nm, a.arm_max_torque_nm);
}

FrontAssembly::FrontAssembly(const VehicleParams& p, World& world, btRigidBody& frame,
                             const BodyFrame& frame_body)
    : world_(world),
      frame_(frame),
      mass_(front_assembly_mass_properties(p)),
      axes_(principal_axes(mass_)),
      axis_(steering_axis(p)) {
  shape_ = std::make_unique<PartShape>(p.front_assembly->body, mass_, axes_);
  // No motion state (nothing reads one): as the frame's (vehicle/single_track.cpp).
  btRigidBody::btRigidBodyConstructionInfo info(btScalar(mass_.mass_kg), nullptr, &shape_->shape(),
                                                axes_.moments);
  info.m_friction = kFrontFriction;
  body_ = std::make_unique<btRigidBody>(info);
  body_->setActivationState(DISABLE_DEACTIVATION);
  enable_swept_collision(*body_, p.front_assembly->body.half_size_m);
  world.dynamics().addRigidBody(body_.get());

  // The joint's pivot: the point of the axis nearest the front body's centre of mass, so the
  // solver's corrections there move the light body least.
  const btVector3 com_f = com();
  const btVector3 pivot =
      axis_.ground_point + axis_.direction * axis_.direction.dot(com_f - axis_.ground_point);
  pivot_ = pivot;
  const BodyFrame front_body(*body_, com_f, axes_.axes, axes_.identity);
  joint_ = std::make_unique<btHingeConstraint>(
      frame, *body_, frame_body.local(pivot - frame_body.com()), front_body.local(pivot - com_f),
      frame_body.local(axis_.direction), front_body.local(axis_.direction));
  const double lock = p.steering.steer_lock_deg * kRadPerDeg;
  joint_->setLimit(btScalar(-lock), btScalar(lock));
  // The frame and its own fork do not collide.
  world.dynamics().addConstraint(joint_.get(), true);
}

FrontAssembly::~FrontAssembly() {
  world_.dynamics().removeConstraint(joint_.get());
  world_.dynamics().removeRigidBody(body_.get());
}

BodyFrame FrontAssembly::body_frame() const {
  return BodyFrame(*body_, com(), axes_.axes, axes_.identity);
}

btTransform FrontAssembly::pose_in_body(double steer) const {
  const btQuaternion turn(axis_.direction, btScalar(steer));
  const btVector3 com_f = com();
  const btVector3 at = axis_.ground_point + quatRotate(turn, com_f - axis_.ground_point);
  return btTransform(turn, at);
}

double FrontAssembly::steer_rad(const BodyFrame& frame_body) const {
  const btMatrix3x3 rel = frame_body.basis().transpose() * body_frame().basis();
  return angle_about(rel, axis_.direction);
}

double FrontAssembly::steer_rate_rad_s(const BodyFrame& frame_body) const {
  const btVector3 axis = frame_body.direction(axis_.direction);
  return double((body_->getAngularVelocity() - frame_.getAngularVelocity()).dot(axis));
}

void FrontAssembly::apply_steer_torque(const BodyFrame& frame_body, double torque_nm) {
  const btVector3 t = frame_body.direction(axis_.direction) * btScalar(torque_nm);
  body_->applyTorque(t);
  frame_.applyTorque(-t);
}

FrontAssembly::JointDrift FrontAssembly::joint_drift(const BodyFrame& frame_body) const {
  const BodyFrame front = body_frame();
  JointDrift d;
  d.separation_m = double((frame_body.point(pivot_) - front.point(pivot_)).length());
  const btVector3 a = frame_body.direction(axis_.direction), b = front.direction(axis_.direction);
  d.axis_error_rad = std::atan2(double(a.cross(b).length()), double(a.dot(b)));
  return d;
}

}  // namespace singletrack
