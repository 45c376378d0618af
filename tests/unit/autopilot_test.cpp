// The autopilot (sim/control/): laps and open tracks without a crash, the speed plan, fatigue
// pacing, finding the line again after a reset, and its bad input.
#include "singletrack/autopilot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "probe/crash_rules.hpp"
#include "singletrack/angles.hpp"
#include "singletrack/content_tables.hpp"
#include "singletrack/error.hpp"
#include "singletrack/procedural.hpp"
#include "singletrack/simulation.hpp"
#include "test_support.hpp"

namespace singletrack {
namespace {

// At assist 0: the rider's steering alone holds the bike (a physics test at speed).
std::string ride(const std::string& track, const std::string& vehicle, double duration_s,
                 const std::string& autopilot) {
  return "track = \"" + track + "\"\nvehicle = \"" + vehicle +
         "\"\nduration_s = " + std::to_string(duration_s) +
         "\noutput_hz = 10\n[assist]\nroll = 0.0\npitch = 0.0\n[autopilot]\n" + autopilot;
}

int count(const RunSummary& s, const std::string& type) {
  return int(std::count_if(s.events.begin(), s.events.end(),
                           [&](const Event& e) { return e.type == type; }));
}

// A flying lap on fresh legs, the pacing letting fatigue reach 0.3: over 40 km/h (the issue's
// figure), no fall.
TEST(Autopilot, FlyingLapOfTheVelodromeOnTheBicycleAbove40KmH) {
  const test::Run r = test::run_text(
      ride("velodrome", "bicycle", 80.0, "speed_mps = 14.0\nfatigue_budget = 0.3\n") +
      "[start]\nspeed_mps = 8.0\n");
  EXPECT_EQ(count(r.summary, "fall_start"), 0);
  ASSERT_GE(r.summary.lap_times_s.size(), 2u);
  const double best = r.summary.best_lap_s;
  std::printf("measured: velodrome laps %zu, best %.2f s = %.1f km/h\n",
              r.summary.lap_times_s.size(), best, r.summary.lap_length_m / best * 3.6);
  EXPECT_GT(r.summary.lap_length_m / best * 3.6, 40.0);
  // It keeps to the measurement line.
  for (double offset : r.telemetry.column("line_offset_m")) EXPECT_LT(std::fabs(offset), 2.5);
}

// Default pacing: fatigue held near its budget (seed 001 sec. 2.7: above easy_fraction of the
// available power the rider tires); with no budget the same ride tires far more.
TEST(Autopilot, PacesTheRidersFatigue) {
  const auto peak_fatigue = [](const std::string& extra) {
    const test::Run r =
        test::run_text(ride("velodrome", "bicycle", 120.0, "speed_mps = 14.0\n" + extra));
    const auto f = r.telemetry.column("fatigue");
    return *std::max_element(f.begin(), f.end());
  };
  const double paced = peak_fatigue(""), unpaced = peak_fatigue("fatigue_budget = 1.0\n");
  std::printf("measured: peak fatigue paced %.3f, unpaced %.3f\n", paced, unpaced);
  EXPECT_LT(paced, 0.05 + 0.05 + 0.02);  // content/autopilot.toml: budget + band
  EXPECT_GT(unpaced, 0.5);
}

// An open track end to end: the mountain road on the bicycle climbs to the finish, no fall,
// and stops there (the plan ends at rest).
TEST(Autopilot, RidesTheMountainRoadToTheFinishOnTheBicycle) {
  const test::Run r = test::run_text(ride("mountain_road", "bicycle", 320.0, "speed_mps = 12.0\n"));
  EXPECT_EQ(count(r.summary, "fall_start"), 0);
  ASSERT_EQ(count(r.summary, "finish"), 1);
  EXPECT_LT(r.telemetry.column("speed_mps").back(), 1.0);
}

TEST(Autopilot, RidesTheMountainRoadToTheFinishOnTheMotocrossBike) {
  const test::Run r =
      test::run_text(ride("mountain_road", "motocross", 240.0, "speed_mps = 8.0\n"));
  EXPECT_EQ(count(r.summary, "fall_start"), 0);
  EXPECT_EQ(count(r.summary, "finish"), 1);
}

// The speed plan: no faster than the cruising speed, slower in the velodrome's bends than on
// its straights, and the lean it asks stays within the grip it allows.
TEST(Autopilot, PlansSlowerForTighterCornersAndBrakesToAStopAtAnOpenEnd) {
  const Simulation sim(
      parse_scenario_text(ride("mountain_road", "bicycle", 1.0, "speed_mps = 15.0\n"), "t"));
  AutopilotParams p = load_autopilot_params(toml::table{{"speed_mps", 15.0}}, "t");
  const RidingLine line(sim.track(), p, TyreGrip{}, 9.81);
  double straight = 0, tightest = 1e9, kappa_max = 0;
  for (const auto& pt : line.points()) {
    EXPECT_LE(pt.planned_speed_mps, 15.0 + 1e-9);
    if (std::fabs(pt.curvature) < 1e-4) straight = std::max(straight, pt.planned_speed_mps);
    if (std::fabs(pt.curvature) > kappa_max)
      kappa_max = std::fabs(pt.curvature), tightest = pt.planned_speed_mps;
  }
  EXPECT_DOUBLE_EQ(straight, 15.0);
  // The tightest bend at no more than the grip_use share of flat-ground grip (small banking).
  EXPECT_LT(tightest, std::sqrt(p.grip_use * 0.85 * 9.81 / kappa_max) * 1.2);
  EXPECT_LT(tightest, 12.0);
  EXPECT_EQ(line.points().back().planned_speed_mps, 0.0);
  // Braking in time: between neighbours the plan never falls faster than the planned braking.
  const auto& pts = line.points();
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double ds = pts[i + 1].s_m - pts[i].s_m;
    const double v0 = pts[i].planned_speed_mps, v1 = pts[i + 1].planned_speed_mps;
    EXPECT_LE(v0 * v0 - v1 * v1, 2.0 * p.brake_decel_g * 9.81 * ds + 1e-6) << "at " << i;
  }
}

// The speed plan reads the vehicle's tyres (vehicle/tyre.hpp's friction ellipse): the wheels'
// load in a steady turn over their load at rest, n = cos(beta) + v^2 kappa sin(beta) / g for the
// bank beta into the turn, and the ellipse's axes per newton there, mu n^-q (brake) and the
// lateral ratio times that (side).
double turn_load(const RidingLine::Point& pt, double v, double g) {
  const double bank = pt.curvature > 0 ? -pt.ground_roll_rad : pt.ground_roll_rad;
  return std::cos(bank) + v * v * std::fabs(pt.curvature) * std::sin(bank) / g;
}

// A turn's grip speed is seed 001 sec. 2.4.1's v_max on the share grip_use of the tyres' side
// axis at the load of that very turn: twice as much side grip where the ellipse is twice as
// wide across, and less than the load-blind speed on a bank (the wheels carry more than their
// weight there, and a tyre's grip per newton falls with load).
TEST(SpeedPlanReadsTheTyres, ATurnsGripSpeedIsTheSideAxisAtTheTurnsOwnLoad) {
  const double g = 9.81;
  const Simulation sim(
      parse_scenario_text(ride("velodrome", "bicycle", 1.0, "speed_mps = 20.0\n"), "t"));
  const AutopilotParams p = load_autopilot_params(toml::table{{"speed_mps", 20.0}}, "t");
  const RidingLine plain(sim.track(), p, TyreGrip{1.0, 0.0}, g);
  const RidingLine narrow(sim.track(), p, TyreGrip{0.5, 0.0}, g);
  const double q = 0.2;
  const RidingLine loaded(sim.track(), p, TyreGrip{1.0, q}, g);
  int banked = 0;
  for (std::size_t i = 0; i < plain.points().size(); ++i) {
    const RidingLine::Point& pt = plain.points()[i];
    const double k = std::fabs(pt.curvature);
    if (k < 1e-9) {
      EXPECT_TRUE(std::isinf(pt.grip_speed_mps)) << "a straight at " << i;
      continue;
    }
    const double r = 1.0 / k;
    const double bank = pt.curvature > 0 ? -pt.ground_roll_rad : pt.ground_roll_rad;
    const double side_narrow = p.grip_use * 0.5 * pt.mu;
    EXPECT_NEAR(narrow.points()[i].grip_speed_mps, safe_speeds(bank, r, side_narrow, g).v_max_mps,
                1e-9 * narrow.points()[i].grip_speed_mps)
        << "at " << i;
    const double v = loaded.points()[i].grip_speed_mps;
    if (!std::isfinite(v)) continue;
    // v solves v = v_max(grip_use mu n(v)^-q).
    const double side_loaded = p.grip_use * pt.mu * std::pow(turn_load(pt, v, g), -q);
    EXPECT_NEAR(safe_speeds(bank, r, side_loaded, g).v_max_mps, v, 1e-3 * v) << "at " << i;
    if (turn_load(pt, v, g) > 1.2) {
      ++banked;
      EXPECT_LT(v, pt.grip_speed_mps) << "at " << i;
    }
    for (const RidingLine* line : {&plain, &narrow, &loaded})
      EXPECT_LE(line->points()[i].planned_speed_mps, line->points()[i].grip_speed_mps + 1e-9);
  }
  EXPECT_GT(banked, 10) << "the velodrome's banked bends";
}

// Braking into a turn shares the tyres' grip with it (the friction ellipse): at the speed v
// the turn takes the share u of the side grip, and the brakes have sqrt(1 - u^2) of the braking
// axis, times the turn's load. Between neighbours the plan never slows faster than that, and on
// the mountain road's bends the ellipse, not the planned braking, sets where braking starts.
TEST(SpeedPlanReadsTheTyres, BrakingIntoATurnSharesTheEllipseWithIt) {
  const double g = 9.81;
  const Simulation sim(
      parse_scenario_text(ride("mountain_road", "bicycle", 1.0, "speed_mps = 15.0\n"), "t"));
  const AutopilotParams p = load_autopilot_params(toml::table{{"speed_mps", 15.0}}, "t");
  const TyreGrip tyres{1.0, 0.1};
  const RidingLine line(sim.track(), p, tyres, g);
  const auto ellipse_decel = [&](const RidingLine::Point& pt, double v) {
    const double k = std::fabs(pt.curvature);
    if (k < 1e-9) return std::min(p.brake_decel_g, p.grip_use * pt.mu) * g;
    const double bank = pt.curvature > 0 ? -pt.ground_roll_rad : pt.ground_roll_rad;
    const double n = turn_load(pt, v, g);
    const double per_newton = pt.mu * std::pow(n, -tyres.load_sensitivity);
    const double need = std::fabs(std::tan(std::atan(v * v * k / g) - bank));
    const double u = std::min(1.0, need / (p.grip_use * tyres.lateral_friction_ratio * per_newton));
    return std::min(p.brake_decel_g, p.grip_use * per_newton * n * std::sqrt(1.0 - u * u)) * g;
  };
  const auto& pts = line.points();
  int eased = 0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    const double ds = pts[i + 1].s_m - pts[i].s_m;
    const double v0 = pts[i].planned_speed_mps, v1 = pts[i + 1].planned_speed_mps;
    if (v0 <= v1) continue;
    const double a = ellipse_decel(pts[i], v0);
    EXPECT_LE(v0 * v0 - v1 * v1, 2.0 * a * ds + 1e-6) << "at " << i;
    // Braking that binds where the turn leaves less than the planned braking.
    const double plain = std::min(p.brake_decel_g, p.grip_use * pts[i].mu) * g;
    if (std::fabs(v0 * v0 - v1 * v1 - 2.0 * a * ds) < 1e-4 && a < 0.9 * plain) ++eased;
  }
  std::printf("measured: %d line steps brake within what the turn leaves of the ellipse\n", eased);
  EXPECT_GT(eased, 5);
}

