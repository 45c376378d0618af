// The rider and the engine (seed 001 sec. 2.7; the motocross engine): the power laws at their
// breakpoints, fatigue and recovery, pacing on a climb, gears, the rev limiter, the indicators.
#include "vehicle/drivetrain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "probe/crash_rules.hpp"
#include "singletrack/angles.hpp"
#include "singletrack/content_paths.hpp"
#include "singletrack/toml_reader.hpp"
#include "test_support.hpp"
#include "vehicle/engine.hpp"
#include "vehicle/indicators.hpp"
#include "vehicle/pedalling.hpp"
#include "vehicle_fixture.hpp"

namespace singletrack {
namespace {

constexpr double kPi = std::numbers::pi;

PedallingParams bicycle_pedalling() {
  return *test::vehicle_params("bicycle").pedalling;
}

// --- The formulas
// ---------------------------------------------------------------------------------

TEST(RiderPower, MaxAvailablePowerFollowsTheFatigueFormula) {
  const PedallingParams p = bicycle_pedalling();
  EXPECT_DOUBLE_EQ(p.p_max_w, 800.0);
  EXPECT_DOUBLE_EQ(p.p_med_w, 400.0);
  EXPECT_DOUBLE_EQ(p.p_min_w, 200.0);
  EXPECT_DOUBLE_EQ(max_available_power_w(p, 0.0), 800.0);
  EXPECT_DOUBLE_EQ(max_available_power_w(p, 0.25), 2 * 0.25 * (400.0 - 800.0) + 800.0);  // 600
  EXPECT_DOUBLE_EQ(max_available_power_w(p, 0.5), 400.0);
  EXPECT_DOUBLE_EQ(max_available_power_w(p, 0.75),
                   2 * (0.75 - 0.5) * (200.0 - 400.0) + 400.0);  // 300
  EXPECT_DOUBLE_EQ(max_available_power_w(p, 1.0), 200.0);
  // Continuous at f = 0.5 (the two branches meet at Pmed).
  EXPECT_NEAR(max_available_power_w(p, 0.5 - 1e-12), max_available_power_w(p, 0.5), 1e-6);
}

TEST(RiderPower, CadenceFactorFollowsTheSeedApproximation) {
  const PedallingParams p = bicycle_pedalling();
  EXPECT_DOUBLE_EQ(cadence_factor(p, 0.0), 0.5);
  EXPECT_NEAR(cadence_factor(p, 42.5), 0.5 + 0.25 * (1 - std::cos(kPi * 42.5 / 85)),
              1e-12);  // 0.75
  EXPECT_DOUBLE_EQ(cadence_factor(p, 85.0), 1.0);
  EXPECT_NEAR(cadence_factor(p, 127.5), 0.5 * (1 - std::cos(2 * kPi * 127.5 / 170)), 1e-12);  // 0.5
  EXPECT_NEAR(cadence_factor(p, 170.0), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(cadence_factor(p, 200.0), 0.0);
  EXPECT_DOUBLE_EQ(cadence_factor(p, -85.0), 1.0);  // a fixed gear pedalled backwards
  EXPECT_NEAR(cadence_factor(p, 85.0 - 1e-9), cadence_factor(p, 85.0), 1e-9);  // continuous at 85
}

TEST(RiderPower, S3XGearsAreTheHubsRatios) {
  const PedallingParams p = bicycle_pedalling();
  ASSERT_EQ(p.hub_ratios.size(), 3u);
  EXPECT_DOUBLE_EQ(p.hub_ratios[0], 0.625);  // -37.5 %
  EXPECT_DOUBLE_EQ(p.hub_ratios[1], 0.75);   // -25 %
  EXPECT_DOUBLE_EQ(p.hub_ratios[2], 1.0);    // direct drive
}

std::size_t row(const std::vector<double>& t, double time) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::fabs(t[i] - time) < std::fabs(t[best] - time)) best = i;
  return best;
}

// --- Fatigue
// ----------------------------------------------------------------------------------------

std::string long_flat(const std::string& vehicle, double duration, double speed,
                      const std::string& inputs) {
  return "track = \"flat:size_m=8000,cell_m=4\"\nvehicle = \"" + vehicle +
         "\"\nduration_s = " + std::to_string(duration) +
         "\noutput_hz = 10\n[start]\nx = -3900.0\nspeed_mps = " + std::to_string(speed) + "\n" +
         inputs;
}

TEST(Fatigue, FullEffortDrainsPmFromPmaxToPminAndEasyRidingRecoversWithin60s) {
  const test::Run run = test::run_text(
      long_flat("bicycle", 240.0, 8.0,
                "[[input]]\nt = 0.0\nthrottle = 1.0\n[[input]]\nt = 150.0\nthrottle = 0.3\n"));
  const auto t = run.telemetry.column("t");
  const auto pm = run.telemetry.column("max_available_power_w");
  const auto f = run.telemetry.column("fatigue");
  EXPECT_NEAR(pm[1], 800.0, 5.0);  // fresh
  double last = 1e9, eased_at_zero = -1;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (t[i] < 150.0) {
      EXPECT_LE(pm[i], last + 1e-9) << "Pm only decays at full effort, t=" << t[i];
      last = pm[i];
    } else if (f[i] == 0.0 && eased_at_zero < 0) {
      eased_at_zero = t[i];
    }
  }
  EXPECT_NEAR(pm[row(t, 149.0)], 200.0, 1.0);  // exhausted: Pmin
  EXPECT_DOUBLE_EQ(f[row(t, 149.0)], 1.0);
  ASSERT_GT(eased_at_zero, 0.0);
  EXPECT_LE(eased_at_zero - 150.0, 60.0 + 0.2);
  EXPECT_DOUBLE_EQ(run.summary.params.at("max_fatigue"), 1.0);
}

