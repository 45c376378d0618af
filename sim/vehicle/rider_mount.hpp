// The rider's mount: seed 000's "linear motor" (sec. 4.4), a spring-damper on each of the
// frame's linear axes with travel limits, the rider's rotations locked to the frame.
// Bullet's btGeneric6DofSpring2Constraint keeps the locked rotations, the dampers and, when the
// rider is near one, the travel stops; the springs are forces of our own (docs/ARCHITECTURE.md,
// "The rider's mount"): an equal and opposite pair from the potential 1/2 k stretch^2 per frame
// axis. The constraint's frames meet at the rider's centre of mass, moved there before every
// step: each row's pair of impulses acts at one point, so that the mount is an internal force
// and keeps the angular momentum of bike and rider. What changes is RiderMountState; the rider
// lets go (the constraint is off) while he falls.
#pragma once

#include <memory>

#include "singletrack/world.hpp"
#include "vehicle/vehicle_params.hpp"
#include "vehicle/vehicle_state.hpp"

class btGeneric6DofSpring2Constraint;

namespace singletrack {

class RiderMount {
 public:
  // rest_in_frame: the rider's centre of mass at rest less the frame's, in body axes;
  // frame_axes: the frame body's principal axes in body axes (vehicle/mass_properties.hpp), the
  // turn from the frame's rigid body to the body axes the mount works in.
  RiderMount(const VehicleParams& params, World& world, btRigidBody& frame, btRigidBody& rider,
             const btVector3& rest_in_frame, double gravity_mps2,
             const btMatrix3x3& frame_axes = btMatrix3x3::getIdentity());
  ~RiderMount();
  RiderMount(const RiderMount&) = delete;
  RiderMount& operator=(const RiderMount&) = delete;

  // The stiffness the springs act with before the first step: the file's.
  RiderMountState initial_state() const;
  // After the file's springs or dampers were tuned: the solver's dampers and the state's
  // stiffness from them.
  void apply_params(RiderMountState& state);

  // One step's spring forces on rider and frame (rider_lean moves the rest point forward), and
  // the travel stops the rider is near.
  void apply_spring_forces(RiderMountState& state, const Controls& controls, double dt);
  // The springs' energy about their equilibrium, J.
  double stored_energy_j(const RiderMountState& state, const Controls& controls) const;

  // Where the rider is against where he sits at rest with rider_lean 0 (his weight on the
  // springs), in body axes, m: his weight shift, forward with rider_lean.
  btVector3 shift(const RiderMountState& state) const;

  // The rider holds on (true) or has let go (false).
  void set_attached(bool attached);

 private:
  void configure_dampers();
  // Puts the constraint's frame on the frame body at the rider's centre of mass.
  void follow_rider();
  // Puts the travel stops' rows into the solver for the axes the rider is near a stop on.
  void gate_stops(double dt);
  // The rider's offset from his rest point, in body axes, m.
  btVector3 offset() const;
  btVector3 stretch(const RiderMountState& state, const Controls& controls) const;
  // How far his weight moves the offset from the unloaded spring's rest, m (up, +).
  double sag_m(const RiderMountState& state) const;

  const VehicleParams& params_;
  World& world_;
  btRigidBody& frame_;
  btRigidBody& rider_;
  btVector3 rest_in_frame_;
  double gravity_mps2_;
  btMatrix3x3 frame_axes_;
  std::unique_ptr<btGeneric6DofSpring2Constraint> constraint_;
};

}  // namespace singletrack
