// A simulated newcomer: a headless rider who plays through the player's real input path -- the
// keyboard bindings and ramps of content/input.toml (ControlsMapper::from_keys) or the gamepad
// stick and triggers (from_gamepad), at the player's frame rate, the vehicle's default assist --
// with a human's limits: he sees the bike as it was a reaction time ago, presses and releases
// digital keys (a keyboard gives no analogue values), and looks 1-2 s ahead along the track's
// centerline. He knows what the first-ride hint tells him: holding a lean key leans the bike and
// leaning turns it.
#pragma once

#include <cstdlib>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "input/controls_mapping.hpp"
#include "singletrack/autopilot.hpp"
#include "singletrack/simulation.hpp"
#include "tasks/centerline_progress.hpp"

namespace singletrack::test {

enum class Device { keyboard, gamepad };

struct NewcomerParams {
  double reaction_s = 0.25;         // what he sees is this old
  double lookahead_s = 2.0;         // he aims at the line this far ahead (1-2 s)
  double min_lookahead_m = 4;       // ... at least this far
  double hand_lag_s = 0.3;          // his hands follow his wish with this lag (first order)
  double cruise_mps = 6;            // the speed he wants where the line is straight (22 km/h)
  double comfort_lean_deg = 20;     // he slows for a corner that would need more lean than this
  double grip_share = 0.6;          // ... or more than this share of the grip he feels (tan / mu)
  double min_key_s = 0.1;           // keyboard: a finger stays on or off a key at least this long
  double lean_band_deg = 2;         // keyboard: he holds a lean key while what his keys asked for
                                    // is short of his wish by more than this, the other past it
  double pedal_gain_per_mps = 0.5;  // the throttle he wants per m/s short of his wish, and the
                                    // brake per m/s past it and brake_over_mps (0..1 each)
  double brake_over_mps = 1.5;      // he brakes only this far over his wish
  // He feels the rear wheel spin (the revs flare, the rear steps out; BodyState's
  // drive_grip_used past this, as he saw it a reaction time ago) and eases the throttle he
  // allows himself, all of it over ease_off_s, back over roll_on_s once it grips.
  double spin_felt_share = 1.0;
  double ease_off_s = 0.3;
  double roll_on_s = 1.0;
  double pedal_band = 0.1;    // keyboard: he holds the throttle (brake) key while what it has
                              // asked for is short of what he wants by this, and lets go past it
  double frame_s = 1.0 / 60;  // the player's frame: input sampled once a frame
};

// What his ride came to.
struct NewcomerRide {
  bool fell = false;      // a fall_start, or a crash that threw him off
  bool finished = false;  // an open line's finish passed
  double progress_m = 0;  // along the centerline, from the start
  double time_s = 0;
  double max_offset_m = 0;  // the farthest he got from the centerline
  double mean_speed_mps = 0;
  std::vector<std::string> events;
  int key_changes = 0;  // keyboard: presses and releases of the riding keys
};

class Newcomer {
 public:
  // The track and vehicle as the player starts them (its scenario: 240 Hz, the vehicle's
  // assist, the track's start pose at rest).
  Newcomer(const std::string& track, const std::string& vehicle, Device device,
           NewcomerParams params = {},
           render::InputSettings settings = render::InputSettings::standard());
  ~Newcomer();

  // Rides until `distance_m` along the line (a lap: the line's length), an open line's finish,
  // a fall, or `limit_s`.
  NewcomerRide ride(double distance_m, double limit_s);

  const Simulation& simulation() const { return *sim_; }
  double line_length_m() const { return line_->length_m(); }

 private:
  struct Seen {
    double t_s;
    BodyState body;
    double speed_mps;
  };
  void frame(NewcomerRide& ride);
  double wished_lean_deg(const Seen& s);
  double wished_speed_mps(const Seen& s);
  std::size_t line_point(double s_m) const;  // the riding line's point at or past s_m
  bool on_jump_approach(double s_m) const;   // on a jump's approach or over its gap

  bool trace_ = std::getenv("NEWCOMER_TRACE") != nullptr;  // a line each 0.25 s on stderr
  Device device_;
  NewcomerParams p_;
  render::ControlsMapper mapper_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<CenterlineProgress> line_, view_line_;
  std::unique_ptr<RidingLine>
      bends_;                   // the centerline's curvature and jumps (the autopilot's line)
  double jump_square_deg_ = 0;  // his lean's band on a jump's approach, deg
  std::deque<Seen> seen_;
  render::KeyState keys_;
  double key_since_[4] = {-1, -1, -1, -1};  // when each riding key last changed
  double s_start_m_ = 0, s_last_m_ = 0, progress_m_ = 0;
  double max_lean_deg_ = 0;
  double hand_lean_deg_ = 0;  // the lean his hands are at
  double throttle_cap_ = 1;   // the throttle he allows himself while the rear spins
  std::size_t events_seen_ = 0;
};

}  // namespace singletrack::test
