// singletrack-run: runs scenarios headless and writes their telemetry and summaries.
//
//   singletrack-run SCENARIO.toml [--out telemetry.csv] [--summary summary.json]
//                   [--set KEY=VALUE]... [--record run.replay]
//   singletrack-run --replay run.replay [--force] [--out telemetry.csv] [--summary s.json]
//   singletrack-run --jobs N --out-dir DIR A.toml B.toml ...       (DIR/A.csv, DIR/A.json, ...)
//   singletrack-run SCENARIO.toml --sweep KEY=a:b:n [--sweep ...] [--jobs N]
//                   [--results results.csv] [--out-dir DIR]
//   singletrack-run --check CASE.toml [--update-golden] [--plot-dir DIR]   (exit 1: not met)
//   singletrack-run --diff A.csv B.csv [--tolerance COL=TOL]... [--default-tolerance T]
//
// Exit status: 0 success, 2 bad input ("error: FILE: KEY: reason" on stderr), 1 internal failure.
#include <charconv>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "program_cli.hpp"
#include "progress.hpp"
#include "singletrack/batch.hpp"
#include "singletrack/error.hpp"
#include "singletrack/expectations.hpp"
#include "singletrack/number_format.hpp"
#include "singletrack/program.hpp"
#include "singletrack/replay.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"
#include "singletrack/vehicle.hpp"

namespace {

namespace fs = std::filesystem;
using namespace singletrack;

struct Options {
  std::vector<std::string> scenarios;
  std::string out_path, summary_path, record_path, replay_path, out_dir, results_path, plot_dir;
  std::string shard;  // "K/N": run only the K-th of N slices of a batch or sweep
  std::vector<std::string> sets, sweeps, diff, tolerances;
  double default_tolerance = 0;
  int jobs = 1;
  bool quiet = false, force = false, check = false, update_golden = false, list_params = false;
  bool progress = false;  // --progress: show it even when stderr is not a terminal
};

// The plot tool beside this program (the build puts them in one folder), else on PATH.
std::string plot_tool() {
  if (const char* env = std::getenv("SINGLETRACK_PLOT_TOOL")) return env;
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && fs::exists(self.parent_path() / "plot_telemetry", ec))
    return (self.parent_path() / "plot_telemetry").string();
  return "plot_telemetry";
}

std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

// A failing case's plots: this run against its golden trace where there is one.
void plot_failure(const Options& o, const CheckCase& c, const std::string& csv) {
  const char* env = std::getenv("SINGLETRACK_PLOT_DIR");
  const std::string base = !o.plot_dir.empty() ? o.plot_dir : env ? env : "";
  if (base.empty()) return;
  const std::string stem = fs::path(o.scenarios.front()).stem().string();
  const fs::path dir = fs::path(base) / stem;
  fs::create_directories(dir);
  const fs::path run_csv = dir / "run.csv";
  std::ofstream(run_csv, std::ios::binary) << csv;
  std::string cmd = shell_quoted(plot_tool()) + " " + shell_quoted(run_csv.string());
  if (c.expect.golden && fs::exists(c.expect.golden->file))
    cmd += " " + shell_quoted(c.expect.golden->file.string()) + " --label run --label golden";
  cmd += " --track " + shell_quoted(c.scenario.track) + " --out-dir " + shell_quoted(dir.string()) +
         " -q";
  const int rc = std::system(cmd.c_str());
  if (rc == 0)
    std::cout << "plots: " << dir.string() << "/*.png\n";
  else
    std::cout << "plots: not made (" << cmd << " exited " << rc << ")\n";
}

