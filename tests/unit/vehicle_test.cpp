// The single-track vehicle against the laws it claims (seed 000 secs. 2-4, seed 001 ch. 2):
// it stays up, leans into turns whose radius is the force balance r = v^2 / (g tan phi),
// countersteers by itself, and settles at the speed where power balances the resistances.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "singletrack/angles.hpp"
#include "singletrack/error.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"
#include "test_support.hpp"
#include "vehicle/tyre.hpp"

namespace singletrack {
namespace {

// Physics tests at speed ride at assist 0, nothing from the world holding the bike, unless the
// test sets its own [assist]; the game bike (motocross_prescribed) rides at its file's, the
// assist holding the lean that its prescribed bars do not.
std::string assist_off(const std::string& vehicle, const std::string& inputs) {
  return vehicle == "motocross_prescribed" || inputs.find("[assist]") != std::string::npos
             ? ""
             : "[assist]\nroll = 0.0\npitch = 0.0\n";
}

std::string scenario(const std::string& vehicle, const std::string& track, double duration,
                     double speed, const std::string& inputs = "", double heading = 0.0,
                     double start_x = 0.0) {
  return "track = \"" + track + "\"\nvehicle = \"" + vehicle +
         "\"\nduration_s = " + std::to_string(duration) + "\noutput_hz = 20\n" +
         assist_off(vehicle, inputs) + "[start]\nspeed_mps = " + std::to_string(speed) +
         "\nheading_deg = " + std::to_string(heading) + "\nx = " + std::to_string(start_x) + "\n" +
         inputs;
}

// Long straight runs: an 8 km plane (exact at any cell size), starting near its -x edge.
const std::string kLongFlat = "flat:size_m=8000,cell_m=4";
constexpr double kLongStartX = -3900.0;

// --- Settling ---------------------------------------------------------------------------------

class Settling : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(Settling, StaysUprightWithinItsSuspensionTravelFor60s) {
  const auto& [vehicle, speed] = GetParam();
  const test::Run run = test::run_text(scenario(vehicle, "flat", 60.0, speed));
  const auto roll = run.telemetry.column("roll_deg");
  const auto heading = run.telemetry.column("heading_deg");
  const auto front = run.telemetry.column("front_compression_m");
  const auto rear = run.telemetry.column("rear_compression_m");
  const auto front_contact = run.telemetry.column("front_contact");
  const auto rear_contact = run.telemetry.column("rear_contact");
  for (std::size_t i = 1; i < roll.size(); ++i) {
    ASSERT_LT(std::fabs(roll[i]), 2.0) << "fell over at row " << i;
    ASSERT_LT(std::fabs(heading[i]), 2.0) << "heading drift at row " << i;
    ASSERT_EQ(front_contact[i], 1.0);
    ASSERT_EQ(rear_contact[i], 1.0);
    // Sagged under the static load, never bottomed out.
    ASSERT_GT(front[i], 0.0);
    ASSERT_GT(rear[i], 0.0);
    ASSERT_LT(front[i], run.summary.params.at("front_travel_m"));
    ASSERT_LT(rear[i], run.summary.params.at("rear_travel_m"));
  }
  EXPECT_TRUE(run.summary.events.empty());
}

INSTANTIATE_TEST_SUITE_P(Presets, Settling,
                         ::testing::Combine(::testing::Values("bicycle", "motocross"),
                                            ::testing::Values(0.0, 5.0, 10.0, 15.0)));

// Power that holds speed v on the flat: P CB = v (m g Crr + 1/2 rho Cd S v^2).
double holding_power(const std::string& vehicle, double v) {
  const test::Run probe = test::run_text(scenario(vehicle, "flat", 0.1, 0.0));
  const auto& p = probe.summary.params;
  return v *
         (p.at("mass_total_kg") * p.at("g") * p.at("crr") +
          0.5 * p.at("air_density") * p.at("cd") * p.at("frontal_area_m2") * v * v) /
         p.at("drivetrain_efficiency");
}

// --- Steady turn --------------------------------------------------------------------------------

class SteadyTurn : public ::testing::TestWithParam<std::tuple<std::string, double, double>> {};

// Holding a target lean phi at speed v, the path's radius is r = v^2 / (g tan phi) (seed 001 sec.
// 2.3.2) and the roll equals the target.
TEST_P(SteadyTurn, RadiusFollowsTheLeanLaw) {
  const auto& [vehicle, speed, lean] = GetParam();
  // Power for the straight-line resistances keeps the speed roughly steady; the law is checked
  // at the speed of each instant.
  const test::Run run = test::run_text(
      scenario(vehicle, "flat", 14.0, speed,
               "[[input]]\nt = 0.0\npower_w = " + std::to_string(holding_power(vehicle, speed)) +
                   "\n[[input]]\nt = 1.0\nlean_deg = " + std::to_string(lean) + "\n"));
  const auto& p = run.summary.params;
  const double g = p.at("g");
  const auto t = run.telemetry.column("t");
  const auto v = run.telemetry.column("speed_mps");
  const auto roll = run.telemetry.column("roll_deg");
  const auto radius = run.telemetry.column("turn_radius_m");
  const auto yaw = run.telemetry.column("yaw_rate_dps");
  int checked = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 8.0) continue;
    const double phi = std::fabs(roll[i]) * kRadPerDeg;
    const double law = v[i] * v[i] / (g * std::tan(phi));
    EXPECT_NEAR(radius[i], law, 0.05 * law)
        << vehicle << " v=" << speed << " lean=" << lean << " t=" << t[i];
    EXPECT_NEAR(roll[i], lean, 1.0) << "t=" << t[i];
    // Leaning right turns right: clockwise, negative yaw rate.
    EXPECT_LT(yaw[i] * lean, 0.0);
    ++checked;
  }
  EXPECT_GT(checked, 50);
  // The stabiliser's roll torque has faded: the lean is the force balance, not held up by it
  // (mean over the last 4 s below 3 % of the gravity moment m g h sin(phi)).
  const auto torque = run.telemetry.column("stabiliser_roll_nm");
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 10.0) sum += std::fabs(torque[i]), ++n;
  const double gravity_moment =
      p.at("mass_total_kg") * g * p.at("com_height_m") * std::sin(std::fabs(lean) * kRadPerDeg);
  EXPECT_LT(sum / n, 0.03 * gravity_moment);
}

