// A track: the constant description of where a run takes place -- its terrain, surfaces,
// obstacles and start pose. Tracks come from folders under content/tracks/<name>/ (track.toml
// plus a 16-bit PNG heightmap) or are built in code by name (procedural.hpp).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "singletrack/heightmap.hpp"

namespace singletrack {

struct StartPose {
  double x = 0.0;            // world x, m
  double y = 0.0;            // world y, m
  double heading_rad = 0.0;  // counter-clockwise from +x
};

// Triangles in some frame: x, y, z per vertex, three indices per triangle.
struct TriangleMesh {
  std::vector<float> vertices;
  std::vector<std::uint32_t> indices;
  std::size_t triangle_count() const { return indices.size() / 3; }
};

enum class ObstacleShape : std::uint8_t { box, mesh };

// A static obstacle standing on or in the terrain (a tree, a stone, a wall, a kerb): a box
// primitive or a mesh file, placed by a transform. Bullet collides with it and the probe scene
// sees it; the render mesh draws it.
struct Obstacle {
  std::string name;
  ObstacleShape shape = ObstacleShape::box;
  Vec3d position;          // world position of the box centre or of the mesh's origin, m
  Vec3d half_extents;      // box: half sizes along its own x, y, z, m
  double yaw_rad = 0.0;    // rotation about z, counter-clockwise; applied last
  double pitch_rad = 0.0;  // about y, applied second
  double roll_rad = 0.0;   // about x, applied first
  Vec3d scale{1, 1, 1};    // mesh: scale along its own axes, before rotation
  std::string mesh_file;   // mesh: path relative to the track folder, as written in track.toml
  std::shared_ptr<const TriangleMesh> mesh;  // mesh: triangles in the mesh's own frame, m
  std::uint8_t surface = 0;
};

// The obstacle's triangles in world coordinates (a box as 12 triangles, outward facing).
TriangleMesh obstacle_world_triangles(const Obstacle& obstacle);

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
  std::vector<Obstacle> obstacles;
  // The middle of the riding line, at most limits::kMaxCenterlineSpacingM between points (for
  // laps, checkpoints and the autopilot); empty when the track names none.
  std::vector<Vec3d> centerline;
  bool centerline_closed = false;      // a loop (lap track) rather than start-to-finish
  std::string centerline_file;         // as named in track.toml ("" when none)
  std::string mesh_file;               // render mesh, relative to the folder ("" when none)
  std::vector<StartPose> checkpoints;  // in riding order; a fall can reset to the last passed
  // 1 where a baked mesh had no surface (heights there are filled from the nearest surface);
  // empty when the track has no holes.
  std::vector<std::uint8_t> holes;
};

// Loads <folder>/track.toml and the files it names. Throws InputError naming file, key, reason.
Track load_track_folder(const std::filesystem::path& folder);

// Reads a layout file: `name` and the keys of track.toml that place things on the terrain
// ([start], [[checkpoint]], [[obstacle]], centerline, mesh) without a heightmap -- what a
// content generator hands to heightmap_bake. Paths resolve beside the file.
Track load_track_layout(const std::filesystem::path& path);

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
