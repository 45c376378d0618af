// heightmap_bake's core against meshes of known analytic surfaces: heights within the
// quantisation step plus the slope times half a cell, holes exactly where the mesh is absent,
// the highest or lowest hit as asked, surfaces from material names, obstacles kept apart with
// their transforms -- through OBJ (z up) and glTF (y up) files.
#include "bake.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "gltf_writer.hpp"
#include "singletrack/error.hpp"
#include "singletrack/surfaces.hpp"
#include "test_support.hpp"

namespace singletrack {
namespace {

using tools::GltfDocument;
using tools::GltfMaterial;
using tools::GltfMesh;
using tools::GltfNode;
using tools::GltfPrimitive;

// A grid mesh of z = f(x, y) over [x0, x1] x [y0, y1], n x n quads, keeping only the quads
// whose centre passes `keep`.
GltfPrimitive surface_mesh(const std::function<double(double, double)>& f, double x0, double y0,
                           double x1, double y1, int n,
                           const std::function<bool(double, double)>& keep = nullptr) {
  GltfPrimitive p;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = x0 + (x1 - x0) * i / n, y = y0 + (y1 - y0) * j / n;
      p.positions.insert(p.positions.end(), {float(x), float(y), float(f(x, y))});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double cx = x0 + (x1 - x0) * (i + 0.5) / n, cy = y0 + (y1 - y0) * (j + 0.5) / n;
      if (keep && !keep(cx, cy)) continue;
      const auto a = std::uint32_t(j * (n + 1) + i);
      p.indices.insert(p.indices.end(), {a, a + 1, a + std::uint32_t(n) + 2, a,
                                         a + std::uint32_t(n) + 2, a + std::uint32_t(n) + 1});
    }
  return p;
}

// Writes one primitive as a glTF file and imports it back (through the y-up conversion).
ImportedScene via_gltf(const test::TempDir& dir, std::vector<GltfPrimitive> prims,
                       const std::vector<std::string>& materials,
                       std::vector<GltfNode> extra = {}) {
  GltfDocument doc;
  for (const std::string& m : materials) doc.add_material({m, {0.5f, 0.5f, 0.5f, 1}, 0.9f, 0, {}});
  GltfMesh mesh{"ground", std::move(prims)};
  const int id = doc.add_mesh(std::move(mesh));
  doc.add_node({"ground", id, {0, 0, 0}, 0, {1, 1, 1}});
  for (GltfNode& n : extra) doc.add_node(std::move(n));
  doc.write_glb(dir / "mesh.glb");
  return import_mesh_file(dir / "mesh.glb", UpAxis::file, "test", "mesh");
}

bake::BakeOptions options(double cell) {
  bake::BakeOptions o;
  o.cell_m = cell;
  o.threads = 2;
  o.rules = MaterialRules::standard();
  return o;
}

// Saves and reloads with only the PNG (no f32), so the stored heights carry the quantisation.
Track png_only(const Track& t, const test::TempDir& dir, HeightQuantisation& q) {
  SaveOptions s;
  s.write_f32 = false;
  q = save_track_folder(t, dir / "track", s);
  return load_track_folder(dir / "track");
}

void expect_heights(const Track& baked, const HeightQuantisation& q,
                    const std::function<double(double, double)>& f, double max_slope,
                    double mesh_error) {
  const Heightmap& hm = baked.heightmap;
  const double tolerance = q.z_scale + max_slope * hm.cell_m() / 2 + mesh_error;
  double worst = 0;
  for (int r = 0; r < hm.height(); ++r)
    for (int c = 0; c < hm.width(); ++c) {
      if (!baked.holes.empty() && baked.holes[std::size_t(r * hm.width() + c)]) continue;
      const double x = hm.origin_x() + c * hm.cell_m(), y = hm.origin_y() + r * hm.cell_m();
      worst = std::max(worst, std::fabs(hm.sample(c, r) - f(x, y)));
    }
  EXPECT_LE(worst, tolerance) << "quantisation " << q.z_scale << " m, cell " << hm.cell_m();
}

TEST(Bake, TiltedPlaneWithinTheQuantisationStep) {
  test::TempDir dir;
  const auto plane = [](double x, double y) { return 0.2 * x - 0.35 * y + 3.0; };
  const ImportedScene scene = via_gltf(dir, {surface_mesh(plane, -7, -3, 13, 9, 8)}, {});
  const bake::BakeResult r = bake::bake(scene, options(0.1), "plane");
  EXPECT_EQ(r.stats.holes, 0u);
  EXPECT_EQ(r.track.heightmap.width(), 201);
  EXPECT_EQ(r.track.heightmap.height(), 121);
  EXPECT_DOUBLE_EQ(r.track.heightmap.origin_x(), -7.0);
  HeightQuantisation q;
  const Track back = png_only(r.track, dir, q);
  // A plane is exact on any triangulation: only the 16-bit step and float rounding remain.
  expect_heights(back, q, plane, 0.0, 1e-5);
  // Between samples too, the grid's triangles lie in the plane.
  for (double x = -6.9; x < 12.9; x += 0.37)
    EXPECT_NEAR(back.heightmap.height(x, 2.13), plane(x, 2.13), q.z_scale + 1e-5);
}

TEST(Bake, SphereCapWithHolesWhereTheMeshIsAbsent) {
  test::TempDir dir;
  constexpr double R = 6.0, base = 4.0;  // sphere radius, cap's base radius
  const double sink = std::sqrt(R * R - base * base);
  const auto cap = [&](double x, double y) {
    return std::sqrt(std::max(0.0, R * R - x * x - y * y)) - sink;
  };
  const auto inside = [&](double x, double y) { return x * x + y * y < base * base; };
  const ImportedScene scene = via_gltf(dir, {surface_mesh(cap, -5, -5, 5, 5, 400, inside)}, {});
  bake::BakeOptions o = options(0.125);
  o.bounds = std::array<double, 4>{-5, -5, 5, 5};
  const bake::BakeResult r = bake::bake(scene, o, "cap");
  const Heightmap& hm = r.track.heightmap;
  ASSERT_EQ(r.track.holes.size(), hm.samples().size());
  // Holes where the mesh is absent: beyond the base circle (give or take the quad staircase of
  // the mesh's edge, one mesh quad = 2.5 cm), and only there.
  for (int row = 0; row < hm.height(); ++row)
    for (int c = 0; c < hm.width(); ++c) {
      const double x = hm.origin_x() + c * hm.cell_m(), y = hm.origin_y() + row * hm.cell_m();
      const double d = std::hypot(x, y);
      const bool hole = r.track.holes[std::size_t(row * hm.width() + c)];
      if (d < base - 0.04) {
        EXPECT_FALSE(hole) << x << "," << y;
      } else if (d > base + 0.04) {
        EXPECT_TRUE(hole) << x << "," << y;
      }
    }
  HeightQuantisation q;
  const Track back = png_only(r.track, dir, q);
  // Steepest at the rim: dz/dr = base / sink. The mesh's chords sag below the sphere by at most
  // (quad diagonal)^2 / (8 R) times the slope factor.
  const double slope = base / sink, quad = 10.0 / 400 * std::sqrt(2.0);
  expect_heights(back, q, cap, slope, quad * quad / (8 * R) * (1 + slope * slope));
  EXPECT_EQ(back.holes, r.track.holes);  // the mask survives the round trip
}

TEST(Bake, SineSurface) {
  test::TempDir dir;
  constexpr double A = 0.8, k = 0.9;
  const auto wave = [&](double x, double y) { return A * std::sin(k * x) * std::cos(k * y); };
  const ImportedScene scene = via_gltf(dir, {surface_mesh(wave, 0, 0, 16, 12, 320)}, {});
  const bake::BakeResult r = bake::bake(scene, options(0.08), "wave");
  EXPECT_EQ(r.stats.holes, 0u);
  HeightQuantisation q;
  const Track back = png_only(r.track, dir, q);
  const double h = 16.0 / 320;  // mesh spacing: chord error <= curvature * h^2 / 8 per axis
  expect_heights(back, q, wave, A * k * std::sqrt(2.0), A * k * k * h * h / 4);
}

TEST(Bake, OverhangTakesTheHighestOrTheLowestHitAsAsked) {
  test::TempDir dir;
  // A floor at z = 0 over 10 x 10 m and a shelf at z = 2 over x in [2, 6], open beneath.
  const GltfPrimitive floor = surface_mesh([](double, double) { return 0.0; }, 0, 0, 10, 10, 10);
  GltfPrimitive shelf = surface_mesh([](double, double) { return 2.0; }, 2, 0, 6, 10, 4);
  shelf.material = 1;
  GltfPrimitive ground = floor;
  ground.material = 0;
  const ImportedScene scene = via_gltf(dir, {ground, shelf}, {"concrete_floor", "wood_shelf"});
  bake::BakeOptions o = options(0.25);
  const bake::BakeResult high = bake::bake(scene, o, "overhang");
  o.pick = bake::Pick::lowest;
  const bake::BakeResult low = bake::bake(scene, o, "overhang");
  const auto& surfaces = SurfaceTable::standard();
  for (double x : {1.0, 3.0, 5.5, 8.0}) {
    const bool under_shelf = x > 2 && x < 6;
    EXPECT_NEAR(high.track.heightmap.height(x, 5.0), under_shelf ? 2.0 : 0.0, 1e-5) << x;
    EXPECT_NEAR(low.track.heightmap.height(x, 5.0), 0.0, 1e-5) << x;
    EXPECT_EQ(surfaces.by_id(high.track.heightmap.surface_at(x, 5.0)).name,
              under_shelf ? "wood" : "concrete");
    EXPECT_EQ(surfaces.by_id(low.track.heightmap.surface_at(x, 5.0)).name, "concrete");
  }
}

TEST(Bake, UnknownMaterialsWarnAndGetTheDefault) {
  test::TempDir dir;
  GltfPrimitive p = surface_mesh([](double, double) { return 0.0; }, 0, 0, 4, 4, 2);
  p.material = 0;
  const ImportedScene scene = via_gltf(dir, {p}, {"Material.001"});
  bake::BakeOptions o = options(0.5);
  o.rules.set_default_surface(SurfaceTable::standard().find("sand")->id);
  const bake::BakeResult r = bake::bake(scene, o, "unknown");
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("'Material.001'"), std::string::npos) << r.warnings[0];
  EXPECT_EQ(SurfaceTable::standard().by_id(r.track.heightmap.surface_at(1, 1)).name, "sand");
}

