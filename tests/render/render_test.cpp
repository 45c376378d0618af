// The real window, under Xvfb + llvmpipe: `singletrack --frames N --screenshot` renders, and the
// images show what play shows -- sky above the horizon, the track's colours, the bike and rider
// near the centre of the 3rd-person view, the HUD -- the same frame every time.
#include <gtest/gtest.h>
#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>

#include "display.hpp"
#include "singletrack/surfaces.hpp"
#include "singletrack/track.hpp"
#include "test_support.hpp"

namespace singletrack {
namespace {

struct Image {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const {
    return &rgb[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 3];
  }
};

Image read_png(const std::filesystem::path& p) {
  Image img;
  int n = 0;
  unsigned char* px = stbi_load(p.string().c_str(), &img.w, &img.h, &n, 3);
  if (!px) return img;
  img.rgb.assign(px, px + std::size_t(img.w) * std::size_t(img.h) * 3);
  stbi_image_free(px);
  return img;
}

// Renders `frames` frames and reads the last one.
Image render(const test::TempDir& dir, const std::string& name, std::vector<std::string> args,
             int frames = 40) {
  std::vector<std::string> argv = {SINGLETRACK_PATH, "--frames", std::to_string(frames),
                                   "--screenshot", (dir / (name + ".png")).string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const auto r = test::run_process(argv);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return read_png(dir / (name + ".png"));
}

// Mean absolute difference over a box (fractions of the image), 0..255.
double difference(const Image& a, const Image& b, double x0, double y0, double x1, double y1) {
  double sum = 0;
  long n = 0;
  for (int y = int(y0 * a.h); y < int(y1 * a.h); ++y)
    for (int x = int(x0 * a.w); x < int(x1 * a.w); ++x, ++n)
      for (int c = 0; c < 3; ++c) sum += std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c]));
  return n ? sum / (3.0 * double(n)) : 0;
}

class Render : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::ensure_display()) GTEST_FAIL() << "no display and Xvfb cannot start";
    setenv("XDG_CONFIG_HOME", dir.path().c_str(), 1);  // the player's config copy goes here
    setenv("XDG_DATA_HOME", dir.path().c_str(), 1);    // and the runs it keeps
#if defined(__SANITIZE_ADDRESS__)
    // The sanitizer build still checks every access of the player, but not its leaks: once
    // glfwTerminate has unloaded Mesa's driver, LeakSanitizer cannot scan the driver's own
    // globals and reports what they hold as leaks "from an unknown module" (112 bytes).
    setenv("ASAN_OPTIONS", "detect_leaks=0", 1);
#endif
  }
  test::TempDir dir;
};

// 15 frames (a quarter of a second): the chase camera is behind the bike from the first, and the
// three renders (full, no bike, no HUD) are of the same instant. At 40 frames the three took
// 37 s of the release suite and 42 s of the sanitizer suite on the 2-core machine.
constexpr int kPictureFrames = 15;

TEST_F(Render, VelodromeFrameShowsSkyTrackBikeAndHud) {
  const Image img =
      render(dir, "full", {"--track", "velodrome", "--vehicle", "bicycle"}, kPictureFrames);
  ASSERT_EQ(img.w, 1280);
  ASSERT_EQ(img.h, 720);
  // Not blank: the pixels vary.
  double mean = 0, var = 0;
  for (unsigned char v : img.rgb) mean += v;
  mean /= double(img.rgb.size());
  for (unsigned char v : img.rgb) var += (v - mean) * (v - mean);
  EXPECT_GT(std::sqrt(var / double(img.rgb.size())), 20.0);
  // Sky above the horizon: the top rows' centre is blue over red.
  const unsigned char* sky = img.at(img.w / 2, img.h / 6);
  EXPECT_GT(sky[2], sky[0] + 20);
  // The track's colours in the lower half: grey concrete and the red sprinter's line.
  long grey = 0, red = 0;
  for (int y = img.h / 2; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x) {
      const unsigned char* p = img.at(x, y);
      grey += std::abs(p[0] - p[1]) < 12 && std::abs(p[1] - p[2]) < 12 && p[0] > 120;
      red += p[0] > 150 && p[1] < 80 && p[2] < 80;
    }
  EXPECT_GT(grey, img.w * img.h / 10);
  EXPECT_GT(red, 500);
  // The bike and rider near the centre: a render without them differs there, not in the sky.
  const Image no_bike =
      render(dir, "no_bike", {"--track", "velodrome", "--vehicle", "bicycle", "--hide-bike"},
             kPictureFrames);
  EXPECT_GT(difference(img, no_bike, 0.45, 0.4, 0.55, 0.8), 15.0);
  EXPECT_LT(difference(img, no_bike, 0.4, 0.0, 0.6, 0.15), 1.0);
  // The HUD: top left.
  const Image no_hud =
      render(dir, "no_hud", {"--track", "velodrome", "--vehicle", "bicycle", "--hide-hud"},
             kPictureFrames);
  EXPECT_GT(difference(img, no_hud, 0.0, 0.0, 0.22, 0.2), 10.0);
  EXPECT_LT(difference(img, no_hud, 0.4, 0.35, 0.6, 0.85), 1.0);
}