INSTANTIATE_TEST_SUITE_P(Pairs, SteadyTurn,
                         ::testing::Values(std::make_tuple("bicycle", 6.0, 15.0),
                                           std::make_tuple("bicycle", 9.0, 25.0),
                                           std::make_tuple("bicycle", 12.0, -20.0),
                                           std::make_tuple("motocross", 8.0, 20.0),
                                           std::make_tuple("motocross", 12.0, -30.0),
                                           std::make_tuple("motocross", 15.0, 15.0)));

// --- Countersteering
// ------------------------------------------------------------------------------

class Countersteer : public ::testing::TestWithParam<std::string> {};

// Seed 001 sec. 2.3.3 / seed 000 sec. 2: to turn right the bars first go left, which leans the
// bike right; only then do they turn into the turn. Nothing in the code steers left on purpose:
// it comes out of eq. 3 through the rider's arms, the free front and the tyre forces (at assist
// 0: nothing from the world leans the bike).
TEST_P(Countersteer, EnteringARightTurnTheBarsFirstGoLeft) {
  const test::Run run = test::run_text(
      scenario(GetParam(), "flat", 4.0, 8.0,
               "[[input]]\nt = 0.5\nlean_deg = 20.0\n[assist]\nroll = 0.0\npitch = 0.0\n"));
  const auto t = run.telemetry.column("t");
  const auto steer = run.telemetry.column("steer_deg");
  const auto roll = run.telemetry.column("roll_deg");
  std::size_t first = 0;
  while (first < steer.size() && std::fabs(steer[first]) < 0.2) ++first;
  ASSERT_LT(first, steer.size());
  EXPECT_LT(steer[first], 0.0) << "the first steer at turn entry must be to the left";
  double most_left = 0;
  for (std::size_t i = first; i < steer.size() && t[i] < 1.5; ++i)
    most_left = std::min(most_left, steer[i]);
  EXPECT_LT(most_left, -1.0);
  // Then the bike leans right and the bars turn right to hold the turn.
  EXPECT_GT(roll.back(), 15.0);
  EXPECT_GT(steer.back(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Presets, Countersteer, ::testing::Values("bicycle", "motocross"));

// --- Terminal speed
// -------------------------------------------------------------------------------

// The speed where P CB = v (m g Crr + 1/2 rho Cd S v^2), by bisection.
double terminal_speed(double power, double cb, double m, double g, double crr, double rho,
                      double cd, double s) {
  double lo = 0.0, hi = 200.0;
  for (int i = 0; i < 200; ++i) {
    const double v = 0.5 * (lo + hi);
    (v * (m * g * crr + 0.5 * rho * cd * s * v * v) < power * cb ? lo : hi) = v;
  }
  return 0.5 * (lo + hi);
}

double final_speed(const test::Run& run) {
  return run.telemetry.column("speed_mps").back();
}

class TerminalSpeed : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(TerminalSpeed, PowerBalancesRollingAndDrag) {
  const auto& [vehicle, power] = GetParam();
  const test::Run probe = test::run_text(scenario(vehicle, "flat", 0.1, 0.0));
  const auto& p = probe.summary.params;
  const double expected =
      terminal_speed(power, p.at("drivetrain_efficiency"), p.at("mass_total_kg"), p.at("g"),
                     p.at("crr"), p.at("air_density"), p.at("cd"), p.at("frontal_area_m2"));
  // Start 10 % slow; the approach is exponential with a time constant of some 20 s.
  const test::Run run = test::run_text(
      scenario(vehicle, kLongFlat, 150.0, 0.9 * expected,
               "[[input]]\nt = 0.0\npower_w = " + std::to_string(power) + "\n", 0.0, kLongStartX));
  EXPECT_NEAR(final_speed(run), expected, 0.02 * expected);
}

INSTANTIATE_TEST_SUITE_P(Powers, TerminalSpeed,
                         ::testing::Values(std::make_tuple("bicycle", 150.0),
                                           std::make_tuple("bicycle", 400.0),
                                           std::make_tuple("motocross", 5000.0)));

TEST(TerminalSpeed, CoastingDownAnInclineSettlesWhereGravityBalancesDragAndRolling) {
  const double grade = 0.06;
  const test::Run probe = test::run_text(scenario("bicycle", "flat", 0.1, 0.0));
  const auto& p = probe.summary.params;
  const double alpha = std::atan(grade);
  const double m = p.at("mass_total_kg"), g = p.at("g");
  // m g sin(alpha) = m g cos(alpha) Crr + 1/2 rho Cd S v^2
  const double expected =
      std::sqrt((m * g * std::sin(alpha) - m * g * std::cos(alpha) * p.at("crr")) /
                (0.5 * p.at("air_density") * p.at("cd") * p.at("frontal_area_m2")));
  const test::Run run =
      test::run_text(scenario("bicycle", "incline:grade_pct=6,size_m=8000,cell_m=4", 120.0,
                              0.9 * expected, "", 180.0, 3900.0));
  EXPECT_NEAR(final_speed(run), expected, 0.02 * expected);
}

TEST(TerminalSpeed, AtAltitudeTheThinnerAirMakesItFasterByTheDensityRatio) {
  const double power = 300.0;
  auto run_at = [&](double altitude) {
    return test::run_text(scenario("bicycle", kLongFlat, 150.0, 10.0,
                                   "[environment]\naltitude_m = " + std::to_string(altitude) +
                                       "\n[[input]]\nt = 0.0\npower_w = " + std::to_string(power) +
                                       "\n",
                                   0.0, kLongStartX));
  };
  const test::Run low = run_at(0.0), high = run_at(2000.0);
  const auto& pl = low.summary.params;
  const auto& ph = high.summary.params;
  EXPECT_LT(ph.at("air_density"), pl.at("air_density") * 0.82);
  auto expect = [&](const ParamList& p) {
    return terminal_speed(power, p.at("drivetrain_efficiency"), p.at("mass_total_kg"), p.at("g"),
                          p.at("crr"), p.at("air_density"), p.at("cd"), p.at("frontal_area_m2"));
  };
  const double predicted_ratio = expect(ph) / expect(pl);
  EXPECT_GT(predicted_ratio, 1.05);
  EXPECT_NEAR(final_speed(high) / final_speed(low), predicted_ratio, 0.01 * predicted_ratio);
}

// The rider's crouch blends Cd S between the riding position and the crouched one (seed 001
// table 2.4: the racing row on the bicycle): the same power settles where it balances that
// drag, faster crouched; the telemetry's drag_area_m2 is the blend in force.
TEST(TerminalSpeed, CrouchedTheSamePowerBalancesTheLowerDragArea) {
  const double power = 300.0;
  for (const double crouch : {1.0, 0.5}) {
    const test::Run probe = test::run_text(scenario("bicycle", "flat", 0.1, 0.0));
    const auto& p = probe.summary.params;
    const double upright = p.at("cd") * p.at("frontal_area_m2");
    const double low = p.at("crouched_cd") * p.at("crouched_frontal_area_m2");
    ASSERT_LT(low, 0.9 * upright);
    const double area = upright + crouch * (low - upright);
    const double expected =
        terminal_speed(power, p.at("drivetrain_efficiency"), p.at("mass_total_kg"), p.at("g"),
                       p.at("crr"), p.at("air_density"), area, 1.0);
    const test::Run run =
        test::run_text(scenario("bicycle", kLongFlat, 150.0, 0.9 * expected,
                                "[[input]]\nt = 0.0\npower_w = " + std::to_string(power) +
                                    "\ncrouch = " + std::to_string(crouch) + "\n",
                                0.0, kLongStartX));
    EXPECT_NEAR(final_speed(run), expected, 0.02 * expected) << "crouch " << crouch;
    EXPECT_NEAR(run.telemetry.column("drag_area_m2").back(), area, 1e-12) << "crouch " << crouch;
    EXPECT_DOUBLE_EQ(run.telemetry.column("crouch").back(), crouch);
  }
}

// --- Pitch-over ---------------------------------------------------------------------------------

// Braking harder than the pitch-over limit a = g l_f / h (l_f the COM's distance to the front
// contact, h its height) lifts the rear wheel and throws the rider over the bars; braking below
// it stops the bike on both wheels.
TEST(PitchOver, FrontBrakeBeyondTheLimitGoesOverTheBars) {
  const test::Run hard = test::run_text(
      scenario("bicycle", "flat", 3.0, 10.0, "[[input]]\nt = 0.5\nbrake_front = 1.0\n"));
  const auto& p = hard.summary.params;
  // The full front brake can out-pull the limit: its torque over the radius beats m g l_f / h.
  const double limit_force =
      p.at("mass_total_kg") * p.at("g") * p.at("com_to_front_contact_m") / p.at("com_height_m");
  ASSERT_GT(p.at("front_max_brake_torque_nm") / p.at("front_radius_m"), limit_force);
  bool over = false;
  for (const Event& e : hard.summary.events) over = over || e.type == "over_the_bars";
  EXPECT_TRUE(over);

  const test::Run gentle = test::run_text(
      scenario("bicycle", "flat", 6.0, 10.0, "[[input]]\nt = 0.5\nbrake_front = 0.3\n"));
  for (const Event& e : gentle.summary.events) EXPECT_NE(e.type, "over_the_bars");
  const auto rear_contact = gentle.telemetry.column("rear_contact");
  for (std::size_t i = 1; i < rear_contact.size(); ++i)
    EXPECT_EQ(rear_contact[i], 1.0) << "row " << i;  // row 0: before the first step
  EXPECT_LT(final_speed(gentle), 0.5);
}

const Event* first_event(const RunSummary& s, const std::string& type, double after = -1.0) {
  for (const Event& e : s.events)
    if (e.type == type && e.t > after) return &e;
  return nullptr;
}

std::size_t row_at(const std::vector<double>& t, double time) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::fabs(t[i] - time) < std::fabs(t[best] - time)) best = i;
  return best;
}

