// The rider's mount (vehicle/rider_mount): its springs are an equal and opposite pair of forces
// from 1/2 k stretch^2 per frame axis about the equilibrium (the rest point moved forward by the
// rider's lean, sideways by his shift and up by his weight's sag), they hold the energy that
// potential says, and a stiffness one step cannot sample is capped at reduced_mass / (16 dt^2);
// its travel stops hold; in the air his shift keeps the angular momentum, and his weight forward
// turns the bike nose up, back nose down.
#include "vehicle/rider_mount.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "singletrack/angles.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"
#include "vehicle_fixture.hpp"

namespace singletrack {
namespace {

constexpr double kDt = 1.0 / 240;

struct Rig {
  Rig()
      : world(test::world_on("flat:size_m=50")),
        frame(*world, 10.0, btVector3(0, 0, 5)),
        rider(*world, 70.0, btVector3(0, 0, 6)) {
    params = test::vehicle_params("bicycle");
    params.frame.mass_kg = 10.0;
    params.rider.body.mass_kg = 70.0;
    params.rider.spring_n_per_m = {20000, 15000, 30000};
    params.rider.lean_shift_m = 0.1;
    mount = std::make_unique<RiderMount>(params, *world, *frame.body, *rider.body,
                                         btVector3(0, 0, 1), 9.81);
  }
  ~Rig() { mount.reset(); }
  VehicleParams params;
  std::unique_ptr<World> world;
  test::LooseBody frame, rider;
  std::unique_ptr<RiderMount> mount;
  RiderMountState state;
};

TEST(RiderMount, TheSpringsPushRiderAndFrameEquallyAndOppositelyFromTheirPotential) {
  Rig rig;
  RiderMountState s = rig.mount->initial_state();
  EXPECT_DOUBLE_EQ(s.stiffness_n_per_m[1], 15000);
  // The rider 1 m above the frame is his rest point; the equilibrium is 0.05 m forward at
  // rider_lean 0.5 and 70 g / 30000 above it. Displace him 2 cm forward and 1 cm left of that.
  const double sag = 70.0 * 9.81 / 30000;
  rig.rider.body->getWorldTransform().setOrigin(btVector3(0.05f + 0.02f, 0.01f, btScalar(6 + sag)));
  Controls leaning;
  leaning.rider_lean = 0.5;
  rig.mount->apply_spring_forces(s, leaning, kDt);
  const btVector3 on_rider = rig.rider.body->getTotalForce();
  const btVector3 on_frame = rig.frame.body->getTotalForce();
  EXPECT_NEAR(double(on_rider.x()), -20000 * 0.02, 0.5);
  EXPECT_NEAR(double(on_rider.y()), -15000 * 0.01, 0.5);
  EXPECT_NEAR(double(on_rider.z()), 0.0, 0.5);
  EXPECT_NEAR(double((on_rider + on_frame).length()), 0.0, 1e-3);
  // The frame is pushed at the rider's centre of mass: the pair's torque on it is r x F.
  const btVector3 arm =
      rig.rider.body->getCenterOfMassPosition() - rig.frame.body->getCenterOfMassPosition();
  EXPECT_NEAR(double((rig.frame.body->getTotalTorque() - arm.cross(on_frame)).length()), 0.0, 0.05);
  EXPECT_NEAR(rig.mount->stored_energy_j(s, leaning),
              0.5 * 20000 * 0.02 * 0.02 + 0.5 * 15000 * 0.01 * 0.01, 1e-3);
}

// rider_side_m moves his equilibrium sideways in the frame (+ = right, the frame's -y), as far as
// the mount's lateral travel and no further.
TEST(RiderMount, ASideShiftMovesTheEquilibriumWithinTheLateralTravel) {
  Rig rig;
  RiderMountState s = rig.mount->initial_state();
  const double sag = 70.0 * 9.81 / 30000;
  rig.rider.body->getWorldTransform().setOrigin(btVector3(0, 0.01f, btScalar(6 + sag)));
  Controls right;
  right.rider_side_m = 0.03;
  rig.mount->apply_spring_forces(s, right, kDt);
  // Stretched 0.04 m to the left of a point 0.03 m right of the rest: pulled to the right.
  EXPECT_NEAR(double(rig.rider.body->getTotalForce().y()), -15000 * 0.04, 0.5);
  EXPECT_NEAR(rig.mount->stored_energy_j(s, right), 0.5 * 15000 * 0.04 * 0.04, 1e-3);
  rig.rider.body->clearForces();
  rig.frame.body->clearForces();
  Controls far;
  far.rider_side_m = -0.4;  // beyond the bicycle's 0.08 m of lateral travel
  rig.mount->apply_spring_forces(s, far, kDt);
  const double travel = rig.params.rider.travel_m.y;
  EXPECT_NEAR(double(rig.rider.body->getTotalForce().y()), -15000 * (0.01 - travel), 0.5);
}

TEST(RiderMount, AStiffnessOneStepCannotSampleIsCapped) {
  Rig rig;
  rig.params.rider.spring_n_per_m = {200000, 1000, 200000};  // the tuning panel's top
  rig.params.frame.mass_kg = 2.0;                            // on a very light frame
  RiderMountState s = rig.mount->initial_state();
  rig.mount->apply_spring_forces(s, Controls{}, kDt);
  const double reduced = 2.0 * 70.0 / 72.0;
  const double cap = reduced / (16 * kDt * kDt);
  EXPECT_NEAR(s.stiffness_n_per_m[0], cap, 1e-6);
  EXPECT_NEAR(s.stiffness_n_per_m[2], cap, 1e-6);
  EXPECT_DOUBLE_EQ(s.stiffness_n_per_m[1], 1000);
  // Tuned again, the state takes the file's values until the next step caps them.
  rig.mount->apply_params(s);
  EXPECT_DOUBLE_EQ(s.stiffness_n_per_m[0], 200000);
}

// The travel stops: thrown towards either end of his travel (springs and dampers all but off),
// the rider stops there and stays within it, along each axis and at any speed up to a hard
// landing's; the stop's rows are in the solver only near it (vehicle/rider_mount.cpp).
TEST(RiderMount, TheTravelStopsHoldTheRiderAtEachEndOfHisTravel) {
  for (int axis = 0; axis < 3; ++axis)
    for (double speed : {-6.0, -1.0, 1.0, 6.0}) {
      Rig rig;
      // The frame held still (a free pair would turn about its common centre as the stop takes
      // the rider's momentum, and his offset with it); the springs' sag then carries his weight.
      rig.frame.body->setMassProps(0, btVector3(0, 0, 0));
      rig.frame.body->updateInertiaTensor();
      rig.params.rider.spring_n_per_m = {1, 1, 1};
      rig.params.rider.damping_n_s_per_m = {1, 1, 1};
      rig.mount->apply_params(rig.state);
      btVector3 v(0, 0, 0);
      v[axis] = btScalar(speed);
      rig.rider.body->setLinearVelocity(v);
      const double travel = axis == 0   ? rig.params.rider.travel_m.x
                            : axis == 1 ? rig.params.rider.travel_m.y
                                        : rig.params.rider.travel_m.z;
      double furthest = 0, last = 0;
      for (int i = 0; i < 120; ++i) {
        rig.mount->apply_spring_forces(rig.state, Controls{}, kDt);
        rig.world->step(kDt);
        const btVector3 offset = rig.frame.body->getWorldTransform().invXform(
                                     rig.rider.body->getCenterOfMassPosition()) -
                                 btVector3(0, 0, 1);
        last = double(offset[axis]) * (speed > 0 ? 1 : -1);
        furthest = std::max(furthest, last);
      }
      SCOPED_TRACE("axis " + std::to_string(axis) + " at " + std::to_string(speed) + " m/s");
      EXPECT_LT(furthest, travel + 0.02);  // past it by at most what one step's approach covers
      EXPECT_NEAR(last, travel, 0.01);     // and at rest on it
    }
}

// The angular momentum about their common centre of mass of every moving body in the world
// (frame, rider, front assembly and hubs where there are any), N m s.
btVector3 angular_momentum(Simulation& sim) {
  const btDiscreteDynamicsWorld& w = sim.world().dynamics();
  btVector3 moment(0, 0, 0), momentum(0, 0, 0);
  btScalar mass = 0;
  const auto each_body = [&w](auto fn) {
    for (int i = 0; i < w.getNumCollisionObjects(); ++i) {
      const btRigidBody* b = btRigidBody::upcast(w.getCollisionObjectArray()[i]);
      if (b && b->getInvMass() > 0) fn(*b, 1 / b->getInvMass());
    }
  };
  each_body([&](const btRigidBody& b, btScalar m) {
    mass += m;
    moment += b.getCenterOfMassPosition() * m;
    momentum += b.getLinearVelocity() * m;
  });
  const btVector3 centre = moment / mass, velocity = momentum / mass;
  btVector3 l(0, 0, 0);
  each_body([&](const btRigidBody& b, btScalar m) {
    l += b.getInvInertiaTensorWorld().inverse() * b.getAngularVelocity() +
         (b.getCenterOfMassPosition() - centre).cross(b.getLinearVelocity() - velocity) * m;
  });
  return l;
}

struct Flight {
  double pitch_rad = 0;         // at the end, still in the air
  double angular_momentum = 0;  // at the first step flown, N m s
  double largest_change = 0;    // of the angular momentum over the flight, N m s
};

// Off a 20 deg ramp at 15 m/s with the assists off, the motocross flies turning nose down; half
// way up the flight (2.55 s) the rider moves his weight to rider_lean.
Flight fly_off_the_ramp(double rider_lean) {
  Simulation sim(
      parse_scenario_text("track = \"ramp:distance_m=30,angle_deg=20,height_m=1.5,size_m=400\"\n"
                          "vehicle = \"motocross\"\nduration_s = 3.3\noutput_hz = 20\n"
                          "[start]\nspeed_mps = 15.0\n[assist]\nroll = 0.0\npitch = 0.0\n"
                          "[[input]]\nt = 0.0\npower_w = 0.0\n[[input]]\nt = 2.55\nrider_lean = " +
                              std::to_string(rider_lean) + "\n",
                          "lean_shift_in_the_air.toml"));
  Flight flight;
  btVector3 first(0, 0, 0);
  bool flying = false;
  while (!sim.done()) {
    sim.step();
    if (sim.time_s() < 2.5) continue;  // off the lip at 2.4 s; still flying at the end
    EXPECT_FALSE(sim.body().state().ground_contact) << "t = " << sim.time_s();
    const btVector3 l = angular_momentum(sim);
    if (!flying) first = l, flying = true;
    flight.largest_change = std::max(flight.largest_change, double((l - first).length()));
  }
  flight.angular_momentum = first.length();
  flight.pitch_rad = sim.body().state().pitch_rad;
  return flight;
}

// In the air nothing external turns a bike: his shift on the mount is an internal force, and the
// angular momentum of bike and rider holds through it. (The mount's dampers acted on each body
// at its own frame's origin, two points apart across their axes while he was shifted: a couple
// that took 40 N m s of a flight's 40 down to 7 in 0.9 s.)
TEST(RiderMount, InTheAirTheRidersShiftKeepsTheAngularMomentum) {
  for (const double lean : {0.0, 1.0, -1.0}) {
    const Flight flight = fly_off_the_ramp(lean);
    ASSERT_GT(flight.angular_momentum, 20.0) << "the flight does not turn";
    EXPECT_LT(flight.largest_change, 1e-3 * flight.angular_momentum) << "rider_lean " << lean;
  }
}

// What the autopilot's weight shift in the air at pitch assist 0 rests on (AutopilotInTheAir):
// his weight moving forward above the common centre of mass turns the bike nose up, back turns
// it nose down -- the opposite of the pitch assist's rule. 0.75 s after his shift the pitch
// stands away from the one of the flight where he stays put (measured: 9.0 deg higher forward,
// 5.2 deg lower back).
TEST(RiderMount, InTheAirHisWeightForwardTurnsTheBikeNoseUpAndBackNoseDown) {
  const double still = fly_off_the_ramp(0.0).pitch_rad;
  EXPECT_GT(fly_off_the_ramp(1.0).pitch_rad - still, 5.0 * kRadPerDeg);
  EXPECT_LT(fly_off_the_ramp(-1.0).pitch_rad - still, -3.0 * kRadPerDeg);
}

}  // namespace
}  // namespace singletrack
