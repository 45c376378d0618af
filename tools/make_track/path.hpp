// A riding line in plan and profile: points every `step` metres with arc length, heading,
// curvature and banking -- built from straights, circular arcs and Cornu spirals (clothoids:
// curvature linear in arc length, seed 001 sec. 4.3.1), or through control points.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace singletrack::tools {

struct PathPoint {
  double s = 0;          // arc length from the start, m
  double x = 0, y = 0;   // plan position, m
  double z = 0;          // height of the riding line, m
  double heading = 0;    // direction of travel, rad, counter-clockwise from +x
  double curvature = 0;  // 1/m, positive turning left
  double bank = 0;       // cross slope, rad, positive: the left side lower (a left turn's bank)
  double width = 0;      // m, where the track's width varies
};

// One piece of a plan: curvature goes linearly from k0 to k1 over `length` (k0 == k1: a straight
// or an arc; otherwise a clothoid).
struct PlanSegment {
  double length = 0;              // m
  double k0 = 0, k1 = 0;          // 1/m
  double bank0 = 0, bank1 = 0;    // rad, linear along the segment
  double width0 = 0, width1 = 0;  // m
  double grade = 0;               // dz/ds along the segment
};

struct Path {
  std::vector<PathPoint> points;
  bool closed = false;
  double length() const { return points.empty() ? 0 : points.back().s; }
};

// Integrates a plan from (x0, y0, heading0) at `step` m; the heading and position of a
// clothoid are integrated exactly per step (Simpson on the heading's quadratic).
Path integrate_plan(const std::vector<PlanSegment>& plan, double x0, double y0, double heading0,
                    double z0, double step);

// A closed smooth loop through control points (centripetal Catmull-Rom), resampled every
// `step` m, with heading and curvature from the resampled points; z = 0.
Path loop_through(const std::vector<std::array<double, 2>>& control, double step);

// Moving average of f over a window of `window` m along the path (closed paths wrap).
std::vector<double> smooth_along(const Path& path, const std::vector<double>& values,
                                 double window);

// The point of the path nearest to (x, y), found through a bucket grid.
class PathIndex {
 public:
  PathIndex(const Path& path, double bucket_m);
  struct Nearest {
    bool found = false;
    std::size_t segment = 0;  // between points[segment] and points[segment + 1]
    double t = 0;             // 0..1 along it
    double lateral = 0;       // signed distance, positive on the left of travel, m
    double distance = 0;      // unsigned, m
  };
  // Searches within `radius` m only.
  Nearest nearest(double x, double y, double radius) const;
  // The path's z, bank and width interpolated at a Nearest.
  PathPoint at(const Nearest& n) const;

 private:
  const Path& path_;
  double bucket_;
  double x0_, y0_;
  int nx_, ny_;
  std::vector<std::vector<std::size_t>> buckets_;
};

}  // namespace singletrack::tools
