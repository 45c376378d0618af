// Replays: a run's inputs, recorded step by step with what they depend on, so that a fresh
// world re-simulates the run bit for bit. The file format is docs/REPLAYS.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "singletrack/body.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/simulation.hpp"

namespace singletrack {

// Bumped whenever a change to the physics changes any run's trajectory: a replay recorded
// under another version is refused (or re-run with --force, flagged).
inline constexpr const char* kPhysicsVersion = "singletrack-physics-22";
// Format 2 adds live-tuning entries ('t'); a format-1 file (none) reads as before. Format 3
// escapes the header's values (io::escape_line: a backslash, CR and LF), so that a track folder
// or scenario name holding a line break reads back; formats 1 and 2 read their values as they are.
inline constexpr int kReplayFormat = 4;

struct ReplayHeader {
  int format = kReplayFormat;
  std::string physics_version = kPhysicsVersion;
  int step_hz = 0;
  std::string track;          // the track's name
  std::string track_hash;     // content_hash of the track's files (or its procedural spec)
  std::string vehicle;        // the vehicle's name
  std::string vehicle_hash;   // content_hash of the vehicle file
  std::string scenario_name;  // where the scenario was read from
  std::string scenario_dir;   // relative paths in it resolved from here
  std::string scenario_text;  // the scenario file's text ...
  std::vector<std::string> assignments;  // ... and the --set assignments over it
};

// From `step` on the controls are these.
struct ReplayControls {
  long long step = 0;
  Controls controls;
};

struct Replay {
  ReplayHeader header;
  std::vector<ReplayControls> controls;                           // in step order
  std::vector<long long> resets;                                  // play's R before these steps
  std::vector<TuningChange> tunings;                              // play's T panel, in step order
  std::vector<std::pair<long long, std::uint64_t>> state_hashes;  // after these steps
  long long steps = 0;                                            // how many were recorded
};

// 16 hex digits of FNV-1a over a file's bytes, or over a folder's files (paths and bytes, in
// path order), or over a string.
std::string content_hash_of_path(const std::filesystem::path& path);
std::string content_hash_of_text(const std::string& text);
// What a run depends on: the track's hash (its folder or file; a procedural spec's text) and
// the vehicle file's.
std::string track_content_hash(const Track& track);

// Records a run as it goes: begin() once the simulation is built, after_step() after every
// step (it takes the live-tuning changes made before that step from the simulation),
// after_reset() after a reset it was asked for.
class ReplayRecorder : public RunObserver {
 public:
  void begin(const Simulation& sim) override;
  void after_step(const Simulation& sim) override;
  void after_reset(const Simulation& sim) override;
  const Replay& replay() const { return replay_; }

 private:
  Replay replay_;
  bool has_last_ = false;
  Controls last_;
  std::size_t tunings_seen_ = 0;
};

void write_replay(const Replay& replay, std::ostream& out);
void save_replay(const Replay& replay, const std::filesystem::path& file);
// Throws InputError(file, "line N", reason) for anything malformed or beyond the limits.
Replay parse_replay(const std::string& text, const std::string& name);
Replay load_replay(const std::filesystem::path& file);

// The scenario a replay was recorded from.
Scenario replay_scenario(const Replay& replay, const std::filesystem::path& replay_file);

// What differs between a replay's header and the content it would run on now (empty: none).
std::vector<std::string> replay_mismatches(const Replay& replay, const Simulation& sim);

struct ReplayOutcome {
  RunSummary summary;
  std::vector<std::string> mismatches;  // the header's, run anyway (forced)
  int hashes_checked = 0;
  int hashes_differing = 0;
  long long first_divergence_step = -1;  // -1: none
};

// Re-simulates a replay in a freshly built world, writing telemetry like run_scenario. A header
// that does not match the content throws InputError unless `force`.
ReplayOutcome run_replay(const Replay& replay, const std::filesystem::path& replay_file,
                         TelemetrySink* sink, bool force);

}  // namespace singletrack
