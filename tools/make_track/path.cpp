#include "path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace singletrack::tools {

Path integrate_plan(const std::vector<PlanSegment>& plan, double x0, double y0, double heading0,
                    double z0, double step) {
  Path path;
  double x = x0, y = y0, heading = heading0, z = z0, s = 0;
  path.points.push_back({0, x, y, z, heading, plan.empty() ? 0 : plan[0].k0,
                         plan.empty() ? 0 : plan[0].bank0, plan.empty() ? 0 : plan[0].width0});
  for (const PlanSegment& seg : plan) {
    const int n = std::max(1, int(std::ceil(seg.length / step - 1e-9)));
    const double h = seg.length / n;
    const auto k = [&](double u) { return seg.k0 + (seg.k1 - seg.k0) * u / seg.length; };
    for (int i = 0; i < n; ++i) {
      const double u0 = i * h;
      // Heading is quadratic in u: integrate cos/sin of it with Simpson on eight sub-steps.
      const auto theta = [&](double u) {
        return heading + seg.k0 * (u - u0) +
               (seg.k1 - seg.k0) * (u * u - u0 * u0) / (2 * seg.length);
      };
      constexpr int kSub = 8;
      double dx = 0, dy = 0;
      for (int j = 0; j < kSub; ++j) {
        const double a = u0 + h * j / kSub, b = u0 + h * (j + 1) / kSub, m = 0.5 * (a + b);
        dx += (b - a) / 6 * (std::cos(theta(a)) + 4 * std::cos(theta(m)) + std::cos(theta(b)));
        dy += (b - a) / 6 * (std::sin(theta(a)) + 4 * std::sin(theta(m)) + std::sin(theta(b)));
      }
      x += dx, y += dy;
      heading = theta(u0 + h);
      z += seg.grade * h;
      s += h;
      const double f = (u0 + h) / seg.length;
      path.points.push_back({s, x, y, z, heading, k(u0 + h),
                             seg.bank0 + (seg.bank1 - seg.bank0) * f,
                             seg.width0 + (seg.width1 - seg.width0) * f});
    }
  }
  return path;
}

Path loop_through(const std::vector<std::array<double, 2>>& c, double step) {
  // Dense centripetal Catmull-Rom samples, then resampled to equal arc length.
  const std::size_t n = c.size();
  std::vector<std::array<double, 2>> dense;
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p0 = c[(i + n - 1) % n];
    const auto& p1 = c[i];
    const auto& p2 = c[(i + 1) % n];
    const auto& p3 = c[(i + 2) % n];
    const auto knot = [](const std::array<double, 2>& a, const std::array<double, 2>& b) {
      return std::sqrt(std::hypot(b[0] - a[0], b[1] - a[1]));
    };
    const double t0 = 0, t1 = t0 + knot(p0, p1), t2 = t1 + knot(p1, p2), t3 = t2 + knot(p2, p3);
    constexpr int kDense = 400;
    for (int j = 0; j < kDense; ++j) {
      const double t = t1 + (t2 - t1) * j / kDense;
      std::array<double, 2> out{};
      for (int d = 0; d < 2; ++d) {
        const double a1 = (t1 - t) / (t1 - t0) * p0[d] + (t - t0) / (t1 - t0) * p1[d];
        const double a2 = (t2 - t) / (t2 - t1) * p1[d] + (t - t1) / (t2 - t1) * p2[d];
        const double a3 = (t3 - t) / (t3 - t2) * p2[d] + (t - t2) / (t3 - t2) * p3[d];
        const double b1 = (t2 - t) / (t2 - t0) * a1 + (t - t0) / (t2 - t0) * a2;
        const double b2 = (t3 - t) / (t3 - t1) * a2 + (t - t1) / (t3 - t1) * a3;
        out[d] = (t2 - t) / (t2 - t1) * b1 + (t - t1) / (t2 - t1) * b2;
      }
      dense.push_back(out);
    }
  }
  std::vector<double> cum{0};
  for (std::size_t i = 1; i <= dense.size(); ++i) {
    const auto& a = dense[i - 1];
    const auto& b = dense[i % dense.size()];
    cum.push_back(cum.back() + std::hypot(b[0] - a[0], b[1] - a[1]));
  }
  const double total = cum.back();
  const int m = std::max(8, int(std::round(total / step)));
  Path path;
  path.closed = true;
  std::size_t k = 0;
  for (int i = 0; i <= m; ++i) {
    const double s = total * i / m;
    while (k + 1 < cum.size() - 1 && cum[k + 1] < s) ++k;
    const double f = (s - cum[k]) / std::max(1e-12, cum[k + 1] - cum[k]);
    const auto& a = dense[k % dense.size()];
    const auto& b = dense[(k + 1) % dense.size()];
    PathPoint p;
    p.s = s;
    p.x = a[0] + (b[0] - a[0]) * f;
    p.y = a[1] + (b[1] - a[1]) * f;
    path.points.push_back(p);
  }
  path.points.back().x = path.points.front().x;  // exactly closed
  path.points.back().y = path.points.front().y;
  // Heading and curvature by central differences around the loop.
  const std::size_t count = path.points.size() - 1;  // distinct points
  for (std::size_t i = 0; i <= count; ++i) {
    const PathPoint& prev = path.points[(i + count - 1) % count];
    const PathPoint& next = path.points[(i + 1) % count];
    const PathPoint& here = path.points[i % count];
    const double h0 = std::atan2(here.y - prev.y, here.x - prev.x);
    const double h1 = std::atan2(next.y - here.y, next.x - here.x);
    double dh = h1 - h0;
    while (dh > std::numbers::pi) dh -= 2 * std::numbers::pi;
    while (dh < -std::numbers::pi) dh += 2 * std::numbers::pi;
    path.points[i].heading = std::atan2(next.y - prev.y, next.x - prev.x);
    path.points[i].curvature = dh / (total / m);
  }
  return path;
}

