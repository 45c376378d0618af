#include "tasks/centerline_progress.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace singletrack {

CenterlineProgress::CenterlineProgress(std::vector<Vec3d> points, bool closed, double window_m)
    : points_(std::move(points)), closed_(closed), window_m_(window_m) {
  if (points_.size() < 2)
    throw std::invalid_argument("CenterlineProgress: a centerline needs at least two points");
  s_.resize(points_.size() + 1, 0.0);
  for (std::size_t i = 0; i < segment_count(); ++i) {
    const Vec3d& a = points_[i];
    const Vec3d& b = points_[next(i)];
    s_[i + 1] = s_[i] + std::hypot(b.x - a.x, b.y - a.y);
  }
  length_m_ = s_[segment_count()];
  if (!(length_m_ > 0))
    throw std::invalid_argument("CenterlineProgress: the centerline has no length");
}

CenterlineProgress::Place CenterlineProgress::project(std::size_t segment, const Vec3d& p) const {
  const Vec3d& a = points_[segment];
  const Vec3d& b = points_[next(segment)];
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  const double u =
      len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  const double len = std::sqrt(len2);
  Place place;
  place.segment = segment;
  place.s_m = s_[segment] + u * len;
  place.heading_rad = std::atan2(dy, dx);
  // The cross product of the line's direction with the way to p: + when p is to its left.
  place.offset_m = len > 0 ? (dx * (p.y - a.y) - dy * (p.x - a.x)) / len : 0.0;
  const double qx = a.x + u * dx - p.x, qy = a.y + u * dy - p.y;
  place.distance2_m2 = qx * qx + qy * qy;
  return place;
}

CenterlineProgress::Place CenterlineProgress::locate(const Vec3d& p) {
  Place best;
  double best_d2 = INFINITY;
  const auto consider = [&](std::size_t segment) {
    const Place place = project(segment, p);
    if (place.distance2_m2 < best_d2) best_d2 = place.distance2_m2, best = place;
  };
  if (located_) {
    // Segments within the window either way of the last one.
    consider(last_.segment);
    for (int direction : {+1, -1}) {
      std::size_t i = last_.segment;
      double covered = 0;
      while (covered < window_m_) {
        if (direction > 0) {
          if (!closed_ && i + 1 >= segment_count()) break;
          i = (i + 1) % segment_count();
        } else {
          if (!closed_ && i == 0) break;
          i = (i + segment_count() - 1) % segment_count();
        }
        if (i == last_.segment) break;
        covered += s_[i + 1] - s_[i];
        consider(i);
      }
    }
    if (best_d2 <= window_m_ * window_m_) {
      last_ = best;
      return best;
    }
  }
  // The first call, or far from the last place (put back after a fall): the whole line.
  for (std::size_t i = 0; i < segment_count(); ++i) consider(i);
  last_ = best;
  located_ = true;
  return best;
}

Vec3d CenterlineProgress::point_at(double s_m) const {
  if (closed_) {
    s_m = std::fmod(s_m, length_m_);
    if (s_m < 0) s_m += length_m_;
  } else {
    s_m = std::clamp(s_m, 0.0, length_m_);
  }
  // The segment holding s_m: the last point at or before it.
  const auto end = s_.begin() + std::ptrdiff_t(segment_count() + 1);
  std::size_t i = std::size_t(std::upper_bound(s_.begin(), end, s_m) - s_.begin());
  i = std::min(i == 0 ? 0 : i - 1, segment_count() - 1);
  const Vec3d& a = points_[i];
  const Vec3d& b = points_[next(i)];
  const double len = s_[i + 1] - s_[i];
  const double u = len > 0 ? (s_m - s_[i]) / len : 0.0;
  return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.z + u * (b.z - a.z)};
}

double CenterlineProgress::advance_m(double s_a, double s_b) const {
  double d = s_b - s_a;
  if (closed_) {
    d = std::remainder(d, length_m_);  // into [-L/2, L/2]
  }
  return d;
}

void CenterlineProgress::restore(std::size_t segment, bool located) {
  if (segment >= segment_count())
    throw std::invalid_argument("CenterlineProgress::restore: no such segment");
  last_.segment = segment;
  located_ = located;
}

}  // namespace singletrack
