// The constant description of a single-track vehicle (bicycle or motocross bike with its
// rider): plain data, read and validated from content/vehicles/<name>.toml by
// vehicle/vehicle_read through the parameter table (vehicle/vehicle_param_table), where each
// field's key, unit, range and meaning are declared. Body coordinates: x forward,
// y left, z up, origin at the rear tyre's ground contact with the bike upright at rest.
#pragma once

#include <optional>
#include <string>

#include "singletrack/body.hpp"
#include "vehicle/drivetrain_params.hpp"

namespace singletrack {

struct Vec2 {
  double x = 0, z = 0;  // forward, up (body frame, at rest), m
};

struct WheelParams {
  double radius_m = 0;
  double spin_inertia_kg_m2 = 0;   // about the axle
  double suspension_length_m = 0;  // spring length at full extension, m
  double suspension_travel_m = 0;  // how far it can compress from full extension, m
  double spring_n_per_m = 0;
  double spring_preload_n = 0;           // spring force already at full extension, N
  double damping_n_s_per_m = 0;          // on the compression rate
  double rebound_damping_n_s_per_m = 0;  // on the extension rate
  double max_brake_torque_nm = 0;        // at brake input 1
  // Free-steering vehicles (a [front_assembly]) carry each wheel's mass on the body that holds
  // it: the rear on the frame, the front on the front assembly.
  double mass_kg = 0;
  double diametral_inertia_kg_m2 = 0;  // about a diameter (the disc's roll and yaw axes)
  // The share of the mass of the body that carries the wheel (a prescribed-steering vehicle's
  // frame; a free-steering one's frame for the rear, its front assembly for the front, each
  // with its wheel) that moves with the wheel on its suspension (vehicle/unsprung_hub), over the
  // tyre's own vertical spring and damper. 0: the wheel rides rigidly on its body and tyre and
  // suspension act as one spring.
  double unsprung_mass_kg = 0;
  double tyre_stiffness_n_per_m = 0;   // the tyre's radial stiffness under the hub
  double tyre_damping_n_s_per_m = 0;   // and its damping
  double tyre_deflection_limit_m = 0;  // where the rim meets the ground: past it a rigid stop
  bool has_unsprung_mass() const { return unsprung_mass_kg > 0; }
};

struct TyreParams {
  // The tyre law of vehicle/tyre.hpp; every coefficient is per unit load at the wheel's load at
  // rest, scaled by the load sensitivity.
  double cornering_stiffness_per_rad = 0;  // side force per unit load per radian of slip angle
  double camber_stiffness_per_rad = 0;     // side force per unit load per radian of camber
  double longitudinal_stiffness = 0;       // longitudinal force per unit load per unit slip ratio
  double slip_min_speed_mps = 0;           // below this the slip denominators are floored
  double relaxation_length_m = 0;          // rolled to build 63 % of a new slip angle's side force
  double longitudinal_relaxation_length_m = 0;  // the same for a new slip ratio's drive or brake
  double lateral_friction_ratio = 1;  // the friction ellipse's side axis over its long one
  double shape_factor = 1;            // Magic Formula C, [1, 2)
  double curvature_factor = 0;        // Magic Formula E, <= 1
  double load_sensitivity = 0;        // q: coefficients scale as (N / N0)^-q
  double pneumatic_trail_m = 0;       // the side force's lever behind the contact, small slip
};

struct SteeringParams {
  double wheelbase_m = 0;
  double head_angle_deg = 0;  // steering axis from the horizontal (seed 001 table 2.1)
  double trail_m = 0;         // prescribed steering only; a front assembly's follows from it
  double steer_lock_deg = 0;
  double cs = 0, cn = 0, cy = 0;  // seed 000 eq. 3 gains, m/s
  double min_speed_mps = 0;       // speed floor in eq. 3 (it divides by v)
};

struct LeanFilterParams {
  double max_accel_dps2 = 0;   // seed 001 sec. 3.4: 150 deg/s^2
  double max_rate_dps = 0;     // 50 deg/s
  double stop_window_deg = 0;  // 5 deg
};

struct StabiliserAxis {
  bool enabled = true;
  double spring_nm_per_rad = 0;
  double damping_nm_s_per_rad = 0;
  double max_torque_nm = 0;
  double assist = 1;  // 0..1: the share of the torque applied (0: off)
};

struct StabiliserParams {
  StabiliserAxis roll, pitch;
  double rider_lean_pitch_deg = 0;  // pitch target offset at rider_lean = +1 (nose down)
  double roll_washout_m = 0;        // travel over which a standing roll error is forgotten
  double landing_blend_m = 0;       // in the air: below this height the pitch turns to the ground
  // Below this speed a foot goes down: the roll axis holds the bike at full strength whatever
  // its assist, fading to nothing at this speed (0: no foot).
  double foot_down_speed_mps = 0;
};

struct BodyPart {
  double mass_kg = 0;
  Vec2 com;                     // at rest
  Vec3d inertia_kg_m2;          // moments about its COM, body axes (roll, pitch, yaw)
  double inertia_xz_kg_m2 = 0;  // the inertia tensor's xz element, body axes (a front assembly's)
  Vec3d half_size_m;            // collision box half sizes
};

// The front assembly of a free-steering vehicle: fork, bars and front hub, one body on the head
// axis; the front wheel's mass rides on it. The rider's arms turn the bars towards eq. 3's
// angle with a finite stiffness, damping and torque.
struct FrontAssemblyParams {
  BodyPart body;
  double fork_offset_m = 0;  // the front hub's distance ahead of the steering axis
  double arm_stiffness_nm_per_rad = 0;
  double arm_damping_nm_s_per_rad = 0;
  double arm_max_torque_nm = 0;
};

struct RiderParams {
  BodyPart body;
  Vec3d spring_n_per_m;  // linear spring of the rider's mount, per body axis
  Vec3d damping_n_s_per_m;
  Vec3d travel_m;           // +- limit of the mount along each axis
  double lean_shift_m = 0;  // rider_lean +1 moves the rest position this far forward
  // He keeps this share of the front wheel's static load under drive (vehicle/wheelie_guard.hpp;
  // 0: he lets the front lift).
  double front_keep_share = 0;
  // With a wheel off the ground he points the front along the direction of travel, turning the
  // bars no further than this from straight.
  double air_bar_max_deg = 0;
  // A wheel off the ground longer than this is one he rides as in the air: his lean target
  // stands on the bike's roll until both wheels are down (a tyre's hop over a ripple is shorter).
  double air_feel_s = 0;
};

struct DriveParams {
  double drivetrain_efficiency = 0;  // CB, seed 001 sec. 2.5.1
  Vec2 thrust_point;                 // where the propulsion force acts, body frame at rest
  double min_speed_mps = 0;          // floor of v in F = P CB / v
  // Fraction of the rear load transfer under thrust that the swingarm and chain carry instead
  // of the rear spring (100 % = no squat).
  double anti_squat = 0;
};

// Air drag, seed 001 sec. 2.5.4 and table 2.4: the file's riding position and the rider
// crouched low (the racing position), between which Controls::crouch moves him.
struct AeroParams {
  double cd = 0;  // seed 001 table 2.4
  double frontal_area_m2 = 0;
  double crouched_cd = 0;
  double crouched_frontal_area_m2 = 0;
  // Cd S in m^2 at a crouch of 0 (riding position) .. 1 (crouched): both the coefficient and
  // the area change as the torso comes down, so their product is blended.
  double drag_area_m2(double crouch) const {
    const double upright = cd * frontal_area_m2, low = crouched_cd * crouched_frontal_area_m2;
    return upright + (low - upright) * crouch;
  }
};

struct CrashParams {
  double pitch_over_deg = 0;  // nose-down pitch with the rear wheel airborne: over the bars
  double loop_out_deg = 0;    // nose-up pitch on the rear wheel alone: off the back
  double fall_over_deg = 0;   // lean from the ground's normal: on its side, fallen over
  // Seed 001 sec. 6.2.2 encounter rules (probe/crash_rules.hpp).
  double step_height_m = 0;
  bool drop_rule = true;
  double drop_height_m = 0;
  double glancing_angle_deg = 0;
  double bounce_max_speed_mps = 0;
  double probe_ahead_m = 0;         // the two side probes: this far ahead of the tip ...
  double probe_side_angle_deg = 0;  // ... at +- this angle
  double bank_probe_offset_m = 0;   // banking from heights this far either side of the rear wheel
  // What the encounters do (impulses on the bodies, never a teleport).
  double slowdown_speed_factor = 0;      // keeps this share of its speed along the obstacle
  double slowdown_shift_mps = 0;         // and is pushed away from it at this speed
  double bounce_restitution = 0;         // gives back this share of its speed into it
  double fall_bounce_min_speed_mps = 0;  // a bounce at least this fast starts a fall
  double sideslip_grace_s = 0;           // outside the safe speeds this long: sideslip
  double fall_duration_s = 0;            // tumbling before the reset (seed 001 sec. 6.2.2: 3 s)
  double checkpoint_radius_m = 0;        // a checkpoint counts as passed within this distance
};

struct VehicleParams {
  std::string name;
  BodyPart frame;
  RiderParams rider;
  WheelParams front, rear;
  TyreParams tyre;
  SteeringParams steering;
  LeanFilterParams lean_filter;
  StabiliserParams stabiliser;
  DriveParams drive;
  AeroParams aero;
  CrashParams crash;
  // Exactly one source of propulsion.
  std::optional<PedallingParams> pedalling;
  std::optional<EngineParams> engine;
  // A steering front on its own body (absent: the bars are set by eq. 3 on the frame).
  std::optional<FrontAssemblyParams> front_assembly;
  // No [rider]: the rider is rigidly part of the frame (the benchmark bicycle's rear body).
  bool has_rider = true;

  // Every body and, on a free-steering vehicle, the wheels.
  double total_mass_kg() const;
  // Combined centre of mass at rest (body frame).
  Vec2 com() const;
  // Caster angle lambda (steering axis from the vertical): the complement of the head angle.
  double caster_rad() const;
  // Ground trail: given on a prescribed-steering vehicle; from the front wheel's radius, the
  // steering axis and the fork offset on a free-steering one,
  //   c = (R sin(lambda) - d) / cos(lambda).
  double trail_m() const;
};

}  // namespace singletrack
