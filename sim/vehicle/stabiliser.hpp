// The stabiliser (seed 000 sec. 4.3): an angular motor that pulls the frame towards target
// angles with a spring, a damper and a torque limit per axis; yaw is left free. Each axis can be
// switched off to show the raw, unplayable model of seed 000 sec. 3.3.
//
// Roll is pulled towards the target roll through a washout: the spring acts on the part of the
// roll error that is new, and forgets a standing error over washout_length_m of travel. In a
// steady turn its torque fades to zero, so the lean there is the force balance of seed 001 sec.
// 2.3.2 and not the stabiliser's (a steady stabiliser torque would let the bike hold any lean at
// any radius); standing still nothing is forgotten and the spring holds the bike up.
// Pitch is pulled towards the terrain's pitch plus the rider's lean, with a bounded torque so a
// real pitch-over under hard braking or a wheelie under thrust can still happen; it acts only
// while a wheel is off the ground (on both wheels the ground sets the pitch).
#pragma once

#include <btBulletDynamicsCommon.h>

#include "singletrack/heightmap.hpp"
#include "vehicle/vehicle_params.hpp"
#include "vehicle/vehicle_state.hpp"

namespace singletrack {

// Spring-damper torque about one axis, clamped to the axis' limit; zero when switched off.
double stabiliser_torque(const StabiliserAxis& axis, double target_rad, double angle_rad,
                         double rate_rad_s);

// The roll axis: stabiliser_torque about the frame's forward axis, faded by cos(pitch). The roll
// is measured about that axis; as it turns towards the vertical (the nose steeply up or down) a
// torque about it turns the bike about the vertical instead of leaning it -- a bicycle stood on
// its tail was spun up to 17 rad/s by it (a chaos episode). On a 10 % grade the fade is 0.5 %.
double roll_stabiliser_torque(const StabiliserAxis& roll, double error_rad, double rate_rad_s,
                              double pitch_rad);

// The roll spring's washed-out error, once per step with the current error: the error minus its
// slowly following memory (which follows at a rate of speed / length per second, in `memory`).
double roll_washout(double length_m, double& memory_rad, double error_rad, double speed_mps,
                    double dt);

// What the stabiliser reads of the vehicle in one step.
struct StabiliserInput {
  double roll_rad = 0, pitch_rad = 0;  // the frame's (BodyState's)
  double lean_target_rad = 0;          // the filtered target roll
  double lean_target_rate_rad_s = 0;   // and the rate it moves at
  double speed_mps = 0;                // the frame's speed, for the washout
  btVector3 velocity{0, 0, 0};         // the frame's, for the flight path
  btVector3 forward{1, 0, 0}, left{0, 1, 0};
  btVector3 rear_ground{0, 0, 0}, front_ground{0, 0, 0};  // the body points of the contacts
  bool front_contact = false, rear_contact = false;
  double rider_lean = 0;  // -1..+1, back..forward
  double dt = 0;
};

// The whole stabiliser: roll towards the target roll (washed out), pitch towards the ground's
// pitch plus the rider's lean (towards the flight path in the air); yaw free. It keeps count of
// the work it does: an actuator's, as the drive's (Body::stabiliser_work_j).
class Stabiliser {
 public:
  // Both kept by reference (live tuning changes the params in place).
  Stabiliser(const StabiliserParams& params, const Heightmap& terrain);

  // At the start of each step, before any torque: books the last step's work (its torque over
  // the frame's angular velocity since) and clears the torque.
  void begin_step(StabiliserState& state, const btVector3& angular_velocity) const;
  // This step's torque on the frame, world axes; the state keeps it and its parts.
  btVector3 torque(StabiliserState& state, const StabiliserInput& in) const;
  // The work done so far, the last step's included, J.
  static double work_j(const StabiliserState& state, const btVector3& angular_velocity);

 private:
  const StabiliserParams& params_;
  const Heightmap& terrain_;
};

}  // namespace singletrack
