// The TOML side of the public configuration types (toml++ stays inside the library and its own
// programs): a scenario's override tables as toml::table, the readers that apply them over
// content files, and the --set assignments over a scenario document.
#pragma once

#include <toml++/toml.h>

#include <string>

#include "singletrack/autopilot.hpp"
#include "singletrack/environment.hpp"
#include "singletrack/scenario.hpp"

namespace singletrack {

struct OverrideTable::Contents {
  toml::table table;
};

inline const toml::table& toml_of(const OverrideTable& overrides) {
  return overrides.contents().table;
}
inline toml::table& toml_of(OverrideTable& overrides) {
  return overrides.contents().table;
}

// Reads content/environment.toml, then applies `overrides` (a scenario's [environment] table;
// every key must be one the file defines). Errors name `overrides_file` for override keys.
Environment load_environment(const toml::table* overrides, const std::string& overrides_file);

// content/autopilot.toml with a scenario's [autopilot] table over it; errors name `file` for
// keys that came from the overrides. Throws InputError.
AutopilotParams load_autopilot_params(const toml::table& overrides, const std::string& file);

// Applies one "KEY=VALUE" assignment to a scenario document. KEY is a dotted path
// (duration_s, start.x, environment.altitude_m, params.sphere.mass_kg); VALUE is read as a TOML
// value (number, bool, "string") or, failing that, taken as a bare string.
void apply_assignment(toml::table& doc, const std::string& assignment);

}  // namespace singletrack