// The start menu (--menu with --frames for its picture): the ride's choices, Ride and Quit, and
// the replays kept, newest first -- two kept runs add their two buttons below the choices.
TEST_F(Render, TheStartMenuListsTheKeptReplays) {
  const Image none = render(dir, "menu_none", {"--menu"}, 5);
  ASSERT_EQ(none.w, 1280);
  const auto replays = dir / "singletrack" / "replays";
  std::filesystem::create_directories(replays);
  for (const char* stamp : {"20261220-101010", "20261221-111111"})
    std::ofstream(replays / (std::string("run-") + stamp + ".replay")) << "kept";
  const Image two = render(dir, "menu_two", {"--menu"}, 5);
  // The menu window is centred; the list grows it at its bottom and top alike, so the two
  // pictures differ in a band around the middle and not in the corners.
  EXPECT_GT(difference(none, two, 0.3, 0.1, 0.7, 0.9), 2.0);
  EXPECT_LT(difference(none, two, 0.0, 0.0, 0.1, 0.1), 0.5);
  // Button-blue pixels below the title bar (the rows holding a run of 250 of them): the radio
  // buttons, Ride and Quit in both, and a button 220 pixels wide for each replay kept.
  const auto button_pixels = [](const Image& img) {
    long total = 0;
    for (int y = 0; y < img.h; ++y) {
      int run = 0, longest = 0, in_row = 0;
      for (int x = 0; x < img.w; ++x) {
        const unsigned char* p = img.at(x, y);
        const bool blue = p[2] > 90 && p[2] > p[0] + 50 && p[0] < 80;
        run = blue ? run + 1 : 0;
        longest = std::max(longest, run);
        in_row += blue;
      }
      if (longest < 250) total += in_row;
    }
    return total;
  };
  EXPECT_GT(button_pixels(two), button_pixels(none) + 3000);
  // A menu cannot open over a scripted ride or a replay.
  const auto misuse = test::run_process({SINGLETRACK_PATH, "--menu", "--replay", "x.replay"});
  EXPECT_EQ(misuse.exit_code, 2);
  EXPECT_NE(misuse.err.find("--menu"), std::string::npos) << misuse.err;
}

TEST_F(Render, TheDebugOverlayDrawsOverTheScene) {
  const Image plain = render(dir, "plain", {"--track", "velodrome", "--vehicle", "bicycle"}, 20);
  const Image debug =
      render(dir, "debug", {"--track", "velodrome", "--vehicle", "bicycle", "--debug-overlay"}, 20);
  EXPECT_GT(difference(plain, debug, 0.0, 0.65, 0.35, 1.0), 10.0);  // graphs, bottom left
  EXPECT_GT(difference(plain, debug, 0.4, 0.5, 0.6, 0.95), 0.5);  // contacts and forces at the bike
}

TEST_F(Render, TheSameFrameTwiceIsTheSameImage) {
  const Image a = render(dir, "a", {"--track", "velodrome", "--vehicle", "bicycle"}, 20);
  const Image b = render(dir, "b", {"--track", "velodrome", "--vehicle", "bicycle"}, 20);
  ASSERT_FALSE(a.rgb.empty());
  EXPECT_EQ(a.rgb, b.rgb);
}

