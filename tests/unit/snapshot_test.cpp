// Snapshot and restore (Simulation::save / restore): a simulation saved after step k and put
// back into a fresh simulation of the same scenario steps on exactly as the uninterrupted run --
// every telemetry row from k on byte for byte, and the state hash with it. Both vehicles, on
// flat ground, at an obstacle, and mid-fall (the rider off, both bodies tumbling on the
// terrain: the contact manifolds' warm-start impulses have to come back for that).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"
#include "vehicle/vehicle_state.hpp"

namespace singletrack {
namespace {

const std::filesystem::path kCases =
    std::filesystem::path(SINGLETRACK_SOURCE_CONTENT_DIR) / ".." / "tests" / "regression";

// One step's telemetry as bytes: numeric values bit for bit, texts and events.
std::string row_bytes(Simulation& sim) {
  const TelemetryRow r = sim.row();
  std::string out(reinterpret_cast<const char*>(r.values.data()), r.values.size() * sizeof(double));
  for (const std::string& t : r.texts) out += t + '\n';
  return out + r.events;
}

struct Trace {
  std::vector<std::string> rows;         // after each step
  std::vector<std::uint64_t> hashes;     // after each step
  std::vector<long long> falling_steps;  // steps after which the bike was down
};

Trace run_from(Simulation& sim, int falling_column) {
  Trace t;
  while (!sim.done()) {
    sim.step();
    t.rows.push_back(row_bytes(sim));
    t.hashes.push_back(sim.state_hash());
    if (falling_column >= 0) {
      const TelemetryRow r = sim.row();
      if (r.values[std::size_t(falling_column)] == 1.0) t.falling_steps.push_back(sim.step_index());
    }
  }
  return t;
}

int column(const Simulation& sim, const std::string& name) {
  const std::vector<std::string> cols = sim.columns();
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (cols[i] == name) return int(i);
  return -1;
}

// Saves after step k, restores into a fresh simulation, and compares the rest with `whole`.
void expect_restore_matches(const Scenario& scenario, const Trace& whole, long long k) {
  SCOPED_TRACE("restored after step " + std::to_string(k));
  Simulation original(scenario);
  while (original.step_index() < k) {
    original.step();
    original.row();  // as the uninterrupted run: a row takes the events since the last
  }
  const SimulationSnapshot snapshot = original.save();
  const std::uint64_t hash_at_k = original.state_hash();

  Simulation restored(scenario);
  restored.restore(snapshot);
  EXPECT_EQ(restored.state_hash(), hash_at_k);
  const Trace rest = run_from(restored, -1);
  ASSERT_EQ(rest.rows.size(), whole.rows.size() - std::size_t(k));
  for (std::size_t i = 0; i < rest.rows.size(); ++i) {
    const std::size_t at = std::size_t(k) + i;
    if (rest.rows[i] != whole.rows[at] || rest.hashes[i] != whole.hashes[at]) {
      ADD_FAILURE() << "telemetry differs from the uninterrupted run after step " << at + 1;
      return;
    }
  }
}

// The uninterrupted run, then restores at the start, early, late, and (where the case has a
// fall) twice during the tumble.
void check_scenario(const Scenario& scenario, bool expect_fall) {
  Simulation whole_sim(scenario);
  const Trace whole = run_from(whole_sim, column(whole_sim, "falling"));
  const auto n = static_cast<long long>(whole.rows.size());
  std::vector<long long> ks = {0, 1, n / 3, n - 2};
  if (expect_fall) {
    ASSERT_GE(whole.falling_steps.size(), 4u) << "the case should fall";
    ks.push_back(whole.falling_steps[2]);
    ks.push_back(whole.falling_steps[whole.falling_steps.size() / 2]);
  }
  for (long long k : ks) expect_restore_matches(scenario, whole, k);
}

void check_case(const std::string& file, bool expect_fall) {
  SCOPED_TRACE(file);
  check_scenario(load_scenario(kCases / file), expect_fall);
}

TEST(Snapshot, ABicycleRestoredMidRunRidesOnAsTheUninterruptedRun) {
  check_case("bicycle_steady_turn.toml", false);
}

TEST(Snapshot, TheFreeSteeringBenchmarkRestoredMidWeaveRidesOnAsTheUninterruptedRun) {
  // Its front assembly on the hinge, kicked into a weave: the joint's state comes back with the
  // bodies, from the start, early, mid-weave and late.
  const Scenario scenario = parse_scenario_text(R"(
track = "flat:surface=ideal,size_m=200"
vehicle = "meijaard_benchmark"
duration_s = 3.0
step_hz = 1000
[start]
x = -50.0
speed_mps = 5.0
roll_rate_dps = 10.0
steer_rate_dps = 20.0
)",
                                                "benchmark_weave");
  check_scenario(scenario, false);
}

TEST(Snapshot, ABicycleRestoredMidFallTumblesOnAsTheUninterruptedRun) {
  check_case("bicycle_front_brake_over_the_bars.toml", true);
}

// Head on into a wall at 8 m/s: over the bars, the bike and rider down on the terrain; `params`
// a [params] table for the vehicle, or nothing. The game bike (motocross_prescribed.toml): its
// prescribed hubs are what the second case restores.
Scenario motocross_into_a_wall(const std::string& params) {
  return parse_scenario_text(R"(
track = "wall:distance_m=6,height_m=1,angle_deg=90,size_m=200"
vehicle = "motocross_prescribed"
duration_s = 5.0
)" + params + R"(
[start]
speed_mps = 8.0
[[input]]
t = 0.0
throttle = 0.3
)",
                             "motocross_into_a_wall");
}

