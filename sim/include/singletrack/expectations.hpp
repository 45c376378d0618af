// Expectations beside a scenario (the regression suite, tests/regression/): an [expect] table in
// the scenario file states ranges for the summary's figures, events required or forbidden,
// bounds of telemetry columns over time windows, and a golden trace to stay near. The format is
// docs/REGRESSION.md.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"
#include "singletrack/telemetry_csv.hpp"

namespace singletrack {

struct ValueRange {
  double min = 0, max = 0;
};

// Bounds of a telemetry column over rows with from_s <= t <= to_s.
struct WindowExpectation {
  std::string column;
  double from_s = 0, to_s = 0;
  std::optional<double> min, max;                  // every row
  std::optional<double> reaches_min, reaches_max;  // some row at or below / at or above
  std::optional<ValueRange> mean;                  // the window's mean
  std::string why;                                 // what it protects (printed with a failure)
};

struct GoldenExpectation {
  std::filesystem::path file;                              // the committed telemetry CSV
  double tolerance = 0;                                    // absolute, for every numeric column
  std::vector<std::pair<std::string, double>> tolerances;  // per column
  std::vector<std::string> ignore;                         // columns not compared
};

struct Expectations {
  std::vector<std::pair<std::string, ValueRange>> summary;  // figure name -> range
  std::vector<std::string> required_events, forbidden_events;
  std::vector<std::pair<std::string, ValueRange>> event_counts;
  std::vector<WindowExpectation> windows;
  std::optional<GoldenExpectation> golden;
};

struct CheckCase {
  Scenario scenario;
  Expectations expect;
};

// A scenario file with an [expect] table: the table is taken out and read, the rest is the
// scenario. Throws InputError naming the file and key.
CheckCase load_check_case(const std::filesystem::path& file,
                          const std::vector<std::string>& assignments = {});

// The summary's figures by name (the results table's and [expect.summary]'s): duration_s,
// steps, distance_m, max_speed_mps, final_x/y/z, final_speed_mps, laps, best_lap_s,
// lap_length_m, falls, finish_s (NaN where there is none).
std::vector<std::pair<std::string, double>> summary_figures(const RunSummary& summary);

struct CheckReport {
  bool passed = true;
  std::vector<std::string> lines;  // one per expectation: "ok   ..." or "FAIL ..."
  std::vector<ColumnDiff> golden_diffs;
};

// Holds a run to its expectations. `telemetry` is the run's CSV read back (for windows and
// the golden trace).
CheckReport check_run(const Expectations& expect, const RunSummary& summary,
                      const TelemetryTable& telemetry);

}  // namespace singletrack
