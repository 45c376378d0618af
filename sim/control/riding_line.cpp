// The autopilot's riding line: the track's centerline with its curvature, the ground's cross
// slope and grip along it, and the speed plan those allow.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include "probe/crash_rules.hpp"
#include "singletrack/angles.hpp"
#include "singletrack/autopilot.hpp"
#include "singletrack/surfaces.hpp"

namespace singletrack {

namespace {
// Curvature is measured over this much line either side of a point (m): centerline points lie
// up to 2 m apart, and a heading change over one short segment is noise, not a corner.
constexpr double kCurvatureSpanM = 3.0;
// The fixed point of a banked turn's grip speed and its load (below) settles to well under
// 0.1 % in this many rounds: the load sensitivity's exponent is a small fraction.
constexpr int kTurnLoadRounds = 4;
// Bisections of the speed braking reaches over one line step: 2^-30 of a m/s or so.
constexpr int kBrakeBisections = 30;

// The wheels' load in a steady turn at speed v over their load at rest, N / (m g): the ground's
// normal carries the weight's share g cos(beta) and the turn's v^2 kappa sin(beta), beta the
// bank into the turn (seed 001 sec. 2.4.1's resultant resolved on the ground's normal).
double turn_load(double bank_into_turn_rad, double kappa_abs, double v, double g) {
  return std::max(
      0.0, std::cos(bank_into_turn_rad) + v * v * kappa_abs * std::sin(bank_into_turn_rad) / g);
}

// The friction ellipse's axes per newton of load at that load (vehicle/tyre.hpp): drive and
// brake mu (N / N0)^-q, the side the lateral ratio times that. At rest's load, the surface's mu.
double brake_friction(const TyreGrip& t, double mu, double load) {
  return load > 0 ? mu * std::pow(load, -t.load_sensitivity) : mu;
}
double side_friction(const TyreGrip& t, double mu, double load) {
  return t.lateral_friction_ratio * brake_friction(t, mu, load);
}
}  // namespace

std::size_t RidingLine::next(std::size_t i, std::size_t steps) const {
  const std::size_t n = points_.size();
  return closed_ ? (i + steps) % n : std::min(i + steps, n - 1);
}

std::size_t RidingLine::previous(std::size_t i) const {
  const std::size_t n = points_.size();
  return closed_ ? (i + n - 1) % n : (i == 0 ? 0 : i - 1);
}

std::size_t RidingLine::ahead(std::size_t i, double ahead_m) const {
  double travelled = 0;
  while (travelled < ahead_m) {
    const std::size_t j = next(i);
    if (j == i) break;
    const Vec3d &a = points_[i].at, &b = points_[j].at;
    travelled += std::hypot(b.x - a.x, b.y - a.y);
    i = j;
  }
  return i;
}

void RidingLine::plan_jumps(const AutopilotParams& p, double g) {
  const std::size_t n = points_.size();
  std::vector<std::pair<std::size_t, double>> lips;  // point, speed needed
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t after = next(i);
    if (after == i) break;
    const Point& lip = points_[i];
    if (lip.at.z - points_[after].at.z < p.jump_lip_drop_m) continue;
    // The landing: the first point back near the lip's height within the longest gap.
    double gap = 0;
    std::size_t j = after;
    bool landed = false;
    for (std::size_t k = i; gap <= p.jump_max_gap_m;) {
      const std::size_t m = next(k);
      if (m == k) break;
      gap += std::hypot(points_[m].at.x - points_[k].at.x, points_[m].at.y - points_[k].at.y);
      k = m;
      if (points_[k].at.z >= lip.at.z - p.jump_landing_below_m) {
        j = k;
        landed = true;
        break;
      }
    }
    if (!landed) continue;
    // The ramp's angle from the last metres before the lip.
    std::size_t b = i;
    for (double d = 0; d < 2.0;) {
      const std::size_t m = previous(b);
      if (m == b) break;
      d += std::hypot(points_[b].at.x - points_[m].at.x, points_[b].at.y - points_[m].at.y);
      b = m;
    }
    const double run = std::hypot(lip.at.x - points_[b].at.x, lip.at.y - points_[b].at.y);
    const double theta = run > 0 ? std::atan2(lip.at.z - points_[b].at.z, run) : 0.0;
    const double x = gap + p.jump_clearance_m, h = points_[j].at.z - lip.at.z;
    // z(x) = x tan(theta) - g x^2 / (2 v^2 cos^2 theta) >= h.
    const double lift = x * std::tan(theta) - h;
    if (lift <= 0) continue;  // no speed clears it from this ramp
    const double c = std::cos(theta);
    const double need = p.jump_speed_margin * std::sqrt(g * x * x / (2.0 * c * c * lift));
    if (need > p.jump_max_speed_mps) continue;
    points_[i].jump_speed_mps = need;
    lips.emplace_back(i, need);
    // The flight: from the lip over the gap to the landing and the clearance past its edge.
    double flown = 0;
    for (std::size_t k = i; flown <= x;) {
      points_[k].jump_flight = true;
      const std::size_t m = next(k);
      if (m == k) break;
      flown += std::hypot(points_[m].at.x - points_[k].at.x, points_[m].at.y - points_[k].at.y);
      k = m;
    }
  }
  // The floor over each approach: the bike has to arrive at the lip that fast, and the ramp up
  // to it takes v^2 = 2 g dz (the climb's kinetic energy) off on the way.
  for (const auto& [lip, need] : lips) {
    double d = 0;
    for (std::size_t k = lip; d <= p.jump_approach_m;) {
      const double climb = std::max(0.0, points_[lip].at.z - points_[k].at.z);
      points_[k].planned_speed_mps =
          std::max(points_[k].planned_speed_mps, std::sqrt(need * need + 2.0 * g * climb));
      points_[k].jump_approach = true;
      const std::size_t m = previous(k);
      if (m == k) break;
      d += std::hypot(points_[k].at.x - points_[m].at.x, points_[k].at.y - points_[m].at.y);
      k = m;
    }
  }
}

