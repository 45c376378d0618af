#include "vehicle/sphere.hpp"

#include <cmath>

#include "singletrack/surfaces.hpp"
#include "world/contacts.hpp"

namespace singletrack {

namespace {
// Bullet puts a body to sleep after 2 s below these speeds (defaults 0.8 m/s, 1 rad/s, far
// too coarse for a slow roll); ours only sleeps when it has really stopped.
constexpr btScalar kSleepLinearMps = 0.005f;
constexpr btScalar kSleepAngularRadps = 0.005f;
// Horizontal speed under which the direction of travel is undefined and heading is kept, m/s.
constexpr double kHeadingMinSpeedMps = 1e-3;
// Largest gap between sphere and ground that still counts as touching, m.
constexpr double kContactGapM = 0.005;
}  // namespace

SphereParams SphereParams::read(const io::TableReader& t) {
  SphereParams p;
  p.mass_kg = t.number("mass_kg", {0.0, 1e6, true});
  p.radius_m = t.number("radius_m", {0.001, 100.0, false});
  p.friction_factor = t.number("friction_factor", {0.0, 10.0, false});
  p.surface_rolling_resistance = t.boolean("surface_rolling_resistance");
  t.finish();
  return p;
}

SphereBody::SphereBody(const SphereParams& params, World& world, const StartState& start)
    : params_(params), world_(world), start_(start), heading_rad_(start.heading_rad) {
  start_surface_ = world.track().heightmap.surface_at(start.x, start.y);
  shape_ = std::make_unique<btSphereShape>(btScalar(params.radius_m));
  motion_ = std::make_unique<btDefaultMotionState>();
  const btScalar inertia = btScalar(params.inertia_kg_m2());
  btRigidBody::btRigidBodyConstructionInfo info(btScalar(params.mass_kg), motion_.get(),
                                                shape_.get(), btVector3(inertia, inertia, inertia));
  info.m_friction = btScalar(params.friction_factor);
  info.m_rollingFriction = params.surface_rolling_resistance ? btScalar(params.radius_m) : 0;
  info.m_restitution = 0;
  info.m_linearDamping = 0;
  info.m_angularDamping = 0;
  info.m_linearSleepingThreshold = kSleepLinearMps;
  info.m_angularSleepingThreshold = kSleepAngularRadps;
  body_ = std::make_unique<btRigidBody>(info);
  place();
  // Drops and fast rolls: sweep the sphere so it cannot tunnel through a thin cell.
  body_->setCcdMotionThreshold(btScalar(params.radius_m * 0.5));
  body_->setCcdSweptSphereRadius(btScalar(params.radius_m * 0.9));
  world.dynamics().addRigidBody(body_.get());
}

void SphereBody::reset_to_checkpoint() {
  // The sphere knows no checkpoints: back to its start, as it was placed.
  place();
}

void SphereBody::place() {
  const Heightmap& hm = world_.track().heightmap;
  // Touching the ground: on a plane with unit normal n the centre sits r / n_z above it.
  const Vec3d n = hm.facet_normal(start_.x, start_.y);
  const double z = hm.height(start_.x, start_.y) + params_.radius_m / n.z;
  // The start velocity along the heading, in the ground plane, rolling without slipping:
  // omega = n x v / r makes the contact point's velocity zero.
  const btVector3 normal(btScalar(n.x), btScalar(n.y), btScalar(n.z));
  btVector3 dir(btScalar(std::cos(start_.heading_rad)), btScalar(std::sin(start_.heading_rad)), 0);
  dir = (dir - normal * dir.dot(normal)).normalized();
  const btVector3 v = dir * btScalar(start_.speed_mps);
  const btVector3 omega = normal.cross(v) / btScalar(params_.radius_m);
  const btTransform xf(btQuaternion::getIdentity(),
                       btVector3(btScalar(start_.x), btScalar(start_.y), btScalar(z)));
  body_->setWorldTransform(xf);
  body_->setInterpolationWorldTransform(xf);
  motion_->setWorldTransform(xf);
  body_->setLinearVelocity(v);
  body_->setAngularVelocity(omega);
  body_->clearForces();
  body_->activate(true);
  heading_rad_ = start_.heading_rad;
}

SphereBody::~SphereBody() {
  world_.dynamics().removeRigidBody(body_.get());
}

void SphereBody::after_step(double) {
  const btVector3 v = body_->getLinearVelocity();
  if (std::hypot(double(v.x()), double(v.y())) > kHeadingMinSpeedMps)
    heading_rad_ = std::atan2(v.y(), v.x());
  contact_ = touches_static(world_.dynamics(), body_.get(), kContactGapM);
}

BodyState SphereBody::state() const {
  BodyState s;
  const btTransform& xf = body_->getWorldTransform();
  const btVector3 p = xf.getOrigin();
  const btVector3 v = body_->getLinearVelocity();
  s.position = {p.x(), p.y(), p.z()};
  s.velocity = {v.x(), v.y(), v.z()};
  // A sphere has no axes of its own: heading is its direction of travel, pitch the climb angle
  // of its velocity, roll zero.
  s.heading_rad = heading_rad_;
  const double horizontal = std::hypot(double(v.x()), double(v.y()));
  s.pitch_rad = horizontal > kHeadingMinSpeedMps ? std::atan2(double(v.z()), horizontal) : 0.0;
  s.roll_rad = 0.0;
  s.ground_contact = contact_;
  return s;
}

void SphereBody::effective_params(ParamList& out) const {
  out["sphere.mass_kg"] = params_.mass_kg;
  out["sphere.radius_m"] = params_.radius_m;
  out["sphere.friction_factor"] = params_.friction_factor;
  out["sphere.surface_rolling_resistance"] = params_.surface_rolling_resistance ? 1.0 : 0.0;
  out["mass_kg"] = params_.mass_kg;
  out["radius_m"] = params_.radius_m;
  out["inertia_kg_m2"] = params_.inertia_kg_m2();
  // The surface at the start point (the run may cross others; the surface map says which).
  const Surface& s = SurfaceTable::standard().by_id(start_surface_);
  out["mu"] = s.mu * params_.friction_factor;
  out["crr"] = params_.surface_rolling_resistance ? s.crr : 0.0;
}

BodyPose SphereBody::pose() const {
  BodyPose p;
  const btTransform& t = body_->getWorldTransform();
  const btQuaternion q = t.getRotation();
  p.frame.position = {t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z()};
  p.frame.qx = q.x(), p.frame.qy = q.y(), p.frame.qz = q.z(), p.frame.qw = q.w();
  return p;
}

}  // namespace singletrack
