// The single-track vehicle: a frame rigid body (mass and inertia from parameters, seed 000 sec.
// 3.2), a rider body on a spring-damper mount (seed 000 sec. 4.4), and two in-line raycast
// wheels of our own, run inside Bullet's step. Every motion comes from forces: suspension and
// tyre forces at the contacts, thrust at the thrust point, drag, gyroscopic torque and the
// stabiliser's bounded torques.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "singletrack/body.hpp"
#include "singletrack/environment.hpp"
#include "singletrack/world.hpp"
#include "vehicle/engine.hpp"
#include "vehicle/lean_filter.hpp"
#include "vehicle/pedalling.hpp"
#include "vehicle/stabiliser.hpp"
#include "vehicle/vehicle_params.hpp"

class btGeneric6DofSpring2Constraint;

namespace singletrack {

// Mutable state of one wheel (its constant description is WheelParams).
struct WheelState {
  bool contact = false;
  double suspension_m = 0;    // spring length, mount to hub
  double compression_m = 0;   // from full extension
  double load_n = 0;          // normal load
  double spin_rad_s = 0;      // + = rolling forward
  double spin_angle_rad = 0;  // for animation
  double slip_angle_rad = 0;
  double carcass_slip_rad = 0;  // the tyre's lagged slip angle (vehicle/tyre.hpp)
  double slip_ratio = 0;
  double f_long_n = 0, f_lat_n = 0;
  double rolling_n = 0;  // rolling-resistance force magnitude
  std::uint8_t surface = 0;
  btVector3 contact_point{0, 0, 0};
  btVector3 contact_normal{0, 0, 1};
  btVector3 force{0, 0, 0};  // what the contact applies to the frame (load, tyre, rolling), N
};

// Everything about the vehicle that changes, for telemetry, rendering and replays.
struct VehicleState {
  double lean_target_rad = 0;  // the filtered target roll
  double steer_rad = 0;        // handlebar angle, + = right
  double power_w = 0, thrust_n = 0, drag_n = 0;
  double stabiliser_roll_nm = 0, stabiliser_pitch_nm = 0;
  double yaw_rate_rad_s = 0;
  double max_available_power_w = 0;     // the rider's Pm(f), or the engine's peak power
  double available_power_w = 0;         // what can be delivered at this instant (cadence, rpm)
  double lean_danger = 0;               // friction needed over friction available (1 = limit)
  double bank_rad = 0;                  // the ground's rise to the bike's left at the rear wheel
  double mu = 0;                        // under the rear wheel
  double v_min_mps = 0, v_max_mps = 0;  // the safe speed range of the present turn
  bool falling = false;
  WheelState front, rear;
  bool over_the_bars = false;
};

class SingleTrackBody : public Body {
 public:
  SingleTrackBody(const VehicleParams& params, World& world, const Environment& environment,
                  const StartState& start);
  ~SingleTrackBody() override;

  std::string kind() const override { return "single_track"; }
  void before_step(const Controls& controls, double) override { controls_ = controls; }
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

  const VehicleParams& params() const { return params_; }
  const VehicleState& vehicle_state() const { return state_; }
  RiderEffort effort() const override;
  double stored_energy_j() const override;
  double stabiliser_work_j() const override;
  const Pedalling* pedalling() const { return pedalling_ ? &*pedalling_ : nullptr; }
  const Engine* engine() const { return engine_ ? &*engine_ : nullptr; }
  const btRigidBody& frame() const { return *frame_; }
  const btRigidBody& rider() const { return *rider_; }

 private:
  struct Wheel;
  void pre_step(double dt);
  void place(const StartState& start);
  void probe_and_classify(double dt, const btVector3& fwd, double roll_rad);
  void start_fall();
  void reset_after_fall();
  void apply_rider_mount_springs();
  void apply_rider_mount_spring_forces(double dt);
  btVector3 rider_mount_stretch() const;  // frame axes, m: offset from the spring's equilibrium
  void apply_com_velocity_change(const btVector3& dv);
  void update_wheel(Wheel& w, const btVector3& heading_on_ground_dir, double brake,
                    double extra_load_n, double dt);
  btVector3 body_point(double x, double y, double z) const;  // body frame (rest origin) -> world
  btVector3 com_world() const;
  btVector3 com_velocity() const;

  VehicleParams params_;
  World& world_;
  Environment environment_;
  Controls controls_;
  LeanFilter lean_filter_;
  std::optional<Pedalling> pedalling_;  // the rider's legs, or
  std::optional<Engine> engine_;        // the engine
  RollWashout roll_washout_;
  VehicleState state_;
  std::vector<std::string> pending_events_;
  int pre_step_id_ = -1;
  StartState start_;
  // Scratch for the per-step probes (kept to avoid allocating every step).
  std::vector<std::pair<double, double>> probe_points_;
  std::vector<std::optional<ProbeHit>> probe_hits_;
  struct CrashState {
    bool falling = false;
    double fall_time_s = 0;
    bool encounter_latched = false;  // an obstacle met is handled once, until the tip clears it
    double outside_safe_s = 0;       // time outside the safe speed range
    int last_checkpoint = -1;
  } crash_;
  double last_roll_rad_ = 0, last_pitch_rad_ = 0;  // for the stabiliser's rates
  bool has_last_angles_ = false;
  // The stabiliser's work: done in the steps so far, and its torque in the last step, whose
  // work over that step the frame's new angular velocity gives (Bullet turns the body with it).
  double stabiliser_work_j_ = 0;
  btVector3 stabiliser_torque_{0, 0, 0};
  double stabiliser_dt_ = 0;

  std::unique_ptr<btBoxShape> frame_shape_, rider_shape_;
  std::unique_ptr<btDefaultMotionState> frame_motion_, rider_motion_;
  std::unique_ptr<btRigidBody> frame_, rider_;
  std::unique_ptr<btGeneric6DofSpring2Constraint> rider_mount_;
  btVector3 rider_rest_in_frame_;                  // rider COM at rest, frame-COM coordinates
  std::array<double, 3> rider_mount_stiffness_{};  // N/m per frame axis, as the springs act
  struct Wheel {
    const WheelParams* params;
    WheelState* state;
    btVector3 mount;     // body frame (rest origin) coordinates of the suspension mount
    double end_mass_kg;  // the share of the vehicle's mass this wheel carries at rest
  };
  Wheel front_{}, rear_{};
};

}  // namespace singletrack
