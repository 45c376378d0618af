#include "vehicle/stabiliser.hpp"

#include <algorithm>
#include <cmath>

#include "singletrack/angles.hpp"

namespace singletrack {

double stabiliser_torque(const StabiliserAxis& a, double target, double angle, double rate) {
  if (!a.enabled) return 0.0;
  const double t = a.spring_nm_per_rad * (target - angle) - a.damping_nm_s_per_rad * rate;
  return std::clamp(t, -a.max_torque_nm, a.max_torque_nm);
}

double roll_stabiliser_torque(const StabiliserAxis& roll, double error_rad, double rate_rad_s,
                              double pitch_rad) {
  return std::cos(pitch_rad) * stabiliser_torque(roll, error_rad, 0.0, rate_rad_s);
}

double roll_washout(double length_m, double& memory, double error, double speed, double dt) {
  const double k = std::min(1.0, dt * std::max(speed, 0.0) / length_m);
  memory += (error - memory) * k;
  return error - memory;
}

Stabiliser::Stabiliser(const StabiliserParams& params, const Heightmap& terrain)
    : params_(params), terrain_(terrain) {}

double Stabiliser::work_j(const StabiliserState& s, const btVector3& omega) {
  const btVector3 torque(btScalar(s.torque_nm.x), btScalar(s.torque_nm.y), btScalar(s.torque_nm.z));
  return s.work_j + double(torque.dot(omega)) * s.torque_dt_s;
}

void Stabiliser::begin_step(StabiliserState& s, const btVector3& omega) const {
  s.work_j = work_j(s, omega);
  s.torque_nm = Vec3d{};
}

btVector3 Stabiliser::torque(StabiliserState& s, const StabiliserInput& in) const {
  // Rates from the angles themselves: the body's angular velocity also carries the constraint
  // solver's position corrections, and a damper on those would leave a steady torque.
  const double dt = in.dt;
  const double roll_rate = s.has_last_angles ? wrap_angle(in.roll_rad - s.last_roll_rad) / dt : 0.0;
  const double pitch_rate = s.has_last_angles ? (in.pitch_rad - s.last_pitch_rad) / dt : 0.0;
  s.last_roll_rad = in.roll_rad;
  s.last_pitch_rad = in.pitch_rad;
  s.has_last_angles = true;
  const double roll_error = roll_washout(params_.roll_washout_m, s.roll_washout_rad,
                                         in.lean_target_rad - in.roll_rad, in.speed_mps, dt);
  // The roll damper works on the error's rate -- the roll's against the target's, which the
  // gradual-leaning filter moves at up to 50 deg/s -- not on the roll's rate alone: damping
  // every roll it resisted the lean the rider asked for too (650 N m at 25 deg/s against the
  // motocross's 1500 N m s/rad), so his steering needed a longer countersteer for each lean,
  // and a newcomer who saw the bike a quarter second late wove off the offroad track within
  // 50 m (tests/render/newcomer_test.cpp). A bike at rest in its target is damped as before.
  // The assist's level scales the roll torque; a foot down below foot_down_speed_mps holds
  // the bike at full strength at a standstill, fading out as the speed reaches it.
  const double foot = params_.foot_down_speed_mps > 0
                          ? std::clamp(1.0 - in.speed_mps / params_.foot_down_speed_mps, 0.0, 1.0)
                          : 0.0;
  const double roll_level = std::max(params_.roll.assist, foot);
  const double roll_torque =
      roll_level == 0.0 ? 0.0
                        : roll_level * roll_stabiliser_torque(params_.roll, roll_error,
                                                              roll_rate - in.lean_target_rate_rad_s,
                                                              in.pitch_rad);

  const btVector3& rear = in.rear_ground;
  const btVector3& front = in.front_ground;
  const double run = std::hypot(double(front.x() - rear.x()), double(front.y() - rear.y()));
  const double ground_pitch =
      std::atan2(terrain_.height(front.x(), front.y()) - terrain_.height(rear.x(), rear.y()),
                 std::max(run, 1e-6));
  // In the air the ground under the bike is no guide at first (a table's lip, the gap of a
  // double): the bike is held along its flight path, as a rider flies a jump, so that it leaves
  // the ramp without a kick; coming down it turns to the slope under it, to land on both wheels.
  const bool airborne = !in.front_contact && !in.rear_contact;
  double air_target = ground_pitch;
  if (airborne) {
    const btVector3& v = in.velocity;
    const double horizontal_speed = std::hypot(double(v.x()), double(v.y()));
    const double path_pitch = std::atan2(double(v.z()), std::max(horizontal_speed, 1e-6));
    const double height = double(rear.z()) - terrain_.height(rear.x(), rear.y());
    const double w = std::clamp(height / params_.landing_blend_m, 0.0, 1.0);
    air_target = w * path_pitch + (1.0 - w) * ground_pitch;
  }
  const double pitch_target =
      air_target - in.rider_lean * params_.rider_lean_pitch_deg * kRadPerDeg;
  // With both wheels on the ground the ground sets the pitch, and any torque here would only
  // shift load between the wheels (and move the wheelie and pitch-over limits): the pitch axis
  // works once a wheel is off the ground -- in a wheelie, a stoppie, in the air.
  const bool both_down = in.front_contact && in.rear_contact;
  const double pitch_torque =
      both_down || params_.pitch.assist == 0.0
          ? 0.0
          : params_.pitch.assist *
                stabiliser_torque(params_.pitch, pitch_target, in.pitch_rad, pitch_rate);
  const btVector3 torque = in.forward * btScalar(roll_torque) - in.left * btScalar(pitch_torque);
  s.torque_nm = {torque.x(), torque.y(), torque.z()};
  s.torque_dt_s = dt;
  s.roll_nm = roll_torque;
  s.pitch_nm = pitch_torque;
  return torque;
}

}  // namespace singletrack
