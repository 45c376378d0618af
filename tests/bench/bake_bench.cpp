// Benchmark of heightmap_bake's core (docs/PERFORMANCE.md): a 4096 x 4096 grid from a mesh of
// just over a million triangles, time split into mesh load, BVH build, tracing and writing;
// rays per second; peak memory; on 2 threads and on 1 (scaling); against the baseline of one
// rtcIntersect1 call per ray, measured in the same run. Each configuration runs in a child
// process so that its peak memory is its own.
//
//   build/bake_bench [--grid 4096] [--quads 710]
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "bake.hpp"
#include "gltf_writer.hpp"
#include "singletrack/track.hpp"

namespace {

namespace fs = std::filesystem;
using namespace singletrack;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// A rolling sine landscape, quads x quads cells over 400 m: 2 * quads^2 triangles.
void write_mesh(const fs::path& path, int quads) {
  tools::GltfPrimitive p;
  const double size = 400.0;
  for (int j = 0; j <= quads; ++j)
    for (int i = 0; i <= quads; ++i) {
      const double x = size * i / quads, y = size * j / quads;
      p.positions.insert(p.positions.end(), {float(x), float(y),
                                             float(6 * std::sin(x / 23) * std::cos(y / 31) +
                                                   0.4 * std::sin(x / 3.1 + y / 2.3))});
    }
  for (int j = 0; j < quads; ++j)
    for (int i = 0; i < quads; ++i) {
      const auto a = std::uint32_t(j * (quads + 1) + i), n = std::uint32_t(quads + 1);
      p.indices.insert(p.indices.end(), {a, a + 1, a + n, a + 1, a + n + 1, a + n});
    }
  p.material = 0;
  tools::GltfDocument doc;
  doc.add_material({"grass_bench", {0.3f, 0.6f, 0.2f, 1}, 0.9f, 0, {}});
  doc.add_node({"ground", doc.add_mesh({"ground", {p}}), {0, 0, 0}, 0, {1, 1, 1}});
  doc.write_glb(path);
}

struct Figures {
  double load_s, build_s, trace_s, write_s, rays;
  long peak_kib;
};

Figures run_one(const fs::path& mesh, const fs::path& out, int grid, int threads, bool stream,
                bake::BakeOptions::Quality quality) {
  int fds[2];
  if (pipe(fds) != 0) std::exit(1);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    Figures f{};
    const auto t0 = Clock::now();
    const ImportedScene scene = import_mesh_file(mesh, UpAxis::file, "bench", "mesh");
    f.load_s = since(t0);
    bake::BakeOptions o;
    o.resolution = grid;
    o.threads = threads;
    o.stream = stream;
    o.quality = quality;
    o.rules = MaterialRules::standard();
    bake::BakeResult r = bake::bake(scene, o, "bench");
    f.build_s = r.stats.build_s;
    f.trace_s = r.stats.trace_s;
    f.rays = double(r.stats.rays);
    r.track.name = "bench";
    const auto t1 = Clock::now();
    save_track_folder(r.track, out);
    f.write_s = since(t1);
    if (write(fds[1], &f, sizeof f) != ssize_t(sizeof f)) _exit(1);
    _exit(0);
  }
  close(fds[1]);
  Figures f{};
  if (read(fds[0], &f, sizeof f) != ssize_t(sizeof f)) std::exit(1);
  close(fds[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  f.peak_kib = usage.ru_maxrss;
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  int grid = 4096, quads = 710;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--grid")) grid = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--quads")) quads = std::atoi(argv[i + 1]);
  }
  const fs::path dir =
      fs::temp_directory_path() / ("singletrack-bake-bench-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const auto t0 = Clock::now();
  write_mesh(dir / "mesh.glb", quads);
  std::printf("mesh: %d triangles, %.1f MB glb, written in %.2f s\n", 2 * quads * quads,
              double(fs::file_size(dir / "mesh.glb")) / 1e6, since(t0));
  std::printf("grid %d x %d (%.1f M rays)\n\n", grid, grid, double(grid) * grid / 1e6);
  std::printf("%-34s %7s %7s %7s %7s %8s %8s %9s\n", "configuration", "load s", "build s",
              "trace s", "write s", "b+t s", "Mrays/s", "peak MiB");
  using Q = bake::BakeOptions::Quality;
  struct Config {
    const char* name;
    int threads;
    bool stream;
    Q quality;
  };
  const Config configs[] = {{"2 threads, row streams, medium BVH", 2, true, Q::medium},
                            {"1 thread, row streams, medium BVH", 1, true, Q::medium},
                            {"2 threads, row streams, low BVH", 2, true, Q::low},
                            {"2 threads, single rays (baseline)", 2, false, Q::medium}};
  Figures results[4];
  for (int c = 0; c < 4; ++c) {
    const Figures f = run_one(dir / "mesh.glb", dir / ("out" + std::to_string(c)), grid,
                              configs[c].threads, configs[c].stream, configs[c].quality);
    results[c] = f;
    std::printf("%-34s %7.3f %7.3f %7.3f %7.3f %8.3f %8.1f %9.0f\n", configs[c].name, f.load_s,
                f.build_s, f.trace_s, f.write_s, f.build_s + f.trace_s, f.rays / f.trace_s / 1e6,
                f.peak_kib / 1024.0);
  }
  std::printf("\nrow streams vs single rays (2 threads): %.2fx faster tracing\n",
              results[3].trace_s / results[0].trace_s);
  std::printf("2 threads vs 1 (tracing): %.2fx\n", results[1].trace_s / results[0].trace_s);
  std::printf("whole bake, 2 threads (load + build + trace + write): %.2f s\n",
              results[0].load_s + results[0].build_s + results[0].trace_s + results[0].write_s);
  fs::remove_all(dir);
  return 0;
}
