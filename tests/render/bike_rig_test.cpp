// The bike and rider models posed from the simulation, without a display: the generated bikes
// load with every part; wheels sit on the simulation's hubs and spin, the fork turns about the
// steering axis, cranks turn with level pedals, the swingarm follows the rear hub; any glTF
// with the same node names poses the same way; the rider's feet stay on the pedals by IK, his
// hands on the grips, and his body sways slightly with pedalling.
#include "scene/bike_rig.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>
#include <numbers>

#include "scene/rider_model.hpp"
#include "scene/rider_pose.hpp"
#include "singletrack/content_paths.hpp"
#include "singletrack/error.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"
#include "test_support.hpp"

namespace singletrack::render {
namespace {

constexpr double kPi = std::numbers::pi;

BikeRig rig(const std::string& vehicle) {
  const auto file = find_bike_model(vehicle);
  if (!file) throw std::runtime_error("the build makes content/models/" + vehicle + ".glb");
  return BikeRig(*file);
}

// The body's pose after settling at rest on a flat square, turned to an arbitrary heading.
BodyPose settled(const std::string& vehicle) {
  Simulation sim(parse_scenario_text("track = \"flat:size_m=100\"\nvehicle = \"" + vehicle +
                                         "\"\nduration_s = 1.0\n[start]\nheading_deg = 35.0\n",
                                     "test"));
  for (int i = 0; i < 100; ++i) sim.step();
  return sim.body().pose();
}

glm::vec3 origin(const glm::mat4& m) {
  return glm::vec3(m[3]);
}
glm::vec3 axis(const glm::mat4& m, int i) {
  return glm::normalize(glm::vec3(m[i]));
}

TEST(BikeRig, BothBikesLoadWithEveryPart) {
  for (const char* v : {"bicycle", "motocross"}) {
    const BikeRig r = rig(v);
    for (const char* n : {"frame", "seat", "fork", "front_wheel", "rear_wheel", "grip_l", "grip_r"})
      EXPECT_GE(r.part(n), 0) << v << " " << n;
    EXPECT_FALSE(r.meshes().empty());
  }
  EXPECT_GE(rig("bicycle").part("crank"), 0);
  EXPECT_GE(rig("bicycle").part("pedal_l"), 0);
  EXPECT_GE(rig("motocross").part("footpeg_r"), 0);
  EXPECT_GE(rig("motocross").part("swingarm"), 0);
}

TEST(BikeRig, TheModelSitsOnTheFrameBodyWithItsWheelsOnTheHubs) {
  for (const char* v : {"bicycle", "motocross"}) {
    const BikeRig r = rig(v);
    const BodyPose pose = settled(v);
    const std::vector<glm::mat4> posed = r.pose(pose);
    for (int w = 0; w < 2; ++w) {
      const auto& hub = pose.wheels[std::size_t(w)].hub;
      const glm::vec3 at = origin(posed[std::size_t(r.part(w ? "rear_wheel" : "front_wheel"))]);
      EXPECT_NEAR(glm::distance(at, glm::vec3(hub.x, hub.y, hub.z)), 0, 1e-4) << v << w;
    }
    // The frame's own rear axle (the model's rest hub, one radius up) is where the simulation's
    // settled hub is: the model is placed by the frame body, not by the wheels.
    const glm::mat4 frame = posed[std::size_t(r.part("frame"))];
    const auto& rear = pose.wheels[1];
    const glm::vec3 model_rear_axle = glm::vec3(frame * glm::vec4(0, 0, rear.radius_m, 1));
    EXPECT_LT(glm::distance(model_rear_axle, glm::vec3(rear.hub.x, rear.hub.y, rear.hub.z)), 0.02)
        << v;
    // Upright on flat ground: the frame's up is the world's.
    EXPECT_GT(axis(frame, 2).z, 0.999f) << v;
  }
}

TEST(BikeRig, WheelsSpinWithTheirSpinAngle) {
  const BikeRig r = rig("bicycle");
  BodyPose pose = settled("bicycle");
  const int front = r.part("front_wheel");
  pose.wheels[0].spin_angle_rad = 0;
  const glm::vec3 top_before =
      glm::vec3(r.pose(pose)[std::size_t(front)] * glm::vec4(0, 0, 0.3f, 1));
  pose.wheels[0].spin_angle_rad = kPi / 2;  // a quarter turn rolling forwards
  const glm::mat4 after = r.pose(pose)[std::size_t(front)];
  const glm::vec3 top_after = glm::vec3(after * glm::vec4(0, 0, 0.3f, 1));
  const glm::mat4 frame = r.pose(pose)[std::size_t(r.part("frame"))];
  // The top of the wheel has gone forwards and down to the axle's height.
  EXPECT_NEAR(glm::dot(top_after - origin(after), axis(frame, 0)), 0.3, 1e-3);
  EXPECT_NEAR(glm::dot(top_after - origin(after), axis(frame, 2)), 0.0, 1e-3);
  EXPECT_GT(glm::distance(top_before, top_after), 0.4f);
}

TEST(BikeRig, TheForkTurnsAboutTheSteeringAxis) {
  for (const auto& [v, head_angle_deg] :
       std::vector<std::pair<std::string, double>>{{"bicycle", 74.0}, {"motocross", 63.0}}) {
    const BikeRig r = rig(v);
    BodyPose pose = settled(v);
    const int fork = r.part("fork");
    const glm::mat4 straight = r.pose(pose)[std::size_t(fork)];
    const glm::mat4 frame = r.pose(pose)[std::size_t(r.part("frame"))];
    // The fork's axis leans back from vertical by 90 deg - the vehicle file's head angle.
    const glm::vec3 steering_axis = axis(straight, 2);
    EXPECT_NEAR(std::asin(glm::dot(steering_axis, axis(frame, 2))) * 180 / kPi, head_angle_deg, 0.1)
        << v;
    EXPECT_LT(glm::dot(steering_axis, axis(frame, 0)), 0) << v;  // leaning back
    pose.steer_rad = 0.3;                                        // bars turned right
    const std::vector<glm::mat4> turned = r.pose(pose);
    EXPECT_NEAR(glm::dot(axis(turned[std::size_t(fork)], 2), steering_axis), 1, 1e-5) << v;
    EXPECT_NEAR(glm::distance(origin(turned[std::size_t(fork)]), origin(straight)), 0, 1e-5);
    // The front wheel's forward now points to the right (-y of the frame) ...
    const glm::vec3 wheel_forward = axis(turned[std::size_t(r.part("front_wheel"))], 0);
    EXPECT_LT(glm::dot(wheel_forward, axis(frame, 1)), -0.2f) << v;
    // ... and the left grip has come forwards, the right one back.
    const glm::mat4 before_l = r.pose(settled(v))[std::size_t(r.part("grip_l"))];
    EXPECT_GT(
        glm::dot(origin(turned[std::size_t(r.part("grip_l"))]) - origin(before_l), axis(frame, 0)),
        0.02f)
        << v;
  }
}

TEST(BikeRig, TheCranksTurnAndThePedalsStayLevel) {
  const BikeRig r = rig("bicycle");
  BodyPose pose = settled("bicycle");
  const int crank = r.part("crank"), pedal_r = r.part("pedal_r");
  std::vector<float> heights;
  for (int i = 0; i < 8; ++i) {
    pose.crank_angle_rad = 2 * kPi * i / 8;
    const std::vector<glm::mat4> p = r.pose(pose);
    const glm::vec3 arm = origin(p[std::size_t(pedal_r)]) - origin(p[std::size_t(crank)]);
    const glm::vec3 fwd = axis(p[std::size_t(r.part("frame"))], 0);
    // 170 mm cranks (content/generators/models.toml), the right one forward at angle 0.
    const glm::vec3 in_plane = arm - axis(p[std::size_t(r.part("frame"))], 1) *
                                         glm::dot(arm, axis(p[std::size_t(r.part("frame"))], 1));
    EXPECT_NEAR(glm::length(in_plane), 0.17, 1e-4);
    EXPECT_NEAR(glm::dot(in_plane, fwd), 0.17 * std::cos(pose.crank_angle_rad), 1e-4);
    EXPECT_NEAR(in_plane.z, -0.17 * std::sin(pose.crank_angle_rad), 1e-3);  // forward, then down
    EXPECT_NEAR(glm::dot(axis(p[std::size_t(pedal_r)], 0), fwd), 1, 1e-5);  // level
    heights.push_back(origin(p[std::size_t(pedal_r)]).z);
  }
  EXPECT_NEAR(*std::max_element(heights.begin(), heights.end()) -
                  *std::min_element(heights.begin(), heights.end()),
              0.34, 1e-3);
}

TEST(BikeRig, TheSwingarmFollowsTheRearHub) {
  const BikeRig r = rig("motocross");
  BodyPose pose = settled("motocross");
  for (double drop : {0.0, 0.08}) {  // the suspension compressed 8 cm: the hub moves up
    BodyPose p = pose;
    p.wheels[1].hub.z += drop;
    const std::vector<glm::mat4> posed = r.pose(p);
    const glm::mat4 arm = posed[std::size_t(r.part("swingarm"))];
    const glm::vec3 to_hub =
        glm::vec3(p.wheels[1].hub.x, p.wheels[1].hub.y, p.wheels[1].hub.z) - origin(arm);
    EXPECT_NEAR(glm::dot(axis(arm, 0), glm::normalize(to_hub)), 1, 1e-5) << drop;
  }
}

// An artist's model: any glTF with the node names, here one with no meshes at all and its own
// proportions, poses by the same rules.
TEST(BikeRig, AnyGltfWithTheNodeNamesIsABike) {
  test::TempDir dir;
  const auto file = dir.path() / "artist.gltf";
  // glTF is y up: a z-up point (x, y, z) is written (x, z, -y).
  test::write_file(file, R"({"asset": {"version": "2.0"}, "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [
      {"name": "frame", "children": [1, 2, 3, 4, 5, 6, 7]},
      {"name": "seat", "translation": [0.3, 0.9, 0]},
      {"name": "fork", "translation": [0.9, 0.6, 0], "children": [8, 9, 10]},
      {"name": "rear_wheel", "translation": [0, 0.33, 0]},
      {"name": "crank", "translation": [0.4, 0.3, 0], "children": [11, 12]},
      {"name": "lamp", "translation": [1.0, 0.8, 0]},
      {"name": "bottle", "translation": [0.5, 0.5, 0]},
      {"name": "rack", "translation": [-0.1, 0.7, 0]},
      {"name": "front_wheel", "translation": [0.1, -0.27, 0]},
      {"name": "grip_l", "translation": [-0.05, 0.2, -0.25]},
      {"name": "grip_r", "translation": [-0.05, 0.2, 0.25]},
      {"name": "pedal_l", "translation": [-0.18, 0, -0.1]},
      {"name": "pedal_r", "translation": [0.18, 0, 0.1]}]})");
  const BikeRig r(file);
  BodyPose pose = settled("bicycle");
  pose.crank_angle_rad = kPi / 2;  // the right pedal at the bottom
  const std::vector<glm::mat4> posed = r.pose(pose);
  const BikeRig::RiderTargets t = r.rider_targets(posed);
  const glm::mat4 frame = posed[std::size_t(r.part("frame"))];
  const glm::vec3 bb = origin(posed[std::size_t(r.part("crank"))]);
  EXPECT_NEAR(glm::dot(t.foot_r - bb, axis(frame, 2)), -0.18, 1e-4);      // its own 18 cm cranks
  EXPECT_NEAR(glm::dot(t.foot_r - bb, axis(frame, 1)), -0.1, 1e-4);       // on the right
  EXPECT_NEAR(glm::dot(t.grip_l - t.grip_r, axis(frame, 1)), 0.5, 1e-4);  // its 50 cm bars
  const auto& hub = pose.wheels[0].hub;
  EXPECT_NEAR(glm::distance(origin(posed[std::size_t(r.part("front_wheel"))]),
                            glm::vec3(hub.x, hub.y, hub.z)),
              0, 1e-4);
}

// An artist's model on the content search path is found before the generated one; a vehicle
// without a model of its own borrows the one its name suggests.
TEST(BikeRig, FindsTheArtistsModelFirst) {
  EXPECT_EQ(find_bike_model("enduro_motocross_250")->stem(), "motocross");
  EXPECT_EQ(find_bike_model("content/vehicles/tandem.toml")->stem(), "bicycle");
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "models");
  test::write_file(dir.path() / "models" / "bicycle.fbx", "artist");
  const char* before = std::getenv("SINGLETRACK_CONTENT_PATH");
  const std::string saved = before ? before : "";
  setenv("SINGLETRACK_CONTENT_PATH", dir.path().c_str(), 1);
  const auto found = find_bike_model("bicycle");
  if (before)
    setenv("SINGLETRACK_CONTENT_PATH", saved.c_str(), 1);
  else
    unsetenv("SINGLETRACK_CONTENT_PATH");
  ASSERT_TRUE(found);
  EXPECT_EQ(*found, dir.path() / "models" / "bicycle.fbx");
}