// Seed 001 sec. 4.3.2: a climb paced under half the available power leaves the rider fresh;
// climbing flat out exhausts him.
TEST(Fatigue, PacingAnEightPercentClimb) {
  auto climb = [](double throttle) {
    return test::run_text(
        "track = \"incline:grade_pct=8\"\nvehicle = \"bicycle\"\nduration_s = 150.0\n"
        "output_hz = 10\n[start]\nx = -900.0\nspeed_mps = 3.0\n[[input]]\nt = 0.0\nthrottle = " +
        std::to_string(throttle) + "\n");
  };
  const test::Run paced = climb(0.45), flat_out = climb(1.0);
  for (double f : paced.telemetry.column("fatigue")) EXPECT_EQ(f, 0.0);
  EXPECT_GT(paced.telemetry.column("speed_mps").back(), 1.0);  // it does climb
  EXPECT_DOUBLE_EQ(flat_out.telemetry.column("fatigue").back(), 1.0);
}

// --- Gears
// ------------------------------------------------------------------------------------------

TEST(Gears, AtTheSamePowerAHigherGearTurnsTheCranksSlowerByTheGearRatio) {
  auto cruise = [](int gear) {
    return test::run_text(
        long_flat("bicycle", 60.0, 9.0,
                  "[[input]]\nt = 0.0\npower_w = 200.0\ngear = " + std::to_string(gear) + "\n"));
  };
  const test::Run g2 = cruise(2), g3 = cruise(3);
  const double v2 = g2.telemetry.column("speed_mps").back(),
               v3 = g3.telemetry.column("speed_mps").back();
  EXPECT_NEAR(v2, v3, 1e-3 * v3);  // the power, not the gear, sets the speed
  const double c2 = g2.telemetry.column("cadence_rpm").back(),
               c3 = g3.telemetry.column("cadence_rpm").back();
  const auto& p = g2.summary.params;
  EXPECT_NEAR(c3 / c2, p.at("gear_2_ratio") / p.at("gear_3_ratio"), 1e-3);
  // Cadence from wheel speed, circumference and gear: c = v / (2 pi R) * 60 / ratio.
  EXPECT_NEAR(c3, v3 / (2 * kPi * p.at("rear_radius_m")) * 60 / p.at("gear_3_ratio"), 0.01 * c3);
  EXPECT_EQ(g2.telemetry.column("gear").back(), 2.0);
}

