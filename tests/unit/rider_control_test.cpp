// What the rider does that no assist does for him (issue 19, item 8): he keeps the front wheel
// down under drive (the load-transfer cap), points the front along the travel while a wheel is
// in the air, starts from the lean he is at, and in the air moves his weight to meet the landing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "singletrack/angles.hpp"
#include "singletrack/autopilot.hpp"
#include "singletrack/content_tables.hpp"
#include "singletrack/track.hpp"
#include "test_support.hpp"
#include "vehicle/wheelie_guard.hpp"
#include "vehicle_fixture.hpp"

namespace singletrack {
namespace {

// content/autopilot.toml's parameters, riding at speed_mps.
AutopilotParams autopilot_params_at(double speed_mps) {
  toml::table overrides;
  overrides.insert("speed_mps", speed_mps);
  return load_autopilot_params(overrides, "test");
}

constexpr double kG = 9.81;

// A run at assist 0 with every step in the telemetry; `tables` gives [start], [[input]] ...
std::string scenario(const std::string& vehicle, const std::string& track, double duration,
                     const std::string& tables) {
  return "track = \"" + track + "\"\nvehicle = \"" + vehicle +
         "\"\nduration_s = " + std::to_string(duration) +
         "\nstep_hz = 240\noutput_hz = 240\n[assist]\nroll = 0.0\npitch = 0.0\n" + tables;
}

// --- The load-transfer cap (vehicle/wheelie_guard.hpp) --------------------------------------

TEST(WheelieCap, LeavesTheFrontItsShareOfTheStaticLoad) {
  const VehicleParams p = test::vehicle_params("bicycle");
  const double m = p.total_mass_kg(), l = p.com().x, h = p.com().z;
  const double ht = p.drive.thrust_point.z, keep = p.rider.front_keep_share;
  ASSERT_GT(keep, 0.0);
  // Level ground: F (h - h_t) / L taken off the front leaves it keep of m g l / L.
  const double cap = wheelie_drive_cap_n(p, 0.0, 0.0, kG);
  EXPECT_NEAR(cap, m * kG * (1.0 - keep) * l / (h - ht), 1e-9);
  const double L = p.steering.wheelbase_m;
  EXPECT_NEAR((m * kG * l - cap * (h - ht)) / L, keep * m * kG * l / L, 1e-6);
  // Uphill the weight moves back: less drive leaves the same front load.
  const double slope = 5.0 * kRadPerDeg;
  EXPECT_NEAR(wheelie_drive_cap_n(p, slope, 0.0, kG),
              m * kG * (l * std::cos(slope) - h * std::sin(slope) - keep * l) / (h - ht), 1e-9);
  EXPECT_LT(wheelie_drive_cap_n(p, slope, 0.0, kG), cap);
  // So steep that the front is lighter than the share with no drive at all: none.
  EXPECT_EQ(wheelie_drive_cap_n(p, 40.0 * kRadPerDeg, 0.0, kG), 0.0);
}

TEST(WheelieCap, LeaningBackLiftsItAndAZeroShareSetsNone) {
  VehicleParams p = test::vehicle_params("bicycle");
  const double cap = wheelie_drive_cap_n(p, 0.0, 0.0, kG);
  EXPECT_DOUBLE_EQ(wheelie_drive_cap_n(p, 0.0, 0.5, kG), cap);  // forward: as upright
  EXPECT_NEAR(wheelie_drive_cap_n(p, 0.0, -0.5, kG), 2.0 * cap, 1e-9);
  EXPECT_TRUE(std::isinf(wheelie_drive_cap_n(p, 0.0, -1.0, kG)));
  p.rider.front_keep_share = 0.0;
  EXPECT_TRUE(std::isinf(wheelie_drive_cap_n(p, 0.0, 0.0, kG)));
}

// A fresh rider's sprint from a standstill in gear 1, assist off: 800 W at walking pace is more
// than the balance point takes (the front would lift), but he keeps the front on the ground and
// the thrust within the cap. With the share 0 the same start lifts the front.
TEST(WheelieCap, ASprintStartKeepsTheFrontDown) {
  const VehicleParams p = test::vehicle_params("bicycle");
  const double cap = wheelie_drive_cap_n(p, 0.0, 0.0, kG);
  const std::string tables = "[start]\nx = -50.0\n[[input]]\nt = 0.0\nthrottle = 1.0\ngear = 1\n";
  const test::Run kept = test::run_text(scenario("bicycle", "flat", 4.0, tables));
  const auto front = kept.telemetry.column("front_contact");
  const auto thrust = kept.telemetry.column("thrust_n");
  const auto t = kept.telemetry.column("t");
  double most = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] > 0.2) {
      EXPECT_EQ(front[i], 1.0) << "the front lifted at t = " << t[i];
    }
    most = std::max(most, thrust[i]);
  }
  EXPECT_LE(most, cap * (1.0 + 1e-6));
  EXPECT_GT(most, 0.9 * cap) << "the cap was what held the drive";

  const test::Run lifted = test::run_text(
      scenario("bicycle", "flat", 4.0, "[params]\n\"rider.front_keep_share\" = 0.0\n" + tables));
  const auto free_front = lifted.telemetry.column("front_contact");
  double lowest = 1.0;
  for (std::size_t i = 0; i < free_front.size(); ++i)
    if (lifted.telemetry.column("t")[i] > 0.2) lowest = std::min(lowest, free_front[i]);
  EXPECT_EQ(lowest, 0.0) << "without the rider holding it the same start lifts the front";
}

// --- The bars with a wheel in the air -------------------------------------------------------