int run_check(const Options& o) {
  if (o.scenarios.size() != 1) throw InputError("command line", "--check", "takes one case file");
  const CheckCase c = load_check_case(o.scenarios.front(), o.sets);
  std::ostringstream csv;
  CsvTelemetry sink(csv);
  const RunSummary summary = run_scenario(c.scenario, &sink);
  if (o.update_golden) {
    if (!c.expect.golden)
      throw InputError(o.scenarios.front(), "expect.golden", "--update-golden: the case has none");
    fs::create_directories(c.expect.golden->file.parent_path());
    std::ofstream out(c.expect.golden->file, std::ios::binary | std::ios::trunc);
    out << csv.str();
    if (!out) throw InputError(c.expect.golden->file.string(), "file", "cannot write");
    std::cout << "wrote " << c.expect.golden->file.string() << "\n";
  }
  const TelemetryTable table = parse_telemetry_csv(csv.str(), o.scenarios.front() + " (this run)");
  const CheckReport report = check_run(c.expect, summary, table);
  int failed = 0;
  for (const std::string& line : report.lines) {
    failed += line.rfind("FAIL", 0) == 0;
    if (!o.quiet || line.rfind("FAIL", 0) == 0) std::cout << line << "\n";
  }
  if (report.passed) {
    std::cout << "PASS " << o.scenarios.front() << " (" << report.lines.size()
              << " expectations)\n";
    return 0;
  }
  std::cout << "FAIL " << o.scenarios.front() << ": " << failed << " of " << report.lines.size()
            << " expectations not met\n";
  plot_failure(o, c, csv.str());
  return 1;
}

int run_diff(const Options& o) {
  const TelemetryTable a = read_telemetry_csv(o.diff[0]), b = read_telemetry_csv(o.diff[1]);
  std::vector<std::pair<std::string, double>> tols;
  for (const std::string& t : o.tolerances) {
    const auto eq = t.find('=');
    double v = -1;
    if (eq != std::string::npos) {
      const std::string num = t.substr(eq + 1);
      const auto r = std::from_chars(num.data(), num.data() + num.size(), v);
      if (r.ec != std::errc() || r.ptr != num.data() + num.size()) v = -1;
    }
    if (!(v >= 0)) throw InputError("--tolerance", t, "expected COLUMN=TOLERANCE (>= 0)");
    tols.emplace_back(t.substr(0, eq), v);
  }
  int moved = 0;
  for (const ColumnDiff& d : diff_telemetry(a, b, tols, o.default_tolerance)) {
    if (!d.moved) continue;
    ++moved;
    std::cout << "moved " << d.column << " from t = " << io::format_double(d.first_t) << ": "
              << (d.note.empty() ? "max |diff| " + io::format_double(d.max_abs_diff) : d.note)
              << " at t = " << io::format_double(d.at_t) << " (tolerance "
              << io::format_double(d.tolerance) << ")\n";
  }
  std::cout << (moved ? std::to_string(moved) + " columns moved" : "no column moved") << "\n";
  return moved ? 1 : 0;
}

void write_json(const std::string& path, const std::string& json) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << json;
  if (!out) throw InputError(path, "--summary", "cannot write");
}

// --out: the telemetry file, or no sink without one.
class CsvOut {
 public:
  explicit CsvOut(const std::string& path) : path_(path) {
    if (path.empty()) return;
    file_.open(path, std::ios::binary | std::ios::trunc);
    if (!file_) throw InputError(path, "--out", "cannot open for writing");
    sink_ = std::make_unique<CsvTelemetry>(file_);
  }
  TelemetrySink* sink() { return sink_.get(); }
  void finish() {
    if (!sink_) return;
    file_.flush();
    if (!file_) throw InputError(path_, "--out", "write failed");
  }

 private:
  std::string path_;
  std::ofstream file_;
  std::unique_ptr<CsvTelemetry> sink_;
};

int run_one(const Options& o) {
  const Scenario scenario = load_scenario(o.scenarios.front(), o.sets);
  CsvOut csv(o.out_path);
  ReplayRecorder recorder;
  const RunSummary summary =
      run_scenario(scenario, csv.sink(), o.record_path.empty() ? nullptr : &recorder);
  csv.finish();
  if (!o.record_path.empty()) save_replay(recorder.replay(), o.record_path);
  const std::string json = summary_json(summary);
  if (!o.summary_path.empty()) write_json(o.summary_path, json);
  if (!o.quiet) std::cout << json;
  return 0;
}

