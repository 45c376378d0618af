#include "vehicle/tyre.hpp"

#include <algorithm>
#include <cmath>

namespace singletrack {

TyreOutput tyre_forces(const TyreParams& p, const TyreInput& in) {
  TyreOutput out;
  const double n = std::max(in.load_n, 0.0);
  const double v_ref = std::max(std::fabs(in.v_long_mps), p.slip_min_speed_mps);
  out.slip_angle_rad = std::atan2(in.v_lat_mps, v_ref);
  // The lag, solved exactly over the step for the step's slip angle: after rolling sigma the
  // carcass has taken up 1 - 1/e of a change.
  const double kept =
      p.relaxation_length_m > 0 ? std::exp(-v_ref * in.dt / p.relaxation_length_m) : 0.0;
  double carcass = out.slip_angle_rad + (in.carcass_slip_rad - out.slip_angle_rad) * kept;
  const double f_lat = -p.cornering_stiffness_per_rad * n * carcass;

  // Implicit in the slip velocity s = w R - v, on both sides of the contact: the wheel,
  //   I (w' - w) / dt = -F R - T_b sign(w),
  // and the body the tyre pushes, of effective mass m_c at the contact along the heading,
  //   m_c (v' - v) / dt = F,   with F = K s' / v_ref.
  // So s' (1 + K dt (R^2 / I + 1 / m_c) / v_ref) = s - dt T_b R / I. A locked wheel at walking
  // pace is a damper of K N / v_ref, some 10 kN s/m on a bicycle: stepped explicitly against a
  // frame of a few kilograms it reverses the contact's motion every step and grows.
  const double r = in.radius_m;
  const double k = p.longitudinal_stiffness * n / v_ref;  // N per (m/s) of slip velocity
  const double inertia = in.spin_inertia;
  const double dt = in.dt;
  const double inv_mass = std::max(in.contact_inverse_mass, 0.0);
  const double spin_sign =
      in.spin_rad_s > 0 ? 1.0 : (in.spin_rad_s < 0 ? -1.0 : (in.v_long_mps >= 0 ? 1.0 : -1.0));
  const double brake = in.brake_torque_nm * spin_sign;
  const double slip_velocity = in.spin_rad_s * r - in.v_long_mps;
  double f_long = k * (slip_velocity - dt * brake * r / inertia) /
                  (1.0 + k * dt * (r * r / inertia + inv_mass));
  double w = in.spin_rad_s + dt * (-f_long * r - brake) / inertia;
  // The brake stops the wheel, it never drives it backwards: a locked wheel stays at zero, and
  // the tyre then only slows the body, v' = v / (1 + K dt / (v_ref m_c)).
  if (w * spin_sign < 0) {
    w = 0.0;
    f_long = -k * in.v_long_mps / (1.0 + k * dt * inv_mass);
  }
  out.spin_rad_s = w;
  out.slip_ratio = (w * r - in.v_long_mps) / v_ref;

  // Friction circle.
  const double limit = in.mu * n;
  const double total = std::hypot(f_long, f_lat);
  double f_lat_out = f_lat;
  if (total > limit && total > 0) {
    const double s = limit / total;
    f_long *= s;
    f_lat_out *= s;
    // Sliding, the tread holds no more deflection than the road's friction loads it with.
    carcass *= s;
    // The wheel turns as the saturated force and the brake let it.
    const double w_sat =
        in.spin_rad_s + dt * (-f_long * r - in.brake_torque_nm * spin_sign) / inertia;
    out.spin_rad_s = (w_sat * spin_sign < 0) ? 0.0 : w_sat;
    out.slip_ratio = (out.spin_rad_s * r - in.v_long_mps) / v_ref;
  }
  out.f_long_n = f_long;
  out.f_lat_n = f_lat_out;
  out.carcass_slip_rad = carcass;
  return out;
}

double tyre_carcass_energy_j(const TyreParams& p, double load_n, double carcass_slip_rad) {
  // 1/2 k y^2 with k = C_alpha N / sigma and the deflection y = sigma alpha'.
  return 0.5 * p.cornering_stiffness_per_rad * std::max(load_n, 0.0) * p.relaxation_length_m *
         carcass_slip_rad * carcass_slip_rad;
}

}  // namespace singletrack
