#include "rider_writer.hpp"

#include <algorithm>
#include <vector>

#include "gltf_writer.hpp"
#include "shapes.hpp"

namespace singletrack::tools {

void write_rider(const io::TableReader& r, const std::filesystem::path& out) {
  const auto m = [&](const char* k) { return r.number(k, io::between(0.01, 3)); };
  const double hip = m("hip_height_m"), knee = m("knee_height_m"), ankle = m("ankle_height_m");
  const double hw = m("hip_half_width_m"), waist = m("waist_height_m"), chest = m("chest_height_m");
  const double neck = m("neck_height_m"), head = m("head_height_m"),
               shoulder = m("shoulder_height_m");
  const double sw = m("shoulder_half_width_m"), elbow = m("elbow_height_m"),
               wrist = m("wrist_height_m");
  const double torso_r = m("torso_radius_m"), head_r = m("head_radius_m"),
               thigh_r = m("thigh_radius_m");
  const double shin_r = m("shin_radius_m"), arm_r = m("arm_radius_m");
  const double blend = r.number("blend_fraction", io::between(0, 0.5));
  r.finish();

  GltfDocument doc;
  // The skeleton: name, parent, world position (bind pose).
  struct Joint {
    const char* name;
    int parent;
    V3 at;
  };
  const std::vector<Joint> joints = {{"pelvis", -1, {0, 0, hip}},
                                     {"spine", 0, {0, 0, waist}},
                                     {"chest", 1, {0, 0, chest}},
                                     {"neck", 2, {0, 0, neck}},
                                     {"head", 3, {0, 0, head}},
                                     {"thigh_l", 0, {0, hw, hip}},
                                     {"shin_l", 5, {0, hw, knee}},
                                     {"foot_l", 6, {0, hw, ankle}},
                                     {"thigh_r", 0, {0, -hw, hip}},
                                     {"shin_r", 8, {0, -hw, knee}},
                                     {"foot_r", 9, {0, -hw, ankle}},
                                     {"upper_arm_l", 2, {0, sw, shoulder}},
                                     {"forearm_l", 11, {0, sw, elbow}},
                                     {"hand_l", 12, {0, sw, wrist}},
                                     {"upper_arm_r", 2, {0, -sw, shoulder}},
                                     {"forearm_r", 14, {0, -sw, elbow}},
                                     {"hand_r", 15, {0, -sw, wrist}}};
  const int root = doc.add_node({"rider", -1, {0, 0, 0}, 0, {1, 1, 1}, -1, -1});
  std::vector<int> node(joints.size());
  GltfSkin skin{"rider_skeleton", {}};
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const Joint& j = joints[i];
    const V3 parent_at = j.parent >= 0 ? joints[std::size_t(j.parent)].at : V3{0, 0, 0};
    node[i] = doc.add_node({j.name,
                            -1,
                            sub(j.at, parent_at),
                            0,
                            {1, 1, 1},
                            j.parent >= 0 ? node[std::size_t(j.parent)] : root,
                            -1});
    skin.joints.push_back(node[i]);
  }
  const int skin_id = doc.add_skin(skin);
  GltfPrimitive body;
  const int cloth = doc.add_material({"rider_jersey", {0.8f, 0.1f, 0.1f, 1}, 0.8f, 0, {}});
  body.material = cloth;
  // A segment from joint a to joint b: weight on a, blending into b over the last `blend`.
  const auto segment = [&](int a, int b, double r0, V3 from, V3 to) {
    cylinder(body, from, to, r0, 10, [&](double t, std::uint16_t* j, float* w) {
      const double u = blend > 0 ? std::clamp((t - (1 - blend)) / blend, 0.0, 1.0) : 0.0;
      const double wb = 0.5 * u;  // at the joint itself the two bones share it equally
      j[0] = std::uint16_t(a), j[1] = std::uint16_t(b);
      w[0] = float(1 - wb), w[1] = float(wb);
    });
  };
  const auto at = [&](int i) { return joints[std::size_t(i)].at; };
  segment(0, 1, torso_r, at(0), at(1));
  segment(1, 2, torso_r, at(1), at(2));
  segment(2, 3, torso_r * 0.5, at(2), at(3));
  segment(4, 4, head_r, at(4), {0, 0, head + 2 * head_r});
  for (int side : {0, 1}) {
    const int t = side ? 8 : 5, u = side ? 11 : 14;
    (void)u;
    segment(t, t + 1, thigh_r, at(t), at(t + 1));
    segment(t + 1, t + 2, shin_r, at(t + 1), at(t + 2));
    segment(t + 2, t + 2, shin_r, at(t + 2), sub(at(t + 2), V3{-0.2, 0, ankle * 0.5}));
    const int a = side ? 14 : 11;
    segment(a, a + 1, arm_r, at(a), at(a + 1));
    segment(a + 1, a + 2, arm_r * 0.9, at(a + 1), at(a + 2));
    segment(a + 2, a + 2, arm_r * 0.8, at(a + 2), sub(at(a + 2), V3{0, 0, 0.08}));
  }
  doc.add_node(
      {"rider_body", doc.add_mesh({"rider_body", {body}}), {0, 0, 0}, 0, {1, 1, 1}, root, skin_id});
  doc.write_glb(out / "rider.glb");
}

}  // namespace singletrack::tools
