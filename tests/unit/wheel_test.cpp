// One raycast wheel (vehicle/wheel): on flat ground the ray's geometry gives the compression
// and the suspension law the load, which pushes the frame at the contact along the normal; in
// the air the wheel hangs at full extension and its brake slows its spin by T dt / I; the hub
// sits the suspension's length below the mount; the stored energy is the spin's, the spring's
// and the carcass's.
#include "vehicle/wheel.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

// A frame body at rest with its centre of mass at the body frame's origin, `height` above the
// flat track, and a wheel whose mount is 0.4 m above that.
struct Rig {
  explicit Rig(double height)
      : world(test::world_on("flat:size_m=50")),
        frame(*world, 10.0, btVector3(0, 0, btScalar(height))),
        body(*frame.body, btVector3(0, 0, 0)),
        wheel(params, tyre, btVector3(0, 0, 0.4f), 5.0) {
    tyre = test::vehicle_params("bicycle").tyre;
  }
  WheelParams params = test_wheel();
  TyreParams tyre;
  std::unique_ptr<World> world;
  test::LooseBody frame;
  BodyFrame body;
  Wheel wheel;
};

TEST(Wheel, OnFlatGroundTheRayGivesTheCompressionAndTheSpringTheLoad) {
  // Mount at 0.02 + 0.4 = 0.42 m: with the tyre on the ground the hub is a radius (0.35) up,
  // and the spring 0.07 m long, 0.03 m shorter than at full extension.
  Rig rig(0.02);
  WheelState s;
  rig.wheel.update(s, *rig.world, *rig.frame.body, rig.body, btVector3(1, 0, 0), 0.0, 0.0, kDt);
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
  const btVector3 hub = rig.wheel.hub(s, rig.body);
  EXPECT_NEAR(double(hub.z()), 0.42 - s.suspension_m, 1e-6);
  EXPECT_NEAR(double(hub.z()), 0.35, 1e-5);

  // A second step at the same place: the compression's rate is zero, the damper adds nothing.
  const double load = s.load_n;
  rig.wheel.update(s, *rig.world, *rig.frame.body, rig.body, btVector3(1, 0, 0), 0.0, 0.0, kDt);
  EXPECT_NEAR(s.load_n, load, 1e-6);
}

TEST(Wheel, InTheAirItHangsAtFullExtensionAndTheBrakeSlowsItsSpin) {
  Rig rig(2.0);
  WheelState s;
  s.spin_rad_s = 20.0;
  s.carcass_slip_rad = 0.1;
  rig.wheel.update(s, *rig.world, *rig.frame.body, rig.body, btVector3(1, 0, 0), 10.0, 0.0, kDt);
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
    rig.wheel.update(s, *rig.world, *rig.frame.body, rig.body, btVector3(1, 0, 0), 50.0, 0.0, kDt);
  EXPECT_DOUBLE_EQ(s.spin_rad_s, 0.0);
}

TEST(Wheel, ExtraLoadIsPassedToTheGround) {
  Rig rig(0.02);
  WheelState plain, loaded;
  rig.wheel.update(plain, *rig.world, *rig.frame.body, rig.body, btVector3(1, 0, 0), 0, 0, kDt);
  rig.frame.body->clearForces();
  rig.wheel.update(loaded, *rig.world, *rig.frame.body, rig.body, btVector3(1, 0, 0), 0, 75, kDt);
  EXPECT_NEAR(loaded.load_n - plain.load_n, 75.0, 1e-9);
}

}  // namespace
}  // namespace singletrack
