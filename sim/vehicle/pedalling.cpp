#include "vehicle/pedalling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "singletrack/angles.hpp"

namespace singletrack {

double max_available_power_w(const PedallingParams& p, double f) {
  f = std::clamp(f, 0.0, 1.0);
  if (f < 0.5) return 2.0 * f * (p.p_med_w - p.p_max_w) + p.p_max_w;
  return 2.0 * (f - 0.5) * (p.p_min_w - p.p_med_w) + p.p_med_w;
}

double cadence_factor(const PedallingParams& p, double cadence_rpm) {
  const double c = std::fabs(cadence_rpm);
  const double peak = p.cadence_peak_rpm;
  if (c < peak) return 0.5 + 0.25 * (1.0 - std::cos(std::numbers::pi * c / peak));
  if (c <= 2.0 * peak) return 0.5 * (1.0 - std::cos(std::numbers::pi * c / peak));
  return 0.0;
}

Pedalling::Pedalling(const PedallingParams& params) : p_(params) {}

PedallingState Pedalling::initial_state() const {
  PedallingState s;
  s.gear = std::int64_t(p_.hub_ratios.size());
  return s;
}

Pedalling::Step Pedalling::update(PedallingState& state, double rear_spin, double throttle,
                                  bool power_override, double power_w, int requested_gear,
                                  double dt) const {
  int gear = int(state.gear);
  const int gears = int(p_.hub_ratios.size());
  const double wheel_rpm = rear_spin * kRadPerSToRpm;
  state.since_shift_s += dt;
  if (requested_gear >= 1) {
    gear = std::min(requested_gear, gears);
  } else if (state.since_shift_s >= p_.min_shift_interval_s) {
    // Automatic: the gear whose cadence is nearest the best one, if clearly nearer.
    int best = gear;
    double best_gap =
        std::fabs(std::fabs(wheel_rpm / p_.overall_ratio(gear)) - p_.cadence_peak_rpm);
    for (int g = 1; g <= gears; ++g) {
      const double gap =
          std::fabs(std::fabs(wheel_rpm / p_.overall_ratio(g)) - p_.cadence_peak_rpm);
      if (gap + p_.auto_shift_band_rpm < best_gap) best = g, best_gap = gap;
    }
    if (best != gear) gear = best, state.since_shift_s = 0.0;
  }
  state.gear = gear;
  state.cadence_rpm = wheel_rpm / p_.overall_ratio(gear);
  state.crank_angle_rad = std::remainder(
      state.crank_angle_rad + state.cadence_rpm / kRadPerSToRpm * dt, 2.0 * std::numbers::pi);

  Step s;
  s.max_available_power_w = max_available_power_w(p_, state.fatigue);
  s.available_power_w = s.max_available_power_w * cadence_factor(p_, state.cadence_rpm);
  s.power_w = power_override ? power_w : std::clamp(throttle, 0.0, 1.0) * s.available_power_w;

  // Fatigue (seed 001 sec. 2.7): rises while more than easy_fraction of the available power is
  // used -- at fatigue_rise_per_s at full effort, in proportion to the excess below that -- and
  // recovers at fatigue_recovery_per_s otherwise.
  const double share =
      s.available_power_w > 0 ? s.power_w / s.available_power_w : (s.power_w > 0 ? 1.0 : 0.0);
  if (share > p_.easy_fraction)
    state.fatigue += p_.fatigue_rise_per_s *
                     std::min(1.0, (share - p_.easy_fraction) / (1.0 - p_.easy_fraction)) * dt;
  else
    state.fatigue -= p_.fatigue_recovery_per_s * dt;
  state.fatigue = std::clamp(state.fatigue, 0.0, 1.0);
  state.max_fatigue = std::max(state.max_fatigue, state.fatigue);
  return s;
}

}  // namespace singletrack
