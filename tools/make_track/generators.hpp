// The three track generators. Each reads its configuration (content/generators/<name>.toml),
// writes <dir>/track.glb (render mesh with named materials; obstacles as "obstacle*" nodes),
// <dir>/centerline.csv and <dir>/layout.toml, and is deterministic: the same file gives the
// same bytes.
#pragma once

#include <filesystem>

#include "singletrack/toml_reader.hpp"

namespace singletrack::tools {

void generate_velodrome(const io::TableReader& config, const std::filesystem::path& dir);
void generate_mountain_road(const io::TableReader& config, const std::filesystem::path& dir);
void generate_offroad(const io::TableReader& config, const std::filesystem::path& dir);

}  // namespace singletrack::tools
