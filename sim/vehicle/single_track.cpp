#include "vehicle/single_track.hpp"

#include <algorithm>
#include <cmath>

#include "singletrack/angles.hpp"
#include "singletrack/surfaces.hpp"
#include "vehicle/steering_law.hpp"
#include "vehicle/swept_collision.hpp"
#include "vehicle/tunables.hpp"
#include "vehicle/tyre.hpp"
#include "vehicle/wheelie_guard.hpp"

namespace singletrack {

namespace {

// Under this horizontal speed the velocity has no meaningful direction for eq. 3's Ay, m/s.
constexpr double kYawSlipMinSpeedMps = 0.5;
// The frame's and rider's friction coefficient against the ground and obstacles when they
// touch them (Bullet multiplies it by the surface's).
constexpr float kBodyFriction = 0.6f;

// Frame orientation from heading and nose-up pitch.
btQuaternion orientation(double heading, double pitch) {
  return btQuaternion(btVector3(0, 0, 1), btScalar(heading)) *
         btQuaternion(btVector3(0, 1, 0), btScalar(-pitch));
}

// Where the bike stands at a start: rear contact at the start point, nose along the heading,
// pitched with the ground between the two contacts, leaned by the start's roll about the line
// of its contacts; moving along the heading at its speed and rolling at the start's rate.
struct Placement {
  btQuaternion orientation;
  btVector3 origin;  // the body frame's origin (the rear contact), world
  btVector3 velocity;
  btVector3 roll_rate;  // angular velocity, world
};
Placement start_pose(const Heightmap& hm, double wheelbase_m, const StartState& start) {
  const double L = wheelbase_m;
  const double c = std::cos(start.heading_rad), s = std::sin(start.heading_rad);
  const double h_rear = hm.height(start.x, start.y);
  const double pitch = std::atan2(hm.height(start.x + L * c, start.y + L * s) - h_rear, L);
  btQuaternion q = orientation(start.heading_rad, pitch);
  // A lean to the right turns the up axis towards -y: + about the forward axis.
  if (start.roll_rad != 0.0) q = q * btQuaternion(btVector3(1, 0, 0), btScalar(start.roll_rad));
  const btVector3 forward = quatRotate(q, btVector3(1, 0, 0));
  return {q, btVector3(btScalar(start.x), btScalar(start.y), btScalar(h_rear)),
          forward * btScalar(start.speed_mps), forward * btScalar(start.roll_rate_rad_s)};
}

// A rigid body's transform for a part whose centre of mass and principal axes are given in body
// coordinates, with the body frame at `at`.
btTransform part_transform(const Placement& at, const btTransform& in_body,
                           const PrincipalAxes& axes) {
  btTransform xf(at.orientation, at.origin);
  xf = xf * in_body;
  if (!axes.identity) xf.setBasis(xf.getBasis() * axes.axes);
  return xf;
}

void set_motion(btRigidBody& body, const btTransform& xf, const btVector3& v, const btVector3& w) {
  // setCenterOfMassTransform also turns the world inertia tensor with the new pose (and sets the
  // interpolation transform): with setWorldTransform alone the first step after a start or a
  // reset integrated with the tensor of the pose before it.
  body.setCenterOfMassTransform(xf);
  body.setLinearVelocity(v);
  body.setAngularVelocity(w);
  body.setInterpolationLinearVelocity(v);
  body.setInterpolationAngularVelocity(w);
  body.clearForces();
}

// A wheel at rest: with the static loads (the rear carries m g (L - x_com) / L) each spring
// sags so that the hubs sit one radius above the ground, as the vehicle file describes -- less,
// under a wheel's own mass, the tyre's deflection under the whole load, the spring carrying all
// of it but the wheel's weight. (The front's mount, in body coordinates with the bars straight,
// is where the front assembly carries it on a free-steering vehicle.)
struct WheelRest {
  double load_n = 0;        // on the ground
  double suspension_m = 0;  // the spring's length, mount to hub
  btVector3 mount;          // body coordinates
};
WheelRest wheel_rest(const VehicleParams& p, bool front, double g) {
  const double L = p.steering.wheelbase_m;
  const Vec2 com = p.com();
  const WheelParams& w = front ? p.front : p.rear;
  WheelRest r;
  r.load_n = front ? p.total_mass_kg() * g * com.x / L : p.total_mass_kg() * g * (L - com.x) / L;
  const double tyre = w.has_unsprung_mass() ? r.load_n / w.tyre_stiffness_n_per_m : 0.0;
  const double sprung = r.load_n - w.unsprung_mass_kg * g;
  const double sag = (sprung - w.spring_preload_n) / w.spring_n_per_m;
  r.suspension_m = w.suspension_length_m - sag;
  r.mount = btVector3(btScalar(front ? L : 0.0), 0,
                      btScalar(w.radius_m - tyre + w.suspension_length_m - sag));
  return r;
}

Wheel make_wheel(const VehicleParams& p, bool front, double g) {
  const WheelRest rest = wheel_rest(p, front, g);
  return Wheel(front ? p.front : p.rear, p.tyre, rest.mount, rest.load_n / g, g);
}

// A wheel's own mass on its suspension, where it has one.
std::unique_ptr<UnsprungHub> make_hub(const VehicleParams& p, bool front, World& world,
                                      btRigidBody& frame, const BodyFrame& frame_body,
                                      const Wheel& wheel) {
  const WheelParams& w = front ? p.front : p.rear;
  if (!w.has_unsprung_mass()) return nullptr;
  return std::make_unique<UnsprungHub>(w,
                                       unsprung_mass_properties(w, wheel.mount().x(), w.radius_m),
                                       world, frame, frame_body, wheel.mount());
}

std::unique_ptr<btRigidBody> make_rigid_body(const BodyPart& part, const MassProperties& mass,
                                             const PrincipalAxes& axes, btCollisionShape& shape) {
  // Mass and inertia from the parameters, not from the collision box (seed 000 sec. 3.2). No
  // motion state: nothing reads one (poses come from the bodies), and Bullet would interpolate
  // and write each one at every step.
  btRigidBody::btRigidBodyConstructionInfo info(btScalar(mass.mass_kg), nullptr, &shape,
                                                axes.moments);
  info.m_friction = kBodyFriction;
  auto body = std::make_unique<btRigidBody>(info);
  body->setActivationState(DISABLE_DEACTIVATION);
  enable_swept_collision(*body, part.half_size_m);
  return body;
}

}  // namespace

SingleTrackBody::SingleTrackBody(const VehicleParams& params, World& world,
                                 const Environment& environment, const StartState& start)
    : params_(params),
      world_(world),
      environment_(environment),
      start_(start),
      rider_com_(btScalar(params_.rider.body.com.x), 0, btScalar(params_.rider.body.com.z)),
      frame_mass_(frame_body_mass_properties(params_)),
      frame_axes_(principal_axes(frame_mass_)),
      lean_filter_(params_.lean_filter),
      front_(make_wheel(params_, true, environment.gravity_mps2)),
      rear_(make_wheel(params_, false, environment.gravity_mps2)),
      drivetrain_(params_),
      tyre_peak_combined_slip_(tyre_peak_combined_slip(params_.tyre)),
      stabiliser_(params_.stabiliser, world.track().heightmap),
      crash_monitor_(params_, world, environment.gravity_mps2) {
  frame_com_ = btVector3(btScalar(frame_mass_.x), 0, btScalar(frame_mass_.z));
  // The bodies are made where they stand at rest; place() below puts them at the start.
  frame_shape_ = std::make_unique<PartShape>(params_.frame, frame_mass_, frame_axes_);
  frame_ = make_rigid_body(params_.frame, frame_mass_, frame_axes_, frame_shape_->shape());
  world.dynamics().addRigidBody(frame_.get());
  if (params_.has_rider) {
    rider_shape_ = std::make_unique<btBoxShape>(to_bt(params_.rider.body.half_size_m));
    const MassProperties rider_mass = mass_properties(params_.rider.body);
    rider_ =
        make_rigid_body(params_.rider.body, rider_mass, principal_axes(rider_mass), *rider_shape_);
    world.dynamics().addRigidBody(rider_.get());
    // The rider's mount, its rest point where the vehicle file puts the rider.
    rider_mount_ =
        std::make_unique<RiderMount>(params_, world, *frame_, *rider_, rider_com_ - frame_com_,
                                     environment.gravity_mps2, frame_axes_.axes);
    state_.rider_mount = rider_mount_->initial_state();
  }
  if (params_.front_assembly)
    front_assembly_ = std::make_unique<FrontAssembly>(params_, world, *frame_, body_frame());
  // A free front's own mass slides on the front assembly (its fork), the rear's on the frame.
  if (front_assembly_)
    front_hub_ = make_hub(params_, true, world, front_assembly_->body(),
                          front_assembly_->body_frame(), front_);
  else
    front_hub_ = make_hub(params_, true, world, *frame_, body_frame(), front_);
  rear_hub_ = make_hub(params_, false, world, *frame_, body_frame(), rear_);
  state_.drivetrain = drivetrain_.initial_state();
  place(start);
  pre_step_id_ = world.add_pre_step([this](double dt) { pre_step(dt); });
}

SingleTrackBody::~SingleTrackBody() {
  world_.remove_pre_step(pre_step_id_);
  front_hub_.reset();
  rear_hub_.reset();
  front_assembly_.reset();
  rider_mount_.reset();
  if (rider_) world_.dynamics().removeRigidBody(rider_.get());
  world_.dynamics().removeRigidBody(frame_.get());
}

VehicleBodies SingleTrackBody::bodies() const {
  VehicleBodies b;
  b.frame = frame_.get();
  b.frame_mass = btScalar(frame_mass_.mass_kg);
  if (rider_) {
    b.rider = rider_.get();
    b.rider_mass = btScalar(params_.rider.body.mass_kg);
  }
  if (front_assembly_) {
    b.front = &front_assembly_->body();
    b.front_mass = btScalar(front_assembly_->mass_kg());
  }
  if (front_hub_) {
    b.front_hub = &front_hub_->body();
    b.front_hub_mass = btScalar(front_hub_->mass_kg());
  }
  if (rear_hub_) {
    b.rear_hub = &rear_hub_->body();
    b.rear_hub_mass = btScalar(rear_hub_->mass_kg());
  }
  return b;
}

void SingleTrackBody::place(const StartState& start) {
  const Placement at = start_pose(world_.track().heightmap, params_.steering.wheelbase_m, start);
  // Each body's centre moves with the roll about the rear contact's forward line.
  const auto velocity_at = [&](const btVector3& com_world) {
    return at.velocity + at.roll_rate.cross(com_world - at.origin);
  };
  const auto place_part = [&](btRigidBody& body, const btVector3& com, const PrincipalAxes& axes) {
    const btTransform xf = part_transform(at, btTransform(btQuaternion::getIdentity(), com), axes);
    set_motion(body, xf, velocity_at(xf.getOrigin()), at.roll_rate);
  };
  place_part(*frame_, frame_com_, frame_axes_);
  if (rider_) place_part(*rider_, rider_com_, PrincipalAxes{});
  if (front_assembly_) {
    // The bars at the start's angle, turning at its rate about the head axis.
    FrontAssembly& fa = *front_assembly_;
    const btTransform xf = part_transform(at, fa.pose_in_body(start.steer_rad), fa.axes());
    const btVector3 axis = quatRotate(at.orientation, fa.axis().direction);
    const btVector3 axis_point = at.origin + quatRotate(at.orientation, fa.axis().ground_point);
    const btVector3 turn = axis * btScalar(start.steer_rate_rad_s);
    set_motion(fa.body(), xf, velocity_at(xf.getOrigin()) + turn.cross(xf.getOrigin() - axis_point),
               at.roll_rate + turn);
  }
  // The wheels' own masses at their springs' lengths at rest, moving with the frame.
  const double g = environment_.gravity_mps2;
  if (front_hub_)
    front_hub_->place(front_assembly_ ? front_assembly_->body_frame() : body_frame(),
                      wheel_rest(params_, true, g).suspension_m);
  if (rear_hub_) rear_hub_->place(body_frame(), wheel_rest(params_, false, g).suspension_m);
  state_.front = WheelState{};
  state_.rear = WheelState{};
  state_.rear.spin_rad_s = start.speed_mps / params_.rear.radius_m;
  state_.front.spin_rad_s = start.speed_mps / params_.front.radius_m;
  // The rider's target starts from the lean he starts at (a kick's rate is a disturbance, not
  // his): a bike started leant on a banking is not first stood up.
  state_.lean_filter = LeanFilterState{start.roll_rad, 0.0};
  state_.stabiliser.roll_washout_rad = 0;
  state_.stabiliser.has_last_angles = false;
  // The row before the first step shows the drivetrain as it is (Pm(F), what can be given at
  // this cadence), not zeros.
  drivetrain_.show_instant(state_.drivetrain, state_.controls, state_.rear.spin_rad_s);
  // The engine already turns with the wheel it starts with (no clutch take-up at the start).
  state_.rear.driveline_inertia_kg_m2 = state_.drivetrain.driveline_inertia_kg_m2;
}

// One step, in the order of docs/ARCHITECTURE.md: the rider's lean and the bars, the rider's
// mount, the drive's torque, the wheels (the rear driven through its tyre), drag and the wheels'
// gyroscopic torque, the stabiliser, the crash rules. Bullet then integrates what was applied.
void SingleTrackBody::pre_step(double dt) {
  stabiliser_.begin_step(state_.stabiliser, frame_->getAngularVelocity());
  // A fall (seed 001 sec. 6.2.2): the rider is off and both bodies tumble on their own; then
  // the run goes on from the start or the last checkpoint.
  if (state_.crash.falling) {
    if (crash_monitor_.tumble(state_.crash, dt)) reset_after_fall();
    return;
  }
  const BodyFrame body = body_frame();
  const btMatrix3x3 basis = body.basis();
  const btVector3 fwd = basis.getColumn(0), left = basis.getColumn(1);
  const btVector3 v = frame_->getLinearVelocity();
  const BodyState pose = state();
  state_.yaw_rate_rad_s = frame_->getAngularVelocity().z();

  // The frame's speed, read once: nothing before the crash monitor changes a velocity.
  const double speed = double(v.length());
  steer(body, pose, speed, dt);
  const double zeta =
      front_assembly_ ? 0.0 : ground_steer_angle(state_.steer_rad, params_.caster_rad());
  if (rider_mount_) rider_mount_->apply_spring_forces(state_.rider_mount, state_.controls, dt);

  // The drive's torque turns the rear wheel; its tyre passes what its grip allows.
  const double drive_torque = drive_torque_nm(body, speed, dt);

  // Wheels: casts, suspension, tyres.
  // Anti-squat: the swingarm and chain carry this share of the rear load transfer under thrust,
  // F (h - h_t) / L, straight to the frame (the previous step's thrust; it lags by one step).
  const Vec2 com = params_.com();
  const double transfer = state_.drivetrain.thrust_n * (com.z - params_.drive.thrust_point.z) /
                          params_.steering.wheelbase_m;
  const Controls& controls = state_.controls;
  const WheelCarrier rear = rear_carrier(body), front = front_carrier(body, zeta);
  WheelTorques rear_torques;
  rear_torques.brake_nm = controls.brake_rear * params_.rear.max_brake_torque_nm;
  rear_torques.drive_nm = drive_torque;
  rear_torques.driveline_inertia_kg_m2 = state_.drivetrain.driveline_inertia_kg_m2;
  rear_torques.driveline_takes_up = state_.drivetrain.driveline_takes_up;
  rear_torques.driveline_spin_rad_s = state_.drivetrain.driveline_spin_rad_s;
  rear_.update(state_.rear, world_, rear, rear_torques,
               state_.rear.contact ? params_.drive.anti_squat * std::max(transfer, 0.0) : 0.0, dt);
  WheelTorques front_torques;
  front_torques.brake_nm = controls.brake_front * params_.front.max_brake_torque_nm;
  front_.update(state_.front, world_, front, front_torques, 0.0, dt);

  apply_thrust_line(body, drive_torque);
  apply_drag_and_gyroscopic(front, rear);

  // Stabiliser (seed 000 sec. 4.3).
  StabiliserInput in;
  in.roll_rad = pose.roll_rad;
  in.pitch_rad = pose.pitch_rad;
  in.lean_target_rad = state_.lean_target_rad;
  in.lean_target_rate_rad_s = state_.lean_filter.rate_rad_s;
  in.speed_mps = speed;
  in.velocity = v;
  in.forward = fwd;
  in.left = left;
  in.rear_ground = body.point(0, 0, 0);
  in.front_ground = body.point(params_.steering.wheelbase_m, 0, 0);
  in.front_contact = state_.front.contact;
  in.rear_contact = state_.rear.contact;
  in.rider_lean = controls.rider_lean;
  in.dt = dt;
  frame_->applyTorque(stabiliser_.torque(state_.stabiliser, in));

  // Probes and the crash rules; a fall lets the rider go.
  const VehicleBodies all = bodies();
  crash_monitor_.update(state_.crash,
                        {all, body, front_, rear_, state_.front, state_.rear, front.frame,
                         front.down, rear.down, fwd, pose.roll_rad, pose.pitch_rad, dt},
                        pending_events_);
  if (state_.crash.falling && rider_mount_) rider_mount_->set_attached(false);
}

WheelCarrier SingleTrackBody::rear_carrier(const BodyFrame& body) const {
  const btVector3 axle = body.basis().getColumn(1);
  // A wheel on its own mass meets the ground along its slider's line, the body's down axis.
  const bool knife_edge = front_assembly_ && !rear_hub_;
  return {*frame_, body, axle, knife_edge ? wheel_plane_down(axle) : -body.up(), rear_hub_.get()};
}

WheelCarrier SingleTrackBody::front_carrier(const BodyFrame& body, double zeta) const {
  if (front_assembly_) {
    const BodyFrame fork = front_assembly_->body_frame();
    const btVector3 axle = fork.basis().getColumn(1);
    return {front_assembly_->body(), fork, axle, front_hub_ ? -fork.up() : wheel_plane_down(axle),
            front_hub_.get()};
  }
  // Eq. 3's bars on the frame: the front axle turned by the ground steer angle about the
  // frame's up axis (bars to the right turn it clockwise).
  const btMatrix3x3 basis = body.basis();
  const btVector3 axle =
      basis.getColumn(1) * btScalar(std::cos(zeta)) + basis.getColumn(0) * btScalar(std::sin(zeta));
  return {*frame_, body, axle, -body.up(), front_hub_.get()};
}

void SingleTrackBody::steer(const BodyFrame& body, const BodyState& pose, double speed, double dt) {
  // Rider input -> gradual leaning (seed 001 sec. 3.4) -> steering law (seed 000 eq. 3).
  // The last step's contacts: the wheels are cast after.
  // Eq. 3 balances with both wheels on the ground, and its Ay reads a rear that slides: the rear
  // is down when it bears load. With its ray touching and no load on it, the front alone
  // carrying the bike off a whoop, the frame's sideslip was the bike pivoting about its front
  // and eq. 3 slammed the bars to 28 deg. The front's ray is enough: a front gone light for a
  // few steps under drive (a standing start on full throttle, its load 0 to 760 N and back) is
  // steered as on the ground; answering each such step with the path's angle switched the bars
  // lock to lock.
  const bool both_down = state_.front.contact && state_.rear.bears_load();
  // He lands balancing from the lean the bike has: with a wheel off the ground (longer than
  // rider.air_feel_s: a tyre's hop over a ripple is not a flight) nothing at the bars turns its
  // lean, and his lean target stands on the bike's roll until both wheels are down; the lean
  // filter then carries it to his input at its own rates. Held at the input, a flight's roll met
  // eq. 3's Cs (roll - target) the instant the wheels touched and put the bars across the
  // landing (docs/PHYSICS.md, "He lands from the lean he has"). Where a roll assist holds the
  // lean to the target, the target stays the input's.
  const bool roll_assisted = params_.stabiliser.roll.enabled && params_.stabiliser.roll.assist > 0;
  state_.wheel_up_s = both_down ? 0.0 : state_.wheel_up_s + dt;
  if (params_.has_rider && !roll_assisted && state_.wheel_up_s > params_.rider.air_feel_s)
    state_.lean_filter = LeanFilterState{pose.roll_rad, 0.0};
  state_.lean_target_rad =
      lean_filter_.update(state_.lean_filter, state_.controls.lean_deg * kRadPerDeg, dt);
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
  // Balance by steering needs both wheels on the ground. With one in the air (a jump, a
  // wheelie, a nose-first landing, a whoop) the rider does not answer the lean: eq. 3 there set
  // the bars across the direction of travel, and the landing on them turned the bike over. He
  // points the front along the way the bike is going, Ay of eq. 3 (at most air_bar_max_deg), so
  // that it lands rolling: held straight on a bike yawing at 3 deg/s in the air, the free
  // motocross's front met the ground 2 deg off its path and its side force yawed the bike at
  // 13 deg/s.
  const double air_bar = params_.has_rider ? params_.rider.air_bar_max_deg * kRadPerDeg : 0.0;
  // Rolling backwards (down a hill he could not climb) he holds the bars straight: eq. 3 steers
  // into the fall of a bike going forwards, its Ay there read half a turn (pi) off the heading
  // and slammed the bars to the lock, and on a free front the reversed trail swung the front
  // round until the bike faced down the hill. His feet, or the assist, hold the lean.
  const double forward_mps = double(bike_velocity.x()) * std::cos(pose.heading_rad) +
                             double(bike_velocity.y()) * std::sin(pose.heading_rad);
  const bool rolling_back = forward_mps < -kYawSlipMinSpeedMps;
  state_.bar_target_rad = rolling_back ? 0.0
                          : !both_down
                              ? std::clamp(yaw_slip, -air_bar, air_bar)
                              : handlebar_angle(params_.steering, pose.roll_rad,
                                                state_.lean_target_rad, yaw_slip, speed, grip_lock);
  if (!front_assembly_) {
    state_.steer_rad = state_.bar_target_rad;
    return;
  }
  // A free front: the bars are where the joint is; the rider's arms pull them towards eq. 3's
  // angle, and his own torque (a control) adds to theirs.
  state_.steer_rad = front_assembly_->steer_rad(body);
  state_.steer_rate_rad_s = front_assembly_->steer_rate_rad_s(body);
  // The last step's torque over the step just run, at the rate it ended with.
  state_.steer_work_j += state_.steer_torque_nm * state_.steer_rate_rad_s * dt;
  state_.steer_torque_nm = rider_steer_torque(*params_.front_assembly, state_.bar_target_rad,
                                              state_.steer_rad, state_.steer_rate_rad_s) +
                           state_.controls.steer_torque_nm;
  front_assembly_->apply_steer_torque(body, state_.steer_torque_nm);
}

double SingleTrackBody::ground_slope_rad(const BodyFrame& body) const {
  // The ground's climb from the rear contact to under the front one (at rest), + = uphill.
  const Heightmap& ground = world_.track().heightmap;
  const btVector3 rear = body.point(0, 0, 0);
  const btVector3 front = body.point(params_.steering.wheelbase_m, 0, 0);
  const double rise = ground.height(front.x(), front.y()) - ground.height(rear.x(), rear.y());
  const double run = std::hypot(double(front.x() - rear.x()), double(front.y() - rear.y()));
  return run > 0 ? std::atan2(rise, run) : 0.0;
}

double SingleTrackBody::drive_torque_nm(const BodyFrame& body, double speed, double dt) {
  // Propulsion (seed 000 sec. 4.2, seed 001 sec. 2.6.1): the drivetrain's F = P CB / v (or the
  // engine's torque through the gearbox) at the rear contact is the torque F R on the wheel; the
  // tyre turns it into a force from its slip, inside its friction ellipse (vehicle/tyre.hpp).
  // The rider gives no more drive than keeps his front wheel on the ground
  // (vehicle/wheelie_guard.hpp): where what is asked would exceed that, he eases the throttle or
  // his pedalling in proportion (the drivetrain is asked once more, from the step's start). In
  // the air too: what he gives there spins the wheel up, and it lands driving.
  const DrivetrainState before = state_.drivetrain;
  double force = drivetrain_.drive_force_n(state_.drivetrain, state_.controls,
                                           state_.rear.spin_rad_s, speed, dt);
  if (params_.has_rider && force > 0) {
    const double cap = wheelie_drive_cap_n(params_, ground_slope_rad(body),
                                           state_.controls.rider_lean, environment_.gravity_mps2);
    if (force > cap) {
      Controls given = state_.controls;
      given.throttle *= cap / force;
      given.power_w *= cap / force;
      state_.drivetrain = before;
      force =
          drivetrain_.drive_force_n(state_.drivetrain, given, state_.rear.spin_rad_s, speed, dt);
    }
  }
  return force * params_.rear.radius_m;
}

void SingleTrackBody::apply_thrust_line(const BodyFrame& body, double drive_torque) {
  // The thrust is the rear tyre's longitudinal force in the drive's direction, at most what the
  // drive asks (the rest of it is the brake's, or went into the wheel's spin).
  const double asked = drive_torque / params_.rear.radius_m;
  double thrust = 0.0;
  if (state_.rear.contact && asked > 0) thrust = std::clamp(state_.rear.f_long_n, 0.0, asked);
  if (state_.rear.contact && asked < 0) thrust = std::clamp(state_.rear.f_long_n, asked, 0.0);
  state_.drivetrain.thrust_n = thrust;
  if (thrust == 0.0) return;
  // The tyre pushes at the contact; seed 000 sec. 4.2 puts the thrust's line at the thrust point
  // (forward of and above the contact, along the frame's axes): the same force there is the
  // force at the contact and the couple (point - contact) x F.
  const btVector3 normal = to_bt(state_.rear.contact_normal);
  const btVector3 fwd = body.basis().getColumn(0);
  btVector3 dir = fwd - normal * fwd.dot(normal);
  dir.safeNormalize();
  const Vec2& point = params_.drive.thrust_point;
  const btVector3 offset = fwd * btScalar(point.x) + body.up() * btScalar(point.z);
  if (!offset.fuzzyZero()) frame_->applyTorque(offset.cross(dir * btScalar(thrust)));
}

void SingleTrackBody::apply_drag_and_gyroscopic(const WheelCarrier& front,
                                                const WheelCarrier& rear) {
  // Air drag (seed 001 sec. 2.5.4): 1/2 rho Cd S v^2 against the motion, at the centre of mass,
  // Cd S that of the rider's position (his crouch, table 2.4's touring and racing rows).
  const btVector3 v = frame_->getLinearVelocity();
  const double speed = double(v.length());
  const double rho = environment_.air_density();
  const double drag = 0.5 * rho * params_.aero.drag_area_m2(state_.controls.crouch) * speed * speed;
  if (speed > 0)
    frame_->applyForce(-v.normalized() * btScalar(drag),
                       com_world() - frame_->getCenterOfMassPosition());
  state_.drag_n = drag;

  // Gyroscopic reaction of the spinning wheels (seed 000 sec. 2): tau = L x Omega on the body
  // that carries each wheel, L = I omega along its axle. The carriers' own inertia holds the
  // wheels' other moments; only the spin relative to them is added here, once.
  const btVector3 rear_momentum =
      rear.axle * btScalar(params_.rear.spin_inertia_kg_m2 * state_.rear.spin_rad_s);
  const btVector3 front_momentum =
      front.axle * btScalar(params_.front.spin_inertia_kg_m2 * state_.front.spin_rad_s);
  if (&front.body == &rear.body) {
    frame_->applyTorque((rear_momentum + front_momentum).cross(frame_->getAngularVelocity()));
  } else {
    rear.body.applyTorque(rear_momentum.cross(rear.body.getAngularVelocity()));
    front.body.applyTorque(front_momentum.cross(front.body.getAngularVelocity()));
  }
}

void SingleTrackBody::reset_after_fall() {
  // Upright and still on the bars: the start's kick was for the start.
  StartState at = crash_monitor_.reset_point(state_.crash, start_);
  at.roll_rad = at.roll_rate_rad_s = at.steer_rad = at.steer_rate_rad_s = 0.0;
  place(at);
  if (rider_mount_) rider_mount_->set_attached(true);
  CrashMonitor::clear_after_reset(state_.crash);
  pending_events_.push_back("reset");
}

void SingleTrackBody::reset_to_checkpoint() {
  // Asked for, not a fall: to the checkpoint whatever the scenario's reset rule says.
  const bool rule = start_.reset_to_checkpoint;
  start_.reset_to_checkpoint = true;
  reset_after_fall();
  start_.reset_to_checkpoint = rule;
}

void SingleTrackBody::restore_state(const std::any& saved) {
  state_ = std::any_cast<const VehicleState&>(saved);
  if (rider_mount_) rider_mount_->set_attached(!state_.crash.falling);
}

double SingleTrackBody::stabiliser_work_j() const {
  return Stabiliser::work_j(state_.stabiliser, frame_->getAngularVelocity());
}

double SingleTrackBody::stored_energy_j() const {
  double e = front_.stored_energy_j(state_.front) + rear_.stored_energy_j(state_.rear) +
             drivetrain_.free_engine_energy_j(state_.drivetrain);
  // The rider's mount: a spring per axis about its equilibrium, while the rider holds on.
  if (!state_.crash.falling && rider_mount_)
    e += rider_mount_->stored_energy_j(state_.rider_mount, state_.controls);
  return e;
}

std::vector<Tunable> SingleTrackBody::tunables() const {
  return vehicle_tunables(params_);
}

bool SingleTrackBody::set_tunable(const std::string& key, double value) {
  if (!set_vehicle_tunable(params_, key, value)) return false;
  if (key.rfind("rider.", 0) == 0 && rider_mount_) rider_mount_->apply_params(state_.rider_mount);
  return true;
}

std::vector<std::string> SingleTrackBody::take_events() {
  std::vector<std::string> out;
  out.swap(pending_events_);
  return out;
}

}  // namespace singletrack
