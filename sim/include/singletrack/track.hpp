// A track: the constant description of where a run takes place -- its terrain, surfaces,
// obstacles and start pose. Tracks come from folders under content/tracks/<name>/ (track.toml
// plus a 16-bit PNG heightmap) or are built in code by name (procedural.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "singletrack/heightmap.hpp"

namespace singletrack {

struct StartPose {
  double x = 0.0;            // world x, m
  double y = 0.0;            // world y, m
  double heading_rad = 0.0;  // counter-clockwise from +x
};

// A static obstacle: a box with its own surface, standing on or in the terrain.
struct BoxObstacle {
  std::string name;
  Vec3d center;          // world position of the box centre, m
  Vec3d half_extents;    // half sizes along the box's own x, y, z, m
  double yaw_rad = 0.0;  // rotation about world z, counter-clockwise
  std::uint8_t surface = 0;
};

// How the PNG heightmap maps to metres: z = z_offset + z_scale * png_value.
struct HeightQuantisation {
  double z_offset = 0.0;
  double z_scale = 0.001;
};

struct Track {
  std::string name;
  std::string source;  // folder path, or the procedural spec it was built from
  Heightmap heightmap;
  HeightQuantisation quantisation;  // as stored (folder tracks) or chosen on save
  StartPose start;
  std::vector<BoxObstacle> obstacles;
  std::vector<StartPose> checkpoints;  // in riding order; a fall can reset to the last passed
};

// Loads <folder>/track.toml and the files it names. Throws InputError naming file, key, reason.
Track load_track_folder(const std::filesystem::path& folder);

// Resolves a scenario's `track` value: a procedural spec ("incline:grade_pct=8"), a content
// track name (content/tracks/<name>/ on the search path), or a path to a track folder or its
// track.toml (relative paths are tried against `base_dir` first, then the working directory).
// `file`/`key` name where the value came from, for errors.
Track resolve_track(const std::string& value, const std::filesystem::path& base_dir,
                    const std::string& file, const std::string& key);

struct SaveOptions {
  bool write_f32 = true;       // also write heightmap.f32 with the exact heights
  bool write_surfaces = true;  // write surfaces.png (8-bit ids)
  // If true, choose z_offset/z_scale to span the heights over the full 16-bit range;
  // otherwise use track.quantisation as given.
  bool fit_quantisation = true;
};

// Writes track.toml, heightmap.png (and heightmap.f32, surfaces.png) into folder (created).
// Returns the quantisation used. Throws std::runtime_error on I/O failure.
HeightQuantisation save_track_folder(const Track& track, const std::filesystem::path& folder,
                                     const SaveOptions& options = {});

}  // namespace singletrack
