// The mountain road (seed 001 sec. 4.3.2). The plan (straights and arcs with grade and bank)
// is integrated into the road's line; the mountainside is shaped from the road's own heights
// (a fitted plane plus Shepard-weighted residuals, plus noise), then cut and filled around the
// road by the corridor rule, so the road neither floats nor sinks -- the seed's author aligned
// terrain vertices to the road by hand and still saw it.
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

// Least-squares plane z = a + b x + c y through points.
std::array<double, 3> fit_plane(const Path& path) {
  double s[3][4] = {};
  for (const PathPoint& p : path.points) {
    const double r[3] = {1, p.x, p.y};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) s[i][j] += r[i] * r[j];
      s[i][3] += r[i] * p.z;
    }
  }
  for (int i = 0; i < 3; ++i) {  // Gauss-Jordan on the 3 x 3 normal equations
    int pivot = i;
    for (int k = i + 1; k < 3; ++k)
      if (std::fabs(s[k][i]) > std::fabs(s[pivot][i])) pivot = k;
    std::swap(s[i], s[pivot]);
    for (int k = 0; k < 3; ++k) {
      if (k == i) continue;
      const double f = s[k][i] / s[i][i];
      for (int j = i; j < 4; ++j) s[k][j] -= f * s[i][j];
    }
  }
  return {s[0][3] / s[0][0], s[1][3] / s[1][1], s[2][3] / s[2][2]};
}

}  // namespace

