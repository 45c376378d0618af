#include "app/pose_blend.hpp"

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <numbers>

namespace singletrack::render {

namespace {
Vec3d lerp(const Vec3d& a, const Vec3d& b, double t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t};
}
double angle_lerp(double a, double b, double t) {
  const double d = std::remainder(b - a, 2 * std::numbers::pi);
  return a + d * t;
}
RigidPose blend(const RigidPose& a, const RigidPose& b, double t) {
  RigidPose r;
  r.position = lerp(a.position, b.position, t);
  const glm::dquat q =
      glm::slerp(glm::dquat(a.qw, a.qx, a.qy, a.qz), glm::dquat(b.qw, b.qx, b.qy, b.qz), t);
  r.qw = q.w, r.qx = q.x, r.qy = q.y, r.qz = q.z;
  return r;
}
}  // namespace

BodyPose blend(const BodyPose& a, const BodyPose& b, double t) {
  BodyPose p = b;
  p.frame = blend(a.frame, b.frame, t);
  if (a.has_rider && b.has_rider) p.rider = blend(a.rider, b.rider, t);
  for (std::size_t i = 0; i < p.wheels.size() && i < a.wheels.size(); ++i) {
    p.wheels[i].hub = lerp(a.wheels[i].hub, b.wheels[i].hub, t);
    p.wheels[i].spin_angle_rad =
        angle_lerp(a.wheels[i].spin_angle_rad, b.wheels[i].spin_angle_rad, t);
  }
  p.steer_rad = a.steer_rad + (b.steer_rad - a.steer_rad) * t;
  p.crank_angle_rad = angle_lerp(a.crank_angle_rad, b.crank_angle_rad, t);
  p.crouch = a.crouch + (b.crouch - a.crouch) * t;
  return p;
}

}  // namespace singletrack::render