TEST(Gears, OnAClimbTheGearNearestTheBestCadenceIsFaster) {
  struct Result {
    double speed, cadence_gap;
  };
  auto climb = [](int gear) {
    const test::Run run = test::run_text(
        "track = \"incline:grade_pct=8\"\nvehicle = \"bicycle\"\nduration_s = 30.0\noutput_hz = "
        "10\n"
        "[start]\nx = -900.0\nspeed_mps = 4.0\n[[input]]\nt = 0.0\nthrottle = 1.0\ngear = " +
        std::to_string(gear) + "\n");
    const auto c = run.telemetry.column("cadence_rpm");
    double gap = 0;
    for (std::size_t i = c.size() / 2; i < c.size(); ++i) gap += std::fabs(c[i] - 85.0);
    return Result{run.telemetry.column("speed_mps").back(), gap / double(c.size() - c.size() / 2)};
  };
  std::vector<Result> r;
  for (int g = 1; g <= 3; ++g) r.push_back(climb(g));
  std::size_t best = 0, worst = 0, nearest = 0;
  for (std::size_t i = 1; i < r.size(); ++i) {
    if (r[i].speed > r[best].speed) best = i;
    if (r[i].speed < r[worst].speed) worst = i;
    if (r[i].cadence_gap < r[nearest].cadence_gap) nearest = i;
  }
  EXPECT_EQ(best, nearest) << "the fastest gear is the one pedalled nearest 85 rpm";
  EXPECT_GT(r[best].speed, r[worst].speed * 1.03);
}

// --- Motocross engine
// ---------------------------------------------------------------------------------

// Full throttle through the gears, shifting at the limiter: in each gear the rear wheel tops out
// where the engine hits the limiter, its rim at v = rev_limit (2 pi / 60) R / (primary x gear x
// final); the bike a little slower, by the slip ratio its tyre drives at (at most 5 %).
TEST(Engine, EachGearTopsOutAtTheLimiterSpeedItsRatioGives) {
  std::string inputs = "[[input]]\nt = 0.0\nthrottle = 1.0\ngear = 1\n";
  const double shift_at[] = {6.0, 10.0, 15.0, 22.0};
  for (int g = 2; g <= 5; ++g)
    inputs += "[[input]]\nt = " + std::to_string(shift_at[g - 2]) +
              "\ngear = " + std::to_string(g) + "\n";
  const test::Run run = test::run_text(long_flat("motocross", 40.0, 0.0, inputs));
  const auto& p = run.summary.params;
  const auto t = run.telemetry.column("t");
  const auto v = run.telemetry.column("speed_mps");
  const auto spin = run.telemetry.column("rear_spin_rad_s");
  const auto rpm = run.telemetry.column("engine_rpm");
  const double ends[] = {6.0, 10.0, 15.0, 22.0, 40.0};
  for (int g = 1; g <= 5; ++g) {
    const double expected = p.at("rev_limit_rpm") * 2 * kPi / 60 * p.at("rear_radius_m") /
                            p.at("gear_" + std::to_string(g) + "_ratio");
    const std::size_t i = row(t, ends[g - 1] - 0.1);
    // The limiter cuts the drive for whole steps: the rim swings a little about the limit, so
    // its mean over the gear's last half second.
    double rim = 0;
    const std::size_t from = row(t, ends[g - 1] - 0.5);
    for (std::size_t k = from; k <= i; ++k) rim += spin[k] * p.at("rear_radius_m");
    rim /= double(i - from + 1);
    EXPECT_NEAR(rim, expected, 0.02 * expected) << "gear " << g;
    EXPECT_LE(v[i], rim) << "gear " << g << ": the driven tyre slips";
    EXPECT_GT(v[i], 0.95 * expected) << "gear " << g;
    EXPECT_NEAR(rpm[i], p.at("rev_limit_rpm"), 0.02 * p.at("rev_limit_rpm")) << "gear " << g;
  }
}

TEST(Engine, ClosedThrottleBrakesWithTheEngine) {
  const test::Run run =
      test::run_text(long_flat("motocross", 4.0, 15.0, "[[input]]\nt = 0.0\ngear = 2\n"));
  const auto thrust = run.telemetry.column("thrust_n");
  EXPECT_LT(thrust.back(), -50.0);  // a retarding force through the rear wheel
  const test::Run coast =
      test::run_text(long_flat("motocross", 4.0, 15.0, "[[input]]\nt = 0.0\npower_w = 0.0\n"));
  EXPECT_LT(run.telemetry.column("speed_mps").back(),
            coast.telemetry.column("speed_mps").back() - 1.0);
}

