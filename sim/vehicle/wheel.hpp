// One raycast wheel of the single-track vehicle (the wheel model of docs/ARCHITECTURE.md): the
// ray along the frame's suspension axis, the rule for what is ground (vehicle/wheel_contact),
// the suspension's load (vehicle/suspension), the tyre's slip forces (vehicle/tyre), rolling
// resistance and the wheel's spin. It pushes the frame at the contact; what changes is
// WheelState.
#pragma once

#include "singletrack/world.hpp"
#include "vehicle/body_frame.hpp"
#include "vehicle/vehicle_params.hpp"
#include "vehicle/vehicle_state.hpp"

namespace singletrack {

class Wheel {
 public:
  // mount: the suspension's mount in body coordinates; end_mass_kg: the share of the vehicle's
  // mass this wheel carries at rest (the suspension's rigid stop is sized by it).
  Wheel(const WheelParams& params, const TyreParams& tyre, const btVector3& mount,
        double end_mass_kg);

  // One step: casts the ray, and on ground applies the contact's load, tyre and rolling forces
  // to the frame; in the air the wheel hangs at full extension and spins on, slowed by its
  // brake. heading: the wheel's heading (the frame's forward axis turned by the steer angle).
  void update(WheelState& state, World& world, btRigidBody& frame, const BodyFrame& body,
              const btVector3& heading, double brake_torque_nm, double extra_load_n,
              double dt) const;

  // The hub's world position at the state's suspension length.
  btVector3 hub(const WheelState& state, const BodyFrame& body) const;
  // Spin, spring and tyre carcass energy, J (Body::stored_energy_j).
  double stored_energy_j(const WheelState& state) const;

  const WheelParams& params() const { return params_; }
  const btVector3& mount() const { return mount_; }

 private:
  const WheelParams& params_;
  const TyreParams& tyre_;
  btVector3 mount_;
  double end_mass_kg_;
};

}  // namespace singletrack