int run_replay_file(const Options& o) {
  const Replay replay = load_replay(o.replay_path);
  CsvOut csv(o.out_path);
  const ReplayOutcome r = run_replay(replay, o.replay_path, csv.sink(), o.force);
  csv.finish();
  for (const std::string& m : r.mismatches)
    std::cerr << "warning: " << o.replay_path << ": forced past a mismatch: " << m << "\n";
  const std::string json = summary_json(r.summary);
  if (!o.summary_path.empty()) write_json(o.summary_path, json);
  if (!o.quiet) std::cout << json;
  std::cerr << o.replay_path << ": " << r.hashes_checked << " state hashes checked, "
            << r.hashes_differing << " differ" << (r.mismatches.empty() ? "" : " (forced)") << "\n";
  if (r.hashes_differing > 0 && r.mismatches.empty()) {
    std::cerr << "error: " << o.replay_path << ": the run diverged from its recording at step "
              << r.first_divergence_step
              << " (t = " << double(r.first_divergence_step) / replay.header.step_hz << " s)\n";
    return 1;
  }
  return 0;
}

int report(const std::vector<BatchResult>& results, const std::vector<std::string>& names) {
  int code = 0;
  for (std::size_t i = 0; i < results.size(); ++i)
    if (results[i].exit_code != 0) {
      std::cerr << "error: " << names[i] << ": " << results[i].error << "\n";
      code = std::max(code, results[i].exit_code);
    }
  return code;
}

Shard shard_of(const Options& o) {
  return o.shard.empty() ? Shard{} : parse_shard(o.shard);
}

// Progress on a terminal (or asked for), never with --quiet.
bool show_progress(const Options& o) {
  return !o.quiet && (o.progress || stderr_is_terminal());
}

int run_many(const Options& o) {
  if (o.out_dir.empty())
    throw InputError("command line", "--out-dir",
                     "several scenarios need a folder for their outputs");
  fs::create_directories(o.out_dir);
  std::vector<BatchJob> jobs;
  std::vector<std::string> names;
  for (const std::string& s : o.scenarios) {
    const std::string stem = fs::path(s).stem().string();
    if (std::find(names.begin(), names.end(), stem) != names.end())
      throw InputError(s, "scenario",
                       "two scenarios named '" + stem + "' would write the same files");
    names.push_back(stem);
    jobs.push_back(
        {s, o.sets, fs::path(o.out_dir) / (stem + ".csv"), fs::path(o.out_dir) / (stem + ".json")});
  }
  // A scheduler's slice: the K-th of N runs of the scenarios, in their order.
  const auto [first, last] = shard_range(jobs.size(), shard_of(o));
  jobs = std::vector<BatchJob>(jobs.begin() + std::ptrdiff_t(first),
                               jobs.begin() + std::ptrdiff_t(last));
  names = std::vector<std::string>(names.begin() + std::ptrdiff_t(first),
                                   names.begin() + std::ptrdiff_t(last));
  ProgressMeter meter(jobs.size(), "runs", show_progress(o));
  const auto results = run_batch(jobs, o.jobs, [&] { meter.done_one(); });
  meter.finish();
  if (!o.quiet)
    for (std::size_t i = 0; i < results.size(); ++i)
      if (results[i].exit_code == 0) std::cout << names[i] << ": ok\n";
  return report(results, names);
}