// Engine braking opposes the way the rear wheel turns: rolling backwards in gear, the closed
// throttle holds the bike back as it does rolling forwards (it once pushed a bike rolling back
// down a hill faster, and a chaos episode gained 1 kJ coasting).
TEST(Engine, EngineBrakingOpposesTheWheelsTurningEitherWay) {
  const EngineParams p = *test::vehicle_params("motocross").engine;
  for (const double spin : {30.0, 60.0}) {
    const Engine engine(p);
    EngineState forwards = engine.initial_state(), backwards = engine.initial_state();
    const Engine::Step ahead = engine.update(forwards, spin, spin, 0.0, 2, 1.0 / 240);
    const Engine::Step back = engine.update(backwards, -spin, -spin, 0.0, 2, 1.0 / 240);
    ASSERT_LT(ahead.torque_nm, 0.0) << "spin " << spin;
    EXPECT_DOUBLE_EQ(back.torque_nm, -ahead.torque_nm) << "spin " << spin;
    // Either way the drivetrain takes power from the wheel, the same amount.
    EXPECT_LT(ahead.power_w, 0.0);
    EXPECT_DOUBLE_EQ(back.power_w, ahead.power_w);
  }
}

// The whole bike: facing up a 40 % hill from a standstill in first gear, closed throttle, it
// rolls back down, and the engine holds it to less than a free roll's speed.
TEST(Engine, RollingBackDownAHillInGearTheEngineHoldsTheBikeBack) {
  auto roll_back = [](const std::string& drive) {
    return test::run_text(
        "track = \"incline:grade_pct=40,size_m=400,cell_m=2\"\nvehicle = \"motocross\"\n"
        "duration_s = 6.0\noutput_hz = 10\n[start]\nx = 0.0\nspeed_mps = 0.0\n"
        "[[input]]\nt = 0.0\n" +
        drive);
  };
  const test::Run in_gear = roll_back("gear = 1\n");
  const test::Run free_roll = roll_back("power_w = 0.0\n");
  const auto v_gear = in_gear.telemetry.column("speed_mps");
  const auto v_free = free_roll.telemetry.column("speed_mps");
  const auto thrust = in_gear.telemetry.column("thrust_n");
  ASSERT_GT(v_free.back(), 3.0) << "the bike rolls back down the hill";
  EXPECT_LT(v_gear.back(), v_free.back() - 0.5);
  EXPECT_GT(thrust.back(), 50.0) << "engine braking pushes forwards, up the hill";
}

// The clutch takes up at clutch_rpm and, engaged, holds down to idle_rpm (a wheel that the
// engine's inertia slowed as it took up let go again at once, and the clutch chattered).
TEST(Engine, TheClutchTakesUpAtItsSpeedAndHoldsDownToIdle) {
  const EngineParams p = *test::vehicle_params("motocross").engine;
  const Engine engine(p);
  const double per_rpm = 1.0 / (kRadPerSToRpm * p.overall_ratio(1));  // wheel rad/s per rpm
  EngineState s = engine.initial_state();
  const double between = 0.5 * (p.idle_rpm + p.clutch_rpm);
  EXPECT_FALSE(engine.update(s, between * per_rpm, between * per_rpm, 0.0, 1, 1.0 / 240).coupled);
  EXPECT_TRUE(engine
                  .update(s, 1.01 * p.clutch_rpm * per_rpm, 1.01 * p.clutch_rpm * per_rpm, 0.0, 1,
                          1.0 / 240)
                  .coupled);
  EXPECT_TRUE(engine.update(s, between * per_rpm, between * per_rpm, 0.0, 1, 1.0 / 240).coupled);
  EXPECT_NEAR(s.rpm, between, 1e-9);
  EXPECT_FALSE(
      engine.update(s, 0.99 * p.idle_rpm * per_rpm, 0.99 * p.idle_rpm * per_rpm, 0.0, 1, 1.0 / 240)
          .coupled);
}

