// heightmap_bake's core: a mesh scene (already imported, z up) in, a track out -- the ground
// sampled by vertical Embree rays on a regular grid (heights, surface per cell from the hit
// triangle's material, a hole mask where nothing was hit) and the obstacle nodes kept apart as
// meshes with their transforms.
//
// Seed 001 (sec. 6.2) baked heightmaps by rendering the track and reading the depth buffer at
// startup, capped by the screen size; here the bake is offline, at any resolution, from any
// mesh, and exact: a ray hits the mesh's own triangles.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "singletrack/material_rules.hpp"
#include "singletrack/mesh_import.hpp"
#include "singletrack/track.hpp"

namespace singletrack::bake {

enum class Pick { highest, lowest };

struct BakeOptions {
  double cell_m = 0;   // sample spacing, m (> 0), or
  int resolution = 0;  // samples along the longer side of the bounds (>= 2)
  std::optional<std::array<double, 4>> bounds;  // x0, y0, x1, y1; default: the ground's extent
  int threads = 1;                              // tracing threads (and Embree's build threads)
  Pick pick = Pick::highest;
  std::string obstacle_prefix = "obstacle";  // node names starting so (any case) are obstacles
  MaterialRules rules;
  // Embree BVH build quality: low builds fastest, high traces fastest (Embree 3 manual,
  // rtcSetSceneBuildQuality).
  enum class Quality { low, medium, high } quality = Quality::medium;
  bool stream = true;  // trace a row per rtcIntersect1M call; false: one rtcIntersect1 per ray
  // Called from the calling thread now and then with rows done and rows in all.
  std::function<void(int, int)> progress;
};

struct BakeStats {
  std::size_t ground_triangles = 0;
  std::size_t obstacle_triangles = 0;
  std::size_t rays = 0;
  std::size_t hits = 0;
  std::size_t holes = 0;
  double build_s = 0;  // Embree scene (BVH) build
  double trace_s = 0;  // casting the grid's rays
};

struct BakeResult {
  Track track;  // heightmap, surfaces, holes, obstacles; start at the grid's centre
  BakeStats stats;
  std::vector<std::string> warnings;  // unknown material names, ...
};

// Throws InputError (file = `source_name`) for bad options or a scene with no ground.
BakeResult bake(const ImportedScene& scene, const BakeOptions& options,
                const std::string& source_name);

// Is this node an obstacle (its name starts with the prefix, ignoring case)?
bool is_obstacle_node(const std::string& node_name, const std::string& prefix);

}  // namespace singletrack::bake
