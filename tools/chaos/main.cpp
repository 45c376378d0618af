// chaos_runner: the physics chaos campaign (tools/chaos/chaos.hpp) from the command line.
//
//   chaos_runner [--episodes-per-pair 500] [--duration 60] [--tracks
//   velodrome,mountain_road,offroad]
//                [--vehicles bicycle,motocross] [--jobs 2] [--seed 1] [--only-episodes 7,100]
//
// Prints one line per failing episode and the campaign's figures; exit 1 if any rule broke.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <iostream>
#include <thread>

#include "chaos.hpp"
#include "program_cli.hpp"
#include "progress.hpp"
#include "singletrack/program.hpp"

namespace {

using namespace singletrack;

int run(int argc, char** argv) {
  CLI::App app{"Random-input episodes that try to break the physics"};
  singletrack::standard_cli(app, "chaos_runner");
  int per_pair = 500, jobs = 2;
  double duration = 60;
  std::uint64_t seed = 1;
  std::vector<std::string> tracks = {"velodrome", "mountain_road", "offroad"},
                           vehicles = {"bicycle", "motocross"};
  app.add_option("--episodes-per-pair", per_pair, "episodes per track and vehicle")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--duration", duration, "seconds per episode")->check(CLI::Range(0.1, 3600.0));
  app.add_option("--tracks", tracks, "tracks")->delimiter(',');
  app.add_option("--vehicles", vehicles, "vehicles")->delimiter(',');
  app.add_option("--jobs", jobs, "threads")->check(CLI::Range(1, 256));
  app.add_option("--seed", seed, "campaign seed");
  bool quiet = false, progress = false;
  app.add_flag("-q,--quiet", quiet, "print nothing but failures and the last line (no progress)");
  app.add_flag("--progress", progress,
               "show done/total, rate and time left even when stderr is not a terminal");
  std::vector<std::uint64_t> only;
  app.add_option("--only-episodes", only,
                 "run only these episodes of the campaign (the seeds its FAIL lines print)")
      ->delimiter(',');
  if (const auto stop = singletrack::parse_cli(app, argc, argv)) return *stop;
  auto specs = chaos::campaign(tracks, vehicles, per_pair, duration, seed);
  if (!only.empty())
    std::erase_if(specs, [&](const chaos::EpisodeSpec& s) {
      return std::find(only.begin(), only.end(), s.seed) == only.end();
    });
  std::vector<chaos::EpisodeResult> results(specs.size());
  std::atomic<std::size_t> next{0};
  const auto start = std::chrono::steady_clock::now();
  ProgressMeter meter(specs.size(), "episodes", !quiet && (progress || stderr_is_terminal()));
  auto worker = [&] {
    for (std::size_t i = next++; i < specs.size(); i = next++) {
      results[i] = chaos::run_episode(specs[i]);
      meter.done_one();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < jobs; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  meter.finish();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  long long steps = 0;
  int falls = 0, failing = 0;
  double deepest = 0, gain = 0;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const auto& r = results[i];
    steps += r.steps;
    falls += r.falls;
    deepest = std::max(deepest, r.deepest_below_terrain_m);
    gain = std::max(gain, r.largest_coasting_gain_j);
    if (r.violations.empty()) continue;
    ++failing;
    std::cout << "FAIL " << specs[i].track << " " << specs[i].vehicle << " seed " << specs[i].seed
              << " kind " << int(specs[i].kind) << ":";
    for (const auto& v : r.violations) std::cout << " " << v << ";";
    std::cout << "\n";
  }
  std::cout << specs.size() << " episodes, " << steps << " steps (" << double(steps) / 240 / 3600
            << " simulated hours) in " << wall << " s; " << falls << " falls, all reset; deepest "
            << deepest * 100 << " cm below the terrain; largest coasting gain " << gain << " J; "
            << failing << " episodes broke a rule\n";
  return failing ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  return singletrack::run_program(run, argc, argv);
}
