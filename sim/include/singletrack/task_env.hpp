// Tasks for learning controllers, in the shape of Gymnasium's environments (docs/PYTHON.md):
// reset(seed) starts an episode and gives the first observation; step(action) applies an action
// and gives the next observation, a reward, and whether the episode ended (terminated: a fall,
// leaving the line, the finish) or was cut short (truncated: the time limit). Observations and
// actions are fixed-length vectors, each bounded by a Box. A task is described by its file
// (content/tasks/<name>.toml) with options over it; the Python module binds these classes.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "singletrack/simulation.hpp"

namespace singletrack {

// A box of vectors: the names of the components and their bounds (+-inf where unbounded).
struct Box {
  std::vector<std::string> names;
  std::vector<double> low, high;
  std::size_t size() const { return names.size(); }
};

struct TaskStep {
  std::vector<double> observation;
  double reward = 0;
  bool terminated = false;  // a fall, off the line, the finish of an open line
  bool truncated = false;   // the time limit
  // What the step did, for the info dict: the simulation's events since the last step
  // ("fall_start", "lap", ...), the time, the progress made and the task's own figures.
  std::vector<std::string> events;
  double t_s = 0;
  double progress_m = 0;  // since the episode's start: along the centerline, or towards the goal
  std::vector<std::pair<std::string, double>> figures;  // Lap: line_offset_m; Balance: goal_...
};

// A task's whole state: the episode (its scenario and simulation) and the task's own counters
// and random generator. Opaque; restore() takes it back.
struct TaskSnapshot;

class TaskEnv {
 public:
  virtual ~TaskEnv() = default;
  // The registered id ("Singletrack/Lap-v0").
  virtual const std::string& id() const = 0;
  virtual const Box& observation_space() const = 0;
  virtual const Box& action_space() const = 0;
  // Starts an episode. A seed restarts the task's random generator (the start is drawn from
  // it within the task file's [start] ranges); without one the generator goes on (seeded from
  // the system's entropy the first time).
  virtual std::vector<double> reset(std::optional<std::uint64_t> seed = std::nullopt) = 0;
  // Applies one action for the task's action_repeat physics steps. Components outside the
  // action space are clipped to it; a wrong length or a NaN throws std::invalid_argument.
  // After an episode ended, reset() before stepping again (std::logic_error otherwise).
  virtual TaskStep step(const std::vector<double>& action) = 0;
  virtual std::shared_ptr<const TaskSnapshot> save() const = 0;
  // Puts a saved state back; stepping on gives exactly what the saved episode would have.
  // Returns the observation there. std::invalid_argument for another task's snapshot.
  virtual std::vector<double> restore(const TaskSnapshot& snapshot) = 0;
  // The episode's simulation (after the first reset).
  virtual const Simulation& simulation() const = 0;
  // Physics steps per action and the episode's time limit, s.
  virtual int action_repeat() const = 0;
  virtual double time_limit_s() const = 0;
};

// The tasks there are ("Singletrack/Lap-v0", ...).
std::vector<std::string> task_ids();

// Creates a task by id. `options_toml`: TOML text of options over the task's file (a key of
// any of its tables by its bare name, or dotted; `scenario` may be a table of scenario keys
// over the file's, or the path of a scenario file). Throws InputError naming the task file or
// "options" with the key and reason; std::invalid_argument for an unknown id.
std::unique_ptr<TaskEnv> make_task(const std::string& id, const std::string& options_toml = "");

}  // namespace singletrack
