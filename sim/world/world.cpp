#include "singletrack/world.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletCollision/NarrowPhaseCollision/btRaycastCallback.h>

#include <mutex>

#include "singletrack/surfaces.hpp"
#include "world/canonical_dispatcher.hpp"
#include "world/internal_edges.hpp"

namespace singletrack {

namespace {

// The solver's early stop, (m/s)^2: see World::World.
constexpr btScalar kSolverResidualThreshold = 1e-8f;

// Bullet's world, but for the boxes of the static ground (terrain, obstacles): they stay where
// the broadphase put them when they were added, since they never move; Bullet recomputes every
// object's box every step. Nothing else changes (activation, pairs, contacts).
class HeldGroundWorld final : public btDiscreteDynamicsWorld {
 public:
  using btDiscreteDynamicsWorld::btDiscreteDynamicsWorld;
  void updateAabbs() override {
    for (int i = 0; i < m_collisionObjects.size(); ++i)
      if (!m_collisionObjects[i]->isStaticObject()) updateSingleAabb(m_collisionObjects[i]);
  }
};

const GroundTag* ground_tag(const btCollisionObjectWrapper* w) {
  return static_cast<const GroundTag*>(w->getCollisionObject()->getUserPointer());
}

// Called by Bullet for every contact point it adds or refreshes with a ground object (those
// carry CF_CUSTOM_MATERIAL_CALLBACK). Sets friction and rolling resistance from the surface
// under the contact and straightens normals at the heightfield's internal edges.
bool on_ground_contact(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int, int,
                       const btCollisionObjectWrapper* w1, int, int) {
  const GroundTag* tag0 = ground_tag(w0);
  const GroundTag* tag1 = ground_tag(w1);
  const bool ground_is_b = tag1 != nullptr;
  const GroundTag* tag = ground_is_b ? tag1 : tag0;
  if (!tag) return false;
  const btCollisionObjectWrapper* ground = ground_is_b ? w1 : w0;
  const btCollisionObject* body = (ground_is_b ? w0 : w1)->getCollisionObject();

  std::uint8_t surface_id = tag->surface;
  if (tag->is_terrain) {
    const btVector3& p = ground_is_b ? cp.m_positionWorldOnB : cp.m_positionWorldOnA;
    surface_id = tag->heightmap->surface_at(p.x(), p.y());
    // Only for bodies that roll on the terrain (a sphere): the bump at an internal edge is what
    // knocks them off line. A box (a fallen frame or rider) has corners and flat faces; the
    // straightened contact, taken at its deepest point along a neighbouring triangle's plane,
    // let a tumbling box sink into the ground (found by the chaos episodes).
    const int body_shape = body->getCollisionShape()->getShapeType();
    if (tag->internal_edge_fix &&
        ground->getCollisionShape()->getShapeType() == TRIANGLE_SHAPE_PROXYTYPE &&
        (body_shape == SPHERE_SHAPE_PROXYTYPE || body_shape == CAPSULE_SHAPE_PROXYTYPE))
      straighten_terrain_contact(cp, ground, ground_is_b ? w0 : w1, ground_is_b, *tag->heightmap);
  }
  const Surface& surface = SurfaceTable::standard().by_id(surface_id);
  // A body's friction is a factor on the surface's mu; its rolling friction is the lever arm
  // (m) that turns the surface's crr into a resisting torque: torque = crr * N * lever.
  cp.m_combinedFriction = btScalar(body->getFriction() * surface.mu);
  cp.m_combinedRollingFriction = btScalar(body->getRollingFriction() * surface.crr);
  cp.m_combinedSpinningFriction = 0;
  cp.m_combinedRestitution = btScalar(body->getRestitution());
  return true;
}

// Bullet's narrow phase for a pair, except a body over the terrain that cannot touch it. The
// terrain's bounding box spans all its heights, so every body above it is a broadphase pair with
// it at every step, and the narrow phase visits every triangle under the body's box though none
// is near: 10 % of a riding bicycle's step for its three boxes (docs/PERFORMANCE.md). A box
// whose bottom is above every terrain sample under it by the contact threshold makes no contact
// this step; its manifold with the terrain is emptied (as the narrow phase would find it) and
// the triangles are left alone.
void near_callback(btBroadphasePair& pair, btCollisionDispatcher& dispatcher,
                   const btDispatcherInfo& info) {
  auto* a = static_cast<btCollisionObject*>(pair.m_pProxy0->m_clientObject);
  auto* b = static_cast<btCollisionObject*>(pair.m_pProxy1->m_clientObject);
  const auto* tag_a = static_cast<const GroundTag*>(a->getUserPointer());
  const auto* tag_b = static_cast<const GroundTag*>(b->getUserPointer());
  const bool terrain_a = tag_a && tag_a->is_terrain, terrain_b = tag_b && tag_b->is_terrain;
  if (terrain_a != terrain_b) {
    const GroundTag& terrain = terrain_a ? *tag_a : *tag_b;
    const btBroadphaseProxy& body = terrain_a ? *pair.m_pProxy1 : *pair.m_pProxy0;
    const btVector3& lo = body.m_aabbMin;
    const btVector3& hi = body.m_aabbMax;
    const double top = terrain.heightmap->max_height_in(lo.x(), lo.y(), hi.x(), hi.y());
    if (double(lo.z()) > top + double(gContactBreakingThreshold)) {
      if (pair.m_algorithm) {
        btManifoldArray manifolds;
        pair.m_algorithm->getAllContactManifolds(manifolds);
        for (int i = 0; i < manifolds.size(); ++i) manifolds[i]->clearManifold();
      }
      return;
    }
  }
  btCollisionDispatcher::defaultNearCallback(pair, dispatcher, info);
}

}  // namespace

void world_pre_tick(btDynamicsWorld* dynamics, btScalar dt) {
  auto* world = static_cast<World*>(dynamics->getWorldUserInfo());
  for (auto& [id, fn] : world->pre_steps_) fn(double(dt));
}

World::World(std::shared_ptr<const Track> track, const WorldSettings& settings,
             std::shared_ptr<ProbeScene> probes)
    : track_(std::move(track)), settings_(settings), probes_(std::move(probes)) {
  // Bullet's contact callback is one global for every world: set once, so that worlds built
  // on several threads at once (batch runs) do not race on it.
  static std::once_flag callback_set;
  std::call_once(callback_set, [] { gContactAddedCallback = &on_ground_contact; });
  config_ = std::make_unique<btDefaultCollisionConfiguration>();
  dispatcher_ = std::make_unique<CanonicalDispatcher>(config_.get());
  if (settings.skip_clear_terrain_pairs) dispatcher_->setNearCallback(&near_callback);
  broadphase_ = std::make_unique<btDbvtBroadphase>();
  solver_ = std::make_unique<btSequentialImpulseConstraintSolver>();
  dynamics_ = settings.static_boxes_once
                  ? std::make_unique<HeldGroundWorld>(dispatcher_.get(), broadphase_.get(),
                                                      solver_.get(), config_.get())
                  : std::make_unique<btDiscreteDynamicsWorld>(dispatcher_.get(), broadphase_.get(),
                                                              solver_.get(), config_.get());
  dynamics_->setGravity(btVector3(0, 0, btScalar(-settings.gravity_mps2)));
  dynamics_->setInternalTickCallback(&world_pre_tick, this, true);
  // Friction in both tangent directions: with Bullet's default single direction (taken from
  // the sliding velocity, or an arbitrary tangent when there is none) a body starting at rest on
  // a slope is pushed sideways.
  dynamics_->getSolverInfo().m_solverMode |= SOLVER_USE_2_FRICTION_DIRECTIONS;
  // The solver stops iterating once its last sweep changed the constraints' velocities by
  // less than this (the sum of their squares, (m/s)^2): a hinge or a rider's mount solved that
  // far is done (1e-4 m/s moves a joint 0.4 um in a step at 240 Hz, and the joint's own error
  // correction takes that back), and Bullet's default of 0 ran every iteration every step.
  dynamics_->getSolverInfo().m_leastSquaresResidualThreshold = kSolverResidualThreshold;

  const Heightmap& hm = track_->heightmap;
  const float lo = hm.min_height();
  const float hi = hm.max_height();
  // Flat terrain: give Bullet a non-empty height range.
  const btScalar min_h = lo, max_h = hi > lo ? hi : lo + 1.0f;
  terrain_shape_ = std::make_unique<btHeightfieldTerrainShape>(
      hm.width(), hm.height(), hm.samples().data(), min_h, max_h, 2, false);
  terrain_shape_->setLocalScaling(btVector3(btScalar(hm.cell_m()), btScalar(hm.cell_m()), 1));
  // Bullet places the grid centred on the shape's origin, heights relative to (min + max) / 2.
  terrain_origin_ = btVector3(btScalar(hm.origin_x() + 0.5 * (hm.width() - 1) * hm.cell_m()),
                              btScalar(hm.origin_y() + 0.5 * (hm.height() - 1) * hm.cell_m()),
                              btScalar(0.5 * (double(min_h) + double(max_h))));
  auto terrain_tag = std::make_unique<GroundTag>();
  terrain_tag->heightmap = &hm;
  terrain_tag->is_terrain = true;
  terrain_tag->internal_edge_fix = settings.internal_edge_fix;
  terrain_ = std::make_unique<btCollisionObject>();
  terrain_->setCollisionShape(terrain_shape_.get());
  terrain_->setWorldTransform(btTransform(btQuaternion::getIdentity(), terrain_origin_));
  terrain_->setCollisionFlags(terrain_->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT |
                              btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
  terrain_->setUserPointer(terrain_tag.get());
  obstacle_tags_.push_back(std::move(terrain_tag));
  dynamics_->addCollisionObject(terrain_.get(), btBroadphaseProxy::StaticFilter,
                                btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);

  for (const Obstacle& o : track_->obstacles) {
    // A triangle mesh in world coordinates, the same triangles the probe scene holds -- not a
    // btBoxShape: Bullet's convex ray cast (GJK) is off by tens of centimetres on a long thin
    // box (a 200 m wall), and the wheel rays must see it exactly.
    const TriangleMesh tris = obstacle_world_triangles(o);
    if (tris.triangle_count() == 0) continue;
    auto mesh = std::make_unique<btTriangleMesh>(true, false);
    const auto vertex = [&](std::uint32_t i) {
      return btVector3(tris.vertices[3 * i], tris.vertices[3 * i + 1], tris.vertices[3 * i + 2]);
    };
    for (std::size_t t = 0; t < tris.indices.size(); t += 3)
      mesh->addTriangle(vertex(tris.indices[t]), vertex(tris.indices[t + 1]),
                        vertex(tris.indices[t + 2]));
    auto shape = std::make_unique<btBvhTriangleMeshShape>(mesh.get(), true);
    auto tag = std::make_unique<GroundTag>();
    tag->surface = o.surface;
    auto obj = std::make_unique<btCollisionObject>();
    obj->setCollisionShape(shape.get());
    obj->setWorldTransform(btTransform::getIdentity());
    obj->setCollisionFlags(obj->getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT |
                           btCollisionObject::CF_CUSTOM_MATERIAL_CALLBACK);
    obj->setUserPointer(tag.get());
    dynamics_->addCollisionObject(obj.get(), btBroadphaseProxy::StaticFilter,
                                  btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    obstacle_meshes_.push_back(std::move(mesh));
    obstacle_shapes_.push_back(std::move(shape));
    obstacle_objects_.push_back(std::move(obj));
    obstacle_tags_.push_back(std::move(tag));
  }
}

World::~World() {
  // Remove every object still in the world before the world goes (bodies are removed by
  // their owners; the static ground is ours).
  for (auto& o : obstacle_objects_) dynamics_->removeCollisionObject(o.get());
  dynamics_->removeCollisionObject(terrain_.get());
}

void World::step(double dt) {
  // maxSubSteps = 0: one step of exactly dt, no internal accumulator or interpolation.
  dynamics_->stepSimulation(btScalar(dt), 0, btScalar(dt));
}

ProbeScene& World::probes() {
  return *shared_probes();
}

std::shared_ptr<ProbeScene> World::shared_probes() {
  if (!probes_) probes_ = std::make_shared<ProbeScene>(*track_);
  return probes_;
}

int World::add_pre_step(std::function<void(double)> fn) {
  pre_steps_.emplace_back(next_pre_step_id_, std::move(fn));
  return next_pre_step_id_++;
}

void World::remove_pre_step(int id) {
  std::erase_if(pre_steps_, [id](const auto& p) { return p.first == id; });
}

namespace {

// The closest of the triangles a ray meets, kept as Bullet's ClosestRayResultCallback keeps it
// (each report is nearer than the last: btTriangleRaycastCallback only reports those).
struct ClosestTriangleHit : btTriangleRaycastCallback {
  ClosestTriangleHit(const btVector3& from, const btVector3& to)
      : btTriangleRaycastCallback(from, to, 0) {}
  btScalar reportHit(const btVector3& normal, btScalar fraction, int, int) override {
    hit = true;
    normal_local = normal;
    return fraction;
  }
  bool hit = false;
  btVector3 normal_local{0, 0, 0};
};

// A hit with its vectors' unused fourth lanes zeroed: Bullet's interpolation leaves them as the
// ray's ends had them (whatever was on the stack), and the SIMD arithmetic on the hit then
// trapped on a signalling NaN there when floating-point traps were on.
RayHit clean_hit(const btVector3& point, const btVector3& normal, btScalar fraction,
                 const btCollisionObject* object) {
  return RayHit{btVector3(point.x(), point.y(), point.z()),
                btVector3(normal.x(), normal.y(), normal.z()), fraction, object};
}

}  // namespace

bool World::terrain_is_only_ground() const {
  const btCollisionObjectArray& objects = dynamics_->getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    const btBroadphaseProxy* proxy = objects[i]->getBroadphaseHandle();
    if (objects[i] != terrain_.get() && proxy &&
        (proxy->m_collisionFilterGroup & btBroadphaseProxy::StaticFilter))
      return false;
  }
  return true;
}

std::optional<RayHit> World::ray_cast(const btVector3& from, const btVector3& to) const {
  if (settings_.direct_terrain_rays && terrain_is_only_ground()) {
    // What btCollisionWorld::rayTest does for the heightfield, less the broadphase: the ray in
    // the shape's frame, its accelerated grid walk, the normal back in the world's.
    const btTransform& placed = terrain_->getWorldTransform();
    const btTransform to_local = placed.inverse();
    const btVector3 from_local = to_local * from, to_local_end = to_local * to;
    ClosestTriangleHit cb(from_local, to_local_end);
    terrain_shape_->performRaycast(&cb, from_local, to_local_end);
    if (!cb.hit) return std::nullopt;
    btVector3 point;
    point.setInterpolate3(from, to, cb.m_hitFraction);
    return clean_hit(point, placed.getBasis() * cb.normal_local, cb.m_hitFraction, terrain_.get());
  }
  btCollisionWorld::ClosestRayResultCallback cb(from, to);
  cb.m_collisionFilterGroup = btBroadphaseProxy::AllFilter;
  cb.m_collisionFilterMask = btBroadphaseProxy::StaticFilter;
  dynamics_->rayTest(from, to, cb);
  if (!cb.hasHit()) return std::nullopt;
  return clean_hit(cb.m_hitPointWorld, cb.m_hitNormalWorld, cb.m_closestHitFraction,
                   cb.m_collisionObject);
}

}  // namespace singletrack