// --- Braking -----------------------------------------------------------------------------------

// Stopping distance from v0 when the brakes give a_brake(v) on top of rolling resistance and drag,
// by integration.
template <class BrakeLaw>
double stopping_distance(const ParamList& p, double v0, BrakeLaw a_brake) {
  const double k =
      0.5 * p.at("air_density") * p.at("cd") * p.at("frontal_area_m2") / p.at("mass_total_kg");
  const double a_rolling = p.at("crr") * p.at("g");
  double v = v0, d = 0, dt = 1e-4;
  while (v > 0) {
    const double a_drag = k * v * v;
    d += v * dt;
    v -= (a_brake(a_drag + a_rolling) + a_drag + a_rolling) * dt;
  }
  return d;
}

struct Stop {
  double distance_m;
  bool over_the_bars;
};

Stop brake_from(const std::string& vehicle, double v0, double front, double rear,
                ParamList* params = nullptr) {
  std::string text =
      scenario(vehicle, "flat", 8.0, v0,
               // power_w = 0: no drive and no engine braking, the brakes alone.
               "[[input]]\nt = 0.0\npower_w = 0.0\n[[input]]\nt = 0.5\nbrake_front = " +
                   std::to_string(front) + "\nbrake_rear = " + std::to_string(rear) + "\n");
  text.replace(text.find("output_hz = 20"), 14, "output_hz = 240");
  const test::Run run = test::run_text(text);
  if (params) *params = run.summary.params;
  const auto t = run.telemetry.column("t"), x = run.telemetry.column("x"),
             v = run.telemetry.column("speed_mps");
  const std::size_t start = row_at(t, 0.5);
  std::size_t stop = start + 1;
  while (stop < v.size() && v[stop] > 0.05) ++stop;
  return {x[stop] - x[start], first_event(run.summary, "over_the_bars") != nullptr};
}

