// Tyre forces at a contact from slip and camber, inside a friction ellipse.
//
// The pure-slip laws, linear in the small: side force F_y = -K_alpha alpha' - K_gamma gamma
// (cornering stiffness times the carcass's slip angle, camber stiffness times the camber:
// motorcycle and bicycle tyres make most of their side force from camber, Cossalter "Motorcycle
// Dynamics" sec. 2.5; Dressel 2013 measured 0.43-0.86 /rad of normalised camber stiffness on
// bicycle tyres), drive or brake force F_x = K_kappa kappa' (longitudinal slip stiffness times
// the carcass's slip ratio). Each stiffness is a coefficient times the load N, times the load
// sensitivity (N / N0)^-q: a tyre's grip and stiffness per newton fall as it is loaded harder
// (N0 the wheel's load at rest; a power law, Milliken and Milliken "Race Car Vehicle Dynamics"
// ch. 2).
//
// Combined slip, on the friction ellipse of semi-axes D_x = mu N (N/N0)^-q (drive and brake) and
// D_y = ratio D_x (side): the linear forces, measured in their axes, make one combined slip
// r = |(F_x,lin / D_x, F_y,lin / D_y)|, and Pacejka's Magic Formula gives the share of the
// ellipse used, m(r) = sin(C atan(B r - E (B r - atan(B r)))) with B = 1 / C (so m ~ r in the
// small: the linear laws), peak 1, sliding sin(C pi / 2) ("Tyre and Vehicle Dynamics", sec. 4.3
// for the formula, the similarity method of sec. 4.3.3 for combined slip). The force is
// (F_x,lin, F_y,lin) m(r) / r: it never leaves the ellipse, and braking takes side force away
// as the combined slip grows.
//
// Lag: the side force builds up over the relaxation length sigma_y as the tyre rolls (the
// first-order lag sigma / V d alpha'/dt + alpha' = alpha, Pacejka sec. 7.2; bicycle tyres some
// 0.1-0.3 m, VTI rapport 952), the drive and brake force over sigma_x (the contact's length or
// so). The lag is also what keeps the side force stable on a light frame: an instant K_alpha / V
// of lateral damping at walking pace overshoots the contact's sideways slip within one step.
// Camber thrust needs no slip: it comes in at once, faded in with the rolling speed (a tyre at
// rest makes none). The wheel's spin and the body's motion at the contact are integrated
// implicitly with the longitudinal force and the drive and brake torques (a wheel's inertia and
// a light frame's mass are tiny against the tyre's stiffness: an explicit step would ring).
//
// Aligning moment: the slip part of the side force acts a pneumatic trail t behind the contact,
// M_z = -t F_y,alpha about the ground's normal, t = t0 / sqrt(1 + r^2) (Pacejka's cosine form
// with C_t = 1: the trail shrinks to nothing as the tread slides).
#pragma once

#include "vehicle/vehicle_params.hpp"

namespace singletrack {

struct TyreInput {
  double load_n = 0;              // normal load N
  double nominal_load_n = 0;      // N0, the wheel's load at rest (the load sensitivity's reference)
  double mu = 0;                  // surface friction coefficient
  double v_long_mps = 0;          // contact velocity along the wheel's heading on the ground
  double v_lat_mps = 0;           // contact velocity across it (+ = left)
  double camber_rad = 0;          // the wheel plane's tilt from the ground's normal (+ = top right)
  double spin_rad_s = 0;          // wheel spin at the start of the step (+ = rolling forward)
  double brake_torque_nm = 0;     // available brake torque (>= 0), opposes spin
  double drive_torque_nm = 0;     // the drivetrain's torque on the wheel (+ = forward)
  double carcass_slip_rad = 0;    // the carcass's slip angle alpha' at the start of the step
  double carcass_slip_ratio = 0;  // and its slip ratio kappa'
  double radius_m = 0;
  double spin_inertia = 0;
  // 1 / the effective mass of the body at the contact along the heading (Bullet's impulse
  // denominator), 1/kg: the longitudinal force is solved implicitly against it. 0: immovable.
  double contact_inverse_mass = 0;
  double dt = 0;
};

struct TyreOutput {
  double f_long_n = 0;     // along the wheel heading (+ = forward)
  double f_lat_n = 0;      // across (+ = left)
  double aligning_nm = 0;  // about the ground's normal (+ = turning the wheel left)
  double spin_rad_s = 0;   // wheel spin at the end of the step
  double slip_ratio = 0;
  double slip_angle_rad = 0;      // + = contact sliding left
  double carcass_slip_rad = 0;    // alpha' at the end of the step (what the side force comes from)
  double carcass_slip_ratio = 0;  // kappa' at the end of the step
  double combined_slip = 0;       // r, the linear forces over the ellipse (1: the linear laws
                                  // would reach its edge)
};

TyreOutput tyre_forces(const TyreParams& params, const TyreInput& in);

// The share of the friction ellipse the combined slip r uses, m(r) (the Magic Formula above).
double tyre_ellipse_share(const TyreParams& params, double combined_slip);
// The combined slip r where that share peaks (m = 1): past it the tyre slides, its force falls
// away. Infinite where the shape never turns over (shape_factor 1: the share only saturates).
double tyre_peak_combined_slip(const TyreParams& params);
// The slip ratio where a tyre driving or braking alone on friction mu has its most grip: r's
// peak times mu / K_kappa (the load's factors cancel), infinite where the share never peaks.
double tyre_peak_slip_ratio(const TyreParams& params, double mu);
// (N / N0)^-q, the load sensitivity's factor on the coefficients (1 where N0 is not positive).
double tyre_load_factor(const TyreParams& params, double load_n, double nominal_load_n);

// Energy held by the carcass's deflections at this load and carcass slips, J: the carcass is a
// spring of stiffness K / sigma in each direction, holding (K sigma / 2) slip^2.
double tyre_carcass_energy_j(const TyreParams& params, double load_n, double nominal_load_n,
                             double carcass_slip_rad, double carcass_slip_ratio,
                             double combined_slip);

}  // namespace singletrack
