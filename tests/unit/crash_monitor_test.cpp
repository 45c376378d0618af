#include "singletrack/world.hpp"
// The crash monitor (probe/crash_monitor): a fall starts once, tumbles for fall_duration_s and
#include "singletrack/world.hpp"
// then resets to the start -- or to the last checkpoint passed where the start asks for it; a
#include "singletrack/world.hpp"
// reset clears the rules' memory but keeps the checkpoints passed. The rules themselves (the
#include "singletrack/world.hpp"
// encounters, the drop, sideslip, pitch-over, loop-out) are held against the seed in
#include "singletrack/world.hpp"
// crash_test.cpp on whole runs.
#include <gtest/gtest.h>

#include <algorithm>

#include "probe/crash_monitor.hpp"
#include "singletrack/world.hpp"
#include "vehicle_fixture.hpp"
namespace singletrack {
#include "singletrack/world.hpp"
namespace {
#include "singletrack/world.hpp"
struct Rig {
#include "singletrack/world.hpp"
  Rig() : world(make_world()), monitor(params, *world, 9.81) {}
#include "singletrack/world.hpp"
  static std::unique_ptr<World> make_world() {
#include "singletrack/world.hpp"
    Track track = make_procedural_track("flat:size_m=100");
#include "singletrack/world.hpp"
    track.checkpoints = {{10, 0, 0}, {20, 5, 1.0}};
#include "singletrack/world.hpp"
    return std::make_unique<World>(std::make_shared<const Track>(std::move(track)),
#include "singletrack/world.hpp"
                                   WorldSettings{});
#include "singletrack/world.hpp"
  }
#include "singletrack/world.hpp"
  VehicleParams params = test::vehicle_params("bicycle");
#include "singletrack/world.hpp"
  std::unique_ptr<World> world;
#include "singletrack/world.hpp"
  CrashMonitor monitor;
#include "singletrack/world.hpp"
};
#include "singletrack/world.hpp"
TEST(CrashMonitor, AFallStartsOnceAndTumblesForTheFallDuration) {
#include "singletrack/world.hpp"
  Rig rig;
#include "singletrack/world.hpp"
  rig.params.crash.fall_duration_s = 3.0;
#include "singletrack/world.hpp"
  CrashState s;
#include "singletrack/world.hpp"
  std::vector<std::string> events;
#include "singletrack/world.hpp"
  rig.monitor.start_fall(s, events);
#include "singletrack/world.hpp"
  rig.monitor.start_fall(s, events);  // a second rule broken in the same fall
#include "singletrack/world.hpp"
  EXPECT_EQ(events, std::vector<std::string>{"fall_start"});
#include "singletrack/world.hpp"
  EXPECT_TRUE(s.falling);
#include "singletrack/world.hpp"
  const double dt = 1.0 / 240;
#include "singletrack/world.hpp"
  int steps = 0;
#include "singletrack/world.hpp"
  while (!rig.monitor.tumble(s, dt)) ++steps;
#include "singletrack/world.hpp"
  EXPECT_EQ(steps + 1, 720);  // 3 s of 1/240 s steps
#include "singletrack/world.hpp"
}
#include "singletrack/world.hpp"
TEST(CrashMonitor, TheResetGoesToTheStartOrTheLastCheckpointPassed) {
#include "singletrack/world.hpp"
  Rig rig;
#include "singletrack/world.hpp"
  StartState start;
#include "singletrack/world.hpp"
  start.x = -30;
#include "singletrack/world.hpp"
  start.heading_rad = 0.5;
#include "singletrack/world.hpp"
  start.speed_mps = 4;
#include "singletrack/world.hpp"
  CrashState s;
#include "singletrack/world.hpp"
  StartState at = rig.monitor.reset_point(s, start);
#include "singletrack/world.hpp"
  EXPECT_DOUBLE_EQ(at.x, -30);  // no checkpoint passed yet
#include "singletrack/world.hpp"
  s.last_checkpoint = 1;
#include "singletrack/world.hpp"
  at = rig.monitor.reset_point(s, start);
#include "singletrack/world.hpp"
  EXPECT_DOUBLE_EQ(at.x, -30);  // this start does not ask for checkpoints
#include "singletrack/world.hpp"
  start.reset_to_checkpoint = true;
#include "singletrack/world.hpp"
  at = rig.monitor.reset_point(s, start);
#include "singletrack/world.hpp"
  EXPECT_DOUBLE_EQ(at.x, 20);
#include "singletrack/world.hpp"
  EXPECT_DOUBLE_EQ(at.y, 5);
#include "singletrack/world.hpp"
  EXPECT_DOUBLE_EQ(at.heading_rad, 1.0);
#include "singletrack/world.hpp"
  EXPECT_DOUBLE_EQ(at.speed_mps, 4);  // the start's speed
#include "singletrack/world.hpp"
}
#include "singletrack/world.hpp"
TEST(CrashMonitor, AResetClearsTheRulesMemoryButNotTheCheckpoints) {
#include "singletrack/world.hpp"
  CrashState s;
#include "singletrack/world.hpp"
  s.falling = s.over_the_bars = s.encounter_latched = true;
#include "singletrack/world.hpp"
  s.fall_time_s = 3.0;
#include "singletrack/world.hpp"
  s.outside_safe_s = 0.4;
#include "singletrack/world.hpp"
  s.last_checkpoint = 2;
#include "singletrack/world.hpp"
  s.bank_rad = 0.1;
#include "singletrack/world.hpp"
  CrashMonitor::clear_after_reset(s);
#include "singletrack/world.hpp"
  EXPECT_FALSE(s.falling || s.over_the_bars || s.encounter_latched);
#include "singletrack/world.hpp"
  EXPECT_DOUBLE_EQ(s.fall_time_s, 0.0);
#include "singletrack/world.hpp"
  EXPECT_DOUBLE_EQ(s.outside_safe_s, 0.0);
#include "singletrack/world.hpp"
  EXPECT_EQ(s.last_checkpoint, 2);
#include "singletrack/world.hpp"
  EXPECT_DOUBLE_EQ(s.bank_rad, 0.1);  // the probes' last reading stays until the next
#include "singletrack/world.hpp"
}
#include "singletrack/world.hpp"
}  // namespace
#include "singletrack/world.hpp"
}  // namespace singletrack
