// Ground surfaces and their tyre properties. The values live in content/surfaces.toml
// (seeded from seed 001 table 2.3 for friction and sec. 2.5.2 for rolling resistance);
// a surface map stores one id per heightmap sample.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace singletrack {

struct Surface {
  std::uint8_t id = 0;
  std::string name;
  double mu = 0.0;   // tyre-ground friction coefficient, dimensionless
  double crr = 0.0;  // rolling-resistance coefficient, dimensionless (force / normal load)
  // How it is drawn where a track has no textures (the player's terrain, track_preview): sRGB,
  // 0..255 per channel; a file that gives none draws it mid grey.
  std::array<double, 3> colour_srgb{128, 128, 128};
};

class SurfaceTable {
 public:
  // Loads and validates a surfaces file (ids 0..255 unique, names unique, every required
  // name present: asphalt_dry, asphalt_wet, concrete, gravel, sand, grass, dirt, ice, wood,
  // rock).
  static SurfaceTable load(const std::filesystem::path& file);
  // content/surfaces.toml from the content search path.
  static const SurfaceTable& standard();

  bool has(std::uint8_t id) const { return index_[id] >= 0; }
  const Surface& by_id(std::uint8_t id) const;  // throws std::out_of_range for an unknown id
  const Surface* find(const std::string& name) const;
  const std::vector<Surface>& all() const { return surfaces_; }

 private:
  std::vector<Surface> surfaces_;
  int index_[256];
};

}  // namespace singletrack