TEST_F(Render, EveryGeneratedTrackAndAHeightmapOnlyTrackRender) {
  for (const auto& [track, vehicle] : std::vector<std::pair<std::string, std::string>>{
           {"mountain_road", "bicycle"}, {"offroad", "motocross"}, {"hills", "motocross"}}) {
    const Image img =
        render(dir, track,
               {"--track", track, "--vehicle", vehicle, "--width", "640", "--height", "360"}, 10);
    ASSERT_EQ(img.w, 640) << track;
    const unsigned char* sky = img.at(img.w / 2, 5);
    EXPECT_GT(sky[2], sky[0]) << track;
    // Something other than sky in the lower half (the ground).
    const unsigned char* ground = img.at(img.w / 4, img.h - 5);
    EXPECT_FALSE(ground[2] > ground[0] + 40 && ground[2] > 180) << track;
  }
}

// Every run is recorded and kept; watching it re-simulates it with the replay line on the HUD,
// and the frame shows the same ride (the bike where the run had it).
TEST_F(Render, ARunIsKeptAndWatchedAsAReplay) {
  // A small window: the comparison is of scenes, and llvmpipe's time goes with the pixels.
  const std::vector<std::string> size = {"--width", "640", "--height", "360"};
  std::vector<std::string> ride_args = {"--track", "velodrome", "--vehicle", "bicycle"};
  ride_args.insert(ride_args.end(), size.begin(), size.end());
  const Image ride = render(dir, "ride", ride_args, 90);
  const auto folder = dir.path() / "singletrack" / "replays";
  std::vector<std::filesystem::path> kept;
  for (const auto& e : std::filesystem::directory_iterator(folder)) kept.push_back(e.path());
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].extension(), ".replay");
  std::vector<std::string> watch_args = {"--replay", kept[0].string()};
  watch_args.insert(watch_args.end(), size.begin(), size.end());
  const Image watch = render(dir, "watch", watch_args, 90);
  // The same ride at the same time, so the same scene away from the HUD's lines.
  EXPECT_LT(difference(ride, watch, 0.3, 0.3, 0.7, 0.9), 2.0);
  // The replay line (top right) differs from the ride's HUD there.
  EXPECT_GT(difference(ride, watch, 0.4, 0.06, 0.99, 0.11), 3.0);
  const auto bad = test::run_process(
      {SINGLETRACK_PATH, "--replay", (dir / "none.replay").string(), "--frames", "1"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("none.replay"), std::string::npos) << bad.err;
}

// A border from surface `a` to surface `b` on a track's surface map: where, and which way one
// crosses it from a to b (+x, -x, +y or -y).
struct Border {
  double x = 0, y = 0;
  int dx = 0, dy = 0;
};

// A border that runs straight enough: every line across it within +-2 m crosses from a to b
// once within +-3 m, over ground without bumps (no tree or stone in the way).
std::optional<Border> find_border(const Heightmap& hm, int a, int b) {
  const int k = std::max(2, int(std::lround(3.0 / hm.cell_m()))),
            lines = std::max(1, int(std::lround(2.0 / hm.cell_m())));
  for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
    // Sample i along the crossing, j along the border, from (c, r).
    const auto at = [&](int c, int r, int i, int j) {
      return hm.surface(c + i * dx + j * dy, r + i * dy + j * dx);
    };
    const auto crosses_once = [&](int c, int r, int j) {
      if (at(c, r, -k, j) != a || at(c, r, k, j) != b) return false;
      int changes = 0;
      for (int i = -k; i < k; ++i) {
        const int s = at(c, r, i, j);
        if (s != a && s != b) return false;
        changes += s != at(c, r, i + 1, j);
      }
      return changes == 1;
    };
    const int margin = k + lines;
    for (int r = margin; r < hm.height() - margin; r += 3)
      for (int c = margin; c < hm.width() - margin; c += 1) {
        if (at(c, r, -1, 0) != a || at(c, r, 0, 0) != b) continue;
        // Flat ground: the light falls the same everywhere (a crease or a bump would shade the
        // colour across the border), the normals within 4 deg of the middle's.
        const auto normal = [&](int i, int j) {
          return hm.facet_normal(hm.origin_x() + (c + i * dx + j * dy) * hm.cell_m(),
                                 hm.origin_y() + (r + i * dy + j * dx) * hm.cell_m());
        };
        const Vec3d middle = normal(0, 0);
        bool ok = true;
        for (int j = -lines; j <= lines && ok; ++j) {
          ok = crosses_once(c, r, j);
          for (int i = -k; i <= k && ok; ++i) {
            const Vec3d n = normal(i, j);
            ok = n.x * middle.x + n.y * middle.y + n.z * middle.z > std::cos(4 * 3.14159265 / 180);
          }
        }
        if (!ok) continue;
        // Half a sample back towards a: between the last a and the first b.
        return Border{hm.origin_x() + (c - 0.5 * dx) * hm.cell_m(),
                      hm.origin_y() + (r - 0.5 * dy) * hm.cell_m(), dx, dy};
      }
  }
  return std::nullopt;
}