TEST(Snapshot, AMotocrossRestoredMidFallTumblesOnAsTheUninterruptedRun) {
  check_scenario(motocross_into_a_wall(""), true);
}

// With its wheels' own masses (opt-in, docs/PHYSICS.md): the hubs on their sliders, their rims
// kept empty manifolds with the terrain from the fall (before the dispatcher's manifolds were
// sorted by pair, the restored run parted from the uninterrupted one after the reset).
TEST(Snapshot, AMotocrossOnItsWheelsOwnMassesRestoredMidFallTumblesOnAsTheUninterruptedRun) {
  check_scenario(motocross_into_a_wall(R"([params]
"front_wheel.unsprung_mass_kg" = 12.0
"rear_wheel.unsprung_mass_kg" = 15.0
"frame.inertia_kg_m2" = [9.0, 26.0, 21.0]
"front_wheel.spring_preload_n" = 370.0
"rear_wheel.spring_preload_n" = 550.0
)"),
                 true);
}

TEST(Snapshot, AMotocrossRestoredOnTheLedgeRidesOnAsTheUninterruptedRun) {
  check_case("motocross_ledge_60cm.toml", false);
}

TEST(Snapshot, ABicycleRestoredAtAWallMeetsItAsTheUninterruptedRun) {
  check_case("bicycle_wall_head_on_fast.toml", true);
}

TEST(Snapshot, TheAutopilotRestoredMidLapRidesOnAsTheUninterruptedRun) {
  Scenario scenario = load_scenario(kCases / "autopilot_velodrome_bicycle.toml");
  scenario.duration_s = 12.0;  // enough of a lap for the autopilot's line memory to matter
  Simulation whole_sim(scenario);
  const Trace whole = run_from(whole_sim, -1);
  for (long long k : {240ll, 1500ll}) expect_restore_matches(scenario, whole, k);
}

// A tuned run: the snapshot carries the tuned parameters, which a fresh simulation of the
// scenario does not have.
TEST(Snapshot, ATunedRunRestoresWithItsTuning) {
  const Scenario scenario = load_scenario(kCases / "bicycle_steady_turn.toml");
  const auto tuned_run = [&](long long save_at, SimulationSnapshot* saved) {
    Simulation sim(scenario);
    std::vector<std::string> rows;
    while (!sim.done()) {
      if (sim.step_index() == 300) {
        EXPECT_TRUE(sim.set_tunable("steering.cs", 30.0));
        EXPECT_TRUE(sim.set_tunable("rider.spring_n_per_m[2]", 15000.0));
      }
      sim.step();
      rows.push_back(row_bytes(sim));
      if (sim.step_index() == save_at && saved) *saved = sim.save();
    }
    return rows;
  };
  SimulationSnapshot saved;
  const std::vector<std::string> whole = tuned_run(600, &saved);
  EXPECT_EQ(saved.tunings.size(), 2u);
  Simulation restored(scenario);
  restored.restore(saved);
  ASSERT_EQ(restored.tunings().size(), 2u);
  EXPECT_EQ(restored.tunings()[0].step, 300);  // kept as made, for a replay recorded on
  std::vector<std::string> rest;
  while (!restored.done()) {
    restored.step();
    rest.push_back(row_bytes(restored));
  }
  ASSERT_EQ(rest.size(), whole.size() - 600);
  EXPECT_TRUE(std::equal(rest.begin(), rest.end(), whole.begin() + 600));
}

TEST(Snapshot, TheSphereRestoresToo) {
  check_case("sphere_incline_roll.toml", false);
}

TEST(Snapshot, ASnapshotOfAnotherScenarioIsRefused) {
  const Scenario bicycle = load_scenario(kCases / "bicycle_steady_turn.toml");
  const Scenario motocross = load_scenario(kCases / "motocross_steady_turn.toml");
  Simulation a(bicycle), b(motocross);
  a.step();
  EXPECT_THROW(b.restore(a.save()), std::invalid_argument);
}

// The state hash walks every field of the vehicle's state: a change to one that no telemetry
// column shows (the roll washout's memory) changes it.
TEST(Snapshot, TheStateHashSeesStateTheTelemetryDoesNot) {
  const Scenario scenario = load_scenario(kCases / "bicycle_steady_turn.toml");
  Simulation sim(scenario);
  for (int i = 0; i < 100; ++i) sim.step();
  SimulationSnapshot s = sim.save();
  const std::uint64_t before = sim.state_hash();
  const std::string row_before = row_bytes(sim);
  auto state = std::any_cast<VehicleState>(s.body);
  state.stabiliser.roll_washout_rad += 1e-6;
  s.body = state;
  Simulation other(scenario);
  other.restore(s);
  EXPECT_EQ(row_bytes(other), row_before);  // no column shows it
  EXPECT_NE(other.state_hash(), before);
}

}  // namespace
}  // namespace singletrack