std::vector<double> smooth_along(const Path& path, const std::vector<double>& v, double window) {
  const std::size_t n = v.size();
  if (n < 3) return v;
  const double step = path.length() / double(n - 1);
  const int half = std::max(0, int(std::round(window / step / 2)));
  std::vector<double> out(n);
  const std::size_t distinct = path.closed ? n - 1 : n;
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0;
    int count = 0;
    for (int k = -half; k <= half; ++k) {
      long j = long(i) + k;
      if (path.closed) {
        j = ((j % long(distinct)) + long(distinct)) % long(distinct);
      } else {
        j = std::clamp(j, 0L, long(n) - 1);
      }
      sum += v[std::size_t(j)];
      ++count;
    }
    out[i] = sum / count;
  }
  if (path.closed) out[n - 1] = out[0];
  return out;
}

PathIndex::PathIndex(const Path& path, double bucket_m) : path_(path), bucket_(bucket_m) {
  double x1 = -1e300, y1 = -1e300;
  x0_ = y0_ = 1e300;
  for (const PathPoint& p : path.points) {
    x0_ = std::min(x0_, p.x), y0_ = std::min(y0_, p.y);
    x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  nx_ = int((x1 - x0_) / bucket_) + 1;
  ny_ = int((y1 - y0_) / bucket_) + 1;
  buckets_.resize(std::size_t(nx_) * std::size_t(ny_));
  for (std::size_t i = 0; i + 1 < path.points.size(); ++i) {
    const PathPoint& p = path.points[i];
    const int bx = int((p.x - x0_) / bucket_), by = int((p.y - y0_) / bucket_);
    buckets_[std::size_t(by) * std::size_t(nx_) + std::size_t(bx)].push_back(i);
  }
}

PathIndex::Nearest PathIndex::nearest(double x, double y, double radius) const {
  Nearest best;
  best.distance = radius;
  const double reach = radius + 2 * bucket_;  // a segment's start may lie a bucket away
  const int bx0 = std::max(0, int(std::floor((x - reach - x0_) / bucket_)));
  const int bx1 = std::min(nx_ - 1, int(std::floor((x + reach - x0_) / bucket_)));
  const int by0 = std::max(0, int(std::floor((y - reach - y0_) / bucket_)));
  const int by1 = std::min(ny_ - 1, int(std::floor((y + reach - y0_) / bucket_)));
  for (int by = by0; by <= by1; ++by)
    for (int bx = bx0; bx <= bx1; ++bx)
      for (std::size_t i : buckets_[std::size_t(by) * std::size_t(nx_) + std::size_t(bx)]) {
        const PathPoint& a = path_.points[i];
        const PathPoint& b = path_.points[i + 1];
        const double ex = b.x - a.x, ey = b.y - a.y, len2 = ex * ex + ey * ey;
        const double t =
            len2 > 0 ? std::clamp(((x - a.x) * ex + (y - a.y) * ey) / len2, 0.0, 1.0) : 0;
        const double px = a.x + t * ex - x, py = a.y + t * ey - y;
        const double d = std::hypot(px, py);
        if (d < best.distance) {
          best.found = true;
          best.distance = d;
          best.segment = i;
          best.t = t;
          // Left of travel is positive: the cross product of the tangent with the offset.
          best.lateral = (ex * (y - a.y) - ey * (x - a.x)) >= 0 ? d : -d;
        }
      }
  return best;
}

PathPoint PathIndex::at(const Nearest& n) const {
  const PathPoint& a = path_.points[n.segment];
  const PathPoint& b = path_.points[n.segment + 1];
  PathPoint p = a;
  const double t = n.t;
  p.s = a.s + (b.s - a.s) * t;
  p.x = a.x + (b.x - a.x) * t;
  p.y = a.y + (b.y - a.y) * t;
  p.z = a.z + (b.z - a.z) * t;
  p.bank = a.bank + (b.bank - a.bank) * t;
  p.width = a.width + (b.width - a.width) * t;
  p.curvature = a.curvature + (b.curvature - a.curvature) * t;
  return p;
}

}  // namespace singletrack::tools
