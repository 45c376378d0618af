// The Embree probe scene agrees with the Heightmap (and so with Bullet) on the terrain, sees the
// obstacles, and follows the queries with its terrain window.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "singletrack/probe_scene.hpp"
#include "singletrack/procedural.hpp"
#include "singletrack/surfaces.hpp"
#include "singletrack/world.hpp"

namespace singletrack {
namespace {

TEST(ProbeScene, TerrainHeightsAgreeWithTheHeightmapAndBullet) {
  auto track = std::make_shared<Track>();
  Heightmap& hm = track->heightmap;
  hm = Heightmap(97, 61, 0.25, 123.0, -45.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> noise(-1.5f, 1.5f);
  for (int r = 0; r < hm.height(); ++r)
    for (int c = 0; c < hm.width(); ++c) hm.set_sample(c, r, 40.0f + noise(rng));
  ProbeScene probes(*track);
  World world(track, WorldSettings{});
  std::uniform_real_distribution<double> ux(hm.origin_x() + 1e-3, hm.max_x() - 1e-3),
      uy(hm.origin_y() + 1e-3, hm.max_y() - 1e-3);
  double worst_heightmap = 0, worst_bullet = 0;
  for (int i = 0; i < 5000; ++i) {
    const double x = ux(rng), y = uy(rng);
    const auto hit = probes.height_at(x, y);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->kind, ProbeKind::terrain);
    worst_heightmap = std::max(worst_heightmap, std::fabs(hit->point.z - hm.height(x, y)));
    const auto b = world.ray_cast(btVector3(btScalar(x), btScalar(y), 100),
                                  btVector3(btScalar(x), btScalar(y), -100));
    ASSERT_TRUE(b);
    worst_bullet = std::max(worst_bullet, std::fabs(hit->point.z - double(b->point.z())));
  }
  EXPECT_LT(worst_heightmap, 1e-3);
  EXPECT_LT(worst_bullet, 1e-3);
}

TEST(ProbeScene, MeshObstaclesAreSeenAlikeByEmbreeAndBullet) {
  auto track = std::make_shared<Track>(make_procedural_track("flat:size_m=20"));
  auto pyramid = std::make_shared<TriangleMesh>();  // base 2 x 2 m at z = 0, apex 1 m up
  pyramid->vertices = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0, 0, 0, 1};
  pyramid->indices = {0, 2, 1, 0, 3, 2, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
  Obstacle rock;
  rock.shape = ObstacleShape::mesh;
  rock.mesh = pyramid;
  rock.position = {3.0, -2.0, -0.2};
  rock.scale = {1.0, 1.0, 2.0};
  rock.yaw_rad = 0.4;
  rock.surface = SurfaceTable::standard().find("rock")->id;
  track->obstacles.push_back(rock);
  ProbeScene probes(*track);
  World world(track, WorldSettings{});
  // On a face of the pyramid, halfway up: the height falls linearly from the apex.
  for (double f : {0.0, 0.25, 0.5, 0.75}) {
    const double x = 3.0 + f * std::cos(0.4), y = -2.0 + f * std::sin(0.4);
    const auto hit = probes.height_at(x, y);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->kind, ProbeKind::obstacle);
    EXPECT_EQ(SurfaceTable::standard().by_id(hit->surface).name, "rock");
    EXPECT_NEAR(hit->point.z, -0.2 + 2.0 * (1.0 - f), 1e-4) << f;
    const auto b = world.ray_cast(btVector3(btScalar(x), btScalar(y), 10),
                                  btVector3(btScalar(x), btScalar(y), -10));
    ASSERT_TRUE(b);
    EXPECT_NEAR(double(b->point.z()), hit->point.z, 1e-4) << f;
  }
  // Beyond its base, the ground.
  EXPECT_EQ(probes.height_at(5.0, -2.0)->kind, ProbeKind::terrain);
}

TEST(ProbeScene, SeesObstaclesWithTheirSurfaceAndFaceNormal) {
  const Track t = make_procedural_track("wall:distance_m=10,height_m=1.5,angle_deg=90,size_m=100");
  ProbeScene probes(t);
  // Straight at the wall's face from the start.
  const auto hit = probes.cast({{0, 0, 0.5}, {1, 0, 0}, 50});
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->kind, ProbeKind::obstacle);
  EXPECT_NEAR(hit->point.x, 10.0, 1e-4);
  EXPECT_NEAR(hit->normal.x, -1.0, 1e-6);  // facing the ray
  EXPECT_EQ(SurfaceTable::standard().by_id(hit->surface).name, "concrete");
  // The highest surface on top of the wall is the wall's top.
  const auto top = probes.height_at(10.3, 0.0);
  ASSERT_TRUE(top);
  EXPECT_EQ(top->kind, ProbeKind::obstacle);
  EXPECT_NEAR(top->point.z, 1.5, 1e-4);
  // Beside it, the ground.
  EXPECT_NEAR(probes.height_at(5.0, 0.0)->point.z, 0.0, 1e-6);
}