RidingLine::RidingLine(const Track& track, const AutopilotParams& p, const TyreGrip& tyres,
                       double g)
    : closed_(track.centerline_closed) {
  const std::vector<Vec3d>& line = track.centerline;
  const std::size_t n = line.size();
  points_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    points_[i].at = line[i];
    if (i > 0)
      points_[i].s_m =
          points_[i - 1].s_m + std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y);
  }
  if (n < 2) return;
  length_m_ = points_.back().s_m;
  if (closed_) length_m_ += std::hypot(line[0].x - line[n - 1].x, line[0].y - line[n - 1].y);

  // The line walked back and forth from i until kCurvatureSpanM.
  const auto back = [&](std::size_t i) {
    double d = 0;
    while (d < kCurvatureSpanM) {
      const std::size_t j = previous(i);
      if (j == i) break;
      d += std::hypot(line[i].x - line[j].x, line[i].y - line[j].y);
      i = j;
    }
    return i;
  };
  // The point d metres of the line on from point i (forwards or back), between its points; none
  // past an open line's end.
  const auto along_line = [&](std::size_t i, double d, bool forwards) -> std::optional<Vec3d> {
    for (;;) {
      const std::size_t j = forwards ? next(i) : previous(i);
      if (j == i) return std::nullopt;
      const double step = std::hypot(line[j].x - line[i].x, line[j].y - line[i].y);
      if (step >= d) {
        const double f = step > 0 ? d / step : 0.0;
        return Vec3d{line[i].x + f * (line[j].x - line[i].x),
                     line[i].y + f * (line[j].y - line[i].y), 0.0};
      }
      d -= step;
      i = j;
    }
  };
  const Heightmap& hm = track.heightmap;
  const SurfaceTable& surfaces = SurfaceTable::standard();
  for (std::size_t i = 0; i < n; ++i) {
    Point& pt = points_[i];
    const std::size_t a = back(i), b = ahead(i, kCurvatureSpanM);
    const Vec3d &pa = line[a], &pi = line[i], &pb = line[b];
    const double h_in = std::atan2(pi.y - pa.y, pi.x - pa.x);
    const double h_out = std::atan2(pb.y - pi.y, pb.x - pi.x);
    const double run_in = std::hypot(pi.x - pa.x, pi.y - pa.y);
    const double run_out = std::hypot(pb.x - pi.x, pb.y - pi.y);
    const double arc = run_in + run_out;
    pt.heading_rad = std::atan2(pb.y - pa.y, pb.x - pa.x);
    // The profile's curvature over crest_chord_m of the line each way (content/autopilot.toml:
    // a crest shorter than the turn's chords, a whoop, at the scale the bike's wheels cross
    // it): its slope turns down at a crest (+), up in a dip. Read on the line itself, not
    // along a chord: on a banked bend a chord cuts inside and down the bank.
    const double c = p.crest_chord_m;
    const std::optional<Vec3d> behind = along_line(i, c, false), beyond = along_line(i, c, true);
    if (behind && beyond) {
      const double z_a = hm.height(behind->x, behind->y), z_b = hm.height(beyond->x, beyond->y);
      const double z_i = hm.height(pi.x, pi.y);
      pt.crest_curvature = -(std::atan2(z_b - z_i, c) - std::atan2(z_i - z_a, c)) / c;
    }
    // The heading turns between the two chords' middles, half the arc apart (the very ends of
    // an open line have one chord: straight).
    pt.curvature = (a == i || b == i) ? 0.0
                                      : 2.0 * std::remainder(h_out - h_in, 2 * std::numbers::pi) /
                                            std::max(arc, 1e-6);
    // The ground across the line: its cross slope as a roll, the same reading as the bike's
    // banking probes (left higher -> the ground's normal leans right, + roll).
    const double lx = -std::sin(pt.heading_rad), ly = std::cos(pt.heading_rad);
    const double b_m = p.bank_probe_m;
    const double z_left = hm.height(pi.x + lx * b_m, pi.y + ly * b_m);
    const double z_right = hm.height(pi.x - lx * b_m, pi.y - ly * b_m);
    pt.ground_roll_rad = std::atan2(z_left - z_right, 2.0 * b_m);
    pt.mu = std::min({surfaces.by_id(hm.surface_at(pi.x, pi.y)).mu,
                      surfaces.by_id(hm.surface_at(pi.x + lx * b_m, pi.y + ly * b_m)).mu,
                      surfaces.by_id(hm.surface_at(pi.x - lx * b_m, pi.y - ly * b_m)).mu});
  }

  plan_speeds(p, tyres, g);
  // Jumps last: a lip's speed is a floor that the corners beyond the landing do not lower (the
  // braking for them comes after the landing, not in the air).
  plan_jumps(p, g);
}

