// The autopilot rides the velodrome's measurement line lap after lap on the bicycle without a
// crash, at over 40 km/h on average (the autopilot issue's figure).
#include <gtest/gtest.h>

#include "singletrack/error.hpp"
#include "singletrack/simulation.hpp"
#include "test_support.hpp"

namespace singletrack {
namespace {

TEST(Autopilot, LapsTheVelodromeOnTheBicycleWithoutACrashAbove40KmH) {
  const test::Run r = test::run_text(
      "track = \"velodrome\"\nvehicle = \"bicycle\"\nduration_s = 80.0\noutput_hz = 10\n"
      "[start]\nspeed_mps = 8.0\n[autopilot]\nspeed_mps = 13.0\nlateral_accel_g = 0.65\n");
  int laps = 0;
  for (const Event& e : r.summary.events) {
    EXPECT_NE(e.type, "fall_start") << "at t = " << e.t;
    laps += e.type == "lap";
  }
  EXPECT_GE(laps, 2);
  ASSERT_FALSE(r.summary.lap_times_s.empty());
  const double best = r.summary.best_lap_s;
  std::printf("measured: velodrome laps %zu, best %.2f s = %.1f km/h\n",
              r.summary.lap_times_s.size(), best, r.summary.lap_length_m / best * 3.6);
  EXPECT_GT(r.summary.lap_length_m / best * 3.6, 40.0);
}

TEST(Autopilot, NeedsACenterline) {
  EXPECT_THROW(Simulation(parse_scenario_text("track = \"flat\"\nvehicle = \"bicycle\"\nduration_s "
                                              "= 1.0\n[autopilot]\nspeed_mps = 5.0\n",
                                              "t")),
               InputError);
  EXPECT_THROW(parse_scenario_text("track = \"velodrome\"\nvehicle = \"bicycle\"\nduration_s = "
                                   "1.0\n[autopilot]\nspeed_mps = -5.0\n",
                                   "t"),
               InputError);
}

}  // namespace
}  // namespace singletrack
