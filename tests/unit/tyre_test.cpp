// The tyre's law (vehicle/tyre.hpp), held to its formulas: the linear slip and camber laws, the
// Magic Formula's share of the friction ellipse, combined slip, the load sensitivity, the
// relaxation lags, the aligning moment, and the wheel's spin under drive and brake torques.
#include "vehicle/tyre.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace singletrack {
namespace {

constexpr double kTyreStep = 1.0 / 240;
constexpr double kTyreLoad = 500, kTyreMu = 0.8;

TyreParams tyre() {
  TyreParams t;
  t.cornering_stiffness_per_rad = 12.0;
  t.camber_stiffness_per_rad = 0.9;
  t.longitudinal_stiffness = 20.0;
  t.slip_min_speed_mps = 1.0;
  t.relaxation_length_m = 0.0;  // no lag: the steady-state law
  t.longitudinal_relaxation_length_m = 0.0;
  t.lateral_friction_ratio = 1.0;
  t.shape_factor = 1.4;
  t.curvature_factor = -1.5;
  t.load_sensitivity = 0.0;
  t.pneumatic_trail_m = 0.0;
  return t;
}

TyreInput rolling(double v, double v_lat) {
  TyreInput in;
  in.load_n = kTyreLoad;
  in.nominal_load_n = kTyreLoad;
  in.mu = kTyreMu;
  in.v_long_mps = v;
  in.v_lat_mps = v_lat;
  in.spin_rad_s = v / 0.3;
  in.radius_m = 0.3;
  in.spin_inertia = 0.1;
  in.dt = kTyreStep;
  return in;
}

// The Magic Formula written out here, from Pacejka's y = D sin(C atan(B x - E (B x - atan(B x))))
// with D = 1 and B C D = 1, so that it can be held against the model's.
double magic(const TyreParams& t, double r) {
  const double bx = r / t.shape_factor;
  return std::sin(t.shape_factor * std::atan(bx - t.curvature_factor * (bx - std::atan(bx))));
}

// A wheel whose spin nothing can change (a huge inertia) on an immovable body: the slip ratio is
// what the spin says, and the linear force is K kappa exactly.
TyreInput held_slip(double v, double v_lat, double slip_ratio) {
  TyreInput in = rolling(v, v_lat);
  in.spin_rad_s = v * (1 + slip_ratio) / in.radius_m;
  in.spin_inertia = 1e12;
  return in;
}

TEST(Tyre, TheShareOfTheEllipseIsTheMagicFormula) {
  const TyreParams t = tyre();
  for (double r : {0.0, 0.05, 0.5, 1.0, 2.0, 5.0, 50.0})
    EXPECT_NEAR(tyre_ellipse_share(t, r), magic(t, r), 1e-15) << r;
  // Linear in the small, a peak of 1, and sliding at sin(C pi / 2).
  EXPECT_NEAR(tyre_ellipse_share(t, 1e-4) / 1e-4, 1.0, 1e-6);
  double peak = 0;
  for (int i = 1; i < 10000; ++i) peak = std::max(peak, tyre_ellipse_share(t, i * 0.001));
  EXPECT_NEAR(peak, 1.0, 1e-6);
  EXPECT_NEAR(tyre_ellipse_share(t, 1e6), std::sin(1.4 * std::numbers::pi / 2), 1e-4);
}

// The peak the autopilot's traction feel reads: the share is 1 there and less either side, at
// other shapes too; the slip ratio of the peak is r's peak times mu / K_kappa; a shape of 1
// never turns over.
TEST(Tyre, ThePeakOfTheShareIsWhereTheMagicFormulaTurnsOver) {
  for (const auto& [c, e] : {std::pair{1.4, -1.5}, std::pair{1.6, -1.0}, std::pair{1.9, 0.5}}) {
    TyreParams t = tyre();
    t.shape_factor = c;
    t.curvature_factor = e;
    const double r = tyre_peak_combined_slip(t);
    EXPECT_NEAR(magic(t, r), 1.0, 1e-12) << c << " " << e;
    EXPECT_LT(magic(t, 0.99 * r), 1.0);
    EXPECT_LT(magic(t, 1.01 * r), 1.0);
    EXPECT_NEAR(tyre_peak_slip_ratio(t, 0.6), r * 0.6 / t.longitudinal_stiffness, 1e-15);
  }
  TyreParams saturating = tyre();
  saturating.shape_factor = 1.0;
  EXPECT_TRUE(std::isinf(tyre_peak_combined_slip(saturating)));
  EXPECT_TRUE(std::isinf(tyre_peak_slip_ratio(saturating, 0.8)));
}

TEST(Tyre, FreeRollingStraightMakesNoForce) {
  const TyreOutput out = tyre_forces(tyre(), rolling(10, 0));
  EXPECT_NEAR(out.f_long_n, 0, 1e-9);
  EXPECT_NEAR(out.f_lat_n, 0, 1e-9);
  EXPECT_NEAR(out.aligning_nm, 0, 1e-12);
  EXPECT_NEAR(out.spin_rad_s, 10 / 0.3, 1e-9);
}

// F_y = -K_alpha N alpha, then the ellipse's share m(r) / r with r = |F_y| / (mu N); within 1 %
// of the linear law at a small angle.
TEST(Tyre, ASlipAngleGivesCorneringStiffnessTimesLoadInTheSmall) {
  const TyreParams t = tyre();
  for (double v_lat : {-0.02, -0.1, -0.5, 0.3}) {
    const TyreOutput out = tyre_forces(t, rolling(10, v_lat));
    const double alpha = std::atan2(v_lat, 10.0);
    EXPECT_NEAR(out.slip_angle_rad, alpha, 1e-12);
    const double linear = -12.0 * kTyreLoad * alpha;
    const double r = std::fabs(linear) / (kTyreMu * kTyreLoad);
    EXPECT_NEAR(out.f_lat_n, linear * magic(t, r) / r, 1e-9) << v_lat;
    EXPECT_NEAR(out.combined_slip, r, 1e-12);
    if (std::fabs(alpha) < 0.003) {
      EXPECT_NEAR(out.f_lat_n / linear, 1.0, 0.01);
    }
  }
}

// At zero slip a cambered tyre pushes towards its lean: -K_gamma N gamma in the linear range.
TEST(Tyre, CamberAtZeroSlipGivesTheCamberThrust) {
  const TyreParams t = tyre();
  for (double gamma_deg : {2.0, 5.0, -5.0, 25.0}) {
    TyreInput in = rolling(9, 0);
    in.camber_rad = gamma_deg * std::numbers::pi / 180;
    const TyreOutput out = tyre_forces(t, in);
    const double linear = -0.9 * kTyreLoad * in.camber_rad;
    const double r = std::fabs(linear) / (kTyreMu * kTyreLoad);
    EXPECT_NEAR(out.f_lat_n, linear * magic(t, r) / r, 1e-9) << gamma_deg;
    if (std::fabs(gamma_deg) <= 5) {
      EXPECT_NEAR(out.f_lat_n / linear, 1.0, 0.01) << gamma_deg;
    }
    // Leaned right (+), it pushes right (-); camber makes no aligning moment.
    EXPECT_LT(out.f_lat_n * gamma_deg, 0.0);
    EXPECT_EQ(out.aligning_nm, 0.0);
  }
  // A tyre at rest makes no camber thrust: it comes in with the rolling, over slip_min_speed.
  const auto thrust_at = [&](double v) {
    TyreInput in = rolling(v, 0);
    in.camber_rad = 0.2;
    return tyre_forces(t, in).f_lat_n;
  };
  EXPECT_EQ(thrust_at(0.0), 0.0);
  const double linear_half = -0.9 * kTyreLoad * 0.2 * 0.5;
  const double r = std::fabs(linear_half) / (kTyreMu * kTyreLoad);
  EXPECT_NEAR(thrust_at(0.5), linear_half * magic(t, r) / r, 1e-9);
  EXPECT_NEAR(thrust_at(2.0), thrust_at(7.0), 1e-9) << "all of it once rolling";
}

// Slip and camber add in the linear range: steering into the lean (a slip angle against the
// camber thrust) is how a rider trims the side force.
TEST(Tyre, SlipAndCamberAddBeforeTheEllipse) {
  const TyreParams t = tyre();
  TyreInput in = rolling(10, 0.05);  // sliding left: the slip pushes right
  in.camber_rad = -0.1;              // leaned left: the camber pushes left
  const TyreOutput out = tyre_forces(t, in);
  const double linear = -12.0 * kTyreLoad * std::atan2(0.05, 10.0) + 0.9 * kTyreLoad * 0.1;
  const double r = std::fabs(linear) / (kTyreMu * kTyreLoad);
  EXPECT_NEAR(out.f_lat_n, linear * magic(t, r) / r, 1e-9);
}

// Braking at a slip ratio kappa with a slip angle alpha: the linear forces K_kappa N kappa and
// -K_alpha N alpha make one combined slip r on the ellipse, each force is its linear value times
// m(r) / r. The side force is less than with the same slip angle alone, the force points along
// the linear forces (the similarity method), and the harder the brake, the less side force.
TEST(Tyre, BrakingTakesSideForceAwayAsTheCombinedSlipLawSays) {
  TyreParams t = tyre();
  t.lateral_friction_ratio = 0.8;         // an ellipse, not a circle
  const double alpha_v = -0.2, v = 10.0;  // 1.15 deg, sliding right
  const double f_y_linear = -12.0 * kTyreLoad * std::atan2(alpha_v, v);
  const double d_x = kTyreMu * kTyreLoad, d_y = 0.8 * d_x;
  const double alone = tyre_forces(t, held_slip(v, alpha_v, 0.0)).f_lat_n;
  EXPECT_NEAR(alone, f_y_linear * magic(t, f_y_linear / d_y) / (f_y_linear / d_y), 1e-6);
  double last = alone;
  for (double kappa : {-0.01, -0.02, -0.05, -0.1, -0.3}) {
    const TyreOutput out = tyre_forces(t, held_slip(v, alpha_v, kappa));
    const double f_x_linear = 20.0 * kTyreLoad * kappa;
    const double r = std::hypot(f_x_linear / d_x, f_y_linear / d_y);
    EXPECT_NEAR(out.f_long_n, f_x_linear * magic(t, r) / r, 1e-3 * d_x) << kappa;
    EXPECT_NEAR(out.f_lat_n, f_y_linear * magic(t, r) / r, 1e-3 * d_x) << kappa;
    EXPECT_LT(out.f_lat_n, last) << kappa;
    last = out.f_lat_n;
  }
  EXPECT_LT(last, 0.3 * alone) << "a locked-up brake leaves little side force";
}

// Swept over slip angle, camber, slip ratio (brake and drive) and load, on a circle and an
// ellipse: (F_x / D_x)^2 + (F_y / D_y)^2 <= 1, D = mu N (N / N0)^-q.
TEST(Tyre, TheForceNeverLeavesTheFrictionEllipse) {
  for (double ratio : {1.0, 0.7, 1.3}) {
    TyreParams t = tyre();
    t.lateral_friction_ratio = ratio;
    t.load_sensitivity = 0.15;
    for (double load : {50.0, 500.0, 3000.0})
      for (double v_lat : {-5.0, -0.4, 0.0, 0.1, 3.0})
        for (double gamma : {-0.8, 0.0, 0.3})
          for (double kappa : {-1.0, -0.1, 0.0, 0.05, 2.0}) {
            TyreInput in = held_slip(8, v_lat, kappa);
            in.load_n = load;
            in.camber_rad = gamma;
            const TyreOutput out = tyre_forces(t, in);
            const double d_x = kTyreMu * load * tyre_load_factor(t, load, kTyreLoad);
            const double d_y = ratio * d_x;
            ASSERT_LE(std::hypot(out.f_long_n / d_x, out.f_lat_n / d_y), 1.0 + 1e-12)
                << ratio << " " << load << " " << v_lat << " " << gamma << " " << kappa;
          }
  }
}

// The coefficients per newton fall as (N / N0)^-q: twice the load at the same slip gives
// 2 x 2^-q of the force in the linear range, and the peak grip mu N (N / N0)^-q.
TEST(Tyre, AHeavierLoadGivesLessForcePerNewton) {
  TyreParams t = tyre();
  t.load_sensitivity = 0.1;
  EXPECT_DOUBLE_EQ(tyre_load_factor(t, kTyreLoad, kTyreLoad), 1.0);
  EXPECT_NEAR(tyre_load_factor(t, 2 * kTyreLoad, kTyreLoad), std::pow(2.0, -0.1), 1e-15);
  TyreInput in = rolling(10, -0.01);
  const double single = tyre_forces(t, in).f_lat_n;
  in.load_n = 2 * kTyreLoad;
  const double doubled = tyre_forces(t, in).f_lat_n;
  EXPECT_NEAR(doubled / single, 2 * std::pow(2.0, -0.1), 1e-4);
  // Sliding far past the peak: the sliding share of the lower peak.
  in = rolling(10, -6.0);
  in.load_n = 2 * kTyreLoad;
  const double sliding = tyre_forces(t, in).f_lat_n;
  const double d = kTyreMu * 2 * kTyreLoad * std::pow(2.0, -0.1);
  EXPECT_NEAR(sliding,
              d * magic(t, 12.0 * 2 * kTyreLoad * std::pow(2.0, -0.1) * std::atan2(6.0, 10.0) / d),
              1e-6);
}

// The side force of a slip angle acts a pneumatic trail behind the contact: M_z = -t F_y,alpha,
// t = t0 / sqrt(1 + r^2). It turns the wheel towards where it is going, and fades as it slides.
TEST(Tyre, TheAligningMomentTurnsTheWheelIntoItsPathAndFadesSliding) {
  TyreParams t = tyre();
  t.pneumatic_trail_m = 0.02;
  const TyreOutput small = tyre_forces(t, rolling(10, -0.1));  // sliding right: pushed left
  ASSERT_GT(small.f_lat_n, 0.0);
  EXPECT_NEAR(small.aligning_nm,
              -0.02 * small.f_lat_n / std::sqrt(1 + small.combined_slip * small.combined_slip),
              1e-12);
  EXPECT_LT(small.aligning_nm, 0.0) << "turned right, into the path";
  const TyreOutput sliding = tyre_forces(t, rolling(10, -8.0));
  EXPECT_LT(std::fabs(sliding.aligning_nm),
            0.2 * std::fabs(small.aligning_nm) * std::fabs(sliding.f_lat_n / small.f_lat_n));
}

// --- The wheel's spin: brake and drive torques ---------------------------------------------------

TEST(Tyre, AHardBrakeLocksTheWheelAndSlidesAtTheSlidingShare) {
  const TyreParams t = tyre();
  TyreInput in = rolling(8, 0);
  TyreOutput out;
  for (int i = 0; i < 50; ++i) {
    in.brake_torque_nm = 1000;
    out = tyre_forces(t, in);
    in.spin_rad_s = out.spin_rad_s;
  }
  EXPECT_EQ(out.spin_rad_s, 0.0);
  EXPECT_NEAR(out.slip_ratio, -1.0, 1e-9);
  const double r = 20.0 * kTyreLoad / (kTyreMu * kTyreLoad);
  EXPECT_NEAR(out.f_long_n, -kTyreMu * kTyreLoad * magic(t, r), 1e-6);
}

// A locked wheel at walking pace is a damper of K N / v_ref on what it pushes, 10 kN s/m here:
// stepped explicitly against a 3 kg contact it throws the body back faster than it came. Solved
// with the contact's mass, it only slows it, as a damper does: the linear force
// -K N v / (v_ref (1 + K N dt / (v_ref m))), then the ellipse's share.
TEST(Tyre, ALockedWheelSlowsALightBodyAndNeverThrowsItBack) {
  const TyreParams t = tyre();
  const double mass = 3.0, mu = 20.0;  // grip enough that the law, not the ellipse, decides
  auto first_speed_after = [&](double inverse_mass) {
    TyreInput in = rolling(0.5, 0);  // under the slip floor of 1 m/s
    in.mu = mu;
    in.spin_rad_s = 0;
    in.brake_torque_nm = 5000;  // more than the tyre's linear force can turn
    in.contact_inverse_mass = inverse_mass;
    const TyreOutput out = tyre_forces(t, in);
    EXPECT_EQ(out.spin_rad_s, 0.0);
    return in.v_long_mps + out.f_long_n * in.dt / mass;
  };
  EXPECT_LT(first_speed_after(0.0), 0.0) << "explicit, the body is thrown back";
  const double k = 20.0 * kTyreLoad / 1.0;
  const double linear = -k * 0.5 / (1 + k * kTyreStep / mass);
  const double r = std::fabs(linear) / (mu * kTyreLoad);
  EXPECT_NEAR(first_speed_after(1 / mass), 0.5 + linear * magic(t, r) / r * kTyreStep / mass,
              1e-12);

  TyreInput in = rolling(0.5, 0);
  in.spin_rad_s = 0;
  in.contact_inverse_mass = 1 / mass;
  for (int i = 0; i < 240; ++i) {
    in.brake_torque_nm = 1000;
    const TyreOutput out = tyre_forces(t, in);
    const double v = in.v_long_mps + out.f_long_n * in.dt / mass;
    ASSERT_GE(v, 0.0) << "step " << i;
    ASSERT_LE(v, in.v_long_mps) << "step " << i;
    in.v_long_mps = v;
    in.spin_rad_s = out.spin_rad_s;
  }
  EXPECT_LT(in.v_long_mps, 1e-6);
}

// A free wheel spun up (or held back) against a light body: the tyre moves energy between the
// spin and the body and burns some in the slip, and never makes any. Each step, 1/2 I w^2 +
// 1/2 m v^2 does not grow, and the slip velocity neither overshoots nor changes sign.
TEST(Tyre, AFreeWheelAndALightBodyOnlyLoseEnergyToTheSlip) {
  for (double mu : {10.0, 0.5})
    for (const auto& [spin, v] : {std::pair{20.0, 1.0}, {0.0, 3.0}, {-5.0, 0.4}, {40.0, 8.0}}) {
      const double mass = 2.0;
      TyreInput in = rolling(v, 0);
      in.spin_rad_s = spin;
      in.contact_inverse_mass = 1 / mass;
      in.mu = mu;
      auto energy = [&] {
        return 0.5 * in.spin_inertia * in.spin_rad_s * in.spin_rad_s +
               0.5 * mass * in.v_long_mps * in.v_long_mps;
      };
      for (int i = 0; i < 120; ++i) {
        const double before = energy(), slip = in.spin_rad_s * in.radius_m - in.v_long_mps;
        const TyreOutput out = tyre_forces(tyre(), in);
        in.v_long_mps += out.f_long_n * in.dt / mass;
        in.spin_rad_s = out.spin_rad_s;
        const double slip_after = in.spin_rad_s * in.radius_m - in.v_long_mps;
        ASSERT_LE(energy(), before * (1 + 1e-12)) << spin << " " << v << " step " << i;
        ASSERT_LE(std::fabs(slip_after), std::fabs(slip) + 1e-12) << spin << " " << v;
        ASSERT_GE(slip_after * slip, -1e-24) << spin << " " << v << " step " << i;
      }
    }
}

// The drive goes through the contact: the torque turns the wheel and the tyre pushes the body
// with what its slip makes. With grip, a body of mass m takes T / R less the wheel's own share,
// at a small slip ratio; on a slippery surface the same torque spins the wheel up past the
// peak, and the body gets only the sliding share of mu N.
TEST(Tyre, TheDriveTorqueSpinsTheWheelAndTheTyrePushesWhatItsGripAllows) {
  const TyreParams t = tyre();
  const double mass = 100.0, torque = 60.0;  // 200 N at a 0.3 m wheel: 0.05 g of the load
  auto drive = [&](double mu, double* slip_ratio, double* force) {
    TyreInput in = rolling(5, 0);
    in.mu = mu;
    in.contact_inverse_mass = 1 / mass;
    TyreOutput out;
    for (int i = 0; i < 240; ++i) {
      in.drive_torque_nm = torque;
      out = tyre_forces(t, in);
      in.v_long_mps += out.f_long_n * in.dt / mass;
      in.spin_rad_s = out.spin_rad_s;
      in.carcass_slip_ratio = out.carcass_slip_ratio;
    }
    *slip_ratio = out.slip_ratio;
    *force = out.f_long_n;
    return in.v_long_mps;
  };
  double kappa = 0, force = 0;
  const double v_grip = drive(0.8, &kappa, &force);
  // All but the wheel's spin-up: m a = F, I a / R = T - F R.
  const double expected = torque / 0.3 * mass / (mass + 0.1 / (0.3 * 0.3));
  EXPECT_NEAR(force, expected, 0.01 * expected);
  EXPECT_NEAR(v_grip, 5 + expected / mass, 0.02);
  EXPECT_GT(kappa, 0.0);
  EXPECT_LT(kappa, 0.05);
  const double v_ice = drive(0.1, &kappa, &force);  // 50 N of grip against 200 N of drive
  EXPECT_GT(kappa, 1.0) << "spun up";
  EXPECT_NEAR(force, 0.1 * kTyreLoad * magic(t, 20.0 * kappa * kTyreLoad / (0.1 * kTyreLoad)), 0.5);
  EXPECT_LT(v_ice, 5 + 0.1 * kTyreLoad / mass + 1e-9);
}

// Relaxed: the longitudinal force builds up over its own relaxation length as the wheel rolls,
// 1 - 1/e of a new slip ratio's after one length.
TEST(Tyre, TheDriveForceBuildsUpOverTheLongitudinalRelaxationLength) {
  TyreParams t = tyre();
  t.longitudinal_relaxation_length_m = 0.1;
  const double v = 6.0;
  TyreInput in = held_slip(v, 0, 0.002);
  in.mu = 1000;                                                    // the law alone
  const int per_length = int(std::lround(0.1 / (v * kTyreStep)));  // 4 steps
  TyreOutput out;
  for (int i = 1; i <= 6 * per_length; ++i) {
    out = tyre_forces(t, in);
    in.carcass_slip_ratio = out.carcass_slip_ratio;
    if (i == per_length) {
      EXPECT_NEAR(out.carcass_slip_ratio / 0.002, 1 - std::exp(-1.0), 1e-6);
    }
  }
  EXPECT_NEAR(out.f_long_n, 20.0 * kTyreLoad * 0.002, 0.01 * 20.0 * kTyreLoad * 0.002);
}

// --- The carcass's relaxation length ----------------------------------------------------------

TyreParams lagging_tyre(double relaxation_length_m) {
  TyreParams t = tyre();
  t.relaxation_length_m = relaxation_length_m;
  return t;
}

// Pacejka's definition: a new slip angle's side force reaches 1 - 1/e of its steady value once
// the wheel has rolled one relaxation length, and all of it (to 1 %) after five (the law alone:
// grip enough that the ellipse takes nothing).
TEST(Tyre, TheSideForceBuildsUpOverTheRelaxationLength) {
  for (const auto& [sigma, v] : {std::pair{0.2, 4.8}, {0.05, 1.2}}) {
    const TyreParams t = lagging_tyre(sigma);
    TyreInput in = rolling(v, -0.02 * v);  // a slip angle of atan(0.02), held
    in.mu = 1000;
    const double steady = 12.0 * kTyreLoad * std::atan(0.02);
    const int per_length = int(std::lround(sigma / (v * in.dt)));  // 10 steps at either
    TyreOutput out;
    for (int i = 1; i <= 5 * per_length; ++i) {
      out = tyre_forces(t, in);
      in.carcass_slip_rad = out.carcass_slip_rad;
      in.spin_rad_s = out.spin_rad_s;
      if (i == 1) {
        EXPECT_LT(out.f_lat_n, 0.2 * steady) << "not at once";
      }
      if (i == per_length) {
        EXPECT_NEAR(out.f_lat_n / steady, 1 - std::exp(-1.0), 1e-6);
      }
    }
    EXPECT_NEAR(out.f_lat_n / steady, 1.0, 0.01);
    EXPECT_NEAR(out.slip_angle_rad, -std::atan(0.02), 1e-12);  // the wheel's own, at once
  }
}

// Relaxed onto a steady slip angle the lag is gone: the force is the law's at any relaxation
// length; and at zero length the tyre is instant.
TEST(Tyre, ARelaxedCarcassGivesTheSteadyLaw) {
  TyreInput in = rolling(10, -0.1);
  const double instant = tyre_forces(tyre(), in).f_lat_n;
  in.carcass_slip_rad = std::atan2(-0.1, 10);
  for (double sigma : {0.0, 0.05, 0.3})
    EXPECT_NEAR(tyre_forces(lagging_tyre(sigma), in).f_lat_n, instant, 1e-9) << sigma;
  in.carcass_slip_rad = 0.3;  // whatever it held, an instant tyre forgets
  EXPECT_NEAR(tyre_forces(lagging_tyre(0.0), in).f_lat_n, instant, 1e-9);
}

// The state is the lagged slip itself (Pacejka's single contact point): sliding far past the
// peak it holds the slip angle, the force is the ellipse's share of its linear force (never
// past the friction), and the carcass's stored energy is that force's: F^2 / 2k, k = K_alpha N
// / sigma (a sliding tread deflects it only as far as the road's friction loads it).
TEST(Tyre, TheCarcassHoldsTheLaggedSlipAndTheEnergyOfTheForceItCarries) {
  const TyreParams t = lagging_tyre(0.1);
  TyreInput in = rolling(8, 3.0);  // 20 deg of slip: far past the peak
  in.carcass_slip_rad = std::atan2(3.0, 8);
  const TyreOutput out = tyre_forces(t, in);
  EXPECT_LE(std::fabs(out.f_lat_n), kTyreMu * kTyreLoad);
  EXPECT_NEAR(out.carcass_slip_rad, std::atan2(3.0, 8), 1e-12) << "relaxed: the slip angle";
  const double k = 12.0 * kTyreLoad / 0.1;
  EXPECT_NEAR(
      tyre_carcass_energy_j(t, kTyreLoad, kTyreLoad, out.carcass_slip_rad, 0.0, out.combined_slip),
      out.f_lat_n * out.f_lat_n / (2 * k), 1e-12);
  EXPECT_EQ(tyre_carcass_energy_j(lagging_tyre(0.0), kTyreLoad, kTyreLoad, 0.3, 0.0, 0.0), 0.0);
  // The longitudinal carcass likewise: F_x^2 / 2k_x, k_x = K_kappa N / sigma_x (in the linear
  // range, where the share is 1).
  TyreParams tx = tyre();
  tx.longitudinal_relaxation_length_m = 0.05;
  EXPECT_NEAR(tyre_carcass_energy_j(tx, kTyreLoad, kTyreLoad, 0.0, 0.01, 1e-12),
              std::pow(20.0 * kTyreLoad * 0.01, 2) / (2 * 20.0 * kTyreLoad / 0.05), 1e-12);
}

// A steady slide gives the Magic Formula's force whatever the step's length against the
// relaxation length: held at 20 deg of slip angle, from walking pace to speed, the lagged tyre
// settles on the instant tyre's force. (When
// the lag kept the shared-out force it settled at s (1 - e) / (1 - s e) of it: a third at
// walking pace.)
TEST(Tyre, ASteadySlideSettlesOnTheMagicFormulasForceAtAnyStep) {
  for (const double v : {1.0, 1.5, 4.0, 12.0}) {
    TyreParams t = lagging_tyre(0.15);
    t.longitudinal_relaxation_length_m = 0.05;
    TyreInput in = rolling(v, std::tan(20.0 * std::numbers::pi / 180) * v);
    TyreOutput out;
    for (int i = 0; i < 4000; ++i) {
      out = tyre_forces(t, in);
      in.carcass_slip_rad = out.carcass_slip_rad;
      in.carcass_slip_ratio = out.carcass_slip_ratio;
      in.spin_rad_s = out.spin_rad_s;
    }
    TyreInput relaxed = in;
    const TyreOutput instant = tyre_forces(tyre(), relaxed);
    EXPECT_NEAR(out.f_lat_n, instant.f_lat_n, 1e-6 * kTyreLoad) << v << " m/s";
    EXPECT_GT(std::fabs(out.f_lat_n), 0.7 * kTyreMu * kTyreLoad) << v << " m/s: sliding grip";
  }
}

// What the lag is for: a contact whose sideways motion carries a light mass (3 kg here, about
// the bicycle's frame at a contact, with the rider's rotation locked to it), at 2.5 m/s, where
// C N / V of damping removes the sideways slip 3.3 times over in one step. Instant, the slip
// flips sign every step and rings up to the friction limit; with 5 cm of relaxation the mass's
// and the carcass's energy together never exceed what the slip started with, and die away.
TEST(Tyre, TheLagKeepsALightContactFromRinging) {
  const double mass = 3.0, v = 2.5;
  const double start = 0.5 * mass * 0.05 * 0.05;
  auto run = [&](double sigma, double* most) {
    const TyreParams t = lagging_tyre(sigma);
    TyreInput in = rolling(v, 0.05);
    double largest = 0;
    *most = 0;
    for (int i = 0; i < 240; ++i) {
      const TyreOutput out = tyre_forces(t, in);
      in.v_lat_mps += out.f_lat_n * in.dt / mass;
      in.carcass_slip_rad = out.carcass_slip_rad;
      in.spin_rad_s = out.spin_rad_s;
      const double now = 0.5 * mass * in.v_lat_mps * in.v_lat_mps +
                         tyre_carcass_energy_j(t, in.load_n, kTyreLoad, out.carcass_slip_rad, 0.0,
                                               out.combined_slip);
      *most = std::max(*most, now);
      largest = std::max(largest, std::fabs(in.v_lat_mps));
    }
    return std::pair{largest, std::fabs(in.v_lat_mps)};
  };
  double most = 0;
  const double instant_largest = run(0.0, &most).first;
  EXPECT_GT(instant_largest, 0.2) << "instant, it rings up";
  EXPECT_GT(most, 10 * start);
  const auto [largest, end] = run(0.05, &most);
  EXPECT_LE(largest, 0.05 + 1e-12);
  EXPECT_LT(end, 1e-3);
  EXPECT_LE(most, start) << "no energy appears";
}

}  // namespace
}  // namespace singletrack