int run_sweep(const Options& o) {
  if (o.scenarios.size() != 1) throw InputError("command line", "--sweep", "takes one scenario");
  std::vector<SweepAxis> axes;
  for (const std::string& s : o.sweeps) axes.push_back(parse_sweep(s));
  const auto grid = sweep_grid(axes);
  const fs::path scenario = o.scenarios.front();
  if (!o.out_dir.empty()) fs::create_directories(o.out_dir);
  std::vector<BatchJob> jobs;
  std::vector<std::string> names;
  // A scheduler's slice of the grid (all of it without --shard); runs keep their grid index in
  // their names, so the slices' files and rows never collide and concatenate in order.
  const auto [first, last] = shard_range(grid.size(), shard_of(o));
  const std::vector<std::vector<double>> points(grid.begin() + std::ptrdiff_t(first),
                                                grid.begin() + std::ptrdiff_t(last));
  for (std::size_t i = first; i < last; ++i) {
    std::vector<std::string> sets = o.sets;
    for (const std::string& a : sweep_assignments(axes, grid[i])) sets.push_back(a);
    const std::string name = scenario.stem().string() + "_" + std::to_string(i);
    names.push_back(name);
    BatchJob job{scenario, sets, {}, {}};
    if (!o.out_dir.empty()) {
      job.csv = fs::path(o.out_dir) / (name + ".csv");
      job.json = fs::path(o.out_dir) / (name + ".json");
    }
    jobs.push_back(std::move(job));
  }
  ProgressMeter meter(jobs.size(), "runs", show_progress(o));
  const auto results = run_batch(jobs, o.jobs, [&] { meter.done_one(); });
  meter.finish();
  const std::string table = !o.results_path.empty() ? o.results_path
                            : !o.out_dir.empty()    ? (fs::path(o.out_dir) / "results.csv").string()
                                                    : "";
  if (table.empty()) {
    write_results_table(std::cout, axes, points, names, results);
  } else {
    std::ofstream out(table, std::ios::binary | std::ios::trunc);
    write_results_table(out, axes, points, names, results);
    if (!out) throw InputError(table, "--results", "cannot write");
    if (!o.quiet) std::cout << table << ": " << results.size() << " runs\n";
  }
  return report(results, names);
}

