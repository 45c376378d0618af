// Cost of one vehicle step against bare Bullet baselines on the same heightfield (issue
// "Single-track vehicle", performance): the full bicycle step, a box resting on the terrain,
// and a body held up by two raycast springs without touching it.
//
//   build/vehicle_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>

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
// terrain contact for Bullet to solve.
void BM_BareBulletTwoRayHover(benchmark::State& state) {
  auto track = std::make_shared<const Track>(make_procedural_track(kTrack));
  World world(track, WorldSettings{});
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
std::vector<std::pair<double, double>> probe_set(double x) {
  return {{x + 1.315, 0.0}, {x + 1.465, 0.0}, {x, 0.05}, {x, -0.05}};
}

void BM_ProbeSetEmbree(benchmark::State& state) {
  const Track track = make_procedural_track(kTrack);
  ProbeScene probes(track);
  std::vector<std::optional<ProbeHit>> hits;
  double x = -100;
  for (auto _ : state) {
    probes.heights_at(probe_set(x), hits);
    x = x > 100 ? -100 : x + 0.03;
    benchmark::DoNotOptimize(hits.data());
  }
  state.SetItemsProcessed(state.iterations() * 4);
}
BENCHMARK(BM_ProbeSetEmbree);

void BM_ProbeSetBullet(benchmark::State& state) {
  auto track = std::make_shared<const Track>(make_procedural_track(kTrack));
  World world(track, WorldSettings{});
  double x = -100;
  for (auto _ : state) {
    for (const auto& [px, py] : probe_set(x)) {
      auto hit = world.ray_cast(btVector3(btScalar(px), btScalar(py), 10),
                                btVector3(btScalar(px), btScalar(py), -10));
      benchmark::DoNotOptimize(hit);
    }
    x = x > 100 ? -100 : x + 0.03;
  }
  state.SetItemsProcessed(state.iterations() * 4);
}
BENCHMARK(BM_ProbeSetBullet);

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
