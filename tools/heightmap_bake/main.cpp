// heightmap_bake: a mesh (any format assimp reads) to a track folder -- heightmap (16-bit PNG
// with its quantisation stated, exact float32), surface map from the material names, hole
// mask, and the obstacle nodes as meshes with their transforms.
//
//   heightmap_bake MESH --out DIR [--cell M | --resolution N] [--bounds x0,y0,x1,y1]
//                  [--threads N] [--pick highest|lowest] [--up file|y|z] [--layout FILE] ...
//
// Exit status: 0 success, 2 bad input ("error: FILE: KEY: reason"), 1 failure (e.g. DIR not
// writable).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "bake.hpp"
#include "program_cli.hpp"
#include "singletrack/error.hpp"
#include "singletrack/program.hpp"
#include "singletrack/surfaces.hpp"
#include "singletrack/toml_reader.hpp"

namespace {

namespace fs = std::filesystem;
using namespace singletrack;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Fails early, before the minutes of work, if DIR cannot be written.
void check_writable(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
  const fs::path probe = dir / ".heightmap_bake_write_test";
  std::ofstream(probe) << "x";
  if (!fs::exists(probe)) throw std::runtime_error("cannot write into " + dir.string());
  fs::remove(probe, ec);
}

void progress_bar(int done, int total) {
  constexpr int kWidth = 40;
  const int filled = total > 0 ? done * kWidth / total : kWidth;
  std::fprintf(stderr, "\r  tracing [%.*s%*s] %3d%% (%d/%d rows)", filled,
               "########################################", kWidth - filled, "",
               total > 0 ? done * 100 / total : 100, done, total);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

int run(int argc, char** argv) {
  CLI::App app{"Bake a mesh into a Singletrack track folder (heightmap, surfaces, obstacles)"};
  singletrack::standard_cli(app, "heightmap_bake");
  std::string mesh_path, out_dir, pick = "highest", up = "file", layout_path, materials_path,
                                  default_surface, name;
  double cell = 0;
  int resolution = 0;
  std::vector<double> bounds;
  int threads = int(std::max(1u, std::thread::hardware_concurrency()));
  bake::BakeOptions opt;
  bool quiet = false, single_rays = false;
  app.add_option("mesh", mesh_path, "mesh file (glTF/GLB, FBX, OBJ, ...)")->required();
  app.add_option("--out", out_dir, "track folder to write")->required();
  auto* cell_opt = app.add_option("--cell", cell, "sample spacing, m");
  auto* res_opt = app.add_option("--resolution", resolution, "samples along the longer side");
  cell_opt->excludes(res_opt);
  app.add_option("--bounds", bounds, "x0,y0,x1,y1 in metres (default: the ground's extent)")
      ->delimiter(',')
      ->expected(4);
  app.add_option("--threads", threads, "tracing threads")->check(CLI::Range(1, 256));
  app.add_option("--pick", pick, "which hit is the surface: highest (riding) or lowest")
      ->check(CLI::IsMember({"highest", "lowest"}));
  app.add_option("--up", up, "the mesh's up axis: file (glTF: y, FBX: its header, else z), y, z")
      ->check(CLI::IsMember({"file", "y", "z"}));
  app.add_option("--obstacle-prefix", opt.obstacle_prefix,
                 "nodes named so are obstacles, not ground (\"\": none)");
  app.add_option("--materials", materials_path,
                 "material rules (default content/bake/materials.toml)");
  app.add_option("--default-surface", default_surface, "surface for unmatched materials");
  app.add_option("--layout", layout_path,
                 "TOML with name, [start], [[checkpoint]], centerline, mesh to put in track.toml");
  app.add_option("--name", name, "track name (default: the output folder's name)");
  app.add_flag("-q,--quiet", quiet, "no progress bar, no summary");
  std::string quality = "medium";
  app.add_option("--quality", quality, "Embree BVH quality: low (fastest build), medium, high")
      ->check(CLI::IsMember({"low", "medium", "high"}));
  app.add_flag("--single-rays", single_rays, "one rtcIntersect1 per ray (for comparison)");
  if (const auto stop = singletrack::parse_cli(app, argc, argv)) return *stop;
  // A layout may carry the bake's cell size ([bake] cell_m); the command line wins.
  if (!layout_path.empty() && cell == 0 && resolution == 0) {
    const toml::table doc = io::parse_toml_file(layout_path);
    const io::TableReader root(doc, layout_path);
    if (const auto b = root.table("bake")) {
      cell = b->number("cell_m", {0.0, 1000.0, true});
      b->finish();
    }
  }
  if (cell == 0 && resolution == 0)
    throw InputError("heightmap_bake", "--cell", "give --cell or --resolution");
  if (cell < 0 || (res_opt->count() && resolution < 2))
    throw InputError("heightmap_bake", cell < 0 ? "--cell" : "--resolution",
                     "must be positive (resolution >= 2)");
  if (!bounds.empty())
    opt.bounds = std::array<double, 4>{bounds[0], bounds[1], bounds[2], bounds[3]};
  opt.cell_m = cell;
  opt.resolution = resolution;
  opt.threads = threads;
  opt.pick = pick == "lowest" ? bake::Pick::lowest : bake::Pick::highest;
  opt.stream = !single_rays;
  opt.quality = quality == "low"    ? bake::BakeOptions::Quality::low
                : quality == "high" ? bake::BakeOptions::Quality::high
                                    : bake::BakeOptions::Quality::medium;
  opt.rules =
      materials_path.empty() ? MaterialRules::standard() : MaterialRules::load(materials_path);
  if (!default_surface.empty()) {
    const Surface* s = SurfaceTable::standard().find(default_surface);
    if (!s)
      throw InputError("heightmap_bake", "--default-surface",
                       "unknown surface '" + default_surface + "'");
    opt.rules.set_default_surface(s->id);
  }
  const bool tty = isatty(2) && !quiet;
  if (tty) opt.progress = progress_bar;

  const fs::path out = out_dir;
  check_writable(out);
  std::optional<Track> layout;
  if (!layout_path.empty()) layout = load_track_layout(layout_path);

  const auto t0 = Clock::now();
  const UpAxis axis = up == "y" ? UpAxis::y : up == "z" ? UpAxis::z : UpAxis::file;
  const ImportedScene scene = import_mesh_file(mesh_path, axis, mesh_path, "mesh");
  const double load_s = seconds_since(t0);

  bake::BakeResult result = bake::bake(scene, opt, mesh_path);
  for (const std::string& w : result.warnings)
    std::cerr << "warning: " << mesh_path << ": " << w << "\n";
  Track& track = result.track;
  track.name = name.empty() ? fs::absolute(out).lexically_normal().filename().string() : name;
  if (track.name.empty()) track.name = "baked";

  // The render mesh goes with the track: referenced where it already lies inside DIR, else
  // copied in.
  const fs::path mesh_abs = fs::weakly_canonical(mesh_path);
  const fs::path out_abs = fs::weakly_canonical(out);
  const fs::path rel = mesh_abs.lexically_relative(out_abs);
  if (!rel.empty() && *rel.begin() != "..") {
    track.mesh_file = rel.generic_string();
  } else {
    fs::copy_file(mesh_abs, out_abs / mesh_abs.filename(), fs::copy_options::overwrite_existing);
    track.mesh_file = mesh_abs.filename().string();
  }
  if (layout) {
    if (!layout->name.empty() && name.empty()) track.name = layout->name;
    track.start = layout->start;
    track.checkpoints = layout->checkpoints;
    track.centerline = layout->centerline;
    track.centerline_closed = layout->centerline_closed;
    track.centerline_file = layout->centerline_file;
    if (!layout->mesh_file.empty()) track.mesh_file = layout->mesh_file;
    for (Obstacle& o : layout->obstacles) track.obstacles.push_back(std::move(o));
    if (!track.heightmap.contains(track.start.x, track.start.y))
      throw InputError(layout_path, "start", "the start lies outside the baked grid");
  }

  const auto t_write = Clock::now();
  const HeightQuantisation q = save_track_folder(track, out);
  const double write_s = seconds_since(t_write);
  const double total_s = seconds_since(t0);
  if (!quiet) {
    const auto& s = result.stats;
    std::ostringstream o;
    o << "heightmap_bake: " << mesh_path << " -> " << out.string() << "\n"
      << "  triangles: " << s.ground_triangles << " ground, " << s.obstacle_triangles << " in "
      << track.obstacles.size() << " obstacles\n"
      << "  grid:      " << track.heightmap.width() << " x " << track.heightmap.height() << " at "
      << track.heightmap.cell_m() << " m, heights " << track.heightmap.min_height() << " .. "
      << track.heightmap.max_height() << " m, PNG step " << q.z_scale * 1000 << " mm\n"
      << "  rays:      " << s.rays << ", hits " << s.hits << ", holes " << s.holes << "\n"
      << "  time:      load " << load_s << " s, build " << s.build_s << " s, trace " << s.trace_s
      << " s, write " << write_s << " s, total " << total_s << " s\n"
      << "  rate:      " << (s.trace_s > 0 ? double(s.rays) / s.trace_s / 1e6 : 0.0)
      << " M rays/s on " << opt.threads << " thread(s)" << (opt.stream ? "" : " (single rays)")
      << "\n";
    std::cout << o.str();
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return singletrack::run_program(run, argc, argv);
}
