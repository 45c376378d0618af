// Cost of one vehicle step against bare Bullet baselines on the same heightfield (issue
// "Single-track vehicle", performance): the full bicycle step, a box resting on the terrain,
// and a body held up by two raycast springs without touching it.
//
//   build/vehicle_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <chrono>
#include <memory>

#include "singletrack/probe_scene.hpp"
#include "singletrack/procedural.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"
#include "singletrack/world.hpp"

namespace singletrack {
namespace {

// 1025 x 1025 samples at 0.25 m: the size of a baked content track.
const char* kTrack = "flat:size_m=256,cell_m=0.25";
// The same with a 100 m wall 50 m off (an obstacle in the probe scene).
const char* kWallTrack =
    "wall:distance_m=50,height_m=1.5,angle_deg=60,size_m=256,cell_m=0.25,length_m=100";
constexpr double kDt = 1.0 / 240;

void BM_BicycleStep(benchmark::State& state) {
  const Scenario s =
      parse_scenario_text(std::string("track = \"") + kTrack +
                              "\"\nvehicle = \"bicycle\"\nduration_s = 86400.0\n"
                              "[start]\nx = -100.0\nspeed_mps = 8.0\n[[input]]\nt = 0.0\n"
                              "power_w = 250.0\nlean_deg = 10.0\n",
                          "bench");
  Simulation sim(s);
  for (int i = 0; i < 240; ++i) sim.step();  // settled into the turn
  for (auto _ : state) sim.step();
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BicycleStep);

// The free-steering benchmark bicycle (frame and front assembly on its hinge; the rider part of
// the frame) coasting self-stable at 5 m/s, at the 1000 steps/s it needs. Uncontrolled it rides
// straight: every 2 s of simulated time it is put back where it was (a snapshot, untimed), so it
// neither leaves the track nor, the weave slowly growing at this step rate, falls (a fallen
// bike's boxes on the ground cost Bullet's narrow phase most of a step).
void BM_FreeSteeringBicycleStep(benchmark::State& state) {
  const Scenario s =
      parse_scenario_text(std::string("track = \"") + kTrack +
                              "\"\nvehicle = \"meijaard_benchmark\"\nduration_s = 86400.0\n"
                              "[start]\nx = -100.0\nspeed_mps = 5.0\nroll_rate_dps = 1.0\n",
                          "bench");
  Simulation sim(s);
  for (int i = 0; i < 240; ++i) sim.step();
  for (auto _ : state) sim.step();
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FreeSteeringBicycleStep);

void BM_BareBulletBoxResting(benchmark::State& state) {
  auto track = std::make_shared<const Track>(make_procedural_track(kTrack));
  WorldSettings settings;
  settings.internal_edge_fix = state.range(0) != 0;
  World world(track, settings);
  btBoxShape shape(btVector3(0.5f, 0.25f, 0.25f));
  btDefaultMotionState motion(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 0.25f)));
  btVector3 inertia;
  shape.calculateLocalInertia(10.0f, inertia);
  btRigidBody body(btRigidBody::btRigidBodyConstructionInfo(10.0f, &motion, &shape, inertia));
  body.setActivationState(DISABLE_DEACTIVATION);
  world.dynamics().addRigidBody(&body);
  for (int i = 0; i < 240; ++i) world.step(kDt);
  for (auto _ : state) world.step(kDt);
  world.dynamics().removeRigidBody(&body);
  state.SetItemsProcessed(state.iterations());
}
// Argument: 1 = with our internal-edge handling in the contact callback, 0 = without.
BENCHMARK(BM_BareBulletBoxResting)->Arg(1)->Arg(0);

