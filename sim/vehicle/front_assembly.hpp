// The front assembly of a free-steering vehicle: fork, bars, hub and the front wheel's mass (less
// the wheel's own mass where it slides on the fork, vehicle/unsprung_hub) as one rigid body on a
// steering joint along the head axis (a btHingeConstraint to the frame; docs/ARCHITECTURE.md, "The
// steering joint", says why that mechanism). The steer angle is the joint's state; the rider turns
// the bars by torque about the axis: his arms pull towards eq. 3's bar angle with a finite
// stiffness, damping and torque (rider_steer_torque), and the ground pushes them back through the
// trail.
#pragma once

#include <memory>

#include "singletrack/world.hpp"
#include "vehicle/body_frame.hpp"
#include "vehicle/mass_properties.hpp"
#include "vehicle/part_shape.hpp"
#include "vehicle/vehicle_params.hpp"

class btHingeConstraint;

namespace singletrack {

// The steering axis in body coordinates at rest: it meets the ground `trail` ahead of the front
// contact and leans back by the caster angle lambda; its direction points down and forward, so
// a positive turn about it is bars to the right.
struct SteeringAxis {
  btVector3 ground_point;  // (wheelbase + trail, 0, 0)
  btVector3 direction;     // (sin lambda, 0, -cos lambda)
};
SteeringAxis steering_axis(const VehicleParams& params);

// The rider's arms (seed 000 eq. 3 names the angle): k (target - steer) - c rate, within +- the
// arms' most torque.
double rider_steer_torque(const FrontAssemblyParams& arms, double target_rad, double steer_rad,
                          double steer_rate_rad_s);

class FrontAssembly {
 public:
  // The body and the joint, in the world with the frame (not yet placed: place() does that).
  FrontAssembly(const VehicleParams& params, World& world, btRigidBody& frame,
                const BodyFrame& frame_body);
  ~FrontAssembly();
  FrontAssembly(const FrontAssembly&) = delete;
  FrontAssembly& operator=(const FrontAssembly&) = delete;

  btRigidBody& body() { return *body_; }
  const btRigidBody& body() const { return *body_; }
  double mass_kg() const { return mass_.mass_kg; }
  // Vehicle body coordinates carried by the front body (as they sit with the bars straight).
  BodyFrame body_frame() const;
  // Its pose in body coordinates at a steer angle: orientation and centre of mass.
  btTransform pose_in_body(double steer_rad) const;
  const PrincipalAxes& axes() const { return axes_; }
  btVector3 com() const { return btVector3(btScalar(mass_.x), 0, btScalar(mass_.z)); }
  const SteeringAxis& axis() const { return axis_; }

  // The joint's angle (+ = right) and rate, from the two bodies.
  double steer_rad(const BodyFrame& frame_body) const;
  double steer_rate_rad_s(const BodyFrame& frame_body) const;
  // Equal and opposite torques about the head axis: + turns the bars right.
  void apply_steer_torque(const BodyFrame& frame_body, double torque_nm);

  // How far the joint has come apart: the pivot as each body carries it, and the head axis as
  // each body carries it (the solver holds them together only to its tolerance).
  struct JointDrift {
    double separation_m = 0;
    double axis_error_rad = 0;
  };
  JointDrift joint_drift(const BodyFrame& frame_body) const;

 private:
  World& world_;
  btRigidBody& frame_;
  MassProperties mass_;
  PrincipalAxes axes_;
  SteeringAxis axis_;
  btVector3 pivot_;  // the joint's pivot in body coordinates
  std::unique_ptr<PartShape> shape_;
  std::unique_ptr<btRigidBody> body_;
  std::unique_ptr<btHingeConstraint> joint_;
};

}  // namespace singletrack
