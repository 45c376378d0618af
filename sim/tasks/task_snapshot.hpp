// What every task's snapshot holds (TaskEnv::save): the episode's simulation, the task's random
// generator and whether the episode ended, and the task's own counters, which only it reads.
#pragma once

#include <any>
#include <random>
#include <string>

#include "singletrack/controller_env.hpp"
#include "singletrack/task_env.hpp"

namespace singletrack {

struct TaskSnapshot {
  std::string task_id;
  ControllerEnv::Snapshot episode;
  std::mt19937_64 rng;
  bool ended = false;
  std::any counters;  // the task's own (LapTask::Counters, BalanceTask::Counters)
};

}  // namespace singletrack
