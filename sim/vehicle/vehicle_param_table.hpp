// Every parameter of a single-track vehicle file, declared once: its dotted key, where it
// lives in VehicleParams, its unit, its range, whether play's tuning panel offers it live, its
// name in the summary's params and a one-line description. The reader (vehicle/vehicle_read),
// the summary, the tuning panel, `--set`/`[params]` overrides (read back through the reader),
// the write-back into the vehicle file and the table in docs/SCENARIOS.md all come from it, so
// names and ranges cannot disagree.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "singletrack/toml_reader.hpp"
#include "vehicle/vehicle_params.hpp"

namespace singletrack {

enum class ParamKind {
  number,  // one number
  flag,    // true / false
  vector,  // a fixed number of numbers ([x, z], [x, y, z])
  list,    // count..max_count numbers
};

// Which vehicles have it: every one; those with that source of propulsion; those with a
// separate rider ([rider]); free-steering ones ([front_assembly]) or the others.
enum class ParamGroup { always, pedalling, engine, rider, free_steer, prescribed_steer };

// Whether a vehicle of these params has the group's parameters.
bool in_group(ParamGroup group, const VehicleParams& params);

// Where a parameter's value lives in a VehicleParams.
struct ParamField {
  std::array<double*, 3> numbers{};  // a number: [0]; a vector: its elements
  bool* flag = nullptr;
  std::vector<double>* list = nullptr;
};

struct ParamSpec {
  std::string_view key;  // dotted: the table path, then the name
  ParamKind kind = ParamKind::number;
  ParamGroup group = ParamGroup::always;
  io::Range range;  // of the number, or of each element
  std::string_view unit;
  std::string_view description;
  std::size_t count = 1;      // a vector's elements; a list's fewest
  std::size_t max_count = 1;  // a list's most
  bool live = false;          // the tuning panel offers it (each element of a vector)
  std::string_view summary;   // its name in the summary's params ("": not listed there)
  ParamField (*field)(VehicleParams&) = nullptr;

  std::string_view table() const { return key.substr(0, key.rfind('.')); }
  std::string_view name() const { return key.substr(key.rfind('.') + 1); }
};

// In the order the reader reads them (and the docs list them).
const std::vector<ParamSpec>& vehicle_param_table();

// A key as the tuning panel and the write-back name it: "steering.cs", or a vector's element
// "rider.spring_n_per_m[2]".
struct ParamKey {
  const ParamSpec* spec = nullptr;
  int index = 0;  // the element of a vector (0 otherwise)
};
std::optional<ParamKey> find_param(std::string_view key);

// A parameter's value (a flag as 0 / 1), and whether `value` lies in its range.
double param_value(const ParamKey& key, const VehicleParams& params);
bool param_in_range(const ParamSpec& spec, double value);

// The table as Markdown, for docs/SCENARIOS.md (a test holds the doc to it).
std::string vehicle_param_table_markdown();

}  // namespace singletrack
