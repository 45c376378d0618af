// Where a rider is along a track's centerline: the distance ridden along it (the Lap task's
// progress and reward), the signed offset from it and its direction there. Searched forwards and
// back from the last place in a window, so a line that doubles back on itself (a hairpin, a
// spiral) is not mistaken for its other part; the whole line when the rider is far from it.
#pragma once

#include <cstddef>
#include <vector>

#include "singletrack/heightmap.hpp"

namespace singletrack {

class CenterlineProgress {
 public:
  // points: the track's centerline (at least two); closed: a loop whose last point joins the
  // first. window_m: how far along the line either way the next place is looked for.
  CenterlineProgress(std::vector<Vec3d> points, bool closed, double window_m);

  struct Place {
    std::size_t segment = 0;  // from points[segment] to the next point
    double s_m = 0;           // distance along the line from its first point
    double offset_m = 0;      // + = left of the line's direction
    double heading_rad = 0;   // the line's direction there, counter-clockwise from +x
    double distance2_m2 = 0;  // the squared horizontal distance from the point located
  };
  // The place nearest p (horizontally), searched near the last one found.
  Place locate(const Vec3d& p);
  // Forget the last place: the next locate searches the whole line.
  void relocate() { located_ = false; }

  // The line's point at distance s_m along it (wrapping on a loop, held at the ends of an open
  // line).
  Vec3d point_at(double s_m) const;
  double length_m() const { return length_m_; }
  bool closed() const { return closed_; }
  // The signed change from s_a to s_b: on a loop the shorter way round (across the seam).
  double advance_m(double s_a, double s_b) const;

  std::size_t last_segment() const { return last_.segment; }
  bool located() const { return located_; }
  void restore(std::size_t segment, bool located);

 private:
  std::size_t segment_count() const { return closed_ ? points_.size() : points_.size() - 1; }
  std::size_t next(std::size_t i) const { return (i + 1) % points_.size(); }
  Place project(std::size_t segment, const Vec3d& p) const;

  std::vector<Vec3d> points_;
  std::vector<double> s_;  // distance along the line at each point
  bool closed_;
  double length_m_ = 0;
  double window_m_;
  Place last_;
  bool located_ = false;
};

}  // namespace singletrack
