// Replays: the recorder, the writer, the strict line parser and the re-run. Over 400 lines
// because the parser validates every entry kind with its own message (each a line of the
// format in docs/SCENARIOS.md), and it reads best beside the writer it mirrors.
#include "singletrack/replay.hpp"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>

#include "singletrack/error.hpp"
#include "singletrack/limits.hpp"
#include "singletrack/text_format.hpp"
#include "singletrack/toml_reader.hpp"

namespace singletrack {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMagic = "singletrack-replay";
// A tuning entry's key: a vehicle file's dotted key with [i] for an array element.
constexpr const char* kTuningKeyChars =
    "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.[]";
constexpr std::size_t kMaxTuningKeyChars = 200;
// Beyond any parameter's range (the body checks the real one when it applies the change).
constexpr double kMaxTuningValue = 1e12;

struct Fnv {
  std::uint64_t h = 14695981039346656037ull;
  void mix(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  }
  void mix(const std::string& s) {
    mix(s.data(), s.size());
    const char end = 0;  // "ab"+"c" and "a"+"bc" differ
    mix(&end, 1);
  }
};

std::string hex(std::uint64_t v) {
  char buf[17];
  for (int i = 15; i >= 0; --i, v >>= 4) buf[i] = "0123456789abcdef"[v & 15];
  buf[16] = 0;
  return buf;
}

void hash_file(Fnv& f, const fs::path& file) {
  // Files are streamed: a track's heightmap may be hundreds of megabytes.
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "file", "cannot open to hash");
  char buf[1 << 16];
  while (in) {
    in.read(buf, sizeof buf);
    f.mix(buf, std::size_t(in.gcount()));
  }
}

// Shortest round-trip text of a double: read back, it is the same bits -- the sign of a zero
// included (io::format_double prints -0 as 0, and atan2 tells them apart).
std::string round_trip_text(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// One line of the header: the value escaped onto it (format 3).
void header_line(std::ostream& out, const char* key, const std::string& value) {
  out << key << ' ' << io::escape_line(value) << '\n';
}

bool same(const Controls& a, const Controls& b) {
  return a.fields() == b.fields();
}

}  // namespace

std::string content_hash_of_text(const std::string& text) {
  Fnv f;
  f.mix(text);
  return hex(f.h);
}

std::string content_hash_of_path(const fs::path& path) {
  Fnv f;
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    hash_file(f, path);
    return hex(f.h);
  }
  if (!fs::is_directory(path, ec)) throw InputError(path.string(), "file", "nothing there to hash");
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(path, ec); !ec && it != fs::end(it);
       it.increment(ec)) {
    if (it->is_regular_file(ec)) files.push_back(fs::relative(it->path(), path, ec));
    if (files.size() > limits::kMaxHashedFiles)
      throw InputError(path.string(), "file",
                       "more than " + std::to_string(limits::kMaxHashedFiles) + " files");
  }
  if (ec) throw InputError(path.string(), "file", "cannot list: " + ec.message());
  std::sort(files.begin(), files.end());
  for (const fs::path& rel : files) {
    f.mix(rel.generic_string());
    hash_file(f, path / rel);
  }
  return hex(f.h);
}

std::string track_content_hash(const Track& track) {
  std::error_code ec;
  const fs::path source(track.source);
  if (!track.source.empty() && fs::exists(source, ec)) {
    // A layout file stands with the meshes beside it: the folder is the content.
    return content_hash_of_path(fs::is_regular_file(source, ec) ? source.parent_path() : source);
  }
  return content_hash_of_text(track.source);  // a procedural spec is its own content
}

void ReplayRecorder::begin(const Simulation& sim) {
  const Scenario& s = sim.scenario();
  ReplayHeader& h = replay_.header;
  h.step_hz = s.step_hz;
  h.track = sim.track().name;
  h.track_hash = track_content_hash(sim.track());
  h.vehicle = s.vehicle;
  h.vehicle_hash = content_hash_of_path(sim.vehicle_file());
  h.scenario_name = s.file;
  std::error_code ec;
  const fs::path dir = fs::absolute(s.dir, ec);
  h.scenario_dir = ec ? s.dir.string() : dir.lexically_normal().string();
  h.scenario_text = s.text;
  h.assignments = s.assignments;
}

