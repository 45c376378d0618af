#include "vehicle/drivetrain.hpp"

#include <algorithm>
#include <cmath>

#include "singletrack/angles.hpp"

namespace singletrack {

Drivetrain::Drivetrain(const VehicleParams& params) : params_(params) {
  if (params.pedalling) pedalling_.emplace(*params.pedalling);
  if (params.engine) engine_.emplace(*params.engine);
}

DrivetrainState Drivetrain::initial_state() const {
  DrivetrainState s;
  if (pedalling_) s.pedalling = pedalling_->initial_state();
  if (engine_) s.engine = engine_->initial_state();
  return s;
}

double Drivetrain::drive_force_n(DrivetrainState& state, const Controls& controls, double rear_spin,
                                 double speed, double dt) const {
  const double cb = params_.drive.drivetrain_efficiency;
  const double v_floor = std::max(speed, params_.drive.min_speed_mps);
  const int gear_request = int(std::lround(controls.gear));
  if (pedalling_) {
    const Pedalling::Step step =
        pedalling_->update(state.pedalling, rear_spin, controls.throttle, controls.power_override,
                           controls.power_w, gear_request, dt);
    state.power_w = step.power_w;
    state.max_available_power_w = step.max_available_power_w;
    state.available_power_w = step.available_power_w;
    return step.power_w * cb / v_floor;
  }
  const bool was_coupled = state.driveline_inertia_kg_m2 > 0;
  const std::int64_t was_gear = state.engine.gear;
  const double was_rad_s = state.engine.rpm / kRadPerSToRpm;
  const Engine::Step step = engine_->update(state.engine, rear_spin, speed / params_.rear.radius_m,
                                            controls.throttle, gear_request, dt);
  state.max_available_power_w = params_.engine->peak_power_w();
  state.available_power_w = step.available_power_w;
  // The engaged clutch carries the engine's inertia, ratio^2 times, on the wheel; where it takes
  // the engine up anew, the engine was turning at its old speed (vehicle/wheel.hpp merges them).
  // A fixed power (power_override) stands for the whole drive: no engine turns with the wheel.
  const double ratio = step.wheel_torque_factor;
  const bool coupled = step.coupled && !controls.power_override;
  state.driveline_inertia_kg_m2 =
      coupled ? params_.engine->rotating_inertia_kg_m2 * ratio * ratio : 0.0;
  state.driveline_takes_up = coupled && (!was_coupled || state.engine.gear != was_gear);
  // The engine turns the way the wheel does: rolling back in gear, backwards (vehicle/engine.cpp);
  // a wheel rolling back onto a slipping clutch takes the engine up that way too, at the speed
  // it had, not against it (the take-up slows the wheel, the clutch holds, no chatter).
  state.driveline_spin_rad_s = (rear_spin < 0 ? -1.0 : 1.0) * was_rad_s / ratio;
  if (controls.power_override) {
    state.power_w = controls.power_w;
    return controls.power_w * cb / v_floor;
  }
  // Torque through the gearbox to the rear wheel: F = T ratio CB / R.
  state.power_w = step.power_w;
  return step.torque_nm * step.wheel_torque_factor * cb / params_.rear.radius_m;
}

void Drivetrain::show_instant(DrivetrainState& state, const Controls& controls,
                              double rear_spin) const {
  DrivetrainState preview = state;
  // At a start the wheel rolls at the bike's speed.
  drive_force_n(preview, controls, rear_spin, std::fabs(rear_spin) * params_.rear.radius_m, 0.0);
  state.power_w = preview.power_w;
  state.max_available_power_w = preview.max_available_power_w;
  state.available_power_w = preview.available_power_w;
  // Both recomputed from the spin at the start of every update, before they are used.
  state.pedalling.cadence_rpm = preview.pedalling.cadence_rpm;
  state.engine.rpm = preview.engine.rpm;
  state.engine.engaged = preview.engine.engaged;
  state.driveline_inertia_kg_m2 = preview.driveline_inertia_kg_m2;
  state.driveline_takes_up = false;  // at a start the engine already turns with the wheel
}

double Drivetrain::free_engine_energy_j(const DrivetrainState& s) const {
  if (!engine_ || s.driveline_inertia_kg_m2 > 0) return 0.0;
  const double w = s.engine.rpm / kRadPerSToRpm;
  return 0.5 * params_.engine->rotating_inertia_kg_m2 * w * w;
}

RiderEffort Drivetrain::effort(const DrivetrainState& s) const {
  if (engine_) {
    RiderEffort e;
    e.neutral_throttle = engine_->neutral_throttle(s.engine);
    return e;
  }
  if (!pedalling_) return {};
  return {s.pedalling.fatigue, params_.pedalling->easy_fraction};
}

}  // namespace singletrack
