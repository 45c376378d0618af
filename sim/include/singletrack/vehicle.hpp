// Vehicle files: content/vehicles/<name>.toml. Each has a `kind` saying which body it builds,
// and its parameters in tables; a scenario's [params] overrides any of them by dotted key
// ("sphere.mass_kg"). The description is constant; the body it builds holds the state.
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "singletrack/body.hpp"
#include "singletrack/environment.hpp"
#include "singletrack/world.hpp"

namespace singletrack {

struct VehicleDescription {
  std::string name;   // as the scenario named it
  std::string kind;   // "sphere", ...
  std::string file;   // the vehicle file it came from
  toml::table table;  // the file's contents with the scenario's overrides applied
};

// Resolves a scenario's `vehicle` value: a content vehicle name (content/vehicles/<name>.toml)
// or a path to a vehicle file (relative paths tried against base_dir, then the working
// directory). Applies `overrides` ([params]); errors name `file` and `key`.
VehicleDescription load_vehicle(const std::string& value, const std::filesystem::path& base_dir,
                                const std::string& file, const std::string& key,
                                const toml::table* overrides);

// Builds the body the description names into the world at the start state.
std::unique_ptr<Body> make_body(const VehicleDescription& vehicle, World& world,
                                const Environment& environment, const StartState& start);

// Every parameter of a single-track vehicle file (key, unit, range, live-tunable, summary name,
// meaning) as a Markdown table: what docs/SCENARIOS.md shows and `singletrack-run --list-params`
// prints.
std::string vehicle_parameter_table_markdown();

// Writes tuned values back into a vehicle file in place: each key (dotted table path, [i] for an
// array element, e.g. "steering.cs", "rider.spring_n_per_m[2]") has its value replaced on its
// own line, the comments and layout kept. Throws InputError naming a key the file lacks.
void write_vehicle_values(const std::filesystem::path& file,
                          const std::vector<std::pair<std::string, double>>& values);

}  // namespace singletrack
