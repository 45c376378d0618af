// A small API for controllers (a learned policy, a hand-written rider): reset(scenario) gives
// the first observation, step(action) applies the action for `action_repeat` fixed steps and
// gives the next. Reward-free: what a controller is for is its own business. Every episode runs
// in a freshly built Bullet world; episodes on one track share the loaded track and its probe
// scene, so a reset costs milliseconds, not the track's load. docs/CONTROLLERS.md has an
// example (tools/controller_example).
#pragma once

#include <string>
#include <vector>

#include "singletrack/simulation.hpp"

namespace singletrack {

struct Observation {
  double t_s = 0;
  long long step = 0;
  bool done = false;   // the scenario's duration reached
  BodyState body;      // position, velocity, heading, roll, pitch, contact, ground under it
  RiderEffort effort;  // fatigue and the effort that does not tire
  // The telemetry row's numeric columns (feature_names() says which), a fixed-length vector for
  // a learner; and the events raised since the previous observation ("fall_start", "lap", ...).
  std::vector<double> features;
  std::vector<std::string> events;
};

class ControllerEnv {
 public:
  explicit ControllerEnv(int action_repeat = 1);
  // With a track already loaded (load_track_for): its episodes do not load it again.
  ControllerEnv(int action_repeat, TrackCache cache);
  ~ControllerEnv();

  // Starts an episode of `scenario` (its [[input]] timeline and [autopilot] do not act: the
  // controller's actions do). Throws InputError for bad content.
  Observation reset(const Scenario& scenario);
  // Applies `action` (the same controls a scenario's inputs set) for action_repeat steps. After
  // done, reset() before stepping again (std::logic_error otherwise).
  Observation step(const Controls& action);

  // The episode's whole state (for search, branching rollouts, checkpoints), and going back to
  // it: restore() builds a fresh world of the saved episode's scenario, puts the state back and
  // returns the observation there; stepping on gives exactly what the saved episode would have.
  struct Snapshot {
    Scenario scenario;
    SimulationSnapshot simulation;
  };
  Snapshot save() const;
  Observation restore(const Snapshot& snapshot);

  const std::vector<std::string>& feature_names() const { return feature_names_; }
  const Simulation& simulation() const;
  int action_repeat() const { return action_repeat_; }

 private:
  Observation observe();
  void start(const Scenario& scenario);
  int action_repeat_;
  Scenario scenario_;
  TrackCache cache_;
  std::unique_ptr<Simulation> sim_;
  std::vector<std::string> feature_names_;
};

}  // namespace singletrack
