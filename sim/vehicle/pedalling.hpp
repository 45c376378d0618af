// The pedalling rider (seed 001 sec. 2.7): fatigue, the power available from it and from the
// cadence, a fixed-gear drivetrain with an internally geared hub, and the crank angle.
#pragma once

#include "vehicle/drivetrain_params.hpp"
#include "vehicle/vehicle_state.hpp"

namespace singletrack {

// Maximum available power at fatigue f (seed 001 sec. 2.7, the slip in the thesis corrected:
// the first branch holds for f in [0, 0.5)):
//   Pm = 2 f (Pmed - Pmax) + Pmax              for f in [0, 0.5)
//   Pm = 2 (f - 1/2) (Pmin - Pmed) + Pmed      for f in [0.5, 1]
double max_available_power_w(const PedallingParams& p, double fatigue);

// Share of Pm available at cadence c (rpm), seed 001 fig. 2.9 approximation with c_peak = 85:
//   1/2 + 1/4 (1 - cos(pi c / c_peak))          for c in [0, c_peak)
//   1/2 (1 - cos(pi c / c_peak))                for c in [c_peak, 2 c_peak]  (2 pi c / 170)
//   0                                           beyond
// Backwards pedalling (a fixed gear rolling back) is taken by its magnitude.
double cadence_factor(const PedallingParams& p, double cadence_rpm);

// The rider's legs and drivetrain; what changes is PedallingState.
class Pedalling {
 public:
  explicit Pedalling(const PedallingParams& params);
  // A fresh rider in the highest gear.
  PedallingState initial_state() const;

  struct Step {
    double max_available_power_w;  // Pm(f)
    double available_power_w;      // Pm(f) x cadence factor: what the rider can give now
    double power_w;                // what the rider gives
  };

  // One step: the rear wheel's spin sets the cadence (fixed gear: the cranks turn with the
  // wheel, also backwards); throttle is the share of the available power used (or power_w
  // when overridden); fatigue rises above easy_fraction of it and recovers below.
  // requested_gear: 1..n, or 0 for automatic (the gear nearest the best cadence).
  Step update(PedallingState& state, double rear_spin_rad_s, double throttle, bool power_override,
              double power_w, int requested_gear, double dt) const;

 private:
  PedallingParams p_;
};

}  // namespace singletrack
