// Batch throughput and headless real-time factors (the autopilot issue's figures):
//   BM_Batch/1, /2: the same set of scenarios through run_batch with 1 and 2 threads
//     (scenarios per second; the scaling ratio is /2 over /1, measured in the same run);
//   BM_AutopilotLap/<track, vehicle>: a full autopilot lap (or the open track to its finish)
//     headless: simulated seconds per wall second.
// Run by hand: build/batch_bench (docs/PERFORMANCE.md).
#include <benchmark/benchmark.h>

#include "singletrack/batch.hpp"
#include "singletrack/content_paths.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"
#include "test_support.hpp"

namespace singletrack {
namespace {

// Eight short runs of both vehicles on procedural and content tracks: what a sweep is made of.
std::vector<std::string> batch_scenarios() {
  std::vector<std::string> out;
  for (int i = 0; i < 4; ++i) {
    std::string bicycle = "track = \"flat:size_m=600\"\nvehicle = \"bicycle\"\n";
    bicycle += "duration_s = 20.0\n[start]\nspeed_mps = " + std::to_string(4 + i);
    bicycle += "\n[[input]]\nt = 0.0\nthrottle = 0.5\nlean_deg = " + std::to_string(5 * i) + "\n";
    out.push_back(bicycle);
    std::string motocross = "track = \"incline:grade_pct=" + std::to_string(2 + i);
    motocross += ",size_m=800\"\nvehicle = \"motocross\"\nduration_s = 20.0\n";
    motocross += "[[input]]\nt = 0.0\nthrottle = 0.3\n";
    out.push_back(motocross);
  }
  return out;
}

void BM_Batch(benchmark::State& state) {
  test::TempDir dir;
  std::vector<BatchJob> jobs;
  const auto texts = batch_scenarios();
  for (std::size_t i = 0; i < texts.size(); ++i) {
    std::string name = "s";  // appended: GCC 12 warns falsely on "literal" + std::string
    name.append(std::to_string(i)).append(".toml");
    const auto path = dir / name;
    test::write_file(path, texts[i]);
    jobs.push_back({path, {}, {}, {}});
  }
  const int threads = int(state.range(0));
  for (auto _ : state) {
    const auto results = run_batch(jobs, threads);
    for (const auto& r : results)
      if (r.exit_code != 0) state.SkipWithError(r.error.c_str());
    benchmark::DoNotOptimize(results);
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(jobs.size()));
  state.counters["scenarios_per_s"] =
      benchmark::Counter(double(jobs.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Batch)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// One lap: the run ends at the first "lap" or "finish" event (or the duration).
void BM_AutopilotLap(benchmark::State& state, const char* track, const char* vehicle, double speed,
                     double duration) {
  std::string text = "track = \"";
  text.append(track).append("\"\nvehicle = \"").append(vehicle).append("\"\nduration_s = ");
  text.append(std::to_string(duration)).append("\n[autopilot]\nspeed_mps = ");
  text.append(std::to_string(speed)).append("\n");
  const Scenario s = parse_scenario_text(text, "bench");
  double simulated = 0;
  for (auto _ : state) {
    state.PauseTiming();  // the track's load and the world's build are not the lap
    Simulation sim(s);
    sim.step();
    state.ResumeTiming();
    std::size_t seen = 0;
    bool done = false;
    while (!sim.done() && !done) {
      sim.step();
      for (; seen < sim.events().size(); ++seen)
        done = done || sim.events()[seen].type == "lap" || sim.events()[seen].type == "finish";
    }
    simulated += sim.time_s();
  }
  state.counters["simulated_s"] = simulated / double(state.iterations());
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_AutopilotLap, velodrome_bicycle, "velodrome", "bicycle", 14.0, 120.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_AutopilotLap, mountain_road_bicycle, "mountain_road", "bicycle", 12.0, 400.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_AutopilotLap, mountain_road_motocross, "mountain_road", "motocross", 8.0,
                  400.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_AutopilotLap, offroad_motocross, "offroad", "motocross", 10.0, 400.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// The game bike the preset replaced (prescribed bars, two bodies fewer): the free machine's cost
// against it in the same run (docs/PERFORMANCE.md).
BENCHMARK_CAPTURE(BM_AutopilotLap, offroad_motocross_prescribed, "offroad", "motocross_prescribed",
                  10.0, 400.0)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace singletrack

BENCHMARK_MAIN();