// The bar target of a wheel in the air for the row after `row`: the frame's yaw to the path of
// the centre of mass as that row stood (Ay of eq. 3), at most max_deg each way.
double path_bar_target_deg(const test::Run& run, std::size_t row, double max_deg) {
  const double heading = run.telemetry.column("heading_deg")[row] * kRadPerDeg;
  const double vx = run.telemetry.column("com_vx")[row], vy = run.telemetry.column("com_vy")[row];
  const double yaw_to_path = std::remainder(heading - std::atan2(vy, vx), 2 * std::numbers::pi);
  return std::clamp(yaw_to_path / kRadPerDeg, -max_deg, max_deg);
}

// Off a 40 cm ledge at 8 m/s, leaning a little: while either wheel is off the ground the
// rider does not answer the lean (eq. 3 sets the bars only with both wheels down) but points
// the front the way the bike is going -- the bar target is the frame's yaw to the path of the
// centre of mass, Ay of eq. 3, as it stood when the step began -- at most air_bar_max_deg.
TEST(BarsInTheAir, PointTheFrontAlongTheTravelWhileAWheelIsOffTheGround) {
  for (const double max_deg : {6.0, 0.5}) {
    const std::string tables = "[params]\n\"rider.air_bar_max_deg\" = " + std::to_string(max_deg) +
                               "\n[start]\nspeed_mps = 8.0\n[[input]]\nt = 0.0\npower_w = "
                               "150.0\nlean_deg = 3.0\n";
    const test::Run run = test::run_text(
        scenario("bicycle", "ledge:distance_m=20,drop_m=0.4,size_m=200", 4.0, tables));
    const auto front = run.telemetry.column("front_contact");
    const auto rear = run.telemetry.column("rear_contact");
    const auto target = run.telemetry.column("rider_steer_target_deg");
    const auto t = run.telemetry.column("t");
    std::size_t airborne = 0, down = 0;
    double turned = 0;
    for (std::size_t i = 1; i < t.size(); ++i) {
      // The target of row i was set from the contacts and the motion of the step before it.
      const bool both = front[i - 1] == 1.0 && rear[i - 1] == 1.0;
      if (!both) {
        ++airborne;
        EXPECT_NEAR(target[i], path_bar_target_deg(run, i - 1, max_deg), 0.01)
            << "at t = " << t[i] << ", bars " << max_deg;
        turned = std::max(turned, std::fabs(target[i]));
      } else if (target[i] != 0.0) {
        ++down;
      }
    }
    EXPECT_GT(airborne, 10u) << "the ledge threw no wheel into the air";
    EXPECT_GT(down, 10u) << "eq. 3 never set the bars on the ground";
    // The bike yaws to its path by up to some 3 deg in this flight: the bars follow it (held
    // straight they stayed at 0), as far as the limit lets them.
    EXPECT_GT(turned, std::min(max_deg, 1.0) - 1e-6);
    EXPECT_LE(turned, max_deg + 1e-6);
  }
}

// Coasting over whoops, leant 3 deg, the rear's ray can still reach the ground while its damper,
// extending, leaves it no load, the front alone carrying the bike off a whoop's back. The rear is
// not down there: eq. 3 (whose Ay reads a rear that slides, not a bike pivoting about its front)
// leaves the bars to the path's angle, as in the air. Answered by eq. 3, the bars went to 28 deg.
TEST(BarsInTheAir, ARearThatTouchesWithoutLoadIsOffTheGround) {
  const test::Run run = test::run_text(
      "track = \"whoops:distance_m=20,count=8,spacing_m=3,height_m=0.45,size_m=200\"\n"
      "vehicle = \"motocross\"\nduration_s = 6.0\nstep_hz = 240\noutput_hz = 240\n"
      "[assist]\nroll = 0.0\npitch = 0.0\n[start]\nspeed_mps = 8.0\n"
      "[[input]]\nt = 0.0\nthrottle = 0.0\nlean_deg = 3.0\n");
  const double max_deg = test::vehicle_params("motocross").rider.air_bar_max_deg;
  const auto front = run.telemetry.column("front_contact");
  const auto rear = run.telemetry.column("rear_contact");
  const auto rear_load = run.telemetry.column("rear_load_n");
  const auto target = run.telemetry.column("rider_steer_target_deg");
  const auto t = run.telemetry.column("t");
  std::size_t touching_unloaded = 0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    if (!(front[i - 1] == 1.0 && rear[i - 1] == 1.0 && rear_load[i - 1] == 0.0)) continue;
    ++touching_unloaded;
    EXPECT_NEAR(target[i], path_bar_target_deg(run, i - 1, max_deg), 0.01) << "at t = " << t[i];
  }
  EXPECT_GT(touching_unloaded, 5u) << "the whoops never left the rear touching without load";
  for (const Event& e : run.summary.events) EXPECT_NE(e.type, "fall_start") << "at " << e.t;
}

