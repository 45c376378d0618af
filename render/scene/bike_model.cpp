#include "scene/bike_model.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/rider_model.hpp"

namespace singletrack::render {

namespace {

glm::mat4 to_mat(const RigidPose& p) {
  const glm::quat q(float(p.qw), float(p.qx), float(p.qy), float(p.qz));
  return glm::translate(glm::mat4(1), glm::vec3(p.position.x, p.position.y, p.position.z)) *
         glm::mat4_cast(q);
}
glm::vec3 to_vec(const Vec3d& v) {
  return {v.x, v.y, v.z};
}

// A rotation taking +x to direction d (unit).
glm::mat4 align_x(glm::vec3 d) {
  const glm::vec3 x(1, 0, 0);
  const float c = glm::dot(x, d);
  if (c > 0.9999f) return glm::mat4(1);
  if (c < -0.9999f) return glm::rotate(glm::mat4(1), glm::pi<float>(), glm::vec3(0, 0, 1));
  const glm::vec3 axis = glm::normalize(glm::cross(x, d));
  return glm::rotate(glm::mat4(1), std::acos(c), axis);
}

// The bike's geometry in the frame's own axes (x forward, y left, z up), as fractions of the
// wheelbase and the wheel radius: what a drawn frame needs, not a physical parameter.
struct Layout {
  glm::vec3 rear_hub, front_hub, bottom_bracket, seat, head_top, head_bottom, bars, hip;
};

Layout layout(const BodyPose& pose) {
  const glm::mat4 frame = to_mat(pose.frame), inv = glm::inverse(frame);
  Layout l;
  l.front_hub = glm::vec3(inv * glm::vec4(to_vec(pose.wheels[0].hub), 1));
  l.rear_hub = glm::vec3(inv * glm::vec4(to_vec(pose.wheels[1].hub), 1));
  const float wb = l.front_hub.x - l.rear_hub.x, r = float(pose.wheels[1].radius_m);
  const float base_z = 0.5f * (l.front_hub.z + l.rear_hub.z);
  l.bottom_bracket = {l.rear_hub.x + 0.42f * wb, 0, base_z - 0.05f * r};
  l.seat = {l.rear_hub.x + 0.30f * wb, 0, base_z + 1.45f * r};
  l.head_top = {l.rear_hub.x + 0.86f * wb, 0, base_z + 1.5f * r};
  l.head_bottom = {l.rear_hub.x + 0.9f * wb, 0, base_z + 1.05f * r};
  l.bars = {l.head_top.x - 0.05f * wb, 0, l.head_top.z + 0.2f * r};
  l.hip = l.seat + glm::vec3(0, 0, 0.1f * r);
  return l;
}

constexpr float kCrankLength = 0.17f;           // m
constexpr float kPedalHalfWidth = 0.11f;        // m, from the frame's centre plane
constexpr float kThigh = 0.44f, kShin = 0.45f;  // m, the rider's leg bones

}  // namespace

glm::vec3 two_bone_joint(glm::vec3 root, glm::vec3 target, float a, float b, glm::vec3 bend) {
  const glm::vec3 d = target - root;
  const float len = glm::length(d);
  const glm::vec3 dir = len > 1e-6f ? d / len : glm::vec3(0, 0, -1);
  if (len >= a + b) return root + dir * a;  // stretched straight
  // Law of cosines: the joint's distance along dir and off it.
  const float along = (a * a - b * b + len * len) / (2 * len);
  const float off = std::sqrt(std::max(0.0f, a * a - along * along));
  glm::vec3 side = bend - dir * glm::dot(bend, dir);
  side = glm::length(side) > 1e-6f ? glm::normalize(side) : glm::vec3(0, 0, 1);
  return root + dir * along + side * off;
}

BikeModel::BikeModel(bool motocross, const RiderSkeleton* rider)
    : motocross_(motocross), rider_model_(rider) {
  tube_ = std::make_unique<GpuMesh>(cylinder_mesh(1.0f, 1.0f, 10, glm::vec3(1)));
  tyre_ =
      std::make_unique<GpuMesh>(torus_mesh(1.0f, motocross ? 0.16f : 0.05f, 36, 8, glm::vec3(1)));
  box_ = std::make_unique<GpuMesh>(box_mesh(glm::vec3(0.5f), glm::vec3(1)));
  ball_ = std::make_unique<GpuMesh>(sphere_mesh(1.0f, 8, glm::vec3(1)));
}

void BikeModel::part(Shader& shader, const GpuMesh& mesh, const glm::mat4& m,
                     const glm::vec4& colour, DrawStats& stats) const {
  shader.set("u_model", m);
  shader.set("u_colour", colour);
  shader.set("u_textured", 0);
  mesh.draw();
  ++stats.draw_calls;
  stats.triangles += mesh.triangles();
}

void BikeModel::limb(Shader& shader, glm::vec3 a, glm::vec3 b, float radius,
                     const glm::vec4& colour, DrawStats& stats) const {
  const glm::vec3 d = b - a;
  const float len = glm::length(d);
  if (len < 1e-5f) return;
  const glm::mat4 m = glm::translate(glm::mat4(1), 0.5f * (a + b)) * align_x(d / len) *
                      glm::scale(glm::mat4(1), glm::vec3(len, radius, radius));
  part(shader, *tube_, m, colour, stats);
}

void BikeModel::pedal_positions(const BodyPose& pose, glm::vec3& left, glm::vec3& right) {
  const glm::mat4 frame = to_mat(pose.frame);
  const Layout l = layout(pose);
  const float a = float(pose.crank_angle_rad);
  const glm::vec3 arm(std::cos(a) * kCrankLength, 0, -std::sin(a) * kCrankLength);
  right =
      glm::vec3(frame * glm::vec4(l.bottom_bracket + arm + glm::vec3(0, -kPedalHalfWidth, 0), 1));
  left = glm::vec3(frame * glm::vec4(l.bottom_bracket - arm + glm::vec3(0, kPedalHalfWidth, 0), 1));
}

void BikeModel::foot_positions(const BodyPose& pose, glm::vec3& left, glm::vec3& right) {
  glm::vec3 pl, pr;
  pedal_positions(pose, pl, pr);
  const glm::mat4 frame = to_mat(pose.frame);
  const Layout l = layout(pose);
  const glm::vec3 fwd = glm::vec3(frame * glm::vec4(1, 0, 0, 0));
  for (int side = 0; side < 2; ++side) {
    const glm::vec3 hip =
        glm::vec3(frame * glm::vec4(l.hip + glm::vec3(0, side ? -0.1f : 0.1f, 0), 1));
    const glm::vec3 pedal = side ? pr : pl;
    const glm::vec3 knee = two_bone_joint(hip, pedal, kThigh, kShin, fwd);
    const glm::vec3 foot = knee + glm::normalize(pedal - knee) * kShin;
    (side ? right : left) = foot;
  }
}

void BikeModel::draw(Shader& shader, const BodyPose& pose, DrawStats& stats) const {
  if (pose.wheels.size() < 2) {  // the test sphere
    part(shader, *ball_, to_mat(pose.frame) * glm::scale(glm::mat4(1), glm::vec3(0.3f)),
         {0.8f, 0.3f, 0.1f, 1}, stats);
    return;
  }
  const glm::mat4 frame = to_mat(pose.frame);
  const Layout l = layout(pose);
  const auto world = [&](glm::vec3 p) { return glm::vec3(frame * glm::vec4(p, 1)); };
  const glm::vec4 paint =
      motocross_ ? glm::vec4(0.9f, 0.35f, 0.05f, 1) : glm::vec4(0.1f, 0.25f, 0.7f, 1);
  const glm::vec4 black(0.03f, 0.03f, 0.03f, 1), metal(0.6f, 0.6f, 0.62f, 1);
  const float tube_r = motocross_ ? 0.03f : 0.018f;

  // Steering: the fork and bars turn about the head tube.
  const glm::vec3 head_axis = glm::normalize(l.head_top - l.head_bottom);
  const glm::mat4 steer = glm::translate(glm::mat4(1), l.head_bottom) *
                          glm::rotate(glm::mat4(1), -float(pose.steer_rad), head_axis) *
                          glm::translate(glm::mat4(1), -l.head_bottom);
  const glm::vec3 front_hub = glm::vec3(steer * glm::vec4(l.front_hub, 1));

  // Wheels: tyre and spokes, turned by the spin angle; the front also by the steer.
  for (int w = 0; w < 2; ++w) {
    const WheelPose& wp = pose.wheels[std::size_t(w)];
    const float r = float(wp.radius_m);
    const glm::vec3 hub = w == 0 ? l.front_hub : l.rear_hub;
    glm::mat4 m = frame * (w == 0 ? steer : glm::mat4(1)) * glm::translate(glm::mat4(1), hub) *
                  glm::rotate(glm::mat4(1), float(wp.spin_angle_rad), glm::vec3(0, 1, 0));
    part(shader, *tyre_, m * glm::scale(glm::mat4(1), glm::vec3(r * 0.95f, r * 0.95f, r * 0.95f)),
         black, stats);
    for (int s = 0; s < (motocross_ ? 3 : 4); ++s) {
      const glm::mat4 spoke =
          m *
          glm::rotate(glm::mat4(1), glm::pi<float>() * float(s) / (motocross_ ? 3.f : 4.f),
                      glm::vec3(0, 1, 0)) *
          glm::scale(glm::mat4(1), glm::vec3(1.9f * r, 0.004f, 0.004f));
      part(shader, *tube_, spoke, metal, stats);
    }
  }
  // Frame: the diamond (or the motocross cradle), fork, bars, cranks.
  limb(shader, world(l.rear_hub), world(l.bottom_bracket), tube_r, paint, stats);
  limb(shader, world(l.rear_hub), world(l.seat), tube_r, paint, stats);
  limb(shader, world(l.bottom_bracket), world(l.seat), tube_r * 1.3f, paint, stats);
  limb(shader, world(l.seat), world(l.head_top), tube_r * 1.2f, paint, stats);
  limb(shader, world(l.bottom_bracket), world(l.head_bottom), tube_r * 1.4f, paint, stats);
  limb(shader, world(l.head_bottom), world(l.head_top), tube_r * 1.5f, paint, stats);
  limb(shader, world(glm::vec3(steer * glm::vec4(l.head_bottom, 1))), world(front_hub), tube_r,
       metal, stats);
  const glm::vec3 bar_l = glm::vec3(steer * glm::vec4(l.bars + glm::vec3(0, 0.3f, 0), 1));
  const glm::vec3 bar_r = glm::vec3(steer * glm::vec4(l.bars + glm::vec3(0, -0.3f, 0), 1));
  limb(shader, world(l.head_top), world(glm::vec3(steer * glm::vec4(l.bars, 1))), tube_r, metal,
       stats);
  limb(shader, world(bar_l), world(bar_r), tube_r * 0.9f, black, stats);
  if (motocross_) {  // engine block and tank
    const glm::vec3 engine = 0.5f * (l.bottom_bracket + l.head_bottom) + glm::vec3(0, 0, 0.05f);
    part(shader, *box_,
         frame * glm::translate(glm::mat4(1), engine) *
             glm::scale(glm::mat4(1), glm::vec3(0.4f, 0.28f, 0.35f)),
         metal, stats);
    part(shader, *box_,
         frame * glm::translate(glm::mat4(1), 0.5f * (l.seat + l.head_top)) *
             glm::scale(glm::mat4(1), glm::vec3(0.7f, 0.3f, 0.12f)),
         paint, stats);
  }
  glm::vec3 pedal_l, pedal_r;
  pedal_positions(pose, pedal_l, pedal_r);
  const glm::vec3 bb = world(l.bottom_bracket);
  limb(shader, bb, pedal_l, 0.012f, metal, stats);
  limb(shader, bb, pedal_r, 0.012f, metal, stats);

  // The rider: torso on the rider body, head, arms to the grips, legs to the pedals by IK.
  if (!pose.has_rider || rider_model_) return;
  const glm::mat4 rider = to_mat(pose.rider);
  const glm::vec4 jersey =
      motocross_ ? glm::vec4(0.1f, 0.1f, 0.12f, 1) : glm::vec4(0.85f, 0.1f, 0.1f, 1);
  const glm::vec4 skin(0.8f, 0.6f, 0.45f, 1), shorts(0.05f, 0.05f, 0.06f, 1);
  const glm::vec3 fwd = glm::vec3(frame * glm::vec4(1, 0, 0, 0));
  const glm::vec3 hip = pose.falling ? glm::vec3(rider * glm::vec4(0, 0, -0.3f, 1)) : world(l.hip);
  const glm::vec3 shoulder = glm::vec3(rider * glm::vec4(0.15f, 0, 0.25f, 1));
  limb(shader, hip, shoulder, 0.15f, jersey, stats);
  part(shader, *ball_,
       glm::translate(glm::mat4(1), shoulder + glm::vec3(rider * glm::vec4(0.08f, 0, 0.2f, 0))) *
           glm::scale(glm::mat4(1), glm::vec3(0.11f)),
       motocross_ ? glm::vec4(0.9f, 0.9f, 0.1f, 1) : skin, stats);
  const glm::vec3 up = glm::vec3(rider * glm::vec4(0, 0, 1, 0));
  for (int side = 0; side < 2; ++side) {
    const float s = side ? -1.f : 1.f;
    const glm::vec3 sh = shoulder + glm::vec3(rider * glm::vec4(0, s * 0.18f, 0, 0));
    const glm::vec3 grip = pose.falling
                               ? sh + glm::vec3(rider * glm::vec4(0.3f, s * 0.1f, -0.4f, 0))
                               : world(side ? bar_r : bar_l);
    const glm::vec3 elbow = two_bone_joint(sh, grip, 0.3f, 0.3f, -up);
    limb(shader, sh, elbow, 0.04f, jersey, stats);
    limb(shader, elbow, grip, 0.035f, skin, stats);
    const glm::vec3 h = hip + glm::vec3(frame * glm::vec4(0, s * 0.1f, 0, 0));
    const glm::vec3 pedal = side ? pedal_r : pedal_l;
    const glm::vec3 knee = two_bone_joint(h, pedal, kThigh, kShin, fwd);
    limb(shader, h, knee, 0.07f, shorts, stats);
    limb(shader, knee, knee + glm::normalize(pedal - knee) * kShin, 0.05f, skin, stats);
  }
}

}  // namespace singletrack::render

