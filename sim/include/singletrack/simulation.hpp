// One run of a scenario, stepped at its fixed rate: the track, the Bullet world, the body and
// the input timeline. run_scenario() steps it to the end and writes telemetry; a controller or
// the play app can step it itself.
#pragma once

#include <any>
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "singletrack/autopilot.hpp"
#include "singletrack/body.hpp"
#include "singletrack/environment.hpp"
#include "singletrack/lap_timer.hpp"
#include "singletrack/scenario.hpp"
#include "singletrack/telemetry.hpp"
#include "singletrack/track.hpp"

namespace singletrack {

// The Bullet world and the vehicle file stay inside the library (singletrack/world.hpp,
// singletrack/vehicle.hpp): the public headers need neither Bullet nor a TOML library.
class World;
class ProbeScene;
struct VehicleDescription;
struct DynamicsSnapshot;

struct RunSummary {
  std::string scenario;
  std::string track;
  std::string vehicle;
  double duration_s = 0.0;
  long long steps = 0;
  double wall_s = 0.0;
  BodyState final_state;
  double distance_m = 0.0;
  double max_speed_mps = 0.0;
  std::vector<Event> events;
  ParamList params;
  double lap_length_m = 0;          // the centerline's length (0: the track has none)
  std::vector<double> lap_times_s;  // completed laps
  double best_lap_s = std::numeric_limits<double>::quiet_NaN();
};

// What runs on one track can share: the loaded track and its Embree probe scene (constant in
// what they answer; the probe scene is most of a world's build time). Filled by the first
// Simulation given it, reused by the next ones on the same track; not for use by two threads.
struct TrackCache {
  std::string key;  // the scenario's track value and folder it resolved from
  std::shared_ptr<const Track> track;
  std::shared_ptr<ProbeScene> probes;
};

// The scenario's track from the cache, or loaded into it (and its probe scene forgotten) when
// the cache holds another. Throws InputError for bad content.
std::shared_ptr<const Track> load_track_for(const Scenario& scenario, TrackCache& cache);

// A live-tuning change (play's T panel): from this step on the parameter has this value.
struct TuningChange {
  long long step = 0;  // applied before this step
  std::string key;     // the vehicle file's dotted key (Body::tunables)
  double value = 0;
};

// A simulation's whole state after a step (Simulation::save): the Bullet world's bodies and
// contacts, the body's own state, the input timeline's place, events, laps and autopilot.
// Restored into a fresh Simulation of the same scenario, stepping on gives the telemetry of the
// uninterrupted run bit for bit.
struct SimulationSnapshot {
  std::string scenario;  // the scenario file it was saved from (restore checks it)
  std::string vehicle;
  long long step = 0;
  Controls controls;
  std::size_t next_input = 0;
  bool live = false;
  std::vector<Event> events;
  std::size_t events_reported = 0;
  std::vector<long long> bad_states;
  std::optional<bool> airborne;
  long long steps_without_contact = 0;
  double distance_m = 0, max_speed_mps = 0;
  Vec3d last_position;
  LapState laps;
  std::optional<AutopilotState> autopilot;
  std::vector<TuningChange> tunings;  // the parameters tuned so far, re-applied on restore
  std::shared_ptr<const DynamicsSnapshot> dynamics;  // the Bullet world's bodies and contacts
  std::any body;                                     // Body::save_state
};

class Simulation {
 public:
  // Builds the track, world and body. Throws InputError for bad content. With a cache, a track
  // it holds is not loaded again (each Simulation still has its own freshly built Bullet world).
  explicit Simulation(const Scenario& scenario, TrackCache* cache = nullptr);
  ~Simulation();

  double time_s() const { return double(step_) / scenario_.step_hz; }
  long long step_index() const { return step_; }
  long long total_steps() const { return total_steps_; }
  bool done() const { return step_ >= total_steps_; }
  double dt() const { return 1.0 / scenario_.step_hz; }

  // One fixed step: inputs at t, the body's forces, Bullet, events.
  void step();
  // Live driving (play): from now on the controls are these, set before each step, and the
  // scenario's input timeline no longer applies.
  void set_live_controls(const Controls& controls);
  // Play's R: back to the last checkpoint passed (or the start).
  void reset_to_checkpoint();
  // Play's tuning panel: sets a tunable parameter of the body from the next step on, and keeps
  // the change (a recorded replay re-applies it). False, and nothing changed, for a key the
  // body does not tune or a value outside its range.
  bool set_tunable(const std::string& key, double value);
  const std::vector<TuningChange>& tunings() const { return tunings_; }
  Body& mutable_body() { return *body_; }
  const std::string& vehicle_file() const;

  const Scenario& scenario() const { return scenario_; }
  const Track& track() const { return *track_; }
  const Environment& environment() const { return environment_; }
  const Body& body() const { return *body_; }
  World& world() { return *world_; }
  std::shared_ptr<const Track> shared_track() const { return track_; }
  const Controls& controls() const { return controls_; }
  const std::vector<Event>& events() const { return events_; }
  const LapTimer& laps() const { return laps_; }
  // Steps at whose start the guard found a non-finite state (and reset the body).
  const std::vector<long long>& invalid_state_steps() const { return bad_states_; }

  // A hash of the full state: the step, every rigid body's pose and velocities, and the body's
  // own state field by field (VehicleState for a bike). Equal states, equal hashes; replays
  // compare it each simulated second.
  std::uint64_t state_hash() const;

  // The whole state now, and putting a saved one back into this simulation (built from the
  // same scenario: std::invalid_argument otherwise).
  SimulationSnapshot save() const;
  void restore(const SimulationSnapshot& snapshot);

  std::vector<std::string> columns() const;
  TelemetryRow row();  // the current state; takes the events since the previous row
  // The current state's values and texts as row() gives them, the events left for row().
  TelemetryRow peek_row() const;
  RunSummary summary() const;

 private:
  bool state_is_finite() const;
  void record_event(const std::string& type,
                    double time_s = std::numeric_limits<double>::quiet_NaN());

  Scenario scenario_;
  std::shared_ptr<const Track> track_;
  Environment environment_;
  std::unique_ptr<const VehicleDescription> vehicle_;
  std::unique_ptr<World> world_;
  std::unique_ptr<Body> body_;
  LapTimer laps_;
  std::unique_ptr<Autopilot> autopilot_;
  std::vector<LapEvent> lap_events_;  // reused each step
  Controls controls_;
  std::size_t next_input_ = 0;
  bool live_ = false;
  long long step_ = 0;
  long long total_steps_ = 0;
  std::vector<Event> events_;
  std::size_t events_reported_ = 0;
  std::vector<long long> bad_states_;
  std::vector<TuningChange> tunings_;
  // Contact state for takeoff/landing events (debounced).
  std::optional<bool> airborne_;
  long long steps_without_contact_ = 0;
  double distance_m_ = 0.0;
  double max_speed_mps_ = 0.0;
  Vec3d last_position_;
};

// What follows a run step by step (the replay recorder is one): told once the simulation is
// built, after every step, and after a reset to the checkpoint it was asked for.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void begin(const Simulation& sim) = 0;
  virtual void after_step(const Simulation& sim) = 0;
  virtual void after_reset(const Simulation& sim) = 0;
};

// Runs a scenario to its end, writing rows at output_hz (the first at t = 0) into `sink` and
// telling `observer` (a replay recorder, say) of each step.
RunSummary run_scenario(const Scenario& scenario, TelemetrySink* sink,
                        RunObserver* observer = nullptr);

// The summary as JSON text.
std::string summary_json(const RunSummary& summary);

}  // namespace singletrack
