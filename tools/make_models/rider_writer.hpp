// The rider as glTF: a skinned mesh on a named skeleton (pelvis, spine, chest, neck, head;
// thigh, shin, foot; upper_arm, forearm, hand; _l and _r), standing with the origin between the
// feet, facing +x, sized from models.toml's [rider] table.
#pragma once

#include <filesystem>

#include "singletrack/toml_reader.hpp"

namespace singletrack::tools {

// Writes <out>/rider.glb. Throws InputError naming the key on a bad table.
void write_rider(const io::TableReader& rider, const std::filesystem::path& out);

}  // namespace singletrack::tools
