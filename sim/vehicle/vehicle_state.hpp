// Everything about a single-track vehicle that changes, in one value (the constant description
// is VehicleParams; MuJoCo's mjModel / mjData split). One sub-struct per part of the vehicle;
// the Bullet bodies' poses and velocities are the world's (Simulation::save keeps both).
// Each struct lists its fields once in fields(): the state hash walks that list, and a member
// left out of it fails to compile (singletrack/state_hasher.hpp). Flags sit together at the
// end of each struct so that it carries no more padding than one alignment unit.
#pragma once

#include <array>
#include <cstdint>
#include <tuple>

#include "singletrack/body.hpp"

namespace singletrack {

// One wheel: its contact, suspension, tyre and spin (the constant description is WheelParams).
struct WheelState {
  double suspension_m = 0;       // spring length, mount to hub
  double compression_m = 0;      // from full extension
  double tyre_deflection_m = 0;  // under a wheel's own mass: the tyre's radial deflection
  double load_n = 0;             // normal load
  double spin_rad_s = 0;         // + = rolling forward
  double spin_angle_rad = 0;     // for animation
  double slip_angle_rad = 0;
  double carcass_slip_rad = 0;    // the tyre's lagged slip angle (vehicle/tyre.hpp)
  double carcass_slip_ratio = 0;  // and its lagged slip ratio
  double combined_slip = 0;       // the tyre's linear forces over its friction ellipse (tyre.hpp)
  double slip_ratio = 0;
  double camber_rad = 0;  // the wheel's tilt from the ground's normal (+ = top right)
  double f_long_n = 0, f_lat_n = 0;
  double aligning_nm = 0;  // the tyre's moment about the ground's normal (+ = turning it left)
  double driveline_inertia_kg_m2 = 0;  // what turned with the wheel last step (WheelTorques)
  double rolling_n = 0;                // rolling-resistance force magnitude
  Vec3d contact_point;
  Vec3d contact_normal{0, 0, 1};
  Vec3d force;  // what the contact applies to the frame (load, tyre, rolling), N
  std::uint8_t surface = 0;
  bool contact = false;

  // On the ground and carrying load: the ray can reach the ground while the damper, extending,
  // leaves the wheel none (a rigid wheel cannot leave the ground faster than its spring extends).
  bool bears_load() const { return contact && load_n > 0; }

  auto fields() const {
    return std::tie(suspension_m, compression_m, tyre_deflection_m, load_n, spin_rad_s,
                    spin_angle_rad, slip_angle_rad, carcass_slip_rad, carcass_slip_ratio,
                    combined_slip, slip_ratio, camber_rad, f_long_n, f_lat_n, aligning_nm,
                    driveline_inertia_kg_m2, rolling_n, contact_point, contact_normal, force,
                    surface, contact);
  }
};

// Gradual leaning (vehicle/lean_filter.hpp): the filtered target roll and its rate.
struct LeanFilterState {
  double value_rad = 0;
  double rate_rad_s = 0;

  auto fields() const { return std::tie(value_rad, rate_rad_s); }
};

// The pedalling rider's legs and hub gear (vehicle/pedalling.hpp).
struct PedallingState {
  double fatigue = 0;
  double max_fatigue = 0;  // the most reached so far (the summary reports it)
  double cadence_rpm = 0;
  double crank_angle_rad = 0;
  double since_shift_s = 1e9;
  std::int64_t gear = 1;

  auto fields() const {
    return std::tie(fatigue, max_fatigue, cadence_rpm, crank_angle_rad, since_shift_s, gear);
  }
};

// The engine and gearbox (vehicle/engine.hpp).
struct EngineState {
  double rpm = 0;
  double since_shift_s = 1e9;
  std::int64_t gear = 1;
  bool engaged = false;  // the clutch (vehicle/engine.hpp: it engages and lets go with hysteresis)

  auto fields() const { return std::tie(rpm, since_shift_s, gear, engaged); }
};

// What drives the rear wheel (vehicle/drivetrain.hpp): the one of the two that the vehicle has
// holds its state; the other stays as made.
struct DrivetrainState {
  PedallingState pedalling;
  EngineState engine;
  double power_w = 0;                // what the rider or engine gives (< 0: engine braking)
  double thrust_n = 0;               // what of the rear tyre's force the drive made (+ = forward)
  double max_available_power_w = 0;  // the rider's Pm(f), or the engine's peak power
  double available_power_w = 0;      // what can be delivered at this instant (cadence, rpm)
  // The engine's inertia the rear wheel carries through the engaged clutch, kg m^2 (0: a
  // slipping clutch, a freewheel).
  double driveline_inertia_kg_m2 = 0;
  // This step the clutch took the engine up anew (it engaged, or a gear changed): the engine was
  // turning at driveline_spin_rad_s as seen at the wheel through the new gear.
  bool driveline_takes_up = false;
  double driveline_spin_rad_s = 0;

