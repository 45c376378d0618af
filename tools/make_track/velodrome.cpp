// The velodrome (seed 001 sec. 4.3.1): a measurement line of straights, Cornu spirals and
// circular arcs; a banked cross-section hinged at the inner edge (the inner edge stays at
// height 0, as in the seed's lofted model); the côte d'azur, the black, red and blue lines as
// bands of their own materials; aprons, a barrier on the outer edge, an embankment, grass.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "generator_config.hpp"
#include "generators.hpp"
#include "layout.hpp"
#include "mesh_builders.hpp"
#include "singletrack/angles.hpp"

namespace singletrack::tools {

namespace {

struct VelodromeSpec {
  double lap, radius, transition, bank_straight, bank_turn, width_straight, width_turn;
  double line_width, measurement, sprinter, stayer_fraction, stayer_min, cote;
  double apron, walkway, barrier_height, barrier_thickness, embankment, margin;
  double station_step;
  int checkpoints;
  double cell;
  std::uint32_t seed;
};

VelodromeSpec read_spec(const io::TableReader& c) {
  VelodromeSpec s{};
  s.seed = std::uint32_t(c.integer("seed", 0, 1 << 30));
  const auto plan = c.required_table("plan");
  s.lap = plan.number("lap_length_m", io::between(100, 2000));
  s.radius = plan.number("turn_radius_m", io::between(5, 200));
  s.transition = plan.number("transition_length_m", io::between(0.1, 500));
  s.bank_straight = plan.number("bank_straight_deg", io::between(0, 60)) * kRadPerDeg;
  s.bank_turn = plan.number("bank_turn_deg", io::between(0, 60)) * kRadPerDeg;
  s.width_straight = plan.number("width_straight_m", io::between(2, 30));
  s.width_turn = plan.number("width_turn_m", io::between(2, 30));
  plan.finish();
  const auto lines = c.required_table("lines");
  s.line_width = lines.number("line_width_m", io::between(0.01, 0.5));
  s.measurement = lines.number("measurement_offset_m", io::between(0.05, 5));
  s.sprinter = lines.number("sprinter_offset_m", io::between(0.1, 10));
  s.stayer_fraction = lines.number("stayer_fraction", io::between(0.05, 0.95));
  s.stayer_min = lines.number("stayer_min_m", io::between(0.1, 20));
  s.cote = lines.number("cote_dazur_width_m", io::between(0.05, 5));
  lines.finish();
  const auto sur = c.required_table("surroundings");
  s.apron = sur.number("inner_apron_m", io::between(0.5, 50));
  s.walkway = sur.number("walkway_m", io::between(0.2, 20));
  s.barrier_height = sur.number("barrier_height_m", io::between(0.1, 5));
  s.barrier_thickness = sur.number("barrier_thickness_m", io::between(0.02, 1));
  s.embankment = sur.number("embankment_slope", io::between(0.05, 2));
  s.margin = sur.number("margin_m", io::between(1, 500));
  sur.finish();
  const auto mesh = c.required_table("mesh");
  s.station_step = mesh.number("station_step_m", io::between(0.05, 5));
  mesh.finish();
  const LayoutSettings layout = read_layout_settings(c);
  s.checkpoints = layout.checkpoints;
  s.cell = layout.cell_m;
  c.finish();
  const double min_width = std::min(s.width_straight, s.width_turn);
  if (s.sprinter + s.line_width >= min_width || s.stayer_min >= min_width ||
      s.measurement >= s.sprinter)
    c.fail("lines", "the lines must lie in order inside the track's width");
  return s;
}

}  // namespace

void generate_velodrome(const io::TableReader& config, const std::filesystem::path& dir) {
  const VelodromeSpec v = read_spec(config);
  // Half a lap turns 180 deg: two spirals of L/(2R) each and the arc between.
  const double arc_angle = std::numbers::pi - v.transition / v.radius;
  const double straight = (v.lap - 4 * v.transition - 2 * v.radius * arc_angle) / 2;
  if (arc_angle <= 0)
    config.fail("plan.transition_length_m", "the spirals alone turn over 180 deg");
  if (straight <= 0) config.fail("plan.lap_length_m", "too short for the turns: no straights left");

  const double k = 1.0 / v.radius;
  const auto seg = [&](double length, double k0, double k1, double b0, double b1, double w0,
                       double w1) { return PlanSegment{length, k0, k1, b0, b1, w0, w1, 0.0}; };
  const double bs = v.bank_straight, bt = v.bank_turn, ws = v.width_straight, wt = v.width_turn;
  std::vector<PlanSegment> plan;
  for (int half = 0; half < 2; ++half) {
    plan.push_back(seg(straight, 0, 0, bs, bs, ws, ws));
    plan.push_back(seg(v.transition, 0, k, bs, bt, ws, wt));
    plan.push_back(seg(v.radius * arc_angle, k, k, bt, bt, wt, wt));
    plan.push_back(seg(v.transition, k, 0, bt, bs, wt, ws));
  }
  // Counter-clockwise (the inside on the rider's left), the home straight along +x below the
  // infield; then centred on the origin.
  Path line = integrate_plan(plan, 0, 0, 0, 0, v.station_step);
  line.closed = true;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const PathPoint& p : line.points)
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
  for (PathPoint& p : line.points) {
    p.x -= cx, p.y -= cy;
    p.z = v.measurement * std::tan(p.bank);  // the inner edge is at height 0
  }
  line.points.back().x = line.points.front().x;  // closed to rounding
  line.points.back().y = line.points.front().y;

