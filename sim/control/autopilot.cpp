#include "singletrack/autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace singletrack {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
// How far along the line the nearest-point search looks each call (points; ~2 m apart at most).
constexpr std::size_t kSearchWindow = 40;
// The corner-speed look: curvature is taken as the largest over this distance ahead, m.
constexpr double kCornerLookM = 30.0;
// Line-keeping gains: curvature asked per metre off the line (1/m^2) and per radian of heading
// off it (1/m); small enough to converge over a few bike lengths without weaving.
constexpr double kLateralGain = 0.004;
constexpr double kHeadingGain = 0.05;
}  // namespace

Autopilot::Autopilot(const Track& track, AutopilotParams params, double g)
    : line_(track.centerline), closed_(track.centerline_closed), p_(params), g_(g) {}

std::size_t Autopilot::advance(const Vec3d& p) {
  const std::size_t n = line_.size();
  const auto d2 = [&](std::size_t i) {
    const Vec3d& q = line_[i % n];
    return (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y);
  };
  if (!located_) {  // the first call: the whole line
    for (std::size_t i = 0; i < n; ++i)
      if (d2(i) < d2(index_)) index_ = i;
    located_ = true;
    return index_;
  }
  std::size_t best = index_;
  for (std::size_t k = 1; k < kSearchWindow; ++k) {
    const std::size_t i = closed_ ? (index_ + k) % n : std::min(index_ + k, n - 1);
    if (d2(i) < d2(best)) best = i;
  }
  index_ = best;
  return index_;
}

Controls Autopilot::control(const BodyState& s) {
  Controls c;
  if (line_.size() < 2) return c;
  const std::size_t n = line_.size();
  const double v = std::hypot(s.velocity.x, s.velocity.y);
  const std::size_t at = advance(s.position);
  // Where the bike is against the line: lateral error (+ = left of it) and heading error.
  const std::size_t nxt = closed_ ? (at + 1) % n : std::min(at + 1, n - 1);
  const std::size_t prv = closed_ ? (at + n - 1) % n : (at == 0 ? 0 : at - 1);
  const double path_heading = std::atan2(line_[nxt].y - line_[prv].y, line_[nxt].x - line_[prv].x);
  const double ex = s.position.x - line_[at].x, ey = s.position.y - line_[at].y;
  const double lateral = -std::sin(path_heading) * ex + std::cos(path_heading) * ey;
  const double heading_error = std::remainder(path_heading - s.heading_rad, 2 * std::numbers::pi);
  // The path's own curvature a little ahead (the lean takes time to build: seed 001 sec. 3.4),
  // from the heading change over a few points there.
  const double ahead_m = std::max(p_.lookahead_min_m, v * p_.lookahead_s);
  std::size_t i = at;
  double travelled = 0;
  while (travelled < ahead_m) {
    const std::size_t next = closed_ ? (i + 1) % n : std::min(i + 1, n - 1);
    if (next == i) break;
    travelled += std::hypot(line_[next].x - line_[i].x, line_[next].y - line_[i].y);
    i = next;
  }
  const std::size_t i0 = closed_ ? (i + n - 2) % n : (i < 2 ? 0 : i - 2);
  const std::size_t i1 = closed_ ? (i + 2) % n : std::min(i + 2, n - 1);
  const double h0 = std::atan2(line_[i].y - line_[i0].y, line_[i].x - line_[i0].x);
  const double h1 = std::atan2(line_[i1].y - line_[i].y, line_[i1].x - line_[i].x);
  const double arc = std::hypot(line_[i].x - line_[i0].x, line_[i].y - line_[i0].y) +
                     std::hypot(line_[i1].x - line_[i].x, line_[i1].y - line_[i].y);
  const double path_kappa =
      2.0 * std::remainder(h1 - h0, 2 * std::numbers::pi) / std::max(arc, 1e-3);
  // Curvature asked: the path's, plus corrections that bring the bike back onto the line
  // (+ = left): towards it across, and into its direction.
  const double kappa = path_kappa - kLateralGain * lateral + kHeadingGain * heading_error;
  const double lean = std::atan(v * v * kappa / g_);  // + = a left turn's lean
  c.lean_deg = std::clamp(-lean / kDeg, -p_.max_lean_deg, p_.max_lean_deg);  // + = lean right

  // The speed the sharpest curve in the next stretch allows: v^2 kappa <= a_lat.
  double k_max = 0;
  std::size_t j = at;
  travelled = 0;
  while (travelled < kCornerLookM) {
    const std::size_t a = j, b = closed_ ? (j + 1) % n : std::min(j + 1, n - 1),
                      cidx = closed_ ? (j + 2) % n : std::min(j + 2, n - 1);
    if (b == a || cidx == b) break;
    const double g0 = std::atan2(line_[b].y - line_[a].y, line_[b].x - line_[a].x);
    const double g1 = std::atan2(line_[cidx].y - line_[b].y, line_[cidx].x - line_[b].x);
    const double seg = std::hypot(line_[b].x - line_[a].x, line_[b].y - line_[a].y);
    k_max = std::max(
        k_max, std::fabs(std::remainder(g1 - g0, 2 * std::numbers::pi)) / std::max(seg, 1e-3));
    travelled += seg;
    j = b;
  }
  const double corner = k_max > 1e-6 ? std::sqrt(p_.lateral_accel_g * g_ / k_max) : p_.speed_mps;
  target_speed_ = std::min(p_.speed_mps, corner);
  const double error = target_speed_ - v;
  c.throttle = std::clamp(p_.speed_gain * error, 0.0, 1.0);
  const double over = -error - p_.brake_margin_mps;
  c.brake_front = c.brake_rear = std::clamp(0.3 * over, 0.0, 1.0);
  return c;
}

}  // namespace singletrack
