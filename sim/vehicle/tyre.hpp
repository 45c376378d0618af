// Tyre forces at a contact from slip, bounded by the friction circle mu N.
//
// Lateral: F_lat = -C_alpha N alpha', alpha = atan(v_lat / max(|v_long|, v_min)) the slip angle,
// alpha' the carcass's: the tread deflects sideways and the side force builds up over the tyre's
// relaxation length sigma as it rolls (Pacejka, "Tyre and vehicle dynamics", the first-order
// lag sigma / V d alpha'/dt + alpha' = alpha; bicycle tyres measure some 0.1-0.3 m). That lag
// is also what keeps the side force stable on a light frame: an instant C_alpha N / V of
// lateral damping at walking pace overshoots the contact's sideways slip within one step (the
// frame then chatters at half the step rate and gains energy). The deflected carcass is a
// spring of stiffness C_alpha N / sigma: it holds F_lat^2 sigma / (2 C_alpha N) of energy.
// Longitudinal: F_long = C_kappa N kappa, kappa = (omega R - v_long) / max(|v_long|, v_min) the
// slip ratio. The wheel's spin and the body's motion at the contact are integrated implicitly
// with the force and the brake torque in the same step (a wheel's inertia and a light frame's
// mass are tiny against the tyre's stiffness: an explicit step would ring).
// If |(F_long, F_lat)| exceeds mu N both are scaled onto the circle.
#pragma once

#include "vehicle/vehicle_params.hpp"

namespace singletrack {

struct TyreInput {
  double load_n = 0;            // normal load N
  double mu = 0;                // surface friction coefficient
  double v_long_mps = 0;        // contact velocity along the wheel's heading on the ground
  double v_lat_mps = 0;         // contact velocity across it (+ = left)
  double spin_rad_s = 0;        // wheel spin at the start of the step (+ = rolling forward)
  double brake_torque_nm = 0;   // available brake torque (>= 0), opposes spin
  double carcass_slip_rad = 0;  // the carcass's slip angle alpha' at the start of the step
  double radius_m = 0;
  double spin_inertia = 0;
  // 1 / the effective mass of the body at the contact along the heading (Bullet's impulse
  // denominator), 1/kg: the longitudinal force is solved implicitly against it. 0: immovable.
  double contact_inverse_mass = 0;
  double dt = 0;
};

struct TyreOutput {
  double f_long_n = 0;    // along the wheel heading (+ = forward)
  double f_lat_n = 0;     // across (+ = left)
  double spin_rad_s = 0;  // wheel spin at the end of the step
  double slip_ratio = 0;
  double slip_angle_rad = 0;    // + = contact sliding left
  double carcass_slip_rad = 0;  // alpha' at the end of the step (what the side force comes from)
};

TyreOutput tyre_forces(const TyreParams& params, const TyreInput& in);

// Energy held by the carcass's sideways deflection at this load and carcass slip angle, J.
double tyre_carcass_energy_j(const TyreParams& params, double load_n, double carcass_slip_rad);

}  // namespace singletrack