void ReplayRecorder::after_step(const Simulation& sim) {
  // The controls that acted in the step just taken, from its index on.
  const long long step = sim.step_index() - 1;
  if (!has_last_ || !same(last_, sim.controls())) {
    last_ = sim.controls();
    has_last_ = true;
    replay_.controls.push_back({step, last_});
  }
  // Tuning changes made before the step just taken (Simulation::set_tunable keeps them).
  for (; tunings_seen_ < sim.tunings().size(); ++tunings_seen_)
    replay_.tunings.push_back(sim.tunings()[tunings_seen_]);
  replay_.steps = sim.step_index();
  if (sim.step_index() % sim.scenario().step_hz == 0)
    replay_.state_hashes.emplace_back(sim.step_index(), sim.state_hash());
}

void ReplayRecorder::after_reset(const Simulation& sim) {
  replay_.resets.push_back(sim.step_index());
}

void write_replay(const Replay& r, std::ostream& out) {
  const ReplayHeader& h = r.header;
  out << kMagic << ' ' << h.format << '\n';
  header_line(out, "physics_version", h.physics_version);
  out << "step_hz " << h.step_hz << '\n';
  header_line(out, "track", h.track);
  header_line(out, "track_hash", h.track_hash);
  header_line(out, "vehicle", h.vehicle);
  header_line(out, "vehicle_hash", h.vehicle_hash);
  header_line(out, "scenario_name", h.scenario_name);
  header_line(out, "scenario_dir", h.scenario_dir);
  for (const std::string& a : h.assignments) header_line(out, "set", a);
  out << "scenario_bytes " << h.scenario_text.size() << '\n' << h.scenario_text << '\n';
  // Resets, tunings, controls and hashes in step order (at one step in that order, the order
  // they act in), each as its own line.
  std::size_t ci = 0, ri = 0, ti = 0, hi = 0;
  while (ci < r.controls.size() || ri < r.resets.size() || ti < r.tunings.size() ||
         hi < r.state_hashes.size()) {
    const long long cs = ci < r.controls.size() ? r.controls[ci].step : LLONG_MAX;
    const long long rs = ri < r.resets.size() ? r.resets[ri] : LLONG_MAX;
    const long long ts = ti < r.tunings.size() ? r.tunings[ti].step : LLONG_MAX;
    const long long hs = hi < r.state_hashes.size() ? r.state_hashes[hi].first : LLONG_MAX;
    if (rs <= cs && rs <= hs && rs <= ts) {
      out << "r " << rs << '\n';
      ++ri;
    } else if (ts <= cs && ts <= hs) {
      const TuningChange& t = r.tunings[ti++];
      out << "t " << ts << ' ' << t.key << ' ' << round_trip_text(t.value) << '\n';
    } else if (cs <= hs) {
      const Controls& c = r.controls[ci++].controls;
      out << "c " << cs << ' ' << round_trip_text(c.throttle) << ' ' << round_trip_text(c.power_w)
          << ' ' << (c.power_override ? 1 : 0) << ' ' << round_trip_text(c.brake_front) << ' '
          << round_trip_text(c.brake_rear) << ' ' << round_trip_text(c.lean_deg) << ' '
          << round_trip_text(c.rider_lean) << ' ' << round_trip_text(c.gear) << ' '
          << round_trip_text(c.steer_torque_nm) << ' ' << round_trip_text(c.rider_side_m) << ' '
          << round_trip_text(c.crouch) << '\n';
    } else {
      out << "h " << hs << ' ' << hex(r.state_hashes[hi++].second) << '\n';
    }
  }
  out << "end " << r.steps << '\n';
}