// The tyre's friction on a locked wheel: its linear force at a slip ratio of -1 is K_kappa N,
// a combined slip of K_kappa / mu, and the Magic Formula's share of the ellipse there is the
// sliding share (vehicle/tyre.hpp). Full brakes lock a wheel (the brake holds more than the tyre's
// peak), so a stop decelerates between the sliding and the peak friction.
double locked_share(const std::string& vehicle, double mu) {
  const TyreParams t = test::vehicle_params(vehicle).tyre;
  return tyre_ellipse_share(t, t.longitudinal_stiffness / mu);
}

// Both wheels braked to the lock: the tyres give mu m g in all at their peak, mu_slide m g
// sliding (while mu < l_f / h the rear stays down).
TEST(Braking, FullFrontAndRearStopWithinTheTyresGripWhenItIsBelowThePitchOverLimit) {
  ParamList p;
  const Stop s = brake_from("motocross", 10.0, 1.0, 1.0, &p);
  const double mu = p.at("mu"), g = p.at("g");
  const double sliding = mu * locked_share("motocross", mu);
  ASSERT_LT(mu, p.at("com_to_front_contact_m") / p.at("com_height_m"));
  ASSERT_LT(sliding, 0.95 * mu);
  const double at_peak = stopping_distance(p, 10.0, [&](double) { return mu * g; });
  const double slid = stopping_distance(p, 10.0, [&](double) { return sliding * g; });
  EXPECT_FALSE(s.over_the_bars);
  EXPECT_GT(s.distance_m, 0.97 * at_peak);
  EXPECT_LT(s.distance_m, 1.03 * slid);
}

// Where the pitch-over limit g l_f / h is below the tyres' mu g (a bicycle), full brakes exceed it.
TEST(Braking, FullFrontAndRearBeyondThePitchOverLimitGoOverTheBars) {
  ParamList p;
  const Stop s = brake_from("bicycle", 10.0, 1.0, 1.0, &p);
  ASSERT_GT(p.at("mu"), p.at("com_to_front_contact_m") / p.at("com_height_m"));
  EXPECT_TRUE(s.over_the_bars);
}

// The rear alone, locked, is limited by its load, which braking takes away:
// m a = mu N_r, N_r = m (g l_f - a h) / L, so a = mu g l_f / (L + mu h) (load transfer), with
// mu between the tyre's sliding and peak friction.
TEST(Braking, RearOnlyDeceleratesAtTheLoadTransferLimit) {
  for (const char* vehicle : {"bicycle", "motocross"}) {
    ParamList p;
    const Stop s = brake_from(vehicle, 10.0, 0.0, 1.0, &p);
    const double mu = p.at("mu"), g = p.at("g"), L = p.at("wheelbase_m"),
                 lf = p.at("com_to_front_contact_m"), h = p.at("com_height_m");
    const auto stop_at = [&](double friction) {
      return stopping_distance(p, 10.0, [&](double a_other) {
        return friction * (g * lf - a_other * h) / (L + friction * h);
      });
    };
    const double at_peak = stop_at(mu), slid = stop_at(mu * locked_share(vehicle, mu));
    EXPECT_FALSE(s.over_the_bars) << vehicle;
    EXPECT_GT(s.distance_m, 0.97 * at_peak) << vehicle;
    EXPECT_LT(s.distance_m, 1.03 * slid) << vehicle;
  }
}

// Seed 001 sec. 2.6.2: about 0.56 g is the most a conventional bicycle's brakes give before it
// goes over the bars. The rear full on and the front's lever found by bisection at the edge of
// pitching over, the stop from 10 m/s on dry asphalt decelerates at that figure within 10 % (and
// no harder than the pitch-over limit g l_f / h).
TEST(Braking, TheBicyclesHardestStopOnBothWheelsIsTheSeedsFigure) {
  constexpr double kSeedDecelerationG = 0.56, kV0 = 10.0;
  double on_wheels = 0.0, over = 1.0;
  ParamList p;
  ASSERT_TRUE(brake_from("bicycle", kV0, over, 1.0, &p).over_the_bars);
  Stop hardest = brake_from("bicycle", kV0, on_wheels, 1.0);
  for (int i = 0; i < 8; ++i) {
    const double mid = 0.5 * (on_wheels + over);
    const Stop s = brake_from("bicycle", kV0, mid, 1.0);
    if (s.over_the_bars) {
      over = mid;
    } else {
      on_wheels = mid;
      hardest = s;
    }
  }
  ASSERT_FALSE(hardest.over_the_bars);
  const double g = p.at("g");
  const double deceleration_g = kV0 * kV0 / (2.0 * hardest.distance_m) / g;
  std::printf(
      "measured: hardest stop on both wheels %.3f g (front lever %.3f), limit g l_f / h "
      "%.3f g\n",
      deceleration_g, on_wheels, p.at("com_to_front_contact_m") / p.at("com_height_m"));
  EXPECT_NEAR(deceleration_g, kSeedDecelerationG, 0.1 * kSeedDecelerationG);
  EXPECT_LT(deceleration_g, p.at("com_to_front_contact_m") / p.at("com_height_m"));
}

// --- Wheelie -------------------------------------------------------------------------------------

class Wheelie : public ::testing::TestWithParam<double> {};

