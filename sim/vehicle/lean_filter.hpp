// Gradual leaning (seed 001 sec. 3.4): the target roll follows the rider's input with a lean
// acceleration of at most max_accel, a lean rate of at most max_rate, and stops on a window of
// stop_window before the input with the deceleration alpha = omega^2 / (2 dphi), so it never
// overshoots. A lean slow enough to stop at less than max_accel keeps accelerating inside the
// window until the stop needs max_accel: a small or moving input is followed without a lag.
#pragma once

#include "vehicle/vehicle_params.hpp"
#include "vehicle/vehicle_state.hpp"

namespace singletrack {

class LeanFilter {
 public:
  explicit LeanFilter(const LeanFilterParams& params);
  // Advances `state` towards `input_rad` by dt; returns the filtered target roll, rad.
  double update(LeanFilterState& state, double input_rad, double dt) const;

 private:
  double max_accel_, max_rate_, window_;
};

}  // namespace singletrack
