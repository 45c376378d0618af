#include "singletrack/simulation.hpp"

#include <btBulletDynamicsCommon.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>

#include "singletrack/angles.hpp"
#include "singletrack/content_tables.hpp"
#include "singletrack/error.hpp"
#include "singletrack/vehicle.hpp"
#include "singletrack/world.hpp"

namespace singletrack {

namespace {
// A body counts as airborne once it has had no ground contact for this long, s: a rolling
// contact can drop out for a step without anything having left the ground.
constexpr double kAirborneAfterS = 0.05;

double speed_of(const Vec3d& v) {
  return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
}
}  // namespace

std::shared_ptr<const Track> load_track_for(const Scenario& scenario, TrackCache& cache) {
  const std::string cache_key = scenario.track + "\n" + scenario.dir.string();
  if (!cache.track || cache.key != cache_key) {
    cache = {cache_key,
             std::make_shared<const Track>(
                 resolve_track(scenario.track, scenario.dir, scenario.file, "track")),
             nullptr};
  }
  return cache.track;
}

Simulation::Simulation(const Scenario& scenario, TrackCache* cache) : scenario_(scenario) {
  if (cache) {
    track_ = load_track_for(scenario_, *cache);
  } else {
    track_ = std::make_shared<const Track>(
        resolve_track(scenario_.track, scenario_.dir, scenario_.file, "track"));
  }
  environment_ = load_environment(&toml_of(scenario_.environment), scenario_.file);
  vehicle_ = std::make_unique<const VehicleDescription>(load_vehicle(
      scenario_.vehicle, scenario_.dir, scenario_.file, "vehicle", &toml_of(scenario_.params)));

  StartState start;
  start.x = scenario_.start_x.value_or(track_->start.x);
  start.y = scenario_.start_y.value_or(track_->start.y);
  start.heading_rad = scenario_.start_heading_deg ? *scenario_.start_heading_deg / kDegPerRad
                                                  : track_->start.heading_rad;
  start.speed_mps = scenario_.start_speed_mps;
  start.roll_rad = scenario_.start_roll_deg * kRadPerDeg;
  start.roll_rate_rad_s = scenario_.start_roll_rate_dps * kRadPerDeg;
  start.steer_rad = scenario_.start_steer_deg * kRadPerDeg;
  start.steer_rate_rad_s = scenario_.start_steer_rate_dps * kRadPerDeg;
  start.reset_to_checkpoint = scenario_.reset_to_checkpoint;
  if (!track_->heightmap.contains(start.x, start.y))
    throw InputError(scenario_.file, "start", "start point lies outside the track's terrain");

  WorldSettings settings;
  settings.gravity_mps2 = environment_.gravity_mps2;
  world_ = std::make_unique<World>(track_, settings, cache ? cache->probes : nullptr);
  if (cache && !cache->probes) cache->probes = world_->shared_probes();
  try {
    body_ = make_body(*vehicle_, *world_, environment_, start);
  } catch (const InputError& e) {
    // A bad value the scenario's [params] put there is the scenario's error, not the file's.
    const bool overridden = e.file() == vehicle_->file && scenario_.params.sets(e.key());
    if (overridden) throw InputError(scenario_.file, "params." + e.key(), e.reason());
    throw;
  }
  total_steps_ = std::max<long long>(1, std::llround(scenario_.duration_s * scenario_.step_hz));
  last_position_ = body_->state().position;
  laps_ = LapTimer(*track_);
  if (scenario_.autopilot) {
    if (track_->centerline.size() < 2)
      throw InputError(scenario_.file, "autopilot",
                       "track '" + track_->name + "' has no centerline to follow");
    autopilot_ = std::make_unique<Autopilot>(*track_, scenario_.autopilot_params,
                                             body_->tyre_grip(), environment_.gravity_mps2);
  }
}

const std::string& Simulation::vehicle_file() const {
  return vehicle_->file;
}

Simulation::~Simulation() {
  body_.reset();  // the body leaves the world before the world goes
  world_.reset();
}

void Simulation::record_event(const std::string& type, double event_time_s) {
  const BodyState s = body_->state();
  events_.push_back({time_s(), type, speed_of(s.velocity), s.position, event_time_s});
}

bool Simulation::state_is_finite() const {
  const BodyState s = body_->state();
  for (double v : {s.position.x, s.position.y, s.position.z, s.velocity.x, s.velocity.y,
                   s.velocity.z, s.heading_rad, s.roll_rad, s.pitch_rad})
    if (!std::isfinite(v)) return false;
  return true;
}

void Simulation::step() {
  // The NaN/Inf guard: a state gone bad (a solver blow-up, a corrupted body) is reported with
  // the step it was found at and the body is put back at the last checkpoint -- never carried
  // into the next step, the telemetry or a replay's hash.
  if (!state_is_finite()) {
    // Where and how fast mean nothing in a NaN state: the event carries the time only.
    events_.push_back(
        {time_s(), "invalid_state", 0.0, {}, std::numeric_limits<double>::quiet_NaN()});
    bad_states_.push_back(step_);
    body_->reset_to_checkpoint();
    for (const std::string& e : body_->take_events()) record_event(e);
    if (autopilot_) autopilot_->relocate();
    if (!state_is_finite())
      throw std::runtime_error("the body's state is not finite at step " + std::to_string(step_) +
                               " even after a reset");
  }
  // Inputs take effect from their time on (an entry at t applies at the first step at or after t).
  const double t = time_s();
  while (!live_ && next_input_ < scenario_.inputs.size() &&
         scenario_.inputs[next_input_].t <= t + 0.5 * dt()) {
    apply_input(scenario_.inputs[next_input_], controls_);
    ++next_input_;
  }
  if (autopilot_) {
    // Driven live (play, a replay) the autopilot still reads the line, for its telemetry
    // columns, but the controls given are the ones that act.
    Controls asked = autopilot_->control(body_->state(), body_->effort(), dt());
    if (!live_) {
      // A gear the scenario chose holds; otherwise the autopilot's (automatic shifting).
      if (controls_.gear != 0) asked.gear = controls_.gear;
      controls_ = asked;
    }
  }
  body_->before_step(controls_, dt());
  world_->step(dt());
  ++step_;
  body_->after_step(dt());

  for (const std::string& e : body_->take_events()) {
    record_event(e);
    if (e == "reset" && autopilot_) autopilot_->relocate();
  }
  const BodyState s = body_->state();
  const long long airborne_steps = std::llround(std::ceil(kAirborneAfterS * scenario_.step_hz));
  steps_without_contact_ = s.ground_contact ? 0 : steps_without_contact_ + 1;
  if (!airborne_) {
    airborne_ = !s.ground_contact;
  } else if (*airborne_ && s.ground_contact) {
    airborne_ = false;
    record_event("landing");
  } else if (!*airborne_ && steps_without_contact_ >= airborne_steps) {
    airborne_ = true;
    record_event("takeoff");
  }

  lap_events_.clear();
  laps_.update(time_s(), last_position_, s.position, lap_events_);
  for (const LapEvent& e : lap_events_) record_event(e.type, e.time_s);

  const double dx = s.position.x - last_position_.x, dy = s.position.y - last_position_.y,
               dz = s.position.z - last_position_.z;
  distance_m_ += std::sqrt(dx * dx + dy * dy + dz * dz);
  last_position_ = s.position;
  max_speed_mps_ = std::max(max_speed_mps_, speed_of(s.velocity));
}

void Simulation::set_live_controls(const Controls& controls) {
  // The same ranges a scenario's [[input]] has: a controller's NaN or a wild value is refused
  // here, naming the control, before it can reach the physics.
  const std::pair<const char*, double> values[] = {{"throttle", controls.throttle},
                                                   {"power_w", controls.power_w},
                                                   {"brake_front", controls.brake_front},
                                                   {"brake_rear", controls.brake_rear},
                                                   {"lean_deg", controls.lean_deg},
                                                   {"rider_lean", controls.rider_lean},
                                                   {"gear", controls.gear},
                                                   {"steer_torque_nm", controls.steer_torque_nm},
                                                   {"rider_side_m", controls.rider_side_m},
                                                   {"crouch", controls.crouch}};
  for (const auto& [name, v] : values)
    for (const ControlSpec& spec : control_specs())
      if (std::string_view(spec.name) == name && !(v >= spec.min && v <= spec.max))
        throw InputError("controls", name,
                         std::to_string(v) + " is not a number in " + std::to_string(spec.min) +
                             ".." + std::to_string(spec.max) + " (step " + std::to_string(step_) +
                             ")");
  live_ = true;
  controls_ = controls;
}

bool Simulation::set_tunable(const std::string& key, double value) {
  if (!body_->set_tunable(key, value)) return false;
  tunings_.push_back({step_, key, value});
  return true;
}

void Simulation::reset_to_checkpoint() {
  body_->reset_to_checkpoint();
  for (const std::string& e : body_->take_events()) record_event(e);
  if (autopilot_) autopilot_->relocate();
}

std::uint64_t Simulation::state_hash() const {
  StateHasher h;
  h.bytes(&step_, sizeof step_);
  world_->hash_dynamics(h);
  body_->hash_state(h);
  return h.value();
}

SimulationSnapshot Simulation::save() const {
  SimulationSnapshot s;
  s.scenario = scenario_.file;
  s.vehicle = vehicle_->name;
  s.step = step_;
  s.controls = controls_;
  s.next_input = next_input_;
  s.live = live_;
  s.events = events_;
  s.events_reported = events_reported_;
  s.bad_states = bad_states_;
  s.airborne = airborne_;
  s.steps_without_contact = steps_without_contact_;
  s.distance_m = distance_m_;
  s.max_speed_mps = max_speed_mps_;
  s.last_position = last_position_;
  s.laps = laps_.state();
  if (autopilot_) s.autopilot = autopilot_->state();
  s.tunings = tunings_;
  s.dynamics = std::make_shared<const DynamicsSnapshot>(world_->save_dynamics());
  s.body = body_->save_state();
  return s;
}

void Simulation::restore(const SimulationSnapshot& s) {
  if (s.scenario != scenario_.file || s.vehicle != vehicle_->name ||
      s.autopilot.has_value() != bool(autopilot_))
    throw std::invalid_argument("snapshot of '" + s.scenario + "' (" + s.vehicle +
                                ") does not fit a simulation of '" + scenario_.file + "' (" +
                                vehicle_->name + ")");
  if (!s.dynamics)
    throw std::invalid_argument("snapshot of '" + s.scenario + "' holds no world state");
  // The tuned parameters first: re-tuning resets state derived from them, which the saved state
  // then overwrites.
  tunings_.clear();
  for (const TuningChange& t : s.tunings)
    if (!set_tunable(t.key, t.value))
      throw std::invalid_argument("snapshot: tuning " + t.key + " = " + std::to_string(t.value) +
                                  " does not apply to this simulation's body");
  tunings_ = s.tunings;  // with the steps they were made at, not this restore's
  world_->restore_dynamics(*s.dynamics);
  body_->restore_state(s.body);
  step_ = s.step;
  controls_ = s.controls;
  next_input_ = s.next_input;
  live_ = s.live;
  events_ = s.events;
  events_reported_ = s.events_reported;
  bad_states_ = s.bad_states;
  airborne_ = s.airborne;
  steps_without_contact_ = s.steps_without_contact;
  distance_m_ = s.distance_m;
  max_speed_mps_ = s.max_speed_mps;
  last_position_ = s.last_position;
  laps_.restore(s.laps);
  if (autopilot_) autopilot_->restore(*s.autopilot);
}

std::vector<std::string> Simulation::columns() const {
  std::vector<std::string> numeric = {
      "t", "x", "y", "z", "vx", "vy", "vz", "speed_mps", "heading_deg", "roll_deg", "pitch_deg"};
  std::vector<std::string> text;
  body_->telemetry_columns(numeric, text);
  // Lap timing (0 until there is a value).
  numeric.insert(numeric.end(), {"laps", "lap_time_s", "last_lap_s", "best_lap_s", "split_s"});
  // The autopilot's plan against what the body does (0 without one).
  numeric.insert(numeric.end(), {"target_speed_mps", "line_offset_m"});
  numeric.insert(numeric.end(), text.begin(), text.end());
  numeric.push_back("event");
  return numeric;
}

TelemetryRow Simulation::row() {
  TelemetryRow r = peek_row();
  for (; events_reported_ < events_.size(); ++events_reported_) {
    if (!r.events.empty()) r.events += ';';
    r.events += events_[events_reported_].type;
  }
  return r;
}

TelemetryRow Simulation::peek_row() const {
  const BodyState s = body_->state();
  TelemetryRow r;
  r.values = {time_s(),
              s.position.x,
              s.position.y,
              s.position.z,
              s.velocity.x,
              s.velocity.y,
              s.velocity.z,
              speed_of(s.velocity),
              s.heading_rad * kDegPerRad,
              s.roll_rad * kDegPerRad,
              s.pitch_rad * kDegPerRad};
  body_->telemetry_values(r.values, r.texts);
  // 0 stands for "none yet" (no lap time is 0): NaN would make rows compare unequal.
  const LapState& lap = laps_.state();
  const auto or_zero = [](double v) { return std::isnan(v) ? 0.0 : v; };
  r.values.insert(r.values.end(),
                  {double(lap.laps), time_s() - lap.lap_start_s, or_zero(lap.last_lap_s),
                   or_zero(lap.best_lap_s), or_zero(lap.last_split_s)});
  r.values.insert(r.values.end(), {autopilot_ ? autopilot_->target_speed_mps() : 0.0,
                                   autopilot_ ? autopilot_->line_offset_m() : 0.0});
  return r;
}

RunSummary Simulation::summary() const {
  RunSummary out;
  out.scenario = scenario_.file;
  out.track = track_->name;
  out.vehicle = vehicle_->name;
  out.duration_s = time_s();
  out.steps = step_;
  out.final_state = body_->state();
  out.distance_m = distance_m_;
  out.max_speed_mps = max_speed_mps_;
  out.events = events_;
  out.lap_length_m = laps_.lap_length_m();
  out.lap_times_s = laps_.state().lap_times_s;
  out.best_lap_s = laps_.state().best_lap_s;
  body_->effective_params(out.params);
  out.params["g"] = environment_.gravity_mps2;
  out.params["air_density"] = environment_.air_density();
  out.params["air_pressure_pa"] = environment_.pressure_pa();
  out.params["altitude_m"] = environment_.altitude_m;
  out.params["temperature_c"] = environment_.temperature_c;
  out.params["step_hz"] = scenario_.step_hz;
  out.params["dt_s"] = dt();
  return out;
}

RunSummary run_scenario(const Scenario& scenario, TelemetrySink* sink, RunObserver* recorder) {
  const auto wall_start = std::chrono::steady_clock::now();
  Simulation sim(scenario);
  if (recorder) recorder->begin(sim);
  if (sink) {
    sink->begin(sim.columns());
    sink->row(sim.row());
  }
  long long next_row = 1;
  while (!sim.done()) {
    sim.step();
    if (recorder) recorder->after_step(sim);
    // Row k is due at the first step at or after k / output_hz (integer arithmetic, no drift).
    if (sim.step_index() * scenario.output_hz >= next_row * scenario.step_hz) {
      if (sink) sink->row(sim.row());
      while (sim.step_index() * scenario.output_hz >= next_row * scenario.step_hz) ++next_row;
    }
  }
  RunSummary summary = sim.summary();
  summary.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

std::string summary_json(const RunSummary& s) {
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["track"] = s.track;
  j["vehicle"] = s.vehicle;
  j["duration_s"] = s.duration_s;
  j["steps"] = s.steps;
  j["wall_s"] = s.wall_s;
  j["final"] = {{"x", s.final_state.position.x},
                {"y", s.final_state.position.y},
                {"z", s.final_state.position.z},
                {"speed_mps", speed_of(s.final_state.velocity)}};
  j["distance_m"] = s.distance_m;
  j["max_speed_mps"] = s.max_speed_mps;
  j["events"] = nlohmann::ordered_json::array();
  for (const Event& e : s.events) {
    nlohmann::ordered_json ev = {
        {"t", e.t},          {"type", e.type},    {"speed_mps", e.speed_mps},
        {"x", e.position.x}, {"y", e.position.y}, {"z", e.position.z}};
    if (!std::isnan(e.time_s)) ev["time_s"] = e.time_s;
    j["events"].push_back(ev);
  }
  j["lap_length_m"] = s.lap_length_m;
  j["laps_s"] = s.lap_times_s;
  if (!std::isnan(s.best_lap_s)) j["best_lap_s"] = s.best_lap_s;
  j["params"] = nlohmann::ordered_json::object();
  for (const auto& [k, v] : s.params) j["params"][k] = v;
  return j.dump(2) + "\n";
}

}  // namespace singletrack