void save_replay(const Replay& replay, const fs::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(file.string(), "file", "cannot open for writing");
  write_replay(replay, out);
  out.flush();
  if (!out) throw InputError(file.string(), "file", "write failed");
}

namespace {

class ReplayParser {
 public:
  ReplayParser(const std::string& text, std::string name) : text_(text), name_(std::move(name)) {}

  Replay parse() {
    Replay r;
    ReplayHeader& h = r.header;
    {
      std::istringstream first(next_line());
      std::string magic;
      first >> magic >> h.format;
      format_ = h.format;
      if (magic != kMagic)
        fail("not a Singletrack replay (expected '" + std::string(kMagic) + " N')");
      if (h.format < 1 || h.format > kReplayFormat)
        fail("replay format " + std::to_string(h.format) + ", this build reads 1.." +
             std::to_string(kReplayFormat));
    }
    h.physics_version = value_of("physics_version");
    h.step_hz = int(integer(value_of("step_hz"), 1, limits::kMaxStepHz));
    h.track = value_of("track");
    h.track_hash = value_of("track_hash");
    h.vehicle = value_of("vehicle");
    h.vehicle_hash = value_of("vehicle_hash");
    h.scenario_name = value_of("scenario_name");
    h.scenario_dir = value_of("scenario_dir");
    std::string key, value;
    for (;;) {
      split(next_line(), key, value);
      if (key != "set") break;
      if (h.assignments.size() >= 10000) fail("too many 'set' lines");
      h.assignments.push_back(header_value(key, value));
    }
    if (key != "scenario_bytes") fail("expected 'scenario_bytes N', found '" + key + "'");
    const auto bytes = std::size_t(integer(value, 0, std::int64_t(limits::kMaxTextFileBytes)));
    if (pos_ + bytes > text_.size()) fail("the scenario text is cut short");
    h.scenario_text = text_.substr(pos_, bytes);
    for (char ch : h.scenario_text) line_ += ch == '\n';
    pos_ += bytes;
    if (pos_ >= text_.size() || text_[pos_] != '\n')
      fail("expected a line break after the scenario");
    ++pos_;
    ++line_;

    const long long max_steps = std::llround(limits::kMaxDurationS * h.step_hz);
    long long last = -1;
    for (;;) {
      if (pos_ >= text_.size()) fail("ends without an 'end' line (cut short?)");
      const std::string line = next_line();
      std::istringstream in(line);
      std::string kind, step_text;
      in >> kind >> step_text;
      const long long step = integer(step_text, 0, max_steps);
      if (kind == "end") {
        r.steps = step;
        if (step < last) fail("'end' before the last entry's step");
        break;
      }
      if (step < last) fail("steps must not go back");
      last = step;
      if (kind == "c") {
        ReplayControls rc{step, {}};
        Controls& c = rc.controls;
        // Format 4 added the rider's steer torque, his sideways shift and his crouch (before
        // it they were not recorded: a replay of a run that used them diverged).
        std::string f[11];
        const int fields = h.format >= 4 ? 11 : 8;
        for (int i = 0; i < fields; ++i) in >> f[i];
        c.throttle = real(f[0], 0, 1, "throttle");
        c.power_w = real(f[1], 0, 1e6, "power_w");
        const double override_flag = real(f[2], 0, 1, "power_override");
        if (override_flag != 0 && override_flag != 1) fail("power_override must be 0 or 1");
        c.power_override = override_flag == 1;
        c.brake_front = real(f[3], 0, 1, "brake_front");
        c.brake_rear = real(f[4], 0, 1, "brake_rear");
        c.lean_deg = real(f[5], -80, 80, "lean_deg");
        c.rider_lean = real(f[6], -1, 1, "rider_lean");
        c.gear = real(f[7], 0, 30, "gear");
        if (c.gear != std::floor(c.gear)) fail("gear must be a whole number");
        if (h.format >= 4) {
          c.steer_torque_nm = real(f[8], -500, 500, "steer_torque_nm");
          c.rider_side_m = real(f[9], -0.5, 0.5, "rider_side_m");
          c.crouch = real(f[10], 0, 1, "crouch");
        }
        r.controls.push_back(rc);
      } else if (kind == "r") {
        r.resets.push_back(step);
      } else if (kind == "t" && h.format >= 2) {
        TuningChange t{step, {}, 0};
        std::string value_text;
        in >> t.key >> value_text;
        if (t.key.empty() || t.key.size() > kMaxTuningKeyChars ||
            t.key.find_first_not_of(kTuningKeyChars) != std::string::npos)
          fail("a tuning key is a vehicle file's dotted key ('" + t.key + "')");
        t.value = real(value_text, -kMaxTuningValue, kMaxTuningValue, "tuning value");
        if (r.tunings.size() >= limits::kMaxReplayTunings) fail("too many 't' lines");
        r.tunings.push_back(t);
      } else if (kind == "h") {
        std::string digits;
        in >> digits;
        if (digits.size() != 16 ||
            digits.find_first_not_of("0123456789abcdef") != std::string::npos)
          fail("a state hash is 16 hex digits");
        r.state_hashes.emplace_back(step, std::stoull(digits, nullptr, 16));
      } else {
        fail("unknown entry '" + kind + "' (expected c, r, " + (h.format >= 2 ? "t, " : "") +
             "h or end)");
      }
      std::string extra;
      if (in >> extra) fail("unexpected '" + extra + "' at the end of the line");
    }
    if (r.controls.empty() && r.steps > 0) fail("no controls recorded");
    return r;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(name_, "line " + std::to_string(line_), why);
  }
  std::string next_line() {
    ++line_;
    if (pos_ >= text_.size()) fail("the file ends early");
    const std::size_t end = text_.find('\n', pos_);
    std::string line =
        text_.substr(pos_, end == std::string::npos ? std::string::npos : end - pos_);
    pos_ = end == std::string::npos ? text_.size() : end + 1;
    if (line.size() > 4096) fail("line too long");
    return line;
  }
  void split(const std::string& line, std::string& key, std::string& value) const {
    const std::size_t sp = line.find(' ');
    key = line.substr(0, sp);
    value = sp == std::string::npos ? "" : line.substr(sp + 1);
  }
  std::string value_of(const std::string& expected) {
    std::string key, value;
    split(next_line(), key, value);
    if (key != expected) fail("expected '" + expected + "', found '" + key + "'");
    return header_value(key, value);
  }
  // A header value as written: escaped from format 3 on.
  std::string header_value(const std::string& key, const std::string& value) const {
    return format_ >= 3
               ? io::unescape_line(value, name_, "line " + std::to_string(line_) + ": " + key)
               : value;
  }
  long long integer(const std::string& s, long long lo, long long hi) const {
    long long v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
      fail("'" + s + "' is not a whole number");
    if (v < lo || v > hi)
      fail(std::to_string(v) + " outside " + std::to_string(lo) + ".." + std::to_string(hi));
    return v;
  }
  double real(const std::string& s, double lo, double hi, const char* what) const {
    double v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || r.ec != std::errc() || r.ptr != s.data() + s.size())
      fail(std::string(what) + ": '" + s + "' is not a number");
    if (!std::isfinite(v) || v < lo || v > hi)
      fail(std::string(what) + " " + s + " outside " + round_trip_text(lo) + ".." +
           round_trip_text(hi));
    return v;
  }

