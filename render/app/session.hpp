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
  std::string vehicle;
};

// Builds the run the options ask for: a replay watched, a script, or the track ridden (with the
// autopilot in unattended --frames runs where the track has a line). Throws InputError.
Session start_session(const Options& o);

// The tracks the menu offers: the generated three, then any folder on the content path.
std::vector<std::string> list_tracks();

// A ridden run goes to the replay folder when it ends (the last kReplaysKept kept). Returns a
// line for the player, or "" when there was nothing to keep.
std::string keep_run(Session& s);

}  // namespace singletrack::render