TEST(Bake, ObstacleNodesStayOutOfTheGroundWithTheirTransform) {
  test::TempDir dir;
  GltfPrimitive ground = surface_mesh([](double, double) { return 0.0; }, -10, -10, 10, 10, 4);
  // A unit cube (0..1 along each axis) placed as an obstacle: scaled, turned, moved.
  GltfDocument doc;
  doc.add_material({"grass_field", {0, 1, 0, 1}, 0.9f, 0, {}});
  doc.add_material({"stone_grey", {0.5f, 0.5f, 0.5f, 1}, 0.9f, 0, {}});
  ground.material = 0;
  const int g = doc.add_mesh({"ground", {ground}});
  GltfPrimitive cube = surface_mesh([](double, double) { return 1.0; }, 0, 0, 1, 1, 1);
  cube.positions.insert(cube.positions.end(), {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0});
  cube.indices.insert(cube.indices.end(), {4, 6, 5, 4, 7, 6});  // the bottom
  cube.material = 1;
  const int c = doc.add_mesh({"cube", {cube}});
  doc.add_node({"ground", g, {0, 0, 0}, 0, {1, 1, 1}});
  doc.add_node({"Obstacle_stone_1", c, {3, -2, -0.5}, 0.6, {2, 1, 1.5}});
  doc.write_glb(dir / "scene.glb");
  const ImportedScene scene = import_mesh_file(dir / "scene.glb", UpAxis::file, "test", "mesh");
  const bake::BakeResult r = bake::bake(scene, options(0.5), "scene");
  // The ground is flat: the cube is not baked into it.
  EXPECT_EQ(r.track.heightmap.max_height(), 0.0f);
  EXPECT_EQ(r.stats.obstacle_triangles, 4u);
  ASSERT_EQ(r.track.obstacles.size(), 1u);
  const Obstacle& o = r.track.obstacles[0];
  EXPECT_EQ(o.name, "Obstacle_stone_1");
  EXPECT_EQ(SurfaceTable::standard().by_id(o.surface).name, "rock");
  EXPECT_NEAR(o.yaw_rad, 0.6, 1e-6);
  EXPECT_NEAR(o.pitch_rad, 0.0, 1e-6);
  EXPECT_NEAR(o.roll_rad, 0.0, 1e-6);
  EXPECT_NEAR(o.scale.x, 2.0, 1e-6);
  EXPECT_NEAR(o.scale.z, 1.5, 1e-6);
  EXPECT_NEAR(o.position.x, 3.0, 1e-6);
  EXPECT_NEAR(o.position.z, -0.5, 1e-6);
  // Its far top corner (1, 1, 1) lands where the node transform puts it.
  const TriangleMesh w = obstacle_world_triangles(o);
  const double cx = 3 + 2 * std::cos(0.6) - std::sin(0.6),
               cy = -2 + 2 * std::sin(0.6) + std::cos(0.6);
  bool found = false;
  for (std::size_t v = 0; v < w.vertices.size(); v += 3)
    found |= std::fabs(w.vertices[v] - cx) < 1e-4 && std::fabs(w.vertices[v + 1] - cy) < 1e-4 &&
             std::fabs(w.vertices[v + 2] - 1.0) < 1e-4;
  EXPECT_TRUE(found);
  // Saved and loaded, the obstacle is a mesh file in the track folder.
  save_track_folder(r.track, dir / "track");
  const Track back = load_track_folder(dir / "track");
  ASSERT_EQ(back.obstacles.size(), 1u);
  EXPECT_EQ(back.obstacles[0].shape, ObstacleShape::mesh);
  EXPECT_EQ(obstacle_world_triangles(back.obstacles[0]).triangle_count(), 4u);
}

