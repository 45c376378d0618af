#include "vehicle/tyre.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>
#include <utility>

namespace singletrack {

namespace {

// Under this combined slip the ellipse's share is the slip itself (m(r) / r = 1 to 1e-12).
constexpr double kTinyCombinedSlip = 1e-9;
// Halvings of the bracket that finds the Magic Formula's peak: 60 reach double precision.
constexpr int kPeakBisections = 60;

// What a first-order lag over `length_m` keeps of its old value after rolling v dt: after one
// length 1/e of a change is left. No length: nothing is kept.
double lag_kept(double length_m, double v_ref, double dt) {
  return length_m > 0 ? std::exp(-v_ref * dt / length_m) : 0.0;
}

// The Magic Formula's inner argument with B = 1 / C, g(x) = x - E (x - atan x) at x = r / C
// (Pacejka sec. 4.3): the share is m = sin(C atan g).
double magic_formula_inner(double x, double e) {
  return x - e * (x - std::atan(x));
}

// The slope of the ellipse's share against the combined slip, dm/dr (1 at r = 0, 0 at the
// peak, negative past it): dm/dr = cos(C atan g) g'(x) / (1 + g^2), g'(x) = 1 - E + E / (1 + x^2).
double share_slope(const TyreParams& p, double r) {
  const double c = p.shape_factor, e = p.curvature_factor;
  const double x = std::fabs(r) / c;
  const double g = magic_formula_inner(x, e);
  return std::cos(c * std::atan(g)) * (1.0 - e + e / (1.0 + x * x)) / (1.0 + g * g);
}

double spin_sign_of(const TyreInput& in) {
  if (in.spin_rad_s > 0) return 1.0;
  if (in.spin_rad_s < 0) return -1.0;
  if (in.drive_torque_nm != 0) return in.drive_torque_nm > 0 ? 1.0 : -1.0;
  return in.v_long_mps >= 0 ? 1.0 : -1.0;
}

}  // namespace

double tyre_load_factor(const TyreParams& p, double load_n, double nominal_load_n) {
  if (!(nominal_load_n > 0) || !(load_n > 0) || p.load_sensitivity == 0) return 1.0;
  return std::pow(load_n / nominal_load_n, -p.load_sensitivity);
}

double tyre_ellipse_share(const TyreParams& p, double r) {
  // Pacejka's Magic Formula with B C D = 1 and D = 1: in the small m = r.
  const double c = p.shape_factor, e = p.curvature_factor;
  const double x = std::fabs(r) / c;
  return std::sin(c * std::atan(magic_formula_inner(x, e)));
}

double tyre_peak_combined_slip(const TyreParams& p) {
  // sin(C atan(g(x))) = 1 where atan(g(x)) = pi / (2 C), x = r / C, g(x) = x - E (x - atan x):
  // g rises with x for E <= 1 (g' = (1 - E) + E / (1 + x^2) > 0), so bisect on it.
  const double c = p.shape_factor, e = p.curvature_factor;
  if (!(c > 1.0)) return std::numeric_limits<double>::infinity();
  const double wanted = std::tan(std::numbers::pi / (2.0 * c));
  const auto g = [e](double x) { return magic_formula_inner(x, e); };
  double lo = 0.0, hi = 1.0;
  while (g(hi) < wanted) hi *= 2.0;
  for (int i = 0; i < kPeakBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < wanted ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi) * c;
}

double tyre_peak_slip_ratio(const TyreParams& p, double mu) {
  if (!(p.longitudinal_stiffness > 0)) return std::numeric_limits<double>::infinity();
  return tyre_peak_combined_slip(p) * mu / p.longitudinal_stiffness;
}

TyreOutput tyre_forces(const TyreParams& p, const TyreInput& in) {
  TyreOutput out;
  const double n = std::max(in.load_n, 0.0);
  const double f = tyre_load_factor(p, n, in.nominal_load_n);
  const double v_ref = std::max(std::fabs(in.v_long_mps), p.slip_min_speed_mps);
  const double dt = in.dt;
  out.slip_angle_rad = std::atan2(in.v_lat_mps, v_ref);

  // The relaxation lengths shrink as the tyre's stiffness against slip does (Pacejka sec. 7.2:
  // sigma = the force's slope over the carcass's stiffness): in the linear range they are the
  // file's, at the peak and past it nothing -- the carcass is deflected as far as the road's
  // friction loads it, and the lagged slip follows the kinematic one at once, so a steady slide
  // gives the Magic Formula's force and a slide's end unwinds only the deflection there was.
  // The slope is read at the larger of two combined slips, the lagged slips' the step starts
  // from and the wheel's kinematic ones: a slide starting or ending is met without a lag.
  const double k_alpha = p.cornering_stiffness_per_rad * n * f;
  const double k_kappa = p.longitudinal_stiffness * n * f;
  const double rolling = std::min(std::fabs(in.v_long_mps) / p.slip_min_speed_mps, 1.0);
  const double f_camber = -p.camber_stiffness_per_rad * n * f * in.camber_rad * rolling;
  const double d_long = in.mu * n * f;
  const double d_lat = d_long * p.lateral_friction_ratio;
  double stiffness_share = 1.0;
  if (d_long > 0 && (p.relaxation_length_m > 0 || p.longitudinal_relaxation_length_m > 0)) {
    // The combined slips squared (one root, of the larger).
    const auto combined_squared = [&](double slip_ratio, double slip_angle) {
      const double a = k_kappa * slip_ratio / d_long,
                   b = (-k_alpha * slip_angle + f_camber) / d_lat;
      return a * a + b * b;
    };
    const double r_in_squared = combined_squared(in.carcass_slip_ratio, in.carcass_slip_rad);
    const double r_kinematic_squared =
        combined_squared((in.spin_rad_s * in.radius_m - in.v_long_mps) / v_ref, out.slip_angle_rad);
    stiffness_share = std::clamp(
        share_slope(p, std::sqrt(std::max(r_in_squared, r_kinematic_squared))), 0.0, 1.0);
  }

  // --- Side force, linear: the lagged slip angle (solved exactly over the step for the step's
  // slip angle) and the camber, faded in with the rolling.
  const double carcass =
      out.slip_angle_rad + (in.carcass_slip_rad - out.slip_angle_rad) *
                               lag_kept(p.relaxation_length_m * stiffness_share, v_ref, dt);
  const double f_slip = -k_alpha * carcass;

  // --- Drive and brake force, linear, implicit in the slip velocity s = w R - v on both sides
  // of the contact: the wheel, I (w' - w) / dt = -F R + T_d - T_b sign(w), and the body the
  // tyre pushes, of effective mass m_c at the contact along the heading, m_c (v' - v) / dt = F,
  // with the lagged law F = k (1 - e) s' + K kappa'_0 e (k = K / v_ref per m/s of slip
  // velocity, e what the lag keeps). So
  //   s' (1 + k (1 - e) dt b) = s + dt R (T_d - T_b sign(w)) / I - K kappa'_0 e dt b,
  // b = R^2 / I + 1 / m_c. A locked wheel at walking pace is a damper of K / v_ref, some 10 kN
  // s/m on a bicycle: stepped explicitly against a frame of a few kilograms it reverses the
  // contact's motion every step and grows.
  const double r = in.radius_m;
  const double inertia = in.spin_inertia;
  const double inv_mass = std::max(in.contact_inverse_mass, 0.0);
  const double kept_x = lag_kept(p.longitudinal_relaxation_length_m * stiffness_share, v_ref, dt);
  const double k_now = k_kappa / v_ref * (1.0 - kept_x);
  const double f_kept = k_kappa * in.carcass_slip_ratio * kept_x;
  const double spin_sign = spin_sign_of(in);
  const double torque = in.drive_torque_nm - in.brake_torque_nm * spin_sign;
  const double b = r * r / inertia + inv_mass;
  const double slip_velocity = in.spin_rad_s * r - in.v_long_mps;
  const double s_next =
      (slip_velocity + dt * r * torque / inertia - f_kept * dt * b) / (1.0 + k_now * dt * b);
  double f_long = k_now * s_next + f_kept;
  // The brake stops the wheel, it never drives it backwards: a wheel it brings to rest stays
  // there, and the tyre then only slows the body, (F - F_kept)(1 + k dt / m_c) = -k v.
  const auto spun = [&](double force) {
    return in.spin_rad_s + dt * (-force * r + torque) / inertia;
  };
  const auto locks = [&](double w) { return in.brake_torque_nm > 0 && w * spin_sign < 0; };
  const double f_locked = (f_kept - k_now * in.v_long_mps) / (1.0 + k_now * dt * inv_mass);
  bool locked = locks(spun(f_long));
  if (locked) f_long = f_locked;

  // --- The friction ellipse and the Magic Formula's share of it.
  const double f_lat_linear = f_slip + f_camber;
  const auto share = [&](double f_long_linear) {
    if (!(d_long > 0)) return std::pair{0.0, 0.0};
    const double along = f_long_linear / d_long, across = f_lat_linear / d_lat;
    const double combined = std::sqrt(along * along + across * across);
    return std::pair{
        combined, combined > kTinyCombinedSlip ? tyre_ellipse_share(p, combined) / combined : 1.0};
  };
  auto [combined, scale] = share(f_long);
  // Less force than the linear law's: the brake may now hold the wheel where the tyre's linear
  // force would have turned it on. Then it is locked, and the tyre's force is a locked one's.
  if (!locked && locks(spun(f_long * scale))) {
    locked = true;
    f_long = f_locked;
    std::tie(combined, scale) = share(f_long);
  }
  out.combined_slip = combined;
  const double f_long_linear = f_long;
  f_long *= scale;
  out.f_long_n = f_long;
  out.f_lat_n = f_lat_linear * scale;
  // The state is the lagged slips themselves (Pacejka's single contact point model, sec. 7.2:
  // the transient slip alpha' = v1 / sigma follows the kinematic slip, and the force is the
  // Magic Formula's of alpha'): in a steady slide alpha' reaches alpha and the force the
  // formula's at every step length. (Storing the shared-out force instead settled at
  // s (1 - e) / (1 - s e) of it, s the ellipse's share and e the lag's keep per step: a third
  // of it, sliding at walking pace.)
  out.carcass_slip_rad = carcass;
  out.carcass_slip_ratio = k_kappa > 0 ? f_long_linear / k_kappa : 0.0;
  // The wheel turns as the force the road gave and the torques let it.
  const double w = locked ? 0.0 : spun(f_long);
  out.spin_rad_s = w;
  // The slip at the step's end on both sides of the contact (the body's contact point moved by
  // the force too, against its effective mass: measured against its speed at the step's start,
  // a light frame's one-step give read as slip, three times the carcass's at a steady pull).
  const double v_end = in.v_long_mps + dt * f_long * inv_mass;
  out.slip_ratio = (w * r - v_end) / v_ref;
  const double trail = p.pneumatic_trail_m / std::sqrt(1.0 + out.combined_slip * out.combined_slip);
  out.aligning_nm = -trail * f_slip * scale;
  return out;
}

double tyre_carcass_energy_j(const TyreParams& p, double load_n, double nominal_load_n,
                             double carcass_slip_rad, double carcass_slip_ratio,
                             double combined_slip) {
  // 1/2 k y^2 with k = K / sigma and the deflection y = sigma slip, in each direction; the
  // carcass is deflected as far as the force it carries (sliding: the ellipse's share of the
  // lagged slips' linear force), so the slips are scaled by that share.
  const double n = std::max(load_n, 0.0) * tyre_load_factor(p, load_n, nominal_load_n);
  const double share = combined_slip > kTinyCombinedSlip
                           ? tyre_ellipse_share(p, combined_slip) / combined_slip
                           : 1.0;
  carcass_slip_rad *= share;
  carcass_slip_ratio *= share;
  return 0.5 * n *
         (p.cornering_stiffness_per_rad * p.relaxation_length_m * carcass_slip_rad *
              carcass_slip_rad +
          p.longitudinal_stiffness * p.longitudinal_relaxation_length_m * carcass_slip_ratio *
              carcass_slip_ratio);
}

}  // namespace singletrack