// Off the same ledge, leant 3 deg: once a wheel has been off the ground longer than
// rider.air_feel_s he rides it as in the air -- his lean target stands on the bike's roll (as
// the step began) until both wheels are down, and the lean filter carries it back to his input
// from there. Before that, with a feel longer than any flight, or with a roll assist holding
// the lean to his target, the target is the lean filter's of his input alone.
TEST(LeanTargetInTheAir, FollowsTheBikesRollOnceAWheelIsOffLongerThanHeFeels) {
  const auto ride = [](double assist, double feel) {
    return test::run_text(
        "track = \"ledge:distance_m=20,drop_m=0.4,size_m=200\"\nvehicle = \"bicycle\"\n"
        "duration_s = 4.0\nstep_hz = 240\noutput_hz = 240\n[assist]\nroll = " +
        std::to_string(assist) +
        "\npitch = 0.0\n[params]\n\"rider.air_feel_s\" = " + std::to_string(feel) +
        "\n[start]\nspeed_mps = 8.0\n[[input]]\nt = 0.0\npower_w = 150.0\nlean_deg = 3.0\n");
  };
  const double feel = test::vehicle_params("bicycle").rider.air_feel_s;
  const auto input_only = ride(0.0, 1.0).telemetry.column("lean_target_deg");
  const auto assisted = ride(1.0, feel).telemetry.column("lean_target_deg");
  ASSERT_EQ(assisted.size(), input_only.size());
  for (std::size_t i = 0; i < assisted.size(); ++i)
    ASSERT_EQ(assisted[i], input_only[i]) << "row " << i << ": the assist holds his own target";

  const test::Run run = ride(0.0, feel);
  const auto front = run.telemetry.column("front_contact");
  const auto rear = run.telemetry.column("rear_contact");
  const auto target = run.telemetry.column("lean_target_deg");
  const auto roll = run.telemetry.column("roll_deg");
  const auto t = run.telemetry.column("t");
  const double dt = t[2] - t[1];
  double up = 0, longest = 0, farthest = 0;
  std::size_t followed = 0, before = 0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    // Row i's target was set from the contacts and the roll of the step before it.
    up = front[i - 1] == 1.0 && rear[i - 1] == 1.0 ? 0.0 : up + dt;
    longest = std::max(longest, up);
    if (up > feel + 0.5 * dt) {
      ++followed;
      // One step of the filter from rest on the roll moves it by at most max_accel dt^2.
      EXPECT_NEAR(target[i], roll[i - 1], 0.01) << "at t = " << t[i];
      farthest = std::max(farthest, std::fabs(roll[i - 1] - input_only[i]));
    } else if (followed == 0 && up < feel - 0.5 * dt) {  // (a step at the feel itself: either)
      ++before;
      EXPECT_EQ(target[i], input_only[i]) << "before the first flight he feels, t = " << t[i];
    }
  }
  EXPECT_LT(longest, 1.0) << "a flight as long as the reference's feel";
  EXPECT_GT(followed, 10u) << "the ledge threw no wheel into the air for long";
  EXPECT_GT(before, 100u);
  EXPECT_GT(farthest, 0.5) << "the bike's roll in the air is not his target";
}

// --- The start -----------------------------------------------------------------------------

// Started leant at 20 deg with the input at 20 deg, the rider's target is 20 deg from the first
// step: he does not first stand the bike up.
TEST(LeanTarget, StartsFromTheStartsLean) {
  const std::string tables =
      "[start]\nspeed_mps = 8.0\nroll_deg = 20.0\n[[input]]\nt = 0.0\npower_w = 150.0\nlean_deg = "
      "20.0\n";
  const test::Run run = test::run_text(scenario("bicycle", "flat", 0.5, tables));
  const auto target = run.telemetry.column("lean_target_deg");
  for (std::size_t i = 1; i < target.size(); ++i) EXPECT_NEAR(target[i], 20.0, 1e-9);
}

// --- The autopilot in the air ---------------------------------------------------------------

// Flying: a nose above the ground ahead (or rising) moves him forward, one below it (or
// falling) back, in proportion to the error over the band, at most all the way.
// With the pitch assist on he leans the assist's way (forward for a high nose: the assist turns
// the bike towards the pitch his lean asks); with it off, the way his weight's own motion turns
// the bike (forward for a low nose:
// RiderMount.InTheAirHisWeightForwardTurnsTheBikeNoseUpAndBackNoseDown).
TEST(AutopilotInTheAir, MovesHisWeightToMeetTheLanding) {
  const AutopilotParams p = autopilot_params_at(10.0);
  const Track track = resolve_track("velodrome", ".", "test", "track");
  const double band = p.air_pitch_band_deg * kRadPerDeg;
  for (const double assist : {1.0, 0.5, 0.0}) {
    const double way = assist > 0 ? 1.0 : -1.0;
    const auto lean = [&](double pitch, double rate, bool on_ground) {
      Autopilot pilot(track, p, TyreGrip{}, kG);
      BodyState s;
      s.position = track.centerline.front();
      s.velocity = {10.0, 0.0, 0.0};
      s.ground_contact = on_ground;
      s.pitch_rad = pitch;
      s.pitch_rate_rad_s = rate;
      s.pitch_assist = assist;
      return pilot.control(s, {}, 1.0 / 240).rider_lean;
    };
    const double level = lean(0.0, 0.0, false);  // against the line's own slope there
    EXPECT_NEAR(lean(0.3 * band, 0.0, false) - level, way * 0.3, 1e-9) << assist;
    EXPECT_NEAR(lean(-0.2 * band, 0.0, false) - level, way * -0.2, 1e-9) << assist;
    EXPECT_NEAR(lean(0.0, -0.25 * band / p.air_pitch_lead_s, false) - level, way * -0.25, 1e-9)
        << "a falling nose is met early";
    EXPECT_DOUBLE_EQ(lean(5.0 * band, 0.0, false), way);
    EXPECT_DOUBLE_EQ(lean(-5.0 * band, 0.0, false), -way);
    EXPECT_DOUBLE_EQ(lean(0.3 * band, 0.0, true), 0.0) << "on the ground he sits where he sits";
  }
}

// --- The autopilot's throttle and the rear tyre -----------------------------------------------

BodyState on_the_velodrome_line(const Track& track, double speed) {
  BodyState s;
  s.position = track.centerline.front();
  s.velocity = {speed, 0.0, 0.0};
  s.ground_contact = true;
  s.mu = 0.8;
  return s;
}

// Past the share of the rear's peak grip he drives at, the throttle cap falls at 1 /
// traction_release_s; once it grips again it rises at 1 / traction_recover_s.
TEST(AutopilotTraction, RollsTheThrottleOffWhileTheRearSpinsAndBackOnOnceItGrips) {
  const AutopilotParams p = autopilot_params_at(20.0);
  const Track track = resolve_track("velodrome", ".", "test", "track");
  Autopilot pilot(track, p, TyreGrip{}, kG);
  BodyState s = on_the_velodrome_line(track, 5.0);
  const double dt = 1.0 / 240;
  ASSERT_DOUBLE_EQ(pilot.control(s, {}, dt).throttle, 1.0) << "far under the plan: full";
  s.drive_grip_used = p.traction_peak_share + 0.1;
  const int spinning = 12;
  double throttle = 1.0;
  for (int i = 0; i < spinning; ++i) throttle = pilot.control(s, {}, dt).throttle;
  EXPECT_NEAR(throttle, 1.0 - spinning * dt / p.traction_release_s, 1e-9);
  s.drive_grip_used = p.traction_peak_share - 0.1;
  const double after = pilot.control(s, {}, dt).throttle;
  EXPECT_NEAR(after, throttle + dt / p.traction_recover_s, 1e-9);
}

