// One raycast wheel of the single-track vehicle (the wheel model of docs/ARCHITECTURE.md): the
// ray along the suspension, the rule for what is ground (vehicle/wheel_contact), the
// suspension's load (vehicle/suspension), the tyre's slip forces (vehicle/tyre), rolling
// resistance and the wheel's spin. It pushes the body that carries it at the contact; what
// changes is WheelState.
#pragma once

#include "singletrack/world.hpp"
#include "vehicle/body_frame.hpp"
#include "vehicle/unsprung_hub.hpp"
#include "vehicle/vehicle_params.hpp"
#include "vehicle/vehicle_state.hpp"

namespace singletrack {

// The body a wheel hangs on and how it sits this step.
struct WheelCarrier {
  btRigidBody& body;
  BodyFrame frame;
  btVector3 axle;  // the wheel's axle in the world, unit (+ = left)
  // The suspension's line from its mount through the hub to the ground, unit: the carrier's down
  // axis on a prescribed-steering vehicle and under a wheel's own mass (its slider's line); a
  // free-steering one's rigid knife-edge wheel meets the ground straight below its hub in the
  // wheel's plane (wheel_plane_down).
  btVector3 down;
  // The wheel's own mass on its suspension (vehicle/unsprung_hub): the spring and damper push it
  // and the frame apart, the tyre's vertical spring carries it, the contact's forces act on it.
  // Null: the wheel rides rigidly on the body, tyre and suspension one spring.
  UnsprungHub* hub = nullptr;
};

// The direction a wheel rolls on the ground: along the line where its plane meets the ground,
// axle x normal. A leaned, steered wheel's heading D on level ground thus obeys
// tan(D) = tan(zeta) / cos(phi) for a steer zeta about the leaned frame's up axis (Cossalter,
// "Motorcycle Dynamics", the kinematic steering angle), not the projection tan(zeta) cos(phi).
btVector3 rolling_direction(const btVector3& axle, const btVector3& normal);
// In the wheel's plane, the direction from the hub to its lowest point: -up less its part
// along the axle (where a disc of the wheel's radius touches a level ground).
btVector3 wheel_plane_down(const btVector3& axle);

// What turns a wheel besides its tyre this step.
struct WheelTorques {
  double brake_nm = 0;  // available brake torque (>= 0), against the spin
  double drive_nm = 0;  // the drivetrain's (+ = forward)
  // The drivetrain's inertia turning with the wheel (an engine through its engaged clutch), at
  // the wheel, kg m^2; where the clutch takes it up this step, it was turning at
  // driveline_spin_rad_s (as seen at the wheel).
  double driveline_inertia_kg_m2 = 0;
  bool driveline_takes_up = false;
  double driveline_spin_rad_s = 0;
};

class Wheel {
 public:
  // mount: the suspension's mount in the carrier's body coordinates; end_mass_kg: the share of the
  // vehicle's mass this wheel carries at rest (the suspension's rigid stop is sized by it, the
  // tyre's load sensitivity is measured from its weight, gravity_mps2 times it).
  Wheel(const WheelParams& params, const TyreParams& tyre, const btVector3& mount,
        double end_mass_kg, double gravity_mps2);

  // One step: casts the ray, and on ground applies the contact's load, tyre and rolling forces
  // and the tyre's aligning moment to the carrier; in the air the wheel hangs at full extension
  // and spins on, driven by the drive torque and slowed by its brake.
  // Where the clutch takes the driveline up (it engages, a gear changes) wheel and engine meet at
  // the speed that keeps their angular momentum, I_w w + I_d w_d = (I_w + I_d) w' -- the
  // slipping clutch takes the energy the meeting loses, so it is never a gain.
  void update(WheelState& state, World& world, const WheelCarrier& carrier,
              const WheelTorques& torques, double extra_load_n, double dt) const;

  // The hub's world position at the state's suspension length (mount to hub).
  btVector3 hub(const WheelState& state, const BodyFrame& body, const btVector3& down) const;
  // Spin, spring, tyre carcass and, under a hub, the tyre's vertical spring energy, J
  // (Body::stored_energy_j).
  double stored_energy_j(const WheelState& state) const;

  const WheelParams& params() const { return params_; }
  const btVector3& mount() const { return mount_; }

 private:
  const WheelParams& params_;
  const TyreParams& tyre_;
  btVector3 mount_;
  double end_mass_kg_;
  double nominal_load_n_;
};

}  // namespace singletrack
