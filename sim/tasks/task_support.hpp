// What the tasks share: the random starts of their episodes ([low, high] ranges read from a
// task file, and uniform draws in them that are the same on every platform), the bounds of
// their spaces, and their action spaces' ranges from the controls'.
#pragma once

#include <algorithm>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "singletrack/error.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/task_env.hpp"
#include "singletrack/toml_reader.hpp"

namespace singletrack {

// An unbounded side of a Box, and the bound of an angle.
inline constexpr double kUnbounded = std::numeric_limits<double>::infinity();
inline constexpr double kHalfTurn = std::numbers::pi;

// Adds a named component with its bounds to a Box.
inline void add_to_box(Box& box, const std::string& name, double low, double high) {
  box.names.push_back(name);
  box.low.push_back(low);
  box.high.push_back(high);
}

// The range a scenario's inputs allow the control of this name (control_specs).
inline std::pair<double, double> control_range(const std::string& name) {
  const auto& specs = control_specs();
  const auto c = std::find_if(specs.begin(), specs.end(),
                              [&](const ControlSpec& spec) { return name == spec.name; });
  return {c->min, c->max};
}

// Adds the control of this name to an action Box, with its range (control_specs), or, where
// the task narrows it, `low` and `high` within that range.
inline void add_control(Box& box, const std::string& name,
                        std::pair<double, double> narrowed = {-kUnbounded, kUnbounded}) {
  const auto [min, max] = control_range(name);
  add_to_box(box, name, std::max(min, narrowed.first), std::min(max, narrowed.second));
}

// A [low, high] pair from a task file's table (low <= high, both within `limits`).
inline std::pair<double, double> read_range(const io::TableReader& t, const std::string& key,
                                            io::Range limits = {}) {
  const auto v = t.numbers(key, 2, limits);
  if (v[0] > v[1]) t.fail(key, "expected [low, high] with low <= high");
  return {v[0], v[1]};
}

// A uniform draw in [lo, hi] from the generator's next 53 bits: the same on every platform
// (std::uniform_real_distribution is the library's to define).
inline double draw_uniform(std::mt19937_64& rng, std::pair<double, double> r) {
  const double u = double(rng() >> 11) * 0x1.0p-53;
  return r.first + u * (r.second - r.first);
}

// Where a telemetry column the task observes is among the episode's features; a vehicle whose
// telemetry lacks it is the task file's error (InputError naming scenario.vehicle).
inline std::size_t feature_index(const std::vector<std::string>& features, const std::string& name,
                                 const std::string& task_file, const std::string& task) {
  const auto it = std::find(features.begin(), features.end(), name);
  if (it == features.end())
    throw InputError(task_file, "scenario.vehicle",
                     task + " needs a single-track vehicle (its telemetry has no " + name + ")");
  return std::size_t(it - features.begin());
}

// Reads a task's parameters with `read`; a bad value that came from the options (not the task
// file) is reported against them: InputError("options", key, reason).
template <class Read>
void read_task_params(const std::set<std::string>& from_options, Read&& read) {
  try {
    read();
  } catch (const InputError& e) {
    if (from_options.count(e.key())) throw InputError("options", e.key(), e.reason());
    throw;
  }
}

// A reset's generator: restarted from the seed, or, without one, going on (seeded from the
// system's entropy the first time).
inline void seed_episode(std::mt19937_64& rng, bool& seeded, std::optional<std::uint64_t> seed) {
  if (seed) {
    rng.seed(*seed);
  } else if (!seeded) {
    std::random_device entropy;
    rng.seed((std::uint64_t(entropy()) << 32) ^ entropy());
  }
  seeded = true;
}

}  // namespace singletrack
