// make_models: the rider (a skinned mesh on a named skeleton) and the two bikes (rigid parts as
// named nodes: frame, fork, front_wheel, rear_wheel, crank) as glTF, sized from
// content/generators/models.toml and the vehicle files (wheelbase, wheel radii).
//
//   make_models --config content/generators/models.toml --vehicles content/vehicles --out DIR
#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <numbers>

#include "gltf_writer.hpp"
#include "io/toml_reader.hpp"
#include "singletrack/error.hpp"
#include "singletrack/program.hpp"

namespace {

using namespace singletrack;
using namespace singletrack::tools;
using V3 = std::array<double, 3>;

V3 sub(V3 a, V3 b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double len(V3 a) {
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

// A capped cylinder from a to b of radius r onto p; each vertex's two joints and weights come
// from `weigh(t)` (t: 0 at a, 1 at b).
void cylinder(GltfPrimitive& p, V3 a, V3 b, double r, int sides,
              const std::function<void(double, std::uint16_t*, float*)>& weigh = nullptr) {
  const V3 d = sub(b, a);
  const double l = len(d);
  const V3 u = {d[0] / l, d[1] / l, d[2] / l};
  V3 x = std::fabs(u[2]) < 0.9 ? V3{0, 0, 1} : V3{1, 0, 0};
  V3 s1 = {u[1] * x[2] - u[2] * x[1], u[2] * x[0] - u[0] * x[2], u[0] * x[1] - u[1] * x[0]};
  const double n1 = len(s1);
  s1 = {s1[0] / n1, s1[1] / n1, s1[2] / n1};
  const V3 s2 = {u[1] * s1[2] - u[2] * s1[1], u[2] * s1[0] - u[0] * s1[2],
                 u[0] * s1[1] - u[1] * s1[0]};
  constexpr int kRings = 5;  // along the segment, so that the blend has vertices to act on
  const auto base = std::uint32_t(p.positions.size() / 3);
  for (int k = 0; k <= kRings; ++k) {
    const double t = double(k) / kRings;
    for (int i = 0; i < sides; ++i) {
      const double ang = 2 * std::numbers::pi * i / sides;
      const double c = std::cos(ang), s = std::sin(ang);
      for (int a3 = 0; a3 < 3; ++a3)
        p.positions.push_back(float(a[std::size_t(a3)] + d[std::size_t(a3)] * t +
                                    r * (c * s1[std::size_t(a3)] + s * s2[std::size_t(a3)])));
      p.uvs.insert(p.uvs.end(), {float(i) / float(sides), float(t)});
      if (weigh) {
        std::uint16_t j[4] = {0, 0, 0, 0};
        float w[4] = {0, 0, 0, 0};
        weigh(t, j, w);
        p.joints.insert(p.joints.end(), j, j + 4);
        p.weights.insert(p.weights.end(), w, w + 4);
      }
    }
  }
  for (int k = 0; k < kRings; ++k)
    for (int i = 0; i < sides; ++i) {
      const auto a0 = base + std::uint32_t(k * sides + i),
                 a1 = base + std::uint32_t(k * sides + (i + 1) % sides);
      const auto b0 = a0 + std::uint32_t(sides), b1 = a1 + std::uint32_t(sides);
      p.indices.insert(p.indices.end(), {a0, a1, b1, a0, b1, b0});
    }
  for (int i = 1; i + 1 < sides; ++i) {  // caps
    p.indices.insert(p.indices.end(), {base, base + std::uint32_t(i + 1), base + std::uint32_t(i)});
    const auto top = base + std::uint32_t(kRings * sides);
    p.indices.insert(p.indices.end(), {top, top + std::uint32_t(i), top + std::uint32_t(i + 1)});
  }
}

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

void write_bike(const std::string& name, const std::filesystem::path& vehicle_file, double tube_r,
                int spokes, const std::filesystem::path& out) {
  const toml::table v = io::parse_toml_file(vehicle_file);
  const io::TableReader vr(v, vehicle_file.string());
  const double wb = vr.required_table("steering").number("wheelbase_m", io::between(0.3, 5));
  const double rf = vr.required_table("front_wheel").number("radius_m", io::between(0.05, 2));
  const double rr = vr.required_table("rear_wheel").number("radius_m", io::between(0.05, 2));
  // Frame-local layout: rear hub at the origin's axle, x forward (the renderer places parts).
  const V3 rear_hub{0, 0, rr}, front_hub{wb, 0, rf};
  const V3 bb{0.42 * wb, 0, rr * 0.95}, seat{0.3 * wb, 0, rr * 2.45},
      head_top{0.86 * wb, 0, rr * 2.5};
  const V3 head_bottom{0.9 * wb, 0, rr * 2.05};
  GltfDocument doc;
  const int paint = doc.add_material({name + "_paint", {0.1f, 0.25f, 0.7f, 1}, 0.5f, 0.3f, {}});
  const int black = doc.add_material({name + "_tyre", {0.03f, 0.03f, 0.03f, 1}, 0.9f, 0, {}});
  const int metal = doc.add_material({name + "_metal", {0.6f, 0.6f, 0.62f, 1}, 0.4f, 0.8f, {}});
  GltfPrimitive frame;
  frame.material = paint;
  for (auto [a, b] : std::vector<std::pair<V3, V3>>{{rear_hub, bb},
                                                    {rear_hub, seat},
                                                    {bb, seat},
                                                    {seat, head_top},
                                                    {bb, head_bottom},
                                                    {head_bottom, head_top}})
    cylinder(frame, a, b, tube_r, 8);
  const int frame_node =
      doc.add_node({"frame", doc.add_mesh({"frame", {frame}}), {0, 0, 0}, 0, {1, 1, 1}, -1, -1});
  // The fork turns about the head tube: its node sits at the head tube's bottom.
  GltfPrimitive fork;
  fork.material = metal;
  cylinder(fork, {0, 0, 0}, sub(front_hub, head_bottom), tube_r * 0.9, 8);
  cylinder(fork, sub(head_top, head_bottom),
           sub(V3{head_top[0] - 0.05 * wb, 0, head_top[2] + 0.15}, head_bottom), tube_r, 8);
  cylinder(fork, sub(V3{head_top[0] - 0.05 * wb, 0.3, head_top[2] + 0.15}, head_bottom),
           sub(V3{head_top[0] - 0.05 * wb, -0.3, head_top[2] + 0.15}, head_bottom), tube_r, 8);
  const int fork_node = doc.add_node(
      {"fork", doc.add_mesh({"fork", {fork}}), head_bottom, 0, {1, 1, 1}, frame_node, -1});
  const auto wheel = [&](const char* n, double r) {
    GltfPrimitive tyre;
    tyre.material = black;
    const int ring = 36;
    for (int i = 0; i < ring; ++i) {
      const double a0 = 2 * std::numbers::pi * i / ring, a1 = 2 * std::numbers::pi * (i + 1) / ring;
      cylinder(tyre, {r * std::cos(a0), 0, r * std::sin(a0)},
               {r * std::cos(a1), 0, r * std::sin(a1)}, tube_r * 1.2, 6);
    }
    GltfPrimitive spoke;
    spoke.material = metal;
    for (int i = 0; i < spokes; ++i) {
      const double a = 2 * std::numbers::pi * i / spokes;
      cylinder(spoke, {0, 0, 0}, {r * std::cos(a), 0, r * std::sin(a)}, 0.002, 4);
    }
    return doc.add_mesh({n, {tyre, spoke}});
  };
  doc.add_node({"front_wheel",
                wheel("front_wheel", rf),
                sub(front_hub, head_bottom),
                0,
                {1, 1, 1},
                fork_node,
                -1});
  doc.add_node({"rear_wheel", wheel("rear_wheel", rr), rear_hub, 0, {1, 1, 1}, frame_node, -1});
  GltfPrimitive crank;
  crank.material = metal;
  cylinder(crank, {0, 0.11, 0}, {0.17, 0.11, 0}, 0.01, 6);
  cylinder(crank, {0, -0.11, 0}, {-0.17, -0.11, 0}, 0.01, 6);
  doc.add_node({"crank", doc.add_mesh({"crank", {crank}}), bb, 0, {1, 1, 1}, frame_node, -1});
  doc.write_glb(out / (name + ".glb"));
}

int run(int argc, char** argv) {
  CLI::App app{"Write the rider and bike models as glTF"};
  std::string config_path, vehicles, out;
  app.add_option("--config", config_path, "models configuration (TOML)")->required();
  app.add_option("--vehicles", vehicles, "folder of the vehicle files")->required();
  app.add_option("--out", out, "folder to write rider.glb, bicycle.glb, motocross.glb into")
      ->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  const toml::table doc = io::parse_toml_file(config_path);
  const io::TableReader root(doc, config_path);
  std::filesystem::create_directories(out);
  write_rider(root.required_table("rider"), out);
  const auto bike = root.required_table("bike");
  const double tube = bike.number("tube_radius_m", io::between(0.005, 0.2));
  const double mx_tube = bike.number("motocross_tube_radius_m", io::between(0.005, 0.2));
  const int spokes = int(bike.integer("spokes", 3, 64));
  bike.finish();
  root.finish();
  write_bike("bicycle", std::filesystem::path(vehicles) / "bicycle.toml", tube, spokes, out);
  write_bike("motocross", std::filesystem::path(vehicles) / "motocross.toml", mx_tube, 6, out);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return singletrack::run_program(run, argc, argv);
}
