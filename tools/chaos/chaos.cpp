#include "chaos.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>

#include "singletrack/simulation.hpp"
#include "singletrack/text_format.hpp"
#include "singletrack/world.hpp"

namespace singletrack::chaos {

namespace {

// A small, fixed generator: the same seed gives the same episode on every machine.
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * double(next() >> 11) * 0x1p-53; }
  bool chance(double p) { return uniform(0, 1) < p; }
};

// Kinetic (linear and rotational) and potential energy of every moving rigid body, J (the body
// adds what it holds besides: Body::stored_energy_j).
double mechanical_energy(const btDiscreteDynamicsWorld& world, double g) {
  double e = 0;
  const btCollisionObjectArray& objects = world.getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    const btRigidBody* rb = btRigidBody::upcast(objects[i]);
    if (!rb || rb->getInvMass() == 0) continue;
    const double m = 1.0 / double(rb->getInvMass());
    const btVector3 v = rb->getLinearVelocity(), w = rb->getAngularVelocity();
    const btVector3 iw = rb->getInvInertiaTensorWorld().inverse() * w;
    e += 0.5 * m * double(v.length2()) + 0.5 * double(w.dot(iw)) +
         m * g * double(rb->getCenterOfMassPosition().z());
  }
  return e;
}

}  // namespace

double total_energy_j(Simulation& sim) {
  return mechanical_energy(sim.world().dynamics(), sim.environment().gravity_mps2) +
         sim.body().stored_energy_j();
}