// A double's gap: the plan takes its lip at the speed whose ballistic arc clears the landing,
// above the cruising speed; a track without gaps has no such floor.
TEST(Autopilot, PlansTheSpeedThatClearsAGap) {
  const AutopilotParams p = load_autopilot_params(toml::table{{"speed_mps", 10.0}}, "t");
  const Simulation offroad(
      parse_scenario_text(ride("offroad", "motocross", 1.0, "speed_mps = 10.0\n"), "t"));
  const RidingLine line(offroad.track(), p, TyreGrip{}, 9.81);
  std::vector<double> lips;
  for (const auto& pt : line.points())
    if (pt.jump_speed_mps > 0) lips.push_back(pt.jump_speed_mps);
  ASSERT_EQ(lips.size(), 1u);  // the double (the table-top's ends are ramps, not gaps)
  // 7 m gap from a 22 deg lip to a landing 0.7 m higher: about 11.5 m/s, with the margin 12.7.
  EXPECT_GT(lips[0], 11.5);
  EXPECT_LT(lips[0], 15.0);
  double approach_max = 0;
  for (const auto& pt : line.points())
    if (pt.jump_approach) approach_max = std::max(approach_max, pt.planned_speed_mps);
  EXPECT_GE(approach_max, lips[0]);  // over the cruising 10 m/s
  // The flight is marked from the lip over the 7 m gap to the landing and its 1 m clearance;
  // over it the autopilot asks the bike square to the ground, not the line's lean beyond.
  double flown = 0;
  const auto& pts = line.points();
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (pts[i].jump_flight && pts[i - 1].jump_flight)
      flown += std::hypot(pts[i].at.x - pts[i - 1].at.x, pts[i].at.y - pts[i - 1].at.y);
  EXPECT_GT(flown, 7.5);
  EXPECT_LT(flown, 12.0);
  const Simulation velodrome(
      parse_scenario_text(ride("velodrome", "bicycle", 1.0, "speed_mps = 10.0\n"), "t"));
  const RidingLine laps(velodrome.track(), p, TyreGrip{}, 9.81);
  for (const auto& pt : laps.points()) EXPECT_EQ(pt.jump_speed_mps, 0.0);
}

