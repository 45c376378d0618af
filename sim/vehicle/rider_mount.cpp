#include "vehicle/rider_mount.hpp"

#include <BulletDynamics/ConstraintSolver/btGeneric6DofSpring2Constraint.h>

#include <algorithm>
#include <cmath>

#include "vehicle/body_frame.hpp"

namespace singletrack {

namespace {
// Solver iterations for the rider's mount (Bullet's default is 10 for everything): a soft spring
// converges in fewer, and the mount was half the cost of a step (docs/PERFORMANCE.md).
constexpr int kRiderMountSolverIterations = 5;
// A travel stop's rows go into the solver only when the rider could reach it within this many
// steps at his speed relative to the frame (Bullet's stop rows, with their error reduction of
// 0.2, start to act at five), or within kStopMarginM of it: far from the stops they are rows
// that never push, and they were half the mount's rows (six of twelve).
constexpr double kStopLookaheadSteps = 10.0;
constexpr double kStopMarginM = 0.002;
// The constraint's limits for an axis with no stop rows (lower above upper: free).
constexpr btScalar kFreeLower = 1, kFreeUpper = -1;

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
  // frame's rigid body may sit turned to its principal axes); before each step it moves to
  // wherever his centre of mass is (follow_rider).
  const btTransform in_frame(frame_axes_.transpose(), frame_axes_.transpose() * rest_in_frame_);
  const btTransform in_rider = btTransform::getIdentity();
  constraint_ = std::make_unique<btGeneric6DofSpring2Constraint>(frame, rider, in_frame, in_rider);
  constraint_->setLinearLowerLimit(btVector3(kFreeLower, kFreeLower, kFreeLower));
  constraint_->setLinearUpperLimit(btVector3(kFreeUpper, kFreeUpper, kFreeUpper));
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

btVector3 RiderMount::offset() const {
  return frame_axes_ * frame_.getWorldTransform().invXform(rider_.getWorldTransform().getOrigin()) -
         rest_in_frame_;
}

double RiderMount::sag_m(const RiderMountState& state) const {
  return params_.rider.body.mass_kg * gravity_mps2_ / std::max(state.stiffness_n_per_m[2], 1e-9);
}

btVector3 RiderMount::stretch(const RiderMountState& state, const Controls& controls) const {
  // The rider's offset from his rest point in the frame's axes, less the equilibrium: moved
  // forward by the rider's lean, sideways by his shift (the frame's y is to the left; within
  // the lateral travel), and up by his weight on the springs (the unloaded spring's rest, so
  // that under his weight he sits where the vehicle file puts him).
  const double side_travel = params_.rider.travel_m.y;
  const double side = std::clamp(controls.rider_side_m, -side_travel, side_travel);
  const btVector3 equilibrium(btScalar(controls.rider_lean * params_.rider.lean_shift_m),
                              btScalar(-side), btScalar(sag_m(state)));
  return offset() - equilibrium;
}

btVector3 RiderMount::shift(const RiderMountState& state) const {
  return offset() - btVector3(0, 0, btScalar(sag_m(state)));
}

void RiderMount::apply_spring_forces(RiderMountState& state, const Controls& controls, double dt) {
  follow_rider();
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
  const btVector3 s = stretch(state, controls);
  btVector3 in_frame;
  for (int i = 0; i < 3; ++i) in_frame[i] = btScalar(-state.stiffness_n_per_m[i] * s[i]);
  const btVector3 on_rider =
      frame_.getWorldTransform().getBasis() * (frame_axes_.transpose() * in_frame);
  rider_.applyCentralForce(on_rider);
  frame_.applyForce(-on_rider, rider_.getCenterOfMassPosition() - frame_.getCenterOfMassPosition());
  gate_stops(dt);
}

void RiderMount::follow_rider() {
  // The mount's dampers are the constraint's rows, and a row acts on each body at its own
  // frame's origin: with the rider away from his rest point (his lean shift, his sag) the two
  // ends of a damper stood apart across its axis, its pair of forces was a couple, and the bike
  // and rider lost angular momentum in the air to it (a forward lean shift stopped a flight's
  // rotation). Its frame on the frame body follows the rider's centre of mass, so that every
  // row's pair acts at one point; the stops' limits are set from his offset (gate_stops).
  // Only the origin moves (its axes and the rider's end stay as built); the solver computes the
  // frames' world transforms afresh for each step (getInfo1), so setFrames' own recomputation
  // is not needed here.
  constraint_->getFrameOffsetA().setOrigin(
      frame_.getWorldTransform().invXform(rider_.getWorldTransform().getOrigin()));
}

void RiderMount::gate_stops(double dt) {
  // The travel stops' rows go into the solver only near a stop: a stop row the rider is far
  // from and not closing on fast never pushes (its impulse is clamped to zero at every
  // iteration: leaving it out changes nothing), and there were six of them to the mount's six
  // others, every step. An impact that brings him to a stop within one step from afar (the
  // frame stopped dead by the ground in the solver) meets it a step late, a centimetre or two
  // past it, and the stop's error reduction takes him back.
  const btVector3 arm = rider_.getCenterOfMassPosition() - frame_.getCenterOfMassPosition();
  const btVector3 relative = rider_.getLinearVelocity() - frame_.getVelocityInLocalPoint(arm);
  const btMatrix3x3 axes = frame_.getWorldTransform().getBasis() * frame_axes_.transpose();
  const Vec3d& t = params_.rider.travel_m;
  const double travel[3] = {t.x, t.y, t.z};
  const btVector3 offset = this->offset();
  btVector3 lower, upper;
  for (int i = 0; i < 3; ++i) {
    const double u = double(relative.dot(axes.getColumn(i)));
    const double gap = travel[i] - std::fabs(double(offset[i]));
    const bool near = gap <= kStopLookaheadSteps * std::fabs(u) * dt + kStopMarginM;
    // The constraint's frames meet at the rider (follow_rider): the stops stand his offset away.
    lower[i] = near ? btScalar(-travel[i] - double(offset[i])) : kFreeLower;
    upper[i] = near ? btScalar(travel[i] - double(offset[i])) : kFreeUpper;
  }
  constraint_->setLinearLowerLimit(lower);
  constraint_->setLinearUpperLimit(upper);
}

double RiderMount::stored_energy_j(const RiderMountState& state, const Controls& controls) const {
  const btVector3 s = stretch(state, controls);
  double e = 0;
  for (int i = 0; i < 3; ++i) e += 0.5 * state.stiffness_n_per_m[i] * double(s[i]) * double(s[i]);
  return e;
}

void RiderMount::set_attached(bool attached) {
  constraint_->setEnabled(attached);
}

}  // namespace singletrack
