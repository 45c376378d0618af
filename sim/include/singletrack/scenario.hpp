// Scenario files: what to run (track, vehicle, start, environment, parameter overrides) and
// the input timeline that drives it. See docs/SCENARIOS.md for the format.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "singletrack/autopilot.hpp"
#include "singletrack/body.hpp"

namespace singletrack {

// From time t on, the controls named here take these values; others keep theirs.
struct InputEntry {
  double t = 0.0;
  std::vector<std::pair<std::string, double>> values;  // control name, value
};

// A table of values that override a content file's by dotted key: a scenario's [environment]
// over content/environment.toml, its [params] over the vehicle file. Opaque here, so that the
// public headers need no TOML library; inside the library it is a toml::table
// (singletrack/content_tables.hpp). A value: copies are independent.
class OverrideTable {
 public:
  OverrideTable();
  ~OverrideTable();
  OverrideTable(const OverrideTable& other);
  OverrideTable& operator=(const OverrideTable& other);
  OverrideTable(OverrideTable&&) noexcept;
  OverrideTable& operator=(OverrideTable&&) noexcept;

  bool empty() const;
  // Whether the table sets this dotted key ("sphere.mass_kg"), nested or quoted.
  bool sets(const std::string& dotted_key) const;
  // The table as TOML text.
  std::string to_toml() const;

  struct Contents;
  const Contents& contents() const { return *contents_; }
  Contents& contents() { return *contents_; }

 private:
  std::unique_ptr<Contents> contents_;
};

struct Scenario {
  std::string file;           // where it was read from (errors, summary)
  std::filesystem::path dir;  // relative track/vehicle paths resolve here first
  std::string text;           // the TOML it was read from, and the --set assignments over it
  std::vector<std::string> assignments;  // (a replay carries both)
  std::string track;                     // content name, path or procedural spec
  std::string vehicle;                   // content name or path
  double duration_s = 0.0;
  int step_hz = 240;
  int output_hz = 100;
  std::optional<double> start_x, start_y, start_heading_deg;  // absent: the track's start pose
  double start_speed_mps = 0.0;
  // An initial kick (single-track vehicles): lean and its rate, + = right; bars and their rate,
  // + = right.
  double start_roll_deg = 0.0, start_roll_rate_dps = 0.0;
  double start_steer_deg = 0.0, start_steer_rate_dps = 0.0;
  bool reset_to_checkpoint = false;  // [falls] reset = "checkpoint" (default "start")
  OverrideTable environment;         // overrides of content/environment.toml
  OverrideTable params;              // overrides of the vehicle file, by dotted key
  std::vector<InputEntry> inputs;
  // [autopilot]: ride the track's centerline instead of following `inputs`.
  bool autopilot = false;
  AutopilotParams autopilot_params;
};

// Reads a scenario file and applies `--set KEY=VALUE` assignments before validating.
// Throws InputError(file, key, reason).
Scenario load_scenario(const std::filesystem::path& file,
                       const std::vector<std::string>& assignments = {});

// The same from TOML text (tests, tools); `name` stands for the file in errors.
Scenario parse_scenario_text(const std::string& text, const std::string& name,
                             const std::filesystem::path& dir = ".",
                             const std::vector<std::string>& assignments = {});

// The control names a scenario may set, with their ranges.
struct ControlSpec {
  const char* name;
  double min;
  double max;
};
const std::vector<ControlSpec>& control_specs();

// Sets the controls an input entry names.
void apply_input(const InputEntry& entry, Controls& controls);

}  // namespace singletrack