// Over a crest the ground falls away under the wheels and takes load off them,
// N = m (g - v^2 k_v) for the profile's curvature k_v: on a straight the plan goes no faster
// than keeps the wheels on it, v^2 = g / k_v, and a dip does not slow it.
TEST(Autopilot, PlansACrestNoFasterThanKeepsTheWheelsOnIt) {
  // One rounded bump 20 m long and 1 m high across a straight line, h (1 - cos(2 pi x / L)) / 2:
  // its top's curvature h / 2 (2 pi / L)^2 = 0.049 1/m, left at sqrt(g / k) = 14.1 m/s.
  Track track =
      make_procedural_track("whoops:distance_m=0,count=1,spacing_m=20,height_m=1,size_m=200");
  for (int x = -80; x <= 80; ++x)
    track.centerline.push_back({double(x), 0.0, track.heightmap.height(double(x), 0.0)});
  track.centerline_closed = false;
  const AutopilotParams p = load_autopilot_params(toml::table{{"speed_mps", 20.0}}, "t");
  const RidingLine line(track, p, TyreGrip{}, 9.81);
  const double k_top = 0.5 * std::pow(2 * std::numbers::pi / 20.0, 2);
  const auto at_x = [&](double x) {
    for (const auto& pt : line.points())
      if (std::fabs(pt.at.x - x) < 1e-6) return pt;
    ADD_FAILURE() << "no line point at x = " << x;
    return line.points().front();
  };
  // The crest chords read the top's curvature within 10 %, the plan there within 5 % of the law.
  EXPECT_NEAR(at_x(10).crest_curvature, k_top, 0.1 * k_top);
  EXPECT_NEAR(at_x(10).planned_speed_mps, std::sqrt(9.81 / k_top), 0.05 * std::sqrt(9.81 / k_top));
  // The bump's concave feet are dips: no limit of their own (only the braking to the top).
  EXPECT_LT(at_x(1).crest_curvature, 0.0);
  EXPECT_LT(at_x(19).crest_curvature, 0.0);
  // Far from it the straight is ridden at the cruising speed, and the level ground beyond the
  // bump has no crest at all.
  EXPECT_DOUBLE_EQ(at_x(-60).planned_speed_mps, 20.0);
  EXPECT_DOUBLE_EQ(at_x(40).crest_curvature, 0.0);
}

