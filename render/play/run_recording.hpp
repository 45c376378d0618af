// Play's recordings, free of the window system (tested without a display): every run is
// recorded; finished runs go to the user's replay folder, the last few kept; a replay is
// watched by re-simulating it, with pause, scrubbing and slow motion; the best lap's poses are
// kept as a ghost to race.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "singletrack/replay.hpp"
#include "singletrack/simulation.hpp"

namespace singletrack::render {

// How many runs the replay folder keeps (oldest deleted first).
inline constexpr std::size_t kKeptReplays = 10;

// $XDG_DATA_HOME/singletrack/replays, else ~/.local/share/singletrack/replays.
std::filesystem::path replay_folder();
// Saves a run into `folder` as run-<timestamp>.replay (a number added if that exists) and
// deletes the oldest run-*.replay beyond `keep`. Returns the file written.
std::filesystem::path store_replay(const Replay& replay, const std::filesystem::path& folder,
                                   const std::string& timestamp, std::size_t keep = kKeptReplays);
// The newest run-*.replay in `folder`, if any.
std::optional<std::filesystem::path> latest_replay(const std::filesystem::path& folder);
// The newest `count` run-*.replay in `folder`, newest first (the start menu's list).
std::vector<std::filesystem::path> recent_replays(const std::filesystem::path& folder,
                                                  std::size_t count = kKeptReplays);

// Watching a replay: re-simulates it at a chosen rate; scrubbing re-simulates from the start in
// a fresh world (the contract is determinism, so any time is reached exactly).
class ReplayPlayer {
 public:
  ReplayPlayer(Replay replay, std::filesystem::path file);
  Simulation& simulation() { return *sim_; }
  const Simulation& simulation() const { return *sim_; }
  double time_s() const { return sim_->time_s(); }
  double duration_s() const { return double(replay_.steps) / replay_.header.step_hz; }
  bool at_end() const { return sim_->step_index() >= replay_.steps; }
  // Advances by `frame_s` of real time at the playback rate (fixed steps, the remainder kept).
  // Returns the steps taken.
  int advance(double frame_s);
  // Goes to time t (clamped to the replay): forwards by stepping, backwards by re-simulating.
  void seek(double t_s);
  double rate = 1.0;  // playback speed: 0.25 slow motion .. 4 fast
  bool paused = false;
  const std::vector<std::string>& mismatches() const { return mismatches_; }

 private:
  void rebuild();
  void step_once();
  Replay replay_;
  std::filesystem::path file_;
  TrackCache cache_;
  std::unique_ptr<Simulation> sim_;
  std::size_t next_control_ = 0, next_reset_ = 0;
  double accumulator_ = 0;
  std::vector<std::string> mismatches_;
};

// The ghost: the poses of the lap in progress, sampled every `every` steps by lap time; when a
// lap ends as the best so far its poses become the ghost, drawn at the same lap time in the
// laps after.
class GhostRecorder {
 public:
  explicit GhostRecorder(int every_steps = 4) : every_(every_steps) {}
  // After each step: the pose at this lap time; a lap the step completed that is the best yet
  // becomes the ghost.
  void after_step(const Simulation& sim);
  // The ghost's pose at this lap time (none before a best lap exists).
  std::optional<BodyPose> pose_at(double lap_time_s) const;
  bool has_ghost() const { return !ghost_.empty(); }
  double ghost_lap_s() const { return ghost_lap_s_; }
  // A reset broke the lap in progress: its poses are no ghost (the ghost itself stays).
  void restart_lap() { lap_.clear(); }

 private:
  struct Sample {
    double lap_time_s;
    BodyPose pose;
  };
  int every_;
  long long steps_ = 0;
  int laps_seen_ = 0;
  std::vector<Sample> lap_, ghost_;
  double ghost_lap_s_ = 0;
};

}  // namespace singletrack::render
