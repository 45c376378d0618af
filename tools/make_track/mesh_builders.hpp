// Meshes the generators share: a terrain grid with a material per triangle, a ribbon swept along
// a path (a road, a track, a dirt path), and the terrain of a corridor that follows a path so
// that nothing floats above it or cuts into it.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "gltf_writer.hpp"
#include "path.hpp"

namespace singletrack::tools {

using HeightFn = std::function<double(double x, double y)>;

// A regular grid of quads over [x0, x1] x [y0, y1] at `spacing`, split along the same diagonal
// as the heightmap. `material(cx, cy, nz)` picks one of `materials` for each triangle from its
// centre and the z of its unit normal. UVs are x, y over uv_scale. One primitive per material.
std::vector<GltfPrimitive> grid_terrain(double x0, double y0, double x1, double y1, double spacing,
                                        const HeightFn& height,
                                        const std::function<int(double, double, double)>& material,
                                        int materials, double uv_scale);

// A ribbon along `path`: at every path point, vertices at the lateral offsets `columns(p)`
// (metres, positive left, increasing; the same count everywhere) with heights
// `height(p, lateral)`; the band between columns k and k+1 gets materials[k]. u runs across in
// metres / uv_scale, v along.
std::vector<GltfPrimitive> ribbon(
    const Path& path, const std::function<std::vector<double>(const PathPoint&)>& columns,
    const std::function<double(const PathPoint&, double)>& height,
    const std::vector<int>& materials, double uv_scale);

// Height of the riding surface across a path: the line's z, tilted by its bank (left lower).
inline double cross_section_height(const PathPoint& p, double lateral) {
  return p.z - lateral * std::tan(p.bank);
}

// The ground of a corridor: under the ribbon (|lateral| < half width) `sink` below it, hidden;
// over a shoulder beside it the ribbon's edge carried on flat (so a coarser terrain grid never
// rises through the ribbon nor leaves it floating); then blended into the natural ground over
// `blend` metres.
struct Corridor {
  double shoulder = 1.5;  // m
  double blend = 10.0;    // m
  double sink = 0.05;     // m
};
double corridor_height(const PathIndex& index, const Corridor& corridor, double half_width,
                       const HeightFn& natural, double x, double y);

// Deterministic value noise in [-1, 1] with smooth (quintic) interpolation, from a seed.
double value_noise(std::uint32_t seed, double x, double y);
// Sum of `octaves` of value noise, each at twice the frequency and `gain` times the amplitude.
double fractal_noise(std::uint32_t seed, double x, double y, int octaves, double gain);

}  // namespace singletrack::tools

namespace singletrack::tools {
// A tileable-looking noise texture (size x size RGB) around a base colour (0..255 sRGB), each
// pixel varied by up to `variation` in brightness: enough grain to read speed and distance.
std::vector<std::uint8_t> grain_texture(std::uint32_t seed, int size, std::array<int, 3> base_srgb,
                                        double variation);
}  // namespace singletrack::tools