  // The cross-section, by lateral offset from the measurement line (positive: inwards, left).
  const double inner = v.measurement;  // the track's inner edge
  const auto surface_height = [&](const PathPoint& p, double lat) {
    const double w = p.width, tb = std::tan(p.bank);
    const double outer = inner - w;
    if (lat >= inner) return 0.0;                 // côte d'azur and apron: flat
    if (lat >= outer) return (inner - lat) * tb;  // the banked track
    const double edge = w * tb;
    if (lat >= outer - v.walkway) return edge;  // walkway at the outer edge's height
    return std::max(0.0, edge - (outer - v.walkway - lat) * v.embankment);
  };
  const auto stayer = [&](double w) { return std::max(v.stayer_fraction * w, v.stayer_min); };
  const double hw = v.line_width / 2;

  GltfDocument doc;
  const auto material = [&](const char* name, std::array<float, 3> rgb,
                            std::vector<std::uint8_t> tex = {}) {
    return doc.add_material({name, {rgb[0], rgb[1], rgb[2], 1.0f}, 0.85f, 0.0f, std::move(tex)});
  };
  const int concrete =
      material("concrete_track", {1, 1, 1}, grain_texture(v.seed, 256, {182, 180, 174}, 0.12));
  const int cote = material("concrete_cote_dazur", {0.05f, 0.25f, 0.7f});
  const int black = material("concrete_line_black", {0.01f, 0.01f, 0.01f});
  const int red = material("concrete_line_red", {0.75f, 0.02f, 0.02f});
  const int blue = material("concrete_line_blue", {0.02f, 0.1f, 0.65f});
  const int apron =
      material("concrete_apron", {1, 1, 1}, grain_texture(v.seed + 1, 256, {150, 150, 146}, 0.1));
  const int grass =
      material("grass_field", {1, 1, 1}, grain_texture(v.seed + 2, 256, {70, 120, 45}, 0.25));
  const int barrier_mat = material("concrete_barrier", {0.85f, 0.85f, 0.82f});
  const int walkway = material("concrete_walkway", {0.6f, 0.6f, 0.58f});

  // The track: columns from the outside in (increasing lateral).
  const auto columns = [&](const PathPoint& p) {
    const double w = p.width, outer = inner - w;
    const double edge = w * std::tan(p.bank);
    const double foot = outer - v.walkway - edge / v.embankment;
    const double st = inner - stayer(w), sp = inner - v.sprinter;
    return std::vector<double>{foot,
                               outer - v.walkway,
                               outer,
                               st - hw,
                               st + hw,
                               sp - hw,
                               sp + hw,
                               -hw,
                               hw,
                               inner,
                               inner + v.cote,
                               inner + v.cote + v.apron};
  };
  const std::vector<int> bands = {grass,    walkway, concrete, blue, concrete, red,
                                  concrete, black,   concrete, cote, apron};
  GltfMesh track_mesh{"track", ribbon(line, columns, surface_height, bands, 4.0)};