TEST(BikeRig, AModelWithoutTheNodesIsAClearError) {
  const auto rider = find_content("models/rider.glb");
  ASSERT_TRUE(rider);
  try {
    BikeRig r(*rider);
    ADD_FAILURE() << "the rider loaded as a bike";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("node frame"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rider.glb"), std::string::npos) << e.what();
  }
  EXPECT_THROW(BikeRig("/nonexistent/bike.glb"), InputError);
  test::TempDir dir;
  test::write_file(dir.path() / "broken.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [");
  EXPECT_THROW(BikeRig(dir.path() / "broken.gltf"), InputError);
}

// The rider on each bike over a full crank turn (and, on the motocross bike, at rest on the
// pegs): ankles on the pedals within 1 cm, hands on the grips, hips on the seat.
TEST(RiderIk, FeetStayOnThePedalsAndHandsOnTheGrips) {
  const auto file = find_content("models/rider.glb");
  ASSERT_TRUE(file) << "the build makes content/models/rider.glb";
  const RiderSkeleton skeleton(*file);
  for (const char* v : {"bicycle", "motocross"}) {
    const BikeRig r = rig(v);
    BodyPose pose = settled(v);
    double worst_foot = 0, worst_hand = 0, worst_seat = 0;
    for (int i = 0; i < 72; ++i) {
      pose.crank_angle_rad = 2 * kPi * i / 72;
      pose.steer_rad = 0.2 * std::sin(pose.crank_angle_rad);
      const BikeRig::RiderTargets t = r.rider_targets(r.pose(pose));
      const std::vector<glm::mat4> bones = rider_bones(skeleton, t, pose);
      const auto at = [&](const char* bone) {
        return origin(bones[std::size_t(skeleton.bone(bone))]);
      };
      worst_foot = std::max({worst_foot, double(glm::distance(at("foot_l"), t.foot_l)),
                             double(glm::distance(at("foot_r"), t.foot_r))});
      worst_hand = std::max({worst_hand, double(glm::distance(at("hand_l"), t.grip_l)),
                             double(glm::distance(at("hand_r"), t.grip_r))});
      // The hips on the seat, moved by the rider's weight shift on the mount.
      const glm::vec3 shift =
          glm::vec3(pose_matrix(pose.frame) *
                    glm::vec4(pose.rider_shift.x, pose.rider_shift.y, pose.rider_shift.z, 0));
      worst_seat = std::max(worst_seat, double(glm::distance(at("pelvis"), t.seat + shift)));
    }
    EXPECT_LT(worst_foot, 0.01) << v;
    EXPECT_LT(worst_hand, 0.01) << v;
    EXPECT_LT(worst_seat, 1e-4) << v;
  }
}

// The body sways slightly with pedalling: the head rocks sideways once a crank turn (a couple
// of centimetres either side), the hips stay on the saddle.
TEST(RiderIk, TheBodySwaysWithPedalling) {
  const auto file = find_content("models/rider.glb");
  ASSERT_TRUE(file);
  const RiderSkeleton skeleton(*file);
  const BikeRig r = rig("bicycle");
  BodyPose pose = settled("bicycle");
  const glm::vec3 side = axis(r.pose(pose)[std::size_t(r.part("frame"))], 1);
  const auto at = [&](double crank, const char* bone) {
    pose.crank_angle_rad = crank;
    const auto bones = rider_bones(skeleton, r.rider_targets(r.pose(pose)), pose);
    return glm::dot(origin(bones[std::size_t(skeleton.bone(bone))]), side);
  };
  const double sway = at(kPi / 2, "head") - at(3 * kPi / 2, "head");
  EXPECT_GT(std::fabs(sway), 0.02);                   // swaying ...
  EXPECT_LT(std::fabs(sway), 0.12);                   // ... slightly
  EXPECT_NEAR(at(0, "head"), at(kPi, "head"), 1e-4);  // level at the dead centres
  EXPECT_NEAR(at(kPi / 2, "pelvis"), at(3 * kPi / 2, "pelvis"), 1e-4);
}

// rider_lean moves his body on the mount (vehicle file rider.lean_shift_m): the figure's hips go
// with it, forward for +1 and back for -1, and his torso leans further over the bars forward.
TEST(RiderIk, HisHipsAndTorsoShowHisWeightShift) {
  const auto file = find_content("models/rider.glb");
  ASSERT_TRUE(file);
  const RiderSkeleton skeleton(*file);
  for (const char* v : {"bicycle", "motocross"}) {
    const BikeRig r = rig(v);
    const auto leant = [&](double rider_lean) {
      Simulation sim(
          parse_scenario_text("track = \"flat:size_m=100\"\nvehicle = \"" + std::string(v) +
                                  "\"\nduration_s = 3.0\n[[input]]\nt = 0.0\nrider_lean = " +
                                  std::to_string(rider_lean) + "\n",
                              "test"));
      for (int i = 0; i < 480; ++i) sim.step();
      return sim.body().pose();
    };
    const BodyPose middle = leant(0.0), forward = leant(1.0), back = leant(-1.0);
    // The physics: his body sits lean_shift_m (0.15 m on the bicycle, 0.25 m on the motocross)
    // forward or back of his rest, settled on the springs.
    const double shift = forward.rider_shift.x - middle.rider_shift.x;
    EXPECT_GT(shift, 0.1) << v;
    EXPECT_GT(middle.rider_shift.x - back.rider_shift.x, 0.1) << v;
    EXPECT_LT(std::fabs(middle.rider_shift.x), 0.02) << v;
    EXPECT_DOUBLE_EQ(forward.rider_lean, 1.0);
    // The figure: in the frame's axes, the hips move as his body does, the head further forward.
    const auto in_frame = [&](const BodyPose& pose, const char* bone) {
      const auto bones = rider_bones(skeleton, r.rider_targets(r.pose(pose)), pose);
      return glm::vec3(glm::inverse(pose_matrix(pose.frame)) *
                       glm::vec4(origin(bones[std::size_t(skeleton.bone(bone))]), 1));
    };
    const double hips_forward = in_frame(forward, "pelvis").x - in_frame(middle, "pelvis").x;
    EXPECT_NEAR(hips_forward, forward.rider_shift.x - middle.rider_shift.x, 0.01) << v;
    EXPECT_LT(in_frame(back, "pelvis").x, in_frame(middle, "pelvis").x - 0.5 * shift) << v;
    const auto head_over_hips = [&](const BodyPose& pose) {
      return in_frame(pose, "head").x - in_frame(pose, "pelvis").x;
    };
    EXPECT_GT(head_over_hips(forward), head_over_hips(middle) + 0.05) << v;
    EXPECT_LT(head_over_hips(back), head_over_hips(middle) - 0.05) << v;
  }
}

// Crouched (the drag's racing position) his head comes down towards the bars and forward; his
// hips stay on the seat and his hands on the grips.
TEST(RiderIk, CrouchedHisHeadComesDownAndForward) {
  const auto file = find_content("models/rider.glb");
  ASSERT_TRUE(file);
  const RiderSkeleton skeleton(*file);
  const BikeRig r = rig("bicycle");
  const auto ridden = [&](double crouch) {
    Simulation sim(parse_scenario_text(
        "track = \"flat:size_m=100\"\nvehicle = \"bicycle\"\nduration_s = 3.0\n[start]\n"
        "speed_mps = 6.0\n[[input]]\nt = 0.0\npower_w = 100.0\ncrouch = " +
            std::to_string(crouch) + "\n",
        "test"));
    for (int i = 0; i < 240; ++i) sim.step();
    return sim.body().pose();
  };
  const BodyPose up = ridden(0.0), down = ridden(1.0);
  EXPECT_DOUBLE_EQ(down.crouch, 1.0);
  const auto in_frame = [&](const BodyPose& pose, const char* bone) {
    const auto bones = rider_bones(skeleton, r.rider_targets(r.pose(pose)), pose);
    return glm::vec3(glm::inverse(pose_matrix(pose.frame)) *
                     glm::vec4(origin(bones[std::size_t(skeleton.bone(bone))]), 1));
  };
  const glm::vec3 head_up = in_frame(up, "head") - in_frame(up, "pelvis");
  const glm::vec3 head_down = in_frame(down, "head") - in_frame(down, "pelvis");
  EXPECT_LT(head_down.z, head_up.z - 0.1f) << "lower";
  EXPECT_GT(head_down.x, head_up.x + 0.05f) << "further forward";
  const auto hand_to_grip = [&](const BodyPose& pose) {
    const auto targets = r.rider_targets(r.pose(pose));
    const auto bones = rider_bones(skeleton, targets, pose);
    return glm::distance(origin(bones[std::size_t(skeleton.bone("hand_l"))]), targets.grip_l);
  };
  EXPECT_LT(hand_to_grip(down), 0.01f) << "hands still on the bars";
}

// The free front's bars on screen are the joint's: the fork model turns by the angle the
// simulation's steering joint has (telemetry steer_deg), not by the rider's wanted angle, while
// the bars swing by themselves after a kick.
TEST(BikeRig, TheForkTurnsWithTheJointsActualAngle) {
  Simulation sim(
      parse_scenario_text("track = \"flat:size_m=400\"\nvehicle = \"bicycle\"\nduration_s = 3.0\n"
                          "[start]\nspeed_mps = 6.0\nsteer_deg = 4.0\nroll_rate_dps = 10.0\n",
                          "test"));
  const BikeRig r = rig("bicycle");
  const int fork = r.part("fork"), frame = r.part("frame");
  const std::vector<std::string> columns = sim.columns();
  const auto column = [&](const char* name) {
    return std::size_t(std::find(columns.begin(), columns.end(), name) - columns.begin());
  };
  double largest_gap = 0;
  for (int i = 1; i <= 120; ++i) {
    sim.step();
    if (i % 12) continue;
    BodyPose pose = sim.body().pose();
    const TelemetryRow row = sim.peek_row();
    const double joint_deg = row.values[column("steer_deg")];
    largest_gap =
        std::max(largest_gap, std::fabs(joint_deg - row.values[column("rider_steer_target_deg")]));
    const std::vector<glm::mat4> turned = r.pose(pose);
    pose.steer_rad = 0;
    const std::vector<glm::mat4> straight = r.pose(pose);
    const glm::vec3 axis_up = axis(straight[std::size_t(fork)], 2);
    const glm::vec3 a = axis(straight[std::size_t(fork)], 0),
                    b = axis(turned[std::size_t(fork)], 0);
    // Steer + = right: clockwise seen from above the steering axis.
    const double drawn_deg =
        -std::atan2(glm::dot(glm::cross(a, b), axis_up), glm::dot(a, b)) * 180 / kPi;
    EXPECT_NEAR(drawn_deg, joint_deg, 1e-3) << "step " << i;
    EXPECT_NEAR(origin(turned[std::size_t(frame)]).x, origin(straight[std::size_t(frame)]).x, 1e-6);
  }
  EXPECT_GT(largest_gap, 0.2);  // the joint is not the wanted angle: the drawing shows which
}

TEST(RiderIk, TwoBoneJointKeepsBothLengths) {
  const glm::vec3 root(0, 0, 1), target(0.3f, 0.1f, 0.2f);
  const glm::vec3 knee = two_bone_joint(root, target, 0.45f, 0.45f, glm::vec3(1, 0, 0));
  EXPECT_NEAR(glm::distance(root, knee), 0.45, 1e-5);
  EXPECT_NEAR(glm::distance(knee, target), 0.45, 1e-5);
  EXPECT_GT(knee.x, 0.15f);  // bent forwards
}

}  // namespace
}  // namespace singletrack::render
