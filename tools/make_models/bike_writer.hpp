// The bikes as glTF: rigid parts as named nodes that play poses from the simulation (see
// render/scene/bike_rig.hpp for the names and what each does), laid out from the vehicle file
// (wheelbase, wheel radii, head angle, trail) and the model's own table of
// content/generators/models.toml (where the saddle, cranks, bars and pegs are).
#pragma once

#include <filesystem>
#include <string>

#include "singletrack/toml_reader.hpp"

namespace singletrack::tools {

// Writes <out>/<name>.glb. Throws InputError naming the key on a bad table.
void write_bike(const std::string& name, const io::TableReader& model,
                const std::filesystem::path& vehicle_file, const std::filesystem::path& out);

}  // namespace singletrack::tools