// Over the plan he closes the throttle -- on the ground at the grip's limit in a lean no further
// than the engine's neutral throttle (its braking would go through the rear tyre the turn needs),
// in between by the brakes' friction circle, upright all the way.
TEST(AutopilotTraction, InALeanAtTheLimitHeShutsTheThrottleNoFurtherThanNeutral) {
  const AutopilotParams p = autopilot_params_at(5.0);
  const Track track = resolve_track("velodrome", ".", "test", "track");
  RiderEffort engine;
  engine.neutral_throttle = 0.12;
  const auto throttle = [&](double roll, bool on_ground) {
    Autopilot pilot(track, p, TyreGrip{}, kG);
    BodyState s = on_the_velodrome_line(track, 15.0);
    s.roll_rad = roll;
    s.ground_contact = on_ground;
    s.rear_rim_speed_mps = 15.0;  // the rear turning at the ground's speed
    return pilot.control(s, engine, 1.0 / 240).throttle;
  };
  EXPECT_DOUBLE_EQ(throttle(0.0, true), 0.0);
  const double at_limit = std::atan(0.8);  // tan(lean) = mu: the lean danger 1
  EXPECT_NEAR(throttle(at_limit, true), engine.neutral_throttle, 1e-9);
  const double half = std::atan(0.4);
  EXPECT_NEAR(throttle(half, true), engine.neutral_throttle * (1.0 - std::sqrt(0.75)), 1e-9);
  // In the air the lean is judged on the friction the line's surface will give at the landing.
  EXPECT_NEAR(throttle(at_limit, false), engine.neutral_throttle, 1e-9);
}

// --- The autopilot's position -----------------------------------------------------------------

// He crouches from crouch_speed_mps up, getting down over crouch_band_mps below it, sits up
// slower, and sits up whenever he brakes.
TEST(AutopilotPosition, CrouchesAtSpeedAndSitsUpSlowerOrToBrake) {
  const Track track = resolve_track("velodrome", ".", "test", "track");
  const AutopilotParams p = autopilot_params_at(30.0);
  const auto crouch = [&](const AutopilotParams& params, double speed) {
    Autopilot pilot(track, params, TyreGrip{}, kG);
    return pilot.control(on_the_velodrome_line(track, speed), {}, 1.0 / 240).crouch;
  };
  EXPECT_EQ(crouch(p, p.crouch_speed_mps + 0.5), 1.0);
  EXPECT_NEAR(crouch(p, p.crouch_speed_mps - 0.25 * p.crouch_band_mps), 0.75, 1e-9);
  EXPECT_EQ(crouch(p, p.crouch_speed_mps - 1.5 * p.crouch_band_mps), 0.0);
  toml::table slow;
  slow.insert("speed_mps", 2.0);  // far over the plan: he brakes
  const AutopilotParams braking = load_autopilot_params(slow, "test");
  Autopilot pilot(track, braking, TyreGrip{}, kG);
  const Controls c =
      pilot.control(on_the_velodrome_line(track, braking.crouch_speed_mps + 5.0), {}, 1.0 / 240);
  ASSERT_GT(c.brake_front, 0.0);
  EXPECT_EQ(c.crouch, 0.0);
  // Braking on the rear alone (the front brake eased off while its tyre slides) he sits up too.
  BodyState sliding = on_the_velodrome_line(track, braking.crouch_speed_mps + 5.0);
  sliding.front_grip_used = braking.traction_peak_share + 0.1;
  Controls rear_only;
  for (int i = 0; i < 480; ++i) rear_only = pilot.control(sliding, {}, 1.0 / 240);
  ASSERT_EQ(rear_only.brake_front, 0.0);
  ASSERT_GT(rear_only.brake_rear, 0.0);
  EXPECT_EQ(rear_only.crouch, 0.0);
}

// --- The autopilot and the ground ahead --------------------------------------------------------

// Placed on the line at point i, riding along it at `speed` on the ground the line has there.
BodyState on_the_line(const RidingLine& line, std::size_t i, double speed) {
  const RidingLine::Point& pt = line.points()[i];
  BodyState s;
  s.position = pt.at;
  s.velocity = {speed * std::cos(pt.heading_rad), speed * std::sin(pt.heading_rad), 0.0};
  s.heading_rad = pt.heading_rad;
  s.ground_contact = true;
  s.mu = pt.mu;
  s.ground_roll_rad = pt.ground_roll_rad;
  return s;
}

// The lean the autopilot's limit leaves from line point i at speed v: every point's cross slope
// +- atan(lean_grip_use mu_side) from i over the next lean_lookahead_s of travel, within
// max_lean_deg (mu_side the tyres' side axis per newton, the lateral ratio times the surface's mu).
std::pair<double, double> lean_room(const RidingLine& line, const AutopilotParams& p, std::size_t i,
                                    double v, double lateral_friction_ratio = 1.0) {
  const auto& pts = line.points();
  double lo = -p.max_lean_deg * kRadPerDeg, hi = p.max_lean_deg * kRadPerDeg;
  for (std::size_t k = i;; k = line.next(k)) {
    const double room = std::atan(p.lean_grip_use * lateral_friction_ratio * pts[k].mu);
    lo = std::max(lo, pts[k].ground_roll_rad - room);
    hi = std::min(hi, pts[k].ground_roll_rad + room);
    if (k == line.ahead(i, v * p.lean_lookahead_s)) break;
  }
  return {lo, hi};
}

