#include "newcomer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "singletrack/angles.hpp"
#include "singletrack/content_tables.hpp"
#include "singletrack/text_format.hpp"

namespace singletrack::test {

namespace {
constexpr int kPlayStepHz = 240;       // the player's physics rate
constexpr double kSearchWindowM = 30;  // how far along the line his place is looked for
}  // namespace

Newcomer::Newcomer(const std::string& track, const std::string& vehicle, Device device,
                   NewcomerParams params, render::InputSettings settings)
    : device_(device), p_(params), mapper_(settings), max_lean_deg_(settings.max_lean_deg) {
  // The player's scenario for a ride chosen in the menu (render/app/session.cpp).
  sim_ = std::make_unique<Simulation>(parse_scenario_text(
      "track = " + io::toml_string(track) + "\nvehicle = " + io::toml_string(vehicle) +
          "\nduration_s = 86400.0\nstep_hz = " + std::to_string(kPlayStepHz) + "\n",
      "newcomer"));
  const Track& t = sim_->track();
  if (t.centerline.size() < 2) throw std::invalid_argument(track + " has no centerline to ride");
  line_ = std::make_unique<CenterlineProgress>(t.centerline, t.centerline_closed, kSearchWindowM);
  view_line_ =
      std::make_unique<CenterlineProgress>(t.centerline, t.centerline_closed, kSearchWindowM);
  s_start_m_ = s_last_m_ = line_->locate(sim_->body().state().position).s_m;
  const AutopilotParams line_params =
      load_autopilot_params(toml::table{{"speed_mps", p_.cruise_mps}}, "newcomer");
  bends_ = std::make_unique<RidingLine>(t, line_params, sim_->body().tyre_grip(),
                                        sim_->environment().gravity_mps2);
  jump_square_deg_ = line_params.jump_approach_lean_deg;
}

Newcomer::~Newcomer() = default;

std::size_t Newcomer::line_point(double s_m) const {
  const auto& points = bends_->points();
  const auto first =
      std::lower_bound(points.begin(), points.end(), s_m,
                       [](const RidingLine::Point& pt, double s) { return pt.s_m < s; });
  return first == points.end() ? points.size() - 1 : std::size_t(first - points.begin());
}

bool Newcomer::on_jump_approach(double s_m) const {
  const auto& here = bends_->points()[line_point(s_m)];
  return here.jump_approach || here.jump_flight;
}

double Newcomer::wished_lean_deg(const Seen& s) {
  // He aims at the line a second or two ahead (pure pursuit, Coulter 1992: the arc through his
  // place and that point, curvature 2 y / d^2 in his frame) and leans for it: phi = atan(v^2 kappa
  // / g), the lean law of seed 001 sec. 2.3.
  const auto place = view_line_->locate(s.body.position);
  const double ahead = std::max(p_.min_lookahead_m, s.speed_mps * p_.lookahead_s);
  const Vec3d aim = view_line_->point_at(place.s_m + ahead);
  const double dx = aim.x - s.body.position.x, dy = aim.y - s.body.position.y;
  const double c = std::cos(s.body.heading_rad), sn = std::sin(s.body.heading_rad);
  const double x = c * dx + sn * dy, y = -sn * dx + c * dy;
  const double kappa = 2 * y / std::max(x * x + y * y, 1e-6);
  const double g = sim_->environment().gravity_mps2;
  double lean = -std::atan(s.speed_mps * s.speed_mps * kappa / g) * kDegPerRad;  // + right
  // Over a jump he rides square: on its approach within the riding line's band of upright
  // (autopilot.toml's jump_approach_lean_deg), and in the air he leaves the bars alone.
  if (!s.body.ground_contact) lean = 0;
  if (on_jump_approach(place.s_m)) lean = std::clamp(lean, -jump_square_deg_, jump_square_deg_);
  // His hands follow what he wants with their own lag (a first-order one).
  const double follow = 1 - std::exp(-p_.frame_s / p_.hand_lag_s);
  hand_lean_deg_ += follow * (std::clamp(lean, -max_lean_deg_, max_lean_deg_) - hand_lean_deg_);
  return hand_lean_deg_;
}

double Newcomer::wished_speed_mps(const Seen& s) {
  // His cruising speed, less where the line ahead bends more than he likes to lean for -- and he
  // feels the ground: on a loose one he leans less (a share of the lean its grip holds).
  const auto place = view_line_->locate(s.body.position);
  const double g = sim_->environment().gravity_mps2;
  const double comfort = std::min(std::tan(p_.comfort_lean_deg * kRadPerDeg),
                                  s.body.mu > 0 ? p_.grip_share * s.body.mu : 1.0);
  // The bends ahead, as the autopilot's riding line measures them (its curvature over a
  // chord's span; an open line's end is straight).
  const auto& points = bends_->points();
  const std::size_t from = line_point(place.s_m);
  double wish = p_.cruise_mps;
  // A jump he sees coming he takes at the speed its gap needs (a double cannot be rolled): on
  // its approach, the speed the riding line plans for its lip (autopilot.toml's jump rules).
  double jump_floor = 0;
  const double ahead = std::max(p_.min_lookahead_m, s.speed_mps * 2 * p_.lookahead_s);
  double along = 0;
  for (std::size_t i = from; along < ahead;) {
    const double kappa = std::abs(points[i].curvature);
    // The lean law, seed 001 sec. 2.3: tan(phi) = v^2 kappa / g.
    if (kappa > 1e-6) wish = std::min(wish, std::sqrt(g * comfort / kappa));
    if (points[i].jump_approach) jump_floor = std::max(jump_floor, points[i].planned_speed_mps);
    const std::size_t next = bends_->next(i);
    if (next == i) break;  // an open line's end
    along += std::hypot(points[next].at.x - points[i].at.x, points[next].at.y - points[i].at.y);
    i = next;
  }
  return std::max(wish, jump_floor);
}

void Newcomer::frame(NewcomerRide& ride) {
  const BodyState now = sim_->body().state();
  const double speed = std::hypot(now.velocity.x, now.velocity.y);
  seen_.push_back({sim_->time_s(), now, speed});
  // What he sees: the newest view at least a reaction time old.
  while (seen_.size() > 1 && seen_[1].t_s <= sim_->time_s() - p_.reaction_s) seen_.pop_front();
  const Seen& s = seen_.front();
  const double lean_wish = wished_lean_deg(s);
  const double speed_wish = wished_speed_mps(s);

  // How much throttle or brake he wants: more the farther off his speed he is.
  const double short_of = speed_wish - s.speed_mps;
  const double spin_rate =
      s.body.drive_grip_used > p_.spin_felt_share ? -1.0 / p_.ease_off_s : 1.0 / p_.roll_on_s;
  throttle_cap_ = std::clamp(throttle_cap_ + spin_rate * p_.frame_s, 0.0, 1.0);
  const double throttle_wish =
      std::min(std::clamp(p_.pedal_gain_per_mps * short_of, 0.0, 1.0), throttle_cap_);
  const double brake_wish =
      std::clamp(-p_.pedal_gain_per_mps * (short_of + p_.brake_over_mps), 0.0, 1.0);
  Controls c;
  if (device_ == Device::keyboard) {
    // Keys only held or released. He holds a lean key while what his keys have asked for (he knows
    // how long he has held them) is short of the lean he wants, by more than his band, and the
    // other key while it is past it. A finger stays on or off a key at least min_key_s.
    const double asked = mapper_.key_lean_deg();
    render::KeyState k = keys_;
    const double t = sim_->time_s();
    const auto change = [&](bool& key, bool want, double& since) {
      if (key != want && t - since >= p_.min_key_s) {
        key = want;
        since = t;
        ++ride.key_changes;
      }
    };
    change(k.lean_right, lean_wish > asked + p_.lean_band_deg, key_since_[0]);
    change(k.lean_left, lean_wish < asked - p_.lean_band_deg, key_since_[1]);
    // The throttle and brakes likewise: held while what the key has asked for is short of
    // what he wants, let go past it (a finger feathering a key).
    const auto hold = [&](bool held, double asked_share, double wanted) {
      if (asked_share < wanted - p_.pedal_band) return true;
      if (asked_share > wanted + p_.pedal_band) return false;
      return held && wanted > 0;
    };
    change(k.throttle, hold(k.throttle, mapper_.key_throttle(), throttle_wish), key_since_[2]);
    change(k.brake, hold(k.brake, mapper_.key_brake(), brake_wish), key_since_[3]);
    keys_ = k;
    c = mapper_.from_keys(keys_, p_.frame_s);
  } else {
    // The stick over as far as the lean he wants, the triggers by how far off his speed he is.
    render::GamepadState pad;
    pad.lean_axis = std::clamp(lean_wish / max_lean_deg_, -1.0, 1.0);
    pad.throttle_axis = -1 + 2 * throttle_wish;
    pad.brake_axis = -1 + 2 * brake_wish;
    c = mapper_.from_gamepad(pad);
  }
  if (trace_ && sim_->step_index() % 60 == 0)
    std::fprintf(stderr,
                 "t %.2f v %.2f roll %.1f wish %.1f vwish %.1f ctl lean %.1f thr %.2f brk %.2f "
                 "keys %d%d%d%d off %.2f\n",
                 sim_->time_s(), speed, now.roll_rad * kDegPerRad, lean_wish, speed_wish,
                 c.lean_deg, c.throttle, c.brake_front, keys_.lean_left, keys_.lean_right,
                 keys_.throttle, keys_.brake, view_line_->locate(now.position).offset_m);
  if (trace_ && sim_->step_index() % 60 == 0)
    std::fprintf(
        stderr,
        "   s %.1f jump %d heading %.1f line %.1f pitch %.1f contact %d mu %.2f spin %.2f\n",
        view_line_->locate(now.position).s_m,
        int(on_jump_approach(view_line_->locate(now.position).s_m)), now.heading_rad * kDegPerRad,
        view_line_->locate(now.position).heading_rad * kDegPerRad, now.pitch_rad * kDegPerRad,
        int(now.ground_contact), now.mu, now.drive_grip_used);
  sim_->set_live_controls(c);
  const int steps = int(std::lround(p_.frame_s * kPlayStepHz));
  for (int i = 0; i < steps; ++i) sim_->step();

  const auto& events = sim_->events();
  for (; events_seen_ < events.size(); ++events_seen_) {
    const std::string& type = events[events_seen_].type;
    ride.events.push_back(type);
    if (type == "fall_start") ride.fell = true;
    if (type == "finish") ride.finished = true;  // the end of an open line
  }
  const auto place = line_->locate(sim_->body().state().position);
  progress_m_ += line_->advance_m(s_last_m_, place.s_m);
  s_last_m_ = place.s_m;
  ride.max_offset_m = std::max(ride.max_offset_m, std::abs(place.offset_m));
}

NewcomerRide Newcomer::ride(double distance_m, double limit_s) {
  NewcomerRide r;
  while (!r.fell && !r.finished && progress_m_ < distance_m && sim_->time_s() < limit_s) frame(r);
  r.progress_m = progress_m_;
  r.time_s = sim_->time_s();
  r.mean_speed_mps = r.time_s > 0 ? progress_m_ / r.time_s : 0;
  return r;
}

}  // namespace singletrack::test
