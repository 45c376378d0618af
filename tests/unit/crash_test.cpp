// Meeting things and sliding out (seed 001 sec. 2.4, 6.2.2, 6.2.3): the encounter rules on walls
// and ledges, the safe speed range on a banking, falls and resets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "probe/crash_rules.hpp"
#include "singletrack/angles.hpp"
#include "singletrack/track.hpp"
#include "test_support.hpp"

namespace singletrack {
namespace {

constexpr double g = 9.80665;

// --- The formulas ------------------------------------------------------------------------------

TEST(SafeSpeeds, FollowTheBankedTurnFormulas) {
  // Seed 001 sec. 2.4.1 with beta = 40 deg, r = 15 m, mu = 0.75.
  const double t = std::tan(40 * kRadPerDeg);
  const SafeSpeeds s = safe_speeds(40 * kRadPerDeg, 15.0, 0.75, g);
  EXPECT_NEAR(s.v_min_mps, std::sqrt(15 * g * (t - 0.75) / (1 + 0.75 * t)), 1e-12);
  EXPECT_NEAR(s.v_max_mps, std::sqrt(15 * g * (t + 0.75) / (1 - 0.75 * t)), 1e-12);
  EXPECT_NEAR(s.v_min_mps, 2.84, 0.01);
  EXPECT_NEAR(s.v_max_mps, 25.11, 0.01);
  // Flat ground: v_max = sqrt(mu r g), nothing is too slow.
  const SafeSpeeds flat = safe_speeds(0.0, 20.0, 0.8, g);
  EXPECT_NEAR(flat.v_max_mps, std::sqrt(0.8 * 20.0 * g), 1e-12);
  EXPECT_EQ(flat.v_min_mps, 0.0);
  // tan(beta) <= mu: no minimum; mu tan(beta) >= 1: no maximum.
  EXPECT_EQ(safe_speeds(30 * kRadPerDeg, 15.0, 0.8, g).v_min_mps, 0.0);
  EXPECT_TRUE(std::isinf(safe_speeds(60 * kRadPerDeg, 15.0, 0.8, g).v_max_mps));
  // Cambered away from the turn more steeply than the friction angle: no speed holds it.
  EXPECT_EQ(safe_speeds(-45 * kRadPerDeg, 15.0, 0.8, g).v_max_mps, 0.0);
  EXPECT_GT(safe_speeds(-30 * kRadPerDeg, 15.0, 0.8, g).v_max_mps, 0.0);
  // Riding straight: infinite radius.
  EXPECT_TRUE(
      std::isinf(safe_speeds(0.0, std::numeric_limits<double>::infinity(), 0.8, g).v_max_mps));
}

TEST(SafeSpeeds, LeanDangerIsOneExactlyAtTheLimits) {
  const double beta = 40 * kRadPerDeg, r = 15.0, mu = 0.75;
  const SafeSpeeds s = safe_speeds(beta, r, mu, g);
  EXPECT_NEAR(lean_danger_from_bank(s.v_max_mps, r, beta, mu, g), 1.0, 1e-9);
  EXPECT_NEAR(lean_danger_from_bank(s.v_min_mps, r, beta, mu, g), 1.0, 1e-9);
  EXPECT_LT(lean_danger_from_bank(std::sqrt(r * g * std::tan(beta)), r, beta, mu, g),
            1e-9);  // neutral speed
}

TEST(EncounterRules, AreSeed001Section622) {
  const CrashRules rules{0.2, true, 0.5, 15.0, 2.0};
  EXPECT_EQ(classify_encounter(rules, 0.1, 90, 5.0), Encounter::none);
  EXPECT_EQ(classify_encounter(rules, 0.3, 10, 5.0), Encounter::slowdown);
  EXPECT_EQ(classify_encounter(rules, 0.3, 20, 1.5), Encounter::bounce);
  EXPECT_EQ(classify_encounter(rules, 0.3, 20, 2.5), Encounter::over_the_bars);
  EXPECT_EQ(classify_encounter(rules, -0.6, 90, 5.0), Encounter::over_the_bars);
  EXPECT_EQ(classify_encounter(rules, -0.4, 90, 5.0), Encounter::none);
  const CrashRules jumps{0.35, false, 0.5, 15.0, 2.0};
  EXPECT_EQ(classify_encounter(jumps, -3.0, 90, 5.0), Encounter::none);
}

// --- On the tracks
// ----------------------------------------------------------------------------------

struct Outcome {
  test::Run run;
  bool has(const std::string& type) const {
    for (const Event& e : run.summary.events)
      if (e.type == type) return true;
    return false;
  }
  const Event* first(const std::string& type) const {
    for (const Event& e : run.summary.events)
      if (e.type == type) return &e;
    return nullptr;
  }
};

// Rides at `speed`, held by the power its resistances take, onto `track`. `controls` adds keys to
// the t = 0 input; `tables` adds whole tables to the scenario.
// At assist 0 (a physics test: nothing from the world holds the bike) unless `tables` sets its
// own [assist].
Outcome ride(const std::string& vehicle, const std::string& track, double speed, double duration,
             const std::string& controls = "", const std::string& tables = "") {
  const test::Run probe =
      test::run_text("track = \"flat\"\nvehicle = \"" + vehicle + "\"\nduration_s = 0.1\n");
  const auto& p = probe.summary.params;
  const double power =
      speed *
      (p.at("mass_total_kg") * p.at("g") * p.at("crr") +
       0.5 * p.at("air_density") * p.at("cd") * p.at("frontal_area_m2") * speed * speed) /
      p.at("drivetrain_efficiency");
  return {test::run_text(
      "track = \"" + track + "\"\nvehicle = \"" + vehicle +
      "\"\nduration_s = " + std::to_string(duration) + "\noutput_hz = 40\n" +
      (tables.find("[assist]") == std::string::npos ? "[assist]\nroll = 0.0\npitch = 0.0\n" : "") +
      "[start]\nspeed_mps = " + std::to_string(speed) + "\n" + tables +
      "\n[[input]]\nt = 0.0\npower_w = " + std::to_string(power) + "\n" + controls)};
}

std::string wall(double angle_deg) {
  return "wall:distance_m=4,height_m=1,angle_deg=" + std::to_string(angle_deg) + ",size_m=200";
}

TEST(Walls, GlancingHitsSlowTheBikeWhichRidesOn) {
  for (double angle : {10.0, 14.0}) {
    const Outcome o = ride("bicycle", wall(angle), 5.0, 4.0);
    ASSERT_TRUE(o.has("slowdown")) << angle;
    EXPECT_FALSE(o.has("fall_start")) << angle;
    const Event* hit = o.first("slowdown");
    EXPECT_LT(hit->speed_mps, 5.0);  // slowed
    EXPECT_GT(o.run.summary.final_state.position.x,
              hit->position.x + 5);  // and riding on along the wall
  }
}

TEST(Walls, TheFifteenDegreeBoundary) {
  EXPECT_TRUE(ride("bicycle", wall(14.0), 5.0, 2.0).has("slowdown"));
  const Outcome steep = ride("bicycle", wall(16.0), 5.0, 2.0);
  EXPECT_FALSE(steep.has("slowdown"));
  EXPECT_TRUE(steep.has("over_the_bars"));
}

TEST(Walls, HeadOnSlowBouncesFastGoesOverTheBars) {
  EXPECT_TRUE(ride("bicycle", wall(90.0), 1.5, 3.0).has("bounce"));
  EXPECT_TRUE(ride("bicycle", wall(90.0), 5.0, 2.0).has("over_the_bars"));
  // The 2 m/s boundary, either side.
  const Outcome slow = ride("bicycle", wall(90.0), 1.9, 3.0),
                fast = ride("bicycle", wall(90.0), 2.1, 3.0);
  EXPECT_TRUE(slow.has("bounce"));
  EXPECT_FALSE(slow.has("over_the_bars"));
  EXPECT_TRUE(fast.has("over_the_bars"));
  EXPECT_FALSE(fast.has("bounce"));
}

TEST(Walls, ABounceSendsTheBikeBackThroughForcesNotATeleport) {
  const Outcome o = ride("bicycle", wall(90.0), 1.5, 2.5);
  const Event* b = o.first("bounce");
  ASSERT_NE(b, nullptr);
  const auto t = o.run.telemetry.column("t"), vx = o.run.telemetry.column("vx"),
             x = o.run.telemetry.column("x");
  std::size_t i = 0;
  while (i < t.size() && t[i] < b->t + 0.05) ++i;
  ASSERT_LT(i, t.size());
  EXPECT_LT(vx[i], 0.0);  // moving back
  for (std::size_t k = 1; k < x.size(); ++k)
    EXPECT_LT(std::fabs(x[k] - x[k - 1]), 0.5);  // no jumps in position
}

TEST(Ledges, TheBicycleRidesOffFortyCentimetresAndGoesOverOffSixty) {
  const Outcome small = ride("bicycle", "ledge:distance_m=5,drop_m=0.4", 5.0, 4.0);
  EXPECT_FALSE(small.has("over_the_bars"));
  EXPECT_FALSE(small.has("fall_start"));
  EXPECT_GT(small.run.summary.final_state.position.x, 15.0);
  EXPECT_TRUE(ride("bicycle", "ledge:distance_m=5,drop_m=0.6", 5.0, 4.0).has("over_the_bars"));
}

TEST(Ledges, TheMotocrossJumpsOffBoth) {
  for (double drop : {0.4, 0.6}) {
    const Outcome o =
        ride("motocross", "ledge:distance_m=5,drop_m=" + std::to_string(drop), 6.0, 4.0);
    EXPECT_FALSE(o.has("over_the_bars")) << drop;
    EXPECT_FALSE(o.has("fall_start")) << drop;
  }
}

// The seed's sideslip rule (sec. 6.2.3) is what ends a ride that the assist holds up: at assist 0
// the tyres give way and the bike falls over first (tests/regression/bicycle_bank_*).
const std::string kAssisted = "[assist]\nroll = 1.0\npitch = 1.0\n";

// Seed 001 sec. 2.4.1: on a 33 deg banking wetter than tan(33) = 0.65 (mu 0.55) a bike must
// lean into it: nearly upright it slides down, at the neutral lean (square to the track) not.
TEST(Sideslip, TooSlowForTheBankingSlidesDownTheNeutralSpeedDoesNot) {
  const std::string bank = "bank:angle_deg=33,surface=asphalt_wet";
  const Outcome upright = ride("bicycle", bank, 8.0, 3.0, "lean_deg = 2.0\n", kAssisted);
  EXPECT_TRUE(upright.has("sideslip"));
  const Outcome neutral = ride("bicycle", bank, 8.0, 2.5, "lean_deg = 33.0\n", kAssisted);
  EXPECT_FALSE(neutral.has("sideslip"));
  const auto danger = neutral.run.telemetry.column("lean_danger");
  EXPECT_LT(danger.back(), 0.5);
  const auto bank_deg = neutral.run.telemetry.column("bank_deg");
  EXPECT_NEAR(bank_deg[40], 33.0, 2.0);  // probed 5 cm either side of the rear wheel
}

TEST(Sideslip, LeaningPastTheFrictionAngleOnTheFlatSlidesOut) {
  // On ice (mu 0.15) a 20 deg lean asks for tan(20) = 0.36 of the tyres.
  const Outcome o = ride("bicycle", "flat:surface=ice", 8.0, 4.0, "lean_deg = 20.0\n", kAssisted);
  EXPECT_TRUE(o.has("sideslip"));
}

// --- Falls and resets
// ---------------------------------------------------------------------------------

TEST(Falls, AFallResetsTheBikeUprightAtTheStartAfterThreeSeconds) {
  const Outcome o = ride("bicycle", wall(90.0), 5.0, 4.5);
  const Event* fall = o.first("fall_start");
  const Event* reset = o.first("reset");
  ASSERT_NE(fall, nullptr);
  ASSERT_NE(reset, nullptr);
  EXPECT_LE(reset->t - fall->t, 3.0 + 1.0 / 240 + 1e-9);
  EXPECT_GE(reset->t - fall->t, 3.0 - 1e-9);
  EXPECT_NEAR(reset->position.x, 0.0, 0.05);
  EXPECT_NEAR(reset->position.y, 0.0, 0.05);
  // Upright right after the reset.
  const auto t = o.run.telemetry.column("t"), roll = o.run.telemetry.column("roll_deg");
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > reset->t && t[i] < reset->t + 0.3) {
      EXPECT_LT(std::fabs(roll[i]), 2.0);
    }
}

// With the assist off and the rider's hands off the bars, a bicycle slower than its weave speed
// falls over: the fall is called once it leans past fall_over_deg from the ground's normal, and
// not before.
TEST(Falls, LeaningPastFallOverDegIsAFall) {
  const test::Run r = test::run_text(
      "track = \"flat\"\nvehicle = \"bicycle\"\nduration_s = 6.0\noutput_hz = 240\n"
      "[assist]\nroll = 0.0\npitch = 0.0\n"
      "[params]\n\"front_assembly.arm_stiffness_nm_per_rad\" = 0.0\n"
      "\"front_assembly.arm_damping_nm_s_per_rad\" = 0.0\n"
      "[start]\nspeed_mps = 2.5\nroll_rate_dps = 10.0\n");
  const double limit = r.summary.params.at("fall_over_deg");
  const Event* fell = nullptr;
  for (const Event& e : r.summary.events)
    if (e.type == "fell_over" && !fell) fell = &e;
  ASSERT_NE(fell, nullptr);
  const auto t = r.telemetry.column("t"), roll = r.telemetry.column("roll_deg");
  // A row shows the pose after its step; the rule reads it at the next step's start.
  for (std::size_t i = 0; i < t.size() && t[i] < fell->t - 1.5 / 240.0; ++i)
    EXPECT_LE(std::fabs(roll[i]), limit) << "over the limit without a fall at t = " << t[i];
  const std::size_t at = std::size_t(std::lround(fell->t * 240.0));
  ASSERT_LT(at, roll.size());
  EXPECT_GT(std::fabs(roll[at]), limit - 2.0);
  EXPECT_NE(std::find_if(r.summary.events.begin(), r.summary.events.end(),
                         [&](const Event& e) { return e.type == "fall_start" && e.t == fell->t; }),
            r.summary.events.end());
}

// Riding off the edge of the terrain: nothing to ride on beyond it, so a fall, and the reset
// brings the bike back (it does not fall forever).
TEST(Falls, LeavingTheTerrainIsAFallAndAReset) {
  for (const char* vehicle : {"bicycle", "motocross"}) {
    const test::Run r =
        test::run_text(std::string("track = \"flat:size_m=40\"\nvehicle = \"") + vehicle +
                       "\"\nduration_s = 8.0\n[start]\nx = 14.0\ny = 0.0\n"
                       "heading_deg = 0.0\nspeed_mps = 6.0\n");
    std::vector<std::string> types;
    for (const Event& e : r.summary.events) types.push_back(e.type);
    // The front wheel going over the edge first pitches the bike over (over the bars); beyond
    // the edge in any case the fall is called (left_terrain).
    const auto at = std::find(types.begin(), types.end(), "fall_start");
    ASSERT_NE(at, types.end()) << vehicle;
    ASSERT_NE(at, types.begin());
    EXPECT_TRUE(*(at - 1) == "left_terrain" || *(at - 1) == "over_the_bars") << *(at - 1);
    EXPECT_NE(std::find(at, types.end(), "reset"), types.end()) << vehicle;
    const auto z = r.telemetry.column("z");
    EXPECT_GT(*std::min_element(z.begin(), z.end()), -50.0) << vehicle;
  }
}

TEST(Falls, CanResetAtTheLastCheckpointPassed) {
  test::TempDir dir;
  Track track = resolve_track("ledge:distance_m=20,drop_m=0.8,size_m=100", ".", "t", "track");
  track.name = "ledge_with_checkpoint";
  track.checkpoints.push_back({10.0, 0.0, 0.0});
  save_track_folder(track, dir / "ledge");
  const Outcome o =
      ride("bicycle", (dir / "ledge").string(), 5.0, 8.0, "", "[falls]\nreset = \"checkpoint\"\n");
  const Event* reset = o.first("reset");
  ASSERT_NE(reset, nullptr);
  EXPECT_NEAR(reset->position.x, 10.0, 0.05);
}

TEST(Falls, EventsCarryTimeTypeSpeedAndPositionInTheCsvToo) {
  const Outcome o = ride("bicycle", wall(90.0), 5.0, 2.0);
  const Event* e = o.first("over_the_bars");
  ASSERT_NE(e, nullptr);
  EXPECT_GT(e->speed_mps, 4.0);
  EXPECT_GT(e->position.x, 2.0);
  bool in_csv = false;
  for (const auto& row : o.run.telemetry.rows())
    in_csv = in_csv || row.events.find("over_the_bars") != std::string::npos;
  EXPECT_TRUE(in_csv);
  for (const char* c : {"bank_deg", "mu", "vmin_mps", "vmax_mps", "lean_danger"})
    EXPECT_NO_THROW(o.run.telemetry.index(c)) << c;
}

}  // namespace
}  // namespace singletrack