// A lean takes time to change: at a berm's end he already leans no more than the flat ground
// just past it holds (lean_lookahead_s), where with no look ahead he leant for the berm.
TEST(AutopilotGroundAhead, AtABermsEndHeLeansForTheGroundPastIt) {
  const Track track = resolve_track("offroad", ".", "test", "track");
  const AutopilotParams p = autopilot_params_at(7.0);
  const double speed = 7.0;
  const RidingLine line(track, p, TyreGrip{}, kG);
  // Where the berm ends: steep ground here, flat within the look ahead; the sharpest such point
  // (where the turn asks for the most lean).
  std::size_t end = line.points().size();
  for (std::size_t i = 0; i < line.points().size(); ++i) {
    const std::size_t ahead = line.ahead(i, speed * p.lean_lookahead_s);
    if (std::fabs(line.points()[i].ground_roll_rad) > 15 * kRadPerDeg &&
        std::fabs(line.points()[ahead].ground_roll_rad) < 5 * kRadPerDeg &&
        (end == line.points().size() ||
         std::fabs(line.points()[i].curvature) > std::fabs(line.points()[end].curvature)))
      end = i;
  }
  ASSERT_LT(end, line.points().size()) << "the offroad track has a berm";
  // Heading across the line towards the berm's outside, so that he is asked for a hard lean
  // into it (the line's turn back, 2 zeta psi / D).
  BodyState s = on_the_line(line, end, speed);
  const double course =
      line.points()[end].heading_rad + std::copysign(0.5, line.points()[end].ground_roll_rad);
  s.velocity = {speed * std::cos(course), speed * std::sin(course), 0.0};
  const auto lean = [&](double lookahead_s) {
    AutopilotParams q = p;
    q.lean_lookahead_s = lookahead_s;
    Autopilot pilot(track, q, TyreGrip{}, kG);
    return pilot.control(s, {}, 1.0 / 240).lean_deg * kRadPerDeg;
  };
  // What the ground from here to the look ahead's end holds.
  const auto [lo, hi] = lean_room(line, p, end, speed);
  ASSERT_LE(lo, hi);
  const double berm = lean(0.0), looking = lean(p.lean_lookahead_s);
  EXPECT_TRUE(berm < lo - 2 * kRadPerDeg || berm > hi + 2 * kRadPerDeg)
      << "no look ahead: the berm's lean, " << berm / kRadPerDeg << " deg";
  EXPECT_GE(looking, lo - 1e-9);
  EXPECT_LE(looking, hi + 1e-9);
}

// The lean's limit reads the tyres' side grip: a tyre whose friction ellipse is half as wide
// across as along leaves him the lean atan(lean_grip_use mu / 2) from the ground's normal, where
// the surface's whole mu would let him lean further.
TEST(AutopilotGroundAhead, HeLeansNoFurtherThanTheTyresSideGripHolds) {
  const Track track = resolve_track("offroad", ".", "test", "track");
  const double speed = 10.0;
  const AutopilotParams p = autopilot_params_at(speed);
  const RidingLine line(track, p, TyreGrip{}, kG);
  int checked = 0;
  for (std::size_t i = 0; i < line.points().size(); i += 25) {
    const RidingLine::Point& pt = line.points()[i];
    if (pt.jump_approach || pt.jump_flight) continue;
    // Heading 0.5 rad off the line: the turn back asks for a hard lean either way.
    for (const double off : {-0.5, 0.5}) {
      BodyState s = on_the_line(line, i, speed);
      const double course = pt.heading_rad + off;
      s.velocity = {speed * std::cos(course), speed * std::sin(course), 0.0};
      const auto lean = [&](const TyreGrip& tyres) {
        Autopilot pilot(track, p, tyres, kG);
        return pilot.control(s, {}, 1.0 / 240).lean_deg * kRadPerDeg;
      };
      const auto [lo, hi] = lean_room(line, p, i, speed, 0.5);
      if (lo > hi) continue;  // the ground ahead leaves no room: he takes the room here
      const double narrow = lean(TyreGrip{0.5, 0.0}), wide = lean(TyreGrip{});
      EXPECT_GE(narrow, lo - 1e-9) << "at " << i;
      EXPECT_LE(narrow, hi + 1e-9) << "at " << i;
      if (wide < lo - 1e-3 || wide > hi + 1e-3) ++checked;
    }
  }
  EXPECT_GT(checked, 10) << "where the whole mu would lean him further";
}

// On a jump's approach he steers back towards the line, leaning at most jump_approach_lean_deg
// from square to the ground (a lean's rate at the lip carries through the flight); in the
// flight he holds the bike square.
TEST(AutopilotGroundAhead, OnAJumpsApproachHeSteersForTheLineWithinTheBand) {
  const Track track = resolve_track("offroad", ".", "test", "track");
  const AutopilotParams p = autopilot_params_at(7.0);
  const RidingLine line(track, p, TyreGrip{}, kG);
  std::size_t approach = line.points().size();
  for (std::size_t i = 0; i < line.points().size(); ++i)
    if (line.points()[i].jump_approach && !line.points()[i].jump_flight) {
      approach = i;
      break;
    }
  ASSERT_LT(approach, line.points().size());
  const RidingLine::Point& pt = line.points()[approach];
  const double band = p.jump_approach_lean_deg * kRadPerDeg;
  for (const double side : {-3.0, 3.0}) {  // m off the line, + = left of it
    Autopilot pilot(track, p, TyreGrip{}, kG);
    BodyState s = on_the_line(line, approach, 10.0);
    s.position.x += -std::sin(pt.heading_rad) * side;
    s.position.y += std::cos(pt.heading_rad) * side;
    const double lean = pilot.control(s, {}, 1.0 / 240).lean_deg * kRadPerDeg;
    EXPECT_LE(std::fabs(lean - pt.ground_roll_rad), band + 1e-9) << side;
    // Left of the line he leans right (+) to come back, and the other way.
    EXPECT_GT((lean - pt.ground_roll_rad) * side, 0.0) << side;
  }
}