// The colour along a line of pixels, as how far it has gone from the first pixel's colour
// towards the last's (0 .. 1 when monotonic), smoothed over 9 px against the textures' grain.
// Also returns the two ends' colour difference (0..255).
std::vector<double> ramp(const std::vector<const unsigned char*>& px, double& contrast) {
  std::vector<std::array<double, 3>> smooth;
  for (std::size_t i = 0; i < px.size(); ++i) {
    std::array<double, 3> sum{};
    int n = 0;
    for (std::size_t j = i >= 4 ? i - 4 : 0; j <= i + 4 && j < px.size(); ++j, ++n)
      for (int ch = 0; ch < 3; ++ch) sum[std::size_t(ch)] += px[j][ch];
    for (double& v : sum) v /= n;
    smooth.push_back(sum);
  }
  const auto& first = smooth.front();
  const auto& last = smooth.back();
  double d2 = 0;
  for (int ch = 0; ch < 3; ++ch) d2 += std::pow(last[std::size_t(ch)] - first[std::size_t(ch)], 2);
  contrast = std::sqrt(d2);
  std::vector<double> f;
  for (const auto& c : smooth) {
    double dot = 0;
    for (int ch = 0; ch < 3; ++ch)
      dot += (c[std::size_t(ch)] - first[std::size_t(ch)]) *
             (last[std::size_t(ch)] - first[std::size_t(ch)]);
    f.push_back(d2 > 0 ? dot / d2 : 0);
  }
  return f;
}

// The ground's surfaces blend at their borders (content/render.toml, ground.blend_width_m): seen
// from straight above, the colour across a dirt/grass border -- of the offroad track (a baked
// mesh, each of its triangles one material) and of the hills (a heightmap-only track, drawn as
// chunks) -- changes monotonically over a good part of a metre, with no hard step, on every line
// through it; and the same frame twice is the same image.
TEST_F(Render, GroundSurfacesBlendAcrossTheirBorders) {
  const auto& surfaces = SurfaceTable::standard();
  const int dirt = surfaces.find("dirt")->id, grass = surfaces.find("grass")->id;
  for (const char* name : {"offroad", "hills"}) {
    const Track track = resolve_track(name, ".", "test", "track");
    const std::optional<Border> border = find_border(track.heightmap, dirt, grass);
    ASSERT_TRUE(border) << name << " has a dirt/grass border";
    // 5 m above the border, looking down (the image's up is +y, its right +x): 125 px a metre
    // in a 1280 x 720 image with the 60 deg field of view.
    const double h = 5.0, z = track.heightmap.height(border->x, border->y);
    const double px_per_m = 360 / (h * std::tan(30 * 3.14159265358979 / 180));
    char view[160];
    std::snprintf(view, sizeof view, "%.3f,%.3f,%.3f,%.3f,%.3f,%.3f", border->x, border->y, z + h,
                  border->x, border->y, z);
    const std::vector<std::string> args = {"--track", name, "--vehicle",   "motocross",
                                           "--view",  view, "--hide-bike", "--hide-hud"};
    const Image img = render(dir, name, args, 3);
    ASSERT_EQ(img.w, 1280);
    const int half = int(2.5 * px_per_m);  // +-2.5 m across the border
    for (const int off : {-180, -60, 0, 60, 180}) {
      // The pixels from the dirt side to the grass side, `off` along the border.
      std::vector<const unsigned char*> line;
      for (int i = -half; i <= half; ++i) {
        const int x = img.w / 2 + i * border->dx + off * border->dy,
                  y = img.h / 2 - i * border->dy - off * border->dx;  // rows grow downwards
        line.push_back(img.at(x, y));
      }
      double contrast = 0;
      const std::vector<double> f = ramp(line, contrast);
      ASSERT_GT(contrast, 25) << name << " " << off << ": dirt, then grass";
      // No pixel-to-pixel jump of more than a tenth of the way (an unblended border jumps all
      // of it between two pixels); the ramp from 10 % to 90 % at least half a metre long and
      // monotonic, never back by more than a tenth (outside it the textures' grain varies).
      double biggest_step = 0;
      for (std::size_t i = 1; i < f.size(); ++i)
        biggest_step = std::max(biggest_step, std::fabs(f[i] - f[i - 1]));
      // The ramp: from the last pixel at 10 % or below before the first at 90 % or above.
      int from = 0, to = int(f.size()) - 1;
      for (int i = 0; i < int(f.size()); ++i)
        if (f[std::size_t(i)] >= 0.9) {
          to = i;
          break;
        }
      for (int i = to; i >= 0; --i)
        if (f[std::size_t(i)] <= 0.1) {
          from = i;
          break;
        }
      double furthest = 0.1;
      for (int i = from; i <= to; ++i) {
        furthest = std::max(furthest, f[std::size_t(i)]);
        EXPECT_GT(f[std::size_t(i)], furthest - 0.1) << name << " " << off << " at " << i;
      }
      EXPECT_LT(biggest_step, 0.1) << name << " " << off;
      EXPECT_GT(to - from, int(0.5 * px_per_m)) << name << " " << off << ": a ramp of 0.5 m";
    }
    const Image again = render(dir, std::string(name) + "_again", args, 3);
    EXPECT_EQ(img.rgb, again.rgb) << name;
  }
}
// --view places a fixed camera; six finite numbers, eye and target apart.
TEST_F(Render, AFixedViewIsCheckedAndHoldsStill) {
  const std::vector<std::string> base = {"--track",    "velodrome", "--vehicle",     "bicycle",
                                         "--hide-hud", "--view",    "0,-60,15,0,0,0"};
  const Image a = render(dir, "fixed_a", base, 5);
  const Image b = render(dir, "fixed_b", base, 40);
  // The bike rides on; the camera stays: the sky and the stands are the same.
  EXPECT_LT(difference(a, b, 0.0, 0.0, 1.0, 0.2), 1.0);
  for (const char* bad : {"1,2,3", "1,2,3,4,5,nan", "1,2,3,1,2,3"}) {
    const auto r = test::run_process({SINGLETRACK_PATH, "--view", bad, "--frames", "1"});
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--view"), std::string::npos) << bad << ": " << r.err;
  }
}

