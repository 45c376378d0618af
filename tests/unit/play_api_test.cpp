// What play uses of the simulation: the pose it draws (the frame, rider and wheels where the
// bodies are), live controls that replace the scenario's inputs, and R's reset to the last
// checkpoint.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "singletrack/autopilot.hpp"
#include "singletrack/content_tables.hpp"
#include "singletrack/error.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"
#include "singletrack/surfaces.hpp"
#include "singletrack/vehicle.hpp"
#include "singletrack/world.hpp"
#include "vehicle/tyre.hpp"
#include "vehicle_fixture.hpp"

namespace singletrack {
namespace {

Scenario bicycle_on(const std::string& track, const std::string& extra = "") {
  return parse_scenario_text(
      "track = \"" + track +
          "\"\nvehicle = \"bicycle\"\nduration_s = 60.0\n[start]\nspeed_mps = 6.0\n" + extra,
      "test");
}

TEST(PlayApi, ThePoseIsWhereTheBodiesAre) {
  Simulation sim(bicycle_on("flat:size_m=200"));
  for (int i = 0; i < 240; ++i) sim.step();
  const BodyPose p = sim.body().pose();
  const BodyState s = sim.body().state();
  ASSERT_EQ(p.wheels.size(), 2u);
  EXPECT_TRUE(p.has_rider);
  // The front hub ahead of the rear along the heading, both about a wheel radius up.
  const double dx = p.wheels[0].hub.x - p.wheels[1].hub.x,
               dy = p.wheels[0].hub.y - p.wheels[1].hub.y;
  EXPECT_GT(dx * std::cos(s.heading_rad) + dy * std::sin(s.heading_rad), 0.8);
  for (const WheelPose& w : p.wheels) {
    EXPECT_NEAR(w.hub.z, w.radius_m, 0.05);
    EXPECT_TRUE(w.contact);
  }
  // Rolling forward: the wheels have turned by distance / radius (the angle kept within a turn).
  const double rolled = sim.summary().distance_m / p.wheels[1].radius_m;
  EXPECT_NEAR(std::remainder(p.wheels[1].spin_angle_rad - rolled, 2 * M_PI), 0.0, 0.3);
  // The rider above the frame; the quaternions unit.
  EXPECT_GT(p.rider.position.z, p.frame.position.z);
  EXPECT_NEAR(p.frame.qx * p.frame.qx + p.frame.qy * p.frame.qy + p.frame.qz * p.frame.qz +
                  p.frame.qw * p.frame.qw,
              1.0, 1e-6);
}

TEST(PlayApi, LiveControlsReplaceTheScenarioInputs) {
  // The scenario would brake hard at t = 0.5 s; live controls keep pedalling instead.
  Simulation scripted(
      bicycle_on("flat:size_m=200", "[[input]]\nt = 0.5\nbrake_front = 1.0\nbrake_rear = 1.0\n"));
  Simulation live(
      bicycle_on("flat:size_m=200", "[[input]]\nt = 0.5\nbrake_front = 1.0\nbrake_rear = 1.0\n"));
  Controls pedal;
  pedal.power_override = true;
  pedal.power_w = 200;
  live.set_live_controls(pedal);
  for (int i = 0; i < 480; ++i) scripted.step(), live.step();
  const auto speed = [](const Simulation& s) {
    const Vec3d v = s.body().state().velocity;
    return std::hypot(v.x, v.y);
  };
  EXPECT_LT(speed(scripted), 1.0);
  EXPECT_GT(speed(live), 5.5);
}

TEST(PlayApi, ResetGoesToTheLastCheckpointUprightAndAtRest) {
  // The velodrome's first checkpoint is an eighth of a lap on; pass it, then reset.
  Simulation sim(
      parse_scenario_text("track = \"velodrome\"\nvehicle = \"bicycle\"\nduration_s = "
                          "60.0\n[start]\nspeed_mps = 10.0\n",
                          "test"));
  const StartPose cp = sim.track().checkpoints.at(0);
  Controls c;
  c.power_override = true;
  c.power_w = 250;
  sim.set_live_controls(c);
  for (int i = 0; i < 240 * 8 && std::hypot(sim.body().state().position.x - cp.x,
                                            sim.body().state().position.y - cp.y) > 1.0;
       ++i)
    sim.step();
  for (int i = 0; i < 24; ++i) sim.step();
  sim.reset_to_checkpoint();
  const BodyState s = sim.body().state();
  EXPECT_NEAR(s.position.x, cp.x, 0.3);
  EXPECT_NEAR(s.position.y, cp.y, 0.3);
  EXPECT_NEAR(std::remainder(s.heading_rad - cp.heading_rad, 2 * M_PI), 0.0, 0.05);
  EXPECT_NEAR(s.roll_rad, 0.0, 0.05);
  bool reset_event = false;
  for (const Event& e : sim.events()) reset_event |= e.type == "reset";
  EXPECT_TRUE(reset_event);
}

TEST(PlayApi, TunablesChangeTheRideLiveWithinTheirRanges) {
  Simulation sim(bicycle_on("flat:size_m=200"));
  const std::vector<Tunable> t = sim.body().tunables();
  ASSERT_GE(t.size(), 10u);
  const auto value = [&](const std::string& key) {
    for (const Tunable& x : sim.body().tunables())
      if (x.key == key) return x.value;
    return -1.0;
  };
  EXPECT_EQ(value("steering.cs"), 30.0);  // content/vehicles/bicycle.toml
  EXPECT_TRUE(sim.mutable_body().set_tunable("steering.cs", 55.0));
  EXPECT_EQ(value("steering.cs"), 55.0);
  EXPECT_FALSE(sim.mutable_body().set_tunable("steering.cs", 1e9));  // out of range
  EXPECT_FALSE(sim.mutable_body().set_tunable("steering.cs", std::nan("")));
  EXPECT_FALSE(sim.mutable_body().set_tunable("no.such.key", 1.0));
  EXPECT_EQ(value("steering.cs"), 55.0);
  // A softer rider mount lets the rider sag further under his weight: it takes effect live.
  for (int i = 0; i < 240; ++i) sim.step();
  const double before = sim.body().pose().rider.position.z - sim.body().pose().frame.position.z;
  ASSERT_TRUE(sim.mutable_body().set_tunable("rider.spring_n_per_m[2]", 5000.0));
  for (int i = 0; i < 480; ++i) sim.step();
  const double after = sim.body().pose().rider.position.z - sim.body().pose().frame.position.z;
  EXPECT_NEAR(before, after, 0.02);  // the rest point is preloaded by the weight: same seat height
}

// The share of the rear's grip in use (what the autopilot's traction feel reads) is the tyre's
// slip ratio over its peak slip on the surface, for the vehicle's tyre and for another shape.
TEST(PlayApi, TheGripInUseIsTheSlipOverTheTyresPeakSlip) {
  for (const double shape : {0.0, 1.8}) {
    const std::string params =
        shape > 0 ? "[params]\n\"tyre.shape_factor\" = " + std::to_string(shape) + "\n" : "";
    Simulation sim(bicycle_on("flat:size_m=200", params + "[[input]]\nt = 0.0\nthrottle = 1.0\n"));
    for (int i = 0; i < 240; ++i) sim.step();
    const std::vector<std::string> columns = sim.columns();
    const std::size_t slip_at =
        std::size_t(std::find(columns.begin(), columns.end(), "rear_slip_ratio") - columns.begin());
    ASSERT_LT(slip_at, columns.size());
    const double slip = sim.peek_row().values.at(slip_at);
    ASSERT_GT(slip, 0.0);
    VehicleParams p = test::vehicle_params("bicycle");
    if (shape > 0) p.tyre.shape_factor = shape;
    const double mu = SurfaceTable::standard().find("asphalt_dry")->mu;
    // The carcass's slip (what makes the force) trails the wheel's as the pull grows, by the
    // longitudinal relaxation length: a second into it, within 6 %.
    const double wheel = slip / tyre_peak_slip_ratio(p.tyre, mu);
    EXPECT_NEAR(sim.body().state().drive_grip_used, wheel, 0.06 * wheel) << shape;
    EXPECT_LE(sim.body().state().drive_grip_used, wheel) << shape;
  }
}

TEST(PlayApi, TunedValuesAreWrittenBackKeepingTheComments) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("singletrack-tune-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "bicycle.toml";
  std::filesystem::copy_file(
      std::filesystem::path(SINGLETRACK_SOURCE_CONTENT_DIR) / "vehicles/bicycle.toml", file,
      std::filesystem::copy_options::overwrite_existing);
  write_vehicle_values(file, {{"steering.cs", 52.5},
                              {"stabiliser.pitch.damping_nm_s_per_rad", 275.0},
                              {"rider.spring_n_per_m[1]", 18000.0},
                              {"drive.thrust_point_m[1]", 0.1}});
  std::string text;
  {
    std::ifstream in(file);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  EXPECT_NE(text.find("cs = 52.5"), std::string::npos);
  EXPECT_NE(text.find("# m/s: seed 000 eq. 3 gain on (roll - target roll)"), std::string::npos);
  EXPECT_NE(text.find("spring_n_per_m = [20000.0, 18000.0, 20000.0]"), std::string::npos);
  EXPECT_NE(text.find("thrust_point_m = [0.0, 0.1]"), std::string::npos);
  // The roll table's damping is untouched: the pitch one was asked for.
  EXPECT_NE(text.find("damping_nm_s_per_rad = 275.0"), std::string::npos);
  EXPECT_NE(text.find("damping_nm_s_per_rad = 300.0  # N m s/rad: applied"), std::string::npos);
  // And it still loads, with the values.
  Simulation sim(parse_scenario_text(
      "track = \"flat\"\nvehicle = \"" + file.string() + "\"\nduration_s = 1.0\n", "t"));
  for (const Tunable& t : sim.body().tunables()) {
    if (t.key == "steering.cs") {
      EXPECT_EQ(t.value, 52.5);
    }
  }
  EXPECT_THROW(write_vehicle_values(file, {{"steering.nope", 1.0}}), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace singletrack

namespace singletrack {
namespace {

// The NaN/Inf guard: a body corrupted between steps (here by hand, as a solver blow-up would)
// is reported with its step and put back at the last checkpoint; the run goes on finite.
TEST(StateGuard, ANonFiniteStateIsReportedAndReset) {
  for (const char* vehicle : {"bicycle", "motocross", "sphere"}) {
    Simulation sim(parse_scenario_text(std::string("track = \"flat:size_m=200\"\nvehicle = \"") +
                                           vehicle +
                                           "\"\nduration_s = 3.0\n[start]\nspeed_mps = 4.0\n",
                                       "s"));
    for (int i = 0; i < 240; ++i) sim.step();
    btCollisionObjectArray& objects = sim.world().dynamics().getCollisionObjectArray();
    for (int i = 0; i < objects.size(); ++i)
      if (btRigidBody* rb = btRigidBody::upcast(objects[i]); rb && rb->getInvMass() > 0)
        rb->setLinearVelocity(btVector3(std::numeric_limits<btScalar>::quiet_NaN(), 0, 0));
    while (!sim.done()) sim.step();
    ASSERT_EQ(sim.invalid_state_steps(), std::vector<long long>{240}) << vehicle;
    bool reported = false;
    for (const Event& e : sim.events()) reported = reported || e.type == "invalid_state";
    EXPECT_TRUE(reported) << vehicle;
    const BodyState s = sim.body().state();
    EXPECT_TRUE(std::isfinite(s.position.x) && std::isfinite(s.velocity.x)) << vehicle;
    EXPECT_NEAR(s.position.x, 4.0 * 2.0, 4.0) << vehicle;  // back at the start, riding on
  }
}

// A controller's NaN or out-of-range action is refused, naming the control.
TEST(StateGuard, LiveControlsAreChecked) {
  Simulation sim(parse_scenario_text(
      "track = \"flat:size_m=200\"\nvehicle = \"bicycle\"\nduration_s = 1.0\n", "s"));
  Controls c;
  c.lean_deg = std::numeric_limits<double>::quiet_NaN();
  try {
    sim.set_live_controls(c);
    FAIL() << "NaN lean accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "lean_deg");
  }
  c.lean_deg = 0;
  c.throttle = 2.0;
  EXPECT_THROW(sim.set_live_controls(c), InputError);
  c.throttle = 1.0;
  EXPECT_NO_THROW(sim.set_live_controls(c));
  c.steer_torque_nm = std::numeric_limits<double>::infinity();
  try {
    sim.set_live_controls(c);
    FAIL() << "infinite steer torque accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "steer_torque_nm");
  }
  c.steer_torque_nm = 0;
  c.crouch = -0.5;
  try {
    sim.set_live_controls(c);
    FAIL() << "a negative crouch accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "crouch");
  }
  c.crouch = 0;
  AutopilotParams bad;
  bad.speed_mps = 5;
  EXPECT_THROW(Autopilot(sim.track(), bad, TyreGrip{}, 9.81), std::invalid_argument);
  // Tyres' grip given by hand must make an ellipse: a side axis above 0, q in [0, 1).
  const AutopilotParams good = load_autopilot_params(toml::table{{"speed_mps", 5.0}}, "t");
  EXPECT_NO_THROW(Autopilot(sim.track(), good, TyreGrip{}, 9.81));
  for (const TyreGrip& tyres :
       {TyreGrip{0.0, 0.1}, TyreGrip{std::nan(""), 0.1}, TyreGrip{1.0, -0.1}, TyreGrip{1.0, 1.0}})
    EXPECT_THROW(Autopilot(sim.track(), good, tyres, 9.81), std::invalid_argument)
        << tyres.lateral_friction_ratio << " " << tyres.load_sensitivity;
}

}  // namespace
}  // namespace singletrack
