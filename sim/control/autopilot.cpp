#include "singletrack/autopilot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "singletrack/angles.hpp"

namespace singletrack {

namespace {
// How far along the line the nearest-point search looks each call (points; ~2 m apart at most).
constexpr std::size_t kSearchWindow = 40;
// Below this speed the velocity's direction is noise (standing, wobbling): the frame's heading
// stands for it, m/s.
constexpr double kCourseMinSpeedMps = 1.0;
}  // namespace

namespace {
// Parameters built by hand rather than read by load_autopilot_params must still make sense: a
// zero settling distance or grip share would put NaN into the controls.
const AutopilotParams& checked(const AutopilotParams& p) {
  const std::pair<const char*, double> positive[] = {{"speed_mps", p.speed_mps},
                                                     {"settle_time_s", p.settle_time_s},
                                                     {"settle_min_m", p.settle_min_m},
                                                     {"damping", p.damping},
                                                     {"relocate_m", p.relocate_m},
                                                     {"max_lean_deg", p.max_lean_deg},
                                                     {"grip_use", p.grip_use},
                                                     {"lean_grip_use", p.lean_grip_use},
                                                     {"bank_probe_m", p.bank_probe_m},
                                                     {"min_speed_margin", p.min_speed_margin},
                                                     {"brake_decel_g", p.brake_decel_g},
                                                     {"air_pitch_band_deg", p.air_pitch_band_deg},
                                                     {"crouch_band_mps", p.crouch_band_mps}};
  for (const auto& [name, v] : positive)
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument(
          std::string("AutopilotParams.") + name +
          " must be > 0 (load_autopilot_params reads content/autopilot.toml)");
  return p;
}
// The same for the tyres' grip a caller passes by hand (Body::tyre_grip reads a vehicle file
// that was checked).
const TyreGrip& checked(const TyreGrip& t) {
  if (!(t.lateral_friction_ratio > 0) || !std::isfinite(t.lateral_friction_ratio))
    throw std::invalid_argument("TyreGrip.lateral_friction_ratio must be > 0");
  if (!(t.load_sensitivity >= 0) || !(t.load_sensitivity < 1))
    throw std::invalid_argument("TyreGrip.load_sensitivity must be in [0, 1)");
  return t;
}
// A tyre's feel: the cap he keeps on a control falls over traction_release_s while the tyre is
// past traction_peak_share of its grip's peak, and rises over traction_recover_s once it grips
// (content/autopilot.toml).
double felt_cap(double cap, double grip_used, const AutopilotParams& p, double dt_s) {
  const double rate =
      grip_used > p.traction_peak_share ? -1.0 / p.traction_release_s : 1.0 / p.traction_recover_s;
  return std::clamp(cap + rate * dt_s, 0.0, 1.0);
}
}  // namespace

Autopilot::Autopilot(const Track& track, AutopilotParams params, const TyreGrip& tyres, double g)
    : line_(track, checked(params), checked(tyres), g), p_(params), tyres_(tyres), g_(g) {}

std::size_t Autopilot::locate(const Vec3d& p) {
  const auto& pts = line_.points();
  const auto d2 = [&](std::size_t i) {
    const Vec3d& q = pts[i].at;
    return (q.x - p.x) * (q.x - p.x) + (q.y - p.y) * (q.y - p.y);
  };
  if (state_.located) {
    // Forwards from the last place only: a line that doubles back (a hairpin, a spiral) lies
    // close to itself, and the nearest point overall may be on another part of it.
    std::size_t best = state_.index;
    for (std::size_t k = 1; k < kSearchWindow; ++k) {
      const std::size_t i = line_.next(state_.index, k);
      if (d2(i) < d2(best)) best = i;
    }
    state_.index = best;
    if (d2(state_.index) <= p_.relocate_m * p_.relocate_m) return state_.index;
  }
  // The first call, or far from where it was (put back after a fall): the whole line.
  state_.index = 0;
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (d2(i) < d2(state_.index)) state_.index = i;
  state_.located = true;
  return state_.index;
}

double Autopilot::line_slope(std::size_t at) const {
  const auto& pts = line_.points();
  const RidingLine::Point& a = pts[at];
  const RidingLine::Point& b = pts[line_.next(at)];
  const double run = std::hypot(b.at.x - a.at.x, b.at.y - a.at.y);
  return run > 0 ? std::atan2(b.at.z - a.at.z, run) : 0.0;
}

Controls Autopilot::control(const BodyState& s, const RiderEffort& effort, double dt_s) {
  Controls c;
  const auto& pts = line_.points();
  if (pts.size() < 2) return c;
  const double v = std::hypot(s.velocity.x, s.velocity.y);
  const std::size_t at = locate(s.position);
  const RidingLine::Point& here = pts[at];

  // Where the bike is against the line: lateral error (+ = left of it) and heading error.
  const double ex = s.position.x - here.at.x, ey = s.position.y - here.at.y;
  const double lateral = -std::sin(here.heading_rad) * ex + std::cos(here.heading_rad) * ey;
  state_.line_offset_m = lateral;
  // The direction of travel is the velocity's once it has one: the frame's heading swings with
  // every steering correction, the path it makes good does not.
  const double course =
      v > kCourseMinSpeedMps ? std::atan2(s.velocity.y, s.velocity.x) : s.heading_rad;
  const double heading_error = std::remainder(here.heading_rad - course, 2 * std::numbers::pi);

  // Curvature asked (+ = left): the path's, averaged over the travel of the next preview_s --
  // a corner coming is met by a lean that builds over that time, as the lean filter lets it
  // (seed 001 sec. 3.4) -- plus the corrections of a damped return onto the line over the
  // settling distance D.
  const std::size_t preview_end = line_.ahead(at, v * p_.preview_s);
  double kappa_sum = here.curvature;
  std::size_t kappa_n = 1;
  for (std::size_t i = at; i != preview_end;) {
    i = line_.next(i);
    kappa_sum += pts[i].curvature;
    ++kappa_n;
  }
  const RidingLine::Point& preview = pts[line_.ahead(at, 0.5 * v * p_.preview_s)];
  const double settle_m = std::max(p_.settle_min_m, v * p_.settle_time_s);
  const double line_return =
      -lateral / (settle_m * settle_m) + 2.0 * p_.damping * heading_error / settle_m;
  const double kappa = kappa_sum / double(kappa_n) + line_return;
  // The lean that curvature needs, within what the ground holds here: the roll from the
  // ground's normal at most atan(lean_grip_use mu_side) (lean danger below lean_grip_use, mu_side
  // the tyres' side axis per newton at rest's load: the surface's mu times their lateral
  // friction ratio), and the lean limit.
  // The ground is the one under the wheels where the body feels it, else the line's there.
  const bool feels_ground = s.mu > 0;
  const double mu = feels_ground ? s.mu : here.mu;
  const double ground_roll = feels_ground ? s.ground_roll_rad : here.ground_roll_rad;
  // Over a jump, and on the way up to its lip, the rider holds the bike square to the ground: in
  // the air nothing turns it, a lean still changing at the lip carries on through the flight
  // (its roll rate), and landing leant over for the line beyond slid both tyres out (the offroad
  // track's double and table).
  // On the approach he still steers for the line (off it, he took off from the lip's grassy
  // side and landed beside the landing), leaning no more than jump_approach_lean_deg from
  // square: a small lean's rate carried through the flight is a small one.
  const double line_roll = -std::atan(v * v * kappa / g_);  // + = lean right
  const double approach_band = p_.jump_approach_lean_deg * kRadPerDeg;
  // For the last jump_square_s before the lip he holds it square: the band's last corrections
  // took the free motocross off the lip rolling at 40-50 deg/s.
  bool squaring = here.jump_flight;
  if (here.jump_approach && !squaring) {
    const std::size_t square_end = line_.ahead(at, v * p_.jump_square_s);
    for (std::size_t i = at; i != square_end && !squaring;) {
      i = line_.next(i);
      squaring = pts[i].jump_flight;
    }
  }
  const double roll = squaring             ? ground_roll
                      : here.jump_approach ? std::clamp(line_roll, ground_roll - approach_band,
                                                        ground_roll + approach_band)
                                           : line_roll;
  const double side = tyres_.lateral_friction_ratio;
  const double grip_roll = std::atan(p_.lean_grip_use * side * mu);
  const double max_lean = p_.max_lean_deg * kRadPerDeg;
  double lo = std::max(-max_lean, ground_roll - grip_roll);
  double hi = std::min(max_lean, ground_roll + grip_roll);
  // A lean takes time to change (the lean filter's rate, seed 001 sec. 3.4): he leans no more
  // than the ground of the next lean_lookahead_s will hold -- a berm's end, a patch of grass --
  // where that leaves him any room at all.
  double lo_ahead = lo, hi_ahead = hi;
  const std::size_t lean_end = line_.ahead(at, v * p_.lean_lookahead_s);
  for (std::size_t i = at; i != lean_end;) {
    i = line_.next(i);
    const double room = std::atan(p_.lean_grip_use * side * pts[i].mu);
    lo_ahead = std::max(lo_ahead, pts[i].ground_roll_rad - room);
    hi_ahead = std::min(hi_ahead, pts[i].ground_roll_rad + room);
  }
  if (lo_ahead <= hi_ahead) lo = lo_ahead, hi = hi_ahead;
  c.lean_deg = std::clamp(roll, std::min(lo, hi), std::max(lo, hi)) / kRadPerDeg;
  // In the air he shifts his weight on the mount (rider_lean) so that both wheels meet the
  // ground he will land on together. With the pitch assist on, the assist turns the bike
  // towards the pitch his lean asks: back lifts a nose that is low, forward drops a high one.
  // With it off nothing turns the bike but his weight's own motion, the other way: the bike's
  // and his angular momentum are one, and his weight moving forward above their common centre
  // of mass turns the bike nose up for as long as it stays there (a few degrees for the
  // motocross's 0.25 m of lean shift). Taken the assist's way there, each shift turned the nose
  // further from the landing: the free-steering motocross of docs/PHYSICS.md at assist 0 met
  // the table's downslope 7 deg nose first (at -20.5 deg); the physical way, 2 deg (-8.7).
  // The same error, -1 (the nose will be low) to +1 (high), for his rear wheel below.
  double air_pitch = 0.0;
  if (!s.ground_contact) {
    const double landing = line_slope(line_.ahead(at, v * p_.landing_look_s));
    const double error = s.pitch_rad + p_.air_pitch_lead_s * s.pitch_rate_rad_s - landing;
    air_pitch = std::clamp(error / (p_.air_pitch_band_deg * kRadPerDeg), -1.0, 1.0);
    c.rider_lean = s.pitch_assist > 0 ? air_pitch : -air_pitch;
  }

  // Speed: the plan half the preview ahead, and no faster than the lean allowed turns the curvature
  // asked now (back onto the line after a jump or a reset: v^2 kappa <= g tan(roll)). That is
  // the curvature of the line here and the return onto it, against the room the lean limit
  // above leaves (the ground here and over the lean look ahead): the preview's average reads
  // the corner to come, on the ground it lies on -- a berm's, banked -- and set against the flat
  // ground before it, it braked the free motocross at 12 m/s from 11.7
  // to 8 m/s in the last 0.5 s before the offroad track's berm, leant over (the plan rides the
  // berm at 11-12 m/s on its bank), and the rear lifted (docs/PHYSICS.md).
  // On a jump's approach the floor here holds up to the lip: the preview may already see past it.
  state_.target_speed_mps = here.jump_approach
                                ? std::max(here.planned_speed_mps, preview.planned_speed_mps)
                                : preview.planned_speed_mps;
  const double kappa_now = here.curvature + line_return;
  const double roll_room = std::fabs(kappa_now > 0 ? std::min(lo, hi) : std::max(lo, hi));
  if (std::fabs(kappa_now) > 1e-9) {
    const double turnable = std::sqrt(g_ * std::tan(roll_room) / std::fabs(kappa_now));
    state_.target_speed_mps =
        std::min(state_.target_speed_mps,
                 std::max(turnable, std::min(state_.target_speed_mps, p_.steer_min_speed_mps)));
  }
  const double error = state_.target_speed_mps - v;
  double throttle = std::clamp(p_.speed_gain * error, 0.0, 1.0);
  // Pacing: above the fatigue budget the effort falls to what does not tire.
  if (effort.sustainable_throttle < 1.0) {
    const double over =
        p_.fatigue_band > 0
            ? std::clamp((effort.fatigue - p_.fatigue_budget) / p_.fatigue_band, 0.0, 1.0)
            : (effort.fatigue > p_.fatigue_budget ? 1.0 : 0.0);
    throttle = std::min(throttle, 1.0 - over * (1.0 - effort.sustainable_throttle));
  }
  // Traction: the throttle cap falls while the rear spins past the share of its grip's peak he
  // drives at and recovers while it grips.
  state_.throttle_cap = felt_cap(state_.throttle_cap, s.drive_grip_used, p_, dt_s);
  const double excess = -error - p_.brake_margin_mps;
  const double lean_danger = mu > 0 ? std::fabs(std::tan(s.roll_rad - ground_roll)) / mu : 0.0;
  const double brake_room = std::sqrt(std::max(0.0, 1.0 - lean_danger * lean_danger));
  // A closed throttle brakes the rear through its tyre as the brakes do (engine braking): in a
  // lean he shuts it no further than the same friction circle leaves room for, holding at
  // least (1 - room) of the throttle at which the engine neither drives nor brakes.
  // And the rear's feel the other way: past the same share of its peak braking slip (the
  // engine's braking or the rear brake locking it) he lets the rear brake off and opens the
  // throttle towards the engine's neutral -- a rider's clutch or blip -- and closes them again
  // once it grips.
  state_.rear_brake_cap = felt_cap(state_.rear_brake_cap, -s.drive_grip_used, p_, dt_s);
  const double throttle_floor =
      effort.neutral_throttle * std::max(1.0 - brake_room, 1.0 - state_.rear_brake_cap);
  c.throttle = std::max(std::min(throttle, state_.throttle_cap), throttle_floor);
  c.brake_front = c.brake_rear = std::clamp(p_.brake_gain * excess, 0.0, 1.0) * brake_room;
  c.brake_rear = std::min(c.brake_rear, state_.rear_brake_cap);
  // The front's grip is what the bars balance the bike with: past the same share of its peak
  // (its braking and cornering on one ellipse) he eases the front brake as he eases the
  // throttle for the rear, and squeezes it again once it grips.
  state_.front_brake_cap = felt_cap(state_.front_brake_cap, s.front_grip_used, p_, dt_s);
  c.brake_front = std::min(c.brake_front, state_.front_brake_cap);
  // In the air the brakes and a closed throttle would only stop the wheels (nothing else slows
  // the bike there): he lets the brakes go and holds the rear turning at the ground's speed,
  // so that the wheels meet the ground turning at its speed -- with an engine, its neutral
  // throttle less air_spin_gain per unit of the rim's overspin (the speed plan's throttle
  // spun the unloaded rear up); pedals he keeps turning.
  // With the pitch assist off and an engine he turns the bike with the rear wheel too: throttle
  // spins it up for a nose that will be low (its spin-up turns the bike back), the rear brake
  // stops it for a high one, while the rim stays within air_wheel_spin_band of the ground's
  // speed.
  // The same for the rear alone when only the front is down (the nose dropping off a whoop's
  // back): there too the speed plan's throttle spun the free rear up, to three times the
  // ground's speed, and it landed spinning, its side grip spent on the spin, and stepped out.
  const double overspin = v > kCourseMinSpeedMps ? (s.rear_rim_speed_mps - v) / v : 0.0;
  const double spin_holding_throttle =
      std::clamp(effort.neutral_throttle - p_.air_spin_gain * overspin, 0.0, 1.0);
  if (s.ground_contact && s.drive_wheel_up && effort.neutral_throttle > 0) {
    c.brake_rear = 0.0;
    c.throttle = spin_holding_throttle;
  }
  if (!s.ground_contact) {
    c.brake_front = c.brake_rear = 0.0;
    if (effort.neutral_throttle > 0) {
      c.throttle = spin_holding_throttle;
      if (s.pitch_assist == 0 && air_pitch < 0 && overspin < p_.air_wheel_spin_band)
        c.throttle = std::max(c.throttle, -air_pitch);
      if (s.pitch_assist == 0 && air_pitch > 0 && overspin > -p_.air_wheel_spin_band) {
        c.brake_rear = air_pitch;
        c.throttle = 0.0;
      }
    }
  }
  // Position: at speed he rides crouched low, where the drag (the power's main sink, seed 001
  // sec. 2.5.4) is least; he sits up to brake, his body a brake of its own.
  c.crouch = c.brake_front > 0 || c.brake_rear > 0
                 ? 0.0
                 : std::clamp((v - p_.crouch_speed_mps) / p_.crouch_band_mps + 1.0, 0.0, 1.0);
  c.gear = 0;  // automatic shifting
  return c;
}

}  // namespace singletrack
