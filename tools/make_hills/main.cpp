// make_hills: writes the small "hills" track (content/tracks/hills) -- rolling grass hills in a
// shallow bowl with a dirt path -- deterministically from a seed.
//
//   make_hills --out DIR [--seed N] [--samples N] [--cell M]
#include <cmath>
#include <cstdint>
#include <iostream>
#include <numbers>

#include "program_cli.hpp"
#include "singletrack/surfaces.hpp"
#include "singletrack/track.hpp"

namespace {

// SplitMix64: a tiny, fully specified generator, so a seed gives the same track on every
// platform and standard library (std::uniform_real_distribution does not promise that).
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * double(next() >> 11) * 0x1.0p-53; }
};

struct Hill {
  double x, y, amplitude, sigma;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Generate the hills track"};
  singletrack::standard_cli(app, "make_hills");
  std::string out;
  std::uint64_t seed = 2013;
  int samples = 257;
  double cell = 1.0;
  app.add_option("--out", out, "track folder to write")->required();
  app.add_option("--seed", seed, "random seed");
  app.add_option("--samples", samples, "samples per side")->check(CLI::Range(16, 4097));
  app.add_option("--cell", cell, "sample spacing, m")->check(CLI::Range(0.05, 10.0));
  if (const auto stop = singletrack::parse_cli(app, argc, argv)) return *stop;

  try {
    // Shape of the terrain, all in metres: a bowl (so everything rolls inwards, never off the
    // edge) with hills and hollows scattered over it.
    const double half = 0.5 * (samples - 1) * cell;
    const double bowl_rim_height_m = 8.0;
    const int hill_count = 14;
    SplitMix64 rng{seed};
    std::vector<Hill> hills;
    for (int i = 0; i < hill_count; ++i) {
      Hill h;
      h.x = rng.uniform(-0.8, 0.8) * half;
      h.y = rng.uniform(-0.8, 0.8) * half;
      h.amplitude = rng.uniform(-4.0, 6.0);
      h.sigma = rng.uniform(0.06, 0.18) * 2 * half;
      hills.push_back(h);
    }

    singletrack::Track track;
    track.name = "hills";
    track.heightmap = singletrack::Heightmap(samples, samples, cell, -half, -half);
    const auto& surfaces = singletrack::SurfaceTable::standard();
    const std::uint8_t grass = surfaces.find("grass")->id;
    const std::uint8_t dirt = surfaces.find("dirt")->id;
    const double path_half_width_m = 1.5;
    for (int r = 0; r < samples; ++r) {
      for (int c = 0; c < samples; ++c) {
        const double x = -half + c * cell, y = -half + r * cell;
        const double rho = std::hypot(x, y) / half;
        double z = bowl_rim_height_m * rho * rho;
        for (const Hill& h : hills)
          z += h.amplitude *
               std::exp(-((x - h.x) * (x - h.x) + (y - h.y) * (y - h.y)) / (2 * h.sigma * h.sigma));
        track.heightmap.set_sample(c, r, static_cast<float>(z));
        // A dirt path winding across the hills: y = 0.3 half sin(2 pi x / (2 half)).
        const double path_y = 0.3 * half * std::sin(std::numbers::pi * x / half);
        track.heightmap.set_surface(c, r, std::fabs(y - path_y) < path_half_width_m ? dirt : grass);
      }
    }
    track.start = {0.25 * half, -0.25 * half, 0.0};
    singletrack::SaveOptions options;
    options.write_f32 = false;
    const auto q = singletrack::save_track_folder(track, out, options);
    std::cout << "make_hills: wrote " << out << " (" << samples << "x" << samples << ", " << cell
              << " m cells, heights " << track.heightmap.min_height() << ".."
              << track.heightmap.max_height() << " m, quantisation " << q.z_scale << " m)\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
