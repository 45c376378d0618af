#include "vehicle/engine.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "singletrack/angles.hpp"

namespace singletrack {

Engine::Engine(const EngineParams& params) : p_(params) {}

EngineState Engine::initial_state() const {
  EngineState s;
  s.rpm = p_.idle_rpm;
  return s;
}

Engine::Step Engine::update(EngineState& state, double rear_spin, double road_spin, double throttle,
                            int requested_gear, double dt) const {
  int gear = int(state.gear);
  const int gears = int(p_.gear_ratios.size());
  throttle = std::clamp(throttle, 0.0, 1.0);
  state.since_shift_s += dt;
  auto rpm_in = [&](double spin, int g) {
    return std::fabs(spin) * kRadPerSToRpm * p_.overall_ratio(g);
  };
  if (requested_gear >= 1) {
    gear = std::min(requested_gear, gears);
  } else if (state.since_shift_s >= p_.min_shift_interval_s) {
    // Automatic: up past shift_up_rpm, down under shift_down_rpm -- of the engine turning with
    // a wheel that rolls at the bike's speed. A rider shifts for the road, not for the revs of
    // a rear wheel spinning free: read from its spin, a throttle held in the air (a whoop, a
    // jump) took the unloaded wheel up through the gears, and it landed turning at 32 m/s in
    // fifth under a bike at 3.7 m/s, its grip gone to the spin for half a second.
    const double now = rpm_in(road_spin, gear);
    if (now > p_.shift_up_rpm && gear < gears)
      ++gear, state.since_shift_s = 0.0;
    else if (now < p_.shift_down_rpm && gear > 1)
      --gear, state.since_shift_s = 0.0;
  }
  state.gear = gear;
  const double coupled_rpm = rpm_in(rear_spin, gear);
  // The clutch takes up at clutch_rpm and lets go under idle_rpm: engaged, the engine turns with
  // the wheel down to its idle (lugging, it still pulls). Engaging and letting go at the one
  // speed, a wheel that the engine's inertia slowed as it took up let go again at once.
  state.engaged = state.engaged ? coupled_rpm >= p_.idle_rpm : coupled_rpm >= p_.clutch_rpm;
  const bool slipping = !state.engaged;
  // A slipping clutch holds the engine at clutch_rpm while driving; closed, it idles.
  state.rpm = slipping ? (throttle > 0 ? p_.clutch_rpm : p_.idle_rpm) : coupled_rpm;

  const double drive =
      coupled_rpm >= p_.rev_limit_rpm ? 0.0 : throttle * p_.full_torque_nm(state.rpm);
  // Engine braking: the closed part of the throttle drags the wheel through the engaged clutch,
  // against the way the wheel turns. A bike rolling backwards down a hill in gear turns the
  // engine backwards, and the drag holds it back too (read from the spin's size alone, it pushed
  // such a bike faster downhill: a chaos episode gained 1 kJ coasting).
  // (A slipping clutch leaves the engine turning forwards at its own speed.)
  const double turning = !slipping && rear_spin < 0 ? -1.0 : 1.0;
  const double drag =
      slipping ? 0.0 : (1.0 - throttle) * p_.engine_brake_nm_per_krpm * state.rpm / 1000.0;
  const double torque = drive - turning * drag;

  Step s;
  s.torque_nm = torque;
  s.wheel_torque_factor = p_.overall_ratio(gear);
  // Power into the drivetrain: the torque times the engine's turning speed, signed.
  s.power_w = torque * turning * state.rpm / kRadPerSToRpm;
  s.coupled = !slipping;
  s.available_power_w = (coupled_rpm >= p_.rev_limit_rpm ? 0.0 : p_.full_torque_nm(state.rpm)) *
                        state.rpm / kRadPerSToRpm;
  return s;
}

double Engine::neutral_throttle(const EngineState& state) const {
  // throttle T_full = (1 - throttle) drag (Engine::update): the drive balances the drag.
  if (!state.engaged || state.rpm >= p_.rev_limit_rpm) return 0.0;
  const double drag = p_.engine_brake_nm_per_krpm * state.rpm / 1000.0;
  const double full = p_.full_torque_nm(state.rpm);
  // Past the torque curve's end (full < 0) even a wide-open throttle cannot balance the drag:
  // the most it can give is all of it.
  return drag + full > 0 ? std::min(drag / (drag + full), 1.0) : 0.0;
}

}  // namespace singletrack