namespace singletrack {
namespace {

// Determinism: the same scenario, with probes, a crash, a fall and a reset, gives the same bits.
TEST(Determinism, ACrashingRunRepeatsBitForBit) {
  const std::string s =
      "track = \"wall:distance_m=4,height_m=1,angle_deg=60,size_m=200\"\nvehicle = \"bicycle\"\n"
      "duration_s = 5.0\noutput_hz = 50\n[start]\nspeed_mps = 5.0\n[[input]]\nt = 0.0\nthrottle = "
      "0.5\n"
      "[[input]]\nt = 0.2\nlean_deg = 5.0\n";
  const test::Run a = test::run_text(s), b = test::run_text(s);
  ASSERT_EQ(a.telemetry.rows().size(), b.telemetry.rows().size());
  bool crashed = false;
  for (const Event& e : a.summary.events) crashed = crashed || e.type == "fall_start";
  EXPECT_TRUE(crashed);
  for (std::size_t i = 0; i < a.telemetry.rows().size(); ++i) {
    ASSERT_EQ(a.telemetry.rows()[i].values, b.telemetry.rows()[i].values) << "row " << i;
    ASSERT_EQ(a.telemetry.rows()[i].events, b.telemetry.rows()[i].events) << "row " << i;
  }
}

}  // namespace
}  // namespace singletrack
