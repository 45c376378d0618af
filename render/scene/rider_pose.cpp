#include "scene/rider_pose.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/rider_model.hpp"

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

// How far the seated rider's torso leans forward from upright, towards the bars (rad), and how
// much further per unit of rider_lean (+1: his weight forward over the bars, -1: back): the
// figure shows the weight shift his body makes in the physics (vehicle file rider.lean_shift_m).
constexpr float kTorsoLean = 0.75f;
constexpr float kTorsoLeanPerRiderLean = 0.2f;
// Crouched (crouch 1: the drag's racing position, seed 001 table 2.4) the torso comes down this
// much further, to some 20 deg above the horizontal on the drops (rad); the arms bend to the
// grips by themselves.
constexpr float kTorsoLeanCrouched = 0.45f;
// The torso's sway with pedalling: it rocks about the bike's long axis towards the pedal going
// down, once each crank turn, this far either side (rad; about 2 deg).
constexpr float kPedalSway = 0.035f;
// A fallen rider's hips, below the rider body's centre (m), and his hands, reaching out.
constexpr float kFallenHipDrop = 0.3f;
// A fallen rider's hands reach out from his shoulders, his feet from his hips (in the rider
// body's axes, m; y mirrored for the right side): he is no longer on the bike.
const glm::vec3 kFallenReach(0.3f, 0.1f, -0.4f);
const glm::vec3 kFallenStride(0.3f, 0.05f, -0.75f);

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

std::vector<glm::mat4> rider_bones(const RiderSkeleton& m, const BikeRig::RiderTargets& bike,
                                   const BodyPose& pose) {
  std::vector<glm::mat4> out(m.bone_count(), glm::mat4(1));
  const glm::mat4 frame = pose_matrix(pose.frame), rider = pose_matrix(pose.rider);
  const auto bind = [&](const char* n) {
    const int b = m.bone(n);
    return b >= 0 ? m.bind_position(b) : glm::vec3(0);
  };
  // The torso: a rigid chain turned by the rider body and leant forwards, its pelvis on the
  // seat; after a fall it follows the rider body alone.
  const glm::vec3 pelvis_bind = bind("pelvis");
  // On the bike his hips move with his body on the mount's springs: the weight shift forward,
  // back and sideways, and down when the springs take a landing.
  const glm::vec3 shift(float(pose.rider_shift.x), float(pose.rider_shift.y),
                        float(pose.rider_shift.z));
  const glm::vec3 seat = pose.falling ? glm::vec3(rider * glm::vec4(0, 0, -kFallenHipDrop, 1))
                                      : bike.seat + glm::vec3(frame * glm::vec4(shift, 0));
  const float sway = pose.falling ? 0.0f : kPedalSway * std::sin(float(pose.crank_angle_rad));
  const float lean = kTorsoLean + (pose.falling ? 0.0f
                                                : kTorsoLeanPerRiderLean * float(pose.rider_lean) +
                                                      kTorsoLeanCrouched * float(pose.crouch));
  const glm::mat4 torso = glm::translate(glm::mat4(1), seat) * glm::mat4(glm::mat3(rider)) *
                          glm::rotate(glm::mat4(1), sway, glm::vec3(1, 0, 0)) *
                          glm::rotate(glm::mat4(1), lean, glm::vec3(0, 1, 0)) *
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
  const glm::vec3 fwd = glm::vec3(frame * glm::vec4(1, 0, 0, 0)),
                  up = glm::vec3(rider * glm::vec4(0, 0, 1, 0));
  // Feet on the pedals and hands on the grips; after a fall, reaching out from the body.
  const auto reach = [&](const char* root_bone, glm::vec3 on_bike, glm::vec3 off, float side) {
    if (!pose.falling) return on_bike;
    const glm::vec3 root = glm::vec3(torso * glm::vec4(bind(root_bone), 1));
    return root + glm::vec3(rider * glm::vec4(off * glm::vec3(1, side, 1), 0));
  };
  limb2("thigh_l", "shin_l", "foot_l", reach("thigh_l", bike.foot_l, kFallenStride, 1), fwd);
  limb2("thigh_r", "shin_r", "foot_r", reach("thigh_r", bike.foot_r, kFallenStride, -1), fwd);
  limb2("upper_arm_l", "forearm_l", "hand_l", reach("upper_arm_l", bike.grip_l, kFallenReach, 1),
        -up);
  limb2("upper_arm_r", "forearm_r", "hand_r", reach("upper_arm_r", bike.grip_r, kFallenReach, -1),
        -up);
  return out;
}

}  // namespace singletrack::render