// Whoops (rounded bumps 3 m apart, 0.45 m high): their crests are read over crest_chord_m of the
// line each way, the scale at which a bike's two wheels cross them. Over 1.5 m a top reads
// 2 atan(h / c) / c against the troughs either side, and the plan takes it no faster than
// v^2 = g / k_v; over 3 m each way the neighbouring tops read level and the row is ridden at
// the cruising speed (the offroad track's whoops until physics 22).
TEST(Autopilot, ReadsAWhoopsCrestsOverTheCrestChord) {
  Track track =
      make_procedural_track("whoops:distance_m=0,count=8,spacing_m=3,height_m=0.45,size_m=200");
  for (int i = -160; i <= 160; ++i) {
    const double x = 0.5 * i;
    track.centerline.push_back({x, 0.0, track.heightmap.height(x, 0.0)});
  }
  track.centerline_closed = false;
  const double g = 9.81, h = 0.45, cruise = 12.0;
  const auto plan = [&](double chord) {
    return RidingLine(
        track,
        load_autopilot_params(toml::table{{"speed_mps", cruise}, {"crest_chord_m", chord}}, "t"),
        TyreGrip{}, g);
  };
  const auto at_x = [](const RidingLine& line, double x) {
    for (const auto& pt : line.points())
      if (std::fabs(pt.at.x - x) < 1e-6) return pt;
    ADD_FAILURE() << "no line point at x = " << x;
    return line.points().front();
  };
  const RidingLine read = plan(1.5), missed = plan(3.0);
  const double k_top = 2.0 * std::atan(h / 1.5) / 1.5;
  for (int top = 1; top < 7; ++top) {
    const double x = 1.5 + 3.0 * top;
    SCOPED_TRACE(x);
    EXPECT_NEAR(at_x(read, x).crest_curvature, k_top, 0.05 * k_top);
    EXPECT_NEAR(at_x(read, x).planned_speed_mps, std::sqrt(g / k_top), 0.05 * std::sqrt(g / k_top));
    EXPECT_LT(std::fabs(at_x(missed, x).crest_curvature), 0.05 * k_top);
    EXPECT_DOUBLE_EQ(at_x(missed, x).planned_speed_mps, cruise);
  }
  std::printf("measured: whoops' tops %.3f 1/m over 1.5 m (law %.3f), planned %.2f m/s\n",
              at_x(read, 10.5).crest_curvature, k_top, at_x(read, 10.5).planned_speed_mps);
}