// At the neutral throttle the engaged engine's drive balances its drag: no torque either way;
// under it the engine brakes, over it it drives. With the clutch slipping there is no drag.
TEST(Engine, AtTheNeutralThrottleTheEngineNeitherDrivesNorBrakes) {
  const EngineParams p = *test::vehicle_params("motocross").engine;
  const Engine engine(p);
  const double per_rpm = 1.0 / (kRadPerSToRpm * p.overall_ratio(2));
  for (const double rpm : {4000.0, 7000.0, 10000.0}) {
    EngineState s = engine.initial_state();
    s.engaged = true;
    engine.update(s, rpm * per_rpm, rpm * per_rpm, 0.0, 2, 1.0 / 240);
    const double neutral = engine.neutral_throttle(s);
    ASSERT_GT(neutral, 0.0);
    ASSERT_LT(neutral, 0.5);
    EngineState at = s, under = s, over = s;
    EXPECT_NEAR(engine.update(at, rpm * per_rpm, rpm * per_rpm, neutral, 2, 1.0 / 240).torque_nm,
                0.0, 1e-9);
    EXPECT_LT(
        engine.update(under, rpm * per_rpm, rpm * per_rpm, 0.5 * neutral, 2, 1.0 / 240).torque_nm,
        0.0);
    EXPECT_GT(
        engine.update(over, rpm * per_rpm, rpm * per_rpm, 1.5 * neutral, 2, 1.0 / 240).torque_nm,
        0.0);
  }
  EngineState slipping = engine.initial_state();
  engine.update(slipping, 0.0, 0.0, 0.0, 1, 1.0 / 240);
  EXPECT_EQ(engine.neutral_throttle(slipping), 0.0);
}

// Automatic shifting reads the road: the engine turning with a wheel that rolls at the bike's
// speed. A rear wheel spinning free at three times the road's speed (unloaded in the air, or
// spinning up in a wheelspin) keeps its gear, a locked one under braking at speed does not
// drop to first, and the road's own speed past the shift points shifts as before.
TEST(Engine, AutomaticShiftingFollowsTheRoadsSpeedNotTheWheelsSpin) {
  const EngineParams p = *test::vehicle_params("motocross").engine;
  const Engine engine(p);
  const double dt = 1.0 / 240;
  const int steps = int(3 * p.min_shift_interval_s / dt);  // time for three shifts
  const auto spin_at = [&](double rpm, int gear) {         // wheel rad/s at an engine rpm
    return rpm / (kRadPerSToRpm * p.overall_ratio(gear));
  };
  const double road_in_second = spin_at(0.5 * (p.shift_down_rpm + p.shift_up_rpm), 2);
  EngineState spinning = engine.initial_state(), locked = spinning, rolling = spinning;
  spinning.gear = locked.gear = rolling.gear = 2;
  for (int i = 0; i < steps; ++i) {
    engine.update(spinning, 3 * road_in_second, road_in_second, 1.0, 0, dt);
    engine.update(locked, 0.0, road_in_second, 0.0, 0, dt);
    engine.update(rolling, road_in_second, road_in_second, 1.0, 0, dt);
  }
  EXPECT_EQ(spinning.gear, 2);
  EXPECT_EQ(locked.gear, 2);
  EXPECT_EQ(rolling.gear, 2);
  // The road past the shift-up point shifts up, under the shift-down point down.
  EngineState fast = rolling, slow = rolling;
  const double past_up = spin_at(1.05 * p.shift_up_rpm, 2);
  const double under_down = spin_at(0.95 * p.shift_down_rpm, 2);
  engine.update(fast, past_up, past_up, 1.0, 0, dt);
  engine.update(slow, under_down, under_down, 1.0, 0, dt);
  EXPECT_EQ(fast.gear, 3);
  EXPECT_EQ(slow.gear, 1);
}

// The whole bike: off a ramp in automatic with the throttle held open (the assists off), the
// unloaded rear spins up in the air; the gear it took off in is the gear it lands in.
TEST(Engine, AThrottleHeldInTheAirKeepsTheGear) {
  const test::Run run = test::run_text(
      "track = \"ramp:distance_m=30,angle_deg=20,height_m=1.5,size_m=400\"\n"
      "vehicle = \"motocross\"\nduration_s = 3.3\noutput_hz = 60\n"
      "[start]\nspeed_mps = 15.0\n[assist]\nroll = 0.0\npitch = 0.0\n[[input]]\nt = 0.0\nthrottle "
      "= 0.3\n[[input]]\nt = 2.45\n"
      "throttle = 1.0\n");
  const auto t = run.telemetry.column("t");
  const auto gear = run.telemetry.column("gear");
  const auto spin = run.telemetry.column("rear_spin_rad_s");
  const auto speed = run.telemetry.column("speed_mps");
  const auto front = run.telemetry.column("front_contact");
  const auto rear = run.telemetry.column("rear_contact");
  const double rear_radius = test::vehicle_params("motocross").rear.radius_m;
  double takeoff_gear = -1, most_overspin = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 2.5) continue;  // off the lip at 2.4 s, landing after 3.3 s
    ASSERT_EQ(front[i] + rear[i], 0.0) << "t = " << t[i];
    if (takeoff_gear < 0) takeoff_gear = gear[i];
    EXPECT_EQ(gear[i], takeoff_gear) << "t = " << t[i];
    most_overspin = std::max(most_overspin, spin[i] * rear_radius / speed[i]);
  }
  EXPECT_GT(most_overspin, 1.3) << "the rear wheel does not spin up: the case tests nothing";
}

