// The ground's surfaces blended at their borders: a splat map made from a track's surface grid.
// Each texel holds, per surface, the share of that surface within a box blend_width wide around
// it; the GPU samples it bilinearly and mixes the surfaces' looks by those weights. Without it
// every terrain triangle takes one surface's material, and the grid shows as teeth along every
// path edge. No GL here: the weights are the textures' contents, testable on their own.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "singletrack/heightmap.hpp"

namespace singletrack::render {

// How the ground is blended (content/render.toml, [ground]).
struct GroundBlend {
  double blend_width_m = 0;       // the box the weights average over, m
  double ground_tolerance_m = 0;  // a mesh triangle this close to the heightmap is ground, m
};
// Reads and checks a render settings file; throws InputError naming the file and key.
GroundBlend load_ground_blend(const std::filesystem::path& file);
// content/render.toml from the content search path.
GroundBlend shipped_ground_blend();

class SplatMap {
 public:
  static constexpr int kSlots = 8;  // two RGBA8 textures of four weights each
  // Texels per side at most: larger grids are averaged down (a 4096^2 map is 128 MiB of
  // weights on the GPU already).
  static constexpr int kMaxTexels = 4096;

  SplatMap(const Heightmap& heightmap, double blend_width_m);

  int width() const { return width_; }
  int height() const { return height_; }
  // Texel (i, j)'s centre is at origin + (i, j) * texel_m (the heightmap's samples at stride 1).
  double origin_x() const { return origin_x_; }
  double origin_y() const { return origin_y_; }
  double texel_m() const { return texel_m_; }
  // The surface id each slot stands for, the commonest first (at most kSlots).
  const std::vector<int>& slot_surfaces() const { return slot_surfaces_; }
  int slot_of(int surface_id) const;  // -1: the surface has no slot (more than kSlots kinds)
  // Slot s's weight at texel (i, j), 0..1, as the texture holds it (8 bits).
  double weight(int slot, int i, int j) const;
  // Bilinearly interpolated at world (x, y), as the GPU samples it.
  double weight_at(int slot, double x, double y) const;
  // Texture layer l (slots 4l .. 4l+3 in R, G, B, A), rows from origin_y up, RGBA8.
  const std::vector<std::uint8_t>& layer(int l) const { return layers_[std::size_t(l)]; }

 private:
  int width_ = 0, height_ = 0;
  double origin_x_ = 0, origin_y_ = 0, texel_m_ = 1;
  std::vector<int> slot_surfaces_;
  std::vector<std::uint8_t> layers_[2];
};

}  // namespace singletrack::render
