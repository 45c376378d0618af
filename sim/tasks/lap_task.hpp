// Singletrack/Lap-v0: ride a track's centerline. The action is the controls a scenario sets
// (throttle, brakes, lean target, rider lean); the observation is the rider's state and the
// line ahead in his frame; the reward is progress along the line (content/tasks/lap.toml,
// docs/PYTHON.md).
#pragma once

#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "singletrack/controller_env.hpp"
#include "singletrack/task_env.hpp"
#include "tasks/centerline_progress.hpp"
#include "tasks/task_file.hpp"

namespace singletrack {

struct LapTaskParams {
  double time_limit_s = 0;
  int action_repeat = 1;
  double max_line_offset_m = 0;
  double finish_m = 0;
  double search_window_m = 0;
  std::pair<double, double> along_m, offset_m, heading_rad, speed_mps;  // [low, high]
  std::vector<double> lookahead_m;
  double progress_per_m = 0, fall = 0, off_line = 0;
};

class LapTask : public TaskEnv {
 public:
  explicit LapTask(TaskFile file);  // throws InputError for a bad file or options
  ~LapTask() override;

  const std::string& id() const override;
  const Box& observation_space() const override { return observation_space_; }
  const Box& action_space() const override { return action_space_; }
  std::vector<double> reset(std::optional<std::uint64_t> seed) override;
  TaskStep step(const std::vector<double>& action) override;
  std::shared_ptr<const TaskSnapshot> save() const override;
  std::vector<double> restore(const TaskSnapshot& snapshot) override;
  const Simulation& simulation() const override { return env_->simulation(); }
  int action_repeat() const override { return params_.action_repeat; }
  double time_limit_s() const override { return params_.time_limit_s; }

 private:
  struct Counters;
  void read_params();
  void make_spaces();
  void bind_features();
  std::vector<double> observe(const Observation& o, double roll_rate);

  TaskFile file_;
  LapTaskParams params_;
  Scenario scenario_;
  std::shared_ptr<const Track> track_;
  std::unique_ptr<ControllerEnv> env_;
  std::unique_ptr<CenterlineProgress> line_;
  Box observation_space_, action_space_;
  double s_track_start_ = 0;  // the line's place nearest the track's start

  // Which telemetry features the observation takes (their indexes).
  struct {
    std::size_t speed = 0, steer = 0, steer_rate = 0, yaw_rate = 0, front_contact = 0,
                rear_contact = 0;
  } feature_;

  // The episode's.
  std::mt19937_64 rng_;
  bool seeded_ = false;
  bool ended_ = false;
  double s_start_m_ = 0, s_last_m_ = 0, progress_m_ = 0;
  double last_roll_rad_ = 0, last_roll_rate_ = 0;
  double last_offset_m_ = 0, last_place_s_m_ = 0;
};

}  // namespace singletrack
