// Singletrack/Balance-v0: the bicycle task of Randløv and Alstrøm (1998, "Learning to drive a
// bicycle using reinforcement learning and shaping", ICML): a bicycle rolls at a constant low
// speed with the rider's hands off the bars' eq. 3 loop; the controller balances it by the torque
// on the bars and the rider's sideways shift alone, and steers it to a goal. A fall (the lean
// past a limit, or the simulation's own fall) ends the episode, as does reaching the goal
// (content/tasks/balance.toml, docs/PYTHON.md).
#pragma once

#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "singletrack/controller_env.hpp"
#include "singletrack/task_env.hpp"
#include "tasks/task_file.hpp"

namespace singletrack {

struct BalanceTaskParams {
  double time_limit_s = 0;
  int action_repeat = 1;
  double speed_mps = 0;            // the forward speed the legs hold
  double speed_hold_per_mps = 0;   // their throttle per m/s below it
  double max_lean_rad = 0;         // past this lean the bicycle has fallen
  double max_steer_torque_nm = 0;  // the action's bounds
  double max_rider_side_m = 0;
  double rider_side_noise_m = 0;  // uniform noise added to the shift each action
  double goal_distance_m = 0, goal_radius_m = 0;
  std::pair<double, double> goal_bearing_rad, roll_rad, roll_rate_rad_s, steer_rad;  // [low, high]
  double fall = 0, goal = 0, closer_per_m = 0;
};

class BalanceTask : public TaskEnv {
 public:
  explicit BalanceTask(TaskFile file);  // throws InputError for a bad file or options
  ~BalanceTask() override;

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
  std::vector<double> observe(const Observation& o);
  Controls legs(const Observation& o) const;

  TaskFile file_;
  BalanceTaskParams params_;
  Scenario scenario_;
  std::unique_ptr<ControllerEnv> env_;
  Box observation_space_, action_space_;
  struct {
    std::size_t speed = 0, steer = 0, steer_rate = 0;
  } feature_;

  // The episode's.
  std::mt19937_64 rng_;
  bool seeded_ = false;
  bool ended_ = false;
  Vec3d goal_;
  double start_distance_m_ = 0, last_distance_m_ = 0;
  double last_roll_rad_ = 0, last_roll_rate_ = 0, last_roll_accel_ = 0;
  Observation last_;
};

}  // namespace singletrack
