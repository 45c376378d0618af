// The single-track vehicle: a frame rigid body (mass and inertia from parameters, seed 000 sec.
// 3.2), a rider body on his mount (seed 000 sec. 4.4) unless he is part of the frame, a front
// assembly on its steering joint where the vehicle file has one (vehicle/front_assembly; else
// eq. 3 sets the bars on the frame), and two in-line raycast wheels of our own, run inside
// Bullet's step. Every motion comes from forces: suspension and tyre forces at the contacts,
// thrust at the thrust point, drag, the wheels' gyroscopic torques, the rider's steer torque
// and the stabiliser's bounded, assist-scaled torques. Its parts each have their own file:
// vehicle/wheel, vehicle/rider_mount, vehicle/front_assembly, vehicle/drivetrain,
// vehicle/stabiliser, probe/crash_monitor; what changes is VehicleState
// (vehicle/vehicle_state.hpp), one value.
#pragma once

#include <any>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "probe/crash_monitor.hpp"
#include "singletrack/body.hpp"
#include "singletrack/environment.hpp"
#include "singletrack/world.hpp"
#include "vehicle/drivetrain.hpp"
#include "vehicle/front_assembly.hpp"
#include "vehicle/lean_filter.hpp"
#include "vehicle/mass_properties.hpp"
#include "vehicle/part_shape.hpp"
#include "vehicle/rider_mount.hpp"
#include "vehicle/stabiliser.hpp"
#include "vehicle/vehicle_bodies.hpp"
#include "vehicle/vehicle_params.hpp"
#include "vehicle/vehicle_state.hpp"
#include "vehicle/wheel.hpp"

namespace singletrack {

class SingleTrackBody : public Body {
 public:
  SingleTrackBody(const VehicleParams& params, World& world, const Environment& environment,
                  const StartState& start);
  ~SingleTrackBody() override;

  std::string kind() const override { return "single_track"; }
  void before_step(const Controls& controls, double) override { state_.controls = controls; }
  void after_step(double) override {}
  BodyState state() const override;
  BodyPose pose() const override;
  void reset_to_checkpoint() override;
  std::vector<Tunable> tunables() const override;
  bool set_tunable(const std::string& key, double value) override;
  void effective_params(ParamList& out) const override;
  void telemetry_columns(std::vector<std::string>& numeric,
                         std::vector<std::string>& text) const override;
  void telemetry_values(std::vector<double>& numeric,
                        std::vector<std::string>& text) const override;
  std::vector<std::string> take_events() override;
  void hash_state(StateHasher& hasher) const override { hash_fields(hasher, state_); }
  std::any save_state() const override { return state_; }
  void restore_state(const std::any& saved) override;

  const VehicleParams& params() const { return params_; }
  const VehicleState& vehicle_state() const { return state_; }
  RiderEffort effort() const override { return drivetrain_.effort(state_.drivetrain); }
  TyreGrip tyre_grip() const override {
    return {params_.tyre.lateral_friction_ratio, params_.tyre.load_sensitivity};
  }
  double stored_energy_j() const override;
  double stabiliser_work_j() const override;
  double rider_steer_work_j() const override { return state_.steer_work_j; }
  const btRigidBody& frame() const { return *frame_; }
  const btRigidBody* rider() const { return rider_.get(); }
  const FrontAssembly* front_assembly() const { return front_assembly_.get(); }
  // A wheel's own mass on its suspension (null: it rides rigidly on the frame).
  const UnsprungHub* hub(bool front) const { return front ? front_hub_.get() : rear_hub_.get(); }
  // A free front's steering joint: how far apart the solver lets it come (none: no joint).
  std::optional<FrontAssembly::JointDrift> steering_joint_drift() const {
    if (!front_assembly_) return std::nullopt;
    return front_assembly_->joint_drift(body_frame());
  }

 private:
  void pre_step(double dt);
  // body: the frame's body frame this step; speed_mps: the frame's speed.
  void steer(const BodyFrame& body, const BodyState& pose, double speed_mps, double dt);
  // The drivetrain's torque on the rear wheel this step, N m (the rider's wheelie guard applied).
  double drive_torque_nm(const BodyFrame& body, double speed_mps, double dt);
  // What of the rear tyre's force the drive made (thrust_n), and its line moved from the contact
  // to the thrust point (seed 000 sec. 4.2) by a couple on the frame.
  void apply_thrust_line(const BodyFrame& body, double drive_torque_nm);
  // Under the wheels at rest, + = uphill (the wheelie guard's).
  double ground_slope_rad(const BodyFrame& body) const;
  void apply_drag_and_gyroscopic(const WheelCarrier& front, const WheelCarrier& rear);
  void place(const StartState& start);
  void reset_after_fall();
  BodyFrame body_frame() const {
    return BodyFrame(*frame_, frame_com_, frame_axes_.axes, frame_axes_.identity);
  }
  VehicleBodies bodies() const;
  btVector3 com_world() const { return bodies().com_position(); }
  btVector3 com_velocity() const { return bodies().com_velocity(); }
  // Where each wheel hangs this step (vehicle/wheel.hpp).
  WheelCarrier front_carrier(const BodyFrame& body, double zeta) const;
  WheelCarrier rear_carrier(const BodyFrame& body) const;

  VehicleParams params_;
  World& world_;
  Environment environment_;
  StartState start_;
  VehicleState state_;
  std::vector<std::string> pending_events_;
  int pre_step_id_ = -1;

  // Where the frame's and the rider's centres of mass sit in body coordinates, and the frame
  // body's mass and principal axes (with the rear wheel on a free-steering vehicle).
  btVector3 frame_com_, rider_com_;
  MassProperties frame_mass_;
  PrincipalAxes frame_axes_;
  std::unique_ptr<PartShape> frame_shape_;
  std::unique_ptr<btBoxShape> rider_shape_;
  std::unique_ptr<btRigidBody> frame_, rider_;
  std::unique_ptr<FrontAssembly> front_assembly_;
  // The wheels' own masses on their suspensions, where they have them (vehicle/unsprung_hub).
  std::unique_ptr<UnsprungHub> front_hub_, rear_hub_;

  // The parts (constant but for what live tuning changes in params_).
  LeanFilter lean_filter_;
  Wheel front_, rear_;
  std::unique_ptr<RiderMount> rider_mount_;
  Drivetrain drivetrain_;
  // The rear tyre's combined slip at its peak grip (vehicle/tyre.hpp), from the tyre's shape: a
  // bisection, kept rather than found each step (no tyre key is tuned live).
  double tyre_peak_combined_slip_;
  Stabiliser stabiliser_;
  CrashMonitor crash_monitor_;
};

}  // namespace singletrack
