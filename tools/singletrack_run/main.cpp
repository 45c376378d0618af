// singletrack-run: runs a scenario headless and writes its telemetry and summary.
//
//   singletrack-run SCENARIO.toml [--out telemetry.csv] [--summary summary.json] [--set
//   KEY=VALUE]...
//
// Exit status: 0 success, 2 bad input ("error: FILE: KEY: reason" on stderr), 1 internal failure.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>

#include "singletrack/error.hpp"
#include "singletrack/program.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"Singletrack headless scenario runner"};
  std::string scenario_path, out_path, summary_path;
  std::vector<std::string> sets;
  bool quiet = false;
  app.add_option("scenario", scenario_path, "scenario file (TOML)")->required();
  app.add_option("--out", out_path, "telemetry CSV to write");
  app.add_option("--summary", summary_path, "summary JSON to write");
  app.add_option("--set", sets, "override a scenario key: KEY=VALUE (repeatable)");
  app.add_flag("-q,--quiet", quiet, "do not print the summary");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  const singletrack::Scenario scenario = singletrack::load_scenario(scenario_path, sets);
  std::ofstream csv;
  std::unique_ptr<singletrack::CsvTelemetry> sink;
  if (!out_path.empty()) {
    csv.open(out_path, std::ios::binary | std::ios::trunc);
    if (!csv) throw singletrack::InputError(out_path, "--out", "cannot open for writing");
    sink = std::make_unique<singletrack::CsvTelemetry>(csv);
  }
  const singletrack::RunSummary summary = singletrack::run_scenario(scenario, sink.get());
  if (sink) {
    csv.flush();
    if (!csv) throw singletrack::InputError(out_path, "--out", "write failed");
  }
  const std::string json = singletrack::summary_json(summary);
  if (!summary_path.empty()) {
    std::ofstream out(summary_path, std::ios::binary | std::ios::trunc);
    out << json;
    if (!out) throw singletrack::InputError(summary_path, "--summary", "cannot write");
  }
  if (!quiet) std::cout << json;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return singletrack::run_program(run, argc, argv);
}