// With thrust F at height h_t the front lifts when F (h - h_t) = m g l_r: at an acceleration
// a = F / m = g l_r / (h - h_t) (seed 000 sec. 4.2 moves the thrust point to make the front rise).
// Power ramps up slowly; the front must stay down below the at-rest figure and lift within 1.5 %
// of it taken from where the centre of mass is at that moment: the drive goes through the rear
// tyre (F is its force at the ground), and the rider sitting back on his mount and the frame's
// squat move the centre of mass some 2.5 cm back, the lift some 5 % earlier than at rest. The
// machine's law, at assist 0 (no pitch torque from the world) and with a rider who lets the front
// rise (front_keep_share 0: his drive cap of vehicle/wheelie_guard.hpp keeps a fifth of the
// front's load on it, and the front never lifts).
TEST_P(Wheelie, FrontLiftsAtGLrOverHMinusHt) {
  const double thrust_height = GetParam();
  std::string inputs =
      "[assist]\nroll = 0.0\npitch = 0.0\n[params]\n\"drive.thrust_point_m\" = [0.0, " +
      std::to_string(thrust_height) + "]\n\"rider.front_keep_share\" = 0.0\n";
  for (int i = 0; i < 160; ++i)
    inputs += "[[input]]\nt = " + std::to_string(0.05 * i) +
              "\npower_w = " + std::to_string(500.0 * i) + "\n";
  std::string text = scenario("motocross", kLongFlat, 8.0, 4.0, inputs, 0.0, kLongStartX);
  text.replace(text.find("output_hz = 20"), 14, "output_hz = 240");
  const test::Run run = test::run_text(text);
  const auto& p = run.summary.params;
  const double m = p.at("mass_total_kg"), g = p.at("g");
  const double at_rest = g * p.at("com_to_rear_contact_m") / (p.at("com_height_m") - thrust_height);
  const auto thrust = run.telemetry.column("thrust_n");
  const auto front = run.telemetry.column("front_contact");
  const auto com_x = run.telemetry.column("com_x"), com_z = run.telemetry.column("com_z");
  const auto x = run.telemetry.column("x"), z = run.telemetry.column("z");
  std::size_t lift = 1;
  while (lift < front.size() && front[lift] == 1.0) ++lift;
  ASSERT_LT(lift, front.size()) << "the front never lifted";
  for (std::size_t i = 1; i < lift; ++i)
    ASSERT_LT(thrust[i] / m, at_rest * 1.05) << "front still down";
  // Riding along +x on flat ground at z = 0: l_r from the frame's origin (the rear contact), h
  // from the ground.
  ASSERT_NEAR(z[lift], 0.0, 0.05);
  const double l_r = com_x[lift] - x[lift], h = com_z[lift];
  ASSERT_LT(l_r, p.at("com_to_rear_contact_m"));  // he sits back under the drive
  const double expected = g * l_r / (h - thrust_height);
  EXPECT_NEAR(thrust[lift] / m, expected, 0.015 * expected);
  EXPECT_GT(thrust[lift] / m, 0.9 * at_rest);
}

INSTANTIATE_TEST_SUITE_P(ThrustHeights, Wheelie, ::testing::Values(0.0, 0.1));

// --- Rolling back ----------------------------------------------------------------------------

// Facing up a 40 % hill from a standstill he rolls back down: he holds the bars straight (eq. 3
// steers into the fall of a bike going forwards; its Ay read half a turn off the heading put the
// bars on the lock, and the free front's reversed trail swung the bike round to face down the
// hill). The assist holds the lean, as his feet would.
TEST(RollingBack, TheRiderHoldsTheBarsStraightAndTheBikeKeepsFacingUpTheHill) {
  for (const char* vehicle : {"bicycle", "motocross"}) {
    const test::Run run = test::run_text(
        "track = \"incline:grade_pct=40,size_m=400,cell_m=2\"\nvehicle = \"" +
        std::string(vehicle) +
        "\"\nduration_s = 4.0\noutput_hz = 20\n[assist]\nroll = 1.0\npitch = 1.0\n[start]\n"
        "x = 0.0\nspeed_mps = 0.0\n");
    const auto vx = run.telemetry.column("vx"), heading = run.telemetry.column("heading_deg");
    const auto target = run.telemetry.column("rider_steer_target_deg");
    const auto steer = run.telemetry.column("steer_deg");
    int rolling_back = 0;
    for (std::size_t i = 0; i < vx.size(); ++i) {
      EXPECT_LT(std::fabs(heading[i]), 5.0) << vehicle << " row " << i;
      if (vx[i] > -0.5) continue;
      ++rolling_back;
      EXPECT_EQ(target[i], 0.0) << vehicle << " row " << i;
      EXPECT_LT(std::fabs(steer[i]), 2.0) << vehicle << " row " << i;
    }
    EXPECT_GT(rolling_back, 40) << vehicle << ": it rolls back down";
  }
}

// --- Jumps
// ------------------------------------------------------------------------------------------

const std::string kJump = "ramp:distance_m=30,angle_deg=20,height_m=1.5,size_m=400";

// In the air only gravity and drag act on the centre of mass (the stabiliser and the wheels'
// gyroscopes only turn the bike), so it lands where a point mass with the same drag,
// 1/2 rho Cd S v^2, launched with the same position and velocity, would.
TEST(Jump, LandsWhereAPointMassWithTheSameDragWould) {
  // Coasting (power_w = 0: no engine braking) onto the ramp.
  std::string text = scenario("motocross", kJump, 5.0, 15.0, "[[input]]\nt = 0.0\npower_w = 0.0\n");
  text.replace(text.find("output_hz = 20"), 14, "output_hz = 240");
  const test::Run run = test::run_text(text);
  const auto& p = run.summary.params;
  const Event* takeoff = first_event(run.summary, "takeoff");
  ASSERT_NE(takeoff, nullptr);
  const Event* landing = first_event(run.summary, "landing", takeoff->t);
  ASSERT_NE(landing, nullptr);
  const auto t = run.telemetry.column("t");
  const auto cx = run.telemetry.column("com_x"), cz = run.telemetry.column("com_z");
  const auto cvx = run.telemetry.column("com_vx"), cvy = run.telemetry.column("com_vy"),
             cvz = run.telemetry.column("com_vz");
  const std::size_t a = row_at(t, takeoff->t), b = row_at(t, landing->t);
  double x = cx[a], z = cz[a], vx = cvx[a], vy = cvy[a], vz = cvz[a];
  const double k =
      0.5 * p.at("air_density") * p.at("cd") * p.at("frontal_area_m2") / p.at("mass_total_kg");
  const double g = p.at("g"), dt = 1e-4;
  while (!(z + vz * dt < cz[b] && vz < 0)) {
    const double v = std::sqrt(vx * vx + vy * vy + vz * vz);
    x += vx * dt;
    z += vz * dt;
    vx -= k * v * vx * dt;
    vy -= k * v * vy * dt;
    vz -= (g + k * v * vz) * dt;
  }
  const double range = x - cx[a];
  EXPECT_GT(range, 8.0);  // a real jump
  EXPECT_NEAR(cx[b] - cx[a], range, 0.03 * range);
}