namespace singletrack::render {

namespace {
// The rotation taking unit vector a onto unit vector b (the shortest way).
glm::mat4 rotate_between(glm::vec3 a, glm::vec3 b) {
  const float c = glm::dot(a, b);
  if (c > 0.99999f) return glm::mat4(1);
  glm::vec3 axis = glm::cross(a, b);
  if (glm::length(axis) < 1e-6f)
    axis = std::fabs(a.x) < 0.9f ? glm::cross(a, glm::vec3(1, 0, 0))
                                 : glm::cross(a, glm::vec3(0, 1, 0));
  return glm::rotate(glm::mat4(1), std::acos(std::clamp(c, -1.0f, 1.0f)), glm::normalize(axis));
}
// How far the seated rider's torso leans forward from upright, towards the bars (rad).
constexpr float kTorsoLean = 0.75f;
// The torso's sway with pedalling: it rocks about the bike's long axis towards the pedal going
// down, once each crank turn, this far either side (rad; about 2 deg).
constexpr float kPedalSway = 0.035f;
}  // namespace

std::vector<glm::mat4> rider_bones(const RiderSkeleton& m, const BodyPose& pose) {
  std::vector<glm::mat4> out(m.bone_count(), glm::mat4(1));
  if (pose.wheels.size() < 2) return out;
  const glm::mat4 frame = to_mat(pose.frame), rider = to_mat(pose.rider);
  const Layout l = layout(pose);
  const auto world = [&](glm::vec3 p) { return glm::vec3(frame * glm::vec4(p, 1)); };
  const auto bind = [&](const char* n) {
    const int b = m.bone(n);
    return b >= 0 ? m.bind_position(b) : glm::vec3(0);
  };
  // The torso: a rigid chain turned by the rider body and leant forwards, its pelvis on the seat.
  const glm::vec3 pelvis_bind = bind("pelvis");
  const glm::vec3 seat = pose.falling ? glm::vec3(rider * glm::vec4(0, 0, -0.3f, 1)) : world(l.hip);
  const float sway = pose.falling ? 0.0f : kPedalSway * std::sin(float(pose.crank_angle_rad));
  glm::mat4 torso = glm::translate(glm::mat4(1), seat) * glm::mat4(glm::mat3(rider)) *
                    glm::rotate(glm::mat4(1), sway, glm::vec3(1, 0, 0)) *
                    glm::rotate(glm::mat4(1), kTorsoLean, glm::vec3(0, 1, 0)) *
                    glm::translate(glm::mat4(1), -pelvis_bind);
  for (const char* n : {"pelvis", "spine", "chest", "neck", "head"})
    if (const int b = m.bone(n); b >= 0)
      out[std::size_t(b)] = torso * glm::translate(glm::mat4(1), m.bind_position(b));
  // A limb of two bones from `root` (posed by the torso) to `target`, bending towards `bend`.
  const auto limb2 = [&](const char* upper, const char* lower, const char* end, glm::vec3 target,
                         glm::vec3 bend) {
    const int u = m.bone(upper), lo = m.bone(lower), e = m.bone(end);
    if (u < 0 || lo < 0 || e < 0) return;
    const glm::vec3 pu = bind(upper), pl = bind(lower), pe = bind(end);
    const float a = glm::distance(pu, pl), b = glm::distance(pl, pe);
    const glm::vec3 root = glm::vec3(torso * glm::vec4(pu, 1));
    const glm::vec3 joint = two_bone_joint(root, target, a, b, bend);
    const glm::vec3 tip = joint + glm::normalize(target - joint) * b;
    out[std::size_t(u)] = glm::translate(glm::mat4(1), root) *
                          rotate_between(glm::normalize(pl - pu), glm::normalize(joint - root));
    out[std::size_t(lo)] = glm::translate(glm::mat4(1), joint) *
                           rotate_between(glm::normalize(pe - pl), glm::normalize(tip - joint));
    out[std::size_t(e)] = glm::translate(glm::mat4(1), tip) * glm::mat4(glm::mat3(frame));
  };
  glm::vec3 pedal_l, pedal_r;
  BikeModel::pedal_positions(pose, pedal_l, pedal_r);
  const glm::vec3 fwd = glm::vec3(frame * glm::vec4(1, 0, 0, 0)),
                  up = glm::vec3(rider * glm::vec4(0, 0, 1, 0));
  limb2("thigh_l", "shin_l", "foot_l", pedal_l, fwd);
  limb2("thigh_r", "shin_r", "foot_r", pedal_r, fwd);
  const float steer = -float(pose.steer_rad);
  const glm::vec3 head_axis = glm::normalize(l.head_top - l.head_bottom);
  const glm::mat4 steer_m = glm::translate(glm::mat4(1), l.head_bottom) *
                            glm::rotate(glm::mat4(1), steer, head_axis) *
                            glm::translate(glm::mat4(1), -l.head_bottom);
  const glm::vec3 grip_l =
      world(glm::vec3(steer_m * glm::vec4(l.bars + glm::vec3(0, 0.22f, 0), 1)));
  const glm::vec3 grip_r =
      world(glm::vec3(steer_m * glm::vec4(l.bars + glm::vec3(0, -0.22f, 0), 1)));
  limb2("upper_arm_l", "forearm_l", "hand_l", grip_l, -up);
  limb2("upper_arm_r", "forearm_r", "hand_r", grip_r, -up);
  return out;
}

}  // namespace singletrack::render
