// The small laws the vehicle is built from, one at a time: gradual leaning (seed 001 sec. 3.4),
// the steering law (seed 000 eq. 3), the suspension, the stabiliser's bounds (the tyre's law:
// tyre_test.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "singletrack/angles.hpp"
#include "vehicle/lean_filter.hpp"
#include "vehicle/steering_law.hpp"
#include "vehicle/suspension.hpp"
#include "vehicle/wheel_contact.hpp"

namespace singletrack {
namespace {

LeanFilterParams seed_filter() {
  return {150.0, 50.0, 5.0};
}

TEST(LeanFilter, RateAndAccelerationStayWithinTheSeedLimitsAndItNeverOvershoots) {
  const LeanFilter f(seed_filter());
  LeanFilterState s;
  const double dt = 1.0 / 240;
  double last = 0, last_rate = 0, peak_rate = 0;
  for (int i = 0; i < 240 * 3; ++i) {
    const double v = f.update(s, 30 * kRadPerDeg, dt);
    const double rate = (v - last) / dt;
    EXPECT_LE(rate, 50 * kRadPerDeg + 1e-9);  // 50 deg/s
    if (rate > last_rate) {
      EXPECT_LE((rate - last_rate) / dt, 150 * kRadPerDeg + 1e-6);  // 150 deg/s^2
    }
    EXPECT_LE(v, 30 * kRadPerDeg + 1e-12);  // no overshoot
    peak_rate = std::max(peak_rate, rate);
    last = v;
    last_rate = rate;
  }
  EXPECT_NEAR(s.value_rad, 30 * kRadPerDeg, 1e-9);
  EXPECT_NEAR(peak_rate, 50 * kRadPerDeg, 1e-6);  // reaches the rate limit on a 30 deg change
}

TEST(LeanFilter, ReachingTheRateLimitTakesAThirdOfASecond) {
  // 50 deg/s at 150 deg/s^2: 1/3 s, covering 50 * (1/3) / 2 = 8.3 deg.
  const LeanFilter f(seed_filter());
  LeanFilterState s;
  const double dt = 1.0 / 1000;
  for (int i = 0; i < 333; ++i) f.update(s, 40 * kRadPerDeg, dt);
  EXPECT_NEAR(s.value_rad, 8.33 * kRadPerDeg, 0.1 * kRadPerDeg);
  EXPECT_NEAR(s.rate_rad_s, 50 * kRadPerDeg, 0.5 * kRadPerDeg);
}

TEST(LeanFilter, StopsOnTheWindowWithOmegaSquaredOverTwoDeltaPhi) {
  // Entering the 5 deg window at 50 deg/s, the stop takes 2 * 5 / 50 = 0.2 s.
  const LeanFilter f(seed_filter());
  LeanFilterState s;
  const double dt = 1.0 / 1000;
  int i = 0;
  while (s.value_rad < 25 * kRadPerDeg) f.update(s, 30 * kRadPerDeg, dt), ++i;
  const int entered = i;
  while (s.value_rad < 30 * kRadPerDeg - 1e-9) f.update(s, 30 * kRadPerDeg, dt), ++i;
  EXPECT_NEAR((i - entered) * dt, 0.2, 0.03);
}

// The time a filter takes to come within 0.05 deg of a fixed input `to_deg` from rest at 0.
double time_to_reach_s(double to_deg, double dt) {
  const LeanFilter f(seed_filter());
  LeanFilterState s;
  int i = 0;
  while (std::fabs(s.value_rad - to_deg * kRadPerDeg) > 0.05 * kRadPerDeg && i < 100000) {
    const double v = f.update(s, to_deg * kRadPerDeg, dt);
    EXPECT_LE(v, to_deg * kRadPerDeg + 1e-12);  // no overshoot
    ++i;
  }
  return i * dt;
}

TEST(LeanFilter, ASmallChangeInsideTheWindowTakesTheTimeItsAccelerationAllows) {
  // 3 deg, all inside the 5 deg window: at 150 deg/s^2 up and the quicker stop, about
  // 2 sqrt(3 / 150) = 0.28 s at most -- and the same at any step rate. (Braking from the
  // window's edge whatever the rate, it crept on at max_accel dt per step: 5 s at 240 Hz.)
  for (const double to : {1.0, 3.0, 4.9}) {
    const double fast = time_to_reach_s(to, 1.0 / 1000), slow = time_to_reach_s(to, 1.0 / 120);
    EXPECT_LT(fast, 2 * std::sqrt(to / 150.0)) << to << " deg";
    EXPECT_NEAR(fast, slow, 0.03) << to << " deg";
  }
}

TEST(LeanFilter, FollowsAMovingInputWithoutLaggingByTheWindow) {
  // A lean key held ramps the input at 30 deg/s in frames of 1/60 s; a swung stick moves it
  // as a sine. The target keeps within a few degrees, far inside the 5 deg window it once
  // lagged by, and never passes the input.
  const LeanFilter f(seed_filter());
  const double dt = 1.0 / 240;
  LeanFilterState ramp, swing;
  double ramp_lag = 0, swing_lag = 0;
  for (int i = 0; i < 240 * 4; ++i) {
    const double t = i * dt;
    const double frame_t = std::floor(t * 60) / 60;
    const double ramp_in = std::min(10.0 * frame_t, 30.0) * kRadPerDeg;  // 10 deg/s, to 30 deg
    const double swing_in = 8 * std::sin(2 * std::numbers::pi * 0.5 * t) * kRadPerDeg;
    const double r = f.update(ramp, ramp_in, dt), w = f.update(swing, swing_in, dt);
    EXPECT_LE(r, ramp_in + 1e-12);
    if (t > 0.5) ramp_lag = std::max(ramp_lag, ramp_in - r);
    if (t > 1.0) swing_lag = std::max(swing_lag, std::fabs(swing_in - w));
  }
  EXPECT_LT(ramp_lag, 1.0 * kRadPerDeg);
  EXPECT_LT(swing_lag, 2.5 * kRadPerDeg);
}

SteeringParams steering() {
  SteeringParams p;
  p.cs = 40;
  p.cn = 2;
  p.cy = 3;
  p.min_speed_mps = 2;
  p.steer_lock_deg = 45;
  return p;
}

TEST(SteeringLaw, IsEquationThreeOverSpeed) {
  const double rh = handlebar_angle(steering(), 0.1, 0.12, 0.02, 8.0);
  EXPECT_NEAR(rh, (40 * (0.1 - 0.12) + 2 * 0.1 + 3 * 0.02) / 8.0, 1e-12);
  // Wanting more right lean than there is steers left first (countersteering).
  EXPECT_LT(handlebar_angle(steering(), 0.0, 0.2, 0.0, 8.0), 0.0);
  // Leaning right with nothing asked steers right, under the lean.
  EXPECT_GT(handlebar_angle(steering(), 0.1, 0.1, 0.0, 8.0), 0.0);
}

TEST(SteeringLaw, FloorsTheSpeedAndClampsToTheLock) {
  EXPECT_DOUBLE_EQ(handlebar_angle(steering(), 0.01, 0.0, 0.0, 0.0),
                   handlebar_angle(steering(), 0.01, 0.0, 0.0, 2.0));
  EXPECT_DOUBLE_EQ(handlebar_angle(steering(), 1.0, 0.0, 0.0, 3.0), 45 * kRadPerDeg);
  EXPECT_DOUBLE_EQ(handlebar_angle(steering(), -1.0, 0.0, 0.0, 3.0), -45 * kRadPerDeg);
  // zeta = delta cos(lambda), seed 001 sec. 2.3.
  EXPECT_NEAR(ground_steer_angle(0.1, 16 * kRadPerDeg), 0.1 * std::cos(16 * kRadPerDeg), 1e-15);
}

// The most bar a rider uses: the tightest turn the grip allows, L mu g / v^2, plus the slip
// angle where the tyre's force peaks, mu / C, over cos(lambda); eq. 3 is clamped to it.
TEST(SteeringLaw, ClampsToWhatTheFrontTyreCanUse) {
  SteeringParams p = steering();
  p.wheelbase_m = 1.48;
  TyreParams t;
  t.cornering_stiffness_per_rad = 10;
  const double caster = 27 * kRadPerDeg, g = 9.81;
  const double at_12 = grip_steer_limit(p, t, 0.8, g, caster, 12.0);
  EXPECT_NEAR(at_12, (1.48 * 0.8 * g / 144.0 + 0.08) / std::cos(caster), 1e-12);
  EXPECT_NEAR(at_12 / kRadPerDeg, 10.3, 0.1);
  // Faster, less; on ice, less; at walking pace (the speed floored) far past the lock.
  EXPECT_LT(grip_steer_limit(p, t, 0.8, g, caster, 20.0), at_12);
  EXPECT_LT(grip_steer_limit(p, t, 0.1, g, caster, 12.0), at_12);
  EXPECT_GT(grip_steer_limit(p, t, 0.8, g, caster, 0.5), 45 * kRadPerDeg);
  EXPECT_DOUBLE_EQ(handlebar_angle(p, -1.0, 0.0, 0.0, 12.0, at_12), -at_12);
  EXPECT_DOUBLE_EQ(handlebar_angle(p, -1.0, 0.0, 0.0, 3.0, 2.0),
                   -45 * kRadPerDeg);  // the lock first
}

// --- Suspension -------------------------------------------------------------------------------

WheelParams fork() {
  WheelParams p;
  p.suspension_length_m = 0.4;
  p.suspension_travel_m = 0.3;
  p.spring_n_per_m = 12000;
  p.spring_preload_n = 500;
  p.damping_n_s_per_m = 1400;
  p.rebound_damping_n_s_per_m = 2800;
  return p;
}

SuspensionMotion motion(double compression, double rate, double approach) {
  return {compression, rate, approach, 60.0, 1.0 / 240};
}

TEST(Suspension, SpringAndDamperWithinTheTravelAndNeverPulling) {
  const WheelParams p = fork();
  EXPECT_DOUBLE_EQ(suspension_load_n(p, motion(0.1, 0.5, 0.5)), 500 + 12000 * 0.1 + 1400 * 0.5);
  EXPECT_DOUBLE_EQ(suspension_load_n(p, motion(0.1, -2.0, 0.0)), 0.0);         // rebounding fast
  EXPECT_NEAR(suspension_load_n(p, motion(0.0005, 0.0, 0.0)), 250 + 6, 1e-9);  // preload ramp
}

// A damper has a coefficient for each way: bump on the compression rate, rebound on the
// extension rate (motorcycle dampers are set some 2-3 times stiffer in rebound).
TEST(Suspension, DampsBumpAndReboundEachWithItsOwnCoefficient) {
  const WheelParams p = fork();
  EXPECT_DOUBLE_EQ(suspension_force_n(p, 0.1, 0.2), 500 + 12000 * 0.1 + 1400 * 0.2);
  EXPECT_DOUBLE_EQ(suspension_force_n(p, 0.1, -0.2), 500 + 12000 * 0.1 - 2800 * 0.2);
  EXPECT_DOUBLE_EQ(suspension_force_n(p, 0.1, 0.0), 500 + 12000 * 0.1);
  // The tyre's own vertical spring under a wheel's mass damps alike both ways.
  WheelParams w = p;
  w.tyre_stiffness_n_per_m = 100000;
  w.tyre_damping_n_s_per_m = 150;
  w.tyre_deflection_limit_m = 0.05;
  const WheelParams tyre = tyre_vertical_spring(w);
  EXPECT_DOUBLE_EQ(suspension_force_n(tyre, 0.01, 0.5), 100000 * 0.01 + 150 * 0.5);
  EXPECT_DOUBLE_EQ(suspension_force_n(tyre, 0.01, -0.5), 100000 * 0.01 - 150 * 0.5);
}

TEST(Suspension, BumpStopPastTheTravelTwentyTimesTheSpring) {
  const WheelParams p = fork();
  EXPECT_NEAR(suspension_load_n(p, motion(0.32, 0.0, 1.0)), 500 + 12000 * 0.32 + 20 * 12000 * 0.02,
              1e-9);
}

// Bottomed out far past the travel (the ground deep inside the wheel), the bump stop is a rigid
// stop: the load past the spring at full travel, over one step, is the momentum of the wheel's
// end of the bike coming into the ground -- it stops it and no more.
TEST(Suspension, DeepPastTheTravelTheBumpStopIsARigidStop) {
  const WheelParams p = fork();
  const SuspensionMotion m = motion(0.7, 100.0, 0.05);
  const double at_full_travel = 500 + 12000 * 0.3;
  const double load = suspension_load_n(p, m);
  EXPECT_NEAR((load - at_full_travel) * m.dt, m.end_mass_kg * m.approach_mps, 1e-9);
  // Not coming in, it only holds what the spring at full travel does.
  EXPECT_DOUBLE_EQ(suspension_load_n(p, motion(0.7, 100.0, 0.0)), at_full_travel);
}

// The energy it holds is the force it gives back extending (not coming in), integrated over the
// compression; coming in, it pushes at least that hard, so the stop never makes energy. (Counted
// as the bump stop's full force, a ray landing 1.1 m inside the motocross's front wheel -- on a
// barrier's top beside it -- "stored" 87 kJ the capped stop could never give back.)
TEST(Suspension, StoredEnergyIsTheForceItGivesBackIntegrated) {
  const WheelParams p = fork();
  for (const double c : {0.0004, 0.05, 0.3, 0.33, 0.7}) {
    double integral = 0;
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * c / n;
      integral += suspension_load_n(p, motion(x, 0.0, 0.0)) * c / n;
      if (i % 1000 == 0) {
        EXPECT_GE(suspension_load_n(p, motion(x, 0.0, 2.0)),
                  suspension_load_n(p, motion(x, 0.0, 0.0)))
            << x;
      }
    }
    EXPECT_NEAR(suspension_spring_energy_j(p, c), integral, 1e-6 * (1 + integral)) << c;
  }
  EXPECT_NEAR(suspension_spring_energy_j(p, 0.7) - suspension_spring_energy_j(p, 0.3),
              (500 + 12000 * 0.3) * 0.4, 1e-9);
}

// --- What a wheel's ray met -------------------------------------------------------------------

// A fork of 0.4 m with 0.3 m of travel on a 0.36 m wheel: the ray reaches 0.76 m below the mount.
TEST(WheelGround, TheTyreRollsOnGroundUnderItNotOnAWallOrBesideTheWheel) {
  WheelParams p = fork();
  p.radius_m = 0.36;
  const double level = 1.0, deg = std::numbers::pi / 180;
  EXPECT_EQ(wheel_ground(p, level, 0.25), WheelGround::rolling);
  EXPECT_EQ(wheel_ground(p, level, 0.4), WheelGround::out_of_reach);  // just touching
  EXPECT_EQ(wheel_ground(p, level, 0.6), WheelGround::out_of_reach);
  // Leant or on a slope up to 75 deg from the wheel's plane it rolls; a face steeper is a wall's.
  EXPECT_EQ(wheel_ground(p, std::cos(55 * deg), 0.25), WheelGround::rolling);
  EXPECT_EQ(wheel_ground(p, std::cos(74.9 * deg), 0.25), WheelGround::rolling);
  EXPECT_EQ(wheel_ground(p, std::cos(75.1 * deg), 0.25), WheelGround::too_steep);
  EXPECT_EQ(wheel_ground(p, 0.0, 0.25), WheelGround::too_steep);
  EXPECT_EQ(wheel_ground(p, -0.5, 0.25), WheelGround::too_steep);  // an overhang's underside
  // Bottomed out (0.1 m) the hub is a radius above the ground: a surface above that is beside
  // the wheel, one below it is under the tyre, however deep in the bump stop.
  EXPECT_EQ(wheel_ground(p, level, 0.1 - 0.36 + 0.001), WheelGround::rolling);
  EXPECT_EQ(wheel_ground(p, level, 0.1 - 0.36 - 0.001), WheelGround::beside_wheel);
  EXPECT_EQ(wheel_ground(p, level, -0.6), WheelGround::beside_wheel);
}

}  // namespace
}  // namespace singletrack