void generate_mountain_road(const io::TableReader& config, const std::filesystem::path& dir) {
  const auto seed = std::uint32_t(config.integer("seed", 0, 1 << 30));
  const auto road = config.required_table("road");
  const CorridorSettings cs = read_corridor(road);
  road.finish();
  const double width = cs.width_m, step = cs.station_step_m, smoothing = cs.smoothing_m;
  const Corridor corridor = cs.corridor;

  std::vector<PlanSegment> plan;
  for (const auto& seg : config.array_of_tables("segment")) {
    PlanSegment p;
    const std::string kind = seg.string("kind");
    p.grade = seg.number("grade_pct", io::between(-40, 40)) / 100;
    p.width0 = p.width1 = width;
    if (kind == "straight") {
      p.length = seg.number("length_m", io::between(0.1, 20000));
    } else if (kind == "arc") {
      const double r = seg.number("radius_m", io::between(width, 10000));
      const double angle = seg.number("angle_deg", io::between(-360, 360)) * kRadPerDeg;
      if (angle == 0) seg.fail("angle_deg", "an arc must turn");
      const double bank = seg.number_or("bank_deg", 0.0, io::between(0, 45)) * kRadPerDeg;
      p.length = r * std::fabs(angle);
      p.k0 = p.k1 = (angle > 0 ? 1 : -1) / r;
      p.bank0 = p.bank1 = angle > 0 ? bank : -bank;  // into the turn: its inside lower
    } else {
      seg.fail("kind", "unknown segment kind '" + kind + "' (known: straight, arc)");
    }
    seg.finish();
    plan.push_back(p);
  }
  if (plan.empty()) config.fail("segment", "the road needs at least one segment");

  const auto terrain = config.required_table("terrain");
  const double grid_step = terrain.number("grid_step_m", io::between(0.1, 20));
  const double margin = terrain.number("margin_m", io::between(1, 1000));
  const double influence = terrain.number("influence_m", io::between(1, 1000));
  const double noise_amp = terrain.number("noise_amplitude_m", io::between(0, 100));
  const double noise_len = terrain.number("noise_wavelength_m", io::between(1, 10000));
  const int octaves = int(terrain.integer("noise_octaves", 1, 8));
  const double rock_nz =
      std::cos(terrain.number("rock_slope_deg", io::between(1, 89)) * kRadPerDeg);
  terrain.finish();
  const LayoutSettings layout_settings = read_layout_settings(config);
  const int checkpoints = layout_settings.checkpoints;
  const double cell = layout_settings.cell_m;
  config.finish();

  Path line = integrate_plan(plan, 0, 0, 0, 0, step);
  // Ease grade and banking changes: a moving average keeps straight runs straight.
  std::vector<double> z, bank;
  for (const PathPoint& p : line.points) z.push_back(p.z), bank.push_back(p.bank);
  z = smooth_along(line, z, smoothing);
  bank = smooth_along(line, bank, smoothing);
  for (std::size_t i = 0; i < line.points.size(); ++i)
    line.points[i].z = z[i], line.points[i].bank = bank[i];

  // The mountainside: the plane through the road, the road's residual heights spread around it
  // (inverse-distance squared within `influence`), and noise that fades near the road.
  const std::array<double, 3> plane = fit_plane(line);
  const PathIndex index(line, 8.0);
  std::vector<std::size_t> anchors;  // every 5 m of road
  for (std::size_t i = 0; i < line.points.size();
       i += std::max<std::size_t>(1, std::size_t(5.0 / step)))
    anchors.push_back(i);
  const auto natural = [&](double x, double y) {
    double wsum = 0, rsum = 0;
    for (std::size_t i : anchors) {
      const PathPoint& p = line.points[i];
      const double d2 = (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y);
      if (d2 >= influence * influence) continue;
      // Inverse distance squared, softened at the anchor and tapered to zero at `influence`,
      // so the slope has no step where an anchor's reach ends.
      const double taper = 1.0 - d2 / (influence * influence);
      const double w = taper * taper / (d2 + 25.0);
      wsum += w;
      rsum += w * (p.z - (plane[0] + plane[1] * p.x + plane[2] * p.y));
    }
    // Far from the road the residual fades to the plane.
    const double residual = rsum / (wsum + 1.0 / (influence * influence));
    const double noise =
        noise_amp * fractal_noise(seed, x / noise_len, y / noise_len, octaves, 0.5);
    return plane[0] + plane[1] * x + plane[2] * y + residual + noise;
  };
  const double half = width / 2;
  const auto ground = [&](double x, double y) {
    return corridor_height(index, corridor, half, natural, x, y);
  };

  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const PathPoint& p : line.points)
    x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
  x0 = std::floor((x0 - margin) / grid_step) * grid_step,
  x1 = std::ceil((x1 + margin) / grid_step) * grid_step;
  y0 = std::floor((y0 - margin) / grid_step) * grid_step,
  y1 = std::ceil((y1 + margin) / grid_step) * grid_step;

  GltfDocument doc;
  const int asphalt = doc.add_material(
      {"asphalt_road", {1, 1, 1, 1}, 0.8f, 0, grain_texture(seed, 256, {72, 72, 76}, 0.15)});
  const int grass = doc.add_material(
      {"grass_mountain", {1, 1, 1, 1}, 0.95f, 0, grain_texture(seed + 1, 256, {75, 125, 50}, 0.3)});
  const int rock = doc.add_material(
      {"rock_face", {1, 1, 1, 1}, 0.9f, 0, grain_texture(seed + 2, 256, {125, 120, 112}, 0.35)});
  const int gravel = doc.add_material({"gravel_shoulder",
                                       {1, 1, 1, 1},
                                       0.95f,
                                       0,
                                       grain_texture(seed + 3, 256, {150, 140, 120}, 0.3)});
  const int kMaterials = 4;  // material indices above are 0..3 in this order
  const auto pick = [&](double x, double y, double nz) {
    const PathIndex::Nearest n = index.nearest(x, y, half + corridor.shoulder);
    if (n.found) return gravel;
    return nz < rock_nz ? rock : grass;
  };
  GltfMesh terrain_mesh{"terrain",
                        grid_terrain(x0, y0, x1, y1, grid_step, ground, pick, kMaterials, 4.0)};
  const auto columns = [&](const PathPoint&) { return std::vector<double>{-half, 0.0, half}; };
  GltfMesh road_mesh{"road", ribbon(line, columns, cross_section_height, {asphalt, asphalt}, 4.0)};
  doc.add_node({"road", doc.add_mesh(std::move(road_mesh)), {0, 0, 0}, 0, {1, 1, 1}});
  doc.add_node({"terrain", doc.add_mesh(std::move(terrain_mesh)), {0, 0, 0}, 0, {1, 1, 1}});
  std::filesystem::create_directories(dir);
  doc.write_glb(dir / "track.glb");

  Layout layout;
  layout.name = "mountain_road";
  layout.centerline = &line;
  layout.start_s = 5.0;  // just up the road from its very end
  for (int i = 1; i <= checkpoints; ++i)
    layout.checkpoint_s.push_back(layout.start_s +
                                  (line.length() - 2 * layout.start_s) * i / checkpoints);
  layout.bake_cell_m = cell;
  write_layout(dir, layout);
}

}  // namespace singletrack::tools
