#include "vehicle/lean_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "singletrack/angles.hpp"

namespace singletrack {

LeanFilter::LeanFilter(const LeanFilterParams& p)
    : max_accel_(p.max_accel_dps2 * kRadPerDeg),
      max_rate_(p.max_rate_dps * kRadPerDeg),
      window_(p.stop_window_deg * kRadPerDeg) {}

double LeanFilter::update(LeanFilterState& state, double input, double dt) const {
  const double gap = input - state.value_rad;
  const double dir = gap > 0 ? 1.0 : -1.0;
  if (std::fabs(gap) < 1e-9 && std::fabs(state.rate_rad_s) < max_accel_ * dt) {
    state.value_rad = input;
    state.rate_rad_s = 0.0;
    return state.value_rad;
  }
  // Stop on the window: alpha = omega^2 / (2 dphi) brings the rate to zero at the input. The
  // seed brakes from the window's edge; a lean that enters it slowly (a small change of input,
  // or an input that moves on, a key held or a stick swung) would need less than the lean's own
  // acceleration to stop, and braking it then would only creep on at max_accel dt per step -- a
  // lag of up to the window that depends on the step rate. So it brakes once the stop needs at
  // least max_accel, and until then keeps accelerating: the seed's stop for a lean that arrives
  // fast, and no overshoot either way.
  const double rate_squared = state.rate_rad_s * state.rate_rad_s;
  const bool closing = state.rate_rad_s * gap > 0;
  if (closing && std::fabs(gap) <= window_ && rate_squared >= 2.0 * max_accel_ * std::fabs(gap)) {
    state.rate_rad_s -= dir * rate_squared / (2.0 * std::fabs(gap)) * dt;
    if (state.rate_rad_s * dir < 0) state.rate_rad_s = 0.0;
  } else {
    state.rate_rad_s = std::clamp(state.rate_rad_s + dir * max_accel_ * dt, -max_rate_, max_rate_);
  }
  const double next = state.value_rad + state.rate_rad_s * dt;
  if ((input - next) * gap <= 0) {  // reached or crossed the input
    state.value_rad = input;
    state.rate_rad_s = 0.0;
  } else {
    state.value_rad = next;
  }
  return state.value_rad;
}

}  // namespace singletrack
