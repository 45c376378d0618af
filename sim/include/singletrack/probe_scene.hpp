// Embree probing of the track: the terrain as triangles (split along Bullet's cell diagonal, so
// both agree exactly) and every obstacle, for fast exact geometric queries -- first hit along a
// ray, the height of the highest surface at (x, y), batches of rays. One scene per track.
//
// A grid of up to kWholeGridCells a side goes in whole; a larger one as a window of kWindowCells
// around where the queries are, moved when they approach its edge: a 2 km procedural track would
// otherwise be 8 million triangles to build for every run.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "singletrack/track.hpp"

namespace singletrack {

enum class ProbeKind : std::uint8_t { terrain, obstacle };

struct ProbeHit {
  Vec3d point;
  Vec3d normal;         // unit geometric normal, facing the ray's origin
  double distance = 0;  // along the ray, m
  ProbeKind kind = ProbeKind::terrain;
  std::uint8_t surface = 0;
};

struct ProbeRay {
  Vec3d origin;
  Vec3d direction;  // unit
  double max_distance = 0;
};

class ProbeScene {
 public:
  explicit ProbeScene(const Track& track);
  ~ProbeScene();
  ProbeScene(const ProbeScene&) = delete;
  ProbeScene& operator=(const ProbeScene&) = delete;

  // First hit along one ray.
  std::optional<ProbeHit> cast(const ProbeRay& ray);
  // A batch of rays traced as one coherent stream (rtcIntersect1M).
  void cast_many(const std::vector<ProbeRay>& rays, std::vector<std::optional<ProbeHit>>& hits);
  // The highest surface (terrain or obstacle) at (x, y): the terrain from the grid's own
  // triangles (the same ones a ray meets), obstacles by rays through a scene of their own.
  std::optional<ProbeHit> height_at(double x, double y);
  // The same for many points, the obstacle rays as one batch.
  void heights_at(const std::vector<std::pair<double, double>>& points,
                  std::vector<std::optional<ProbeHit>>& hits);

  // Grids up to this many cells a side go in whole (a baked 1024 x 1024 track: 2 M triangles);
  // larger ones as a window this many cells a side.
  static constexpr int kWholeGridCells = 1024;
  static constexpr int kWindowCells = 512;
  // How many terrain windows have been built (a window moves when queries near its edge).
  int window_builds() const { return window_builds_; }

 private:
  struct Impl;
  void cover(double x0, double y0, double x1, double y1);
  // Traces rays through a scene (an RTCScene) into Impl::scratch: packets of four, else a stream.
  void intersect(void* scene, const std::vector<ProbeRay>& rays);
  std::unique_ptr<Impl> impl_;
  int window_builds_ = 0;
};

}  // namespace singletrack