// --bench-frames prints the per-frame figures and exits; the draw calls and triangles (counts,
// not times) are within the goal of 200 calls and 1 M triangles on every track.
TEST_F(Render, BenchFramesPrintsTheFiguresWithinTheGoal) {
  for (const auto& [track, vehicle] : {std::pair{"velodrome", "bicycle"},
                                       {"mountain_road", "bicycle"},
                                       {"offroad", "motocross"}}) {
    const auto r = test::run_process(
        {SINGLETRACK_PATH, "--track", track, "--vehicle", vehicle, "--bench-frames", "3"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    double sim_ms = -1, draw_ms = -1, calls = -1, triangles = -1;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);) {
      std::sscanf(line.c_str(), "cpu per frame: simulation %lf ms, culling + submission %lf ms",
                  &sim_ms, &draw_ms);
      std::sscanf(line.c_str(), "draw calls per frame: %lf", &calls);
      std::sscanf(line.c_str(), "triangles per frame: %lf", &triangles);
    }
    EXPECT_GT(sim_ms, 0) << track << "\n" << r.out;
    EXPECT_GT(draw_ms, 0) << track;
    EXPECT_GT(calls, 10) << track;  // sky, terrain, the bike's parts, the rider, the HUD
    EXPECT_LE(calls, 200) << track;
    EXPECT_GT(triangles, 10000) << track;
    EXPECT_LE(triangles, 1e6) << track;
  }
}

TEST_F(Render, BadArgumentsAreClearErrors) {
  const auto r = test::run_process({SINGLETRACK_PATH, "--track", "no_such_track", "--frames", "1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no_such_track"), std::string::npos) << r.err;
  const auto s = test::run_process({SINGLETRACK_PATH, "--screenshot", "x.png"});
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_NE(s.err.find("--frames"), std::string::npos) << s.err;
  // The assist is a level from 0 (off) to 1.
  const auto a = test::run_process({SINGLETRACK_PATH, "--assist", "1.5", "--frames", "1"});
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_NE(a.err.find("--assist"), std::string::npos) << a.err;
  const auto off = test::run_process(
      {SINGLETRACK_PATH, "--assist", "0", "--track", "velodrome", "--frames", "2"});
  EXPECT_EQ(off.exit_code, 0) << off.err;
}

}  // namespace
}  // namespace singletrack
