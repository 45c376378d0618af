#include "vehicle/single_track.hpp"

#include <BulletDynamics/ConstraintSolver/btGeneric6DofSpring2Constraint.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "probe/crash_rules.hpp"
#include "singletrack/surfaces.hpp"
#include "vehicle/indicators.hpp"
#include "vehicle/stabiliser.hpp"
#include "vehicle/steering_law.hpp"
#include "vehicle/suspension.hpp"
#include "vehicle/tyre.hpp"
#include "vehicle/wheel_contact.hpp"
#include "world/contacts.hpp"

namespace singletrack {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// The wheel ray starts this many wheel radii above the suspension mount, so a hard landing that
// drives the hub below the surface still finds the ground above it.
constexpr double kRayStartRadii = 1.0;
// Rolling resistance fades in over this contact speed, m/s, so a bike at rest is not pushed to
// and fro by it.
constexpr double kRollingFadeMps = 0.1;
// Under this horizontal speed the velocity has no meaningful direction for eq. 3's Ay, m/s.
constexpr double kYawSlipMinSpeedMps = 0.5;
// Solver iterations for the rider's mount (Bullet's default is 10 for everything): a soft spring
// converges in fewer, and the mount was half the cost of a step (docs/PERFORMANCE.md).
constexpr int kRiderMountSolverIterations = 5;
// Under this |tan(lean)| the bike counts as riding straight (r = infinity).
constexpr double kStraightTanLean = 1e-3;
// The frame or rider within this of an obstacle counts as touching it, m.
constexpr double kTouchGapM = 0.005;

btVector3 bt(const Vec3d& v) {
  return btVector3(btScalar(v.x), btScalar(v.y), btScalar(v.z));
}

double wrap_angle(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

// Frame orientation from heading and nose-up pitch.
btQuaternion orientation(double heading, double pitch) {
  return btQuaternion(btVector3(0, 0, 1), btScalar(heading)) *
         btQuaternion(btVector3(0, 1, 0), btScalar(-pitch));
}

}  // namespace

SingleTrackBody::SingleTrackBody(const VehicleParams& params, World& world,
                                 const Environment& environment, const StartState& start)
    : params_(params),
      world_(world),
      environment_(environment),
      lean_filter_(params.lean_filter),
      roll_washout_(params.stabiliser.roll_washout_m) {
  const Heightmap& hm = world.track().heightmap;
  const double L = params_.steering.wheelbase_m;
  const Vec2 com = params_.com();
  const double g = environment.gravity_mps2;

  // Suspension mounts: with the static loads (rear carries m g (L - x_com) / L) each spring sags
  // so that the hubs sit one radius above the ground at rest, as the vehicle file describes.
  const double load_rear = params_.total_mass_kg() * g * (L - com.x) / L;
  const double load_front = params_.total_mass_kg() * g * com.x / L;
  auto mount = [](const WheelParams& w, double x, double load) {
    const double sag = (load - w.spring_preload_n) / w.spring_n_per_m;
    return btVector3(btScalar(x), 0, btScalar(w.radius_m + w.suspension_length_m - sag));
  };
  rear_ = {&params_.rear, &state_.rear, mount(params_.rear, 0.0, load_rear), load_rear / g};
  front_ = {&params_.front, &state_.front, mount(params_.front, L, load_front), load_front / g};

  // Start pose: the rear contact at the start point, nose along the heading, pitched with the
  // ground between the two contacts.
  const double c = std::cos(start.heading_rad), s = std::sin(start.heading_rad);
  const double h_rear = hm.height(start.x, start.y);
  const double h_front = hm.height(start.x + L * c, start.y + L * s);
  const double pitch = std::atan2(h_front - h_rear, L);
  const btQuaternion q = orientation(start.heading_rad, pitch);
  const btVector3 origin(btScalar(start.x), btScalar(start.y), btScalar(h_rear));
  const btVector3 frame_com_body(btScalar(params_.frame.com.x), 0, btScalar(params_.frame.com.z));
  const btVector3 rider_com_body(btScalar(params_.rider.body.com.x), 0,
                                 btScalar(params_.rider.body.com.z));
  const btVector3 velocity = quatRotate(q, btVector3(1, 0, 0)) * btScalar(start.speed_mps);

  // Frame: mass and inertia from the parameters, not from its collision box (seed 000 sec. 3.2).
  frame_shape_ = std::make_unique<btBoxShape>(bt(params_.frame.half_size_m));
  frame_motion_ = std::make_unique<btDefaultMotionState>(
      btTransform(q, origin + quatRotate(q, frame_com_body)));
  btRigidBody::btRigidBodyConstructionInfo frame_info(btScalar(params_.frame.mass_kg),
                                                      frame_motion_.get(), frame_shape_.get(),
                                                      bt(params_.frame.inertia_kg_m2));
  frame_info.m_friction = 0.6f;
  frame_ = std::make_unique<btRigidBody>(frame_info);
  frame_->setActivationState(DISABLE_DEACTIVATION);
  frame_->setLinearVelocity(velocity);

  rider_shape_ = std::make_unique<btBoxShape>(bt(params_.rider.body.half_size_m));
  rider_motion_ = std::make_unique<btDefaultMotionState>(
      btTransform(q, origin + quatRotate(q, rider_com_body)));
  btRigidBody::btRigidBodyConstructionInfo rider_info(btScalar(params_.rider.body.mass_kg),
                                                      rider_motion_.get(), rider_shape_.get(),
                                                      bt(params_.rider.body.inertia_kg_m2));
  rider_info.m_friction = 0.6f;
  rider_ = std::make_unique<btRigidBody>(rider_info);
  rider_->setActivationState(DISABLE_DEACTIVATION);
  rider_->setLinearVelocity(velocity);

  // A fast fall or a crash at speed moves a body further in one step than its own thickness:
  // swept-sphere continuous collision keeps it from passing through the terrain (a thin
  // heightfield) -- found by the chaos episodes at 40 m/s into a wall.
  for (auto [body, half] : {std::pair{frame_.get(), params_.frame.half_size_m},
                            std::pair{rider_.get(), params_.rider.body.half_size_m}}) {
    const double thinnest = std::min({half.x, half.y, half.z});
    body->setCcdMotionThreshold(btScalar(0.5 * thinnest));
    body->setCcdSweptSphereRadius(btScalar(0.9 * thinnest));
  }
  world.dynamics().addRigidBody(frame_.get());
  world.dynamics().addRigidBody(rider_.get());

  // The rider's mount: seed 000's "linear motor" (sec. 4.4), a spring-damper on each linear
  // axis with travel limits, rotations locked to the frame. Its rest point is preloaded by the
  // rider's weight so the rider sits where the vehicle file puts him.
  rider_rest_in_frame_ = rider_com_body - frame_com_body;
  btTransform in_frame(btQuaternion::getIdentity(), rider_rest_in_frame_);
  btTransform in_rider = btTransform::getIdentity();
  rider_mount_ =
      std::make_unique<btGeneric6DofSpring2Constraint>(*frame_, *rider_, in_frame, in_rider);
  const Vec3d& travel = params_.rider.travel_m;
  rider_mount_->setLinearLowerLimit(-bt(travel));
  rider_mount_->setLinearUpperLimit(bt(travel));
  rider_mount_->setAngularLowerLimit(btVector3(0, 0, 0));
  rider_mount_->setAngularUpperLimit(btVector3(0, 0, 0));
  apply_rider_mount_springs();
  rider_mount_->setOverrideNumSolverIterations(kRiderMountSolverIterations);
  world.dynamics().addConstraint(rider_mount_.get(), true);

  start_ = start;
  state_.rear.spin_rad_s = start.speed_mps / params_.rear.radius_m;
  state_.front.spin_rad_s = start.speed_mps / params_.front.radius_m;
  if (params_.pedalling) pedalling_.emplace(*params_.pedalling);
  if (params_.engine) engine_.emplace(*params_.engine);
  pre_step_id_ = world.add_pre_step([this](double dt) { pre_step(dt); });
}

void SingleTrackBody::place(const StartState& start) {
  // As the constructor lays the bike down: rear contact at the point, pitched with the ground.
  const Heightmap& hm = world_.track().heightmap;
  const double L = params_.steering.wheelbase_m;
  const double c = std::cos(start.heading_rad), s = std::sin(start.heading_rad);
  const double h_rear = hm.height(start.x, start.y);
  const double pitch = std::atan2(hm.height(start.x + L * c, start.y + L * s) - h_rear, L);
  const btQuaternion q = orientation(start.heading_rad, pitch);
  const btVector3 origin(btScalar(start.x), btScalar(start.y), btScalar(h_rear));
  const btVector3 velocity = quatRotate(q, btVector3(1, 0, 0)) * btScalar(start.speed_mps);
  const btVector3 frame_com_body(btScalar(params_.frame.com.x), 0, btScalar(params_.frame.com.z));
  const btVector3 rider_com_body(btScalar(params_.rider.body.com.x), 0,
                                 btScalar(params_.rider.body.com.z));
  for (auto [body, com] :
       {std::pair{frame_.get(), frame_com_body}, std::pair{rider_.get(), rider_com_body}}) {
    const btTransform xf(q, origin + quatRotate(q, com));
    body->setWorldTransform(xf);
    body->setInterpolationWorldTransform(xf);
    body->getMotionState()->setWorldTransform(xf);
    body->setLinearVelocity(velocity);
    body->setAngularVelocity(btVector3(0, 0, 0));
    body->setInterpolationLinearVelocity(velocity);
    body->setInterpolationAngularVelocity(btVector3(0, 0, 0));
    body->clearForces();
  }
  state_.front = WheelState{};
  state_.rear = WheelState{};
  state_.rear.spin_rad_s = start.speed_mps / params_.rear.radius_m;
  state_.front.spin_rad_s = start.speed_mps / params_.front.radius_m;
  lean_filter_ = LeanFilter(params_.lean_filter);
  roll_washout_ = RollWashout(params_.stabiliser.roll_washout_m);
  has_last_angles_ = false;
  state_.over_the_bars = false;
}

SingleTrackBody::~SingleTrackBody() {
  world_.remove_pre_step(pre_step_id_);
  world_.dynamics().removeConstraint(rider_mount_.get());
  world_.dynamics().removeRigidBody(rider_.get());
  world_.dynamics().removeRigidBody(frame_.get());
}

btVector3 SingleTrackBody::body_point(double x, double y, double z) const {
  const btVector3 frame_com_body(btScalar(params_.frame.com.x), 0, btScalar(params_.frame.com.z));
  return frame_->getWorldTransform() *
         (btVector3(btScalar(x), btScalar(y), btScalar(z)) - frame_com_body);
}

btVector3 SingleTrackBody::com_velocity() const {
  const btScalar mf = btScalar(params_.frame.mass_kg), mr = btScalar(params_.rider.body.mass_kg);
  return (frame_->getLinearVelocity() * mf + rider_->getLinearVelocity() * mr) / (mf + mr);
}

btVector3 SingleTrackBody::com_world() const {
  const btScalar mf = btScalar(params_.frame.mass_kg), mr = btScalar(params_.rider.body.mass_kg);
  return (frame_->getCenterOfMassPosition() * mf + rider_->getCenterOfMassPosition() * mr) /
         (mf + mr);
}

void SingleTrackBody::update_wheel(Wheel& w, const btVector3& heading_dir, double brake_torque,
                                   double extra_load_n, double dt) {
  const WheelParams& p = *w.params;
  WheelState& st = *w.state;
  const btMatrix3x3& basis = frame_->getWorldTransform().getBasis();
  const btVector3 up = basis.getColumn(2);
  const btVector3 mount = body_point(w.mount.x(), w.mount.y(), w.mount.z());
  const double above = kRayStartRadii * p.radius_m;
  const btVector3 from = mount + up * btScalar(above);
  const btVector3 to = mount - up * btScalar(p.suspension_length_m + p.radius_m);
  const auto hit = world_.ray_cast(from, to);
  const double ray_length = above + p.suspension_length_m + p.radius_m;
  const double spring_length =
      hit ? hit->fraction * ray_length - above - p.radius_m : p.suspension_length_m;

  // Contact normal: the heightmap's smooth gradient on terrain, the shape's normal elsewhere.
  btVector3 normal(0, 0, 1);
  std::uint8_t surface_id = 0;
  if (hit) {
    normal = hit->normal;
    const auto* tag = static_cast<const GroundTag*>(hit->object->getUserPointer());
    surface_id = tag ? tag->surface : 0;
    if (tag && tag->is_terrain) {
      const Heightmap& hm = world_.track().heightmap;
      normal = bt(hm.normal(hit->point.x(), hit->point.y()));
      surface_id = hm.surface_at(hit->point.x(), hit->point.y());
    }
  }
  // Walls' faces and barriers' tops are not ground the tyre rolls on (vehicle/wheel_contact.hpp).
  if (!hit || wheel_ground(p, double(normal.dot(up)), spring_length) != WheelGround::rolling) {
    // In the air: the wheel hangs at full extension and spins on, slowed by its brake.
    st.contact = false;
    st.suspension_m = p.suspension_length_m;
    st.compression_m = 0;
    st.load_n = st.f_long_n = st.f_lat_n = st.rolling_n = 0;
    st.force.setZero();
    st.slip_angle_rad = st.carcass_slip_rad = st.slip_ratio = 0;  // off the ground it unwinds
    const double sign = st.spin_rad_s >= 0 ? 1.0 : -1.0;
    const double spun = st.spin_rad_s - sign * brake_torque * dt / p.spin_inertia_kg_m2;
    st.spin_rad_s = spun * sign < 0 ? 0.0 : spun;
    st.spin_angle_rad = std::fmod(st.spin_angle_rad + st.spin_rad_s * dt, 2 * std::numbers::pi);
    return;
  }

  // Suspension: spring, damper, bump stop (vehicle/suspension.hpp).
  SuspensionMotion motion;
  motion.compression_m = p.suspension_length_m - spring_length;
  motion.rate_mps = st.contact ? (motion.compression_m - st.compression_m) / dt : 0.0;
  const btVector3 rel = hit->point - frame_->getCenterOfMassPosition();
  const btVector3 v_point = frame_->getLinearVelocity() + frame_->getAngularVelocity().cross(rel);
  motion.approach_mps = std::max(-double(v_point.dot(hit->normal)), 0.0);
  motion.end_mass_kg = w.end_mass_kg;
  motion.dt = dt;
  const double compression = motion.compression_m;
  const double load = suspension_load_n(p, motion) + extra_load_n;

  const btVector3 point = hit->point;
  const Surface& surface = SurfaceTable::standard().by_id(surface_id);

  // Tyre frame on the ground: along the wheel's heading, and across it (+ = left).
  btVector3 along = heading_dir - normal * heading_dir.dot(normal);
  along.safeNormalize();
  const btVector3 across = normal.cross(along);

  TyreInput in;
  in.load_n = load;
  in.mu = surface.mu;
  in.v_long_mps = v_point.dot(along);
  in.v_lat_mps = v_point.dot(across);
  in.spin_rad_s = st.spin_rad_s;
  in.brake_torque_nm = brake_torque;
  in.carcass_slip_rad = st.carcass_slip_rad;
  in.radius_m = p.radius_m;
  in.spin_inertia = p.spin_inertia_kg_m2;
  in.contact_inverse_mass = double(frame_->computeImpulseDenominator(point, along));
  in.dt = dt;
  const TyreOutput out = tyre_forces(params_.tyre, in);

  // Rolling resistance (seed 001 sec. 2.5.2): crr times the normal load, against the rolling.
  const double rolling =
      surface.crr * load * std::clamp(in.v_long_mps / kRollingFadeMps, -1.0, 1.0);
  const btVector3 force = normal * btScalar(load) + along * btScalar(out.f_long_n - rolling) +
                          across * btScalar(out.f_lat_n);
  frame_->applyForce(force, rel);

  st.contact = true;
  st.suspension_m = spring_length;
  st.compression_m = compression;
  st.load_n = load;
  st.spin_rad_s = out.spin_rad_s;
  st.spin_angle_rad = std::fmod(st.spin_angle_rad + st.spin_rad_s * dt, 2 * std::numbers::pi);
  st.slip_angle_rad = out.slip_angle_rad;
  st.carcass_slip_rad = out.carcass_slip_rad;
  st.slip_ratio = out.slip_ratio;
  st.f_long_n = out.f_long_n;
  st.f_lat_n = out.f_lat_n;
  st.rolling_n = std::fabs(rolling);
  st.surface = surface_id;
  st.contact_point = point;
  st.force = force;
  st.contact_normal = normal;
}

void SingleTrackBody::pre_step(double dt) {
  stabiliser_work_j_ = stabiliser_work_j();
  stabiliser_torque_.setZero();
  // A fall (seed 001 sec. 6.2.2): the rider is off and both bodies tumble on their own for
  // fall_duration_s; then the run goes on from the start or the last checkpoint.
  if (crash_.falling) {
    crash_.fall_time_s += dt;
    if (crash_.fall_time_s >= params_.crash.fall_duration_s - 1e-9) reset_after_fall();
    return;
  }
  const btMatrix3x3& basis = frame_->getWorldTransform().getBasis();
  const btVector3 fwd = basis.getColumn(0), left = basis.getColumn(1);
  const btVector3 v = frame_->getLinearVelocity();
  const btVector3 omega = frame_->getAngularVelocity();
  const BodyState pose = state();
  const double speed = double(v.length());
  const double horizontal_speed = std::hypot(double(v.x()), double(v.y()));
  state_.yaw_rate_rad_s = omega.z();

  // Rider input -> gradual leaning (seed 001 sec. 3.4) -> steering law (seed 000 eq. 3).
  state_.lean_target_rad = lean_filter_.update(controls_.lean_deg * kDeg, dt);
  // Ay of eq. 3: the frame's heading against the velocity of "the bike" (seed 000 sec. 4.5),
  // frame and rider together. The light frame's own velocity swings by tenths of a radian with
  // one step's front tyre impulse at walking pace, and eq. 3 answering each swing chattered the
  // bars at half the step rate (chaos episodes gained energy coasting at 1 m/s).
  const btVector3 bike_velocity = com_velocity();
  const double yaw_slip =
      std::hypot(double(bike_velocity.x()), double(bike_velocity.y())) > kYawSlipMinSpeedMps
          ? wrap_angle(pose.heading_rad -
                       std::atan2(double(bike_velocity.y()), double(bike_velocity.x())))
          : 0.0;
  const double front_mu = SurfaceTable::standard().by_id(state_.front.surface).mu;
  const double grip_lock = grip_steer_limit(params_.steering, params_.tyre, front_mu,
                                            environment_.gravity_mps2, params_.caster_rad(), speed);
  state_.steer_rad = handlebar_angle(params_.steering, pose.roll_rad, state_.lean_target_rad,
                                     yaw_slip, speed, grip_lock);
  const double zeta = ground_steer_angle(state_.steer_rad, params_.caster_rad());
  // Bars to the right turn the front wheel's heading clockwise about the frame's up axis.
  const btVector3 front_heading = fwd * btScalar(std::cos(zeta)) - left * btScalar(std::sin(zeta));

  apply_rider_mount_spring_forces(dt);

  // Wheels: casts, suspension, tyres.
  // Anti-squat: the swingarm and chain carry this share of the rear load transfer under thrust,
  // F (h - h_t) / L, straight to the frame (the previous step's thrust; it lags by one step).
  const Vec2 com = params_.com();
  const double transfer =
      state_.thrust_n * (com.z - params_.drive.thrust_point.z) / params_.steering.wheelbase_m;
  update_wheel(rear_, fwd, controls_.brake_rear * params_.rear.max_brake_torque_nm,
               state_.rear.contact ? params_.drive.anti_squat * std::max(transfer, 0.0) : 0.0, dt);
  update_wheel(front_, front_heading, controls_.brake_front * params_.front.max_brake_torque_nm,
               0.0, dt);

  // Propulsion (seed 000 sec. 4.2, seed 001 sec. 2.6.1): F = P CB / v on the frame at the
  // thrust point, capped by what the rear tyre can transmit. P comes from the rider (seed 001
  // sec. 2.7) or the engine; power_w overrides both (physics tests).
  const double cb = params_.drive.drivetrain_efficiency;
  const double v_floor = std::max(speed, params_.drive.min_speed_mps);
  const int gear_request = int(std::lround(controls_.gear));
  double power = 0.0, force = 0.0;
  if (pedalling_) {
    const Pedalling::Step step =
        pedalling_->update(state_.rear.spin_rad_s, controls_.throttle, controls_.power_override,
                           controls_.power_w, gear_request, dt);
    power = step.power_w;
    force = power * cb / v_floor;
    state_.max_available_power_w = step.max_available_power_w;
    state_.available_power_w = step.available_power_w;
  } else {
    const Engine::Step step =
        engine_->update(state_.rear.spin_rad_s, controls_.throttle, gear_request, dt);
    // Torque through the gearbox to the rear wheel: F = T ratio CB / R, which is P CB / v at the
    // wheel's speed (and stays finite pulling away on the slipping clutch).
    power = controls_.power_override ? controls_.power_w : step.power_w;
    force = controls_.power_override
                ? power * cb / v_floor
                : step.torque_nm * step.wheel_torque_factor * cb / params_.rear.radius_m;
    state_.max_available_power_w = params_.engine->peak_power_w();
    state_.available_power_w = step.available_power_w;
  }
  double thrust = 0.0;
  if (state_.rear.contact && force != 0.0) {
    const double mu = SurfaceTable::standard().by_id(state_.rear.surface).mu;
    thrust = std::clamp(force, -mu * state_.rear.load_n, mu * state_.rear.load_n);
    btVector3 dir = fwd - state_.rear.contact_normal * fwd.dot(state_.rear.contact_normal);
    dir.safeNormalize();
    const btVector3 at = body_point(params_.drive.thrust_point.x, 0, params_.drive.thrust_point.z);
    frame_->applyForce(dir * btScalar(thrust), at - frame_->getCenterOfMassPosition());
  }
  state_.power_w = power;
  state_.thrust_n = thrust;

  // Air drag (seed 001 sec. 2.5.4): 1/2 rho Cd S v^2 against the motion, at the centre of mass.
  const double rho = environment_.air_density();
  const double drag = 0.5 * rho * params_.aero.cd * params_.aero.frontal_area_m2 * speed * speed;
  if (speed > 0)
    frame_->applyForce(-v.normalized() * btScalar(drag),
                       com_world() - frame_->getCenterOfMassPosition());
  state_.drag_n = drag;

  // Gyroscopic reaction of the spinning wheels (seed 000 sec. 2): tau = L x Omega on the frame,
  // L = I omega along each axle (the front axle turned by the steer angle).
  const btVector3 front_axle = left * btScalar(std::cos(zeta)) + fwd * btScalar(std::sin(zeta));
  const btVector3 momentum =
      left * btScalar(params_.rear.spin_inertia_kg_m2 * state_.rear.spin_rad_s) +
      front_axle * btScalar(params_.front.spin_inertia_kg_m2 * state_.front.spin_rad_s);
  frame_->applyTorque(momentum.cross(omega));

  // Stabiliser (seed 000 sec. 4.3): roll towards the target roll (washed out), pitch towards
  // the ground's pitch plus the rider's lean; yaw free.
  // Rates from the angles themselves: the body's angular velocity also carries the constraint
  // solver's position corrections, and a damper on those would leave a steady torque.
  const double roll_rate = has_last_angles_ ? wrap_angle(pose.roll_rad - last_roll_rad_) / dt : 0.0;
  const double pitch_rate = has_last_angles_ ? (pose.pitch_rad - last_pitch_rad_) / dt : 0.0;
  last_roll_rad_ = pose.roll_rad;
  last_pitch_rad_ = pose.pitch_rad;
  has_last_angles_ = true;
  const double roll_error = roll_washout_.update(state_.lean_target_rad - pose.roll_rad, speed, dt);
  const double roll_torque =
      roll_stabiliser_torque(params_.stabiliser.roll, roll_error, roll_rate, pose.pitch_rad);
  const Heightmap& hm = world_.track().heightmap;
  const btVector3 rear_ground = body_point(0, 0, 0);
  const btVector3 front_ground = body_point(params_.steering.wheelbase_m, 0, 0);
  const double run = std::hypot(double(front_ground.x() - rear_ground.x()),
                                double(front_ground.y() - rear_ground.y()));
  const double ground_pitch = std::atan2(
      hm.height(front_ground.x(), front_ground.y()) - hm.height(rear_ground.x(), rear_ground.y()),
      std::max(run, 1e-6));
  // In the air the ground under the bike is no guide at first (a table's lip, the gap of a
  // double): the bike is held along its flight path, as a rider flies a jump, so that it leaves
  // the ramp without a kick; coming down it turns to the slope under it, to land on both wheels.
  const bool airborne = !state_.front.contact && !state_.rear.contact;
  double air_target = ground_pitch;
  if (airborne) {
    const double path_pitch = std::atan2(double(v.z()), std::max(horizontal_speed, 1e-6));
    const double height = double(rear_ground.z()) - hm.height(rear_ground.x(), rear_ground.y());
    const double w = std::clamp(height / params_.stabiliser.landing_blend_m, 0.0, 1.0);
    air_target = w * path_pitch + (1.0 - w) * ground_pitch;
  }
  const double pitch_target =
      air_target - controls_.rider_lean * params_.stabiliser.rider_lean_pitch_deg * kDeg;
  // With both wheels on the ground the ground sets the pitch, and any torque here would only
  // shift load between the wheels (and move the wheelie and pitch-over limits): the pitch axis
  // works once a wheel is off the ground -- in a wheelie, a stoppie, in the air.
  const bool both_down = state_.front.contact && state_.rear.contact;
  const double pitch_torque = both_down ? 0.0
                                        : stabiliser_torque(params_.stabiliser.pitch, pitch_target,
                                                            pose.pitch_rad, pitch_rate);
  stabiliser_torque_ = fwd * btScalar(roll_torque) - left * btScalar(pitch_torque);
  stabiliser_dt_ = dt;
  frame_->applyTorque(stabiliser_torque_);
  state_.stabiliser_roll_nm = roll_torque;
  state_.stabiliser_pitch_nm = pitch_torque;

  // Probes and the seed 001 sec. 6.2.2 / 6.2.3 rules: obstacles, drops, banking, sideslip.
  probe_and_classify(dt, fwd, pose.roll_rad);

  // Pitch-over: the rear wheel off the ground and the nose down past the threshold.
  if (!crash_.falling && !state_.over_the_bars && !state_.rear.contact &&
      pose.pitch_rad < -params_.crash.pitch_over_deg * kDeg) {
    state_.over_the_bars = true;
    pending_events_.push_back("over_the_bars");
    start_fall();
  }
  // Looping out: on the rear wheel alone with the nose up past the threshold, beyond the balance
  // point by more than the rider can pull back: he steps off the back. (Left standing on its
  // tail, a bike's "roll" is a turn about the vertical and nothing sensible holds it.) Steeply
  // up, the rear wheel's ray along the suspension no longer meets the ground the tyre stands on:
  // the tail within a wheel radius of the ground counts as on it.
  const bool on_rear_wheel =
      state_.rear.contact ||
      double(rear_ground.z()) - hm.height(rear_ground.x(), rear_ground.y()) < params_.rear.radius_m;
  if (!crash_.falling && on_rear_wheel && !state_.front.contact &&
      pose.pitch_rad > params_.crash.loop_out_deg * kDeg) {
    pending_events_.push_back("loop_out");
    start_fall();
  }
  // Off the edge of the terrain there is nothing to ride on: a fall, and the reset after it.
  const btVector3 origin = body_point(0, 0, 0);
  if (!crash_.falling && !world_.track().heightmap.contains(origin.x(), origin.y())) {
    pending_events_.push_back("left_terrain");
    start_fall();
  }
  // Checkpoints passed, for resets.
  const auto& checkpoints = world_.track().checkpoints;
  const std::size_t next = std::size_t(crash_.last_checkpoint + 1);
  if (next < checkpoints.size()) {
    const btVector3 at = body_point(0, 0, 0);
    if (std::hypot(double(at.x()) - checkpoints[next].x, double(at.y()) - checkpoints[next].y) <
        params_.crash.checkpoint_radius_m)
      crash_.last_checkpoint = int(next);
  }
}

void SingleTrackBody::apply_com_velocity_change(const btVector3& dv) {
  frame_->applyCentralImpulse(dv * btScalar(params_.frame.mass_kg));
  rider_->applyCentralImpulse(dv * btScalar(params_.rider.body.mass_kg));
}

void SingleTrackBody::probe_and_classify(double dt, const btVector3& fwd, double roll_rad) {
  const CrashParams& c = params_.crash;
  const double g = environment_.gravity_mps2;
  ProbeScene& probes = world_.probes();
  btVector3 ahead(fwd.x(), fwd.y(), 0);
  if (ahead.length2() < 1e-12) return;
  ahead.normalize();
  const btVector3 left(-ahead.y(), ahead.x(), 0);
  const btVector3 up = frame_->getWorldTransform().getBasis().getColumn(2);

  // The points the seed probes (sec. 6.2.1-6.2.3): the rear and front contacts (the wheel casts
  // have just found them), the front wheel's furthest tip, the ground just beyond it, and either
  // side of the rear wheel; the two side probes at +- the side angle only when the tip meets
  // something. One Embree batch per step.
  const btVector3 front_hub =
      body_point(front_.mount.x(), 0, front_.mount.z()) - up * btScalar(state_.front.suspension_m);
  const btVector3 rear_hub =
      body_point(rear_.mount.x(), 0, rear_.mount.z()) - up * btScalar(state_.rear.suspension_m);
  const btVector3 front_ground =
      state_.front.contact ? state_.front.contact_point
                           : front_hub - btVector3(0, 0, btScalar(params_.front.radius_m));
  const btVector3 rear_ground = state_.rear.contact
                                    ? state_.rear.contact_point
                                    : rear_hub - btVector3(0, 0, btScalar(params_.rear.radius_m));
  const btVector3 tip = front_hub + ahead * btScalar(params_.front.radius_m);
  const btVector3 beyond = tip + ahead * btScalar(c.probe_ahead_m);
  const btVector3 bank_l = rear_ground + left * btScalar(c.bank_probe_offset_m);
  const btVector3 bank_r = rear_ground - left * btScalar(c.bank_probe_offset_m);
  std::vector<std::pair<double, double>>& points = probe_points_;
  points.clear();
  for (const btVector3& p : {tip, beyond, bank_l, bank_r})
    points.emplace_back(double(p.x()), double(p.y()));
  std::vector<std::optional<ProbeHit>>& h = probe_hits_;
  probes.heights_at(points, h);
  auto z = [&](std::size_t i, const btVector3& fallback) {
    return h[i] ? h[i]->point.z : double(fallback.z());
  };
  const double z_front = double(front_ground.z()), z_tip = z(0, tip), z_beyond = z(1, beyond);

  // Banking and the safe speeds of the present turn (seed 001 sec. 2.4.1, 6.2.3). The turn is
  // the one the bike's lean asks for, tan(phi) = v^2 / (g r): in a balanced turn that is the
  // path's; once the tyres saturate the path can no longer follow it, which is the slide.
  const btVector3 cv = com_velocity();
  const double speed = std::hypot(double(cv.x()), double(cv.y()));
  const double lean = roll_rad;
  const double tan_lean = std::fabs(std::tan(lean));
  const double radius = tan_lean > kStraightTanLean ? speed * speed / (g * tan_lean)
                                                    : std::numeric_limits<double>::infinity();
  state_.bank_rad = std::atan2(z(2, bank_l) - z(3, bank_r), 2.0 * c.bank_probe_offset_m);
  // Banking that rises towards the outside of the turn: to the left in a right-hand turn.
  const double bank_for_turn = std::isinf(radius) ? std::fabs(state_.bank_rad)
                                                  : (lean > 0 ? state_.bank_rad : -state_.bank_rad);
  state_.mu = SurfaceTable::standard().by_id(state_.rear.surface).mu;
  const SafeSpeeds safe = safe_speeds(bank_for_turn, radius, state_.mu, g);
  state_.v_min_mps = safe.v_min_mps;
  state_.v_max_mps = safe.v_max_mps;
  // The lean from the ground's normal over what the surface holds: the friction the turn needs.
  state_.lean_danger = (state_.front.contact || state_.rear.contact)
                           ? std::min(10.0, lean_danger_from_lean(lean, state_.bank_rad, state_.mu))
                           : 0.0;

  // A step up is the ground at the tip above the front contact; a drop is judged at the tip and
  // the probes just beyond it (a heightfield turns a vertical face into a one-cell slope, so
  // the full depth of a ledge shows a few centimetres past the tip).
  const double rise = z_tip - z_front;
  const double drop = z_front - std::min(z_tip, z_beyond);
  const double towards = double(cv.dot(ahead));
  std::optional<btVector3> touch =
      obstacle_contact_normal(world_.dynamics(), frame_.get(), kTouchGapM);
  if (!touch) touch = obstacle_contact_normal(world_.dynamics(), rider_.get(), kTouchGapM);
  if (crash_.encounter_latched) {
    if (!touch && rise < 0.5 * c.step_height_m && drop < c.drop_height_m)
      crash_.encounter_latched = false;
  } else if (state_.front.contact && towards > 0.0) {
    CrashRules rules{c.step_height_m, c.drop_rule, c.drop_height_m, c.glancing_angle_deg,
                     c.bounce_max_speed_mps};
    // The angle to the obstacle: from the face a level ray meets, low on the obstacle; failing
    // a face (a terrain step), from which of the side probes also stand high.
    double angle_deg = 90.0;
    btVector3 face_normal = -ahead;
    if (rise > c.step_height_m) {
      const btVector3 from(front_ground.x(), front_ground.y(),
                           btScalar(z_front + 0.5 * c.step_height_m));
      const auto face = probes.cast({{from.x(), from.y(), from.z()},
                                     {ahead.x(), ahead.y(), 0.0},
                                     params_.front.radius_m + 2.0 * c.probe_ahead_m});
      const double side = c.probe_side_angle_deg * kDeg;
      const btVector3 probe_l =
          tip + (ahead * btScalar(std::cos(side)) + left * btScalar(std::sin(side))) *
                    btScalar(c.probe_ahead_m);
      const btVector3 probe_r =
          tip + (ahead * btScalar(std::cos(side)) - left * btScalar(std::sin(side))) *
                    btScalar(c.probe_ahead_m);
      std::vector<std::optional<ProbeHit>> sides;
      probes.heights_at(
          {{double(probe_l.x()), double(probe_l.y())}, {double(probe_r.x()), double(probe_r.y())}},
          sides);
      const bool high_l = sides[0] && sides[0]->point.z - z_front > c.step_height_m;
      const bool high_r = sides[1] && sides[1]->point.z - z_front > c.step_height_m;
      btVector3 n(face ? btScalar(face->normal.x) : 0, face ? btScalar(face->normal.y) : 0, 0);
      if (n.length2() > 1e-6) {
        n.normalize();
        face_normal = n;
        angle_deg = std::asin(std::min(1.0, std::fabs(double(n.dot(ahead))))) / kDeg;
      } else if (high_l != high_r) {
        angle_deg = 0.0;  // only one side meets it: a glancing encounter
        face_normal = high_l ? -left : left;
      }
    }
    // The frame or the rider touching an obstacle the tip has not met (a glancing wall meets
    // the shoulders before the tyre): the same rules, the angle from the contact's normal.
    double effective_rise = rise;
    if (rise <= c.step_height_m) {
      if (touch) {
        btVector3 n(touch->x(), touch->y(), 0);
        if (n.length2() > 1e-6) {
          n.normalize();
          face_normal = n;
          angle_deg = std::asin(std::min(1.0, std::fabs(double(n.dot(ahead))))) / kDeg;
          effective_rise = std::numeric_limits<double>::infinity();  // an obstacle, however low
        }
      }
    }
    if (effective_rise <= c.step_height_m && drop > c.drop_height_m) effective_rise = -drop;
    const Encounter e = classify_encounter(rules, effective_rise, angle_deg, towards);
    if (e != Encounter::none) crash_.encounter_latched = true;
    const btVector3 v = cv;
    const btScalar into = v.dot(face_normal);  // < 0: moving into the obstacle
    if (e == Encounter::slowdown) {
      // Slowed and shifted away from the obstacle (seed 001 sec. 6.2.2, case 1).
      const btVector3 along = v - face_normal * into;
      const btVector3 wanted =
          along * btScalar(c.slowdown_speed_factor) + face_normal * btScalar(c.slowdown_shift_mps);
      apply_com_velocity_change(wanted - v);
      pending_events_.push_back("slowdown");
    } else if (e == Encounter::bounce) {
      // Bounced back (case 2): the speed into the obstacle reversed, the material's give.
      if (into < 0)
        apply_com_velocity_change(-face_normal * (btScalar(1.0 + c.bounce_restitution) * into));
      pending_events_.push_back("bounce");
      if (towards >= c.fall_bounce_min_speed_mps) start_fall();
    } else if (e == Encounter::over_the_bars) {
      pending_events_.push_back("over_the_bars");
      state_.over_the_bars = true;
      start_fall();
    }
  }

  // Sideslip (seed 001 sec. 6.2.3): on both wheels outside the safe speeds for the grace time.
  if (!crash_.falling && state_.front.contact && state_.rear.contact && state_.lean_danger > 1.0) {
    crash_.outside_safe_s += dt;
    if (crash_.outside_safe_s >= c.sideslip_grace_s) {
      pending_events_.push_back("sideslip");
      start_fall();
    }
  } else {
    crash_.outside_safe_s = 0.0;
  }
}

void SingleTrackBody::start_fall() {
  if (crash_.falling) return;
  crash_.falling = true;
  crash_.fall_time_s = 0.0;
  state_.falling = true;
  // The rider lets go of the bike: the mount's constraint no longer acts.
  rider_mount_->setEnabled(false);
  pending_events_.push_back("fall_start");
}

void SingleTrackBody::reset_after_fall() {
  StartState at = start_;
  const auto& checkpoints = world_.track().checkpoints;
  if (start_.reset_to_checkpoint && crash_.last_checkpoint >= 0) {
    const StartPose& p = checkpoints[std::size_t(crash_.last_checkpoint)];
    at.x = p.x;
    at.y = p.y;
    at.heading_rad = p.heading_rad;
  }
  place(at);
  rider_mount_->setEnabled(true);
  const int checkpoint = crash_.last_checkpoint;
  crash_ = CrashState{};
  crash_.last_checkpoint = checkpoint;
  state_.falling = false;
  pending_events_.push_back("reset");
}

namespace {
RigidPose rigid_pose(const btRigidBody& b) {
  const btTransform& t = b.getWorldTransform();
  const btQuaternion q = t.getRotation();
  RigidPose p;
  p.position = {t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z()};
  p.qx = q.x(), p.qy = q.y(), p.qz = q.z(), p.qw = q.w();
  return p;
}
}  // namespace

BodyPose SingleTrackBody::pose() const {
  BodyPose p;
  p.frame = rigid_pose(*frame_);
  p.frame_com = {params_.frame.com.x, 0, params_.frame.com.z};
  p.has_rider = true;
  p.rider = rigid_pose(*rider_);
  const btVector3 up = frame_->getWorldTransform().getBasis().getColumn(2);
  for (const auto* w : {&front_, &rear_}) {
    const WheelState& ws = w == &front_ ? state_.front : state_.rear;
    const WheelParams& wp = w == &front_ ? params_.front : params_.rear;
    const btVector3 hub =
        body_point(w->mount.x(), 0, w->mount.z()) - up * btScalar(ws.suspension_m);
    WheelPose w_pose;
    w_pose.hub = {hub.x(), hub.y(), hub.z()};
    w_pose.radius_m = wp.radius_m;
    w_pose.spin_angle_rad = ws.spin_angle_rad;
    w_pose.contact = ws.contact;
    w_pose.contact_point = {ws.contact_point.x(), ws.contact_point.y(), ws.contact_point.z()};
    w_pose.force_n = {ws.force.x(), ws.force.y(), ws.force.z()};
    p.wheels.push_back(w_pose);
  }
  p.steer_rad = state_.steer_rad;
  p.crank_angle_rad = pedalling_ ? pedalling_->crank_angle_rad() : 0.0;
  p.falling = state_.falling;
  p.lean_target_rad = state_.lean_target_rad;
  for (std::size_t i = 0; i < probe_points_.size() && i < probe_hits_.size(); ++i) {
    ProbePose probe;
    probe.x = probe_points_[i].first;
    probe.y = probe_points_[i].second;
    probe.hit = probe_hits_[i].has_value();
    if (probe.hit) probe.z = probe_hits_[i]->point.z;
    p.probes.push_back(probe);
  }
  return p;
}

namespace {
// What the tuning panel offers (seed 000's authors tuned these by trial, sec. 4.1-4.5): the
// steering gains of eq. 3, the stabiliser's springs and dampers, the rider's mount, the thrust
// point. Ranges: wide but sane, so that a slider cannot make the simulation explode.
double* tunable_field(VehicleParams& p, const std::string& key) {
  if (key == "steering.cs") return &p.steering.cs;
  if (key == "steering.cn") return &p.steering.cn;
  if (key == "steering.cy") return &p.steering.cy;
  if (key == "stabiliser.roll.spring_nm_per_rad") return &p.stabiliser.roll.spring_nm_per_rad;
  if (key == "stabiliser.roll.damping_nm_s_per_rad") return &p.stabiliser.roll.damping_nm_s_per_rad;
  if (key == "stabiliser.pitch.spring_nm_per_rad") return &p.stabiliser.pitch.spring_nm_per_rad;
  if (key == "stabiliser.pitch.damping_nm_s_per_rad")
    return &p.stabiliser.pitch.damping_nm_s_per_rad;
  if (key == "rider.spring_n_per_m[0]") return &p.rider.spring_n_per_m.x;
  if (key == "rider.spring_n_per_m[1]") return &p.rider.spring_n_per_m.y;
  if (key == "rider.spring_n_per_m[2]") return &p.rider.spring_n_per_m.z;
  if (key == "rider.damping_n_s_per_m[0]") return &p.rider.damping_n_s_per_m.x;
  if (key == "rider.damping_n_s_per_m[1]") return &p.rider.damping_n_s_per_m.y;
  if (key == "rider.damping_n_s_per_m[2]") return &p.rider.damping_n_s_per_m.z;
  if (key == "drive.thrust_point_m[0]") return &p.drive.thrust_point.x;
  if (key == "drive.thrust_point_m[1]") return &p.drive.thrust_point.z;
  return nullptr;
}
struct TunableRange {
  const char* key;
  double min, max;
  const char* unit;
};
constexpr TunableRange kTunables[] = {
    {"steering.cs", 0, 400, "m/s"},
    {"steering.cn", -50, 50, "m/s"},
    {"steering.cy", -50, 50, "m/s"},
    {"stabiliser.roll.spring_nm_per_rad", 0, 50000, "N m/rad"},
    {"stabiliser.roll.damping_nm_s_per_rad", 0, 5000, "N m s/rad"},
    {"stabiliser.pitch.spring_nm_per_rad", 0, 50000, "N m/rad"},
    {"stabiliser.pitch.damping_nm_s_per_rad", 0, 5000, "N m s/rad"},
    {"rider.spring_n_per_m[0]", 1000, 200000, "N/m"},
    {"rider.spring_n_per_m[1]", 1000, 200000, "N/m"},
    {"rider.spring_n_per_m[2]", 1000, 200000, "N/m"},
    {"rider.damping_n_s_per_m[0]", 10, 20000, "N s/m"},
    {"rider.damping_n_s_per_m[1]", 10, 20000, "N s/m"},
    {"rider.damping_n_s_per_m[2]", 10, 20000, "N s/m"},
    {"drive.thrust_point_m[0]", -1, 2, "m"},
    {"drive.thrust_point_m[1]", -0.5, 1.5, "m"},
};
}  // namespace

double SingleTrackBody::stabiliser_work_j() const {
  return stabiliser_work_j_ +
         double(stabiliser_torque_.dot(frame_->getAngularVelocity())) * stabiliser_dt_;
}

double SingleTrackBody::stored_energy_j() const {
  double e = 0;
  for (const Wheel* w : {&front_, &rear_}) {
    const WheelParams& p = *w->params;
    const WheelState& st = *w->state;
    e += 0.5 * p.spin_inertia_kg_m2 * st.spin_rad_s * st.spin_rad_s;
    if (!st.contact) continue;
    e += suspension_spring_energy_j(p, st.compression_m);
    e += tyre_carcass_energy_j(params_.tyre, st.load_n, st.carcass_slip_rad);
  }
  // The rider's mount: a spring per axis about its equilibrium, while the rider holds on.
  if (!crash_.falling) {
    const btVector3 stretch = rider_mount_stretch();
    for (int i = 0; i < 3; ++i)
      e += 0.5 * rider_mount_stiffness_[i] * double(stretch[i]) * double(stretch[i]);
  }
  return e;
}

btVector3 SingleTrackBody::rider_mount_stretch() const {
  // The rider's offset from his rest point in the frame's axes, less the equilibrium: moved
  // forward by the rider's lean, and up by his weight on the springs (the unloaded spring's
  // rest, so that under his weight he sits where the vehicle file puts him).
  const btVector3 offset =
      frame_->getWorldTransform().invXform(rider_->getWorldTransform().getOrigin()) -
      rider_rest_in_frame_;
  const double sag = params_.rider.body.mass_kg * environment_.gravity_mps2 /
                     std::max(rider_mount_stiffness_[2], 1e-9);
  const btVector3 equilibrium(btScalar(controls_.rider_lean * params_.rider.lean_shift_m), 0,
                              btScalar(sag));
  return offset - equilibrium;
}

void SingleTrackBody::apply_rider_mount_spring_forces(double dt) {
  // The mount's springs are forces of our own, not Bullet's spring rows: those are velocity
  // targets inside the solver and did net work on frame and rider (+60 W in a steady tight
  // turn, 5 to 50 solver iterations alike: chaos episodes gained energy coasting). A pair of
  // equal and opposite forces along one line from the potential 1/2 k stretch^2 per axis does
  // no work but what that potential gives back (docs/RELIABILITY.md). The rider is pushed at his
  // centre of mass, the frame at the same point; the solver rows keep the dampers and limits.
  // Stepped explicitly, a spring of stiffness k between the two masses is sampled well only
  // under a quarter of its angular frequency a step (Bullet's own rule for its spring rows):
  // stiffer, it is held at reduced_mass / (16 dt^2).
  const double mf = params_.frame.mass_kg, mr = params_.rider.body.mass_kg;
  const double reduced_mass = mf * mr / (mf + mr);
  const double k_max = reduced_mass / (16.0 * dt * dt);
  const Vec3d& k = params_.rider.spring_n_per_m;
  rider_mount_stiffness_ = {std::min(k.x, k_max), std::min(k.y, k_max), std::min(k.z, k_max)};
  const btVector3 stretch = rider_mount_stretch();
  btVector3 in_frame;
  for (int i = 0; i < 3; ++i) in_frame[i] = btScalar(-rider_mount_stiffness_[i] * stretch[i]);
  const btVector3 on_rider = frame_->getWorldTransform().getBasis() * in_frame;
  rider_->applyCentralForce(on_rider);
  frame_->applyForce(-on_rider,
                     rider_->getCenterOfMassPosition() - frame_->getCenterOfMassPosition());
}

void SingleTrackBody::apply_rider_mount_springs() {
  const double d[3] = {params_.rider.damping_n_s_per_m.x, params_.rider.damping_n_s_per_m.y,
                       params_.rider.damping_n_s_per_m.z};
  // The solver's rows are the mount's dampers only (stiffness 0): the springs are
  // apply_rider_mount_spring_forces's.
  for (int i = 0; i < 3; ++i) {
    rider_mount_->enableSpring(i, true);
    rider_mount_->setStiffness(i, 0);
    rider_mount_->setDamping(i, btScalar(d[i]));
    rider_mount_->setEquilibriumPoint(i, 0);
  }
  rider_mount_stiffness_ = {params_.rider.spring_n_per_m.x, params_.rider.spring_n_per_m.y,
                            params_.rider.spring_n_per_m.z};
}

std::vector<Tunable> SingleTrackBody::tunables() const {
  std::vector<Tunable> out;
  VehicleParams copy = params_;
  for (const TunableRange& t : kTunables)
    out.push_back({t.key, *tunable_field(copy, t.key), t.min, t.max, t.unit});
  return out;
}

bool SingleTrackBody::set_tunable(const std::string& key, double value) {
  for (const TunableRange& t : kTunables) {
    if (key != t.key) continue;
    if (!std::isfinite(value) || value < t.min || value > t.max) return false;
    *tunable_field(params_, key) = value;
    if (key.rfind("rider.", 0) == 0) apply_rider_mount_springs();
    return true;
  }
  return false;
}

RiderEffort SingleTrackBody::effort() const {
  if (!pedalling_) return {};
  return {pedalling_->fatigue(), params_.pedalling->easy_fraction};
}

void SingleTrackBody::reset_to_checkpoint() {
  // Asked for, not a fall: to the checkpoint whatever the scenario's reset rule says.
  const bool rule = start_.reset_to_checkpoint;
  start_.reset_to_checkpoint = true;
  reset_after_fall();
  start_.reset_to_checkpoint = rule;
}

BodyState SingleTrackBody::state() const {
  BodyState s;
  const btMatrix3x3& basis = frame_->getWorldTransform().getBasis();
  const btVector3 fwd = basis.getColumn(0), up = basis.getColumn(2);
  const btVector3 origin = body_point(0, 0, 0);
  // Position: the frame origin; velocity: the whole vehicle's centre of mass, the velocity the
  // laws speak of (drag, the lean law, a jump's flight).
  const btVector3 v = com_velocity();
  s.position = {origin.x(), origin.y(), origin.z()};
  s.velocity = {v.x(), v.y(), v.z()};
  s.heading_rad = std::atan2(double(fwd.y()), double(fwd.x()));
  s.pitch_rad = std::asin(std::clamp(double(fwd.z()), -1.0, 1.0));
  // Roll: the frame's up axis from the vertical plane through its forward axis, + = right.
  btVector3 left_h = btVector3(0, 0, 1).cross(fwd);
  if (left_h.length2() > 1e-12) {
    left_h.normalize();
    const btVector3 vertical = fwd.cross(left_h);
    s.roll_rad = std::atan2(-double(up.dot(left_h)), double(up.dot(vertical)));
  }
  s.ground_contact = state_.front.contact || state_.rear.contact;
  s.ground_roll_rad = state_.bank_rad;
  s.mu = state_.mu;
  return s;
}

std::vector<std::string> SingleTrackBody::take_events() {
  std::vector<std::string> out;
  out.swap(pending_events_);
  return out;
}

void SingleTrackBody::effective_params(ParamList& out) const {
  params_.list(out);
  out["max_fatigue"] = pedalling_ ? pedalling_->max_fatigue() : 0.0;
  const Surface& s = SurfaceTable::standard().by_id(state_.rear.surface);
  out["mu"] = s.mu;
  out["crr"] = s.crr;
}

void SingleTrackBody::telemetry_columns(std::vector<std::string>& numeric,
                                        std::vector<std::string>& text) const {
  for (const char* c : {"steer_deg",
                        "lean_target_deg",
                        "yaw_rate_dps",
                        "turn_radius_m",
                        "power_w",
                        "thrust_n",
                        "drag_n",
                        "rolling_n",
                        "front_load_n",
                        "rear_load_n",
                        "front_slip_angle_deg",
                        "rear_slip_angle_deg",
                        "front_slip_ratio",
                        "rear_slip_ratio",
                        "front_contact",
                        "rear_contact",
                        "front_spin_rad_s",
                        "rear_spin_rad_s",
                        "front_compression_m",
                        "rear_compression_m",
                        "stabiliser_roll_nm",
                        "stabiliser_pitch_nm",
                        "com_x",
                        "com_y",
                        "com_z",
                        "com_vx",
                        "com_vy",
                        "com_vz",
                        "throttle",
                        "max_available_power_w",
                        "available_power_w",
                        "fatigue",
                        "cadence_rpm",
                        "gear",
                        "crank_deg",
                        "engine_rpm",
                        "lean_danger",
                        "bank_deg",
                        "mu",
                        "vmin_mps",
                        "vmax_mps",
                        "falling"})
    numeric.emplace_back(c);
  text.emplace_back("surface");
}

void SingleTrackBody::telemetry_values(std::vector<double>& v,
                                       std::vector<std::string>& text) const {
  // Turn radius of the centre of mass's path: its horizontal speed over the yaw rate.
  const btVector3 cv = com_velocity();
  const double speed = std::hypot(double(cv.x()), double(cv.y()));
  const double yaw = state_.yaw_rate_rad_s;
  const double radius =
      std::fabs(yaw) > 1e-9 ? speed / std::fabs(yaw) : std::numeric_limits<double>::infinity();
  const VehicleState& s = state_;
  v.insert(v.end(), {s.steer_rad / kDeg,
                     s.lean_target_rad / kDeg,
                     yaw / kDeg,
                     radius,
                     s.power_w,
                     s.thrust_n,
                     s.drag_n,
                     s.front.rolling_n + s.rear.rolling_n,
                     s.front.load_n,
                     s.rear.load_n,
                     s.front.slip_angle_rad / kDeg,
                     s.rear.slip_angle_rad / kDeg,
                     s.front.slip_ratio,
                     s.rear.slip_ratio,
                     s.front.contact ? 1.0 : 0.0,
                     s.rear.contact ? 1.0 : 0.0,
                     s.front.spin_rad_s,
                     s.rear.spin_rad_s,
                     s.front.compression_m,
                     s.rear.compression_m,
                     s.stabiliser_roll_nm,
                     s.stabiliser_pitch_nm});
  // The whole vehicle's centre of mass (frame and rider) and its velocity.
  const btVector3 c = com_world();
  v.insert(v.end(), {c.x(), c.y(), c.z(), cv.x(), cv.y(), cv.z()});
  v.insert(v.end(), {controls_.power_override ? 0.0 : controls_.throttle, s.max_available_power_w,
                     s.available_power_w, pedalling_ ? pedalling_->fatigue() : 0.0,
                     pedalling_ ? pedalling_->cadence_rpm() : 0.0,
                     double(pedalling_ ? pedalling_->gear() : engine_->gear()),
                     pedalling_ ? pedalling_->crank_angle_rad() / kDeg : 0.0,
                     engine_ ? engine_->rpm() : 0.0, s.lean_danger, s.bank_rad / kDeg, s.mu,
                     s.v_min_mps, s.v_max_mps, s.falling ? 1.0 : 0.0});
  text.push_back(
      SurfaceTable::standard().by_id(s.rear.contact ? s.rear.surface : s.front.surface).name);
}

}  // namespace singletrack
