// plot_telemetry: telemetry CSVs to PNG plots through gnuplot -- speed (and the autopilot's
// target), roll against the target roll, steer, power / available power / fatigue over time,
// and the path drawn on the track's heightmap with the events marked. Given two CSVs, each plot
// compares them (the regression suite's failure output: this run against its golden trace).
//
//   plot_telemetry RUN.csv [OTHER.csv] --out-dir DIR [--track TRACK] [--label A --label B] [-q]
//
// Writes DIR/speed.png, roll.png, steer.png, power.png, path.png (those whose columns the runs
// have) and the data and gnuplot script that made them (DIR/data/, DIR/plots.gp).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>

#include "program_cli.hpp"
#include "singletrack/error.hpp"
#include "singletrack/number_format.hpp"
#include "singletrack/program.hpp"
#include "singletrack/telemetry_csv.hpp"
#include "singletrack/track.hpp"

namespace {

namespace fs = std::filesystem;
using namespace singletrack;

// The heightmap behind the path plot is thinned to at most this many samples a side: a plot
// is ~1000 pixels wide and gnuplot draws each sample as a pixel.
constexpr int kBackgroundSide = 400;

struct Run {
  TelemetryTable table;
  std::string label;
  fs::path data;  // the columns gnuplot reads, whitespace separated
};

const std::vector<std::string> kPlotted = {"t",
                                           "x",
                                           "y",
                                           "speed_mps",
                                           "target_speed_mps",
                                           "roll_deg",
                                           "lean_target_deg",
                                           "steer_deg",
                                           "power_w",
                                           "available_power_w",
                                           "fatigue"};

bool has(const Run& r, const std::string& column) {
  return r.table.index(column) >= 0;
}

// Column number (1-based) of `column` in a run's data file, 0 if it has none.
int data_column(const Run& r, const std::string& column) {
  int k = 0;
  for (const std::string& c : kPlotted)
    if (has(r, c)) {
      ++k;
      if (c == column) return k;
    }
  return 0;
}

void write_data(Run& r, const fs::path& dir, int n) {
  r.data = dir / ("run" + std::to_string(n) + ".dat");
  std::ofstream out(r.data);
  std::vector<std::vector<double>> cols;
  for (const std::string& c : kPlotted)
    if (has(r, c)) cols.push_back(r.table.numbers(c));
  for (std::size_t i = 0; i < r.table.rows.size(); ++i) {
    for (std::size_t j = 0; j < cols.size(); ++j)
      out << (j ? " " : "") << (std::isfinite(cols[j][i]) ? io::format_double(cols[j][i]) : "NaN");
    out << '\n';
  }
  // The events, one per line at the row they came in: x y t type.
  std::ofstream ev(dir / ("run" + std::to_string(n) + "_events.dat"));
  const int e = r.table.index("event");
  if (e < 0 || !has(r, "x")) return;
  const auto x = r.table.numbers("x"), y = r.table.numbers("y"), t = r.table.numbers("t");
  for (std::size_t i = 0; i < r.table.rows.size(); ++i) {
    std::string types = r.table.rows[i][std::size_t(e)];
    if (types.empty()) continue;
    std::replace(types.begin(), types.end(), ';', ',');
    std::replace(types.begin(), types.end(), '"', '\'');
    // Laps and checkpoints crowd a long run's plot: marked, not named.
    const bool routine = types == "checkpoint" || types == "takeoff" || types == "landing";
    ev << io::format_double(x[i]) << ' ' << io::format_double(y[i]) << ' '
       << io::format_double(t[i]) << " \"" << (routine ? "" : types) << "\"\n";
  }
}

// A gnuplot single-quoted string: quotes doubled; a line break (which would end the command)
// shown as a space, as a title could not show it anyway.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char ch : s)
    out += ch == '\'' ? std::string("''") : ch == '\n' || ch == '\r' ? " " : std::string(1, ch);
  return out + "'";
}
std::string quoted(const fs::path& p) {
  return quoted(p.string());
}

// One time plot: `series` are (column, title, axis) of every run.
bool time_plot(std::ostream& gp, const std::vector<Run>& runs, const fs::path& png,
               const std::string& title, const std::string& ylabel,
               const std::vector<std::tuple<std::string, std::string, bool>>& series,
               const std::string& y2label = "") {
  std::vector<std::string> parts;
  for (std::size_t r = 0; r < runs.size(); ++r)
    for (std::size_t s = 0; s < series.size(); ++s) {
      const auto& [column, name, y2] = series[s];
      const int c = data_column(runs[r], column);
      if (c == 0) continue;
      const std::string label = runs.size() > 1 ? name + " (" + runs[r].label + ")" : name;
      parts.push_back(quoted(runs[r].data) + " using 1:" + std::to_string(c) +
                      (y2 ? " axes x1y2" : "") + " with lines lw 2 dt " + std::to_string(r + 1) +
                      " lc " + std::to_string(int(s) + 1) + " title " + quoted(label));
    }
  if (parts.empty()) return false;
  gp << "set output " << quoted(png) << "\nset title '" << title << "'\nset xlabel 't, s'\n"
     << "set ylabel '" << ylabel << "'\n";
  if (!y2label.empty())
    gp << "set y2label '" << y2label << "'\nset y2tics\nset ytics nomirror\n";
  else
    gp << "unset y2label\nunset y2tics\nset ytics mirror\n";
  gp << "plot ";
  for (std::size_t i = 0; i < parts.size(); ++i) gp << (i ? ", \\\n     " : "") << parts[i];
  gp << "\n";
  return true;
}

