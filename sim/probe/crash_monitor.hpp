// The crash monitor of the single-track vehicle: each step it probes the ground around the
// wheels (one Embree batch) and applies seed 001's rules -- obstacles and drops met by the front
// wheel (sec. 6.2.2: slowdown, bounce, over the bars), the banking and the safe speeds of the
// present turn and the sideslip outside them (sec. 2.4.1, 6.2.3), pitching over, looping out,
// leaving the terrain -- keeps the checkpoints passed, and runs a fall: the rider lets go, both
// bodies tumble for fall_duration_s, then the run goes on from the start or the last
// checkpoint. Encounters act through impulses on the bodies; only the reset places them. What
// changes is CrashState.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "singletrack/world.hpp"
#include "vehicle/body_frame.hpp"
#include "vehicle/vehicle_bodies.hpp"
#include "vehicle/vehicle_params.hpp"
#include "vehicle/vehicle_state.hpp"
#include "vehicle/wheel.hpp"

namespace singletrack {

// What the monitor reads of the vehicle in one step.
struct CrashInput {
  const VehicleBodies& bodies;
  const BodyFrame& body;
  const Wheel& front;
  const Wheel& rear;
  const WheelState& front_state;
  const WheelState& rear_state;
  // Each wheel's hub: its carrier's body frame and suspension line (vehicle/wheel.hpp).
  const BodyFrame& front_body;
  btVector3 front_down, rear_down;
  btVector3 forward;  // the frame's forward axis
  double roll_rad = 0, pitch_rad = 0;
  double dt = 0;
};

class CrashMonitor {
 public:
  // params kept by reference (live tuning changes it in place).
  CrashMonitor(const VehicleParams& params, World& world, double gravity_mps2);

  // During a fall: advances the tumble; true once it is over and the body is due to reset.
  bool tumble(CrashState& state, double dt) const;
  // One riding step's probes and rules (events appended); a rule broken starts a fall.
  void update(CrashState& state, const CrashInput& in, std::vector<std::string>& events);
  void start_fall(CrashState& state, std::vector<std::string>& events) const;
  // Where a reset after a fall puts the bike: the start, or the last checkpoint passed where
  // the start asks for that.
  StartState reset_point(const CrashState& state, const StartState& start) const;
  // The rules' memory after a reset (the checkpoints passed and the probes' last readings stay).
  static void clear_after_reset(CrashState& state);

 private:
  void probe_and_classify(CrashState& state, const CrashInput& in,
                          std::vector<std::string>& events);
  void apply_com_velocity_change(const CrashInput& in, const btVector3& dv) const;

  const VehicleParams& params_;
  World& world_;
  double g_;
  // Scratch for the per-step probes (kept to avoid allocating every step; not state).
  std::vector<std::pair<double, double>> probe_points_;
  std::vector<std::optional<ProbeHit>> probe_hits_, side_hits_;
};

}  // namespace singletrack