// Seed 000 sec. 4.3: leaning forward or back is the rider's one control of pitch in the air.
// The pitch in mid-flight off the ramp after the rider's lean from 2.45 s (just before the lip),
// at the assist level `assist` (roll and pitch).
double pitch_mid_flight(double lean, double assist) {
  const std::string level = std::to_string(assist);
  const test::Run run = test::run_text(
      scenario("motocross", kJump, 3.2, 15.0,
               "[assist]\nroll = " + level + "\npitch = " + level +
                   "\n[[input]]\nt = 0.0\npower_w = 0.0\n[[input]]\nt = 2.45\nrider_lean = " +
                   std::to_string(lean) + "\n"));
  return run.telemetry.column("pitch_deg").back();
}

// With the pitch assist on, the bike is held along its flight path and the rider's lean offsets
// the assist's target (content: stabiliser.rider_lean_pitch_deg): nose up leaning back.
TEST(Jump, RiderLeanPitchesTheBikeInTheAirThroughTheAssist) {
  const double back = pitch_mid_flight(-1.0, 1.0), neutral = pitch_mid_flight(0.0, 1.0),
               forward = pitch_mid_flight(1.0, 1.0);
  EXPECT_GT(back - forward, 15.0) << "back " << back << " forward " << forward;
  EXPECT_GT(back, neutral + 5.0);     // nose up leaning back
  EXPECT_LT(forward, neutral - 5.0);  // nose down leaning forward
}

// At assist 0 nothing turns the bike in the air but the rider's own weight: bike and rider keep
// one angular momentum, and his weight moving back above their common centre of mass turns the
// bike nose down for as long as it stays back (forward, nose up): the physical way, the
// opposite of the assist's.
TEST(Jump, AtAssistZeroTheRidersWeightTurnsTheBikeTheOtherWay) {
  const double back = pitch_mid_flight(-1.0, 0.0), neutral = pitch_mid_flight(0.0, 0.0),
               forward = pitch_mid_flight(1.0, 0.0);
  std::printf("measured: mid-flight pitch at assist 0, back %.2f neutral %.2f forward %.2f deg\n",
              back, neutral, forward);
  EXPECT_LT(back, neutral - 0.5);
  EXPECT_GT(forward, neutral + 0.5);
}

// --- The rider's mount (seed 000 sec. 4.4)
// ----------------------------------------------------------------------------

// The rider's centre of mass from the frame's, in the frame's axes (x forward, z up), m.
Vec3d rider_in_frame(const BodyPose& pose) {
  const Vec3d d{pose.rider.position.x - pose.frame.position.x,
                pose.rider.position.y - pose.frame.position.y,
                pose.rider.position.z - pose.frame.position.z};
  // Rotate by the frame's inverse orientation: v + 2 w (u x v) + 2 u x (u x v), u = -q.xyz.
  const double ux = -pose.frame.qx, uy = -pose.frame.qy, uz = -pose.frame.qz, w = pose.frame.qw;
  const double cx = uy * d.z - uz * d.y, cy = uz * d.x - ux * d.z, cz = ux * d.y - uy * d.x;
  return {d.x + 2 * (w * cx + uy * cz - uz * cy), d.y + 2 * (w * cy + uz * cx - ux * cz),
          d.z + 2 * (w * cz + ux * cy - uy * cx)};
}

// The mount is a spring per axis preloaded by the rider's weight: at rest he sits where the
// vehicle file puts him (a preload of the wrong sign would sit him two sags, 3.4-7.3 cm, low),
// and rider_lean moves him forward by lean_shift_m.
TEST(RiderMount, TheRiderSitsWhereTheFilePutsHimAndMovesWithHisLean) {
  for (const std::string vehicle : {"bicycle", "motocross"}) {
    Simulation sim(parse_scenario_text(
        scenario(vehicle, "flat", 6.0, 0.0,
                 "[params]\n\"rider.lean_shift_m\" = 0.12\n[[input]]\nt = 3.0\nrider_lean = "
                 "1.0\n"),
        "mount"));
    const Vec3d placed = rider_in_frame(sim.body().pose());
    Vec3d sitting{};
    while (!sim.done()) {
      sim.step();
      if (sim.time_s() <= 3.0) sitting = rider_in_frame(sim.body().pose());
    }
    const Vec3d leant = rider_in_frame(sim.body().pose());
    EXPECT_NEAR(sitting.x, placed.x, 0.003) << vehicle;
    EXPECT_NEAR(sitting.y, placed.y, 0.003) << vehicle;
    EXPECT_NEAR(sitting.z, placed.z, 0.003) << vehicle;
    EXPECT_NEAR(leant.x - sitting.x, 0.12, 0.01) << vehicle;
    EXPECT_NEAR(leant.z, sitting.z, 0.01) << vehicle;
  }
}

// --- Why the stabiliser exists (seed 000 sec. 3.3)
// -------------------------------------------------

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

class StabiliserOff : public ::testing::TestWithParam<std::string> {};

