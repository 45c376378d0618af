// The wheels' own masses on their suspensions (issue 20, item 3; vehicle/unsprung_hub): the
// motocross's wheels ride on their springs over the tyres' vertical springs. At rest the tyre
// carries the whole end of the bike and the spring all of it but the wheel; the masses add up to
// the file's; a wheel kicked under a frame held still rings at its springs' and dampers'
// frequency; over whoops the wheels follow the ground while the frame moves less, and a
// wheel leaves the ground and lands.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "singletrack/error.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"
#include "singletrack/track.hpp"
#include "test_support.hpp"
#include "vehicle/mass_properties.hpp"
#include "vehicle/single_track.hpp"
#include "vehicle_fixture.hpp"
#include "whoops_ride.hpp"

namespace singletrack {
namespace {

constexpr double kG = 9.81;

// The game bike (motocross_prescribed.toml: its hubs slide on the frame, prescribed) with its
// wheels' own masses (docs/PHYSICS.md, "The wheels' own masses"): 12 and
// 15 kg on the fork and the swingarm, the frame's tensor (wheels included) large enough to hold
// them, the preloads that keep its sag with the springs no longer carrying the wheels.
const char* const kHubParams =
    "[params]\n\"front_wheel.unsprung_mass_kg\" = 12.0\n\"rear_wheel.unsprung_mass_kg\" = 15.0\n"
    "\"frame.inertia_kg_m2\" = [9.0, 26.0, 21.0]\n\"front_wheel.spring_preload_n\" = 370.0\n"
    "\"rear_wheel.spring_preload_n\" = 550.0\n";

VehicleParams hub_params() {
  VehicleParams p = test::vehicle_params("motocross_prescribed");
  p.front.unsprung_mass_kg = 12.0;
  p.rear.unsprung_mass_kg = 15.0;
  p.frame.inertia_kg_m2 = {9.0, 26.0, 21.0};
  p.front.spring_preload_n = 370.0;
  p.rear.spring_preload_n = 550.0;
  return p;
}

const SingleTrackBody& bike_of(const Simulation& sim) {
  return dynamic_cast<const SingleTrackBody&>(sim.body());
}

// rest: more of the scenario's tables before [start]; extra_params: more [params] lines.
Scenario scenario_text(const std::string& track, double duration, double speed,
                       const std::string& rest = "", const std::string& extra_params = "") {
  return parse_scenario_text(
      "track = \"" + track + "\"\nvehicle = \"motocross_prescribed\"\nduration_s = " +
          std::to_string(duration) + "\n" + kHubParams + extra_params + rest +
          "[start]\nspeed_mps = " + std::to_string(speed) + "\nx = -20\n",
      "unsprung");
}

// The wheel's static load: the whole bike's weight shared by the lever rule about the COM.
double static_load_n(const VehicleParams& p, bool front) {
  const double L = p.steering.wheelbase_m, x = p.com().x;
  return p.total_mass_kg() * kG * (front ? x / L : (L - x) / L);
}

TEST(UnsprungMass, AtRestTheTyreCarriesTheEndAndTheSpringAllButTheWheel) {
  const VehicleParams p = hub_params();
  Simulation sim(scenario_text("flat:size_m=200", 3.0, 0.0));
  while (!sim.done()) sim.step();
  const VehicleState& s = bike_of(sim).vehicle_state();
  for (const bool front : {true, false}) {
    const WheelParams& w = front ? p.front : p.rear;
    const WheelState& ws = front ? s.front : s.rear;
    const double load = static_load_n(p, front);
    SCOPED_TRACE(front ? "front" : "rear");
    EXPECT_NEAR(ws.load_n, load, 0.005 * load);
    EXPECT_NEAR(ws.tyre_deflection_m, load / w.tyre_stiffness_n_per_m, 2e-4);
    const double sag = (load - w.unsprung_mass_kg * kG - w.spring_preload_n) / w.spring_n_per_m;
    EXPECT_NEAR(ws.compression_m, sag, 5e-4);
  }
}

TEST(UnsprungMass, TheBodiesMassesAddUpToTheFilesAndItsCentre) {
  const VehicleParams p = hub_params();
  Simulation sim(scenario_text("flat:size_m=200", 0.5, 0.0));
  const SingleTrackBody& bike = bike_of(sim);
  ASSERT_NE(bike.hub(true), nullptr);
  ASSERT_NE(bike.hub(false), nullptr);
  const double hubs = bike.hub(true)->mass_kg() + bike.hub(false)->mass_kg();
  EXPECT_DOUBLE_EQ(hubs, p.front.unsprung_mass_kg + p.rear.unsprung_mass_kg);
  const MassProperties frame = frame_body_mass_properties(p);
  EXPECT_NEAR(frame.mass_kg + hubs, p.frame.mass_kg, 1e-9);
  // The separation is combine's inverse: the frame body and the hubs (at their file positions)
  // give back the file's frame, tensor and all.
  const MassProperties whole = combine(
      combine(frame, unsprung_mass_properties(p.front, p.steering.wheelbase_m, p.front.radius_m)),
      unsprung_mass_properties(p.rear, 0.0, p.rear.radius_m));
  EXPECT_NEAR(whole.x, p.frame.com.x, 1e-9);
  EXPECT_NEAR(whole.z, p.frame.com.z, 1e-9);
  EXPECT_NEAR(whole.ixx, p.frame.inertia_kg_m2.x, 1e-9);
  EXPECT_NEAR(whole.iyy, p.frame.inertia_kg_m2.y, 1e-9);
  EXPECT_NEAR(whole.izz, p.frame.inertia_kg_m2.z, 1e-9);
  EXPECT_NEAR(whole.ixz, p.frame.inertia_xz_kg_m2, 1e-9);
}

// A wheel kicked with its frame held still rings on its spring and tyre in parallel: at the
// damped frequency sqrt(w0^2 - (c / 2m)^2), w0^2 = (k + k_t) / m, c = c_spring + c_tyre (as its
// integrator steps it, and within 5 % of the continuous law). The
// race damper leaves it one swing; a light one (the law holds for any) lets it ring: the mean
// time between its crossings of rest is half a period.
TEST(UnsprungMass, AKickedWheelRingsAtItsSpringsAndDampersFrequency) {
  VehicleParams p = hub_params();
  constexpr double kKickMps = 0.3, kLightDampingNsPerM = 200.0;
  p.front.damping_n_s_per_m = p.rear.damping_n_s_per_m = kLightDampingNsPerM;
  p.front.rebound_damping_n_s_per_m = p.rear.rebound_damping_n_s_per_m = kLightDampingNsPerM;
  const std::string light =
      "\"front_wheel.damping_n_s_per_m\" = 200.0\n\"rear_wheel.damping_n_s_per_m\" = 200.0\n"
      "\"front_wheel.rebound_damping_n_s_per_m\" = 200.0\n"
      "\"rear_wheel.rebound_damping_n_s_per_m\" = 200.0\n";
  for (const bool front : {true, false}) {
    SCOPED_TRACE(front ? "front" : "rear");
    Simulation sim(scenario_text("flat:size_m=200", 3.0, 0.0, "", light));
    for (int i = 0; i < 480; ++i) sim.step();  // settled
    const SingleTrackBody& bike = bike_of(sim);
    // The frame held: no mass to move (Bullet's static body), at rest where it settled.
    btRigidBody& frame = const_cast<btRigidBody&>(bike.frame());
    frame.setMassProps(0, btVector3(0, 0, 0));
    frame.updateInertiaTensor();
    frame.setLinearVelocity(btVector3(0, 0, 0));
    frame.setAngularVelocity(btVector3(0, 0, 0));
    btRigidBody& hub = const_cast<btRigidBody&>(bike.hub(front)->body());
    const double rest = double(hub.getCenterOfMassPosition().z());
    hub.applyCentralImpulse(btVector3(0, 0, btScalar(kKickMps * bike.hub(front)->mass_kg())));
    std::vector<double> crossings;
    double last = 0;
    for (int i = 0; i < 120; ++i) {
      sim.step();
      const double h = double(hub.getCenterOfMassPosition().z()) - rest;
      if (i > 0 && (last > 0) != (h > 0))
        crossings.push_back(sim.time_s() - h / (h - last) * sim.dt());
      last = h;
    }
    ASSERT_GE(crossings.size(), 4u);
    const WheelParams& w = front ? p.front : p.rear;
    const double m = w.unsprung_mass_kg;
    const double w0_sq = (w.spring_n_per_m + w.tyre_stiffness_n_per_m) / m;
    const double decay = (w.damping_n_s_per_m + w.tyre_damping_n_s_per_m) / (2 * m);
    const double damped = std::sqrt(w0_sq - decay * decay);
    const double half = (crossings[3] - crossings[0]) / 3;
    const double measured = std::numbers::pi / half;
    // Bullet's semi-implicit Euler with the forces of the step's start: v' = v + dt a(x, v),
    // x' = x + dt v', whose step multiplier z solves z^2 - (2 - 2 b dt - w0^2 dt^2) z +
    // (1 - 2 b dt) = 0 (b = decay); its angle per step is the frequency the stepped wheel rings
    // at, some 4 % above the continuous one at w0 dt = 0.37.
    const double dt = sim.dt();
    const double product = 1 - 2 * decay * dt, sum = 2 - 2 * decay * dt - w0_sq * dt * dt;
    const double stepped = std::acos(sum / (2 * std::sqrt(product))) / dt;
    EXPECT_NEAR(measured, stepped, 0.01 * stepped);
    EXPECT_NEAR(measured, damped, 0.05 * damped);
    std::printf(
        "measured: the %s wheel rings at %.1f rad/s; its springs and dampers' %.1f, "
        "stepped at 240 Hz %.1f\n",
        front ? "front" : "rear", measured, damped, stepped);
  }
}

// Over a row of whoops the wheels follow the ground: their vertical acceleration is the bumps';
// the frame on its springs feels less of it. Each wheel leaves the ground at least once and
// lands, and the bike rides through.
TEST(UnsprungMass, OverWhoopsTheWheelsFollowTheGroundAndTheFrameMovesLess) {
  Simulation sim(
      scenario_text("whoops:distance_m=0,count=8,spacing_m=3,height_m=0.25,size_m=300,cell_m=0.25,"
                    "surface=dirt",
                    6.0, 7.0, "[assist]\npitch = 0.0\n[[input]]\nt = 0\nthrottle = 0.12\n"));
  const SingleTrackBody& bike = bike_of(sim);
  const test::WhoopsRide r = test::ride_over(sim, bike, 2.0, 22.0);  // the whoops: 0..24 m
  ASSERT_FALSE(r.fell) << "t " << r.fell_at_s;
  ASSERT_GT(r.samples, 100);
  for (std::size_t w = 0; w < 2; ++w) {
    SCOPED_TRACE(w == 0 ? "front" : "rear");
    RecordProperty(w == 0 ? "front_hub_rms_mps2" : "rear_hub_rms_mps2",
                   std::to_string(r.hub_rms_mps2[w]));
    EXPECT_LT(r.frame_rms_mps2, 0.5 * r.hub_rms_mps2[w])
        << "frame " << r.frame_rms_mps2 << " m/s^2, wheel " << r.hub_rms_mps2[w];
    EXPECT_GE(r.lifts[w], 1);
    EXPECT_GE(r.landings[w], 1);
  }
  RecordProperty("frame_rms_mps2", std::to_string(r.frame_rms_mps2));
  std::printf(
      "measured: over 0.25 m whoops at 7 m/s the frame's vertical acceleration RMS is "
      "%.1f m/s^2, the wheels' %.1f and %.1f; front lifts %d, rear %d\n",
      r.frame_rms_mps2, r.hub_rms_mps2[0], r.hub_rms_mps2[1], r.lifts[0], r.lifts[1]);
}

// The offroad track's own whoops (content/generators/offroad.toml: 8 bumps, 3 m apart, 0.45 m
// high, from 118 m along the centerline), the autopilot riding them at his planned speed from a
// start 20 m before: the frame's vertical acceleration RMS over them is under the wheels', and
// the bike rides through.
TEST(UnsprungMass, OverTheOffroadTracksWhoopsTheFrameMovesLessThanTheWheels) {
  const Track track = resolve_track("offroad", ".", "test", "track");
  ASSERT_GE(track.centerline.size(), 2u);
  // Distance along the centerline to each point.
  std::vector<double> along(track.centerline.size(), 0.0);
  for (std::size_t i = 1; i < along.size(); ++i) {
    const Vec3d& a = track.centerline[i - 1];
    const Vec3d& b = track.centerline[i];
    along[i] = along[i - 1] + std::hypot(b.x - a.x, b.y - a.y);
  }
  constexpr double kStartS = 98.0, kWhoopsFrom = 118.0, kWhoopsTo = 142.0;
  std::size_t at = 0;
  while (at + 1 < along.size() && along[at + 1] < kStartS) ++at;
  const Vec3d& p0 = track.centerline[at];
  const Vec3d& p1 = track.centerline[at + 1];
  const double heading = std::atan2(p1.y - p0.y, p1.x - p0.x) * 180.0 / std::numbers::pi;
  const std::string text =
      "track = \"offroad\"\nvehicle = \"motocross_prescribed\"\nduration_s = 8.0\n" +
      std::string(kHubParams) +
      "[autopilot]\nspeed_mps = 7.3\n[start]\nx = " + std::to_string(p0.x) +
      "\ny = " + std::to_string(p0.y) + "\nheading_deg = " + std::to_string(heading) +
      "\nspeed_mps = 7.0\n";
  Simulation sim(parse_scenario_text(text, "offroad_whoops"));
  const SingleTrackBody& bike = bike_of(sim);
  const btRigidBody& frame = bike.frame();
  const btRigidBody* hubs[2] = {&bike.hub(true)->body(), &bike.hub(false)->body()};
  // Where along the centerline the frame is: the nearest point's distance.
  const auto progress = [&](const btVector3& x) {
    std::size_t best = 0;
    double best_d = 1e30;
    for (std::size_t i = 0; i < track.centerline.size(); ++i) {
      const double d =
          std::hypot(track.centerline[i].x - double(x.x()), track.centerline[i].y - double(x.y()));
      if (d < best_d) best_d = d, best = i;
    }
    return along[best];
  };
  double frame_sq = 0, hub_sq[2] = {0, 0}, last_v[3] = {0, 0, 0};
  int samples = 0;
  bool first = true;
  while (!sim.done()) {
    sim.step();
    ASSERT_FALSE(bike.vehicle_state().crash.falling) << "t " << sim.time_s();
    const double v[3] = {double(frame.getLinearVelocity().z()),
                         double(hubs[0]->getLinearVelocity().z()),
                         double(hubs[1]->getLinearVelocity().z())};
    const double s_here = progress(frame.getCenterOfMassPosition());
    if (!first && s_here > kWhoopsFrom && s_here < kWhoopsTo) {
      frame_sq += std::pow((v[0] - last_v[0]) / sim.dt(), 2);
      for (int w = 0; w < 2; ++w) hub_sq[w] += std::pow((v[w + 1] - last_v[w + 1]) / sim.dt(), 2);
      ++samples;
    }
    for (int i = 0; i < 3; ++i) last_v[i] = v[i];
    first = false;
  }
  ASSERT_GT(samples, 240) << "rode over the whoops for at least a second";
  const double frame_rms = std::sqrt(frame_sq / samples);
  const double front_rms = std::sqrt(hub_sq[0] / samples),
               rear_rms = std::sqrt(hub_sq[1] / samples);
  EXPECT_LT(frame_rms, front_rms);
  EXPECT_LT(frame_rms, rear_rms);
  std::printf(
      "measured: over the offroad whoops the frame's vertical acceleration RMS is %.1f "
      "m/s^2, the wheels' %.1f and %.1f (%d steps)\n",
      frame_rms, front_rms, rear_rms, samples);
}

// The preset's wheels ride rigidly (unsprung_mass_kg = 0), so its tyre keys may be anything;
// with a wheel's own mass they must make a tyre.
TEST(UnsprungMass, TheMotocrossPresetsWheelsRideRigidly) {
  const VehicleParams p = test::vehicle_params("motocross");
  EXPECT_FALSE(p.front.has_unsprung_mass());
  EXPECT_FALSE(p.rear.has_unsprung_mass());
  Simulation sim(parse_scenario_text(
      "track = \"flat\"\nvehicle = \"motocross\"\nduration_s = 0.1\n", "rigid"));
  EXPECT_EQ(bike_of(sim).hub(true), nullptr);
  EXPECT_EQ(bike_of(sim).hub(false), nullptr);
}

TEST(UnsprungMass, ABadWheelMassOrTyreIsAnErrorNamingTheKey) {
  const std::string front = "params.front_wheel.unsprung_mass_kg=12";
  for (const auto& [sets, key] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"params.front_wheel.unsprung_mass_kg=-1"}, "front_wheel.unsprung_mass_kg"},
           {{"params.rear_wheel.unsprung_mass_kg=110"}, "rear_wheel.unsprung_mass_kg"},
           {{front, "params.front_wheel.tyre_stiffness_n_per_m=0"},
            "front_wheel.tyre_stiffness_n_per_m"},
           {{"params.rear_wheel.unsprung_mass_kg=15",
             "params.rear_wheel.tyre_stiffness_n_per_m=5000"},
            "rear_wheel.tyre_stiffness_n_per_m"},
           {{front, "params.front_wheel.tyre_deflection_limit_m=0.5"},
            "front_wheel.tyre_deflection_limit_m"},
           {{front, "params.front_wheel.tyre_deflection_limit_m=0"},
            "front_wheel.tyre_deflection_limit_m"},
           {{front, "params.rear_wheel.unsprung_mass_kg=15"}, "frame.inertia_kg_m2"}}) {
    try {
      test::run_text("track = \"flat\"\nvehicle = \"motocross_prescribed\"\nduration_s = 0.1\n",
                     sets);
      ADD_FAILURE() << sets.back() << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(e.key().find(key), std::string::npos) << sets.back() << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace singletrack