void RidingLine::plan_speeds(const AutopilotParams& p, const TyreGrip& tyres, double g) {
  const std::size_t n = points_.size();
  // The speed each point allows on its own: the cruising speed, the lean limit
  // (v^2 kappa <= g tan(max lean)) and the tyres' side grip in the banked turn (seed 001
  // sec. 2.4.1's v_max, with the share grip_use of the side axis of the tyres' friction
  // ellipse at the turn's load: banked, the wheels carry more than their weight, and a tyre's
  // grip per newton falls with its load, so the turn's speed and its load are solved together).
  // On a bank steeper than the friction holds, at least the slowest safe speed with a margin
  // (the side axis at rest's load: a bike that slows slides down the bank with less load).
  // Camber does not enter the limit: camber thrust and slip share one side force, and the
  // ellipse bounds it whichever makes it (vehicle/tyre.hpp).
  const double tan_max_lean = std::tan(p.max_lean_deg * kRadPerDeg);
  for (Point& pt : points_) {
    double v = p.speed_mps;
    const double k = std::fabs(pt.curvature);
    double level_v2 = std::numeric_limits<double>::infinity();  // the turn's limits, V^2
    pt.grip_speed_mps = std::numeric_limits<double>::infinity();
    if (k > 1e-9) {
      const double r = 1.0 / k;
      const double bank_for_turn = pt.curvature > 0 ? -pt.ground_roll_rad : pt.ground_roll_rad;
      const double lean_v2 = g * tan_max_lean * r;
      double load = std::cos(bank_for_turn);
      for (int round = 0; round < kTurnLoadRounds; ++round) {
        const double grip = p.grip_use * side_friction(tyres, pt.mu, load);
        pt.grip_speed_mps = safe_speeds(bank_for_turn, r, grip, g).v_max_mps;
        if (!std::isfinite(pt.grip_speed_mps)) break;
        load = turn_load(bank_for_turn, k, pt.grip_speed_mps, g);
      }
      const double grip_v = pt.grip_speed_mps;
      level_v2 = std::min(lean_v2, grip_v * grip_v);
      v = std::min(v, std::sqrt(lean_v2));
      v = std::min(v, grip_v);
      const double v_min =
          safe_speeds(bank_for_turn, r, side_friction(tyres, pt.mu, 1.0), g).v_min_mps;
      if (std::isfinite(v_min)) v = std::max(v, std::min(p.speed_mps, p.min_speed_margin * v_min));
    }
    // Over a crest the wheels carry m (g - v^2 k_v): the lean limit and seed 001 sec. 2.4.1's
    // v_max above, both proportional to g, take that lower g, v^2 = V^2 (g - v^2 k_v) / g for
    // the level-ground limit V; on a straight (V unbounded) the wheels leave the ground at
    // v^2 = g / k_v.
    if (pt.crest_curvature > 0) {
      const double crest = std::isinf(level_v2)
                               ? g / pt.crest_curvature
                               : g * level_v2 / (g + level_v2 * pt.crest_curvature);
      v = std::min(v, std::sqrt(crest));
    }
    pt.planned_speed_mps = v;
  }
  // An open line ends at rest.
  if (!closed_) points_.back().planned_speed_mps = 0.0;
  // Braking in time: walking back from each point, v^2 <= v_next^2 + 2 a ds. The deceleration is
  // the planned one, brake_decel_g, at most what the friction ellipse leaves beside the turn
  // there: with the share u of the side grip the turn takes at that speed, the brakes have
  // sqrt(1 - u^2) of the braking axis (both at the share grip_use), times the turn's load.
  // So the braking is done before a turn taken at its grip's limit, and eased into a gentler
  // one. Twice round a loop carries a corner over the start.
  const std::size_t passes = closed_ ? 2 * n : n - 1;
  std::size_t j = n - 1;
  for (std::size_t pass = 0; pass < passes; ++pass) {
    const std::size_t i = previous(j);
    const Point& pt = points_[i];
    const double ds = std::hypot(pt.at.x - points_[j].at.x, pt.at.y - points_[j].at.y);
    const double k = std::fabs(pt.curvature);
    const double bank_for_turn = pt.curvature > 0 ? -pt.ground_roll_rad : pt.ground_roll_rad;
    const double v_next = points_[j].planned_speed_mps;
    // The deceleration the ellipse leaves at i falls as the speed there rises (the turn takes
    // more of the side grip): the speed at i is where v^2 = v_next^2 + 2 a(v) ds, bisected
    // between the next point's speed and what the planned braking alone reaches.
    const auto decel_at = [&](double v) {
      if (k <= 1e-9) return std::min(p.brake_decel_g, p.grip_use * pt.mu) * g;
      const double load = turn_load(bank_for_turn, k, v, g);
      const double side_share =
          std::min(1.0, lean_danger_from_bank(v, 1.0 / k, bank_for_turn,
                                              p.grip_use * side_friction(tyres, pt.mu, load), g));
      const double axis = p.grip_use * brake_friction(tyres, pt.mu, load) * load *
                          std::sqrt(1.0 - side_share * side_share);
      return std::min(p.brake_decel_g, axis) * g;
    };
    double slow = v_next, fast = std::sqrt(v_next * v_next + 2.0 * p.brake_decel_g * g * ds);
    for (int round = 0; round < kBrakeBisections; ++round) {
      const double v = 0.5 * (slow + fast);
      (v * v <= v_next * v_next + 2.0 * decel_at(v) * ds ? slow : fast) = v;
    }
    const double reach = slow;
    points_[i].planned_speed_mps = std::min(points_[i].planned_speed_mps, reach);
    j = i;
  }
}

}  // namespace singletrack
