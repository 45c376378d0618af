#include "vehicle/lean_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace singletrack {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
}

LeanFilter::LeanFilter(const LeanFilterParams& p)
    : max_accel_(p.max_accel_dps2 * kDeg),
      max_rate_(p.max_rate_dps * kDeg),
      window_(p.stop_window_deg * kDeg) {}

double LeanFilter::update(double input, double dt) {
  const double gap = input - value_;
  const double dir = gap > 0 ? 1.0 : -1.0;
  if (std::fabs(gap) < 1e-9 && std::fabs(rate_) < max_accel_ * dt) {
    value_ = input;
    rate_ = 0.0;
    return value_;
  }
  const bool closing = rate_ * gap > 0;
  if (closing && std::fabs(gap) <= window_) {
    // Stop on the window: alpha = omega^2 / (2 dphi) brings the rate to zero at the input.
    const double alpha = rate_ * rate_ / (2.0 * std::fabs(gap));
    rate_ -= dir * alpha * dt;
    if (rate_ * dir < 0) rate_ = 0.0;
    // A lean that has stopped short of the input creeps on at the allowed acceleration.
    if (rate_ == 0.0) rate_ = dir * std::min(max_accel_ * dt, max_rate_);
  } else {
    rate_ = std::clamp(rate_ + dir * max_accel_ * dt, -max_rate_, max_rate_);
  }
  const double next = value_ + rate_ * dt;
  if ((input - next) * gap <= 0) {  // reached or crossed the input
    value_ = input;
    rate_ = 0.0;
  } else {
    value_ = next;
  }
  return value_;
}

}  // namespace singletrack