// What a raycast-wheeled body can approach: two ray casts and two spring forces per step, no
// terrain contact for Bullet to solve -- in Bullet as it comes (its own narrow phase for the
// box over the terrain, its rayTest for the rays, every box updated every step: our skip of
// clear pairs, direct terrain rays and static boxes held are the vehicle's, not the
// baseline's). It has no constraints, so the solver's early stop does not touch it.
void BM_BareBulletTwoRayHover(benchmark::State& state) {
  auto track = std::make_shared<const Track>(make_procedural_track(kTrack));
  WorldSettings bare;
  bare.skip_clear_terrain_pairs = false;
  bare.direct_terrain_rays = false;
  bare.static_boxes_once = false;
  World world(track, bare);
  btBoxShape shape(btVector3(0.5f, 0.1f, 0.1f));
  btDefaultMotionState motion(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 0.6f)));
  btVector3 inertia;
  shape.calculateLocalInertia(10.0f, inertia);
  btRigidBody body(btRigidBody::btRigidBodyConstructionInfo(10.0f, &motion, &shape, inertia));
  body.setActivationState(DISABLE_DEACTIVATION);
  body.setDamping(0.5f, 0.5f);
  world.dynamics().addRigidBody(&body);
  const int id = world.add_pre_step([&](double) {
    for (float x : {-0.5f, 0.5f}) {
      const btVector3 mount = body.getWorldTransform() * btVector3(x, 0, 0);
      const auto hit = world.ray_cast(mount, mount - btVector3(0, 0, 1.0f));
      if (!hit) continue;
      const float compression = 0.6f - (mount.z() - hit->point.z());
      if (compression > 0)
        body.applyForce(btVector3(0, 0, 2000.0f * compression),
                        mount - body.getCenterOfMassPosition());
    }
  });
  for (int i = 0; i < 480; ++i) world.step(kDt);
  for (auto _ : state) world.step(kDt);
  world.remove_pre_step(id);
  world.dynamics().removeRigidBody(&body);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BareBulletTwoRayHover);

// --- Probes (issue "Embree probing"): the per-step probe set and long look-ahead rays, through
// Embree and through Bullet's rayTest, on the same 1025 x 1025 terrain.

// The vertical probes of every step around a bike at (x, 0): the front wheel's tip, the ground
// just beyond it, and the two banking probes (the contacts come from the wheel casts; the side
// probes are cast only when the tip meets something).
// Filled in place, as the vehicle fills its own (no allocation per step).
void probe_set(double x, std::vector<std::pair<double, double>>& points) {
  points.assign({{x + 1.315, 0.0}, {x + 1.465, 0.0}, {x, 0.05}, {x, -0.05}});
}

// The probe set as four vertical rays through the whole Embree scene (terrain and obstacles),
// one rtcIntersect4 packet.
void BM_ProbeSetEmbree(benchmark::State& state) {
  const Track track = make_procedural_track(kTrack);
  ProbeScene probes(track);
  std::vector<std::optional<ProbeHit>> hits;
  std::vector<std::pair<double, double>> points;
  std::vector<ProbeRay> rays;
  double x = -100;
  for (auto _ : state) {
    probe_set(x, points);
    rays.clear();
    for (const auto& [px, py] : points) rays.push_back({{px, py, 10.0}, {0, 0, -1}, 20.0});
    probes.cast_many(rays, hits);
    x = x > 100 ? -100 : x + 0.03;
    benchmark::DoNotOptimize(hits.data());
  }
  state.SetItemsProcessed(state.iterations() * 4);
}
BENCHMARK(BM_ProbeSetEmbree);

// The probe set as the vehicle takes it (ProbeScene::heights_at): the terrain from the grid's
// own triangles, obstacles by an rtcIntersect4 packet through their own scene. Argument 1: a
// track with an obstacle (a 100 m wall beside the probes), 0: none.
void BM_ProbeSetHeights(benchmark::State& state) {
  const Track track = make_procedural_track(state.range(0) ? kWallTrack : kTrack);
  ProbeScene probes(track);
  std::vector<std::optional<ProbeHit>> hits;
  std::vector<std::pair<double, double>> points;
  double x = -100;
  for (auto _ : state) {
    probe_set(x, points);
    probes.heights_at(points, hits);
    x = x > 100 ? -100 : x + 0.03;
    benchmark::DoNotOptimize(hits.data());
  }
  state.SetItemsProcessed(state.iterations() * 4);
}
BENCHMARK(BM_ProbeSetHeights)->Arg(0)->Arg(1);

