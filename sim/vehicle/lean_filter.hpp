// Gradual leaning (seed 001 sec. 3.4): the target roll follows the rider's input with a lean
// acceleration of at most max_accel, a lean rate of at most max_rate, and stops on a window of
// stop_window before the input with the deceleration alpha = omega^2 / (2 dphi), so it never
// overshoots.
#pragma once

#include "vehicle/vehicle_params.hpp"

namespace singletrack {

class LeanFilter {
 public:
  explicit LeanFilter(const LeanFilterParams& params);
  // Advances towards `input_rad` by dt; returns the filtered target roll, rad.
  double update(double input_rad, double dt);
  double value_rad() const { return value_; }
  double rate_rad_s() const { return rate_; }

 private:
  double max_accel_, max_rate_, window_;
  double value_ = 0.0;
  double rate_ = 0.0;
};

}  // namespace singletrack
