// The wheels' own masses on a free-steering vehicle (issue 20, item 3; vehicle/unsprung_hub):
// the free motocross's front wheel slides on its front assembly (the fork) and turns with the
// bars, the rear on the frame. The masses come out of the bodies that carry them and add up to
// the file's; at rest the tyre carries the wheel's end and the spring all of it but the wheel;
// over whoops at assist 0 the wheels follow the ground while the frame moves less.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "singletrack/error.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"
#include "test_support.hpp"
#include "vehicle/front_assembly.hpp"
#include "vehicle/mass_properties.hpp"
#include "vehicle/single_track.hpp"
#include "vehicle_fixture.hpp"
#include "whoops_ride.hpp"

namespace singletrack {
namespace {

constexpr double kGravity = 9.81;

// The free motocross with its wheels' own masses: each wheel with the parts at its axle (the
// front's disc and the legs' lugs 1.5 kg, the rear's sprocket, disc and swingarm end 3.5 kg),
// and preloads under the end's load less the wheel.
const char* const kFreeHubParams =
    "[params]\n\"front_wheel.unsprung_mass_kg\" = 9.5\n\"rear_wheel.unsprung_mass_kg\" = 13.5\n"
    "\"front_wheel.spring_preload_n\" = 100.0\n\"rear_wheel.spring_preload_n\" = 100.0\n";

VehicleParams free_hub_params() {
  VehicleParams p = test::vehicle_params("motocross");
  p.front.unsprung_mass_kg = 9.5;
  p.rear.unsprung_mass_kg = 13.5;
  p.front.spring_preload_n = p.rear.spring_preload_n = 100.0;
  return p;
}

const SingleTrackBody& free_bike_of(const Simulation& sim) {
  return dynamic_cast<const SingleTrackBody&>(sim.body());
}

Scenario free_hub_scenario(const std::string& track, double duration, double speed,
                           const std::string& rest = "") {
  return parse_scenario_text("track = \"" + track + "\"\nvehicle = \"motocross\"\nduration_s = " +
                                 std::to_string(duration) + "\n" + kFreeHubParams + rest +
                                 "[start]\nspeed_mps = " + std::to_string(speed) + "\nx = -20\n",
                             "free_hub");
}

TEST(FreeHub, TheHubsComeOutOfTheBodiesThatCarryThemAndAddUpToTheFile) {
  const VehicleParams p = free_hub_params();
  Simulation sim(free_hub_scenario("flat:size_m=200", 0.5, 0.0));
  const SingleTrackBody& bike = free_bike_of(sim);
  ASSERT_NE(bike.hub(true), nullptr);
  ASSERT_NE(bike.hub(false), nullptr);
  const double L = p.steering.wheelbase_m;
  // The front body and its hub give back the front assembly with its wheel, tensor and all.
  const MassProperties file_front = combine(mass_properties(p.front_assembly->body),
                                            wheel_mass_properties(p.front, L, p.front.radius_m));
  const MassProperties front = combine(front_assembly_mass_properties(p),
                                       unsprung_mass_properties(p.front, L, p.front.radius_m));
  // The frame body and the rear hub give back the frame with its wheel.
  const MassProperties file_frame =
      combine(mass_properties(p.frame), wheel_mass_properties(p.rear, 0.0, p.rear.radius_m));
  const MassProperties frame = combine(frame_body_mass_properties(p),
                                       unsprung_mass_properties(p.rear, 0.0, p.rear.radius_m));
  for (const auto& [whole, parts] : {std::pair{file_front, front}, std::pair{file_frame, frame}}) {
    EXPECT_NEAR(parts.mass_kg, whole.mass_kg, 1e-9);
    EXPECT_NEAR(parts.x, whole.x, 1e-9);
    EXPECT_NEAR(parts.z, whole.z, 1e-9);
    EXPECT_NEAR(parts.ixx, whole.ixx, 1e-9);
    EXPECT_NEAR(parts.iyy, whole.iyy, 1e-9);
    EXPECT_NEAR(parts.izz, whole.izz, 1e-9);
    EXPECT_NEAR(parts.ixz, whole.ixz, 1e-9);
  }
  // The bodies in the world weigh what is left: the fork and the frame less their hubs.
  EXPECT_DOUBLE_EQ(bike.hub(true)->mass_kg(), 9.5);
  EXPECT_DOUBLE_EQ(bike.hub(false)->mass_kg(), 13.5);
  EXPECT_NEAR(1.0 / double(bike.front_assembly()->body().getInvMass()), file_front.mass_kg - 9.5,
              1e-4);
  EXPECT_NEAR(1.0 / double(bike.frame().getInvMass()), file_frame.mass_kg - 13.5, 1e-4);
}

TEST(FreeHub, AtRestTheTyreCarriesTheEndAndTheSpringAllButTheWheel) {
  const VehicleParams p = free_hub_params();
  Simulation sim(free_hub_scenario("flat:size_m=200", 3.0, 0.0));
  while (!sim.done()) sim.step();
  const VehicleState& s = free_bike_of(sim).vehicle_state();
  const double L = p.steering.wheelbase_m, x = p.com().x;
  for (const bool front : {true, false}) {
    SCOPED_TRACE(front ? "front" : "rear");
    const WheelParams& w = front ? p.front : p.rear;
    const WheelState& ws = front ? s.front : s.rear;
    const double load = p.total_mass_kg() * kGravity * (front ? x / L : (L - x) / L);
    EXPECT_NEAR(ws.load_n, load, 0.005 * load);
    EXPECT_NEAR(ws.tyre_deflection_m, load / w.tyre_stiffness_n_per_m, 2e-4);
    const double sag =
        (load - w.unsprung_mass_kg * kGravity - w.spring_preload_n) / w.spring_n_per_m;
    EXPECT_NEAR(ws.compression_m, sag, 1e-3);
  }
}

// The front hub turns with the bars: in a steady turn its axle is the front assembly's, and it
// slides along the fork's line only.
TEST(FreeHub, TheFrontWheelTurnsWithTheBars) {
  Simulation sim(
      free_hub_scenario("flat:size_m=400", 6.0, 8.0, "[[input]]\nt = 0.5\nlean_deg = 20.0\n"));
  const SingleTrackBody& bike = free_bike_of(sim);
  double most_steer = 0;
  while (!sim.done()) {
    sim.step();
    ASSERT_FALSE(bike.vehicle_state().crash.falling) << "t " << sim.time_s();
    const btMatrix3x3 fork = bike.front_assembly()->body_frame().basis();
    const btMatrix3x3 hub = bike.hub(true)->body().getWorldTransform().getBasis();
    EXPECT_GT(double(fork.getColumn(1).dot(hub.getColumn(1))), std::cos(5e-3))
        << "t " << sim.time_s();
    most_steer = std::max(most_steer, std::fabs(bike.vehicle_state().steer_rad));
  }
  EXPECT_GT(most_steer, 0.05) << "the bars turned";
  std::printf("measured: the bars turned to %.1f deg, the front hub with them\n",
              most_steer * 57.29578);
}

TEST(FreeHub, OverWhoopsAtAssistZeroTheWheelsFollowTheGroundAndTheFrameMovesLess) {
  Simulation sim(free_hub_scenario(
      "whoops:distance_m=0,count=8,spacing_m=3,height_m=0.25,size_m=300,cell_m=0.25,"
      "surface=dirt",
      6.0, 7.0, "[[input]]\nt = 0\nthrottle = 0.12\n"));
  const test::WhoopsRide r = test::ride_over(sim, free_bike_of(sim), 2.0, 22.0);
  ASSERT_FALSE(r.fell) << "t " << r.fell_at_s;
  ASSERT_GT(r.samples, 100);
  for (std::size_t w = 0; w < 2; ++w) {
    SCOPED_TRACE(w == 0 ? "front" : "rear");
    EXPECT_LT(r.frame_rms_mps2, 0.5 * r.hub_rms_mps2[w])
        << "frame " << r.frame_rms_mps2 << " m/s^2, wheel " << r.hub_rms_mps2[w];
    EXPECT_GE(r.lifts[w], 1);
    EXPECT_GE(r.landings[w], 1);
  }
  std::printf(
      "measured: the free motocross over 0.25 m whoops at 7 m/s, assist 0: the frame's vertical "
      "acceleration RMS %.1f m/s^2, the wheels' %.1f and %.1f; front lifts %d, rear %d\n",
      r.frame_rms_mps2, r.hub_rms_mps2[0], r.hub_rms_mps2[1], r.lifts[0], r.lifts[1]);
}

TEST(FreeHub, AWheelMassThatCannotBeItsOwnIsAnErrorNamingTheKey) {
  const std::string scenario = "track = \"flat\"\nvehicle = \"motocross\"\nduration_s = 0.1\n";
  for (const auto& [sets, key] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           // Less than the wheel: the wheel itself moves on the suspension.
           {{"params.front_wheel.unsprung_mass_kg=5"}, "front_wheel.unsprung_mass_kg"},
           // More at the axle than the fork's tensor holds there.
           {{"params.front_wheel.unsprung_mass_kg=12"}, "front_assembly.inertia_kg_m2"},
           // More than the fork and wheel together.
           {{"params.front_wheel.unsprung_mass_kg=25"}, "front_wheel.unsprung_mass_kg"},
           {{"params.rear_wheel.unsprung_mass_kg=13.5",
             "params.rear_wheel.tyre_stiffness_n_per_m=0"},
            "rear_wheel.tyre_stiffness_n_per_m"}}) {
    try {
      test::run_text(scenario, sets);
      ADD_FAILURE() << sets.back() << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(e.key().find(key), std::string::npos) << sets.back() << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace singletrack
