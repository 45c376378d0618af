// The chaos campaign, short: a few episodes of every kind per vehicle per track keep every rule
// (the long campaign is tools/chaos, docs/RELIABILITY.md).
#include "chaos.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"

namespace singletrack::chaos {
namespace {

// One vehicle's share of the campaign (two tests, so that ctest runs them side by side).
void random_inputs_break_no_rule(const char* vehicle, int min_falls) {
  const auto specs = campaign({"velodrome", "mountain_road", "offroad", "flat:size_m=300"},
                              {vehicle}, 10, 12.0, 7);
  int falls = 0;
  double deepest = 0, gain = 0;
  for (const EpisodeSpec& s : specs) {
    const EpisodeResult r = run_episode(s);
    for (const auto& v : r.violations)
      ADD_FAILURE() << s.track << " " << s.vehicle << " seed " << s.seed << ": " << v;
    falls += r.falls;
    deepest = std::max(deepest, r.deepest_below_terrain_m);
    gain = std::max(gain, r.largest_coasting_gain_j);
  }
  std::printf(
      "measured: %zu chaos episodes on the %s, %d falls, deepest %.1f cm under the terrain, "
      "largest coasting gain %.2f J\n",
      specs.size(), vehicle, falls, deepest * 100, gain);
  EXPECT_GT(falls, min_falls);  // the inputs are wild enough to crash
}

TEST(Chaos, RandomInputsDropsAndWallsBreakNoRuleOnTheBicycle) {
  random_inputs_break_no_rule("bicycle", 10);
}

TEST(Chaos, RandomInputsDropsAndWallsBreakNoRuleOnTheMotocross) {
  random_inputs_break_no_rule("motocross", 10);
}

// Coasting at walking pace with the lean held: the bars hold still and nothing gains energy
// beyond what the rider and the assist put in.
// Eq. 3's Ay read from the light frame's own velocity swung by tenths of a radian with one
// step's front tyre impulse there, and the bars chattered at half the step rate, pumping in
// up to 30 J (four chaos campaign episodes); it reads the bike's velocity now, frame and rider.
TEST(Chaos, CoastingAtWalkingPaceNeitherChattersNorGainsEnergy) {
  for (const char* vehicle : {"bicycle", "motocross"})
    for (const auto& [speed, lean] : {std::pair{1.5, 2.0}, {1.5, -5.0}, {2.0, 5.0}}) {
      Simulation sim(parse_scenario_text(
          std::string("track = \"flat:size_m=200\"\nvehicle = \"") + vehicle +
              "\"\nduration_s = 8.0\n[start]\nspeed_mps = " + std::to_string(speed) +
              "\n[[input]]\nt = 0.0\nlean_deg = " + std::to_string(lean) + "\n",
          "chaos"));
      double steer_before = 0, worst_step = 0, start_energy = 0, gain = 0;
      while (!sim.done()) {
        sim.step();
        const double steer = sim.body().pose().steer_rad, t = sim.time_s();
        if (t > 3.0) worst_step = std::max(worst_step, std::fabs(steer - steer_before));
        steer_before = steer;
        // What the actuators put in is not a gain (the campaign's rule): the assist's and the
        // foot's work, and the rider's on the bars of a free front.
        const double energy =
            total_energy_j(sim) - sim.body().stabiliser_work_j() - sim.body().rider_steer_work_j();
        if (t <= 3.0)
          start_energy = energy;
        else
          gain = std::max(gain, energy - start_energy);
      }
      // (The bicycle's bars jumped 5-34 deg from one step to the next here; now under 1.2.)
      EXPECT_LT(worst_step, 3.0 * std::numbers::pi / 180)
          << vehicle << " at " << speed << " m/s, lean " << lean << ": chatter";
      EXPECT_LT(gain, kCoastingToleranceJ) << vehicle << " lean " << lean;
    }
}

// Coasting at walking pace near the steering lock, leant 18 deg (where three of the
// 3000-episode campaign's episodes gained 7-13 J, docs/RELIABILITY.md): the tyres' side force is
// C N / V of damping on the contact's sideways slip, and on the bicycle's light frame (some 1-3 kg
// at the contact point) that overshoots within one step at 2.5 m/s: with instant tyres the
// contacts slide left and right on alternate steps (the front slip angle jumps ~6 deg a step;
// in the campaign's episodes this ringing pumped energy in). The carcass's relaxation length
// (vehicle/tyre.hpp) lets the side force build over the rolling, and the slip settles.
TEST(Chaos, TheTyresSideForceDoesNotRingOnTheLightFrame) {
  auto run = [](const std::string& relaxation) {
    std::string text =
        "track = \"flat:size_m=200\"\nvehicle = \"bicycle\"\nduration_s = 4.0\n[start]\n"
        "speed_mps = 2.5\n[[input]]\nt = 0.0\nlean_deg = 18.0\n";
    if (!relaxation.empty())
      text += "[params]\n\"tyre.relaxation_length_m\" = " + relaxation + "\n";
    Simulation sim(parse_scenario_text(text, "chaos"));
    std::vector<std::string> columns, text_columns;
    std::vector<double> values;
    std::vector<std::string> text_values;
    sim.body().telemetry_columns(columns, text_columns);
    const auto slip_column =
        std::find(columns.begin(), columns.end(), "front_slip_angle_deg") - columns.begin();
    EXPECT_LT(std::size_t(slip_column), columns.size());
    double slip_before = 0, worst_jump = 0, start_energy = 0, gain = 0;
    while (!sim.done()) {
      sim.step();
      values.clear();
      text_values.clear();
      sim.body().telemetry_values(values, text_values);
      const double slip = values.at(std::size_t(slip_column)), t = sim.time_s();
      if (t > 1.5) worst_jump = std::max(worst_jump, std::fabs(slip - slip_before));
      slip_before = slip;
      const double energy = total_energy_j(sim) - sim.body().stabiliser_work_j();
      if (t <= 1.5)
        start_energy = energy;
      else
        gain = std::max(gain, energy - start_energy);
    }
    EXPECT_TRUE(sim.events().empty()) << relaxation;
    return std::pair{worst_jump, gain};
  };
  const auto [jump, gain] = run("");  // the vehicle file's relaxation length
  const auto [instant_jump, instant_gain] = run("0.0");
  std::printf(
      "measured: front slip angle's largest step-to-step jump %.2f deg (instant tyres %.2f), "
      "energy gained coasting %.2f J (instant tyres %.2f J)\n",
      jump, instant_jump, gain, instant_gain);
  EXPECT_GT(instant_jump, 3.0) << "the instant tyre rings here: the case still tests the lag";
  EXPECT_LT(jump, 0.5);
  EXPECT_LT(gain, 0.5);
}

// Two episodes of the 1500-episode campaign (docs/RELIABILITY.md), each the trace of a bug:
// - mountain road, motocross, seed 824: rolling backwards down a steep descent in gear, engine
//   braking read from the wheel's spin without its sign pushed the bike downhill (1028 J gained
//   coasting);
// - velodrome, bicycle, seed 239: stood on its tail at walking pace, the roll stabiliser spun the
//   bike about the vertical, a rear-wheel ray grazing the ground put 750 kN on the frame for one
//   step, and the frame, flung off, came to rest 0.39 m inside the terrain.
// And two of the 3000-episode campaign's: the bicycle coasting at 1.5-3 m/s near the steering
// lock gained 7.6 and 12.9 J (velodrome seeds 303 and 486) while its instant tyres rang on the
// light frame (TheTyresSideForceDoesNotRingOnTheLightFrame). And two of the campaign after that
// change: 40 m/s into the wall (seed 1281), the bicycle's front ray met the wall's face and took
// it for ground -- 345 kN of rigid stop, the friction circle's share of it along a direction the
// wall left undefined, the frame flung through the terrain to 116 m below it (a wheel now rolls
// only on ground within kMaxContactAngleDeg of its plane); and on the velodrome (seed 590) the
// motocross's front ray started above the barrier beside it and landed on its top, 1.1 m inside
// the wheel, which the stored energy counted as 87 kJ in the bump stop (a surface above the hub at
// full bump is not under the tyre; and the stop stores only what it gives back). And three of the
// six the physics-8 campaign left (seeds 334, 1356 and 1432: 11.5, 13.5 and 41.4 J gained
// coasting): in a steady tight turn every force of ours took energy out and the total still
// rose, Bullet's spring rows in the rider's mount doing +60 W of net work; the mount's springs
// are forces of our own now, and the tyre's longitudinal force is solved with the frame's mass.
TEST(Chaos, TheCampaignsBrokenEpisodesKeepEveryRule) {
  for (const EpisodeSpec& s :
       {EpisodeSpec{"mountain_road", "motocross", EpisodeKind::random_inputs, 60.0, 824},
        EpisodeSpec{"velodrome", "bicycle", EpisodeKind::random_inputs, 60.0, 239},
        EpisodeSpec{"velodrome", "bicycle", EpisodeKind::random_inputs, 60.0, 303},
        EpisodeSpec{"velodrome", "bicycle", EpisodeKind::drop, 60.0, 486},
        EpisodeSpec{"mountain_road", "bicycle", EpisodeKind::wall, 60.0, 1281},
        EpisodeSpec{"velodrome", "motocross", EpisodeKind::random_inputs, 60.0, 590},
        EpisodeSpec{"velodrome", "bicycle", EpisodeKind::random_inputs, 60.0, 334},
        EpisodeSpec{"mountain_road", "bicycle", EpisodeKind::drop, 60.0, 1356},
        EpisodeSpec{"mountain_road", "bicycle", EpisodeKind::random_inputs, 60.0, 1432}}) {
    // The campaign's episode numbering: the seed is the spec's, whatever its place.
    const EpisodeResult r = run_episode(s);
    for (const auto& v : r.violations)
      ADD_FAILURE() << s.track << " " << s.vehicle << " seed " << s.seed << ": " << v;
    EXPECT_GT(r.falls, 0) << s.seed;  // still wild episodes
  }
}

// The stabiliser (seed 000 sec. 4.3) is a motor to the static environment: a bike at a
// standstill held leant at 12 deg (it sags past that to 16, where gravity's moment meets the
// spring's) and then asked for 6 is lifted by it -- its centre of mass rises by centimetres,
// more than the coasting rule's tolerance -- and the work the body reports the stabiliser doing
// covers that rise (2.4-5.5 times it: the tyres, creeping, and the dampers, as the frame works
// against the rider's mount, dissipate the rest). The coasting rule leaves this
// work out as an actuator's: stopped bikes held at a lean "gained" 10-23 J before.
TEST(Chaos, TheStabilisersWorkIsTheEnergyItPutsIn) {
  for (const char* vehicle : {"bicycle", "motocross"}) {
    Simulation sim(parse_scenario_text(
        std::string("track = \"flat:size_m=200\"\nvehicle = \"") + vehicle +
            "\"\nduration_s = 10.0\n[start]\nspeed_mps = 0.0\n[[input]]\nt = 0.0\n"
            "lean_deg = 12.0\n[[input]]\nt = 5.0\nlean_deg = 6.0\n",
        "chaos"));
    double energy_before = 0, work_before = 0, roll_before = 0;
    while (!sim.done()) {
      sim.step();
      if (sim.time_s() <= 5.0) {
        energy_before = total_energy_j(sim);
        work_before = sim.body().stabiliser_work_j();
        roll_before = sim.body().state().roll_rad;
      }
    }
    ASSERT_TRUE(sim.events().empty()) << vehicle << ": " << sim.events().front().type;
    EXPECT_GT((roll_before - sim.body().state().roll_rad) * 180 / std::numbers::pi, 4.0)
        << vehicle << ": it rose towards the new lean";
    const double rise = total_energy_j(sim) - energy_before;
    const double work = sim.body().stabiliser_work_j() - work_before;
    std::printf(
        "measured: %s lifted from %.1f to %.1f deg: energy +%.1f J, stabiliser work %.1f J\n",
        vehicle, roll_before * 180 / std::numbers::pi,
        sim.body().state().roll_rad * 180 / std::numbers::pi, rise, work);
    EXPECT_GT(rise, kCoastingToleranceJ) << vehicle;
    EXPECT_LE(rise, work + 0.5) << vehicle << ": the stabiliser's work covers the rise";
    EXPECT_LT(work, 10.0 * rise) << vehicle << ": and is of its order";
  }
}

TEST(Chaos, TheSameSeedGivesTheSameEpisode) {
  const EpisodeSpec s{"offroad", "motocross", EpisodeKind::random_inputs, 8.0, 42};
  const EpisodeResult a = run_episode(s), b = run_episode(s);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.falls, b.falls);
  EXPECT_EQ(a.deepest_below_terrain_m, b.deepest_below_terrain_m);
  EXPECT_EQ(a.largest_coasting_gain_j, b.largest_coasting_gain_j);
}

}  // namespace
}  // namespace singletrack::chaos