TEST(Engine, PullsAwayFromAStandstillOnTheSlippingClutch) {
  const test::Run run =
      test::run_text(long_flat("motocross", 2.0, 0.0, "[[input]]\nt = 0.0\nthrottle = 0.3\n"));
  EXPECT_GT(run.telemetry.column("speed_mps").back(), 2.0);
  EXPECT_EQ(run.telemetry.column("gear").back(), 1.0);  // automatic shifting starts in first
}

// --- Indicators
// -------------------------------------------------------------------------------------

TEST(Indicators, ColourGoesFromGreenThroughYellowToRed) {
  const auto fresh = indicator_colour(0.0), mid = indicator_colour(0.5),
             spent = indicator_colour(1.0);
  EXPECT_DOUBLE_EQ(fresh.g, 1.0);
  EXPECT_DOUBLE_EQ(fresh.r, 0.0);
  EXPECT_DOUBLE_EQ(mid.r, 1.0);
  EXPECT_DOUBLE_EQ(mid.g, 1.0);
  EXPECT_DOUBLE_EQ(spent.r, 1.0);
  EXPECT_DOUBLE_EQ(spent.g, 0.0);
  EXPECT_DOUBLE_EQ(indicator_colour(3.0).g, 0.0);
}

TEST(Indicators, LeanDangerIsFrictionNeededOverFrictionAvailable) {
  const double g = 9.80665, mu = 0.85;
  // Flat ground, a turn that needs tan(phi) = a / g: danger tan(phi) / mu (seed 001 sec. 2.4).
  EXPECT_NEAR(lean_danger_from_lean(std::atan(5.0 / g), 0.0, mu), 5.0 / g / mu, 1e-9);
  // At v_max = sqrt(mu r g) it is exactly 1.
  EXPECT_NEAR(lean_danger_from_bank(std::sqrt(mu * 20.0 * g), 20.0, 0.0, mu, g), 1.0, 1e-9);
  // On a banking, leaning square to the track, no friction is needed.
  const double beta = 33 * kPi / 180;
  EXPECT_NEAR(lean_danger_from_lean(beta, beta, mu), 0.0, 1e-12);
  // Too slow on the same banking: at v_min (seed 001 sec. 2.4.1) it reaches 1 again.
  const double r = 15.0;
  const double vmin = safe_speeds(beta, r, mu * 0.5, g).v_min_mps;
  EXPECT_NEAR(lean_danger_from_bank(vmin, r, beta, mu * 0.5, g), 1.0, 1e-9);
}

TEST(Indicators, TelemetryCarriesTheDrivetrainAndIndicatorColumns) {
  const test::Run run =
      test::run_text(long_flat("bicycle", 1.0, 5.0, "[[input]]\nt = 0.0\nthrottle = 0.5\n"));
  for (const char* c : {"throttle", "max_available_power_w", "available_power_w", "fatigue",
                        "cadence_rpm", "gear", "crank_deg", "engine_rpm", "lean_danger"})
    EXPECT_NO_THROW(run.telemetry.index(c)) << c;
  EXPECT_TRUE(run.summary.params.count("max_fatigue"));
  EXPECT_TRUE(run.summary.params.count("p_max_w"));
}

