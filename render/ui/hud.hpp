// The cyclometer-style HUD (seed 001 sec. 2.7, 3.3, 7.4.2): speed, power and available power,
// cadence, gear, fatigue F and lean danger L as letters coloured green to red with their values;
// on the motocross bike rpm and gear. Plus the help overlay (F1) and the pause banner. Drawn with
// Dear ImGui, scaled to the window's height so that 1280x720 and 1920x1080 read alike.
#pragma once

#include <map>
#include <string>
#include <vector>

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
  std::string camera;
  std::string message;  // e.g. "screenshot saved"
};

// The numeric telemetry columns of a row (Simulation::columns, Simulation::peek_row) by name.
void set_columns(HudValues& hud, const std::vector<std::string>& columns, const TelemetryRow& row);

// Inside an ImGui frame.
void draw_hud(const HudValues& hud, int width, int height);

// The keys of play, for the help overlay and the docs.
const char* const* key_help_lines();

}  // namespace singletrack::render
