// What the runner steps: a body (the test sphere, later the single-track vehicle) in a World.
// The runner hands it the controls of the moment before each step and reads its state after.
#pragma once

#include <any>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "singletrack/heightmap.hpp"
#include "singletrack/state_hasher.hpp"

namespace singletrack {

// The rider's controls at one instant (scenario [[input]] entries set them). Ranges are
// checked by the scenario loader.
struct Controls {
  double throttle = 0.0;  // 0..1, fraction of the power available
  double power_w = 0.0;   // fixed propulsion power, W, when power_override is set
  bool power_override = false;
  double brake_front = 0.0;  // 0..1
  double brake_rear = 0.0;   // 0..1
  double lean_deg = 0.0;     // target roll, + = lean right
  double rider_lean = 0.0;   // -1..+1, back..forward
  double gear = 0.0;         // 1..n selects a gear; 0 = automatic shifting
  // The rider's own torque on the bars about the head axis, N m, + = bars to the right (a
  // free-steering vehicle's; added to what his arms give towards eq. 3's angle).
  double steer_torque_nm = 0.0;
  // The rider's weight shifted sideways on his mount, m, + = right (Randløv and Alstrøm's
  // displacement d): his rest point in the frame moves this far, within the mount's lateral
  // travel.
  double rider_side_m = 0.0;
  // 0..1: how low the rider crouches, 0 in the vehicle file's riding position ([aero] cd,
  // frontal_area_m2), 1 down in the racing position (crouched_cd, crouched_frontal_area_m2).
  double crouch = 0.0;

  auto fields() const {
    return std::tie(throttle, power_w, power_override, brake_front, brake_rear, lean_deg,
                    rider_lean, gear, steer_torque_nm, rider_side_m, crouch);
  }
};

// Where a run starts: z comes from the terrain.
struct StartState {
  double x = 0.0;
  double y = 0.0;
  double heading_rad = 0.0;  // counter-clockwise from +x
  double speed_mps = 0.0;    // along the heading, on the ground
  // A kick at the start: lean and its rate (+ = right), the bars and their rate (+ = right).
  double roll_rad = 0.0, roll_rate_rad_s = 0.0;
  double steer_rad = 0.0, steer_rate_rad_s = 0.0;
  // After a fall: back to this start (false) or to the last checkpoint passed (true).
  bool reset_to_checkpoint = false;
};

struct BodyState {
  Vec3d position;                 // reference point, m
  Vec3d velocity;                 // m/s
  double heading_rad = 0.0;       // counter-clockwise from +x
  double roll_rad = 0.0;          // lean from the world vertical, + = right (seen from behind)
  double pitch_rad = 0.0;         // + = nose up
  double pitch_rate_rad_s = 0.0;  // + = nose rising
  bool ground_contact = false;
  // The driven wheel off the ground (carrying no load) while the body touches it: with only the
  // front down the rear turns free, as in the air.
  bool drive_wheel_up = false;
  // What a rider feels of the ground under the wheels (0 where a body does not measure it):
  // its cross slope as a roll (+ = its normal leans right) and the tyre friction there.
  double ground_roll_rad = 0.0;
  double mu = 0.0;
  // And the driven wheel's slip ratio over the one where its tyre grips most on this surface
  // (vehicle/tyre.hpp; the carcass's slip, which makes the force): past 1 it spins up and
  // slides; 0 off the ground or where none.
  double drive_grip_used = 0.0;
  // The front tyre's combined slip over the one where its ellipse's share peaks (braking and
  // cornering together): past 1 it slides and the bars lose their grip; 0 off the ground.
  double front_grip_used = 0.0;
  // The driven wheel's rim speed, its spin times its radius (what the revs tell a rider), m/s;
  // 0 where a body has none.
  double rear_rim_speed_mps = 0.0;
  // The level of the vehicle's pitch assist, 0..1 (0: off, or none): what the rider's weight
  // does in the air. With it on the assist turns the bike towards the pitch his lean asks
  // (forward: nose down); with it off only his weight's own motion on the mount turns the bike,
  // and the other way (forward: nose up, docs/PHYSICS.md).
  double pitch_assist = 0.0;
};

// Where a rigid part of a body is, for drawing: position and unit quaternion (world frame).
struct RigidPose {
  Vec3d position;
  double qx = 0, qy = 0, qz = 0, qw = 1;
};

struct WheelPose {
  Vec3d hub;  // world position of the hub, m
  double radius_m = 0;
  double spin_angle_rad = 0;  // accumulated rotation, + = rolling forward
  bool contact = false;
  Vec3d contact_point;  // where the wheel touches (valid with contact), m
  Vec3d force_n;        // what that contact applies: load, tyre forces, rolling, N
};

// One vertical probe of the step (seed 001 sec. 6.2: tip, beyond, banking probes).
struct ProbePose {
  double x = 0, y = 0;  // where it looked, m
  bool hit = false;
  double z = 0;  // the highest surface there, m

