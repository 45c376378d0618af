// Floating-point exceptions as traps (the reliability issue): with invalid operations, division
// by zero and overflow trapping (SIGFPE ends the test), both vehicles ride every track, crash
// into walls and fall from heights -- the physics never computes one. Embree's own vector code
// is exempt (sim/probe/probe_scene.cpp holds the traps off while it runs).
#include <gtest/gtest.h>

#include <cfenv>

#include "chaos.hpp"
#include "singletrack/simulation.hpp"

namespace singletrack {
namespace {

// Traps on for a scope (what the loaders parse is outside: they are not physics).
class Traps {
 public:
  Traps() { feenableexcept(FE_INVALID | FE_DIVBYZERO | FE_OVERFLOW); }
  ~Traps() { fedisableexcept(FE_ALL_EXCEPT); }
};

TEST(FloatingPointTraps, AutopilotLapsRunWithTrapsOn) {
  for (const auto& [track, vehicle, speed] :
       std::vector<std::tuple<std::string, std::string, double>>{
           {"velodrome", "bicycle", 14.0},
           {"mountain_road", "bicycle", 12.0},
           {"mountain_road", "motocross", 8.0},
           {"offroad", "motocross", 10.0}}) {
    Simulation sim(parse_scenario_text(
        "track = \"" + track + "\"\nvehicle = \"" + vehicle +
            "\"\nduration_s = 30.0\n[autopilot]\nspeed_mps = " + std::to_string(speed) + "\n",
        "traps"));
    const Traps traps;
    while (!sim.done()) sim.step();
    EXPECT_TRUE(sim.invalid_state_steps().empty()) << track << " " << vehicle;
  }
}

TEST(FloatingPointTraps, ChaosEpisodesRunWithTrapsOn) {
  const Traps traps;
  for (const chaos::EpisodeSpec& s : chaos::campaign(
           {"flat:size_m=300", "offroad"}, {"bicycle", "motocross", "sphere"}, 5, 8.0, 3)) {
    const chaos::EpisodeResult r = chaos::run_episode(s);
    EXPECT_EQ(r.invalid_states, 0) << s.track << " " << s.vehicle << " seed " << s.seed;
  }
}

}  // namespace
}  // namespace singletrack
