// Batch runs and parameter sweeps: many scenarios, each in its own freshly built world, on a
// pool of threads; the results do not depend on the thread count or the order of completion.
#pragma once

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "singletrack/simulation.hpp"

namespace singletrack {

struct BatchJob {
  std::filesystem::path scenario;        // the scenario file, or, with scenario_text, its folder
  std::vector<std::string> assignments;  // --set KEY=VALUE over it
  std::filesystem::path csv;             // telemetry to write ("" for none)
  std::filesystem::path json;            // summary to write ("" for none)
  // The scenario as TOML text instead of a file (a Python dict's), named scenario_name in errors.
  std::optional<std::string> scenario_text = std::nullopt;
  std::string scenario_name = {};
  bool keep_telemetry = false;  // the telemetry CSV in BatchResult::telemetry_csv
};

struct BatchResult {
  int exit_code = 0;  // 0 ran, 2 bad input, 1 internal failure (run_program's convention)
  std::string error;  // the message, when not 0
  RunSummary summary;
  std::string telemetry_csv;  // with keep_telemetry
};

// Runs every job, `threads` at a time; results in the jobs' order. `on_done` (if given) is
// called from the worker threads as each job ends (a progress meter: it must be thread-safe).
std::vector<BatchResult> run_batch(const std::vector<BatchJob>& jobs, int threads,
                                   const std::function<void()>& on_done = {});

// One axis of a sweep, "KEY=a:b:n": n values from a to b, evenly spaced, both ends included.
struct SweepAxis {
  std::string key;
  double from = 0, to = 0;
  int count = 1;
  double value(int i) const;
};
SweepAxis parse_sweep(const std::string& spec);  // throws InputError("--sweep", spec, why)
// Every combination of the axes' values (the first axis varying slowest).
std::vector<std::vector<double>> sweep_grid(const std::vector<SweepAxis>& axes);
// "KEY=VALUE" for one grid point.
std::vector<std::string> sweep_assignments(const std::vector<SweepAxis>& axes,
                                           const std::vector<double>& point);

// One slice of a batch or sweep for a scheduler's task (singletrack-run --shard K/N, a Slurm
// array's task K of N): the K-th of N contiguous runs of the jobs, 1 <= K <= N. Slices cover
// every job once, in order, so the shards' result rows concatenated in K order are the whole
// run's table.
struct Shard {
  long long index = 1;  // K
  long long count = 1;  // N
};
Shard parse_shard(const std::string& spec);  // "K/N"; throws InputError("command line", ...)
// The jobs [first, last) of `total` that shard holds (empty where N exceeds the jobs).
std::pair<std::size_t, std::size_t> shard_range(std::size_t total, const Shard& shard);

// The results table: one row per run, the swept values then the summary figures
// (docs/SCENARIOS.md lists the columns). Numbers in shortest round-trip form.
void write_results_table(std::ostream& out, const std::vector<SweepAxis>& axes,
                         const std::vector<std::vector<double>>& points,
                         const std::vector<std::string>& names,
                         const std::vector<BatchResult>& results);

}  // namespace singletrack