// "It keeps on falling onto its sides": at a standstill no steering can balance a bike; a nudge
// of the lean input and, without the roll axis, it lies down. With it, it stays up.
TEST_P(StabiliserOff, WithoutRollItFallsOntoItsSide) {
  const std::string nudge =
      "[[input]]\nt = 0.5\nlean_deg = 3.0\n[[input]]\nt = 1.0\nlean_deg = 0.0\n";
  const test::Run on = test::run_text(scenario(GetParam(), "flat", 20.0, 0.0, nudge));
  const test::Run off = test::run_text(scenario(
      GetParam(), "flat", 20.0, 0.0, nudge + "[params]\n\"stabiliser.roll.enabled\" = false\n"));
  // With it the bike follows the nudge (the lean filter takes the 3 deg it asks for, plus the
  // rider's foot's give) and comes back upright; without it it lies on its side.
  EXPECT_LT(max_abs(on.telemetry.column("roll_deg")), 6.0);
  EXPECT_LT(std::fabs(on.telemetry.column("roll_deg").back()), 1.0);
  EXPECT_GT(max_abs(off.telemetry.column("roll_deg")), 60.0);
}

// "It keeps on flipping while accelerating": the throttle rolled open from walking pace lifts
// the front; without the pitch axis nothing stops the wheelie and the bike goes over backwards.
// (The motocross: the bicycle's 400 W cannot lift its front. Three quarters: wide open in first
// the drive spins the rear tyre past its peak, and the sliding tyre cannot lift the front --
// Wheelspin below.)
// The game bike's pitch axis (motocross_prescribed.toml: the free preset's roll is its rider's).
TEST(StabiliserPitchOff, FullThrottleFlipsTheMotocross) {
  const std::string full = "[[input]]\nt = 0.2\nthrottle = 0.75\n";
  const std::string vehicle = "motocross_prescribed";
  const test::Run on =
      test::run_text(scenario(vehicle, kLongFlat, 3.0, 3.0, full, 0.0, kLongStartX));
  const test::Run off = test::run_text(
      scenario(vehicle, kLongFlat, 3.0, 3.0,
               full + "[params]\n\"stabiliser.pitch.enabled\" = false\n", 0.0, kLongStartX));
  EXPECT_LT(max_abs(on.telemetry.column("pitch_deg")), 15.0);
  EXPECT_GT(max_abs(off.telemetry.column("pitch_deg")), 60.0);
  EXPECT_EQ(first_event(on.summary, "loop_out"), nullptr);
  // Past loop_out_deg on the rear wheel alone the rider is off the back: a fall.
  const Event* loop_out = first_event(off.summary, "loop_out");
  ASSERT_NE(loop_out, nullptr);
  const Event* fall = first_event(off.summary, "fall_start", loop_out->t - 1e-9);
  ASSERT_NE(fall, nullptr);
  EXPECT_NEAR(fall->t, loop_out->t, 0.01);
  const auto t = off.telemetry.column("t");
  const auto pitch = off.telemetry.column("pitch_deg");
  const std::size_t at = row_at(t, loop_out->t);
  const double limit = off.summary.params.at("loop_out_deg");
  EXPECT_GT(pitch[at], limit - 15.0);
  for (std::size_t i = 0; i + 1 < at; ++i) EXPECT_LT(pitch[i], limit + 0.5) << "t " << t[i];
}

// The drive goes through the rear tyre (vehicle/tyre.hpp): wide open in first the engine's
// torque at the wheel (some 2 kN at its radius) is far past what the tyre grips with on grass,
// mu N ~ 0.45 x 1.6 kN: the wheel spins up, the slip ratio shows it, and the tyre pushes no more
// than its ellipse's edge. Rolled on gently the same tyre grips at a small slip.
TEST(Wheelspin, FullThrottleInFirstOnGrassSpinsTheRearUp) {
  auto ride = [](double throttle) {
    return test::run_text(
        scenario("motocross", "flat:size_m=8000,cell_m=4,surface=grass", 2.0, 3.0,
                 "[[input]]\nt = 0.2\nthrottle = " + std::to_string(throttle) + "\ngear = 1\n", 0.0,
                 kLongStartX));
  };
  const test::Run open = ride(1.0);
  const auto slip = open.telemetry.column("rear_slip_ratio");
  const auto force = open.telemetry.column("rear_long_force_n");
  const auto load = open.telemetry.column("rear_load_n");
  const auto t = open.telemetry.column("t");
  const double mu = open.summary.params.at("mu");
  double most_slip = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    most_slip = std::max(most_slip, slip[i]);
    EXPECT_LE(force[i], mu * load[i] * 1.2 + 1e-9) << "t " << t[i];
  }
  EXPECT_GT(most_slip, 0.5) << "the rear spun up";
  EXPECT_EQ(first_event(open.summary, "fall_start"), nullptr);
  const test::Run gentle = ride(0.1);
  double gentle_slip = 0;
  for (double s : gentle.telemetry.column("rear_slip_ratio"))
    gentle_slip = std::max(gentle_slip, s);
  EXPECT_LT(gentle_slip, 0.1) << "rolled on gently it grips";
}

// Full throttle in first from 3 m/s: sat neutral the front lifts a little and the bike rides
// on; with the rider's weight back the pitch target rises, 40 kW beats the stabiliser's 600 N m,
// and past loop_out_deg on the rear wheel the rider is off the back. (The pitch assist's own
// behaviour: the game bike, motocross_prescribed.toml.)
TEST(LoopOut, FullThrottleLeaningBackLoopsOutSatNeutralItRidesOn) {
  auto full_throttle = [](double rider_lean) {
    return test::run_text(scenario(
        "motocross_prescribed", kLongFlat, 4.0, 3.0,
        "[[input]]\nt = 0.2\nthrottle = 1.0\nrider_lean = " + std::to_string(rider_lean) + "\n",
        0.0, kLongStartX));
  };
  const test::Run neutral = full_throttle(0.0), back = full_throttle(-1.0);
  const auto front = neutral.telemetry.column("front_contact");
  EXPECT_NE(std::find(front.begin(), front.end(), 0.0), front.end()) << "the front lifts";
  EXPECT_EQ(first_event(neutral.summary, "loop_out"), nullptr);
  EXPECT_EQ(first_event(neutral.summary, "fall_start"), nullptr);
  const Event* loop_out = first_event(back.summary, "loop_out");
  ASSERT_NE(loop_out, nullptr);
  EXPECT_NE(first_event(back.summary, "fall_start", loop_out->t - 1e-9), nullptr);
  const auto t = back.telemetry.column("t");
  const auto pitch = back.telemetry.column("pitch_deg");
  const double limit = back.summary.params.at("loop_out_deg");
  // Output at 20 Hz: the last row before the event is within a twentieth of a second of it.
  const std::size_t at = row_at(t, loop_out->t);
  for (std::size_t i = 0; i < at; ++i) EXPECT_LT(pitch[i], limit) << "t " << t[i];
  EXPECT_GT(pitch[at], limit - 15.0);
}

