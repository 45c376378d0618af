// The stabiliser (seed 000 sec. 4.3; vehicle/stabiliser): each axis a clamped spring-damper,
// roll through the washout and faded with cos(pitch), pitch towards the ground's pitch plus
// the rider's lean -- towards the flight path high in the air -- and only with a wheel off the
// ground; the work it does is booked step by step as its torque over the frame's turning.
#include "vehicle/stabiliser.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace singletrack {
namespace {

TEST(Stabiliser, SpringDamperClampedAndSwitchable) {
  StabiliserAxis a{true, 1000, 100, 50};
  EXPECT_DOUBLE_EQ(stabiliser_torque(a, 0.02, 0.0, 0.1), 1000 * 0.02 - 100 * 0.1);
  EXPECT_DOUBLE_EQ(stabiliser_torque(a, 1.0, 0.0, 0.0), 50);
  EXPECT_DOUBLE_EQ(stabiliser_torque(a, -1.0, 0.0, 0.0), -50);
  a.enabled = false;
  EXPECT_DOUBLE_EQ(stabiliser_torque(a, 1.0, 0.0, 0.0), 0.0);
}

TEST(Stabiliser, RollWashoutForgetsAStandingErrorOverItsLengthOfTravel) {
  const double dt = 1.0 / 240;
  double e = 0, memory = 0;
  for (int i = 0; i < 240 * 10; ++i) e = roll_washout(20.0, memory, 0.1, 10.0, dt);  // 100 m
  EXPECT_LT(std::fabs(e), 0.1 * 0.01);
  double standing = 0;
  for (int i = 0; i < 240 * 10; ++i) e = roll_washout(20.0, standing, 0.1, 0.0, dt);  // at rest
  EXPECT_DOUBLE_EQ(e, 0.1);
}

// The roll axis acts about the frame's forward axis and fades with cos(pitch): whole on the
// level, half at 60 deg nose up or down, nothing with the frame upright on its tail.
TEST(Stabiliser, RollAxisFadesWithTheCosineOfThePitch) {
  const StabiliserAxis a{true, 3000, 300, 1200};
  const double full = stabiliser_torque(a, 0.1, 0.0, 0.2);
  EXPECT_DOUBLE_EQ(roll_stabiliser_torque(a, 0.1, 0.2, 0.0), full);
  EXPECT_NEAR(roll_stabiliser_torque(a, 0.1, 0.2, std::numbers::pi / 3), 0.5 * full, 1e-9);
  EXPECT_NEAR(roll_stabiliser_torque(a, 0.1, 0.2, -std::numbers::pi / 3), 0.5 * full, 1e-9);
  EXPECT_NEAR(roll_stabiliser_torque(a, 0.1, 0.2, std::numbers::pi / 2), 0.0, 1e-9);
  EXPECT_NEAR(roll_stabiliser_torque(a, 1.0, 0.0, std::atan(0.1)), 1200 / std::sqrt(1.01), 1e-9);
}

StabiliserParams test_params() {
  StabiliserParams p;
  p.roll = {true, 3000, 300, 1200};
  p.pitch = {true, 2000, 200, 800};
  p.rider_lean_pitch_deg = 4.0;
  p.roll_washout_m = 20.0;
  p.landing_blend_m = 1.0;
  return p;
}

constexpr double kDt = 1.0 / 240;

StabiliserInput level_input() {
  StabiliserInput in;
  in.front_contact = in.rear_contact = true;
  in.front_ground = btVector3(1, 0, 0);
  in.dt = kDt;
  return in;
}

TEST(Stabiliser, RollsTowardsTheTargetAboutTheForwardAxisAndDampsTheRollRate) {
  const StabiliserParams p = test_params();
  const Heightmap flat(20, 20, 1.0, -10, -10);
  const Stabiliser stabiliser(p, flat);
  StabiliserState s;
  StabiliserInput in = level_input();
  in.lean_target_rad = 0.1;
  btVector3 t = stabiliser.torque(s, in);
  EXPECT_NEAR(double(t.x()), 3000 * 0.1, 1e-3);  // standing: nothing washed out, no rate yet
  EXPECT_NEAR(double(t.y()), 0.0, 1e-6);         // both wheels down: no pitch torque
  EXPECT_DOUBLE_EQ(s.pitch_nm, 0.0);
  EXPECT_TRUE(s.has_last_angles);
  // The bike leans 0.01 rad towards the target in the next step: the damper opposes the rate.
  in.roll_rad = 0.01;
  t = stabiliser.torque(s, in);
  EXPECT_NEAR(s.roll_nm, 3000 * 0.09 - 300 * 0.01 / kDt, 1e-6);
  EXPECT_NEAR(double(t.x()), s.roll_nm, 1e-3);
}

// The damper works on the error's rate: a bike leaning with its target, at the target's own
// rate, meets no damping; one leaning while the target holds still is damped by its whole rate.
TEST(Stabiliser, TheRollDamperActsOnTheErrorsRateNotTheLeanAskedFor) {
  const StabiliserParams p = test_params();
  const Heightmap flat(20, 20, 1.0, -10, -10);
  const Stabiliser stabiliser(p, flat);
  const double rate = 0.4;  // rad/s, the filter's lean rate (some 23 deg/s)
  for (const double target_rate : {rate, 0.0}) {
    StabiliserState s;
    StabiliserInput in = level_input();
    in.lean_target_rad = in.roll_rad = 0.1;
    in.lean_target_rate_rad_s = target_rate;
    stabiliser.torque(s, in);
    in.roll_rad = 0.1 + rate * kDt;                // the bike moves on at `rate` ...
    in.lean_target_rad = 0.1 + target_rate * kDt;  // ... the target at target_rate
    stabiliser.torque(s, in);
    const double error = in.lean_target_rad - in.roll_rad;
    EXPECT_NEAR(s.roll_nm, 3000 * error - 300 * (rate - target_rate), 1e-6) << target_rate;
  }
}

TEST(Stabiliser, TheAssistScalesTheTorqueAndAtZeroAppliesNothing) {
  const Heightmap flat(20, 20, 1.0, -10, -10);
  for (double level : {1.0, 0.5, 0.0}) {
    StabiliserParams p = test_params();
    p.roll.assist = p.pitch.assist = level;
    const Stabiliser stabiliser(p, flat);
    StabiliserState s;
    StabiliserInput in = level_input();
    in.lean_target_rad = 0.1;
    in.rear_contact = false;  // a stoppie: the pitch axis works too
    in.pitch_rad = 0.05;      // the target: the level ground's pitch, 0
    stabiliser.torque(s, in);
    EXPECT_NEAR(s.roll_nm, level * 3000 * 0.1 * std::cos(0.05), 1e-9) << level;
    EXPECT_NEAR(s.pitch_nm, level * 2000 * -0.05, 1e-9) << level;
  }
}

TEST(Stabiliser, AFootDownHoldsTheRollBelowItsSpeedWhateverTheAssist) {
  // Assist 0, a foot down below 1.5 m/s: full strength at a standstill, half at 0.75 m/s,
  // nothing from 1.5 m/s on.
  const Heightmap flat(20, 20, 1.0, -10, -10);
  StabiliserParams p = test_params();
  p.roll.assist = 0.0;
  p.foot_down_speed_mps = 1.5;
  const Stabiliser stabiliser(p, flat);
  for (const auto& [speed, share] :
       std::vector<std::pair<double, double>>{{0.0, 1.0}, {0.75, 0.5}, {1.5, 0.0}, {6.0, 0.0}}) {
    StabiliserState s;
    StabiliserInput in = level_input();
    in.roll_rad = -0.2;  // falling over to the left, the target upright
    in.speed_mps = speed;
    stabiliser.torque(s, in);
    // (The washout has forgotten a sliver of the error in the one step at speed.)
    const double error = 0.2 * (1.0 - kDt * speed / p.roll_washout_m);
    EXPECT_NEAR(s.roll_nm, share * 3000 * error, 1e-9) << speed;
  }
}

TEST(Stabiliser, PitchesTowardsTheGroundPlusTheRiderLeanWithAWheelUp) {
  const StabiliserParams p = test_params();
  const Heightmap flat(20, 20, 1.0, -10, -10);
  const Stabiliser stabiliser(p, flat);
  StabiliserState s;
  StabiliserInput in = level_input();
  in.rear_contact = false;  // a stoppie
  in.rider_lean = 1.0;      // leaning forward: the target is nose down
  in.pitch_rad = 0.05;
  const btVector3 t = stabiliser.torque(s, in);
  const double target = -4.0 * std::numbers::pi / 180;
  EXPECT_NEAR(s.pitch_nm, 2000 * (target - 0.05), 1e-6);
  // + pitch is nose up, a torque about -left.
  EXPECT_NEAR(double(t.y()), -s.pitch_nm, 1e-3);
}

TEST(Stabiliser, HighInTheAirItHoldsTheFlightPathNearTheGroundTheSlope) {
  const StabiliserParams p = test_params();
  const Heightmap flat(20, 20, 1.0, -10, -10);
  const Stabiliser stabiliser(p, flat);
  StabiliserInput in = level_input();
  in.front_contact = in.rear_contact = false;
  in.velocity = btVector3(10, 0, -2);
  const double path = std::atan2(-2.0, 10.0);
  in.rear_ground = btVector3(0, 0, 3);  // three landing blends up
  in.front_ground = btVector3(1, 0, 3);
  StabiliserState high;
  stabiliser.torque(high, in);
  EXPECT_NEAR(high.pitch_nm, 2000 * path, 1e-3);
  in.rear_ground = btVector3(0, 0, 0.5f);  // half way down the blend
  in.front_ground = btVector3(1, 0, 0.5f);
  StabiliserState low;
  stabiliser.torque(low, in);
  EXPECT_NEAR(low.pitch_nm, 2000 * 0.5 * path, 1e-3);
}

TEST(Stabiliser, ItsWorkIsItsTorqueOverTheFramesTurning) {
  const StabiliserParams p = test_params();
  const Heightmap flat(20, 20, 1.0, -10, -10);
  const Stabiliser stabiliser(p, flat);
  StabiliserState s;
  StabiliserInput in = level_input();
  in.lean_target_rad = 0.2;
  const btVector3 t = stabiliser.torque(s, in);
  const btVector3 omega(0.5f, 0.1f, 0.0f);
  EXPECT_NEAR(Stabiliser::work_j(s, omega), double(t.x()) * 0.5 * kDt, 1e-6);
  stabiliser.begin_step(s, omega);  // booked, and this step has no torque yet
  EXPECT_NEAR(s.work_j, double(t.x()) * 0.5 * kDt, 1e-6);
  EXPECT_DOUBLE_EQ(Stabiliser::work_j(s, omega), s.work_j);
}

}  // namespace
}  // namespace singletrack
