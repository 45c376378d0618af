// The chaos campaign, short: a few episodes of every kind per vehicle per track keep every rule
// (the long campaign is tools/chaos, docs/RELIABILITY.md).
#include "chaos.hpp"

#include <gtest/gtest.h>

namespace singletrack::chaos {
namespace {

TEST(Chaos, RandomInputsDropsAndWallsBreakNoRule) {
  const auto specs = campaign({"velodrome", "mountain_road", "offroad", "flat:size_m=300"},
                              {"bicycle", "motocross"}, 10, 12.0, 7);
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
      "measured: %zu chaos episodes, %d falls, deepest %.1f cm under the terrain, "
      "largest coasting gain %.2f J\n",
      specs.size(), falls, deepest * 100, gain);
  EXPECT_GT(falls, 10);  // the inputs are wild enough to crash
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