TEST(ProbeScene, BatchesGiveTheSameHitsAsSingleRays) {
  const Track t = make_procedural_track("ramp:distance_m=5,angle_deg=20,height_m=1,size_m=60");
  ProbeScene probes(t);
  std::vector<ProbeRay> rays;
  for (int i = 0; i < 16; ++i) rays.push_back({{0.5 * i, 0.3, 5.0}, {0, 0, -1}, 10});
  std::vector<std::optional<ProbeHit>> hits;
  probes.cast_many(rays, hits);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const auto one = probes.cast(rays[i]);
    ASSERT_EQ(bool(one), bool(hits[i]));
    EXPECT_DOUBLE_EQ(one->point.z, hits[i]->point.z);
    EXPECT_NEAR(one->point.z, t.heightmap.height(rays[i].origin.x, rays[i].origin.y), 1e-4);
  }
}

TEST(ProbeScene, TheTerrainWindowFollowsTheQueries) {
  const Track t = make_procedural_track("incline:grade_pct=5");  // 2001 x 2001 samples
  ProbeScene probes(t);
  const auto down = [&](double x, double y) {  // a ray, which needs the Embree terrain there
    return probes.cast({{x, y, 200.0}, {0, 0, -1}, 400.0});
  };
  const int before = probes.window_builds();
  EXPECT_NEAR(down(0.0, 0.0)->point.z, 0.0, 1e-4);
  EXPECT_NEAR(down(900.0, -800.0)->point.z, 45.0, 1e-3);
  EXPECT_GT(probes.window_builds(), before);
  EXPECT_NEAR(down(-950.0, 950.0)->point.z, -47.5, 1e-3);
  // Height queries need no window: they read the grid.
  const int builds = probes.window_builds();
  EXPECT_NEAR(probes.height_at(950.0, -950.0)->point.z, 47.5, 1e-3);
  EXPECT_EQ(probes.window_builds(), builds);
}

TEST(ProbeScene, HeightQueriesAgreeWithRaysOnTerrainAndObstacles) {
  // The grid lookup plus obstacle rays answers as a vertical ray through the whole scene does.
  const Track t = make_procedural_track("wall:distance_m=10,height_m=1.5,angle_deg=60,size_m=60");
  ProbeScene probes(t);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-25.0, 25.0);
  for (int i = 0; i < 2000; ++i) {
    const double x = u(rng), y = u(rng);
    const auto h = probes.height_at(x, y);
    const auto r = probes.cast({{x, y, 50.0}, {0, 0, -1}, 100.0});
    ASSERT_TRUE(h && r);
    EXPECT_EQ(h->kind, r->kind) << x << ", " << y;
    EXPECT_NEAR(h->point.z, r->point.z, 1e-4) << x << ", " << y;
    EXPECT_EQ(h->surface, r->surface);
  }
}

}  // namespace
}  // namespace singletrack
