// The test sphere against exact laws: a solid uniform sphere rolling without slipping down a
// slope alpha accelerates at (5/7) g sin(alpha); on the flat it keeps its speed (no bumps at
// cell edges, no energy gain); dropped on real terrain it comes to rest in a hollow.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "singletrack/track.hpp"
#include "singletrack/world.hpp"
#include "test_support.hpp"

namespace singletrack {
namespace {

std::string incline_scenario(double grade_pct, double heading_deg, double start_speed = 0.0) {
  return "track = \"incline:grade_pct=" + std::to_string(grade_pct) +
         "\"\nvehicle = \"sphere\"\nduration_s = 8.0\nstep_hz = 240\noutput_hz = 50\n"
         "[start]\nx = 0.37\ny = 0.21\nheading_deg = " +
         std::to_string(heading_deg) + "\nspeed_mps = " + std::to_string(start_speed) + "\n";
}

// Acceleration along the path: slope of speed over time after the first second.
double measured_acceleration(const test::Run& run) {
  const auto t = run.telemetry.column("t");
  const auto v = run.telemetry.column("speed_mps");
  std::vector<double> ts, vs;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 1.0) ts.push_back(t[i]), vs.push_back(v[i]);
  return test::slope(ts, vs);
}

class InclineRoll : public ::testing::TestWithParam<double> {};

TEST_P(InclineRoll, AcceleratesAtFiveSeventhsGSinAlpha) {
  const double grade = GetParam();
  // Descending: heading 180 on a climbing incline, or heading 0 on a falling one.
  const double heading = grade > 0 ? 180.0 : 0.0;
  const test::Run run = test::run_text(incline_scenario(grade, heading));
  const double g = run.summary.params.at("g");
  const double expected = 5.0 / 7.0 * g * std::sin(std::atan(std::fabs(grade) / 100.0));
  EXPECT_NEAR(measured_acceleration(run), expected, 0.02 * expected) << "grade " << grade << " %";
  // It rolls straight down the fall line.
  const auto y = run.telemetry.column("y");
  EXPECT_NEAR(y.back(), 0.21, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Grades, InclineRoll, ::testing::Values(2.0, 5.0, 8.0, 15.0, 25.0, -10.0));

TEST(SphereRoll, RollingUphillDeceleratesByTheSameLaw) {
  const test::Run run = test::run_text(incline_scenario(6.0, 0.0, 6.0));
  const double g = run.summary.params.at("g");
  const double expected = -5.0 / 7.0 * g * std::sin(std::atan(0.06));
  const auto t = run.telemetry.column("t");
  const auto v = run.telemetry.column("speed_mps");
  std::vector<double> ts, vs;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= 0.5 && t[i] <= 3.0) ts.push_back(t[i]), vs.push_back(v[i]);
  EXPECT_NEAR(test::slope(ts, vs), expected, 0.02 * std::fabs(expected));
}

class FlatRoll : public ::testing::TestWithParam<double> {};

TEST_P(FlatRoll, KeepsItsSpeedWithoutBumpsAtCellEdges) {
  const double heading = GetParam();
  const test::Run run = test::run_text(
      "track = \"flat\"\nvehicle = \"sphere\"\nduration_s = 10.0\noutput_hz = 240\nstep_hz = 240\n"
      "[start]\nx = 0.5\ny = 0.25\nspeed_mps = 7.0\nheading_deg = " +
      std::to_string(heading) + "\n");
  const auto v = run.telemetry.column("speed_mps");
  const auto z = run.telemetry.column("z");
  const auto hd = run.telemetry.column("heading_deg");
  double vmin = 1e9, vmax = 0, zmin = 1e9, zmax = -1e9;
  for (std::size_t i = 1; i < v.size(); ++i) {
    vmin = std::min(vmin, v[i]);
    vmax = std::max(vmax, v[i]);
    zmin = std::min(zmin, z[i]);
    zmax = std::max(zmax, z[i]);
  }
  // 70 m at 1 m cells: the sphere crosses some hundred cell edges and diagonals.
  EXPECT_GT(run.summary.distance_m, 69.0);
  EXPECT_GT(vmin, 7.0 * 0.99);
  EXPECT_LT(vmax, 7.0 * 1.0001) << "energy gain";
  EXPECT_LT(zmax - zmin, 1e-3) << "bumps at cell edges";
  EXPECT_NEAR(hd.back(), heading > 180 ? heading - 360 : heading, 0.2);
}

INSTANTIATE_TEST_SUITE_P(Headings, FlatRoll,
                         ::testing::Values(0.0, 30.0, 45.0, 135.0, 200.0, 300.0));

// Why the world straightens contacts at internal edges: without it the same roll picks up a
// sideways drift from the neighbouring triangles' edges.
TEST(SphereRoll, InternalEdgeHandlingIsWhatKeepsItStraight) {
  auto drift = [](bool fix) {
    auto track = std::make_shared<const Track>(
        resolve_track("incline:grade_pct=8,size_m=200", ".", "t", "track"));
    WorldSettings ws;
    ws.internal_edge_fix = fix;
    World world(track, ws);
    btSphereShape shape(0.3f);
    btDefaultMotionState motion(
        btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 0.3f / 0.9968f)));
    const btScalar I = 0.4f * 0.09f;
    btRigidBody body(
        btRigidBody::btRigidBodyConstructionInfo(1.0f, &motion, &shape, btVector3(I, I, I)));
    body.setActivationState(DISABLE_DEACTIVATION);
    world.dynamics().addRigidBody(&body);
    double worst = 0;
    for (int i = 0; i < 1200; ++i) {
      world.step(1.0 / 240);
      worst = std::max(worst, std::fabs(double(body.getLinearVelocity().y())));
    }
    world.dynamics().removeRigidBody(&body);
    return worst;
  };
  EXPECT_LT(drift(true), 1e-4);
  EXPECT_GT(drift(false), 1e-2);
}

