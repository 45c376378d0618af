// The ground's splat map without a GPU: each texel's weights are the shares of the surfaces in a
// box blend_width wide around it, so a border becomes a monotonic ramp that wide, a grid's
// staircase border a smooth one, and the weights add up to one; the commonest surfaces get the
// slots; large grids are averaged down; the render settings file is checked.
#include "scene/splat_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "singletrack/error.hpp"
#include "test_support.hpp"

namespace singletrack::render {
namespace {

constexpr std::uint8_t kDirt = 6, kGrass = 5;

// A 40 m square at 0.5 m: dirt where x < border(y), grass beyond.
template <class Border>
Heightmap two_surfaces(Border border) {
  Heightmap hm(81, 81, 0.5, -20, -20);
  for (int r = 0; r < hm.height(); ++r)
    for (int c = 0; c < hm.width(); ++c) {
      const double x = hm.origin_x() + c * hm.cell_m(), y = hm.origin_y() + r * hm.cell_m();
      hm.set_surface(c, r, x < border(y) ? kDirt : kGrass);
    }
  return hm;
}

TEST(SplatMap, AStraightBorderBecomesAMonotonicRampAsWideAsTheBlend) {
  const Heightmap hm = two_surfaces([](double) { return 0.0; });
  for (const double blend : {1.0, 2.0, 4.0}) {
    const SplatMap m(hm, blend);
    const int grass = m.slot_of(kGrass), dirt = m.slot_of(kDirt);
    ASSERT_GE(grass, 0);
    ASSERT_GE(dirt, 0);
    double last = -1, x10 = 0, x90 = 0;
    for (double x = -10; x <= 10; x += 0.01) {
      const double w = m.weight_at(grass, x, 3.3);
      EXPECT_GE(w, last - 1e-12) << x;  // never back towards dirt
      if (last < 0.1 && w >= 0.1) x10 = x;
      if (last < 0.9 && w >= 0.9) x90 = x;
      last = w;
      EXPECT_NEAR(w + m.weight_at(dirt, x, 3.3), 1.0, 2.5 / 255) << x;
    }
    EXPECT_NEAR(m.weight_at(grass, -8, 0), 0.0, 1e-12);
    EXPECT_NEAR(m.weight_at(grass, 8, 0), 1.0, 1e-12);
    // A box of (2k+1) texels ramps over that width; 10-90 % is 80 % of it (plus the filter's
    // interpolation), about the blend width.
    EXPECT_NEAR(x90 - x10, 0.8 * blend, 0.5) << blend;
  }
}

TEST(SplatMap, AGridStaircaseBorderBlendsSmoothly) {
  // The teeth of a diagonal border on a 1 m grid: each metre of y steps the border by a metre.
  const auto staircase = [](double y) { return std::floor(y); };
  const Heightmap hm = two_surfaces(staircase);
  const SplatMap sharp(hm, 0.0), blended(hm, 1.5);
  const int grass = blended.slot_of(kGrass);
  // Along the border's mean line (x = y - 0.5) the weight stays near one half once blended; the
  // unblended map jumps from surface to surface.
  double spread_sharp = 0, spread_blended = 0;
  for (double y = -5; y <= 5; y += 0.05) {
    spread_sharp = std::max(spread_sharp, std::fabs(sharp.weight_at(grass, y - 0.5, y) - 0.5));
    spread_blended =
        std::max(spread_blended, std::fabs(blended.weight_at(grass, y - 0.5, y) - 0.5));
  }
  EXPECT_GT(spread_sharp, 0.35);
  EXPECT_LT(spread_blended, 0.2);
}

TEST(SplatMap, TheCommonestSurfacesGetTheSlotsAndEveryTexelSumsToOne) {
  Heightmap hm(50, 50, 1.0, 0, 0);
  for (int r = 0; r < 50; ++r)
    for (int c = 0; c < 50; ++c)
      hm.set_surface(c, r, std::uint8_t(c < 30 ? kGrass : c < 45 ? kDirt : (r + c) % 10));
  const SplatMap m(hm, 2.0);
  ASSERT_EQ(int(m.slot_surfaces().size()), SplatMap::kSlots);  // ten kinds, eight slots
  EXPECT_EQ(m.slot_surfaces()[0], kGrass);
  EXPECT_EQ(m.slot_surfaces()[1], kDirt);
  EXPECT_EQ(m.slot_of(200), -1);  // not on the map
  // Where only slotted surfaces are, the weights add up to one (to the textures' 8 bits).
  for (int j = 0; j < 50; ++j)
    for (int i = 0; i < 25; ++i) {
      double sum = 0;
      for (int s = 0; s < SplatMap::kSlots; ++s) sum += m.weight(s, i, j);
      EXPECT_NEAR(sum, 1.0, 4.0 / 255) << i << "," << j;
    }
  EXPECT_EQ(m.layer(0).size(), std::size_t(50 * 50 * 4));
}

TEST(SplatMap, LargeGridsAreAveragedDown) {
  Heightmap hm(2 * SplatMap::kMaxTexels + 10, 8, 0.25, 100, -3);
  const SplatMap m(hm, 1.0);
  EXPECT_LE(m.width(), SplatMap::kMaxTexels);
  EXPECT_EQ(m.width(), (hm.width() + 2) / 3);
  EXPECT_DOUBLE_EQ(m.texel_m(), 0.75);
  EXPECT_DOUBLE_EQ(m.origin_x(), 100.25);  // the middle of the first three samples
  EXPECT_DOUBLE_EQ(m.weight(0, 0, 0), 1.0);
}

TEST(SplatMap, TheRenderSettingsFileIsChecked) {
  const GroundBlend shipped = shipped_ground_blend();
  EXPECT_GT(shipped.blend_width_m, 0.5);
  EXPECT_GT(shipped.ground_tolerance_m, 0.0);
  const test::TempDir dir;
  const auto write = [&](const std::string& text) {
    std::ofstream(dir / "render.toml") << text;
    return dir / "render.toml";
  };
  const auto error = [&](const std::string& text) {
    try {
      load_ground_blend(write(text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("[ground]\nblend_width_m = -1.0\nground_tolerance_m = 0.1\n")
                .find("ground.blend_width_m"),
            std::string::npos);
  EXPECT_NE(error("[ground]\nblend_width_m = nan\nground_tolerance_m = 0.1\n")
                .find("ground.blend_width_m"),
            std::string::npos);
  EXPECT_NE(error("[ground]\nblend_width_m = 1.0\n").find("ground_tolerance_m"), std::string::npos);
  EXPECT_NE(error("[ground]\nblend_width_m = 1.0\nground_tolerance_m = 0.1\nblur = 2\n")
                .find("ground.blur"),
            std::string::npos);
  EXPECT_NE(error("[ground\n").find("render.toml"), std::string::npos);
}

}  // namespace
}  // namespace singletrack::render