  // Ground: the infield fanned from the centre to the apron's inner edge; outside, from the
  // embankment's foot to the rectangle that holds it all.
  // The edges run through the ribbon's own stations, so ground and track share their seams.
  const int n = int(line.points.size()) - 1;
  double bx = 0, by = 0;
  std::vector<std::array<double, 2>> in_edge, out_edge;
  for (int i = 0; i <= n; ++i) {
    const PathPoint& p = line.points[std::size_t(i)];
    const std::vector<double> cols = columns(p);
    const double nx = -std::sin(p.heading), ny = std::cos(p.heading);
    in_edge.push_back({p.x + nx * cols.back(), p.y + ny * cols.back()});
    out_edge.push_back({p.x + nx * cols.front(), p.y + ny * cols.front()});
    bx = std::max(bx, std::fabs(out_edge.back()[0]));
    by = std::max(by, std::fabs(out_edge.back()[1]));
  }
  bx += v.margin, by += v.margin;
  GltfPrimitive infield, outside;
  infield.material = outside.material = grass;
  const auto add = [](GltfPrimitive& p, double x, double y) {
    p.positions.insert(p.positions.end(), {float(x), float(y), 0.0f});
    p.uvs.insert(p.uvs.end(), {float(x / 4), float(y / 4)});
    return std::uint32_t(p.positions.size() / 3 - 1);
  };
  const std::uint32_t centre = add(infield, 0, 0);
  for (int i = 0; i < n; ++i) {
    const std::uint32_t a = add(infield, in_edge[std::size_t(i)][0], in_edge[std::size_t(i)][1]);
    const std::uint32_t b =
        add(infield, in_edge[std::size_t(i) + 1][0], in_edge[std::size_t(i) + 1][1]);
    infield.indices.insert(infield.indices.end(), {centre, a, b});
  }
  // The outer rectangle point on the ray from the centre through q, and which side it is on.
  const auto to_rectangle = [&](const std::array<double, 2>& q, int& side) {
    const double tx = bx / std::max(1e-9, std::fabs(q[0])),
                 ty = by / std::max(1e-9, std::fabs(q[1]));
    const double t = std::min(tx, ty);
    side = tx < ty ? (q[0] > 0 ? 0 : 2) : (q[1] > 0 ? 1 : 3);
    return std::array<double, 2>{q[0] * t, q[1] * t};
  };
  for (int i = 0; i < n; ++i) {
    int s0, s1;
    const auto& f0 = out_edge[std::size_t(i)];
    const auto& f1 = out_edge[std::size_t(i) + 1];
    const auto r0 = to_rectangle(f0, s0), r1 = to_rectangle(f1, s1);
    const std::uint32_t a = add(outside, f0[0], f0[1]), b = add(outside, r0[0], r0[1]);
    const std::uint32_t c = add(outside, r1[0], r1[1]), d = add(outside, f1[0], f1[1]);
    if (s0 != s1) {  // the ray swept past a corner of the rectangle: fill it
      const double corner_x = (s0 == 0 || s1 == 0) ? bx : -bx;
      const double corner_y = (s0 == 1 || s1 == 1) ? by : -by;
      const std::uint32_t e = add(outside, corner_x, corner_y);
      outside.indices.insert(outside.indices.end(), {a, b, e, a, e, c});
    } else {
      outside.indices.insert(outside.indices.end(), {a, b, c});
    }
    outside.indices.insert(outside.indices.end(), {a, c, d});
  }
  GltfMesh ground{"ground", {infield, outside}};

  // The barrier on the outer edge: a thin wall, an obstacle (Bullet and the probes see it).
  GltfPrimitive wall;
  wall.material = barrier_mat;
  for (const PathPoint& p : line.points) {
    const double outer = inner - p.width, base = p.width * std::tan(p.bank);
    const double nx = -std::sin(p.heading), ny = std::cos(p.heading);
    for (double lat : {outer, outer - v.barrier_thickness})
      for (double z : {base - 0.05, base + v.barrier_height})  // footed 5 cm into the walkway
        wall.positions.insert(wall.positions.end(),
                              {float(p.x + nx * lat), float(p.y + ny * lat), float(z)});
  }
  for (std::uint32_t i = 0; i + 1 < line.points.size(); ++i) {
    const std::uint32_t a = 4 * i,
                        b = a + 4;  // per station: inner-low, inner-high, outer-low, outer-high
    // Inner face (towards the track), top, outer face.
    wall.indices.insert(wall.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
    wall.indices.insert(wall.indices.end(), {a + 1, a + 3, b + 1, a + 3, b + 3, b + 1});
    wall.indices.insert(wall.indices.end(), {a + 3, a + 2, b + 3, a + 2, b + 2, b + 3});
  }
  GltfMesh barrier{"barrier", {wall}};

  doc.add_node({"track", doc.add_mesh(std::move(track_mesh)), {0, 0, 0}, 0, {1, 1, 1}});
  doc.add_node({"ground", doc.add_mesh(std::move(ground)), {0, 0, 0}, 0, {1, 1, 1}});
  doc.add_node({"obstacle_barrier", doc.add_mesh(std::move(barrier)), {0, 0, 0}, 0, {1, 1, 1}});
  std::filesystem::create_directories(dir);
  doc.write_glb(dir / "track.glb");

  Layout layout;
  layout.name = "velodrome";
  layout.centerline = &line;
  layout.start_s = straight / 2;  // the middle of the home straight
  for (int i = 0; i < v.checkpoints; ++i)
    layout.checkpoint_s.push_back(layout.start_s + v.lap * (i + 1) / v.checkpoints);
  layout.bake_cell_m = v.cell;
  write_layout(dir, layout);
}

}  // namespace singletrack::tools
