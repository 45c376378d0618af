// The cyclometer-style HUD (seed 001 sec. 2.7, 3.3, 7.4.2): speed, the power delivered and what
// the rider (or engine) could deliver at this cadence (rpm), gear, fatigue F and lean danger L as
// letters coloured green to red with their values, the assist's level when it is on. Plus the
// help overlay (F1) and the pause banner. What it shows is worked out first (hud_readout, no
// window needed), then drawn with Dear ImGui, scaled to the window's height so that 1280x720
// and 1920x1080 read alike.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "singletrack/body.hpp"
#include "singletrack/telemetry.hpp"

namespace singletrack::render {

struct HudValues {
  std::map<std::string, double> v;  // telemetry columns by name
  std::string vehicle;
  double time_s = 0;
  bool laps = false;         // the track times laps (it has checkpoints)
  bool finish_line = false;  // an open track: its last gate is the finish
  double lap_s = 0, last_lap_s = 0, best_lap_s = 0, split_s = 0;  // 0: none yet
  int laps_done = 0;
  bool finished = false;
  bool paused = false;
  bool help = false;
  std::vector<std::string> help_lines;  // the keys overlay: the bindings in force
  // The first ride's hint (no settings file yet), until any key is pressed.
  std::vector<std::string> first_ride_hint;
  std::string camera;
  std::string message;  // e.g. "screenshot saved"
  // From the vehicle, not the telemetry: the pedalling rider's best cadence (0: an engine), and
  // the stabiliser's assist levels 0 (off) .. 1.
  double cadence_peak_rpm = 0;
  double assist_roll = 0, assist_pitch = 0;
};

// What the cyclometer shows, every figure with its unit.
struct HudReadout {
  std::string speed;  // "23.4 km/h"
  // The power delivered: the rider's legs ("rider 210 W") or the engine's ("engine 12.3 kW"); a
  // closed throttle's engine braking is braking, not negative power ("engine braking 3.4 kW").
  std::string power;
  bool engine_braking = false;
  double power_share = 0;  // delivered / available now, 0..1 (the gauge's bar; 0 when braking)
  // What could be delivered at this cadence (rpm), and at best: "can give 400 W at 0 rpm,
  // 800 W at 90 rpm" (the rider's Pm(F) at his best cadence), "full throttle 40.9 kW at 7200 rpm".
  std::string available;
  std::string drive;  // "62 rpm cadence  gear 3" / "7200 rpm  gear 2"
  bool pedalling = false;
  std::string fatigue;  // "12 %" (a pedalling rider's F)
  double fatigue_level = 0;
  std::string lean_danger;  // "35 %" (L: 100 % is the grip's limit)
  double lean_danger_level = 0;
  std::string assist;               // "assist: roll 30 %  pitch 100 %"; empty when both are off
  std::vector<std::string> timing;  // the lap clock's lines
};

HudReadout hud_readout(const HudValues& hud);

// The numeric telemetry columns of a row (Simulation::columns, Simulation::peek_row) by name.
void set_columns(HudValues& hud, const std::vector<std::string>& columns, const TelemetryRow& row);

// The vehicle's figures the HUD needs beside the telemetry: the best cadence, the assist levels
// in force (the tuning panel changes them live).
void set_vehicle(HudValues& hud, const Body& body);

// Inside an ImGui frame.
void draw_hud(const HudValues& hud, int width, int height);

}  // namespace singletrack::render
