#include "vehicle/rider_mount.hpp"

#include <BulletDynamics/ConstraintSolver/btGeneric6DofSpring2Constraint.h>

#include <algorithm>

#include "vehicle/body_frame.hpp"

namespace singletrack {

namespace {
// Solver iterations for the rider's mount (Bullet's default is 10 for everything): a soft spring
// converges in fewer, and the mount was half the cost of a step (docs/PERFORMANCE.md).
constexpr int kRiderMountSolverIterations = 5;

}  // namespace

RiderMount::RiderMount(const VehicleParams& params, World& world, btRigidBody& frame,
                       btRigidBody& rider, const btVector3& rest_in_frame, double gravity_mps2,
                       const btMatrix3x3& frame_axes)
    : params_(params),
      world_(world),
      frame_(frame),
      rider_(rider),
      rest_in_frame_(rest_in_frame),
      gravity_mps2_(gravity_mps2),
      frame_axes_(frame_axes) {
  // The mount's frame on the frame body: at the rider's rest point, along the body axes (the
  // frame's rigid body may sit turned to its principal axes).
  const btTransform in_frame(frame_axes_.transpose(), frame_axes_.transpose() * rest_in_frame_);
  const btTransform in_rider = btTransform::getIdentity();
  constraint_ = std::make_unique<btGeneric6DofSpring2Constraint>(frame, rider, in_frame, in_rider);
  const Vec3d& travel = params_.rider.travel_m;
  constraint_->setLinearLowerLimit(-to_bt(travel));
  constraint_->setLinearUpperLimit(to_bt(travel));
  constraint_->setAngularLowerLimit(btVector3(0, 0, 0));
  constraint_->setAngularUpperLimit(btVector3(0, 0, 0));
  configure_dampers();
  constraint_->setOverrideNumSolverIterations(kRiderMountSolverIterations);
  world_.dynamics().addConstraint(constraint_.get(), true);
}

RiderMount::~RiderMount() {
  world_.dynamics().removeConstraint(constraint_.get());
}

RiderMountState RiderMount::initial_state() const {
  const Vec3d& k = params_.rider.spring_n_per_m;
  return {{k.x, k.y, k.z}};
}

void RiderMount::apply_params(RiderMountState& state) {
  configure_dampers();
  state = initial_state();
}

void RiderMount::configure_dampers() {
  const Vec3d& d = params_.rider.damping_n_s_per_m;
  const double damping[3] = {d.x, d.y, d.z};
  // The solver's rows are the mount's dampers only (stiffness 0): the springs are
  // apply_spring_forces's.
  for (int i = 0; i < 3; ++i) {
    constraint_->enableSpring(i, true);
    constraint_->setStiffness(i, 0);
    constraint_->setDamping(i, btScalar(damping[i]));
    constraint_->setEquilibriumPoint(i, 0);
  }
}

btVector3 RiderMount::stretch(const RiderMountState& state, double rider_lean) const {
  // The rider's offset from his rest point in the frame's axes, less the equilibrium: moved
  // forward by the rider's lean, and up by his weight on the springs (the unloaded spring's
  // rest, so that under his weight he sits where the vehicle file puts him).
  const btVector3 offset =
      frame_axes_ * frame_.getWorldTransform().invXform(rider_.getWorldTransform().getOrigin()) -
      rest_in_frame_;
  const double sag =
      params_.rider.body.mass_kg * gravity_mps2_ / std::max(state.stiffness_n_per_m[2], 1e-9);
  const btVector3 equilibrium(btScalar(rider_lean * params_.rider.lean_shift_m), 0, btScalar(sag));
  return offset - equilibrium;
}

void RiderMount::apply_spring_forces(RiderMountState& state, double rider_lean, double dt) {
  // Bullet's spring rows are velocity targets inside the solver and did net work on frame and
  // rider (+60 W in a steady tight turn, 5 to 50 solver iterations alike: chaos episodes gained
  // energy coasting). A pair of equal and opposite forces along one line from the potential
  // 1/2 k stretch^2 per axis does no work but what that potential gives back
  // (docs/RELIABILITY.md). The rider is pushed at his centre of mass, the frame at the same
  // point; the solver rows keep the dampers and limits.
  // Stepped explicitly, a spring of stiffness k between the two masses is sampled well only
  // under a quarter of its angular frequency a step (Bullet's own rule for its spring rows):
  // stiffer, it is held at reduced_mass / (16 dt^2).
  const double mf = params_.frame.mass_kg, mr = params_.rider.body.mass_kg;
  const double reduced_mass = mf * mr / (mf + mr);
  const double k_max = reduced_mass / (16.0 * dt * dt);
  const Vec3d& k = params_.rider.spring_n_per_m;
  state.stiffness_n_per_m = {std::min(k.x, k_max), std::min(k.y, k_max), std::min(k.z, k_max)};
  const btVector3 s = stretch(state, rider_lean);
  btVector3 in_frame;
  for (int i = 0; i < 3; ++i) in_frame[i] = btScalar(-state.stiffness_n_per_m[i] * s[i]);
  const btVector3 on_rider =
      frame_.getWorldTransform().getBasis() * (frame_axes_.transpose() * in_frame);
  rider_.applyCentralForce(on_rider);
  frame_.applyForce(-on_rider, rider_.getCenterOfMassPosition() - frame_.getCenterOfMassPosition());
}

double RiderMount::stored_energy_j(const RiderMountState& state, double rider_lean) const {
  const btVector3 s = stretch(state, rider_lean);
  double e = 0;
  for (int i = 0; i < 3; ++i) e += 0.5 * state.stiffness_n_per_m[i] * double(s[i]) * double(s[i]);
  return e;
}

void RiderMount::set_attached(bool attached) {
  constraint_->setEnabled(attached);
}

}  // namespace singletrack
