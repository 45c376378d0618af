// Lap timing from the checkpoints' gates: in order, forward only, resets crossing nothing; a lap
// on a closed track, a finish on an open one.
#include "singletrack/lap_timer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "singletrack/simulation.hpp"

namespace singletrack {
namespace {

// Rides a track's centerline at `speed` in steps of dt, returning the events.
std::vector<LapEvent> ride(LapTimer& timer, const Track& t, double speed, double dt, int laps) {
  std::vector<LapEvent> events;
  double time = 0;
  Vec3d at = t.centerline.front();
  for (int lap = 0; lap < laps; ++lap)
    for (std::size_t i = 1; i < t.centerline.size(); ++i) {
      const Vec3d& to = t.centerline[i];
      const double len = std::hypot(to.x - at.x, to.y - at.y);
      const int n = std::max(1, int(std::ceil(len / (speed * dt))));
      const Vec3d from = at;
      for (int k = 1; k <= n; ++k) {
        const Vec3d p{from.x + (to.x - from.x) * k / n, from.y + (to.y - from.y) * k / n, to.z};
        time += len / n / speed;
        timer.update(time, at, p, events);
        at = p;
      }
    }
  return events;
}

TEST(LapTimer, LapsOfTheVelodromeAtASteadySpeed) {
  const Track t = resolve_track("velodrome", ".", "test", "track");
  LapTimer timer(t);
  EXPECT_TRUE(timer.closed());
  EXPECT_NEAR(timer.lap_length_m(), 400.0, 1.0);
  // The centerline starts at the start line; two laps at 12.5 m/s: 32 s each.
  const std::vector<LapEvent> events = ride(timer, t, 12.5, 1.0 / 240, 2);
  int checkpoints = 0, laps = 0;
  for (const LapEvent& e : events) {
    checkpoints += e.type == "checkpoint";
    if (e.type == "lap") {
      ++laps;
      EXPECT_NEAR(e.time_s, 400.0 / 12.5, 0.05);
    }
  }
  EXPECT_EQ(laps, 2);
  EXPECT_EQ(checkpoints, 2 * int(t.checkpoints.size()));
  EXPECT_EQ(timer.state().laps, 2);
  EXPECT_NEAR(timer.state().best_lap_s, 32.0, 0.05);
  EXPECT_NEAR(timer.state().last_lap_s, 32.0, 0.05);
}

TEST(LapTimer, TheMountainRoadEndsInAFinish) {
  const Track t = resolve_track("mountain_road", ".", "test", "track");
  LapTimer timer(t);
  EXPECT_FALSE(timer.closed());
  const std::vector<LapEvent> events = ride(timer, t, 8.0, 1.0 / 240, 1);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().type, "finish");
  // The finish checkpoint is 5 m (in plan) before the road's end.
  double plan_length = 0;
  for (std::size_t i = 1; i < t.centerline.size(); ++i)
    plan_length += std::hypot(t.centerline[i].x - t.centerline[i - 1].x,
                              t.centerline[i].y - t.centerline[i - 1].y);
  EXPECT_NEAR(events.back().time_s, (plan_length - 5.0) / 8.0, 0.1);
  EXPECT_GT(timer.lap_length_m(), plan_length);  // the lap length is along the climb
  EXPECT_TRUE(timer.state().finished);
}

TEST(LapTimer, BackwardsOrTeleportedCrossingsDoNotCount) {
  Track t;
  t.heightmap = Heightmap(11, 11, 10.0, -50, -50);
  t.checkpoints = {{10.0, 0.0, 0.0}, {20.0, 0.0, 0.0}};
  t.centerline = {{0, 0, 0}, {1, 0, 0}};
  t.centerline_closed = true;
  LapTimer timer(t);
  std::vector<LapEvent> events;
  timer.update(1.0, {11, 0, 0}, {9, 0, 0}, events);  // backwards through gate 0
  EXPECT_TRUE(events.empty());
  timer.update(2.0, {7, 0, 0}, {13, 0, 0}, events);  // 6 m in one step: a reset, not riding
  EXPECT_TRUE(events.empty());
  timer.update(3.0, {9, 20, 0}, {11, 20, 0}, events);  // forward, but beside the gate
  EXPECT_TRUE(events.empty());
  timer.update(4.0, {9, 1, 0}, {11, 1, 0}, events);  // through it
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].type, "checkpoint");
  EXPECT_EQ(timer.state().next_checkpoint, 1);
  timer.update(5.0, {19, 0, 0}, {21, 0, 0}, events);  // the start/finish: a lap
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[2].type, "lap");
  EXPECT_DOUBLE_EQ(events[2].time_s, 5.0);
}

TEST(LapTimer, TelemetryAndSummaryCarryTheLaps) {
  Simulation sim(
      parse_scenario_text("track = \"velodrome\"\nvehicle = \"bicycle\"\nduration_s = 1.0\n", "t"));
  const auto cols = sim.columns();
  EXPECT_NE(std::find(cols.begin(), cols.end(), "lap_time_s"), cols.end());
  EXPECT_NE(std::find(cols.begin(), cols.end(), "best_lap_s"), cols.end());
  const RunSummary s = sim.summary();
  EXPECT_NEAR(s.lap_length_m, 400.0, 1.0);
  EXPECT_NE(summary_json(s).find("\"lap_length_m\""), std::string::npos);
}

}  // namespace
}  // namespace singletrack
