// One raycast wheel (vehicle/wheel): on flat ground the ray's geometry gives the compression
// and the suspension law the load, which pushes the frame at the contact along the normal; in
// the air the wheel hangs at full extension and its brake slows its spin by T dt / I; the hub
// sits the suspension's length below the mount; the stored energy is the spin's, the spring's
// and the carcass's.
#include "vehicle/wheel.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "singletrack/angles.hpp"
#include "singletrack/surfaces.hpp"
#include "vehicle_fixture.hpp"

namespace singletrack {
namespace {

WheelParams test_wheel() {
  WheelParams w;
  w.radius_m = 0.35;
  w.spin_inertia_kg_m2 = 0.1;
  w.suspension_length_m = 0.10;
  w.suspension_travel_m = 0.08;
  w.spring_n_per_m = 20000;
  w.spring_preload_n = 100;
  w.damping_n_s_per_m = 500;
  w.max_brake_torque_nm = 50;
  return w;
}

constexpr double kDt = 1.0 / 240;

WheelTorques braked(double brake_nm) {
  WheelTorques t;
  t.brake_nm = brake_nm;
  return t;
}

// A frame body at rest with its centre of mass at the body frame's origin, `height` above the
// flat track, and a wheel whose mount is 0.4 m above that.
struct Rig {
  explicit Rig(double height)
      : world(test::world_on("flat:size_m=50")),
        frame(*world, 10.0, btVector3(0, 0, btScalar(height))),
        body(*frame.body, btVector3(0, 0, 0)),
        wheel(params, tyre, btVector3(0, 0, 0.4f), 5.0, 9.81) {
    tyre = test::vehicle_params("bicycle").tyre;
  }
  WheelParams params = test_wheel();
  TyreParams tyre;
  std::unique_ptr<World> world;
  test::LooseBody frame;
  BodyFrame body;
  Wheel wheel;
  // Upright and straight: the axle along +y, the suspension straight down.
  WheelCarrier carrier() { return {*frame.body, body, btVector3(0, 1, 0), btVector3(0, 0, -1)}; }
};

TEST(Wheel, OnFlatGroundTheRayGivesTheCompressionAndTheSpringTheLoad) {
  // Mount at 0.02 + 0.4 = 0.42 m: with the tyre on the ground the hub is a radius (0.35) up,
  // and the spring 0.07 m long, 0.03 m shorter than at full extension.
  Rig rig(0.02);
  WheelState s;
  rig.wheel.update(s, *rig.world, rig.carrier(), braked(0.0), 0.0, kDt);
  ASSERT_TRUE(s.contact);
  const double compression = 0.10 - (0.42 - 0.35);
  EXPECT_NEAR(s.compression_m, compression, 1e-5);
  EXPECT_NEAR(s.suspension_m, 0.10 - compression, 1e-5);
  // First touch: no rate yet, so spring and preload alone.
  EXPECT_NEAR(s.load_n, 100 * std::min(1.0, compression / 0.001) + 20000 * compression, 0.3);
  EXPECT_NEAR(s.contact_point.z, 0.0, 1e-5);
  EXPECT_NEAR(s.contact_normal.z, 1.0, 1e-9);
  // At rest the tyre makes no force: the contact pushes straight up with the load.
  EXPECT_NEAR(s.force.z, s.load_n, 1e-3);
  EXPECT_NEAR(s.f_long_n, 0.0, 1e-9);
  EXPECT_NEAR(s.f_lat_n, 0.0, 1e-9);
  EXPECT_NEAR(double(rig.frame.body->getTotalForce().z()), s.load_n, 1e-3);
  EXPECT_EQ(s.surface, SurfaceTable::standard().find("asphalt_dry")->id);

  // The hub: the suspension's length below the mount.
  const btVector3 hub = rig.wheel.hub(s, rig.body, btVector3(0, 0, -1));
  EXPECT_NEAR(double(hub.z()), 0.42 - s.suspension_m, 1e-6);
  EXPECT_NEAR(double(hub.z()), 0.35, 1e-5);

  // A second step at the same place: the compression's rate is zero, the damper adds nothing.
  const double load = s.load_n;
  rig.wheel.update(s, *rig.world, rig.carrier(), braked(0.0), 0.0, kDt);
  EXPECT_NEAR(s.load_n, load, 1e-6);
}

TEST(Wheel, InTheAirItHangsAtFullExtensionAndTheBrakeSlowsItsSpin) {
  Rig rig(2.0);
  WheelState s;
  s.spin_rad_s = 20.0;
  s.carcass_slip_rad = 0.1;
  rig.wheel.update(s, *rig.world, rig.carrier(), braked(10.0), 0.0, kDt);
  EXPECT_FALSE(s.contact);
  EXPECT_DOUBLE_EQ(s.suspension_m, 0.10);
  EXPECT_DOUBLE_EQ(s.load_n, 0.0);
  EXPECT_DOUBLE_EQ(s.carcass_slip_rad, 0.0);  // off the ground the carcass unwinds
  EXPECT_NEAR(s.spin_rad_s, 20.0 - 10.0 * kDt / 0.1, 1e-12);
  EXPECT_NEAR(s.spin_angle_rad, s.spin_rad_s * kDt, 1e-12);
  EXPECT_DOUBLE_EQ(double(rig.frame.body->getTotalForce().length()), 0.0);
  // Its energy is the spin's alone.
  EXPECT_NEAR(rig.wheel.stored_energy_j(s), 0.5 * 0.1 * s.spin_rad_s * s.spin_rad_s, 1e-12);
  // A brake stops a wheel; it never turns it backwards.
  for (int i = 0; i < 1000; ++i)
    rig.wheel.update(s, *rig.world, rig.carrier(), braked(50.0), 0.0, kDt);
  EXPECT_DOUBLE_EQ(s.spin_rad_s, 0.0);
}

// The drive and the brake turn the wheel against its carrier: in the air the carrier takes back
// exactly the torque that changed the wheel's spin, about the axle (+y, the wheel's forward
// spin): the wheel's and the carrier's angular momentum stay one total.
TEST(Wheel, InTheAirTheCarrierTakesBackTheTorqueThatSpinsTheWheel) {
  Rig rig(2.0);
  WheelState s;
  s.spin_rad_s = 20.0;
  WheelTorques drive;
  drive.drive_nm = 30.0;
  rig.wheel.update(s, *rig.world, rig.carrier(), drive, 0.0, kDt);
  EXPECT_NEAR(s.spin_rad_s, 20.0 + 30.0 * kDt / 0.1, 1e-9);
  const btVector3 spun_up = rig.frame.body->getTotalTorque();
  EXPECT_NEAR(double(spun_up.y()), -30.0, 1e-3) << "the nose lifts as the wheel spins up";
  EXPECT_NEAR(double(spun_up.x()), 0.0, 1e-9);
  EXPECT_NEAR(double(spun_up.z()), 0.0, 1e-9);
  rig.frame.body->clearForces();
  rig.wheel.update(s, *rig.world, rig.carrier(), braked(10.0), 0.0, kDt);
  EXPECT_NEAR(double(rig.frame.body->getTotalTorque().y()), 10.0, 1e-3) << "and drops as it brakes";
  // A brake on a stopped wheel holds it: no spin changes, no torque comes back.
  s.spin_rad_s = 0.0;
  rig.frame.body->clearForces();
  rig.wheel.update(s, *rig.world, rig.carrier(), braked(50.0), 0.0, kDt);
  EXPECT_DOUBLE_EQ(double(rig.frame.body->getTotalTorque().length()), 0.0);
}

TEST(Wheel, ExtraLoadIsPassedToTheGround) {
  Rig rig(0.02);
  WheelState plain, loaded;
  rig.wheel.update(plain, *rig.world, rig.carrier(), braked(0), 0, kDt);
  rig.frame.body->clearForces();
  rig.wheel.update(loaded, *rig.world, rig.carrier(), braked(0), 75, kDt);
  EXPECT_NEAR(loaded.load_n - plain.load_n, 75.0, 1e-9);
}

// The front axle of a frame leaned by phi (+ = right) with the wheel steered by zeta about the
// frame's up axis (+ = right), as prescribed steering turns it.
btVector3 steered_axle(double phi, double zeta) {
  const btVector3 fwd(1, 0, 0);
  const btVector3 left(0, btScalar(std::cos(phi)), btScalar(std::sin(phi)));
  return left * btScalar(std::cos(zeta)) + fwd * btScalar(std::sin(zeta));
}

TEST(Wheel, ALeanedSteeredWheelRollsAlongItsPlanesLineOnTheGround) {
  // Cossalter's kinematic steering angle: tan(D) = tan(zeta) / cos(phi), D the heading on the
  // ground (+ = right). The projection of the steered heading would give tan(zeta) cos(phi),
  // 25 % short at 30 deg of lean.
  const btVector3 up(0, 0, 1);
  for (double phi_deg : {0.0, 10.0, 30.0, -30.0, 45.0, 60.0})
    for (double zeta_deg : {0.0, 2.0, 10.0, -10.0, 30.0}) {
      const double phi = phi_deg * kRadPerDeg, zeta = zeta_deg * kRadPerDeg;
      const btVector3 along = rolling_direction(steered_axle(phi, zeta), up);
      EXPECT_NEAR(double(along.length()), 1.0, 1e-6);
      EXPECT_NEAR(double(along.z()), 0.0, 1e-6);
      const double heading = std::atan2(-double(along.y()), double(along.x()));
      EXPECT_NEAR(heading, std::atan(std::tan(zeta) / std::cos(phi)), 2e-6)
          << "lean " << phi_deg << " deg, steer " << zeta_deg << " deg";
    }
}

TEST(Wheel, AKnifeEdgeWheelMeetsTheGroundBelowItsHubInItsPlane) {
  for (double phi_deg : {0.0, 20.0, -40.0}) {
    const btVector3 axle = steered_axle(phi_deg * kRadPerDeg, 15.0 * kRadPerDeg);
    const btVector3 down = wheel_plane_down(axle);
    EXPECT_NEAR(double(down.length()), 1.0, 1e-6);
    EXPECT_NEAR(double(down.dot(axle)), 0.0, 1e-6);  // in the wheel's plane
    // The lowest point of the disc: straight down tilted within the plane by the plane's own
    // lean from the vertical, sin of which is the axle's rise: cos(zeta) sin(phi).
    const double rise = std::cos(15.0 * kRadPerDeg) * std::sin(phi_deg * kRadPerDeg);
    EXPECT_NEAR(double(-down.z()), std::sqrt(1.0 - rise * rise), 1e-6);
  }
}

}  // namespace
}  // namespace singletrack