TEST(Bake, StreamsAndSingleRaysAndThreadCountsGiveTheSameBits) {
  test::TempDir dir;
  const auto wave = [](double x, double y) { return std::sin(x) * std::cos(0.7 * y); };
  const ImportedScene scene = via_gltf(dir, {surface_mesh(wave, 0, 0, 10, 10, 60)}, {});
  bake::BakeOptions o = options(0.07);
  const bake::BakeResult a = bake::bake(scene, o, "w");
  o.threads = 1;
  const bake::BakeResult b = bake::bake(scene, o, "w");
  EXPECT_EQ(a.track.heightmap.samples(), b.track.heightmap.samples());  // bit for bit
  EXPECT_EQ(a.track.heightmap.surfaces(), b.track.heightmap.surfaces());
  // Single rays may pick the other triangle of a shared edge: the same height to rounding.
  o.stream = false;
  const bake::BakeResult c = bake::bake(scene, o, "w");
  for (std::size_t i = 0; i < a.track.heightmap.samples().size(); ++i)
    ASSERT_NEAR(a.track.heightmap.samples()[i], c.track.heightmap.samples()[i], 1e-6);
}

TEST(Bake, BadOptionsAreClearErrors) {
  test::TempDir dir;
  const ImportedScene scene =
      via_gltf(dir, {surface_mesh([](double, double) { return 0.0; }, 0, 0, 4, 4, 2)}, {});
  const auto expect_error = [&](bake::BakeOptions o, const std::string& key,
                                const std::string& why) {
    try {
      bake::bake(scene, o, "m.glb");
      ADD_FAILURE() << "accepted: " << why;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
      EXPECT_NE(e.reason().find(why), std::string::npos) << e.what();
    }
  };
  bake::BakeOptions o = options(1e-5);
  expect_error(o, "cell", "exceeds the limits");
  o = options(0.5);
  o.bounds = std::array<double, 4>{1, 1, 1, 3};
  expect_error(o, "bounds", "degenerate");
  o.bounds = std::array<double, 4>{100, 100, 110, 110};
  expect_error(o, "bounds", "no ray hit");
  o = options(0.5);
  o.obstacle_prefix = "ground";
  expect_error(o, "", "no ground triangles");
}

}  // namespace
}  // namespace singletrack
