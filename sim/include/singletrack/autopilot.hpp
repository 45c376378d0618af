// The autopilot: a rider controller that follows a track's centerline. It asks for the lean of
// the curvature it wants, phi = atan(v^2 kappa / g) (seed 001 sec. 2.3): the path's own a little
// ahead plus corrections back onto the line; throttle and brakes keep a speed plan that the
// line's curvature, banking and surface friction allow (the safe speeds of seed 001 sec. 2.4.1),
// braking in time for what comes; a pedalling rider is paced so that fatigue stays in budget
// (sec. 2.7); gears shift automatically. Selected in a scenario by an [autopilot] table; its
// tunables and their defaults are content/autopilot.toml.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "singletrack/body.hpp"
#include "singletrack/track.hpp"

namespace singletrack {

struct AutopilotParams {
  double speed_mps = 0;  // cruising speed where the track allows it
  double preview_s = 0;  // the path's curvature is read this far ahead, s
  double settle_time_s = 0;
  double settle_min_m = 0;  // line keeping settles over max(settle_min_m, v settle_time_s)
  double damping = 0;       // zeta of line keeping
  double relocate_m = 0;    // farther than this from the line: find the place anew
  double max_lean_deg = 0;
  double grip_use = 0;       // share of the tyres' grip (their friction ellipse) the plan uses
  double lean_grip_use = 0;  // share of their side grip the lean may use
  double bank_probe_m = 0;
  double crest_chord_m = 0;  // the profile's crests are read this far each way along the line
  double min_speed_margin = 0;
  double steer_min_speed_mps = 0;
  double brake_decel_g = 0;
  double speed_gain = 0;
  double brake_gain = 0;
  double brake_margin_mps = 0;
  double traction_peak_share = 0;  // past this share of the rear's peak slip he rolls it off
  double traction_release_s = 0;   // ... his whole throttle in this long
  double traction_recover_s = 0;   // ... and back on in this long once it grips
  double jump_lip_drop_m = 0;      // the jump planning (content/autopilot.toml)
  double jump_landing_below_m = 0;
  double jump_max_gap_m = 0;
  double jump_clearance_m = 0;
  double jump_speed_margin = 0;
  double jump_approach_m = 0;
  double jump_max_speed_mps = 0;
  double jump_approach_lean_deg = 0;  // on the approach his lean stays this close to square
  double jump_square_s = 0;           // and for this long before the lip, square
  double fatigue_budget = 0;
  double fatigue_band = 0;
  double lean_lookahead_s = 0;    // the lean is held to what the ground this far ahead holds
  double crouch_speed_mps = 0;    // from this speed up he rides crouched (the racing position) ...
  double crouch_band_mps = 0;     // ... getting down over this much speed below it
  double air_pitch_band_deg = 0;  // in the air: the pitch error his full weight shift answers
  double landing_look_s = 0;      // ... against the ground this far ahead
  double air_pitch_lead_s = 0;    // ... and the pitch it will have this much later at its rate
  double air_spin_gain = 0;  // in the air: throttle off neutral per unit of the rear's overspin
  double air_wheel_spin_band = 0;  // ... and the rim's speed, of the ground's, his pitch control
                                   // through the rear wheel may take it from the ground's
};
// content/autopilot.toml with a scenario's [autopilot] table over it: load_autopilot_params
// (singletrack/content_tables.hpp, inside the library).

// The line the autopilot rides, with what it needs along it: the track's centerline, the
// curvature, the ground's cross slope and grip, and the speed plan the vehicle's tyres allow
// there. Constant once built.
class RidingLine {
 public:
  RidingLine(const Track& track, const AutopilotParams& params, const TyreGrip& tyres,
             double gravity_mps2);

  struct Point {
    Vec3d at;                    // m
    double s_m = 0;              // distance along the line from its first point
    double heading_rad = 0;      // direction of travel, counter-clockwise from +x
    double curvature = 0;        // 1/m, + = turning left
    double crest_curvature = 0;  // 1/m: the profile's, + = bending down (a crest), - = a dip
    double ground_roll_rad = 0;  // the ground's cross slope as a roll (+ = its normal leans right)
    double mu = 0;               // the least friction across the riding width
    // The speed at which the turn here takes the share grip_use of the tyres' side grip
    // (infinite on a straight, or where the bank holds the turn at any speed).
    double grip_speed_mps = 0;
    double planned_speed_mps = 0;
    double jump_speed_mps = 0;   // at a jump's lip: the speed it needs (0 elsewhere)
    bool jump_approach = false;  // on the way to a lip: its floor holds here
    bool jump_flight = false;    // over a planned jump's gap, lip to landing (and its clearance)
  };
  const std::vector<Point>& points() const { return points_; }
  bool closed() const { return closed_; }
  double length_m() const { return length_m_; }
  // Index of the point `steps` on from i (wrapping on a loop, stopping at the end otherwise).
  std::size_t next(std::size_t i, std::size_t steps = 1) const;
  std::size_t previous(std::size_t i) const;
  // The point at distance `ahead_m` along the line from point i (the nearest point at or
  // beyond it).
  std::size_t ahead(std::size_t i, double ahead_m) const;

 private:
  // The speed each jump's lip needs, and the floor it sets over the approach.
  void plan_jumps(const AutopilotParams& params, double gravity_mps2);
  // Each point's own limits, then the braking to them within the friction ellipse.
  void plan_speeds(const AutopilotParams& params, const TyreGrip& tyres, double gravity_mps2);
  std::vector<Point> points_;
  bool closed_ = false;
  double length_m_ = 0;
};

// What the autopilot carries from step to step.
struct AutopilotState {
  std::size_t index = 0;  // the line point it was nearest
  bool located = false;   // false: search the whole line anew
  double target_speed_mps = 0;
  double line_offset_m = 0;
  double throttle_cap = 1;     // what the rear's grip leaves of the throttle (the traction feel)
  double front_brake_cap = 1;  // what the front's grip leaves of its brake (the brake feel)
  double rear_brake_cap = 1;   // what the rear's grip leaves of its braking, engine's and brake's
};

class Autopilot {
 public:
  // tyres: the vehicle's (Body::tyre_grip), which the speed plan and the lean limit read.
  Autopilot(const Track& track, AutopilotParams params, const TyreGrip& tyres, double gravity_mps2);
  // The controls for this instant from the body's state and the rider's effort; dt_s is the
  // time since the last call (the step: what the rider's feel of the rear's grip integrates).
  Controls control(const BodyState& state, const RiderEffort& effort, double dt_s);
  // After the body was put somewhere else (a reset): find the place on the line anew.
  void relocate() { state_.located = false; }
  double target_speed_mps() const { return state_.target_speed_mps; }
  double line_offset_m() const { return state_.line_offset_m; }  // + = left of the line
  const AutopilotState& state() const { return state_; }
  void restore(const AutopilotState& state) { state_ = state; }
  const RidingLine& line() const { return line_; }

 private:
  std::size_t locate(const Vec3d& p);       // the nearest line point, searched forwards
  double line_slope(std::size_t at) const;  // the ground's pitch along the line there, rad
  RidingLine line_;
  AutopilotParams p_;
  TyreGrip tyres_;
  double g_;
  AutopilotState state_;
};

}  // namespace singletrack
