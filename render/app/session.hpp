// A run of play (init): the simulation (or the replay player), its recorder and ghost, the
// track's scene, the models, the controls mapper and the fixed-step accumulator's state.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/options.hpp"
#include "input/controls_mapping.hpp"
#include "play/run_recording.hpp"
#include "scene/bike_model.hpp"
#include "scene/rider_model.hpp"
#include "scene/track_scene.hpp"
#include "singletrack/replay.hpp"
#include "singletrack/simulation.hpp"
#include "ui/hud.hpp"

namespace singletrack::render {

// A run of play: the simulation, its drawing and the input state; or, watching a replay, the
// player that re-simulates it.
struct Session {
  std::unique_ptr<Simulation> own_sim;
  std::unique_ptr<ReplayPlayer> player;
  Simulation& sim() { return player ? player->simulation() : *own_sim; }
  ReplayRecorder recorder;  // every ridden run is recorded
  GhostRecorder ghost;      // the best lap's poses
  std::unique_ptr<TrackScene> scene;
  std::unique_ptr<RiderModel> rider;
  std::unique_ptr<BikeModel> bike;
  std::unique_ptr<ControlsMapper> mapper;
  BodyPose previous, current;
  std::vector<std::string> columns;
  double accumulator = 0;
  int gear = 0;  // the player's choice: 0 automatic, else 1..n (the vehicle caps it)
  bool scripted = false;
  bool first_ride = false;  // no settings file before this run: the hint shows until a key
  std::string vehicle;
};

// Builds the run the options ask for: a replay watched, a script, or the track ridden (with the
// autopilot in unattended --frames runs where the track has a line). Throws InputError.
Session start_session(const Options& o);

// Update: this frame's controls (with the player's gear) act from now on -- unless the run is
// scripted -- and physics steps at its fixed rate for the frame's time; the poses drawn are
// the last two steps'.
void advance(Session& s, Controls controls, double frame_s);

// The HUD's values for this frame: the telemetry by column name, laps, and the line to show
// (the replay's transport, the ghost's lap, or `message`).
HudValues session_hud(Session& s, const std::string& camera, bool paused, bool help,
                      const std::string& message);

// The tracks the menu offers: the generated three, then any folder on the content path.
std::vector<std::string> list_tracks();

// A ridden run goes to the replay folder when it ends (the last kReplaysKept kept). Returns a
// line for the player, or "" when there was nothing to keep.
std::string keep_run(Session& s);

}  // namespace singletrack::render