INSTANTIATE_TEST_SUITE_P(Presets, StabiliserOff, ::testing::Values("bicycle", "motocross"));

// --- Parameters
// -----------------------------------------------------------------------------------

TEST(VehicleParams, SummaryListsTheEffectiveParameters) {
  const test::Run run =
      test::run_text(scenario("bicycle", "flat", 0.1, 0.0, "[params]\n\"rider.mass_kg\" = 80.0\n"));
  const auto& p = run.summary.params;
  for (const char* key :
       {"mass_total_kg", "crr", "cd", "frontal_area_m2", "air_density", "drivetrain_efficiency",
        "wheelbase_m", "com_height_m", "com_to_front_contact_m", "com_to_rear_contact_m",
        "thrust_point_height_m", "max_power_w", "cs", "cn", "cy"})
    EXPECT_TRUE(p.count(key)) << key;
  EXPECT_DOUBLE_EQ(p.at("mass_total_kg"), 89.0);
  EXPECT_NEAR(p.at("com_to_front_contact_m") + p.at("com_to_rear_contact_m"), p.at("wheelbase_m"),
              1e-12);
  // Seed 001 sec. 2.1: head angle 72-75 deg, trail 35-75 mm.
  EXPECT_GE(p.at("head_angle_deg"), 72.0);
  EXPECT_LE(p.at("head_angle_deg"), 75.0);
  EXPECT_GE(p.at("trail_m"), 0.035);
  EXPECT_LE(p.at("trail_m"), 0.075);
  EXPECT_NEAR(p.at("drivetrain_efficiency"), 0.96, 1e-12);
}

TEST(VehicleParams, BadValuesAreErrorsNamingTheKey) {
  for (const auto& [set, key] : std::vector<std::pair<std::string, std::string>>{
           {"params.frame.mass_kg=-1", "frame.mass_kg"},
           {"params.steering.head_angle_deg=20", "steering.head_angle_deg"},
           {"params.rear_wheel.spring_n_per_m=100", "rear_wheel.spring_n_per_m"},
           {"params.tyre.grip=2", "params.tyre.grip"}}) {
    try {
      test::run_text(scenario("bicycle", "flat", 0.1, 0.0), {set});
      ADD_FAILURE() << set << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(e.key().find(key), std::string::npos) << set << ": " << e.what();
    }
  }
}

TEST(VehicleParams, NonPhysicalBodiesAndGeometryAreErrorsNamingTheKey) {
  // An inertia that is not positive definite or breaks the triangle inequality, a fork offset
  // that puts the trail past +-0.5 m, a wheel spinning heavier than a disc can: each refused,
  // naming the key.
  for (const auto& [set, key] : std::vector<std::pair<std::string, std::string>>{
           {"params.frame.inertia_xz_kg_m2=6", "frame.inertia_xz_kg_m2"},
           {"params.front_assembly.inertia_xz_kg_m2=0.05", "front_assembly.inertia_xz_kg_m2"},
           {"params.frame.inertia_kg_m2=[9.2, 20.0, 2.8]", "frame.inertia_kg_m2"},
           {"params.front_assembly.fork_offset_m=-0.45", "front_assembly.fork_offset_m"},
           {"params.rear_wheel.spin_inertia_kg_m2=0.5", "rear_wheel.spin_inertia_kg_m2"},
           {"params.steering.trail_m=0.08", "params.steering.trail_m"}}) {
    try {
      test::run_text(scenario("meijaard_benchmark", "flat:surface=ideal", 0.1, 4.0), {set});
      ADD_FAILURE() << set << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(e.key().find(key), std::string::npos) << set << ": " << e.what();
    }
  }
  // The prescribed bicycle's triangle inequality too (its rider has no product of inertia).
  EXPECT_THROW(test::run_text(scenario("bicycle", "flat", 0.1, 4.0),
                              {"params.rider.inertia_kg_m2=[3.6, 9.0, 1.7]"}),
               InputError);
}

TEST(Scenario, AKickMustBeFiniteAndInRange) {
  for (const std::string bad : {"nan", "inf", "200.0"})
    for (const std::string key : {"roll_deg", "roll_rate_dps", "steer_deg", "steer_rate_dps"}) {
      try {
        test::run_text(scenario("meijaard_benchmark", "flat:surface=ideal", 0.1, 4.0),
                       {"start." + key + "=" + bad});
        if (!(key.find("rate") != std::string::npos && bad == "200.0"))
          ADD_FAILURE() << key << " = " << bad << " accepted";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.key()).find(key), std::string::npos) << e.what();
      }
    }
}

TEST(VehicleParams, AFreeSteeringBikeReportsTheTrailItsGeometryGives) {
  const auto run = test::run_text(scenario("meijaard_benchmark", "flat:surface=ideal", 0.1, 4.0),
                                  {"params.front_assembly.fork_offset_m=0.05"});
  const auto& p = run.summary.params;
  // c = (R sin(lambda) - d) / cos(lambda) with R = 0.35 m, lambda = 18 deg, d = 0.05 m.
  const double lambda = 18.0 * kRadPerDeg;
  EXPECT_NEAR(p.at("trail_m"), (0.35 * std::sin(lambda) - 0.05) / std::cos(lambda), 1e-9);
  EXPECT_EQ(p.at("free_steering"), 1.0);
}

}  // namespace
}  // namespace singletrack
