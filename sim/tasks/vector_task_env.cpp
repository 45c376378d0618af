#include "singletrack/vector_task_env.hpp"

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "tasks/worker_pool.hpp"

namespace singletrack {

VectorTaskEnv::VectorTaskEnv(const std::string& id, int count, const std::string& options_toml,
                             int threads) {
  if (count < 1 || count > 4096)
    throw std::invalid_argument("VectorTaskEnv: count must be 1..4096, not " +
                                std::to_string(count));
  if (threads < 0) throw std::invalid_argument("VectorTaskEnv: threads must be >= 0");
  if (threads == 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, count);
  envs_.push_back(make_task(id, options_toml));  // the first alone: bad options fail once
  envs_.resize(std::size_t(count));
  pool_ = std::make_unique<WorkerPool>(threads);
  pool_->run(std::size_t(count - 1),
             [&](std::size_t i) { envs_[i + 1] = make_task(id, options_toml); });
}

VectorTaskEnv::~VectorTaskEnv() = default;

int VectorTaskEnv::threads() const {
  return pool_->threads();
}

void VectorTaskEnv::reset(std::optional<std::uint64_t> seed, double* observations) {
  const std::size_t width = observation_space().size();
  pool_->run(envs_.size(), [&](std::size_t i) {
    const auto obs = envs_[i]->reset(seed ? std::optional(*seed + i) : std::nullopt);
    std::copy(obs.begin(), obs.end(), observations + i * width);
  });
}

void VectorTaskEnv::step(const double* actions, const StepOut& out) {
  const std::size_t width = observation_space().size();
  const std::size_t action_width = action_space().size();
  pool_->run(envs_.size(), [&](std::size_t i) {
    const std::vector<double> action(actions + i * action_width, actions + (i + 1) * action_width);
    TaskStep s = envs_[i]->step(action);
    out.rewards[i] = s.reward;
    out.terminated[i] = s.terminated;
    out.truncated[i] = s.truncated;
    if (s.terminated || s.truncated) {
      std::copy(s.observation.begin(), s.observation.end(), out.final_observations + i * width);
      s.observation = envs_[i]->reset(std::nullopt);
    }
    std::copy(s.observation.begin(), s.observation.end(), out.observations + i * width);
  });
}

}  // namespace singletrack
