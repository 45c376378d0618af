// The offroad track (seed 001 sec. 4.3.3): noise hills, a dirt loop following them with a
// motocross section built into its profile, trees and stones placed beside it as obstacle
// nodes (one tree mesh and one stone mesh, placed many times with their own transform).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "generator_config.hpp"
#include "generators.hpp"
#include "layout.hpp"
#include "mesh_builders.hpp"
#include "singletrack/angles.hpp"

namespace singletrack::tools {

namespace {

constexpr double kPi = std::numbers::pi;

double ease(double u) {  // smoothstep on [0, 1]
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

// A closed cylinder (or cone, top_radius 0) about z from z0 to z1, `sides` around.
void add_frustum(GltfPrimitive& p, double r0, double r1, double z0, double z1, int sides) {
  const auto base = std::uint32_t(p.positions.size() / 3);
  for (int i = 0; i < sides; ++i) {
    const double a = 2 * kPi * i / sides;
    p.positions.insert(p.positions.end(),
                       {float(r0 * std::cos(a)), float(r0 * std::sin(a)), float(z0)});
    p.positions.insert(p.positions.end(),
                       {float(r1 * std::cos(a)), float(r1 * std::sin(a)), float(z1)});
    p.uvs.insert(p.uvs.end(), {float(i) / float(sides), 0.f, float(i) / float(sides), 1.f});
  }
  const auto n = std::uint32_t(sides);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t a = base + 2 * i, b = base + 2 * ((i + 1) % n);
    p.indices.insert(p.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
  }
  // Caps: bottom (facing down) and top (facing up), fanned.
  for (std::uint32_t i = 1; i + 1 < n; ++i) {
    p.indices.insert(p.indices.end(), {base, base + 2 * (i + 1), base + 2 * i});
    if (r1 > 0)
      p.indices.insert(p.indices.end(), {base + 1, base + 2 * i + 1, base + 2 * (i + 1) + 1});
  }
}

// A lumpy stone: an octahedron subdivided twice onto the unit sphere, each vertex pushed in or
// out by noise; radius ~1 m (placed with a scale), flattened a little.
GltfPrimitive stone_mesh(std::uint32_t seed) {
  std::vector<std::array<double, 3>> v = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                          {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  std::vector<std::array<std::uint32_t, 3>> f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                                 {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int level = 0; level < 2; ++level) {
    std::vector<std::array<std::uint32_t, 3>> next;
    for (const auto& t : f) {
      std::uint32_t m[3];
      for (int e = 0; e < 3; ++e) {
        const auto& a = v[t[std::size_t(e)]];
        const auto& b = v[t[std::size_t((e + 1) % 3)]];
        std::array<double, 3> c = {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
        const double len = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
        for (double& x : c) x /= len;
        // Shared edges give the same midpoint: look it up.
        std::uint32_t found = std::uint32_t(v.size());
        for (std::uint32_t k = 6; k < v.size(); ++k)
          if (std::fabs(v[k][0] - c[0]) + std::fabs(v[k][1] - c[1]) + std::fabs(v[k][2] - c[2]) <
              1e-12)
            found = k;
        if (found == v.size()) v.push_back(c);
        m[e] = found;
      }
      next.push_back({t[0], m[0], m[2]});
      next.push_back({m[0], t[1], m[1]});
      next.push_back({m[2], m[1], t[2]});
      next.push_back({m[0], m[1], m[2]});
    }
    f = next;
  }
  GltfPrimitive p;
  for (const auto& q : v) {
    const double bump = 1.0 + 0.18 * value_noise(seed, 3 * q[0] + 7, 3 * q[1] + 3 * q[2]);
    p.positions.insert(p.positions.end(),
                       {float(q[0] * bump), float(q[1] * bump), float(0.7 * q[2] * bump)});
    p.uvs.insert(p.uvs.end(), {float(q[0] * 0.5 + 0.5), float(q[1] * 0.5 + 0.5)});
  }
  for (const auto& t : f) p.indices.insert(p.indices.end(), {t[0], t[1], t[2]});
  return p;
}

// Uniform [0, 1) from the engine's raw bits: the same numbers on every standard library.
double uniform(std::mt19937& rng) {
  return rng() / 4294967296.0;
}

}  // namespace

void generate_offroad(const io::TableReader& config, const std::filesystem::path& dir) {
  const auto seed = std::uint32_t(config.integer("seed", 0, 1 << 30));
  const auto terrain = config.required_table("terrain");
  const double size = terrain.number("size_m", io::between(20, 4000));
  const double grid_step = terrain.number("grid_step_m", io::between(0.1, 20));
  const double hill_amp = terrain.number("hill_amplitude_m", io::between(0, 500));
  const double hill_len = terrain.number("hill_wavelength_m", io::between(1, 10000));
  const int octaves = int(terrain.integer("hill_octaves", 1, 8));
  terrain.finish();
  const auto pc = config.required_table("path");
  const CorridorSettings cs = read_corridor(pc);
  const double width = cs.width_m, step = cs.station_step_m, smoothing = cs.smoothing_m;
  const Corridor corridor = cs.corridor;
  std::vector<std::array<double, 2>> control;
  {
    const toml::array* arr = pc.raw()["points"].as_array();
    if (!arr || arr->size() < 4) pc.fail("points", "give at least four [x, y] points");
    for (std::size_t i = 0; i < arr->size(); ++i) {
      const toml::array* xy = (*arr)[i].as_array();
      const auto num = [&](std::size_t k) {
        const auto* n = xy && xy->size() == 2 ? (*xy)[k].as_floating_point() : nullptr;
        if (!n || !std::isfinite(n->get()) || std::fabs(n->get()) > size / 2)
          pc.fail("points", "point " + std::to_string(i) + " must be [x, y] inside the terrain");
        return n->get();
      };
      control.push_back({num(0), num(1)});
    }
    pc.accept("points");
  }
  pc.finish();

  const auto natural = [&](double x, double y) {
    return hill_amp * fractal_noise(seed, x / hill_len + 100, y / hill_len + 100, octaves, 0.5);
  };
  Path line = loop_through(control, step);
  // The profile: the hills under the path, averaged so the path does not copy every bump.
  std::vector<double> z;
  for (const PathPoint& p : line.points) z.push_back(natural(p.x, p.y));
  z = smooth_along(line, z, smoothing);
  std::vector<double> bank(line.points.size(), 0.0);
  const double span = line.length();
  for (const auto& f : config.array_of_tables("feature")) {
    const std::string kind = f.string("kind");
    const auto add = [&](double s0, const std::function<double(double)>& rise) {
      for (std::size_t i = 0; i < line.points.size(); ++i) z[i] += rise(line.points[i].s - s0);
    };
    if (kind == "table") {
      const double s0 = f.number("s_m", io::between(0, span)),
                   up = f.number("up_m", io::between(0.5, 100));
      const double top = f.number("top_m", io::between(0, 100)),
                   down = f.number("down_m", io::between(0.5, 100));
      const double h = f.number("height_m", io::between(0.05, 20));
      add(s0, [=](double u) {
        if (u < 0 || u > up + top + down) return 0.0;
        if (u < up) return h * ease(u / up);
        if (u < up + top) return h;
        return h * (1 - ease((u - up - top) / down));
      });
    } else if (kind == "whoops") {
      const double s0 = f.number("s_m", io::between(0, span));
      const int count = int(f.integer("count", 1, 100));
      const double spacing = f.number("spacing_m", io::between(0.5, 50));
      const double h = f.number("height_m", io::between(0.05, 5));
      add(s0, [=](double u) {
        if (u < 0 || u > count * spacing) return 0.0;
        return h * 0.5 * (1 - std::cos(2 * kPi * u / spacing));  // rounded bumps, troughs at 0
      });
    } else if (kind == "double") {
      const double s0 = f.number("s_m", io::between(0, span)),
                   up = f.number("up_m", io::between(0.5, 100));
      const double gap = f.number("gap_m", io::between(0.5, 100)),
                   land = f.number("landing_m", io::between(0.5, 100));
      const double h = f.number("height_m", io::between(0.05, 20));
      add(s0, [=](double u) {
        if (u < 0 || u > up + gap + land) return 0.0;
        if (u < up) return h * u / up;                      // straight take-off ramp
        if (u < up + 0.6) return h * (1 - (u - up) / 0.6);  // its steep back face
        if (u < up + gap - 1.0) return 0.0;                 // the gap
        if (u < up + gap) return h * (u - up - gap + 1.0);  // the landing's front
        return h * (1 - ease((u - up - gap) / land));       // the landing slope
      });
    } else if (kind == "berm") {
      const double from = f.number("search_from_m", io::between(0, span));
      const double to = f.number("search_to_m", io::between(from, span));
      const double len = f.number("length_m", io::between(1, 500));
      const double b = f.number("bank_deg", io::between(0, 60)) * kRadPerDeg;
      std::size_t apex = 0;
      for (std::size_t i = 0; i < line.points.size(); ++i)
        if (line.points[i].s >= from && line.points[i].s <= to &&
            std::fabs(line.points[i].curvature) > std::fabs(line.points[apex].curvature))
          apex = i;
      const double sa = line.points[apex].s;
      const double sign = line.points[apex].curvature > 0 ? 1 : -1;  // into the turn
      for (std::size_t i = 0; i < line.points.size(); ++i) {
        const double u = std::fabs(line.points[i].s - sa);
        if (u < len / 2) bank[i] += sign * b * ease((len / 2 - u) / 8.0);  // eased in and out
      }
    } else {
      f.fail("kind", "unknown feature '" + kind + "' (known: table, whoops, double, berm)");
    }
    f.finish();
  }
  for (std::size_t i = 0; i < line.points.size(); ++i) {
    line.points[i].z = z[i];
    line.points[i].bank = bank[i];
    line.points[i].width = width;
  }
  line.points.back().z = line.points.front().z;

  const PathIndex index(line, 8.0);
  const double half = width / 2;
  const auto ground = [&](double x, double y) {
    return corridor_height(index, corridor, half, natural, x, y);
  };

  const auto trees = config.required_table("trees");
  const int tree_count = int(trees.integer("count", 0, 10000));
  const double trunk_r = trees.number("trunk_radius_m", io::between(0.02, 5));
  const double trunk_h = trees.number("trunk_height_m", io::between(0.2, 50));
  const double crown_r = trees.number("crown_radius_m", io::between(0.1, 20));
  const double crown_h = trees.number("crown_height_m", io::between(0.1, 50));
  const double scale_min = trees.number("scale_min", io::between(0.1, 10));
  const double scale_max = trees.number("scale_max", io::between(scale_min, 10));
  const double tree_clear = trees.number("clearance_m", io::between(0, 100));
  const double tree_sink = trees.number("sink_m", io::between(0, 5));
  trees.finish();
  const auto stones = config.required_table("stones");
  const int stone_count = int(stones.integer("count", 0, 10000));
  const double stone_rmin = stones.number("radius_min_m", io::between(0.05, 10));
  const double stone_rmax = stones.number("radius_max_m", io::between(stone_rmin, 10));
  const double stone_clear = stones.number("clearance_m", io::between(0, 100));
  const double stone_sink = stones.number("sink_fraction", io::between(0, 0.9));
  stones.finish();
  const LayoutSettings layout_settings = read_layout_settings(config);
  const int checkpoints = layout_settings.checkpoints;
  const double cell = layout_settings.cell_m;
  config.finish();

  GltfDocument doc;
  const int dirt = doc.add_material(
      {"dirt_path", {1, 1, 1, 1}, 0.95f, 0, grain_texture(seed, 256, {125, 90, 58}, 0.3)});
  const int grass = doc.add_material(
      {"grass_hills", {1, 1, 1, 1}, 0.95f, 0, grain_texture(seed + 1, 256, {78, 130, 52}, 0.3)});
  const int bark = doc.add_material({"wood_bark", {0.32f, 0.2f, 0.1f, 1}, 0.95f, 0, {}});
  const int leaves = doc.add_material({"leaves_crown", {0.1f, 0.32f, 0.08f, 1}, 0.95f, 0, {}});
  const int stone = doc.add_material(
      {"stone_grey", {1, 1, 1, 1}, 0.9f, 0, grain_texture(seed + 2, 128, {128, 124, 118}, 0.35)});
  const auto pick = [&](double x, double y, double) {
    return index.nearest(x, y, half + corridor.shoulder).found ? dirt : grass;
  };
  const double h = size / 2;
  GltfMesh terrain_mesh{"terrain", grid_terrain(-h, -h, h, h, grid_step, ground, pick, 2, 4.0)};
  const auto columns = [&](const PathPoint&) { return std::vector<double>{-half, 0.0, half}; };
  GltfMesh path_mesh{"path", ribbon(line, columns, cross_section_height, {dirt, dirt}, 3.0)};
  doc.add_node({"path", doc.add_mesh(std::move(path_mesh)), {0, 0, 0}, 0, {1, 1, 1}});
  doc.add_node({"terrain", doc.add_mesh(std::move(terrain_mesh)), {0, 0, 0}, 0, {1, 1, 1}});

  // One tree (trunk from z = 0 up, crown on top) and one stone, placed many times.
  GltfPrimitive trunk, crown;
  trunk.material = bark;
  crown.material = leaves;
  add_frustum(trunk, trunk_r, trunk_r * 0.8, 0, trunk_h, 8);
  add_frustum(crown, crown_r, 0.0, trunk_h * 0.8, trunk_h * 0.8 + crown_h, 10);
  const int tree_mesh = doc.add_mesh({"tree", {trunk, crown}});
  GltfPrimitive rock = stone_mesh(seed);
  rock.material = stone;
  const int stone_mesh_id = doc.add_mesh({"stone", {rock}});

  std::mt19937 rng(seed);
  std::vector<std::array<double, 3>> placed;  // x, y, keep-out radius
  const auto place = [&](double radius, double clearance, int tries, double& x, double& y) {
    for (int t = 0; t < tries; ++t) {
      x = (uniform(rng) * 2 - 1) * (h - radius - 2);
      y = (uniform(rng) * 2 - 1) * (h - radius - 2);
      if (index.nearest(x, y, half + clearance + radius).found) continue;
      bool clear = true;
      for (const auto& o : placed) clear &= std::hypot(o[0] - x, o[1] - y) > o[2] + radius + 1.0;
      if (!clear) continue;
      placed.push_back({x, y, radius});
      return true;
    }
    return false;
  };
  // The lowest ground under a footprint of radius r (centre and two rings of points).
  const auto lowest_ground = [&](double x, double y, double r) {
    double lo = ground(x, y);
    for (double ring : {0.5, 1.0})
      for (int k = 0; k < 12; ++k)
        lo = std::min(
            lo, ground(x + ring * r * std::cos(k * kPi / 6), y + ring * r * std::sin(k * kPi / 6)));
    return lo;
  };
  for (int i = 0; i < tree_count; ++i) {
    const double scale = scale_min + (scale_max - scale_min) * uniform(rng);
    const double yaw = uniform(rng) * 2 * kPi;
    double x, y;
    if (!place(crown_r * scale, tree_clear, 200, x, y))
      throw std::runtime_error("offroad: no room for tree " + std::to_string(i + 1));
    const double base = lowest_ground(x, y, trunk_r * scale) - tree_sink;
    doc.add_node({"obstacle_tree_" + std::to_string(i + 1),
                  tree_mesh,
                  {x, y, base},
                  yaw,
                  {scale, scale, scale}});
  }
  for (int i = 0; i < stone_count; ++i) {
    const double r = stone_rmin + (stone_rmax - stone_rmin) * uniform(rng);
    const double stretch = 0.8 + 0.4 * uniform(rng);
    const double yaw = uniform(rng) * 2 * kPi;
    double x, y;
    if (!place(r * std::max(1.0, stretch), stone_clear, 200, x, y))
      throw std::runtime_error("offroad: no room for stone " + std::to_string(i + 1));
    // The stone spans z in [-0.7 r, 0.7 r] (flattened sphere): sink a fraction of its height
    // below the lowest ground under it.
    const double base =
        lowest_ground(x, y, r * std::max(1.0, stretch)) + 0.7 * r - stone_sink * 1.4 * r;
    doc.add_node({"obstacle_stone_" + std::to_string(i + 1),
                  stone_mesh_id,
                  {x, y, base},
                  yaw,
                  {r * stretch, r / stretch, r}});
  }
  std::filesystem::create_directories(dir);
  doc.write_glb(dir / "track.glb");

  Layout layout;
  layout.name = "offroad";
  layout.centerline = &line;
  layout.start_s = 10.0;
  for (int i = 1; i <= checkpoints; ++i)
    layout.checkpoint_s.push_back(layout.start_s + span * i / checkpoints);
  layout.bake_cell_m = cell;
  write_layout(dir, layout);
}

}  // namespace singletrack::tools