bool path_plot(std::ostream& gp, const std::vector<Run>& runs, const fs::path& png,
               const fs::path& data_dir, const std::string& track_spec, bool quiet) {
  if (!std::all_of(runs.begin(), runs.end(),
                   [](const Run& r) { return has(r, "x") && has(r, "y"); }))
    return false;
  std::string background;
  if (!track_spec.empty()) {
    const Track track = resolve_track(track_spec, ".", "--track", "--track");
    const Heightmap& hm = track.heightmap;
    const int step = std::max(1, std::max(hm.width(), hm.height()) / kBackgroundSide);
    const fs::path file = data_dir / "heightmap.dat";
    std::ofstream out(file);
    for (int r = 0; r < hm.height(); r += step) {
      for (int c = 0; c < hm.width(); c += step)
        out << io::format_double(hm.origin_x() + c * hm.cell_m()) << ' '
            << io::format_double(hm.origin_y() + r * hm.cell_m()) << ' '
            << io::format_double(hm.sample(c, r)) << '\n';
      out << '\n';
    }
    background = quoted(file) + " using 1:2:3 with image notitle";
    if (!quiet)
      std::cout << "path plot over " << track.name << " (" << hm.width() << "x" << hm.height()
                << " samples, every " << step << ")\n";
  }
  gp << "set output " << quoted(png) << "\nset title 'path and events'\nset xlabel 'x, m'\n"
     << "set ylabel 'y, m'\nunset y2label\nunset y2tics\nset ytics mirror\nset size ratio -1\n"
     << "set palette gray\nset cblabel 'height, m'\n";
  gp << "plot ";
  bool first = true;
  if (!background.empty()) gp << background, first = false;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::string ev = quoted(data_dir / ("run" + std::to_string(r) + "_events.dat"));
    gp << (first ? "" : ", \\\n     ") << quoted(runs[r].data) << " using "
       << data_column(runs[r], "x") << ":" << data_column(runs[r], "y") << " with lines lw 2 dt "
       << r + 1 << " lc " << r + 1 << " title " << quoted(runs[r].label) << ", \\\n     " << ev
       << " using 1:2 with points pt 7 ps 1.2 lc " << r + 1 << " title "
       << quoted("events (" + runs[r].label + ")") << ", \\\n     " << ev
       << " using 1:2:4 with labels offset 1,1 font ',9' notitle";
    first = false;
  }
  gp << "\nset size noratio\nunset cblabel\n";
  return true;
}

int run(int argc, char** argv) {
  CLI::App app{"Telemetry CSVs to PNG plots (gnuplot)"};
  singletrack::standard_cli(app, "plot_telemetry");
  std::vector<std::string> files, labels;
  std::string out_dir, track;
  int width = 1200, height = 700;
  bool quiet = false;
  app.add_option("telemetry", files, "one telemetry CSV, or two to compare")
      ->required()
      ->expected(1, 2);
  app.add_option("--out-dir", out_dir, "folder for the PNGs")->required();
  app.add_option("--track", track, "the track the run was on (the path plot's background)");
  app.add_option("--label", labels, "a name for each run in the legends");
  app.add_option("--width", width, "image width, px")->check(CLI::Range(200, 8000));
  app.add_option("--height", height, "image height, px")->check(CLI::Range(150, 8000));
  app.add_flag("-q,--quiet", quiet, "print nothing but errors");
  if (const auto stop = singletrack::parse_cli(app, argc, argv)) return *stop;
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0)
    throw std::runtime_error("gnuplot not found (tools/install_deps.sh installs gnuplot-nox)");

  std::vector<Run> runs;
  for (std::size_t i = 0; i < files.size(); ++i) {
    Run r;
    r.table = read_telemetry_csv(files[i]);
    r.label = i < labels.size() ? labels[i] : fs::path(files[i]).stem().string();
    runs.push_back(std::move(r));
  }
  const fs::path dir(out_dir), data = dir / "data";
  fs::create_directories(data);
  for (std::size_t i = 0; i < runs.size(); ++i) write_data(runs[i], data, int(i));

  const fs::path script = dir / "plots.gp";
  std::vector<std::string> made;
  {
    std::ofstream gp(script);
    gp << "set terminal pngcairo size " << width << "," << height << " font ',11'\n"
       << "set grid\nset key outside right top\nset datafile missing 'NaN'\n";
    if (time_plot(gp, runs, dir / "speed.png", "speed", "m/s",
                  {{"speed_mps", "speed", false}, {"target_speed_mps", "autopilot target", false}}))
      made.push_back("speed.png");
    if (time_plot(gp, runs, dir / "roll.png", "roll against the target roll", "deg",
                  {{"roll_deg", "roll", false}, {"lean_target_deg", "target roll", false}}))
      made.push_back("roll.png");
    if (time_plot(gp, runs, dir / "steer.png", "steer", "deg", {{"steer_deg", "steer", false}}))
      made.push_back("steer.png");
    if (time_plot(gp, runs, dir / "power.png", "power, available power and fatigue", "W",
                  {{"power_w", "power", false},
                   {"available_power_w", "available power", false},
                   {"fatigue", "fatigue", true}},
                  "fatigue F"))
      made.push_back("power.png");
    if (path_plot(gp, runs, dir / "path.png", data, track, quiet)) made.push_back("path.png");
  }
  const std::string cmd = "gnuplot " + quoted(script) + " 2>&1";
  if (std::system(cmd.c_str()) != 0)
    throw std::runtime_error("gnuplot failed on " + script.string());
  if (!quiet)
    for (const std::string& m : made) std::cout << (dir / m).string() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return singletrack::run_program(run, argc, argv);
}
