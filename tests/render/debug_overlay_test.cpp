// The debug overlay's torque arrows, without a window: the rider's steer torque at the front hub
// pointing the way he pushes the bars, the assist's roll and pitch torques only while it is on,
// every arrow as long as its torque says.
#include "ui/debug_overlay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/bike_rig.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"

namespace singletrack::render {
namespace {

const TorqueArrow* find(const std::vector<TorqueArrow>& arrows, TorqueArrow::Kind kind) {
  for (const TorqueArrow& a : arrows)
    if (a.kind == kind) return &a;
  return nullptr;
}

// A pose at a heading of 30 deg with the front hub ahead of the frame.
BodyPose turned_pose() {
  BodyPose p;
  const glm::quat q = glm::angleAxis(glm::radians(30.0f), glm::vec3(0, 0, 1));
  p.frame.position = {10, 20, 1};
  p.frame.qw = q.w, p.frame.qx = q.x, p.frame.qy = q.y, p.frame.qz = q.z;
  WheelPose front;
  front.hub = {10.9, 20.5, 0.35};
  p.wheels = {front, WheelPose{}};
  return p;
}

TEST(DebugOverlay, TheSteerTorqueArrowPointsTheWayTheBarsArePushed) {
  BodyPose p = turned_pose();
  const glm::vec3 right = glm::vec3(pose_matrix(p.frame) * glm::vec4(0, -1, 0, 0));
  for (const double torque : {12.0, -4.0}) {
    p.steer_torque_nm = torque;
    const auto arrows = torque_arrows(p);
    const TorqueArrow* steer = find(arrows, TorqueArrow::Kind::steer);
    ASSERT_NE(steer, nullptr);
    EXPECT_NEAR(glm::distance(steer->from, glm::vec3(10.9f, 20.5f, 0.35f)), 0, 1e-5);
    const glm::vec3 d = steer->to - steer->from;
    EXPECT_NEAR(glm::length(d), std::fabs(torque) * kSteerArrowMPerNm, 1e-5);
    EXPECT_NEAR(glm::dot(glm::normalize(d), right), torque > 0 ? 1.0 : -1.0, 1e-5);
    EXPECT_EQ(find(arrows, TorqueArrow::Kind::assist_roll), nullptr);  // the assist is off
    EXPECT_EQ(find(arrows, TorqueArrow::Kind::assist_pitch), nullptr);
  }
  p.steer_torque_nm = 0;
  EXPECT_TRUE(torque_arrows(p).empty());
}

TEST(DebugOverlay, TheAssistsTorquesShowOnlyWhileItIsOn) {
  BodyPose p = turned_pose();
  p.assist_roll_nm = 300;
  p.assist_pitch_nm = -150;
  const glm::mat4 frame = pose_matrix(p.frame);
  const auto arrows = torque_arrows(p);
  const TorqueArrow* roll = find(arrows, TorqueArrow::Kind::assist_roll);
  const TorqueArrow* pitch = find(arrows, TorqueArrow::Kind::assist_pitch);
  ASSERT_NE(roll, nullptr);
  ASSERT_NE(pitch, nullptr);
  // + roll pushes the bike's top to the right; - pitch pushes the nose down.
  EXPECT_NEAR(glm::dot(roll->to - roll->from, glm::vec3(frame * glm::vec4(0, -1, 0, 0))),
              300 * kAssistArrowMPerNm, 1e-5);
  EXPECT_NEAR(glm::dot(pitch->to - pitch->from, glm::vec3(frame * glm::vec4(0, 0, 1, 0))),
              -150 * kAssistArrowMPerNm, 1e-5);

  // From the simulation: the motocross (assist 1 in its file) leaning in gets the assist's arrow;
  // the bicycle (assist 0) never does, while its rider's torque is drawn.
  const auto pose_after = [](const char* vehicle) {
    Simulation sim(parse_scenario_text(
        "track = \"flat:size_m=400\"\nvehicle = \"" + std::string(vehicle) +
            "\"\nduration_s = 3.0\n[start]\nspeed_mps = 8.0\n[[input]]\nt = 0.0\nlean_deg = 15.0\n",
        "test"));
    for (int i = 0; i < 240; ++i) sim.step();
    return sim.body().pose();
  };
  const BodyPose moto = pose_after("motocross"), bike = pose_after("bicycle");
  EXPECT_NE(find(torque_arrows(moto), TorqueArrow::Kind::assist_roll), nullptr);
  EXPECT_EQ(find(torque_arrows(bike), TorqueArrow::Kind::assist_roll), nullptr);
  EXPECT_EQ(find(torque_arrows(bike), TorqueArrow::Kind::assist_pitch), nullptr);
  EXPECT_NE(bike.steer_torque_nm, 0.0);
  EXPECT_NE(find(torque_arrows(bike), TorqueArrow::Kind::steer), nullptr);
}

}  // namespace
}  // namespace singletrack::render
