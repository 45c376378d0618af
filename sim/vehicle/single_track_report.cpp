// What the single-track vehicle shows of itself: its BodyState (the runner's common columns),
// its pose for drawing, its telemetry columns and the summary's effective parameters. Reads
// VehicleState and the bodies; changes nothing.
#include <cmath>
#include <limits>
#include <tuple>

#include "singletrack/angles.hpp"
#include "singletrack/surfaces.hpp"
#include "vehicle/single_track.hpp"
#include "vehicle/steering_law.hpp"
#include "vehicle/tyre.hpp"
#include "vehicle/vehicle_read.hpp"

namespace singletrack {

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

BodyState SingleTrackBody::state() const {
  BodyState s;
  const btMatrix3x3 basis = body_frame().basis();
  const btVector3 fwd = basis.getColumn(0), up = basis.getColumn(2);
  const btVector3 origin = body_frame().point(0, 0, 0);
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
    // The nose rises turning about the horizontal axis to the right.
    s.pitch_rate_rad_s = -double(frame_->getAngularVelocity().dot(left_h));
  }
  s.ground_contact = state_.front.contact || state_.rear.contact;
  s.drive_wheel_up = s.ground_contact && !state_.rear.bears_load();
  s.ground_roll_rad = state_.crash.bank_rad;
  s.mu = state_.crash.mu;
  // The slip ratio of the tyre's peak grip on this surface (tyre_peak_slip_ratio; its r* kept).
  const double peak_slip = tyre_peak_combined_slip_ *
                           SurfaceTable::standard().by_id(state_.rear.surface).mu /
                           params_.tyre.longitudinal_stiffness;
  // What a rider feels is the tyre's slip that makes its force (the carcass's, lagged), not the
  // wheel's kinematic one: at walking pace the slip speed over the floored speed reads near the
  // peak while the force has barely built; spinning, the carcass's follows the wheel's at once.
  s.drive_grip_used =
      state_.rear.contact && peak_slip > 0 ? state_.rear.carcass_slip_ratio / peak_slip : 0.0;
  s.rear_rim_speed_mps = state_.rear.spin_rad_s * params_.rear.radius_m;
  s.pitch_assist = params_.stabiliser.pitch.enabled ? params_.stabiliser.pitch.assist : 0.0;
  s.front_grip_used = state_.front.contact && std::isfinite(tyre_peak_combined_slip_) &&
                              tyre_peak_combined_slip_ > 0
                          ? state_.front.combined_slip / tyre_peak_combined_slip_
                          : 0.0;
  return s;
}

BodyPose SingleTrackBody::pose() const {
  BodyPose p;
  // The frame's pose as its body frame sits (without the principal axes' turn).
  const BodyFrame body = body_frame();
  p.frame = rigid_pose(*frame_);
  if (!frame_axes_.identity) {
    const btQuaternion q = [&] {
      btQuaternion r;
      body.basis().getRotation(r);
      return r;
    }();
    p.frame.qx = q.x(), p.frame.qy = q.y(), p.frame.qz = q.z(), p.frame.qw = q.w();
  }
  p.frame_com = {frame_com_.x(), 0, frame_com_.z()};
  p.has_rider = rider_ != nullptr;
  if (rider_) p.rider = rigid_pose(*rider_);
  const WheelCarrier rear = rear_carrier(body),
                     front = front_carrier(
                         body, front_assembly_
                                   ? 0.0
                                   : ground_steer_angle(state_.steer_rad, params_.caster_rad()));
  for (const auto& [wheel, ws, carrier] :
       {std::tuple<const Wheel*, const WheelState*, const WheelCarrier*>{&front_, &state_.front,
                                                                         &front},
        std::tuple<const Wheel*, const WheelState*, const WheelCarrier*>{&rear_, &state_.rear,
                                                                         &rear}}) {
    const btVector3 hub = wheel->hub(*ws, carrier->frame, carrier->down);
    WheelPose w_pose;
    w_pose.hub = {hub.x(), hub.y(), hub.z()};
    w_pose.radius_m = wheel->params().radius_m;
    w_pose.spin_angle_rad = ws->spin_angle_rad;
    w_pose.contact = ws->contact;
    w_pose.contact_point = ws->contact_point;
    w_pose.force_n = ws->force;
    p.wheels.push_back(w_pose);
  }
  p.steer_rad = state_.steer_rad;
  p.crank_angle_rad = drivetrain_.crank_angle_rad(state_.drivetrain);
  p.falling = state_.crash.falling;
  p.lean_target_rad = state_.lean_target_rad;
  p.rider_lean = state_.controls.rider_lean;
  p.crouch = state_.controls.crouch;
  if (rider_mount_ && !state_.crash.falling) {
    const btVector3 shift = rider_mount_->shift(state_.rider_mount);
    p.rider_shift = {shift.x(), shift.y(), shift.z()};
  }
  p.steer_torque_nm = state_.steer_torque_nm;
  p.assist_roll_nm = state_.stabiliser.roll_nm;
  p.assist_pitch_nm = state_.stabiliser.pitch_nm;
  for (std::int64_t i = 0; i < state_.crash.probe_count; ++i)
    p.probes.push_back(state_.crash.probes[std::size_t(i)]);
  return p;
}