void BM_ProbeSetBullet(benchmark::State& state) {
  auto track = std::make_shared<const Track>(make_procedural_track(kTrack));
  World world(track, WorldSettings{});
  std::vector<std::pair<double, double>> points;
  double x = -100;
  for (auto _ : state) {
    probe_set(x, points);
    for (const auto& [px, py] : points) {
      auto hit = world.ray_cast(btVector3(btScalar(px), btScalar(py), 10),
                                btVector3(btScalar(px), btScalar(py), -10));
      benchmark::DoNotOptimize(hit);
    }
    x = x > 100 ? -100 : x + 0.03;
  }
  state.SetItemsProcessed(state.iterations() * 4);
}
BENCHMARK(BM_ProbeSetBullet);

// The probe share measured robustly on a shared machine: blocks of 64 vehicle steps and 64
// probe sets alternate inside one loop, each block timed, so a change of load hits both alike.
// Counters: step_ns, probe_set_ns and share_pct = probe set / step. Argument 1: both on the
// track with a wall (obstacle rays included), 0: the flat track.
void BM_ProbeShareOfStep(benchmark::State& state) {
  const char* track_spec = state.range(0) ? kWallTrack : kTrack;
  const Scenario s =
      parse_scenario_text(std::string("track = \"") + track_spec +
                              "\"\nvehicle = \"bicycle\"\nduration_s = 86400.0\n"
                              "[start]\nx = -100.0\nspeed_mps = 8.0\n[[input]]\nt = 0.0\n"
                              "power_w = 250.0\nlean_deg = 10.0\n",
                          "bench");
  Simulation sim(s);
  for (int i = 0; i < 240; ++i) sim.step();
  const Track track = make_procedural_track(track_spec);
  ProbeScene probes(track);
  std::vector<std::optional<ProbeHit>> hits;
  std::vector<std::pair<double, double>> points;
  double x = -100, step_s = 0, probe_s = 0;
  constexpr int kBlock = 64;
  using Clock = std::chrono::steady_clock;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (int i = 0; i < kBlock; ++i) sim.step();
    const auto t1 = Clock::now();
    for (int i = 0; i < kBlock; ++i) {
      probe_set(x, points);
      probes.heights_at(points, hits);
      x = x > 100 ? -100 : x + 0.03;
      benchmark::DoNotOptimize(hits.data());
    }
    const auto t2 = Clock::now();
    step_s += std::chrono::duration<double>(t1 - t0).count();
    probe_s += std::chrono::duration<double>(t2 - t1).count();
  }
  const double n = double(state.iterations()) * kBlock;
  state.counters["step_ns"] = step_s / n * 1e9;
  state.counters["probe_set_ns"] = probe_s / n * 1e9;
  state.counters["share_pct"] = 100.0 * probe_s / step_s;
}
BENCHMARK(BM_ProbeShareOfStep)->Arg(0)->Arg(1);

// A 100 m look-ahead ray, slanted down onto the terrain far ahead.
void BM_LongRayEmbree(benchmark::State& state) {
  const Track track = make_procedural_track(kTrack);
  ProbeScene probes(track);
  double y = -50;
  for (auto _ : state) {
    auto hit = probes.cast({{-60.0, y, 1.5}, {0.99989, 0.0, -0.015}, 100.0});
    benchmark::DoNotOptimize(hit);
    y = y > 50 ? -50 : y + 0.01;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LongRayEmbree);

void BM_LongRayBullet(benchmark::State& state) {
  auto track = std::make_shared<const Track>(make_procedural_track(kTrack));
  World world(track, WorldSettings{});
  double y = -50;
  for (auto _ : state) {
    auto hit =
        world.ray_cast(btVector3(-60.0f, btScalar(y), 1.5f), btVector3(40.0f, btScalar(y), 0.0f));
    benchmark::DoNotOptimize(hit);
    y = y > 50 ? -50 : y + 0.01;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LongRayBullet);

}  // namespace
}  // namespace singletrack

BENCHMARK_MAIN();