  auto fields() const { return std::tie(x, y, hit, z); }
};

// Everything a renderer needs to draw a body at one instant; it only reads this.
struct BodyPose {
  RigidPose frame;  // the main body (the sphere; the bike's frame)
  // The frame body's centre of mass in the vehicle's body frame (x forward of the rear tyre's
  // ground contact at rest, z up), m: where a bike model's origin is relative to `frame`.
  Vec3d frame_com;
  bool has_rider = false;
  RigidPose rider;                // the rider's body
  std::vector<WheelPose> wheels;  // front first
  double steer_rad = 0;           // handlebar angle, + = right
  double crank_angle_rad = 0;     // pedals (bicycle)
  double lean_target_rad = 0;     // the filtered target roll
  // The rider's weight: his lean control (-1..+1, back..forward) and where his body is against
  // where he sits at rest, in the frame's body axes (x forward, y left, z up), m.
  double rider_lean = 0;
  Vec3d rider_shift;
  double crouch = 0;  // how low he crouches, 0..1 (the drag's position, Controls::crouch)
  // The torques that turn and hold the bike, N m: the rider's on the bars about the head axis
  // (+ = bars to the right) and the stabiliser assist's about roll and pitch (0 with it off).
  double steer_torque_nm = 0;
  double assist_roll_nm = 0, assist_pitch_nm = 0;
  bool falling = false;
  std::vector<ProbePose> probes;  // the last step's height probes
};

// How tired a rider is and the effort that tires no further (the pedalling rider, seed 001
// sec. 2.7); an engine never tires: fatigue 0, every throttle sustainable.
struct RiderEffort {
  double fatigue = 0.0;               // F, 0..1
  double sustainable_throttle = 1.0;  // the share of the available power that does not tire
  // The throttle at which the engaged engine neither drives nor brakes the wheel (its drive
  // balances its drag): under it the closed part brakes the rear through its tyre. 0 where
  // nothing brakes (pedals, a slipping clutch).
  double neutral_throttle = 0.0;
};

// What a controller that plans its speed may know of the tyres' grip (vehicle/tyre.hpp): the
// friction ellipse's axes per newton of load are mu (N / N0)^-q for drive and brake and
// lateral_friction_ratio times that for the side force, N0 the wheel's load at rest. A body
// without tyres (the sphere) grips as the surface's mu alike every way.
struct TyreGrip {
  double lateral_friction_ratio = 1.0;
  double load_sensitivity = 0.0;  // q
};

// A parameter a player may tune live (play's tuning panel): its vehicle-file key (dotted, with
// [i] for an array element), value, sane range and unit.
struct Tunable {
  std::string key;
  double value = 0, min = 0, max = 0;
  std::string unit;
};

// Effective physical parameters of a run, by name, for the summary (sorted by name).
using ParamList = std::map<std::string, double>;

class Body {
 public:
  virtual ~Body() = default;
  virtual std::string kind() const = 0;
  // Applies the controls of this instant (forces, targets) before Bullet steps.
  virtual void before_step(const Controls& controls, double dt) = 0;
  // Updates derived state after Bullet stepped.
  virtual void after_step(double dt) = 0;
  virtual BodyState state() const = 0;
  virtual void effective_params(ParamList& out) const = 0;

  // Telemetry columns of the body's own, after the common ones: numeric, then text.
  virtual void telemetry_columns(std::vector<std::string>& /*numeric*/,
                                 std::vector<std::string>& /*text*/) const {}
  virtual void telemetry_values(std::vector<double>& /*numeric*/,
                                std::vector<std::string>& /*text*/) const {}
  // Events the body raised during the last step ("over_the_bars", ...), then forgotten.
  virtual std::vector<std::string> take_events() { return {}; }
  // The pose for drawing.
  virtual BodyPose pose() const = 0;
  virtual RiderEffort effort() const { return {}; }
  virtual TyreGrip tyre_grip() const { return {}; }
  // Energy the body holds that its rigid bodies' motion does not show, J: a bike's wheel spin,
  // its suspension springs and the rider's mount springs. With the rigid bodies' kinetic and
  // potential energy it is what coasting may not increase (the chaos campaign's rule).
  virtual double stored_energy_j() const { return 0.0; }
  // Work the stabiliser (seed 000 sec. 4.3: a motor to the static environment) has done on the
  // body since it was made, J. It is an actuator, as the drive is: holding a stopped bike at its
  // lean it lifts it, and what it puts in is not energy the physics made up.
  virtual double stabiliser_work_j() const { return 0.0; }
  // Work the rider's steer torque has done on the bars since the body was made, J (a free
  // front's: he is an actuator too).
  virtual double rider_steer_work_j() const { return 0.0; }
  // Puts the body back at the last checkpoint passed (or the start), at rest, upright.
  virtual void reset_to_checkpoint() {}
  // The parameters play's tuning panel offers, and setting one (false: not a tunable key or
  // outside its range).
  virtual std::vector<Tunable> tunables() const { return {}; }
  virtual bool set_tunable(const std::string& /*key*/, double /*value*/) { return false; }

  // The body's own state beyond its rigid bodies' poses and velocities (which the world holds):
  // hashed field by field, saved as one value and put back (Simulation::save / restore). A body
  // with no state of its own (the sphere) hashes and keeps nothing.
  virtual void hash_state(StateHasher& /*hasher*/) const {}
  virtual std::any save_state() const { return {}; }
  virtual void restore_state(const std::any& /*saved*/) {}
};

}  // namespace singletrack
