// The rider's mount (vehicle/rider_mount): its springs are an equal and opposite pair of forces
// from 1/2 k stretch^2 per frame axis about the equilibrium (the rest point moved forward by the
// rider's lean, sideways by his shift and up by his weight's sag), they hold the energy that
// potential says, and a stiffness one step cannot sample is capped at reduced_mass / (16 dt^2);
// its travel stops hold; in the air his weight forward turns the bike nose up.
#include "vehicle/rider_mount.hpp"

#include <gtest/gtest.h>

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

// What the autopilot's weight shift in the air at pitch assist 0 rests on (AutopilotInTheAir):
// nothing external turns a flying bike, so his weight moving forward above the common centre of
// mass turns it nose up, the opposite of the assist's rule. Off a 20 deg ramp with the assists
// off, the motocross's pitch 0.75 s after he leans forward half way up the flight stands above
// the one of the flight where he stays put. (Leaning back should turn it nose down, and does
// not yet: the mount's dampers, acting at two points apart while he is shifted, take angular
// momentum from the flight whichever way he moves -- docs/PHYSICS.md, "The rider's weight in
// the air at assist 0".)
TEST(RiderMount, InTheAirHisWeightForwardTurnsTheBikeNoseUp) {
  const auto pitch_after = [](double lean) {
    Simulation sim(parse_scenario_text(
        "track = \"ramp:distance_m=30,angle_deg=20,height_m=1.5,size_m=400\"\n"
        "vehicle = \"motocross\"\nduration_s = 3.3\noutput_hz = 20\n"
        "[start]\nspeed_mps = 15.0\n[assist]\nroll = 0.0\npitch = 0.0\n"
        "[[input]]\nt = 0.0\npower_w = 0.0\n[[input]]\nt = 2.55\nrider_lean = " +
            std::to_string(lean) + "\n",
        "lean_shift_in_the_air.toml"));
    while (!sim.done()) {
      sim.step();
      // Off the lip at 2.4 s; still flying at the end.
      if (sim.time_s() >= 2.5) {
        EXPECT_FALSE(sim.body().state().ground_contact) << sim.time_s();
      }
    }
    return sim.body().state().pitch_rad;
  };
  EXPECT_GT(pitch_after(1.0) - pitch_after(0.0), 2.0 * kRadPerDeg);
}

}  // namespace
}  // namespace singletrack