TEST(SphereRoll, ComesToRestInAHollowOfTheHillsNeverBelowTheTerrain) {
  const test::Run run = test::run_text(
      "track = \"hills\"\nvehicle = \"sphere\"\nduration_s = 90.0\noutput_hz = 20\n"
      "[params]\n\"sphere.surface_rolling_resistance\" = true\n");
  const Track hills = resolve_track("hills", ".", "t", "track");
  const double r = run.summary.params.at("radius_m");
  const auto x = run.telemetry.column("x"), y = run.telemetry.column("y"),
             z = run.telemetry.column("z");
  // Never below the terrain: no terrain point under the sphere pokes into it by more than
  // 1 cm (the contact solver's working penetration is a fraction of a millimetre).
  for (std::size_t i = 0; i < x.size(); ++i) {
    double worst = -1e9;
    for (double dx = -r; dx <= r; dx += r / 6)
      for (double dy = -r; dy <= r; dy += r / 6) {
        const double d2 = dx * dx + dy * dy;
        if (d2 > r * r) continue;
        const double sphere_bottom = z[i] - std::sqrt(r * r - d2);
        worst = std::max(worst, hills.heightmap.height(x[i] + dx, y[i] + dy) - sphere_bottom);
      }
    ASSERT_LT(worst, 0.01) << "below the terrain at t=" << double(i) / 20.0;
  }
  // It moved (the start is on a slope) and stopped.
  EXPECT_GT(run.summary.distance_m, 5.0);
  const auto v = run.telemetry.column("speed_mps");
  for (std::size_t i = v.size() - 100; i < v.size(); ++i) EXPECT_LT(v[i], 0.01);
  // At rest in a hollow: the ground rises (or stays within the crr-limited tilt) all around.
  const double xf = x.back(), yf = y.back();
  const double h0 = hills.heightmap.height(xf, yf);
  for (int k = 0; k < 16; ++k) {
    const double a = k * std::numbers::pi / 8;
    const double h = hills.heightmap.height(xf + 2.0 * std::cos(a), yf + 2.0 * std::sin(a));
    EXPECT_GT(h, h0 - 0.1) << "ground falls away towards " << a;
  }
}

TEST(SphereRoll, SameScenarioSameTelemetryBits) {
  const std::string s = incline_scenario(8.0, 150.0, 2.0);
  const test::Run a = test::run_text(s), b = test::run_text(s);
  ASSERT_EQ(a.telemetry.rows().size(), b.telemetry.rows().size());
  for (std::size_t i = 0; i < a.telemetry.rows().size(); ++i)
    ASSERT_EQ(a.telemetry.rows()[i].values, b.telemetry.rows()[i].values) << "row " << i;
}

}  // namespace
}  // namespace singletrack