int run(int argc, char** argv) {
  CLI::App app{"Singletrack headless scenario runner"};
  singletrack::standard_cli(app, "singletrack-run");
  Options o;
  // The modes, each its own group in --help: run (one scenario or several), batch and sweep,
  // replay, check a regression case, diff two telemetry files; and what goes with all.
  const std::string run_mode = "Run a scenario (one, or several with --out-dir)";
  const std::string batch_mode = "Batch and sweep";
  const std::string replay_mode = "Replay";
  const std::string check_mode = "Regression check";
  const std::string diff_mode = "Diff two telemetry files";
  app.add_option("scenario", o.scenarios, "scenario files (TOML)")->group(run_mode);
  app.add_option("--out", o.out_path, "telemetry CSV to write (one scenario)")->group(run_mode);
  app.add_option("--summary", o.summary_path, "summary JSON to write (one scenario)")
      ->group(run_mode);
  app.add_option("--set", o.sets, "override a scenario key: KEY=VALUE (repeatable)")
      ->group(run_mode);
  app.add_option("--record", o.record_path, "record the run's replay to this file")
      ->group(run_mode);
  app.add_option("--jobs", o.jobs, "scenarios run at once (threads)")
      ->check(CLI::Range(1, 1024))
      ->group(batch_mode);
  app.add_option("--out-dir", o.out_dir, "folder for each run's CSV and JSON (several scenarios)")
      ->group(batch_mode);
  app.add_option("--sweep", o.sweeps, "parameter grid axis KEY=FROM:TO:COUNT (repeatable)")
      ->group(batch_mode);
  app.add_option("--results", o.results_path, "the sweep's results table (CSV)")->group(batch_mode);
  app.add_option("--shard", o.shard,
                 "K/N: run only the K-th of N slices of the batch or sweep (a Slurm array task, "
                 "a GNU parallel job); the slices' result rows in K order make the whole table")
      ->group(batch_mode);
  app.add_flag("--progress", o.progress,
               "show done/total, rate and time left even when stderr is not a terminal")
      ->group(batch_mode);
  app.add_option("--replay", o.replay_path, "re-simulate a replay file")->group(replay_mode);
  app.add_flag("--force", o.force, "replay even if the header does not match the content")
      ->group(replay_mode);
  app.add_flag("--check", o.check, "run a regression case and hold it to its [expect] table")
      ->group(check_mode);
  app.add_flag("--update-golden", o.update_golden, "with --check: rewrite the case's golden trace")
      ->group(check_mode);
  app.add_option("--plot-dir", o.plot_dir, "with --check: plots of a failing case go here")
      ->group(check_mode);
  app.add_option("--diff", o.diff, "which columns of telemetry B moved from A")
      ->expected(2)
      ->group(diff_mode);
  app.add_option("--tolerance", o.tolerances, "with --diff: COLUMN=TOLERANCE (repeatable)")
      ->group(diff_mode);
  app.add_option("--default-tolerance", o.default_tolerance, "with --diff: for other columns")
      ->check(CLI::NonNegativeNumber)
      ->group(diff_mode);
  app.add_flag("-q,--quiet", o.quiet, "print nothing but failures (no summary, no progress)");
  app.add_flag("--list-params", o.list_params,
               "print every vehicle-file parameter (key, unit, range, live, summary name) as "
               "Markdown");
  app.footer(
      "Examples:\n"
      "  singletrack-run content/scenarios/default.toml --out run.csv --summary run.json\n"
      "  singletrack-run lap.toml --set autopilot.speed_mps=9 --record lap.replay\n"
      "  singletrack-run a.toml b.toml --jobs 2 --out-dir runs/\n"
      "  singletrack-run lap.toml --sweep params.steering.cs=20:60:5 --results sweep.csv\n"
      "  singletrack-run lap.toml --sweep start.speed_mps=4:12:99 --shard 3/8 --results r3.csv\n"
      "  singletrack-run --replay lap.replay --out again.csv\n"
      "  singletrack-run --check tests/regression/bicycle_steady_turn.toml\n"
      "  singletrack-run --diff a.csv b.csv --tolerance speed_mps=1e-6");
  if (const auto stop = singletrack::parse_cli(app, argc, argv)) return *stop;
  const bool single_out = !o.out_path.empty() || !o.summary_path.empty();
  if (o.list_params) {
    std::cout << vehicle_parameter_table_markdown();
    return 0;
  }
  if (!o.shard.empty() && (!o.diff.empty() || o.check || !o.replay_path.empty()))
    throw InputError("command line", "--shard", "slices a sweep or several scenarios");
  if (!o.diff.empty()) return run_diff(o);
  if (o.check) return run_check(o);
  if (o.update_golden) throw InputError("command line", "--update-golden", "goes with --check");
  if (!o.replay_path.empty()) {
    if (!o.scenarios.empty() || !o.sweeps.empty() || !o.record_path.empty())
      throw InputError("command line", "--replay", "takes no scenario, --sweep or --record");
    return run_replay_file(o);
  }
  if (o.scenarios.empty()) throw InputError("singletrack-run", "scenario", "no scenario given");
  if (!o.sweeps.empty()) {
    if (single_out || !o.record_path.empty())
      throw InputError("command line", "--sweep",
                       "writes a results table: use --results/--out-dir");
    return run_sweep(o);
  }
  if (!o.shard.empty() && o.scenarios.size() < 2) {
    parse_shard(o.shard);  // a malformed K/N is named as such first
    throw InputError("command line", "--shard", "slices a sweep or several scenarios");
  }
  if (o.scenarios.size() > 1 || !o.out_dir.empty()) {
    if (single_out || !o.record_path.empty())
      throw InputError(
          "--out-dir", "--out-dir",
          "several scenarios write DIR/NAME.csv and .json: no --out/--summary/--record");
    return run_many(o);
  }
  return run_one(o);
}

}  // namespace

int main(int argc, char** argv) {
  return singletrack::run_program(run, argc, argv);
}