EpisodeResult run_episode(const EpisodeSpec& spec) {
  EpisodeResult out;
  Rng rng{spec.seed * 0x9E3779B97F4A7C15ull + 1};
  std::string track = spec.track;
  double start_speed = 0;
  if (spec.kind == EpisodeKind::wall) {
    track = "wall:distance_m=40,height_m=2,angle_deg=" + std::to_string(rng.uniform(5, 90)) +
            ",size_m=400";
    start_speed = 40;
  }
  std::string text = "track = " + io::toml_string(track) +
                     "\nvehicle = " + io::toml_string(spec.vehicle) + "\nduration_s = ";
  text.append(std::to_string(spec.duration_s));
  text.append("\n[start]\nspeed_mps = ").append(std::to_string(start_speed)).append("\n");
  try {
    Simulation sim(parse_scenario_text(text, "chaos"));
    btDiscreteDynamicsWorld& world = sim.world().dynamics();
    const Heightmap& hm = sim.track().heightmap;
    if (spec.kind == EpisodeKind::drop) {
      // Lift everything 20 m and let it fall.
      btCollisionObjectArray& objects = world.getCollisionObjectArray();
      for (int i = 0; i < objects.size(); ++i)
        if (btRigidBody* rb = btRigidBody::upcast(objects[i]); rb && rb->getInvMass() > 0) {
          btTransform xf = rb->getWorldTransform();
          xf.getOrigin() += btVector3(0, 0, 20);
          rb->setWorldTransform(xf);
          rb->setInterpolationWorldTransform(xf);
          if (rb->getMotionState()) rb->getMotionState()->setWorldTransform(xf);
        }
    }
    Controls c;
    double segment_end = 0, coast_from = -1, coast_energy = 0;
    std::size_t events_seen = 0;
    bool coasting = false;
    while (!sim.done()) {
      const double t = sim.time_s();
      if (t >= segment_end) {
        // A new segment: short ones switch rapidly, long ones hold.
        segment_end = t + (rng.chance(0.3) ? rng.uniform(0.02, 0.2) : rng.uniform(0.3, 2.5));
        coasting = spec.kind != EpisodeKind::wall && rng.chance(0.3);
        const bool extreme = rng.chance(0.3);
        if (spec.kind == EpisodeKind::wall) {
          c = Controls{};
          c.throttle = 1.0;
        } else if (coasting) {
          c.throttle = 0;
          c.brake_front = c.brake_rear = 0;  // the lean is held: coasting means no new input
        } else {
          c.throttle = extreme ? double(rng.next() % 2) : rng.uniform(0, 1);
          c.brake_front = rng.chance(0.3) ? (extreme ? 1.0 : rng.uniform(0, 1)) : 0.0;
          c.brake_rear = rng.chance(0.3) ? (extreme ? 1.0 : rng.uniform(0, 1)) : 0.0;
          c.lean_deg = extreme ? (rng.chance(0.5) ? -80.0 : 80.0) : rng.uniform(-50, 50);
          c.rider_lean = extreme ? (rng.chance(0.5) ? -1.0 : 1.0) : rng.uniform(-1, 1);
        }
        coast_from = -1;
      }
      sim.set_live_controls(c);
      sim.step();
      ++out.steps;
      // No rigid body's centre below the ground (where there is ground under it).
      const btCollisionObjectArray& objects = world.getCollisionObjectArray();
      for (int i = 0; i < objects.size(); ++i) {
        const btRigidBody* rb = btRigidBody::upcast(objects[i]);
        if (!rb || rb->getInvMass() == 0) continue;
        const btVector3 p = rb->getCenterOfMassPosition();
        if (!hm.contains(p.x(), p.y())) continue;
        const double below = hm.height(p.x(), p.y()) - double(p.z());
        if (below > out.deepest_below_terrain_m) {
          out.deepest_below_terrain_m = below;
          out.deepest_at_s = sim.time_s();
        }
      }
      // Coasting with everything on the ground and settled, nothing happening (an event -- a
      // reset's placement, a slowdown -- starts the stretch again): the energy may only fall.
      const bool quiet = sim.events().size() == events_seen;
      events_seen = sim.events().size();
      const BodyPose pose = sim.body().pose();
      // The lean settled too: the stabiliser (seed 000 sec. 4.3) is a torque that works while
      // the roll moves towards its target; held there it does no work.
      const double roll_deg = sim.body().state().roll_rad * 180 / 3.14159265358979;
      const bool lean_held =
          std::fabs(pose.lean_target_rad * 180 / 3.14159265358979 - c.lean_deg) < 1.0 &&
          std::fabs(roll_deg - c.lean_deg) < 2.0;
      const bool settled = coasting && quiet && lean_held && !pose.falling &&
                           sim.body().state().ground_contact &&
                           std::all_of(pose.wheels.begin(), pose.wheels.end(),
                                       [](const WheelPose& w) { return w.contact; });
      if (!settled) {
        coast_from = -1;
      } else if (coast_from < 0) {
        coast_from = sim.time_s();
        coast_energy =
            total_energy_j(sim) - sim.body().stabiliser_work_j() - sim.body().rider_steer_work_j();
      } else if (sim.time_s() - coast_from > 0.5) {
        // What the stabiliser put in is an actuator's work, as the drive's would be.
        const double gain = total_energy_j(sim) - sim.body().stabiliser_work_j() -
                            sim.body().rider_steer_work_j() - coast_energy;
        out.largest_coasting_gain_j = std::max(out.largest_coasting_gain_j, gain);
      }
    }
    std::vector<double> falls;
    for (const Event& e : sim.events()) {
      if (e.type == "fall_start") ++out.falls, falls.push_back(e.t);
      if (e.type == "reset") ++out.resets;
    }
    out.invalid_states = int(sim.invalid_state_steps().size());
    // Every fall ends in a reset (unless the episode ended first).
    for (double t : falls) {
      bool reset = false;
      for (const Event& e : sim.events()) reset = reset || (e.type == "reset" && e.t >= t);
      if (!reset && t < spec.duration_s - 4.0)
        out.violations.push_back("a fall at t = " + std::to_string(t) + " s was never reset");
    }
  } catch (const std::exception& e) {
    out.violations.push_back(std::string("threw: ") + e.what());
  }
  if (out.invalid_states > 0)
    out.violations.push_back(std::to_string(out.invalid_states) + " non-finite states");
  if (out.deepest_below_terrain_m > kMaxBelowTerrainM)
    out.violations.push_back("a body " + std::to_string(out.deepest_below_terrain_m) +
                             " m below the terrain at t = " + std::to_string(out.deepest_at_s));
  if (out.largest_coasting_gain_j > kCoastingToleranceJ)
    out.violations.push_back("coasting gained " + std::to_string(out.largest_coasting_gain_j) +
                             " J");
  return out;
}

std::vector<EpisodeSpec> campaign(const std::vector<std::string>& tracks,
                                  const std::vector<std::string>& vehicles, int per_pair,
                                  double duration_s, std::uint64_t seed) {
  std::vector<EpisodeSpec> out;
  std::uint64_t n = seed;
  for (const auto& track : tracks)
    for (const auto& vehicle : vehicles)
      for (int i = 0; i < per_pair; ++i) {
        // Mostly random inputs; every fifth a drop from 20 m, every tenth a wall at 40 m/s.
        const EpisodeKind kind = i % 10 == 9  ? EpisodeKind::wall
                                 : i % 5 == 4 ? EpisodeKind::drop
                                              : EpisodeKind::random_inputs;
        out.push_back({track, vehicle, kind, duration_s, ++n});
      }
  return out;
}

}  // namespace singletrack::chaos
