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

// A single-track vehicle's steering geometry as its body is built from the file: what the bike
// models and the scene draw. The trail is the file's (prescribed steering) or the one the fork
// offset gives (a free front assembly). Throws InputError naming the file and key.
struct SteeringGeometry {
  double wheelbase_m = 0;
  double head_angle_rad = 0;  // from the horizontal
  double trail_m = 0;
  double front_radius_m = 0, rear_radius_m = 0;
  bool free_steering = false;  // a front assembly on the head axis
};
SteeringGeometry steering_geometry(const VehicleDescription& vehicle);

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
