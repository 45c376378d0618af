#include "play/run_recording.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "singletrack/error.hpp"

namespace singletrack::render {

namespace fs = std::filesystem;

fs::path replay_folder() {
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg)
    return fs::path(xdg) / "singletrack" / "replays";
  const char* home = std::getenv("HOME");
  return fs::path(home && *home ? home : ".") / ".local" / "share" / "singletrack" / "replays";
}

namespace {
std::vector<fs::path> runs_in(const fs::path& folder) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::end(it); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (it->is_regular_file(ec) && name.rfind("run-", 0) == 0 &&
        it->path().extension() == ".replay")
      out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());  // run-<timestamp>: names sort by time
  return out;
}
}  // namespace

fs::path store_replay(const Replay& replay, const fs::path& folder, const std::string& timestamp,
                      std::size_t keep) {
  fs::create_directories(folder);
  fs::path file = folder / ("run-" + timestamp + ".replay");
  for (int n = 2; fs::exists(file); ++n)
    file = folder / ("run-" + timestamp + "-" + std::to_string(n) + ".replay");
  save_replay(replay, file);
  auto runs = runs_in(folder);
  while (runs.size() > keep) {
    std::error_code ec;
    fs::remove(runs.front(), ec);
    runs.erase(runs.begin());
  }
  return file;
}

std::optional<fs::path> latest_replay(const fs::path& folder) {
  const auto runs = runs_in(folder);
  if (runs.empty()) return std::nullopt;
  return runs.back();
}

std::vector<fs::path> recent_replays(const fs::path& folder, std::size_t count) {
  std::vector<fs::path> runs = runs_in(folder);
  std::reverse(runs.begin(), runs.end());
  if (runs.size() > count) runs.resize(count);
  return runs;
}

ReplayPlayer::ReplayPlayer(Replay replay, fs::path file)
    : replay_(std::move(replay)), file_(std::move(file)) {
  rebuild();
}

void ReplayPlayer::rebuild() {
  sim_.reset();
  sim_ = std::make_unique<Simulation>(replay_scenario(replay_, file_), &cache_);
  mismatches_ = replay_mismatches(replay_, *sim_);
  next_control_ = next_reset_ = 0;
  accumulator_ = 0;
}

void ReplayPlayer::step_once() {
  const long long step = sim_->step_index();
  while (next_reset_ < replay_.resets.size() && replay_.resets[next_reset_] == step) {
    sim_->reset_to_checkpoint();
    ++next_reset_;
  }
  while (next_control_ < replay_.controls.size() && replay_.controls[next_control_].step <= step)
    sim_->set_live_controls(replay_.controls[next_control_++].controls);
  sim_->step();
}

int ReplayPlayer::advance(double frame_s) {
  if (paused) return 0;
  accumulator_ += frame_s * rate;
  int steps = 0;
  while (accumulator_ >= sim_->dt() && !at_end()) {
    step_once();
    accumulator_ -= sim_->dt();
    ++steps;
  }
  if (at_end()) accumulator_ = 0;
  return steps;
}

void ReplayPlayer::seek(double t_s) {
  const long long target =
      std::clamp<long long>(std::llround(t_s * replay_.header.step_hz), 0, replay_.steps);
  if (target < sim_->step_index()) rebuild();
  while (sim_->step_index() < target) step_once();
  accumulator_ = 0;
}

void GhostRecorder::after_step(const Simulation& sim) {
  const LapState& lap = sim.laps().state();
  if (lap.laps != laps_seen_) {
    // A lap ended with this step: the best yet becomes the ghost.
    laps_seen_ = lap.laps;
    if (!lap_.empty() && lap.last_lap_s == lap.best_lap_s) {
      ghost_ = std::move(lap_);
      ghost_lap_s_ = lap.best_lap_s;
    }
    lap_.clear();
  }
  if (steps_++ % every_ == 0) lap_.push_back({sim.time_s() - lap.lap_start_s, sim.body().pose()});
}

std::optional<BodyPose> GhostRecorder::pose_at(double lap_time_s) const {
  if (ghost_.empty() || lap_time_s > ghost_.back().lap_time_s) return std::nullopt;
  const auto it = std::lower_bound(ghost_.begin(), ghost_.end(), lap_time_s,
                                   [](const Sample& s, double t) { return s.lap_time_s < t; });
  return it == ghost_.end() ? ghost_.back().pose : it->pose;
}

}  // namespace singletrack::render
