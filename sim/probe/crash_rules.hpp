// What happens when a bike meets something (seed 001 sec. 6.2.2) and when a turn slides out
// (sec. 2.4, 6.2.3): pure functions of the probe results, applied by the vehicle.
#pragma once

#include <optional>

namespace singletrack {

struct CrashRules {
  double step_height_m = 0;  // tip this much above the front contact: an obstacle
  bool drop_rule = true;     // tip this much below the front contact: over the bars
  double drop_height_m = 0;
  double glancing_angle_deg = 0;    // below: slowed and shifted away
  double bounce_max_speed_mps = 0;  // head-on below this speed: bounced back
};

enum class Encounter { none, slowdown, bounce, over_the_bars };

// rise_m: ground height at the wheel's tip minus at the front contact (negative for a drop).
// angle_deg: between the bike's heading and the obstacle's face (90 = head-on), when known.
// speed: towards the obstacle, m/s.
Encounter classify_encounter(const CrashRules& rules, double rise_m, double angle_deg,
                             double speed_mps);

struct SafeSpeeds {
  double v_min_mps = 0;  // below: slides down the banking (0 when tan(beta) <= mu)
  double v_max_mps = 0;  // above: slides out (infinite when mu tan(beta) >= 1)
};

// Seed 001 sec. 2.4.1: the safe speed range in a turn of radius r on a banking beta (rising
// towards the outside of the turn), friction mu:
//   v_min = sqrt(r g (tan b - mu) / (1 + mu tan b)),  v_max = sqrt(r g (tan b + mu) / (1 - mu tan
//   b))
// On flat ground v_max = sqrt(mu r g). r may be infinite (riding straight).
SafeSpeeds safe_speeds(double bank_rad, double radius_m, double mu, double g);

// Friction a lean needs over the friction available: |tan(phi - beta)| / mu, phi the lean from
// the vertical and beta the ground's tilt in the same sense (seed 001 sec. 2.4.1: the resultant
// of weight and centrifugal force lies along the bike). 1 exactly at v_min and v_max.
double lean_danger_from_lean(double lean_rad, double bank_rad, double mu);

// The same for the lean a turn asks for, tan(phi) = v^2 / (g r).
double lean_danger_from_bank(double speed_mps, double radius_m, double bank_rad, double mu,
                             double g);

}  // namespace singletrack
