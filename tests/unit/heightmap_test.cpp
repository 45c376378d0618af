// Heightmap: the triangle split, normals, and agreement with Bullet's heightfield.
#include "singletrack/heightmap.hpp"

#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "singletrack/content_tables.hpp"
#include "singletrack/environment.hpp"
#include "singletrack/procedural.hpp"
#include "singletrack/vehicle.hpp"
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

// Rays straight at the heightfield (no obstacles: WorldSettings::direct_terrain_rays) hit what
// Bullet's rayTest hits, bit for bit: the point, the normal and the fraction, on a rough grid,
// for rays steep and shallow, ending short of the ground, and starting or ending off the grid;
// with an obstacle on the track the cast goes through rayTest again.
TEST(Heightmap, DirectTerrainRaysHitWhatBulletsRayTestHits) {
  auto track = std::make_shared<Track>();
  Heightmap& hm = track->heightmap;
  hm = Heightmap(65, 49, 0.5, -10.0, 20.0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> noise(-0.8f, 0.8f);
  for (float& h : hm.samples()) h = 3.0f + noise(rng);
  WorldSettings direct, bullet;
  bullet.direct_terrain_rays = false;
  World fast(track, direct), plain(track, bullet);
  std::uniform_real_distribution<double> ux(hm.origin_x() - 3, hm.max_x() + 3),
      uy(hm.origin_y() - 3, hm.max_y() + 3), tilt(-1.5, 1.5), length(0.5, 8.0);
  int hits = 0, misses = 0;
  for (int i = 0; i < 20000; ++i) {
    const btVector3 from(btScalar(ux(rng)), btScalar(uy(rng)), btScalar(3.0 + length(rng)));
    const btVector3 to =
        from + btVector3(btScalar(tilt(rng)), btScalar(tilt(rng)), -btScalar(length(rng)));
    const auto a = fast.ray_cast(from, to), b = plain.ray_cast(from, to);
    ASSERT_EQ(a.has_value(), b.has_value()) << "ray " << i;
    if (!a) {
      ++misses;
      continue;
    }
    ++hits;
    ASSERT_EQ(a->fraction, b->fraction) << "ray " << i;
    for (int k = 0; k < 3; ++k) {
      ASSERT_EQ(a->point[k], b->point[k]) << "ray " << i;
      ASSERT_EQ(a->normal[k], b->normal[k]) << "ray " << i;
    }
    ASSERT_EQ(a->object, &fast.terrain_object());
    ASSERT_EQ(b->object, &plain.terrain_object());
  }
  EXPECT_GT(hits, 5000);
  EXPECT_GT(misses, 2000);

  // An obstacle: a ray onto it hits it (rayTest again), not the terrain beneath.
  auto walled = std::make_shared<Track>(
      make_procedural_track("wall:distance_m=5,height_m=1.5,angle_deg=90,size_m=40,length_m=20"));
  World with_wall(walled, direct);
  bool hit_wall = false;
  for (double x = 0; x <= 10; x += 0.25) {
    const auto h =
        with_wall.ray_cast(btVector3(btScalar(x), 0, 10), btVector3(btScalar(x), 0, -10));
    ASSERT_TRUE(h.has_value());
    hit_wall = hit_wall || h->object != &with_wall.terrain_object();
  }
  EXPECT_TRUE(hit_wall);
}

// The highest sample under a rectangle bounds every terrain point there: checked against
// height() on a rough grid, rectangles inside, across cell edges and hanging off the grid.
TEST(Heightmap, MaxHeightInBoundsTheTerrainUnderARectangle) {
  Heightmap hm(40, 30, 0.25, -2.0, 3.0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> noise(-0.5f, 0.5f);
  for (int r = 0; r < hm.height(); ++r)
    for (int c = 0; c < hm.width(); ++c) hm.set_sample(c, r, noise(rng));
  EXPECT_FLOAT_EQ(hm.max_height_in(-100, -100, 100, 100), hm.max_height());
  std::uniform_real_distribution<double> ux(hm.origin_x() - 1.0, hm.max_x() + 1.0),
      uy(hm.origin_y() - 1.0, hm.max_y() + 1.0), size(0.0, 1.5), f(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const double x0 = ux(rng), y0 = uy(rng), x1 = x0 + size(rng), y1 = y0 + size(rng);
    const float top = hm.max_height_in(x0, y0, x1, y1);
    double highest = -1e9;
    for (int k = 0; k < 50; ++k)
      highest = std::max(highest, hm.height(x0 + f(rng) * (x1 - x0), y0 + f(rng) * (y1 - y0)));
    EXPECT_GE(double(top), highest - 1e-6) << x0 << " " << y0;
  }
  // A single cell's rectangle: its own four corners, not its neighbours'.
  Heightmap q = quad(1, 2, 3, 4);
  EXPECT_FLOAT_EQ(q.max_height_in(10.5, 20.5, 11.5, 21.5), 4.0f);
}

// A box falling onto the terrain: high above it the narrow phase is skipped (a 5 m spike in a
// corner makes the terrain's bounding box, and so the broadphase pair, span the whole fall),
// near it the narrow phase runs, and the box lands and rests on a plateau above the flat.
TEST(Heightmap, ABoxFallingOverTheTerrainStillLandsOnIt) {
  auto track = std::make_shared<Track>();
  track->heightmap = Heightmap(41, 41, 0.25, -5.0, -5.0);
  for (int r = 17; r <= 23; ++r)  // a 1.5 m plateau, 0.3 m up, under the box
    for (int c = 17; c <= 23; ++c) track->heightmap.set_sample(c, r, 0.3f);
  track->heightmap.set_sample(0, 0, 5.0f);
  World world(track, WorldSettings{});
  btBoxShape shape(btVector3(0.2f, 0.2f, 0.2f));
  btRigidBody::btRigidBodyConstructionInfo info(1.0f, nullptr, &shape, btVector3(0.1f, 0.1f, 0.1f));
  info.m_startWorldTransform.setOrigin(btVector3(0, 0, 1.5f));
  btRigidBody box(info);
  box.setActivationState(DISABLE_DEACTIVATION);
  world.dynamics().addRigidBody(&box);
  const auto contacts = [&] {
    int n = 0;
    btDispatcher* d = world.dynamics().getDispatcher();
    for (int i = 0; i < d->getNumManifolds(); ++i)
      n += d->getManifoldByIndexInternal(i)->getNumContacts();
    return n;
  };
  for (int i = 0; i < 960; ++i) world.dynamics().stepSimulation(1.0f / 240, 1, 1.0f / 240);
  EXPECT_GT(contacts(), 0) << "the box never met the ground";
  // Resting on the plateau: its bottom at the plateau's top, within the collision margin.
  EXPECT_NEAR(double(box.getWorldTransform().getOrigin().z()) - 0.2, 0.3, 0.06);
  EXPECT_LT(box.getLinearVelocity().length(), 0.05f);
  world.dynamics().removeRigidBody(&box);
}

// A body stepped `steps` times at 240 Hz with no controls: x, y, z, roll and pitch after
// each step.
std::vector<double> hands_off_trace(World& world, Body& body, int steps) {
  std::vector<double> trace;
  for (int i = 0; i < steps; ++i) {
    body.before_step(Controls{}, 1.0 / 240);
    world.step(1.0 / 240);
    body.after_step(1.0 / 240);
    const BodyState s = body.state();
    for (double v : {s.position.x, s.position.y, s.position.z, s.roll_rad, s.pitch_rad})
      trace.push_back(v);
  }
  return trace;
}

// Skipping the narrow phase of clear terrain pairs is only a saving: on bumpy ground a bicycle
// that capsizes and tumbles (its boxes meeting the terrain, then leaving it) and one ridden at
// 6 m/s give the same bodies bit for bit with and without it.
TEST(Heightmap, SkippingClearTerrainPairsChangesNoRun) {
  auto track = std::make_shared<Track>(make_procedural_track("flat:size_m=60,cell_m=0.25"));
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> bumps(0.0f, 0.03f);
  for (float& h : track->heightmap.samples()) h = bumps(rng);
  const Environment environment = load_environment(nullptr, "test");
  toml::table uncontrolled;  // hands off and no assist: it capsizes, falls and tumbles
  uncontrolled.insert("front_assembly.arm_stiffness_nm_per_rad", 0.0);
  uncontrolled.insert("front_assembly.arm_damping_nm_s_per_rad", 0.0);
  const auto run = [&](bool skip, const toml::table* params, double speed) {
    WorldSettings settings;
    settings.skip_clear_terrain_pairs = skip;
    World world(track, settings);
    const VehicleDescription bicycle = load_vehicle("bicycle", ".", "test", "vehicle", params);
    StartState start;
    start.x = -20.0;
    start.speed_mps = speed;
    start.roll_rate_rad_s = 0.2;
    std::unique_ptr<Body> body = make_body(bicycle, world, environment, start);
    return hands_off_trace(world, *body, 240 * 6);
  };
  for (const auto& [params, speed] :
       {std::pair<const toml::table*, double>{&uncontrolled, 3.0}, {nullptr, 6.0}}) {
    const std::vector<double> with = run(true, params, speed), without = run(false, params, speed);
    ASSERT_EQ(with.size(), without.size());
    double most_roll = 0;
    for (std::size_t i = 3; i < with.size(); i += 5)
      most_roll = std::max(most_roll, std::fabs(with[i]));
    if (params)
      EXPECT_GT(most_roll, 1.2) << "the uncontrolled bicycle did not fall over";
    else
      EXPECT_LT(most_roll, 0.2) << "the ridden bicycle fell";
    for (std::size_t i = 0; i < with.size(); ++i)
      ASSERT_EQ(with[i], without[i]) << "moved at step " << i / 5;
  }
}

// Holding the static ground's boxes where they were added (out of the per-step box update) is a
// saving that changes no physics: a bicycle ridden into a wall at 6 m/s -- its boxes meeting the
// wall's mesh, falling onto the terrain and tumbling -- and one coasting away from it ride the
// same run with and without it -- here bit for bit, but not by construction: a box Bullet never
// updates stays in its broadphase's set of fixed proxies, which can meet new pairs in another
// order (with a variant of the rider's mount this crash's roll moved by 1.2e-5 rad; each
// setting on its own gives the same run every time).
TEST(Heightmap, HoldingTheStaticBoxesChangesNoRun) {
  auto track = std::make_shared<Track>(
      make_procedural_track("wall:distance_m=5,height_m=1.5,angle_deg=90,size_m=40,length_m=20"));
  ASSERT_FALSE(track->obstacles.empty());
  const Environment environment = load_environment(nullptr, "test");
  const auto run = [&](bool hold, double heading_rad) {
    WorldSettings settings;
    settings.static_boxes_once = hold;
    World world(track, settings);
    const VehicleDescription bicycle = load_vehicle("bicycle", ".", "test", "vehicle", nullptr);
    StartState start;
    start.speed_mps = 6.0;
    start.heading_rad = heading_rad;
    std::unique_ptr<Body> body = make_body(bicycle, world, environment, start);
    return hands_off_trace(world, *body, 240 * 4);
  };
  // Towards the wall (+x) and away from it.
  for (double heading : {0.0, 3.14159}) {
    const std::vector<double> held = run(true, heading), updated = run(false, heading);
    ASSERT_EQ(held.size(), updated.size());
    double farthest = 0;
    for (std::size_t i = 0; i < held.size(); i += 5) farthest = std::max(farthest, held[i]);
    if (heading == 0.0)
      EXPECT_LT(farthest, 5.0) << "the bicycle went through the wall";
    else
      EXPECT_LT(farthest, 0.1) << "the bicycle rode towards the wall";
    for (std::size_t i = 0; i < held.size(); ++i)
      ASSERT_NEAR(held[i], updated[i], 1e-4) << "moved at step " << i / 5;
  }
}

}  // namespace
}  // namespace singletrack