void SingleTrackBody::effective_params(ParamList& out) const {
  list_vehicle_params(params_, out);
  out["max_fatigue"] = drivetrain_.max_fatigue(state_.drivetrain);
  const Surface& s = SurfaceTable::standard().by_id(state_.rear.surface);
  out["mu"] = s.mu;
  out["crr"] = s.crr;
}

void SingleTrackBody::telemetry_columns(std::vector<std::string>& numeric,
                                        std::vector<std::string>& text) const {
  for (const char* c : {"steer_deg",
                        "steer_rate_dps",
                        "steer_torque_nm",
                        "rider_steer_target_deg",
                        "lean_target_deg",
                        "yaw_rate_dps",
                        "turn_radius_m",
                        "power_w",
                        "thrust_n",
                        "drag_n",
                        "drag_area_m2",
                        "rolling_n",
                        "front_load_n",
                        "rear_load_n",
                        "front_slip_angle_deg",
                        "rear_slip_angle_deg",
                        "front_slip_ratio",
                        "rear_slip_ratio",
                        "front_camber_deg",
                        "rear_camber_deg",
                        "front_side_force_n",
                        "rear_side_force_n",
                        "front_long_force_n",
                        "rear_long_force_n",
                        "front_aligning_nm",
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
                        "crouch",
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
  const DrivetrainState& d = s.drivetrain;
  v.insert(v.end(), {s.steer_rad / kRadPerDeg,
                     s.steer_rate_rad_s / kRadPerDeg,
                     s.steer_torque_nm,
                     s.bar_target_rad / kRadPerDeg,
                     s.lean_target_rad / kRadPerDeg,
                     yaw / kRadPerDeg,
                     radius,
                     d.power_w,
                     d.thrust_n,
                     s.drag_n,
                     params_.aero.drag_area_m2(s.controls.crouch),
                     s.front.rolling_n + s.rear.rolling_n,
                     s.front.load_n,
                     s.rear.load_n,
                     s.front.slip_angle_rad / kRadPerDeg,
                     s.rear.slip_angle_rad / kRadPerDeg,
                     s.front.slip_ratio,
                     s.rear.slip_ratio,
                     s.front.camber_rad / kRadPerDeg,
                     s.rear.camber_rad / kRadPerDeg,
                     s.front.f_lat_n,
                     s.rear.f_lat_n,
                     s.front.f_long_n,
                     s.rear.f_long_n,
                     s.front.aligning_nm,
                     s.front.contact ? 1.0 : 0.0,
                     s.rear.contact ? 1.0 : 0.0,
                     s.front.spin_rad_s,
                     s.rear.spin_rad_s,
                     s.front.compression_m,
                     s.rear.compression_m,
                     s.stabiliser.roll_nm,
                     s.stabiliser.pitch_nm});
  // The whole vehicle's centre of mass (frame and rider) and its velocity.
  const btVector3 c = com_world();
  v.insert(v.end(), {c.x(), c.y(), c.z(), cv.x(), cv.y(), cv.z()});
  const CrashState& crash = s.crash;
  v.insert(v.end(), {s.controls.power_override ? 0.0 : s.controls.throttle, s.controls.crouch,
                     d.max_available_power_w, d.available_power_w, drivetrain_.fatigue(d),
                     drivetrain_.cadence_rpm(d), double(drivetrain_.gear(d)),
                     drivetrain_.crank_angle_rad(d) / kRadPerDeg, drivetrain_.engine_rpm(d),
                     crash.lean_danger, crash.bank_rad / kRadPerDeg, crash.mu, crash.v_min_mps,
                     crash.v_max_mps, crash.falling ? 1.0 : 0.0});
  text.push_back(
      SurfaceTable::standard().by_id(s.rear.contact ? s.rear.surface : s.front.surface).name);
}

}  // namespace singletrack