  const std::string& text_;
  std::string name_;
  std::size_t pos_ = 0;
  long long line_ = 0;
  int format_ = 0;
};

}  // namespace

Replay parse_replay(const std::string& text, const std::string& name) {
  return ReplayParser(text, name).parse();
}

Replay load_replay(const fs::path& file) {
  return parse_replay(io::read_text_file(file, limits::kMaxReplayFileBytes), file.string());
}

Scenario replay_scenario(const Replay& replay, const fs::path& replay_file) {
  const ReplayHeader& h = replay.header;
  // Relative paths in the scenario resolve where it was recorded, or beside the replay.
  std::error_code ec;
  fs::path dir = h.scenario_dir;
  if (dir.empty() || !fs::is_directory(dir, ec))
    dir = replay_file.has_parent_path() ? replay_file.parent_path() : fs::path(".");
  Scenario s = parse_scenario_text(h.scenario_text, h.scenario_name, dir, h.assignments);
  if (s.step_hz != h.step_hz)
    throw InputError(
        replay_file.string(), "step_hz",
        "header says " + std::to_string(h.step_hz) + ", the scenario " + std::to_string(s.step_hz));
  return s;
}

std::vector<std::string> replay_mismatches(const Replay& replay, const Simulation& sim) {
  const ReplayHeader& h = replay.header;
  std::vector<std::string> out;
  if (h.physics_version != kPhysicsVersion)
    out.push_back("physics version: recorded with '" + h.physics_version + "', this build is '" +
                  kPhysicsVersion + "'");
  const std::string track_hash = track_content_hash(sim.track());
  if (h.track_hash != track_hash)
    out.push_back("track '" + h.track + "' content: recorded " + h.track_hash + ", now " +
                  track_hash + " (the track's files changed)");
  const std::string vehicle_hash = content_hash_of_path(sim.vehicle_file());
  if (h.vehicle_hash != vehicle_hash)
    out.push_back("vehicle '" + h.vehicle + "' file " + sim.vehicle_file() + ": recorded " +
                  h.vehicle_hash + ", now " + vehicle_hash);
  return out;
}