  auto fields() const {
    return std::tie(pedalling, engine, power_w, thrust_n, max_available_power_w, available_power_w,
                    driveline_inertia_kg_m2, driveline_takes_up, driveline_spin_rad_s);
  }
};

// The rider's mount (vehicle/rider_mount.hpp): the stiffness its springs act with, per frame
// axis (the file's, capped where one step would sample it badly).
struct RiderMountState {
  std::array<double, 3> stiffness_n_per_m{};

  auto fields() const { return std::tie(stiffness_n_per_m); }
};

// The stabiliser (vehicle/stabiliser.hpp): the washout's memory, the angles its rates come
// from, its torques and the work done.
struct StabiliserState {
  double roll_washout_rad = 0;  // the standing roll error the spring has forgotten
  double last_roll_rad = 0, last_pitch_rad = 0;
  double roll_nm = 0, pitch_nm = 0;  // about the frame's forward and (minus) left axes
  // Its work in the steps so far, and its torque in the last step (world axes, as applied),
  // whose work over that step the frame's new angular velocity gives.
  double work_j = 0;
  Vec3d torque_nm;
  double torque_dt_s = 0;
  bool has_last_angles = false;

  auto fields() const {
    return std::tie(roll_washout_rad, last_roll_rad, last_pitch_rad, roll_nm, pitch_nm, work_j,
                    torque_nm, torque_dt_s, has_last_angles);
  }
};

// The crash monitor (probe/crash_monitor.hpp): what the probes saw, the safe speeds of the
// present turn, the timers of the rules, the fall.
struct CrashState {
  double lean_danger = 0;               // friction needed over friction available (1 = limit)
  double bank_rad = 0;                  // the ground's rise to the bike's left at the rear wheel
  double mu = 0;                        // under the rear wheel
  double v_min_mps = 0, v_max_mps = 0;  // the safe speed range of the present turn
  double outside_safe_s = 0;            // time outside the safe speed range
  double fall_time_s = 0;               // since the fall began
  std::int64_t last_checkpoint = -1;    // the last checkpoint passed (-1: none)
  std::array<ProbePose, 4> probes{};    // the last step's height probes (tip, beyond, banks)
  std::int64_t probe_count = 0;         // 0 before the first probe
  bool falling = false;
  bool over_the_bars = false;
  bool encounter_latched = false;  // an obstacle met is handled once, until the tip clears it

  auto fields() const {
    return std::tie(lean_danger, bank_rad, mu, v_min_mps, v_max_mps, outside_safe_s, fall_time_s,
                    last_checkpoint, probes, probe_count, falling, over_the_bars,
                    encounter_latched);
  }
};

struct VehicleState {
  Controls controls;  // the controls of the present step
  LeanFilterState lean_filter;
  double lean_target_rad = 0;   // the filtered target roll
  double steer_rad = 0;         // handlebar angle, + = right (a free front: the joint's)
  double steer_rate_rad_s = 0;  // a free front's, about the head axis
  double bar_target_rad = 0;    // eq. 3's bar angle: what the rider wants
  double steer_torque_nm = 0;   // the rider's torque on the bars, + = right
  double steer_work_j = 0;      // what that torque has put into the bars since the start, J
  double yaw_rate_rad_s = 0;
  double drag_n = 0;
  double wheel_up_s = 0;  // how long a wheel has been off the ground (0: both down)
  WheelState front, rear;
  RiderMountState rider_mount;
  DrivetrainState drivetrain;
  StabiliserState stabiliser;
  CrashState crash;

  auto fields() const {
    return std::tie(controls, lean_filter, lean_target_rad, steer_rad, steer_rate_rad_s,
                    bar_target_rad, steer_torque_nm, steer_work_j, yaw_rate_rad_s, drag_n,
                    wheel_up_s, front, rear, rider_mount, drivetrain, stabiliser, crash);
  }
};

}  // namespace singletrack
