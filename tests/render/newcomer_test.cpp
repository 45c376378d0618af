// Simulated newcomers (tests/support/newcomer.hpp) ride through the player's real input path:
// the keyboard's digital keys and ramps, or a gamepad's stick, seeing the bike a reaction time
// late and looking 2 s ahead, at 22 km/h where the road is straight. With the shipped input
// defaults and each vehicle's default assist (the bicycle's 0, the motocross's 1) they ride a
// velodrome lap and the whole mountain road on the bicycle, and an offroad lap -- its table, its
// double, its whoops and berm -- on the motocross, without a fall.
#include "newcomer.hpp"

#include <gtest/gtest.h>

#include <cstdio>

namespace singletrack::test {
namespace {

struct Case {
  const char* track;
  const char* vehicle;
  Device device;
};

std::string name_of(const ::testing::TestParamInfo<Case>& info) {
  return std::string(info.param.track) + "_" + info.param.vehicle + "_" +
         (info.param.device == Device::keyboard ? "keyboard" : "gamepad");
}

class NewcomerRides : public ::testing::TestWithParam<Case> {};

TEST_P(NewcomerRides, AWholeLapOrRoadWithoutAFall) {
  const Case& c = GetParam();
  const NewcomerParams p;
  Newcomer rider(c.track, c.vehicle, c.device, p);
  const double distance = rider.line_length_m() - 5.0;
  const NewcomerRide r = rider.ride(distance, 4 * distance / p.cruise_mps + 20);
  std::string events;
  for (const auto& e : r.events) events += e + " ";
  std::printf("%s %s: %.0f of %.0f m in %.1f s (%.2f m/s), max offset %.1f m, %d key changes; %s\n",
              c.track, c.vehicle, r.progress_m, distance, r.time_s, r.mean_speed_mps,
              r.max_offset_m, r.key_changes, events.c_str());
  EXPECT_FALSE(r.fell) << events;
  EXPECT_TRUE(r.finished || r.progress_m >= distance) << events;
  EXPECT_LT(r.max_offset_m, 5.0);          // on the road, not beside it
  EXPECT_GT(r.mean_speed_mps, 0.6 * 4.0);  // riding, not walking (4 m/s: the mountain's climb)
  if (c.device == Device::keyboard) {
    EXPECT_GT(r.key_changes, 20);  // keys, pressed and let go
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, NewcomerRides,
                         ::testing::Values(Case{"velodrome", "bicycle", Device::keyboard},
                                           Case{"velodrome", "bicycle", Device::gamepad},
                                           Case{"mountain_road", "bicycle", Device::keyboard},
                                           Case{"mountain_road", "bicycle", Device::gamepad},
                                           Case{"offroad", "motocross", Device::keyboard},
                                           Case{"offroad", "motocross", Device::gamepad}),
                         name_of);

}  // namespace
}  // namespace singletrack::test
