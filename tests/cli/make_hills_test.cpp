// The committed hills track is what make_hills makes: regenerating it gives the same bytes.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace singletrack {
namespace {

TEST(MakeHills, RegeneratesTheCommittedTrackBitForBit) {
  test::TempDir dir;
  const auto r = test::run_process({MAKE_HILLS_PATH, "--out", (dir / "hills").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::filesystem::path committed =
      std::filesystem::path(SINGLETRACK_SOURCE_CONTENT_DIR) / "tracks" / "hills";
  for (const char* f : {"track.toml", "heightmap.png", "surfaces.png"})
    EXPECT_EQ(test::read_file(dir / "hills" / f), test::read_file(committed / f))
        << f << " differs: rerun make_hills";
}

TEST(MakeHills, ADifferentSeedGivesADifferentTrack) {
  test::TempDir dir;
  ASSERT_EQ(
      test::run_process({MAKE_HILLS_PATH, "--out", (dir / "a").string(), "--seed", "1"}).exit_code,
      0);
  ASSERT_EQ(
      test::run_process({MAKE_HILLS_PATH, "--out", (dir / "b").string(), "--seed", "2"}).exit_code,
      0);
  EXPECT_NE(test::read_file(dir / "a" / "heightmap.png"),
            test::read_file(dir / "b" / "heightmap.png"));
}

}  // namespace
}  // namespace singletrack
