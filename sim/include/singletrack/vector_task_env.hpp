// n copies of a task stepped together on a pool of threads (the Python module's VectorEnv):
// batched arrays in, batched arrays out, each world its own -- the results do not depend on the
// thread count. An episode that ends is started again at once (its task's random generator goes
// on), the way Gymnasium's vector environments reset: the observation returned for it is the
// new episode's first, and the last one of the ended episode is kept in `final_observations`.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "singletrack/task_env.hpp"

namespace singletrack {

class WorkerPool;

class VectorTaskEnv {
 public:
  // count worlds of task `id` made with `options_toml` (make_task), stepped on `threads`
  // threads (0: one per core, at most count).
  VectorTaskEnv(const std::string& id, int count, const std::string& options_toml = "",
                int threads = 0);
  ~VectorTaskEnv();

  int count() const { return int(envs_.size()); }
  int threads() const;
  const Box& observation_space() const { return envs_.front()->observation_space(); }
  const Box& action_space() const { return envs_.front()->action_space(); }
  TaskEnv& env(int i) { return *envs_.at(std::size_t(i)); }

  // Resets every world (world i with seed + i when a seed is given). observations: count x
  // observation size, row-major.
  void reset(std::optional<std::uint64_t> seed, double* observations);

  struct StepOut {
    double* observations;        // count x observation size
    double* rewards;             // count
    std::uint8_t* terminated;    // count
    std::uint8_t* truncated;     // count
    double* final_observations;  // count x observation size: where an episode ended, its last
  };
  // Steps every world with its row of `actions` (count x action size).
  void step(const double* actions, const StepOut& out);

 private:
  std::vector<std::unique_ptr<TaskEnv>> envs_;
  std::unique_ptr<WorkerPool> pool_;
};

}  // namespace singletrack
