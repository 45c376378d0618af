// make_track as a program: deterministic (the same configuration gives the same bytes) and a
// malformed configuration is a clear error.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace singletrack {
namespace {

namespace fs = std::filesystem;
const fs::path kGenerators = fs::path(SINGLETRACK_SOURCE_CONTENT_DIR) / "generators";

TEST(MakeTrack, TheSameConfigurationGivesTheSameBytes) {
  test::TempDir dir;
  for (const char* kind : {"velodrome", "offroad"}) {
    for (const char* out : {"a", "b"}) {
      const auto r = test::run_process({MAKE_TRACK_PATH, kind, "--config",
                                        (kGenerators / (std::string(kind) + ".toml")).string(),
                                        "--out", (dir / (std::string(kind) + out)).string()});
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    for (const char* f : {"track.glb", "centerline.csv", "layout.toml"})
      EXPECT_EQ(test::read_file(dir / (std::string(kind) + "a") / f),
                test::read_file(dir / (std::string(kind) + "b") / f))
          << kind << " " << f;
  }
}

TEST(MakeTrack, BadConfigurationsAreClearErrors) {
  test::TempDir dir;
  const std::string good = test::read_file(kGenerators / "mountain_road.toml");
  struct Case {
    std::string from, to, expect;
  };
  const std::vector<Case> cases = {
      {"width_m = 4.0", "width_m = -4.0", "road.width_m: must be in"},
      {"width_m = 4.0", "width_m = nan", "road.width_m"},
      {"kind = \"arc\"", "kind = \"spiral\"", "unknown segment kind 'spiral'"},
      {"[terrain]", "[terrain]\nheight_m = 3.0", "terrain.height_m: unknown key"},
      {"cell_m = 0.25", "", "bake.cell_m: missing"},
  };
  for (const Case& c : cases) {
    std::string text = good;
    const auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    test::write_file(dir / "bad.toml", text);
    const auto r =
        test::run_process({MAKE_TRACK_PATH, "mountain_road", "--config",
                           (dir / "bad.toml").string(), "--out", (dir / "out").string()});
    EXPECT_EQ(r.exit_code, 2) << c.expect;
    EXPECT_NE(r.err.find("bad.toml"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  }
  const auto missing =
      test::run_process({MAKE_TRACK_PATH, "velodrome", "--config", (dir / "none.toml").string(),
                         "--out", (dir / "out").string()});
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
}

}  // namespace
}  // namespace singletrack
