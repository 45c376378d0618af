// Heightmap: the triangle split, normals, and agreement with Bullet's heightfield.
#include "singletrack/heightmap.hpp"

#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "singletrack/world.hpp"

namespace singletrack {
namespace {

Heightmap quad(float h00, float h10, float h01, float h11) {
  Heightmap hm(2, 2, 2.0, 10.0, 20.0);
  hm.set_sample(0, 0, h00);
  hm.set_sample(1, 0, h10);
  hm.set_sample(0, 1, h01);
  hm.set_sample(1, 1, h11);
  return hm;
}

TEST(Heightmap, SamplesSitAtOriginPlusCellSteps) {
  Heightmap hm = quad(1, 2, 3, 4);
  EXPECT_DOUBLE_EQ(hm.height(10, 20), 1);
  EXPECT_DOUBLE_EQ(hm.height(12, 20), 2);
  EXPECT_DOUBLE_EQ(hm.height(10, 22), 3);
  EXPECT_DOUBLE_EQ(hm.height(12, 22), 4);
  EXPECT_DOUBLE_EQ(hm.max_x(), 12);
  EXPECT_DOUBLE_EQ(hm.max_y(), 22);
}

TEST(Heightmap, CellSplitsAlongTheBulletDiagonal) {
  // A twisted quad: only h00 is raised. Split along (1,0)-(0,1), the raised corner's triangle
  // (00, 10, 01) is a tilted plane and the other triangle (10, 01, 11) stays at zero.
  Heightmap hm = quad(4, 0, 0, 0);
  EXPECT_DOUBLE_EQ(hm.height(10.5, 20.5), 4 * (1 - 0.25 - 0.25));  // u = v = 0.25
  EXPECT_DOUBLE_EQ(hm.height(11.6, 21.6), 0.0);                    // u = v = 0.8, upper triangle
  // On the diagonal both triangles agree (zero here).
  EXPECT_NEAR(hm.height(11.0, 21.0), 0.0, 1e-12);
}

TEST(Heightmap, PlaneIsExactEverywhere) {
  Heightmap hm(50, 40, 0.5, -3.0, 7.0);
  for (int r = 0; r < hm.height(); ++r)
    for (int c = 0; c < hm.width(); ++c)
      hm.set_sample(c, r, static_cast<float>(0.1 * (-3.0 + c * 0.5) - 0.2 * (7.0 + r * 0.5)));
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ux(hm.origin_x(), hm.max_x()),
      uy(hm.origin_y(), hm.max_y());
  for (int i = 0; i < 1000; ++i) {
    const double x = ux(rng), y = uy(rng);
    EXPECT_NEAR(hm.height(x, y), 0.1 * x - 0.2 * y, 1e-5);
    const Vec3d n = hm.normal(x, y);
    const double len = std::sqrt(0.01 + 0.04 + 1);
    EXPECT_NEAR(n.x, -0.1 / len, 1e-5);
    EXPECT_NEAR(n.y, 0.2 / len, 1e-5);
    EXPECT_NEAR(n.z, 1 / len, 1e-5);
  }
}

TEST(Heightmap, SmoothNormalIsContinuousAcrossCellEdgesWhileFacetNormalJumps) {
  // A parabola z = x^2 / 10 sampled every metre: the facets kink at every sample.
  Heightmap hm(21, 3, 1.0, -10.0, -1.0);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 21; ++c)
      hm.set_sample(c, r, static_cast<float>((c - 10.0) * (c - 10.0) / 10.0));
  const double eps = 1e-6;
  const Vec3d left = hm.normal(2.0 - eps, 0.0), right = hm.normal(2.0 + eps, 0.0);
  EXPECT_NEAR(left.x, right.x, 1e-5);
  const Vec3d fl = hm.facet_normal(2.0 - eps, 0.0), fr = hm.facet_normal(2.0 + eps, 0.0);
  EXPECT_GT(std::fabs(fl.x - fr.x), 0.05);
  // At a sample the smooth normal is the parabola's: slope 2x/10 = 0.4 at x = 2.
  EXPECT_NEAR(-hm.normal(2.0, 0.0).x / hm.normal(2.0, 0.0).z, 0.4, 1e-6);
}

TEST(Heightmap, OutsideTheGridClampsToTheEdge) {
  Heightmap hm = quad(1, 2, 3, 4);
  EXPECT_FALSE(hm.contains(9.0, 21.0));
  EXPECT_DOUBLE_EQ(hm.height(-100, 20), 1);
  EXPECT_DOUBLE_EQ(hm.height(100, 100), 4);
}

TEST(Heightmap, SurfaceAtPicksTheNearestSample) {
  Heightmap hm(3, 3, 1.0, 0.0, 0.0);
  hm.set_surface(2, 1, 5);
  EXPECT_EQ(hm.surface_at(1.6, 1.4), 5);
  EXPECT_EQ(hm.surface_at(1.4, 1.4), 0);
}

// Bullet's heightfield and Heightmap::height must describe the same surface: rays cast down
// through Bullet hit where height() says, within 1 mm, on a rough terrain with steep cells,
// including points right at the edges of the grid.
TEST(Heightmap, BulletRayCastsAgreeWithHeightWithinOneMillimetre) {
  auto track = std::make_shared<Track>();
  Heightmap& hm = track->heightmap;
  hm = Heightmap(97, 61, 0.25, 123.0, -45.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> noise(-1.5f, 1.5f);
  for (int r = 0; r < hm.height(); ++r)
    for (int c = 0; c < hm.width(); ++c)
      // Steep: up to 3 m between neighbouring samples 0.25 m apart, on a 40 m offset.
      hm.set_sample(c, r, 40.0f + noise(rng) + 0.5f * std::sin(0.3f * float(c)) * float(r % 7));
  World world(track, WorldSettings{});

  std::uniform_real_distribution<double> ux(hm.origin_x(), hm.max_x()),
      uy(hm.origin_y(), hm.max_y());
  // Within a millimetre of the border (but representable in float at these coordinates).
  std::uniform_real_distribution<double> edge(1e-4, 1e-3);
  double worst = 0;
  for (int i = 0; i < 10000; ++i) {
    double x = ux(rng), y = uy(rng);
    // A tenth of the points hug the grid's borders.
    if (i % 10 == 0) x = hm.origin_x() + edge(rng);
    if (i % 10 == 1) x = hm.max_x() - edge(rng);
    if (i % 10 == 2) y = hm.origin_y() + edge(rng);
    if (i % 10 == 3) y = hm.max_y() - edge(rng);
    const auto hit = world.ray_cast(btVector3(btScalar(x), btScalar(y), 100),
                                    btVector3(btScalar(x), btScalar(y), -100));
    ASSERT_TRUE(hit.has_value()) << "no hit at " << x << ", " << y;
    const double err = std::fabs(double(hit->point.z()) -
                                 hm.height(double(hit->point.x()), double(hit->point.y())));
    worst = std::max(worst, err);
  }
  EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace singletrack
