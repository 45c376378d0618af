// The autopilot's tunables: content/autopilot.toml, a scenario's [autopilot] table over it.
#include "io/overrides.hpp"
#include "singletrack/autopilot.hpp"
#include "singletrack/content_paths.hpp"
#include "singletrack/content_tables.hpp"
#include "singletrack/error.hpp"
#include "singletrack/toml_reader.hpp"

namespace singletrack {

namespace {

AutopilotParams read_autopilot_params(const toml::table& doc, const std::string& file) {
  io::TableReader r(doc, file);
  AutopilotParams p;
  p.preview_s = r.number("preview_s", io::between(0.0, 5.0));
  p.settle_time_s = r.number("settle_time_s", io::between(0.05, 10.0));
  p.settle_min_m = r.number("settle_min_m", io::between(0.5, 100.0));
  p.damping = r.number("damping", io::between(0.1, 5.0));
  p.relocate_m = r.number("relocate_m", io::between(1.0, 1000.0));
  p.max_lean_deg = r.number("max_lean_deg", io::between(1.0, 60.0));
  p.grip_use = r.number("grip_use", {0.0, 1.0, true});
  p.lean_grip_use = r.number("lean_grip_use", {0.0, 1.0, true});
  p.bank_probe_m = r.number("bank_probe_m", io::between(0.05, 10.0));
  p.crest_chord_m = r.number("crest_chord_m", io::between(0.1, 20.0));
  p.min_speed_margin = r.number("min_speed_margin", io::between(1.0, 3.0));
  p.steer_min_speed_mps = r.number("steer_min_speed_mps", io::between(0.0, 50.0));
  p.brake_decel_g = r.number("brake_decel_g", {0.0, 2.0, true});
  p.speed_gain = r.number("speed_gain", io::positive());
  p.brake_gain = r.number("brake_gain", io::positive());
  p.brake_margin_mps = r.number("brake_margin_mps", io::between(0.0, 20.0));
  p.traction_peak_share = r.number("traction_peak_share", {0.0, 1.0, true});
  p.traction_release_s = r.number("traction_release_s", {0.0, 10.0, true});
  p.traction_recover_s = r.number("traction_recover_s", {0.0, 10.0, true});
  p.jump_lip_drop_m = r.number("jump_lip_drop_m", {0.0, 100.0, true});
  p.jump_landing_below_m = r.number("jump_landing_below_m", io::between(0.0, 100.0));
  p.jump_max_gap_m = r.number("jump_max_gap_m", io::between(0.0, 1000.0));
  p.jump_clearance_m = r.number("jump_clearance_m", io::between(0.0, 100.0));
  p.jump_speed_margin = r.number("jump_speed_margin", io::between(1.0, 3.0));
  p.jump_approach_m = r.number("jump_approach_m", io::between(0.0, 1000.0));
  p.jump_max_speed_mps = r.number("jump_max_speed_mps", io::between(0.0, 200.0));
  p.jump_approach_lean_deg = r.number("jump_approach_lean_deg", io::between(0.0, 60.0));
  p.jump_square_s = r.number("jump_square_s", io::between(0.0, 10.0));
  p.fatigue_budget = r.number("fatigue_budget", io::between(0.0, 1.0));
  p.fatigue_band = r.number("fatigue_band", {0.0, 1.0, true});
  p.lean_lookahead_s = r.number("lean_lookahead_s", io::between(0.0, 5.0));
  p.crouch_speed_mps = r.number("crouch_speed_mps", io::between(0.0, 200.0));
  p.crouch_band_mps = r.number("crouch_band_mps", {0.0, 50.0, true});
  p.air_pitch_band_deg = r.number("air_pitch_band_deg", {0.0, 90.0, true});
  p.landing_look_s = r.number("landing_look_s", io::between(0.0, 5.0));
  p.air_pitch_lead_s = r.number("air_pitch_lead_s", io::between(0.0, 5.0));
  p.air_spin_gain = r.number("air_spin_gain", {0.0, 100.0, true});
  p.air_wheel_spin_band = r.number("air_wheel_spin_band", io::between(0.0, 10.0));
  r.finish();
  return p;
}

}  // namespace

AutopilotParams load_autopilot_params(const toml::table& overrides, const std::string& file) {
  // The cruising speed is the scenario's own: the content file holds no default for it.
  io::TableReader scenario(overrides, file, "autopilot");
  const double speed_mps = scenario.number("speed_mps", io::between(0.5, 100.0));
  toml::table rest = overrides;
  rest.erase("speed_mps");

  const auto path = find_content("autopilot.toml");
  if (!path) throw InputError("autopilot.toml", "file", "not found on the content search path");
  toml::table doc = io::parse_toml_file(*path);
  io::apply_dotted_overrides(doc, rest, file, "autopilot");
  AutopilotParams p;
  try {
    p = read_autopilot_params(doc, path->string());
  } catch (const InputError& err) {
    // A bad value that came from the scenario is reported against the scenario.
    if (rest.contains(err.key())) throw InputError(file, "autopilot." + err.key(), err.reason());
    throw;
  }
  p.speed_mps = speed_mps;
  return p;
}

}  // namespace singletrack
