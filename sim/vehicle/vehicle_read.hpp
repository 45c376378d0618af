// Reading a single-track vehicle file through the parameter table (vehicle/vehicle_param_table):
// every key the table declares, type- and range-checked, unknown keys refused, then the checks
// that tie parameters together. The params types stay plain data.
#pragma once

#include <string>

#include "singletrack/toml_reader.hpp"
#include "vehicle/vehicle_params.hpp"

namespace singletrack {

// The vehicle file's root table (its "kind" already taken by the caller). Throws
// InputError(file, key, reason) naming the first bad key.
VehicleParams read_vehicle_params(const io::TableReader& root);

// What the parameters must satisfy together under gravity g (the environment's): the combined
// centre of mass between the wheels, each spring carrying its static load within its travel.
void validate_vehicle_params(const VehicleParams& params, double gravity_mps2,
                             const std::string& file);

// The summary's effective parameters: each the table names, and the derived ones (total mass,
// centre of mass, gear ratios, peak power).
void list_vehicle_params(const VehicleParams& params, ParamList& out);

}  // namespace singletrack