// For the last jump_square_s of travel before the lip he holds the bike square to the ground,
// however far off the line he is; just before that, the band's correction.
TEST(AutopilotGroundAhead, ForTheLastMomentsBeforeALipHeHoldsItSquare) {
  const Track track = resolve_track("offroad", ".", "test", "track");
  const AutopilotParams p = autopilot_params_at(7.0);
  ASSERT_GT(p.jump_square_s, 0.0);
  const RidingLine line(track, p, TyreGrip{}, kG);
  const auto& pts = line.points();
  std::size_t lip = pts.size();
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (pts[i].jump_approach && pts[line.next(i)].jump_flight) {
      lip = i;
      break;
    }
  ASSERT_LT(lip, pts.size());
  constexpr double kSpeed = 10.0;
  // The line point a given distance before the lip.
  const auto before_lip = [&](double metres) {
    std::size_t i = lip;
    double d = 0;
    while (d < metres) {
      std::size_t b = i == 0 ? pts.size() - 1 : i - 1;
      d += std::hypot(pts[i].at.x - pts[b].at.x, pts[i].at.y - pts[b].at.y);
      i = b;
    }
    return i;
  };
  const double square_m = kSpeed * p.jump_square_s;
  for (const auto& [metres, square] :
       {std::pair{0.5 * square_m, true}, std::pair{0.9 * square_m, true},
        std::pair{square_m + 3.0, false}}) {
    const std::size_t at = before_lip(metres);
    ASSERT_TRUE(pts[at].jump_approach);
    const RidingLine::Point& pt = pts[at];
    for (const double side : {-3.0, 3.0}) {  // m off the line, + = left of it
      SCOPED_TRACE(std::to_string(metres) + " m before the lip, " + std::to_string(side) +
                   " m off the line");
      Autopilot pilot(track, p, TyreGrip{}, kG);
      BodyState s = on_the_line(line, at, kSpeed);
      s.position.x += -std::sin(pt.heading_rad) * side;
      s.position.y += std::cos(pt.heading_rad) * side;
      const double lean = pilot.control(s, {}, 1.0 / 240).lean_deg * kRadPerDeg;
      if (square)
        EXPECT_NEAR(lean, s.ground_roll_rad, 1e-12);
      else
        EXPECT_GT((lean - s.ground_roll_rad) * side, 0.0) << "he steers back for the line";
    }
  }
}

// The speed he may carry through the turn he is asked for now, v^2 kappa <= g tan(room), reads
// the curvature here (and the return onto the line) against the ground here. On the flat before
// the offroad track's berm, the berm's curvature in the preview does not brake him below the
// plan (which rides the berm on its bank); heading off the line there, the turn back does.
TEST(AutopilotGroundAhead, TheTurnAheadOnItsBankDoesNotBrakeHimOnTheFlatBeforeIt) {
  const Track track = resolve_track("offroad", ".", "test", "track");
  const AutopilotParams p = autopilot_params_at(12.0);
  const RidingLine line(track, p, TyreGrip{}, kG);
  const auto& pts = line.points();
  // A point on level ground with a berm's bank and sharper curvature in the preview, which the
  // room on the turn's side here could not turn at the plan's speed, though the curvature here
  // can be.
  std::size_t at = pts.size();
  for (std::size_t i = 0; i < pts.size() && at == pts.size(); ++i) {
    const double v = pts[i].planned_speed_mps;
    if (pts[i].jump_approach || v < 8.0 || std::fabs(pts[i].ground_roll_rad) > 3 * kRadPerDeg)
      continue;
    double kappa_sum = pts[i].curvature, n = 1, bank = 0;
    for (std::size_t k = i; k != line.ahead(i, v * p.preview_s);) {
      k = line.next(k);
      kappa_sum += pts[k].curvature, ++n;
      bank = std::max(bank, std::fabs(pts[k].ground_roll_rad));
    }
    const auto [lo, hi] = lean_room(line, p, i, v);
    const double room = std::fabs(kappa_sum > 0 ? lo : hi);
    const double preview_turnable = std::sqrt(kG * std::tan(room) / std::fabs(kappa_sum / n));
    const double here_turnable = std::sqrt(kG * std::tan(room) / std::fabs(pts[i].curvature));
    if (bank > 15 * kRadPerDeg && preview_turnable < 0.8 * v && here_turnable > v) at = i;
  }
  ASSERT_LT(at, pts.size()) << "the offroad track has a berm after level ground";
  const double v = pts[at].planned_speed_mps;
  const RidingLine::Point& preview = pts[line.ahead(at, 0.5 * v * p.preview_s)];
  {
    Autopilot pilot(track, p, TyreGrip{}, kG);
    pilot.control(on_the_line(line, at, v), {}, 1.0 / 240);
    EXPECT_DOUBLE_EQ(pilot.target_speed_mps(), preview.planned_speed_mps)
        << "on the line before the berm he rides the plan";
  }
  // Heading 0.3 rad across the line towards the outside of the turn: the return, 2 zeta psi / D,
  // is a turn he must make now, on this ground.
  const double psi = std::copysign(0.3, pts[at].curvature);
  BodyState s = on_the_line(line, at, v);
  const double course = pts[at].heading_rad - psi;
  s.velocity = {v * std::cos(course), v * std::sin(course), 0.0};
  Autopilot pilot(track, p, TyreGrip{}, kG);
  pilot.control(s, {}, 1.0 / 240);
  const double settle_m = std::max(p.settle_min_m, v * p.settle_time_s);
  const double kappa_now = pts[at].curvature + 2.0 * p.damping * psi / settle_m;
  const auto [lo, hi] = lean_room(line, p, at, v);
  const double room = std::fabs(kappa_now > 0 ? lo : hi);
  const double turnable = std::sqrt(kG * std::tan(room) / std::fabs(kappa_now));
  ASSERT_LT(turnable, preview.planned_speed_mps);
  EXPECT_NEAR(pilot.target_speed_mps(), std::max(turnable, p.steer_min_speed_mps), 1e-9);
}