// On a banked bend the line runs level along the bank: its profile, read on the line itself,
// has no crest there (read along straight chords, which cut inside and down the bank, the
// velodrome's bends read 0.03 1/m and were planned 2.6 m/s slower).
TEST(Autopilot, ReadsNoCrestAlongABankedBend) {
  const Simulation velodrome(
      parse_scenario_text(ride("velodrome", "motocross", 1.0, "speed_mps = 14.0\n"), "t"));
  const AutopilotParams p = load_autopilot_params(toml::table{{"speed_mps", 14.0}}, "t");
  const RidingLine line(velodrome.track(), p, TyreGrip{}, 9.81);
  double worst = 0, steepest = 0;
  for (const auto& pt : line.points()) {
    worst = std::max(worst, std::fabs(pt.crest_curvature));
    steepest = std::max(steepest, std::fabs(pt.ground_roll_rad));
  }
  std::printf("measured: velodrome banked to %.1f deg, crest reading at most %.4f 1/m\n",
              steepest / kRadPerDeg, worst);
  EXPECT_GT(steepest / kRadPerDeg, 20.0);
  EXPECT_LT(worst, 0.01);
}

// After a reset the bike is somewhere else: the autopilot finds the line there and goes on.
TEST(Autopilot, FindsTheLineAgainAfterAReset) {
  Simulation sim(
      parse_scenario_text(ride("velodrome", "bicycle", 60.0, "speed_mps = 12.0\n"), "t"));
  while (sim.time_s() < 25.0) sim.step();
  ASSERT_FALSE(sim.track().checkpoints.empty());
  sim.reset_to_checkpoint();
  const auto cols = sim.columns();
  const std::size_t offset_col =
      std::size_t(std::find(cols.begin(), cols.end(), "line_offset_m") - cols.begin());
  double worst = 0;
  while (!sim.done()) {
    sim.step();
    if (sim.time_s() > 35.0) worst = std::max(worst, std::fabs(sim.row().values.at(offset_col)));
  }
  for (const Event& e : sim.events()) EXPECT_NE(e.type, "fall_start") << "at " << e.t;
  EXPECT_LT(worst, 2.5);
  EXPECT_GT(sim.summary().distance_m, 300.0);
}

TEST(Autopilot, NeedsACenterlineAndValidSettings) {
  EXPECT_THROW(
      Simulation(parse_scenario_text(ride("flat", "bicycle", 1.0, "speed_mps = 5.0\n"), "t")),
      InputError);
  EXPECT_THROW(parse_scenario_text(ride("velodrome", "bicycle", 1.0, "speed_mps = -5.0\n"), "t"),
               InputError);
  EXPECT_THROW(parse_scenario_text(ride("velodrome", "bicycle", 1.0, ""), "t"), InputError);
  try {
    parse_scenario_text(ride("velodrome", "bicycle", 1.0, "speed_mps = 5.0\ngrip_use = 2.0\n"),
                        "s.toml");
    FAIL() << "grip_use 2 accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "s.toml");
    EXPECT_EQ(e.key(), "autopilot.grip_use");
  }
  // A crest chord of nothing, or one longer than any bump it could read, is no reading at all.
  for (const char* chord : {"0.0", "-1.5", "nan", "50.0"}) {
    try {
      parse_scenario_text(ride("velodrome", "bicycle", 1.0,
                               std::string("speed_mps = 5.0\ncrest_chord_m = ") + chord + "\n"),
                          "s.toml");
      ADD_FAILURE() << "crest_chord_m " << chord << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "autopilot.crest_chord_m") << chord;
    }
  }
  EXPECT_THROW(
      parse_scenario_text(ride("velodrome", "bicycle", 1.0, "speed_mps = 5.0\nno_such = 1\n"), "t"),
      InputError);
}

}  // namespace
}  // namespace singletrack
