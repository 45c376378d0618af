// track_preview: a top view of a track folder as a PNG -- hill-shaded heights tinted by surface,
// holes in magenta, obstacles dark, the centerline yellow, the start green, checkpoints cyan.
// For looking at what a bake produced without starting the game.
//
//   track_preview TRACK --out preview.png [--width 1600]
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>

#include "gltf_writer.hpp"
#include "program_cli.hpp"
#include "singletrack/error.hpp"
#include "singletrack/program.hpp"
#include "singletrack/surfaces.hpp"
#include "singletrack/track.hpp"

namespace {

using namespace singletrack;

int run(int argc, char** argv) {
  CLI::App app{"Top-view PNG of a Singletrack track folder"};
  singletrack::standard_cli(app, "track_preview");
  std::string track_path, out;
  int width = 1600;
  app.add_option("track", track_path, "track folder (or name, or procedural spec)")->required();
  app.add_option("--out", out, "PNG to write")->required();
  app.add_option("--width", width, "image width in pixels")->check(CLI::Range(16, 8192));
  if (const auto stop = singletrack::parse_cli(app, argc, argv)) return *stop;
  const Track t = resolve_track(track_path, ".", "track_preview", "track");
  const Heightmap& hm = t.heightmap;
  const double metres_per_px = (hm.max_x() - hm.origin_x()) / (width - 1);
  const int height = std::max(2, int((hm.max_y() - hm.origin_y()) / metres_per_px) + 1);
  std::vector<std::uint8_t> px(std::size_t(width) * std::size_t(height) * 3);
  const auto& surfaces = SurfaceTable::standard();
  const auto at = [&](int i, int j) {  // image rows run from +y (top) down
    return (std::size_t(height - 1 - j) * std::size_t(width) + std::size_t(i)) * 3;
  };
  const auto put = [&](double x, double y, std::array<double, 3> rgb) {
    const int i = int(std::lround((x - hm.origin_x()) / metres_per_px));
    const int j = int(std::lround((y - hm.origin_y()) / metres_per_px));
    if (i < 0 || j < 0 || i >= width || j >= height) return;
    for (int c = 0; c < 3; ++c) px[at(i, j) + std::size_t(c)] = std::uint8_t(rgb[std::size_t(c)]);
  };
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const double x = hm.origin_x() + i * metres_per_px, y = hm.origin_y() + j * metres_per_px;
      const Vec3d n = hm.normal(x, y);
      const double shade = std::clamp(0.35 + 0.65 * (-0.5 * n.x + 0.5 * n.y + 0.7 * n.z), 0.0, 1.2);
      std::array<double, 3> rgb = surfaces.by_id(hm.surface_at(x, y)).colour_srgb;
      const int c = int(std::lround((x - hm.origin_x()) / hm.cell_m()));
      const int r = int(std::lround((y - hm.origin_y()) / hm.cell_m()));
      if (!t.holes.empty() && t.holes[std::size_t(r) * std::size_t(hm.width()) + std::size_t(c)])
        rgb = {255, 0, 255}, (void)0;
      for (int k = 0; k < 3; ++k)
        px[at(i, j) + std::size_t(k)] =
            std::uint8_t(std::clamp(rgb[std::size_t(k)] * shade, 0.0, 255.0));
    }
  for (const Obstacle& o : t.obstacles) {
    const TriangleMesh m = obstacle_world_triangles(o);
    for (std::size_t v = 0; v + 2 < m.vertices.size(); v += 3)
      put(m.vertices[v], m.vertices[v + 1], {30, 30, 30});
  }
  for (const Vec3d& p : t.centerline) put(p.x, p.y, {255, 220, 0});
  const auto dot = [&](const StartPose& p, std::array<double, 3> rgb) {
    for (int di = -3; di <= 3; ++di)
      for (int dj = -3; dj <= 3; ++dj) put(p.x + di * metres_per_px, p.y + dj * metres_per_px, rgb);
  };
  for (const StartPose& c : t.checkpoints) dot(c, {0, 220, 255});
  dot(t.start, {0, 255, 0});
  const auto png = tools::encode_png(width, height, 3, px);
  std::ofstream(out, std::ios::binary)
      .write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return singletrack::run_program(run, argc, argv);
}
