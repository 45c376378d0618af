#include "bike_writer.hpp"

#include <cmath>
#include <numbers>

#include "gltf_writer.hpp"
#include "shapes.hpp"
#include "singletrack/error.hpp"
#include "singletrack/vehicle.hpp"

namespace singletrack::tools {

namespace {

constexpr double kPi = std::numbers::pi;

// Model space is the vehicle file's body frame: x forward, y left, z up, the origin at the rear
// tyre's ground contact with the bike upright at rest (so the hubs sit at their radius).
V3 at2(const std::vector<double>& xz, double y = 0) {
  return {xz[0], y, xz[1]};
}

// Into a node's frame that sits at `origin` turned by Ry(pitch) (a point of model space).
V3 into(V3 p, V3 origin, double pitch) {
  const V3 d = sub(p, origin);
  const double c = std::cos(pitch), s = std::sin(pitch);
  return {c * d[0] - s * d[2], d[1], s * d[0] + c * d[2]};
}

GltfNode node(const std::string& name, int mesh, V3 translation, int parent, double pitch = 0) {
  GltfNode n;
  n.name = name;
  n.mesh = mesh;
  n.translation = translation;
  n.parent = parent;
  n.pitch_rad = pitch;
  return n;
}

struct Materials {
  int paint, tyre, metal, saddle;
};

// A wheel about its own hub (the node's origin): tyre, rim, spokes and hub shell.
int wheel_mesh(GltfDocument& doc, const std::string& name, double radius, double section,
               double rim_depth, int spokes, double spoke_r, const Materials& m) {
  GltfPrimitive tyre, metal;
  tyre.material = m.tyre;
  metal.material = m.metal;
  torus(tyre, {0, 0, 0}, radius - section / 2, section / 2, 48, 10);
  const double rim_r = radius - section;
  torus(metal, {0, 0, 0}, rim_r, 0.35 * section, 48, 6);
  const double hub_half = std::max(0.035, section / 2);
  cylinder(metal, {0, -hub_half, 0}, {0, hub_half, 0}, 0.025, 10);
  for (int i = 0; i < spokes; ++i) {
    // Spokes laced from alternate hub flanges to the rim.
    const double a = 2 * kPi * i / spokes;
    const double flange = (i % 2 ? 1 : -1) * 0.9 * hub_half;
    cylinder(metal, {0, flange, 0},
             {(rim_r - rim_depth) * std::cos(a), 0, (rim_r - rim_depth) * std::sin(a)}, spoke_r, 4);
  }
  return doc.add_mesh({name, {tyre, metal}});
}

}  // namespace

void write_bike(const std::string& name, const io::TableReader& model,
                const std::filesystem::path& vehicle_file, const std::filesystem::path& out) {
  // The geometry the simulation builds from the same file (the trail a fork offset gives).
  const SteeringGeometry g =
      steering_geometry(load_vehicle(vehicle_file.string(), vehicle_file.parent_path(),
                                     vehicle_file.string(), "vehicle", nullptr));
  const double wb = g.wheelbase_m, head_angle = g.head_angle_rad, trail = g.trail_m;
  const double rf = g.front_radius_m, rr = g.rear_radius_m;

  const auto colour = [&](const char* key) {
    const auto c = model.numbers(key, 3, io::between(0, 1));
    return std::array<float, 4>{float(c[0]), float(c[1]), float(c[2]), 1};
  };
  const auto length_m = [&](const char* key) { return model.number(key, io::between(0.0005, 3)); };
  const auto point_m = [&](const io::TableReader& t, const char* key) {
    return t.numbers(key, 2, io::between(-3, 3));
  };
  const double tube_r = length_m("tube_radius_m");
  const double section = length_m("tyre_section_m");
  const double rim_depth = length_m("rim_depth_m");
  const int spokes = int(model.integer("spokes", 0, 96));
  const double spoke_r = length_m("spoke_radius_m");
  const V3 seat = at2(point_m(model, "seat_m"));
  const double saddle_below = length_m("saddle_below_seat_m");
  const auto head_tube = model.numbers("head_tube_m", 2, io::between(0.05, 3));
  const auto stem = point_m(model, "stem_m");
  const double grip_half = length_m("grip_half_width_m");

  GltfDocument doc;
  Materials mat{};
  mat.paint = doc.add_material({name + "_paint", colour("paint"), 0.5f, 0.3f, {}});
  mat.tyre = doc.add_material({name + "_tyre", {0.03f, 0.03f, 0.03f, 1}, 0.9f, 0, {}});
  mat.metal = doc.add_material({name + "_metal", {0.6f, 0.6f, 0.62f, 1}, 0.4f, 0.8f, {}});
  mat.saddle = doc.add_material({name + "_saddle", {0.05f, 0.05f, 0.05f, 1}, 0.7f, 0, {}});

  // The steering axis (seed 001 sec. 2.1): it meets the ground `trail` ahead of the front
  // contact and leans back from vertical by 90 deg - head angle.
  const V3 axis_up{-std::cos(head_angle), 0, std::sin(head_angle)};
  const V3 axis_ground{wb + trail, 0, 0};
  const auto on_axis = [&](double z) { return add(axis_ground, scale(axis_up, z / axis_up[2])); };
  const V3 head_bottom = on_axis(head_tube[0]), head_top = on_axis(head_tube[1]);
  const V3 rear_hub{0, 0, rr}, front_hub{wb, 0, rf};
  const V3 saddle = sub(seat, V3{0, 0, saddle_below});

  // The frame: a diamond (bicycle) or a cradle with engine and tank (motocross), head tube,
  // saddle.
  GltfPrimitive frame, saddle_prim, engine_prim;
  frame.material = mat.paint;
  saddle_prim.material = mat.saddle;
  const auto pedals = model.table("pedals");
  const auto footpegs = model.table("footpegs");
  if (pedals.has_value() == footpegs.has_value())
    throw InputError(model.file(), model.key_path("pedals"),
                     "a bike has either [pedals] or [footpegs]");
  V3 low;  // where the down tube ends: the bottom bracket or the engine's front
  if (pedals) {
    low = at2(point_m(*pedals, "bottom_bracket_m"));
    const V3 seat_top = add(saddle, scale(sub(low, saddle), 0.12));  // seat post below the saddle
    for (int side : {-1, 1}) {  // chain and seat stays, either side of the wheel
      const V3 off{0, side * (section / 2 + 0.02), 0};
      cylinder(frame, add(rear_hub, off), add(low, scale(off, 0.3)), tube_r * 0.7, 8);
      cylinder(frame, add(rear_hub, off), add(seat_top, scale(off, 0.3)), tube_r * 0.6, 8);
    }
    cylinder(frame, low, seat_top, tube_r * 1.2, 10);  // seat tube
    cylinder(frame, seat_top, head_top, tube_r, 10);   // top tube
    cylinder(frame, low, head_bottom, tube_r * 1.3, 10);
    cylinder(frame, seat_top, saddle, tube_r * 0.7, 8);  // seat post
  } else {
    const io::TableReader engine = model.required_table("engine");
    const V3 centre = at2(point_m(engine, "centre_m"));
    const auto half = engine.numbers("half_size_m", 3, io::between(0.01, 1));
    engine.finish();
    engine_prim.material = mat.metal;
    box(engine_prim, centre, {half[0], half[1], half[2]});
    low = {centre[0] + half[0], 0, centre[2] - half[2]};
    for (int side : {-1, 1}) {  // twin cradle rails under the engine, up to the seat
      const V3 off{0, side * half[1], 0};
      cylinder(frame, add(head_bottom, scale(off, 0.3)), add(low, off), tube_r, 8);
      cylinder(frame, add(low, off), add(V3{centre[0] - half[0], 0, low[2]}, off), tube_r, 8);
      cylinder(frame, add(V3{centre[0] - half[0], 0, low[2]}, off), add(saddle, off), tube_r, 8);
    }
    cylinder(frame, head_top, saddle, tube_r * 1.1, 8);  // backbone
    // The tank over the backbone, the side panels under the seat.
    const V3 tank = scale(add(head_top, saddle), 0.5);
    box(frame, add(tank, V3{0.05, 0, -0.02}), {0.22, 0.15, 0.09});
  }
  cylinder(frame, head_bottom, head_top, tube_r * 1.5, 10);  // head tube
  box(saddle_prim, add(saddle, V3{0.05, 0, 0.02}), {0.14, pedals ? 0.07 : 0.13, 0.025});
  const int frame_node = doc.add_node(node(
      "frame",
      doc.add_mesh({"frame", engine_prim.indices.empty()
                                 ? std::vector<GltfPrimitive>{frame, saddle_prim}
                                 : std::vector<GltfPrimitive>{frame, saddle_prim, engine_prim}}),
      {0, 0, 0}, -1));
  doc.add_node(node("seat", -1, seat, frame_node));

  // The rear wheel: on a swingarm that pivots to follow the suspension (motocross), else on the
  // frame's stays.
  const int wheel_rear =
      wheel_mesh(doc, "rear_wheel", rr, section, rim_depth, spokes, spoke_r, mat);
  if (const auto arm = model.table("swingarm")) {
    const V3 pivot = at2(point_m(*arm, "pivot_m"));
    arm->finish();
    const V3 d = sub(rear_hub, pivot);
    const double pitch = std::atan2(-d[2], d[0]);  // its +x towards the hub
    GltfPrimitive arm_prim;
    arm_prim.material = mat.metal;
    for (int side : {-1, 1})
      cylinder(arm_prim, {0, side * (section / 2 + 0.03), 0},
               {length(d), side * (section / 2 + 0.03), 0}, tube_r, 8);
    const int arm_node = doc.add_node(
        node("swingarm", doc.add_mesh({"swingarm", {arm_prim}}), pivot, frame_node, pitch));
    doc.add_node(node("rear_wheel", wheel_rear, {length(d), 0, 0}, arm_node, -pitch));
  } else {
    doc.add_node(node("rear_wheel", wheel_rear, rear_hub, frame_node));
  }

  // The fork turns about its node's z axis, the steering axis: its node sits at the head tube's
  // bottom, tilted back by 90 deg - head angle. Legs to the hub, crown, steerer, stem and bars.
  const double fork_pitch = head_angle - kPi / 2;
  const auto fork_local = [&](V3 p) { return into(p, head_bottom, fork_pitch); };
  GltfPrimitive fork, bars;
  fork.material = mat.metal;
  bars.material = mat.tyre;
  const V3 bar_centre = add(head_top, V3{stem[0], 0, stem[1]});
  for (int side : {-1, 1}) {
    const V3 off{0, side * (section / 2 + 0.015), 0};
    cylinder(fork, fork_local(add(head_bottom, off)), fork_local(add(front_hub, off)),
             tube_r * (pedals ? 0.7 : 1.3), 8);
  }
  cylinder(fork, fork_local(head_bottom), fork_local(head_top), tube_r * 0.8, 8);  // steerer
  cylinder(fork, fork_local(head_top), fork_local(bar_centre), tube_r * 0.8, 8);   // stem
  cylinder(bars, fork_local(add(bar_centre, V3{0, grip_half + 0.05, 0})),
           fork_local(add(bar_centre, V3{0, -grip_half - 0.05, 0})), tube_r * 0.9, 8);
  const int fork_node = doc.add_node(
      node("fork", doc.add_mesh({"fork", {fork, bars}}), head_bottom, frame_node, fork_pitch));
  doc.add_node(node("front_wheel",
                    wheel_mesh(doc, "front_wheel", rf, section, rim_depth, spokes, spoke_r, mat),
                    fork_local(front_hub), fork_node, -fork_pitch));
  doc.add_node(node("grip_l", -1, fork_local(add(bar_centre, V3{0, grip_half, 0})), fork_node));
  doc.add_node(node("grip_r", -1, fork_local(add(bar_centre, V3{0, -grip_half, 0})), fork_node));

  // Where the feet go: pedals on cranks that turn (the right arm forward at crank angle 0), or
  // footpegs on the frame.
  if (pedals) {
    const V3 bb = at2(point_m(*pedals, "bottom_bracket_m"));
    const double crank = pedals->number("crank_length_m", io::between(0.05, 0.3));
    const double q = pedals->number("pedal_half_width_m", io::between(0.03, 0.3));
    pedals->finish();
    GltfPrimitive arms, pedal;
    arms.material = mat.metal;
    pedal.material = mat.tyre;
    cylinder(arms, {0, q - 0.02, 0}, {-crank, q - 0.02, 0}, 0.012, 6);
    cylinder(arms, {0, -q + 0.02, 0}, {crank, -q + 0.02, 0}, 0.012, 6);
    cylinder(arms, {0, q - 0.02, 0}, {0, -q + 0.02, 0}, 0.015, 8);  // axle
    GltfPrimitive ring;                                             // chainring
    ring.material = mat.metal;
    torus(ring, {0, -q + 0.045, 0}, 0.09, 0.004, 32, 4);
    const int crank_node =
        doc.add_node(node("crank", doc.add_mesh({"crank", {arms, ring}}), bb, frame_node));
    box(pedal, {0, 0, 0}, {0.045, 0.04, 0.012});
    const int pedal_mesh = doc.add_mesh({"pedal", {pedal}});
    doc.add_node(node("pedal_l", pedal_mesh, {-crank, q, 0}, crank_node));
    doc.add_node(node("pedal_r", pedal_mesh, {crank, -q, 0}, crank_node));
  } else {
    const V3 peg = at2(point_m(*footpegs, "position_m"));
    const double half = footpegs->number("half_width_m", io::between(0.05, 0.5));
    footpegs->finish();
    GltfPrimitive peg_prim;
    peg_prim.material = mat.metal;
    cylinder(peg_prim, {0, -0.05, 0}, {0, 0.05, 0}, 0.015, 8);
    const int peg_mesh = doc.add_mesh({"footpeg", {peg_prim}});
    doc.add_node(node("footpeg_l", peg_mesh, add(peg, V3{0, half, 0}), frame_node));
    doc.add_node(node("footpeg_r", peg_mesh, add(peg, V3{0, -half, 0}), frame_node));
  }
  model.finish();
  doc.write_glb(out / (name + ".glb"));
}

}  // namespace singletrack::tools
