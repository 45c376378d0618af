// The motocross engine and gearbox: a full-throttle torque curve over rpm, five gears and a
// final drive, a rev limiter, engine braking on a closed throttle, and a slipping clutch for
// pulling away (a documented simplification: below clutch_rpm the engine is held at clutch_rpm
// and passes its torque there to the wheel, as a rider slipping the clutch does).
#pragma once

#include "vehicle/drivetrain_params.hpp"
#include "vehicle/vehicle_state.hpp"

namespace singletrack {

class Engine {
 public:
  explicit Engine(const EngineParams& params);
  // At idle in first gear.
  EngineState initial_state() const;

  struct Step {
    double torque_nm;  // at the crank, + drives forwards (engine braking opposes the spin)
    double wheel_torque_factor;  // crank torque -> rear-wheel torque (overall ratio)
    double power_w;              // at the crank, torque x engine speed (< 0: braking)
    double available_power_w;    // full throttle at this rpm
    bool coupled;                // the clutch engaged: the engine turns with the wheel
  };

  // rear_spin_rad_s: the rear wheel's spin, which the engaged engine turns with;
  // road_spin_rad_s: the spin the wheel would have rolling at the bike's speed (speed / R),
  // where automatic shifting reads its shift points; requested_gear 1..n, or 0 for automatic.
  Step update(EngineState& state, double rear_spin_rad_s, double road_spin_rad_s, double throttle,
              int requested_gear, double dt) const;
  // The throttle at which the engaged engine's drive balances its drag at the state's rpm (0
  // with the clutch slipping, where nothing drags, or on the limiter).
  double neutral_throttle(const EngineState& state) const;

 private:
  EngineParams p_;
};

}  // namespace singletrack
