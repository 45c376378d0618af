// The crash monitor (probe/crash_monitor): a fall starts once, tumbles for fall_duration_s and
// then resets to the start -- or to the last checkpoint passed where the start asks for it; a
// reset clears the rules' memory but keeps the checkpoints passed. The rules themselves (the
// encounters, the drop, sideslip, pitch-over, loop-out) are held against the seed in
// crash_test.cpp on whole runs.
#include "probe/crash_monitor.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "vehicle_fixture.hpp"

namespace singletrack {
namespace {

struct Rig {
  Rig() : world(make_world()), monitor(params, *world, 9.81) {}
  static std::unique_ptr<World> make_world() {
    Track track = make_procedural_track("flat:size_m=100");
    track.checkpoints = {{10, 0, 0}, {20, 5, 1.0}};
    return std::make_unique<World>(std::make_shared<const Track>(std::move(track)),
                                   WorldSettings{});
  }
  VehicleParams params = test::vehicle_params("bicycle");
  std::unique_ptr<World> world;
  CrashMonitor monitor;
};

TEST(CrashMonitor, AFallStartsOnceAndTumblesForTheFallDuration) {
  Rig rig;
  rig.params.crash.fall_duration_s = 3.0;
  CrashState s;
  std::vector<std::string> events;
  rig.monitor.start_fall(s, events);
  rig.monitor.start_fall(s, events);  // a second rule broken in the same fall
  EXPECT_EQ(events, std::vector<std::string>{"fall_start"});
  EXPECT_TRUE(s.falling);
  const double dt = 1.0 / 240;
  int steps = 0;
  while (!rig.monitor.tumble(s, dt)) ++steps;
  EXPECT_EQ(steps + 1, 720);  // 3 s of 1/240 s steps
}

TEST(CrashMonitor, TheResetGoesToTheStartOrTheLastCheckpointPassed) {
  Rig rig;
  StartState start;
  start.x = -30;
  start.heading_rad = 0.5;
  start.speed_mps = 4;
  CrashState s;
  StartState at = rig.monitor.reset_point(s, start);
  EXPECT_DOUBLE_EQ(at.x, -30);  // no checkpoint passed yet
  s.last_checkpoint = 1;
  at = rig.monitor.reset_point(s, start);
  EXPECT_DOUBLE_EQ(at.x, -30);  // this start does not ask for checkpoints
  start.reset_to_checkpoint = true;
  at = rig.monitor.reset_point(s, start);
  EXPECT_DOUBLE_EQ(at.x, 20);
  EXPECT_DOUBLE_EQ(at.y, 5);
  EXPECT_DOUBLE_EQ(at.heading_rad, 1.0);
  EXPECT_DOUBLE_EQ(at.speed_mps, 4);  // the start's speed
}

TEST(CrashMonitor, AResetClearsTheRulesMemoryButNotTheCheckpoints) {
  CrashState s;
  s.falling = s.over_the_bars = s.encounter_latched = true;
  s.fall_time_s = 3.0;
  s.outside_safe_s = 0.4;
  s.last_checkpoint = 2;
  s.bank_rad = 0.1;
  CrashMonitor::clear_after_reset(s);
  EXPECT_FALSE(s.falling || s.over_the_bars || s.encounter_latched);
  EXPECT_DOUBLE_EQ(s.fall_time_s, 0.0);
  EXPECT_DOUBLE_EQ(s.outside_safe_s, 0.0);
  EXPECT_EQ(s.last_checkpoint, 2);
  EXPECT_DOUBLE_EQ(s.bank_rad, 0.1);  // the probes' last reading stays until the next
}

}  // namespace
}  // namespace singletrack