// In the air the brakes and a closed throttle would only stop the wheels: he lets the brakes go
// and holds at least the throttle at which the engine neither drives nor brakes.
TEST(AutopilotInTheAir, NoBrakesAndTheWheelsKeepTurning) {
  const AutopilotParams p = autopilot_params_at(5.0);
  const Track track = resolve_track("velodrome", ".", "test", "track");
  RiderEffort engine;
  engine.neutral_throttle = 0.12;
  Autopilot on_ground(track, p, TyreGrip{}, kG), flying(track, p, TyreGrip{}, kG);
  BodyState s = on_the_velodrome_line(track, 12.0);  // far over the plan
  const Controls braking = on_ground.control(s, engine, 1.0 / 240);
  ASSERT_GT(braking.brake_front, 0.5);
  s.ground_contact = false;
  s.rear_rim_speed_mps = 12.0;  // the rear turning at the ground's speed
  const Controls air = flying.control(s, engine, 1.0 / 240);
  EXPECT_EQ(air.brake_front, 0.0);
  EXPECT_EQ(air.brake_rear, 0.0);
  EXPECT_DOUBLE_EQ(air.throttle, engine.neutral_throttle);
  // He holds the rear at the ground's speed: less throttle as it overspins, more as it lags.
  s.rear_rim_speed_mps = 12.0 * 1.05;
  EXPECT_NEAR(flying.control(s, engine, 1.0 / 240).throttle,
              engine.neutral_throttle - 0.05 * p.air_spin_gain, 1e-9);
  s.rear_rim_speed_mps = 12.0 * 0.95;
  EXPECT_NEAR(flying.control(s, engine, 1.0 / 240).throttle,
              engine.neutral_throttle + 0.05 * p.air_spin_gain, 1e-9);
  s.rear_rim_speed_mps = 12.0 * 5;  // spun up far: the throttle shut, the engine braking it
  EXPECT_DOUBLE_EQ(flying.control(s, engine, 1.0 / 240).throttle, 0.0);
  // Pedals (nothing brakes the wheel): he keeps them turning as the plan asks.
  RiderEffort pedals;
  Autopilot cyclist(track, p, TyreGrip{}, kG);
  s.rear_rim_speed_mps = 0.0;
  s.velocity = {4.0, 0.0, 0.0};  // under the plan: he pedals
  EXPECT_GT(cyclist.control(s, pedals, 1.0 / 240).throttle, 0.0);
}

// With only the front on the ground (the nose dropping off a whoop's back) the rear turns free
// as in the air: he holds it at the ground's speed and lets its brake go, while the front brake
// stays the plan's. Under the plan's throttle the free rear spun up to three times the ground's
// speed and landed spinning, its side grip spent on the spin.
TEST(AutopilotInTheAir, WithOnlyTheFrontDownHeHoldsTheRearAtTheGroundsSpeed) {
  const AutopilotParams p = autopilot_params_at(20.0);
  const Track track = resolve_track("velodrome", ".", "test", "track");
  RiderEffort engine;
  engine.neutral_throttle = 0.12;
  Autopilot both(track, p, TyreGrip{}, kG), front_only(track, p, TyreGrip{}, kG);
  BodyState s = on_the_velodrome_line(track, 12.0);  // under the plan: full throttle
  s.rear_rim_speed_mps = 12.0;
  ASSERT_DOUBLE_EQ(both.control(s, engine, 1.0 / 240).throttle, 1.0);
  s.drive_wheel_up = true;
  EXPECT_DOUBLE_EQ(front_only.control(s, engine, 1.0 / 240).throttle, engine.neutral_throttle);
  s.rear_rim_speed_mps = 12.0 * 1.05;
  EXPECT_NEAR(front_only.control(s, engine, 1.0 / 240).throttle,
              engine.neutral_throttle - 0.05 * p.air_spin_gain, 1e-9);
  s.rear_rim_speed_mps = 12.0 * 3;
  EXPECT_DOUBLE_EQ(front_only.control(s, engine, 1.0 / 240).throttle, 0.0);
  // Over the plan: the front brakes as on the ground, the free rear's brake is let go.
  const AutopilotParams slow = autopilot_params_at(5.0);
  Autopilot braking(track, slow, TyreGrip{}, kG);
  s.rear_rim_speed_mps = 12.0;
  const Controls c = braking.control(s, engine, 1.0 / 240);
  EXPECT_GT(c.brake_front, 0.5);
  EXPECT_EQ(c.brake_rear, 0.0);
  EXPECT_DOUBLE_EQ(c.throttle, engine.neutral_throttle);
}

