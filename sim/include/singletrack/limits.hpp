// The sizes every loader accepts, stated in one place. Content files are untrusted input
// (tracks and vehicles are shared between players): anything beyond these is refused with a
// clear error before any memory is committed to it.
#pragma once

#include <cstddef>
#include <cstdint>

namespace singletrack::limits {

// Heightmap samples along one side. 16384 samples at 0.25 m is a 4 km square.
inline constexpr int kMaxHeightmapSide = 16384;
// Heightmap samples in all (width * height): 16384^2 floats are 1 GiB, so cap lower.
inline constexpr std::int64_t kMaxHeightmapSamples = std::int64_t{8192} * 8192;
// Text files (TOML scenarios, tracks, vehicles) larger than this are not content.
inline constexpr std::uintmax_t kMaxTextFileBytes = 4u << 20;
// Image files (PNG heightmaps and surface maps).
inline constexpr std::uintmax_t kMaxImageFileBytes = 512u << 20;
// Raw float32 height files: kMaxHeightmapSamples * 4 bytes.
inline constexpr std::uintmax_t kMaxFloatFileBytes = std::uintmax_t{kMaxHeightmapSamples} * 4;
// Absolute heights above or below this are treated as corrupt data (metres).
inline constexpr double kMaxAbsHeightM = 20000.0;
// Scenario limits: at most a simulated day, at most 10 kHz physics.
inline constexpr double kMaxDurationS = 86400.0;
inline constexpr int kMaxStepHz = 10000;
inline constexpr std::size_t kMaxInputEntries = 1000000;
// Procedural tracks: at most this many samples per side (size_m / cell_m + 1).
inline constexpr int kMaxProceduralSide = 8193;

// Mesh files (track meshes, obstacle meshes) through assimp.
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{2} << 30;
inline constexpr std::size_t kMaxMeshTriangles = 50'000'000;
inline constexpr double kMaxMeshCoordinateM = 1e6;
inline constexpr int kMaxMeshNodeDepth = 256;
// Obstacles listed in one track.toml, and rows of a centerline file.
inline constexpr std::size_t kMaxObstacles = 100000;
inline constexpr std::size_t kMaxCenterlinePoints = 1000000;
// Centerline points may be at most this far apart (m): laps and the autopilot follow them.
inline constexpr double kMaxCenterlineSpacingM = 2.0;
// Replay files: a day at 240 Hz with new controls every step is some 2 GB; a replay file
// beyond this is not one (bytes).
inline constexpr std::uintmax_t kMaxReplayFileBytes = std::uintmax_t{1} << 30;
// Live-tuning entries in one replay (a slider dragged for an hour makes some 200,000).
inline constexpr std::size_t kMaxReplayTunings = 10'000'000;
// Telemetry CSV read back (golden traces, diffs, plots), bytes.
inline constexpr std::uintmax_t kMaxTelemetryFileBytes = std::uintmax_t{1} << 30;
// Sweeps: values along one axis, and runs in a whole grid.
inline constexpr int kMaxSweepValues = 10000;
inline constexpr std::size_t kMaxSweepRuns = 1000000;
// --shard K/N: the most slices (no more than the runs a sweep can hold).
inline constexpr long long kMaxShards = 1000000;
// Files of a track folder hashed for a replay's header, at most.
inline constexpr std::size_t kMaxHashedFiles = 10000;

}  // namespace singletrack::limits