// The row before the first step shows the drivetrain as it is: a fresh rider's Pm(0) (p_max) and
// half of it at a standstill (the cadence factor at 0 rpm), the cadence of a rolling start; the
// engine at idle, what full throttle gives there. Zeros there read as a broken gauge.
TEST(Indicators, TheFirstRowShowsTheDrivetrainAsItIs) {
  const test::Run rest = test::run_text(long_flat("bicycle", 1.0, 0.0, ""));
  const double p_max = rest.summary.params.at("p_max_w");
  EXPECT_DOUBLE_EQ(rest.telemetry.column("max_available_power_w").front(), p_max);
  EXPECT_DOUBLE_EQ(rest.telemetry.column("available_power_w").front(), 0.5 * p_max);
  const test::Run rolling = test::run_text(long_flat("bicycle", 1.0, 8.0, ""));
  const double cadence = rolling.telemetry.column("cadence_rpm").front();
  EXPECT_GT(cadence, 20.0);
  EXPECT_DOUBLE_EQ(rolling.telemetry.column("available_power_w").front(),
                   p_max * cadence_factor(bicycle_pedalling(), cadence));
  // The value of the second row comes from the step, as before: the first only shows it sooner.
  EXPECT_NEAR(rolling.telemetry.column("cadence_rpm")[1], cadence, 0.05 * cadence);
  const test::Run engine = test::run_text(long_flat("motocross", 1.0, 0.0, ""));
  EXPECT_GT(engine.telemetry.column("engine_rpm").front(), 500.0);
  EXPECT_GT(engine.telemetry.column("available_power_w").front(), 1000.0);
}

// --- The drivetrain: one interface over the rider, the engine and the power_w override
// ---------------------------------------------------------------------------------

TEST(Drivetrain, ThePedallingRiderPushesWithPTimesCbOverV) {
  const VehicleParams p = test::vehicle_params("bicycle");
  const Drivetrain d(p);
  ASSERT_TRUE(d.pedalled());
  DrivetrainState s = d.initial_state();
  EXPECT_EQ(d.gear(s), int(p.pedalling->hub_ratios.size()));  // a fresh rider in top gear
  Controls c;
  c.power_override = true;
  c.power_w = 300;
  const double cb = p.drive.drivetrain_efficiency;
  EXPECT_NEAR(d.drive_force_n(s, c, 8.0 / 0.35, 8.0, 1.0 / 240), 300 * cb / 8.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.power_w, 300);
  // Under min_speed_mps the speed is floored: the force stays finite pulling away.
  EXPECT_NEAR(d.drive_force_n(s, c, 0.0, 0.0, 1.0 / 240), 300 * cb / p.drive.min_speed_mps, 1e-12);
  // On the throttle: the share of what the rider can give now, Pm(f) x cadence factor.
  c.power_override = false;
  c.throttle = 0.5;
  const double fatigue_before = s.pedalling.fatigue;  // Pm is the step's fatigue at its start
  d.drive_force_n(s, c, 8.0 / 0.35, 8.0, 1.0 / 240);
  EXPECT_NEAR(s.power_w, 0.5 * s.available_power_w, 1e-9);
  EXPECT_NEAR(s.max_available_power_w, max_available_power_w(*p.pedalling, fatigue_before), 1e-9);
  EXPECT_DOUBLE_EQ(d.engine_rpm(s), 0.0);
}

TEST(Drivetrain, TheEngineDrivesThroughTheGearboxOrTheOverride) {
  const VehicleParams p = test::vehicle_params("motocross");
  const Drivetrain d(p);
  ASSERT_FALSE(d.pedalled());
  DrivetrainState s = d.initial_state();
  EXPECT_DOUBLE_EQ(s.engine.rpm, p.engine->idle_rpm);
  Controls c;
  c.throttle = 1.0;
  c.gear = 2;
  const double spin = 10.0 / p.rear.radius_m;
  const double force = d.drive_force_n(s, c, spin, 10.0, 1.0 / 240);
  const Engine engine(*p.engine);
  EngineState fresh = engine.initial_state();
  const Engine::Step step = engine.update(fresh, spin, spin, 1.0, 2, 1.0 / 240);
  EXPECT_NEAR(
      force,
      step.torque_nm * step.wheel_torque_factor * p.drive.drivetrain_efficiency / p.rear.radius_m,
      1e-9);
  EXPECT_EQ(d.gear(s), 2);
  EXPECT_DOUBLE_EQ(s.max_available_power_w, p.engine->peak_power_w());
  c.power_override = true;
  c.power_w = 5000;
  EXPECT_NEAR(d.drive_force_n(s, c, spin, 10.0, 1.0 / 240),
              5000 * p.drive.drivetrain_efficiency / 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(d.fatigue(s), 0.0);  // an engine never tires
  EXPECT_DOUBLE_EQ(d.effort(s).sustainable_throttle, 1.0);
}

}  // namespace
}  // namespace singletrack
