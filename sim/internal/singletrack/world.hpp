// The Bullet world a run steps: the track's heightfield and obstacles as static ground, and
// whatever bodies the vehicle adds. Holds the Track (Bullet does not copy heightfield data).
#pragma once

#include <btBulletDynamicsCommon.h>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "singletrack/probe_scene.hpp"
#include "singletrack/state_hasher.hpp"
#include "singletrack/track.hpp"

class btHeightfieldTerrainShape;

namespace singletrack {

class CanonicalDispatcher;

// What a static collision object of the ground is made of; stored as the Bullet object's user
// pointer so the contact callback can set friction from the surface under each contact.
struct GroundTag {
  const Heightmap* heightmap = nullptr;  // set for the terrain: surface per sample
  std::uint8_t surface = 0;              // for obstacles: their one surface
  bool is_terrain = false;
  bool internal_edge_fix = false;  // terrain only: straighten internal-edge normals
};

struct RayHit {
  btVector3 point;
  btVector3 normal;     // of the hit triangle or shape
  double fraction = 0;  // along from -> to
  const btCollisionObject* object = nullptr;
};

struct WorldSettings {
  double gravity_mps2 = 9.80665;
  // Straightens contact normals at the heightfield's internal edges (world/internal_edges.hpp).
  bool internal_edge_fix = true;
  // Skips Bullet's narrow phase for a body whose box is above every terrain sample under it
  // (world.cpp, near_callback): the same contacts, less work. Off: Bullet's own narrow phase
  // for every pair (the benchmarks' bare-Bullet baselines; the test that both give one run).
  bool skip_clear_terrain_pairs = true;
  // Casts a ray straight at the heightfield where the terrain is the only static ground (no
  // obstacles): the same hit as Bullet's rayTest, bit for bit, without its broadphase walk.
  bool direct_terrain_rays = true;
  // The static ground's boxes (terrain, obstacles) are given to the broadphase once, when they
  // are added: they never move, and Bullet otherwise recomputes every object's box at every
  // step (70 obstacle meshes on the offroad track). Off: Bullet's own world, every box every
  // step (the bare baselines).
  bool static_boxes_once = true;
};

// The changing part of a Bullet world at one instant (World::save_dynamics): each rigid body's
// pose and velocities, and each contact manifold's points -- their impulses warm-start the
// next solve, so without them a restored run would leave the original within a step of any
// contact. Bodies and manifolds are named by their place in the world's collision objects.
struct DynamicsSnapshot {
  struct RigidBody {
    int index = 0;
    btTransform transform, interpolation_transform;
    btVector3 linear_velocity, angular_velocity;
    btVector3 interpolation_linear_velocity, interpolation_angular_velocity;
    btScalar hit_fraction = 1, deactivation_time = 0;
    int activation_state = 0;
  };
  struct Manifold {
    int index0 = 0, index1 = 0;
    std::vector<btManifoldPoint> points;
  };
  std::vector<RigidBody> bodies;
  std::vector<Manifold> manifolds;  // in the dispatcher's order (the solver's)
};

class World {
 public:
  // `probes`: a probe scene of this track to use (built by an earlier world of the same track:
  // it is constant in what it answers), or null to build one on first use.
  World(std::shared_ptr<const Track> track, const WorldSettings& settings,
        std::shared_ptr<ProbeScene> probes = nullptr);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const Track& track() const { return *track_; }
  btDiscreteDynamicsWorld& dynamics() { return *dynamics_; }
  const btDiscreteDynamicsWorld& dynamics() const { return *dynamics_; }
  const btCollisionObject& terrain_object() const { return *terrain_; }

  // Advances the simulation by exactly dt seconds (one Bullet step, no interpolation).
  void step(double dt);

  // Called at the start of every Bullet step, before forces are integrated (Bullet's pre-tick
  // callback): where vehicles apply their forces, inside the step. Returns an id for removal.
  int add_pre_step(std::function<void(double dt)> fn);
  void remove_pre_step(int id);

  // The dynamic state, and putting it back into a world built the same way (the same track,
  // the same bodies added in the same order); throws std::invalid_argument where the saved
  // bodies do not match this world's.
  DynamicsSnapshot save_dynamics() const;
  void restore_dynamics(const DynamicsSnapshot& snapshot);
  // Every rigid body's pose and velocities, into the state hash.
  void hash_dynamics(StateHasher& hasher) const;

  // First hit of the static ground (terrain and obstacles) along from -> to.
  std::optional<RayHit> ray_cast(const btVector3& from, const btVector3& to) const;

  // The Embree probe scene of this track, built on first use.
  ProbeScene& probes();
  std::shared_ptr<ProbeScene> shared_probes();

  // World position of the heightfield's local origin: Bullet centres the shape on its grid and
  // at (min + max) / 2 of its height range.
  btVector3 terrain_origin() const { return terrain_origin_; }

 private:
  std::shared_ptr<const Track> track_;
  WorldSettings settings_;
  std::unique_ptr<btDefaultCollisionConfiguration> config_;
  std::unique_ptr<CanonicalDispatcher> dispatcher_;
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver_;
  std::unique_ptr<btDiscreteDynamicsWorld> dynamics_;
  std::unique_ptr<btHeightfieldTerrainShape> terrain_shape_;
  std::unique_ptr<btCollisionObject> terrain_;
  // True while the terrain is the only static object (ray_cast may go to it directly).
  bool terrain_is_only_ground() const;
  GroundTag terrain_tag_;
  std::vector<std::unique_ptr<btTriangleMesh>> obstacle_meshes_;
  std::vector<std::unique_ptr<btCollisionShape>> obstacle_shapes_;
  std::vector<std::unique_ptr<btCollisionObject>> obstacle_objects_;
  std::vector<std::unique_ptr<GroundTag>> obstacle_tags_;
  btVector3 terrain_origin_;
  std::vector<std::pair<int, std::function<void(double)>>> pre_steps_;
  std::shared_ptr<ProbeScene> probes_;
  int next_pre_step_id_ = 0;
  friend void world_pre_tick(btDynamicsWorld* world, btScalar dt);
};

}  // namespace singletrack
