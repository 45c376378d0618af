// What a generator hands to heightmap_bake beside its mesh: layout.toml (name, start pose,
// checkpoints, the centerline file, the bake's cell size) and centerline.csv.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "path.hpp"

namespace singletrack::tools {

struct Layout {
  std::string name;
  const Path* centerline = nullptr;  // written every `centerline_step_m`
  double centerline_step_m = 1.0;
  double start_s = 0;                // start pose on the centerline, arc length, m
  std::vector<double> checkpoint_s;  // arc lengths, in riding order
  double bake_cell_m = 0.25;
};

// The path's point at arc length s (interpolated; closed paths wrap).
PathPoint point_at(const Path& path, double s);

void write_layout(const std::filesystem::path& dir, const Layout& layout);

}  // namespace singletrack::tools
