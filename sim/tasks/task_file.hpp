// A task's description: its file (content/tasks/<name>.toml) with the options it was made with
// over it, and the scenario its episodes run.
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <optional>
#include <set>
#include <string>

#include "singletrack/scenario.hpp"

namespace singletrack {

struct TaskFile {
  std::string file;            // the task file's path, for errors
  toml::table doc;             // its tables, the options applied (the [scenario] table taken out)
  toml::table scenario_table;  // the file's [scenario], options applied
  std::optional<std::filesystem::path> scenario_file;  // or the scenario file that replaces it
  std::set<std::string> from_options;                  // the dotted keys of `doc` the options set
};

// Reads content/tasks/<name>.toml and applies `options_toml` (TOML text, "options" in errors):
// a bare key names the one key of that name in the file's tables other than [scenario]
// (time_limit_s, speed_mps, ...) or a scenario key (track, vehicle, step_hz, ...); a dotted
// key names its table; `scenario` is a table of scenario keys over the file's or the path of a
// scenario file that replaces them. Throws InputError.
TaskFile load_task_file(const std::string& name, const std::string& options_toml);

// The scenario an episode runs: the task's, lasting duration_s (its time limit).
Scenario task_scenario(const TaskFile& task, double duration_s);

}  // namespace singletrack