ReplayOutcome run_replay(const Replay& replay, const fs::path& replay_file, TelemetrySink* sink,
                         bool force) {
  const auto wall_start = std::chrono::steady_clock::now();
  const Scenario scenario = replay_scenario(replay, replay_file);
  Simulation sim(scenario);  // a freshly built world
  ReplayOutcome outcome;
  outcome.mismatches = replay_mismatches(replay, sim);
  if (!outcome.mismatches.empty() && !force) {
    std::string why = "does not match the content here: ";
    for (std::size_t i = 0; i < outcome.mismatches.size(); ++i)
      why += (i ? "; " : "") + outcome.mismatches[i];
    throw InputError(replay_file.string(), "header", why + " (run with --force to replay anyway)");
  }
  if (sink) {
    sink->begin(sim.columns());
    sink->row(sim.row());
  }
  std::size_t ci = 0, ri = 0, ti = 0, hi = 0;
  long long next_row = 1;
  while (sim.step_index() < replay.steps) {
    const long long step = sim.step_index();
    while (ri < replay.resets.size() && replay.resets[ri] == step) {
      sim.reset_to_checkpoint();
      ++ri;
    }
    for (; ti < replay.tunings.size() && replay.tunings[ti].step <= step; ++ti) {
      const TuningChange& t = replay.tunings[ti];
      if (!sim.set_tunable(t.key, t.value))
        throw InputError(replay_file.string(), "step " + std::to_string(t.step),
                         "tuning " + t.key + " = " + round_trip_text(t.value) +
                             " is not a tunable of this vehicle within its range");
    }
    while (ci < replay.controls.size() && replay.controls[ci].step <= step)
      sim.set_live_controls(replay.controls[ci++].controls);
    sim.step();
    while (hi < replay.state_hashes.size() && replay.state_hashes[hi].first <= sim.step_index()) {
      if (replay.state_hashes[hi].first == sim.step_index()) {
        ++outcome.hashes_checked;
        if (replay.state_hashes[hi].second != sim.state_hash()) {
          ++outcome.hashes_differing;
          if (outcome.first_divergence_step < 0) outcome.first_divergence_step = sim.step_index();
        }
      }
      ++hi;
    }
    if (sim.step_index() * scenario.output_hz >= next_row * scenario.step_hz) {
      if (sink) sink->row(sim.row());
      while (sim.step_index() * scenario.output_hz >= next_row * scenario.step_hz) ++next_row;
    }
  }
  outcome.summary = sim.summary();
  outcome.summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return outcome;
}

}  // namespace singletrack