namespace singletrack::chaos {
namespace {

// What coasting may not increase includes what the rigid bodies do not show: rolling at 8 m/s
// the bicycle's two wheels (0.09 kg m^2 each, r = 0.335 m, content/vehicles/bicycle.toml) spin
// with 1/2 I (v/r)^2 each, about 51 J more than at rest; at rest the loaded springs hold some.
TEST(Chaos, TheBodysStoredEnergyHoldsTheWheelsSpinAndTheSprings) {
  const auto settled = [](double speed) {
    Simulation sim(
        parse_scenario_text("track = \"flat:size_m=200\"\nvehicle = \"bicycle\"\nduration_s = "
                            "1.0\n[start]\nspeed_mps = " +
                                std::to_string(speed) + "\n",
                            "chaos"));
    while (!sim.done()) sim.step();
    const Vec3d v = sim.body().state().velocity;
    return std::pair{sim.body().stored_energy_j(), std::hypot(v.x, v.y)};
  };
  const auto [at_rest, v0] = settled(0.0);
  const auto [rolling, v] = settled(8.0);
  EXPECT_LT(v0, 0.05);
  EXPECT_GT(at_rest, 1.0);  // the suspension's springs, loaded by the bike and rider
  const double spin = 2 * 0.5 * 0.09 * (v / 0.335) * (v / 0.335);
  EXPECT_NEAR(rolling - at_rest, spin, 0.1 * spin);
}

}  // namespace
}  // namespace singletrack::chaos
