// The pedalling rider (seed 001 sec. 2.7): fatigue, the power available from it and from the
// cadence, a fixed-gear drivetrain with an internally geared hub, and the crank angle.
#pragma once

#include "vehicle/drivetrain_params.hpp"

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

// Mutable state of the rider's legs and drivetrain.
class Pedalling {
 public:
  explicit Pedalling(const PedallingParams& params);

  struct Step {
    double max_available_power_w;  // Pm(f)
    double available_power_w;      // Pm(f) x cadence factor: what the rider can give now
    double power_w;                // what the rider gives
  };

  // One step: the rear wheel's spin sets the cadence (fixed gear: the cranks turn with the
  // wheel, also backwards); throttle is the share of the available power used (or power_w
  // when overridden); fatigue rises above easy_fraction of it and recovers below.
  // requested_gear: 1..n, or 0 for automatic (the gear nearest the best cadence).
  Step update(double rear_spin_rad_s, double throttle, bool power_override, double power_w,
              int requested_gear, double dt);

  double fatigue() const { return fatigue_; }
  double max_fatigue() const { return max_fatigue_; }
  double cadence_rpm() const { return cadence_rpm_; }
  int gear() const { return gear_; }
  double crank_angle_rad() const { return crank_angle_rad_; }

 private:
  PedallingParams p_;
  double fatigue_ = 0.0;
  double max_fatigue_ = 0.0;
  double cadence_rpm_ = 0.0;
  double crank_angle_rad_ = 0.0;
  int gear_;
  double since_shift_s_ = 1e9;
};

}  // namespace singletrack
