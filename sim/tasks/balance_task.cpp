// Singletrack/Balance-v0 (content/tasks/balance.toml, docs/PYTHON.md).
#include "tasks/balance_task.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "singletrack/angles.hpp"
#include "singletrack/error.hpp"
#include "singletrack/toml_reader.hpp"
#include "tasks/task_snapshot.hpp"
#include "tasks/task_support.hpp"

namespace singletrack {

BalanceTask::BalanceTask(TaskFile file) : file_(std::move(file)) {
  read_task_params(file_.from_options, [this] { read_params(); });
  scenario_ = task_scenario(file_, params_.time_limit_s);
  TrackCache cache;
  load_track_for(scenario_, cache);
  env_ = std::make_unique<ControllerEnv>(params_.action_repeat, std::move(cache));
  // One episode now: a vehicle the task cannot ride is an error when the task is made.
  last_ = env_->reset(scenario_);
  bind_features();
  make_spaces();
}

BalanceTask::~BalanceTask() = default;

const std::string& BalanceTask::id() const {
  static const std::string id = "Singletrack/Balance-v0";
  return id;
}

void BalanceTask::read_params() {
  io::TableReader root(file_.doc, file_.file);
  const auto episode = root.required_table("episode");
  params_.time_limit_s = episode.number("time_limit_s", io::positive());
  params_.action_repeat = int(episode.integer("action_repeat", 1, 1000));
  params_.speed_mps = episode.number("speed_mps", io::between(0.5, 30));
  params_.speed_hold_per_mps = episode.number("speed_hold_per_mps", io::positive());
  params_.max_lean_rad = episode.number("max_lean_deg", io::between(1, 80)) * kRadPerDeg;
  params_.goal_distance_m = episode.number("goal_distance_m", io::between(1, 1e5));
  params_.goal_radius_m = episode.number("goal_radius_m", io::positive());
  episode.finish();
  const auto action = root.required_table("action");
  params_.max_steer_torque_nm = action.number("max_steer_torque_nm", io::between(0.01, 500));
  params_.max_rider_side_m = action.number("max_rider_side_m", io::between(0, 0.5));
  params_.rider_side_noise_m = action.number("rider_side_noise_m", io::between(0, 0.5));
  action.finish();
  const auto start = root.required_table("start");
  const auto degrees = [](std::pair<double, double> r) {
    return std::pair{r.first * kRadPerDeg, r.second * kRadPerDeg};
  };
  params_.goal_bearing_rad = degrees(read_range(start, "goal_bearing_deg", io::between(-180, 180)));
  params_.roll_rad = degrees(read_range(start, "roll_deg", io::between(-30, 30)));
  params_.roll_rate_rad_s = degrees(read_range(start, "roll_rate_dps", io::between(-200, 200)));
  params_.steer_rad = degrees(read_range(start, "steer_deg", io::between(-30, 30)));
  start.finish();
  const auto reward = root.required_table("reward");
  params_.fall = reward.number("fall");
  params_.goal = reward.number("goal");
  params_.closer_per_m = reward.number("closer_per_m");
  reward.finish();
  root.finish();
}

void BalanceTask::make_spaces() {
  // Randløv and Alstrøm's two actions: the torque on the bars and the rider's sideways shift.
  add_control(action_space_, "steer_torque_nm",
              {-params_.max_steer_torque_nm, params_.max_steer_torque_nm});
  add_control(action_space_, "rider_side_m", {-params_.max_rider_side_m, params_.max_rider_side_m});
  // Their state (the bars' angle and rate, the lean, its rate and acceleration) and the goal.
  Box& o = observation_space_;
  add_to_box(o, "steer_rad", -kHalfTurn, kHalfTurn);
  add_to_box(o, "steer_rate_rad_s", -kUnbounded, kUnbounded);
  add_to_box(o, "roll_rad", -kHalfTurn, kHalfTurn);
  add_to_box(o, "roll_rate_rad_s", -kUnbounded, kUnbounded);
  add_to_box(o, "roll_accel_rad_s2", -kUnbounded, kUnbounded);
  add_to_box(o, "speed_mps", 0, kUnbounded);
  add_to_box(o, "goal_bearing_rad", -kHalfTurn, kHalfTurn);
  add_to_box(o, "goal_distance_m", 0, kUnbounded);
}

void BalanceTask::bind_features() {
  const auto find = [&](const std::string& name) {
    return feature_index(env_->feature_names(), name, file_.file, "Balance-v0");
  };
  feature_.speed = find("speed_mps");
  feature_.steer = find("steer_deg");
  feature_.steer_rate = find("steer_rate_dps");
}

std::vector<double> BalanceTask::reset(std::optional<std::uint64_t> seed) {
  seed_episode(rng_, seeded_, seed);
  // The track's start, rolling at the task's speed with a kick of lean, lean rate and bars
  // drawn from the file's ranges; the goal at its distance, a bearing off the start's heading.
  Scenario episode = scenario_;
  const double roll = draw_uniform(rng_, params_.roll_rad);
  const double roll_rate = draw_uniform(rng_, params_.roll_rate_rad_s);
  episode.start_roll_deg = roll * kDegPerRad;
  episode.start_roll_rate_dps = roll_rate * kDegPerRad;
  episode.start_steer_deg = draw_uniform(rng_, params_.steer_rad) * kDegPerRad;
  episode.start_speed_mps = params_.speed_mps;
  const double bearing = draw_uniform(rng_, params_.goal_bearing_rad);
  last_ = env_->reset(episode);
  const double towards = last_.body.heading_rad + bearing;
  goal_ = {last_.body.position.x + params_.goal_distance_m * std::cos(towards),
           last_.body.position.y + params_.goal_distance_m * std::sin(towards), 0};
  last_roll_rad_ = last_.body.roll_rad;
  last_roll_rate_ = roll_rate;  // the kick: exact at the start
  last_roll_accel_ = 0;
  ended_ = false;
  std::vector<double> obs = observe(last_);
  start_distance_m_ = last_distance_m_ = obs.back();
  return obs;
}

std::vector<double> BalanceTask::observe(const Observation& o) {
  const auto& f = o.features;
  const double dx = goal_.x - o.body.position.x, dy = goal_.y - o.body.position.y;
  return {f[feature_.steer] * kRadPerDeg,
          f[feature_.steer_rate] * kRadPerDeg,
          o.body.roll_rad,
          last_roll_rate_,
          last_roll_accel_,
          f[feature_.speed],
          wrap_angle(std::atan2(dy, dx) - o.body.heading_rad),
          std::hypot(dx, dy)};
}

// The rider's legs hold the task's speed (the bicycle of Randløv and Alstrøm rolls at a
// constant speed): throttle in proportion to the shortfall, no brakes, gears automatic.
Controls BalanceTask::legs(const Observation& o) const {
  Controls c;
  c.throttle = std::clamp(
      params_.speed_hold_per_mps * (params_.speed_mps - o.features[feature_.speed]), 0.0, 1.0);
  return c;
}

TaskStep BalanceTask::step(const std::vector<double>& action) {
  if (!seeded_) throw std::logic_error("Balance-v0: reset() before step()");
  if (ended_) throw std::logic_error("Balance-v0: the episode has ended; reset()");
  if (action.size() != action_space_.size())
    throw std::invalid_argument("Balance-v0: an action has " +
                                std::to_string(action_space_.size()) + " components, not " +
                                std::to_string(action.size()));
  Controls controls = legs(last_);
  for (std::size_t i = 0; i < action.size(); ++i)
    if (std::isnan(action[i]))
      throw std::invalid_argument("Balance-v0: action component " + action_space_.names[i] +
                                  " is NaN");
  controls.steer_torque_nm = std::clamp(action[0], action_space_.low[0], action_space_.high[0]);
  // The shift as Randløv and Alstrøm's: the chosen one plus uniform noise (a rider does not
  // place his weight exactly), within the control's range.
  const double noise =
      draw_uniform(rng_, {-params_.rider_side_noise_m, params_.rider_side_noise_m});
  const auto [side_min, side_max] = control_range("rider_side_m");
  controls.rider_side_m =
      std::clamp(std::clamp(action[1], action_space_.low[1], action_space_.high[1]) + noise,
                 side_min, side_max);
  last_ = env_->step(controls);
  const double dt = params_.action_repeat / double(scenario_.step_hz);
  const double roll_rate = wrap_angle(last_.body.roll_rad - last_roll_rad_) / dt;
  last_roll_accel_ = (roll_rate - last_roll_rate_) / dt;
  last_roll_rate_ = roll_rate;
  last_roll_rad_ = last_.body.roll_rad;

  TaskStep out;
  out.observation = observe(last_);
  const double distance = out.observation.back();
  out.reward = params_.closer_per_m * (last_distance_m_ - distance);
  last_distance_m_ = distance;
  out.events = last_.events;
  const bool fell =
      std::abs(last_.body.roll_rad) > params_.max_lean_rad ||
      std::find(last_.events.begin(), last_.events.end(), "fall_start") != last_.events.end();
  if (fell) {
    out.reward += params_.fall;
    out.events.push_back("fallen");
    out.terminated = true;
  } else if (distance <= params_.goal_radius_m) {
    out.reward += params_.goal;
    out.events.push_back("goal");
    out.terminated = true;
  }
  out.truncated = !out.terminated && last_.done;
  out.t_s = last_.t_s;
  out.progress_m = start_distance_m_ - distance;
  out.figures = {{"goal_distance_m", distance}, {"roll_deg", last_.body.roll_rad * kDegPerRad}};
  ended_ = out.terminated || out.truncated;
  return out;
}

// The Balance task's own part of a snapshot.
struct BalanceTask::Counters {
  Vec3d goal;
  double start_distance_m = 0, last_distance_m = 0;
  double last_roll_rad = 0, last_roll_rate = 0, last_roll_accel = 0;
  Observation last;
};

std::shared_ptr<const TaskSnapshot> BalanceTask::save() const {
  auto snapshot = std::make_shared<TaskSnapshot>();
  snapshot->task_id = id();
  snapshot->episode = env_->save();
  snapshot->rng = rng_;
  snapshot->ended = ended_;
  snapshot->counters = Counters{goal_,          start_distance_m_, last_distance_m_,
                                last_roll_rad_, last_roll_rate_,   last_roll_accel_,
                                last_};
  return snapshot;
}

std::vector<double> BalanceTask::restore(const TaskSnapshot& snapshot) {
  const Counters* c = std::any_cast<Counters>(&snapshot.counters);
  if (snapshot.task_id != id() || !c)
    throw std::invalid_argument("Balance-v0: a snapshot of " + snapshot.task_id);
  env_->restore(snapshot.episode);
  goal_ = c->goal;
  start_distance_m_ = c->start_distance_m;
  last_distance_m_ = c->last_distance_m;
  last_roll_rad_ = c->last_roll_rad;
  last_roll_rate_ = c->last_roll_rate;
  last_roll_accel_ = c->last_roll_accel;
  last_ = c->last;
  ended_ = snapshot.ended;
  rng_ = snapshot.rng;
  seeded_ = true;
  return observe(last_);
}

}  // namespace singletrack