// With the pitch assist off and an engine he turns the bike in the air with the rear wheel too:
// for a nose that will be low, throttle (the wheel's spin-up turns the bike back), for a high
// one the rear brake, in proportion to the error over air_pitch_band_deg, all the way past it --
// while the rim's speed is within air_wheel_spin_band of the ground's. With the assist on, the
// wheel is held at the ground's speed as before.
TEST(AutopilotInTheAir, WithThePitchAssistOffHeTurnsTheBikeWithTheRearWheel) {
  const AutopilotParams p = autopilot_params_at(5.0);
  ASSERT_GT(p.air_wheel_spin_band, 0.0);
  const Track track = resolve_track("velodrome", ".", "test", "track");
  RiderEffort engine;
  engine.neutral_throttle = 0.12;
  constexpr double kSpeed = 12.0;
  const auto in_air = [&](double pitch, double rim_ratio, double assist) {
    Autopilot pilot(track, p, TyreGrip{}, kG);
    BodyState s = on_the_velodrome_line(track, kSpeed);
    s.ground_contact = false;
    s.pitch_rad = pitch;
    s.pitch_assist = assist;
    s.rear_rim_speed_mps = kSpeed * rim_ratio;
    return pilot.control(s, engine, 1.0 / 240);
  };
  const double band = p.air_pitch_band_deg * kRadPerDeg;
  // Past the band: all the way.
  const Controls low = in_air(-2.0 * band, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(low.throttle, 1.0);
  EXPECT_EQ(low.brake_rear, 0.0);
  const Controls high = in_air(2.0 * band, 1.0, 0.0);
  EXPECT_DOUBLE_EQ(high.brake_rear, 1.0);
  EXPECT_EQ(high.throttle, 0.0);
  EXPECT_EQ(high.brake_front, 0.0);
  // Within it, in proportion (the velodrome's line is level: the landing ahead is at 0).
  EXPECT_NEAR(in_air(-0.5 * band, 1.0, 0.0).throttle, 0.5, 0.02);
  EXPECT_NEAR(in_air(0.5 * band, 1.0, 0.0).brake_rear, 0.5, 0.02);
  // Spun up or slowed to the band's edge, the rim is left there: the neutral rule only.
  const double edge = 1.0 + p.air_wheel_spin_band;
  EXPECT_DOUBLE_EQ(
      in_air(-2.0 * band, edge + 0.01, 0.0).throttle,
      std::clamp(engine.neutral_throttle - p.air_spin_gain * (edge + 0.01 - 1.0), 0.0, 1.0));
  EXPECT_EQ(in_air(2.0 * band, std::max(0.0, 1.0 - p.air_wheel_spin_band - 0.01), 0.0).brake_rear,
            0.0);
  // With the pitch assist on, the wheel is held at the ground's speed whatever the nose does.
  for (const double pitch : {-2.0 * band, 2.0 * band}) {
    const Controls assisted = in_air(pitch, 1.0, 1.0);
    EXPECT_DOUBLE_EQ(assisted.throttle, engine.neutral_throttle);
    EXPECT_EQ(assisted.brake_rear, 0.0);
  }
}

// The front's grip is what the bars balance the bike with: past traction_peak_share of its
// peak the cap on the front brake falls at 1 / traction_release_s, and rises again at
// 1 / traction_recover_s once it grips; the rear brake is left as it was.
TEST(AutopilotTraction, EasesTheFrontBrakeWhileTheFrontTyreSlides) {
  const AutopilotParams p = autopilot_params_at(5.0);
  const Track track = resolve_track("velodrome", ".", "test", "track");
  Autopilot pilot(track, p, TyreGrip{}, kG);
  BodyState s = on_the_velodrome_line(track, 15.0);
  const double dt = 1.0 / 240;
  ASSERT_DOUBLE_EQ(pilot.control(s, {}, dt).brake_front, 1.0) << "far over the plan: full";
  s.front_grip_used = p.traction_peak_share + 0.1;
  const int sliding = 12;
  Controls c;
  for (int i = 0; i < sliding; ++i) c = pilot.control(s, {}, dt);
  EXPECT_NEAR(c.brake_front, 1.0 - sliding * dt / p.traction_release_s, 1e-9);
  EXPECT_DOUBLE_EQ(c.brake_rear, 1.0);
  s.front_grip_used = p.traction_peak_share - 0.1;
  EXPECT_NEAR(pilot.control(s, {}, dt).brake_front, c.brake_front + dt / p.traction_recover_s,
              1e-9);
}

// The rear's feel the other way: past the share of its peak braking slip (engine braking or the
// rear brake locking it) he lets the rear brake off and opens the throttle towards the engine's
// neutral at 1 / traction_release_s, and closes them again at 1 / traction_recover_s.
TEST(AutopilotTraction, EasesTheEngineBrakingAndTheRearBrakeWhileTheRearLocks) {
  const AutopilotParams p = autopilot_params_at(5.0);
  const Track track = resolve_track("velodrome", ".", "test", "track");
  Autopilot pilot(track, p, TyreGrip{}, kG);
  BodyState s = on_the_velodrome_line(track, 15.0);
  RiderEffort effort;
  effort.neutral_throttle = 0.2;
  const double dt = 1.0 / 240;
  Controls c = pilot.control(s, effort, dt);
  ASSERT_DOUBLE_EQ(c.brake_rear, 1.0) << "far over the plan: full";
  ASSERT_DOUBLE_EQ(c.throttle, 0.0) << "upright, the throttle shut";
  s.drive_grip_used = -(p.traction_peak_share + 0.1);
  const int locking = 12;
  for (int i = 0; i < locking; ++i) c = pilot.control(s, effort, dt);
  const double eased = locking * dt / p.traction_release_s;
  EXPECT_NEAR(c.brake_rear, 1.0 - eased, 1e-9);
  EXPECT_NEAR(c.throttle, effort.neutral_throttle * eased, 1e-9);
  EXPECT_DOUBLE_EQ(c.brake_front, 1.0) << "the front's own feel decides the front";
  s.drive_grip_used = -(p.traction_peak_share - 0.1);
  c = pilot.control(s, effort, dt);
  EXPECT_NEAR(c.brake_rear, 1.0 - eased + dt / p.traction_recover_s, 1e-9);
  s.drive_grip_used = p.traction_peak_share + 0.1;  // spinning under drive: not this feel
  Autopilot fresh(track, p, TyreGrip{}, kG);
  for (int i = 0; i < locking; ++i) c = fresh.control(s, effort, dt);
  EXPECT_DOUBLE_EQ(c.brake_rear, 1.0);
}

}  // namespace
}  // namespace singletrack
