#include "vehicle/drivetrain.hpp"

#include <algorithm>
#include <cmath>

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
  const Engine::Step step =
      engine_->update(state.engine, rear_spin, controls.throttle, gear_request, dt);
  state.max_available_power_w = params_.engine->peak_power_w();
  state.available_power_w = step.available_power_w;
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
  drive_force_n(preview, controls, rear_spin, 0.0, 0.0);
  state.power_w = preview.power_w;
  state.max_available_power_w = preview.max_available_power_w;
  state.available_power_w = preview.available_power_w;
  // Both recomputed from the spin at the start of every update, before they are used.
  state.pedalling.cadence_rpm = preview.pedalling.cadence_rpm;
  state.engine.rpm = preview.engine.rpm;
}

double Drivetrain::thrust_n(double drive_force, const WheelState& rear, double mu) {
  if (!rear.contact || drive_force == 0.0) return 0.0;
  return std::clamp(drive_force, -mu * rear.load_n, mu * rear.load_n);
}

RiderEffort Drivetrain::effort(const DrivetrainState& s) const {
  if (!pedalling_) return {};
  return {s.pedalling.fatigue, params_.pedalling->easy_fraction};
}

}  // namespace singletrack
