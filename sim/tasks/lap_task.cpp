// Singletrack/Lap-v0: ride a track's centerline (content/tasks/lap.toml, docs/PYTHON.md).
#include "tasks/lap_task.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "singletrack/angles.hpp"
#include "singletrack/error.hpp"
#include "singletrack/number_format.hpp"
#include "singletrack/toml_reader.hpp"
#include "tasks/task_snapshot.hpp"
#include "tasks/task_support.hpp"

namespace singletrack {

LapTask::LapTask(TaskFile file) : file_(std::move(file)) {
  read_task_params(file_.from_options, [this] { read_params(); });
  scenario_ = task_scenario(file_, params_.time_limit_s);
  // The track (loaded once, shared by every episode): its centerline is the task.
  TrackCache cache;
  track_ = load_track_for(scenario_, cache);
  if (track_->centerline.size() < 2)
    throw InputError(file_.file, "scenario.track",
                     "Lap-v0 rides a centerline, and track '" + track_->name + "' has none");
  env_ = std::make_unique<ControllerEnv>(params_.action_repeat, std::move(cache));
  line_ = std::make_unique<CenterlineProgress>(track_->centerline, track_->centerline_closed,
                                               params_.search_window_m);
  s_track_start_ = line_->locate({track_->start.x, track_->start.y, 0}).s_m;
  line_->relocate();
  // One episode from the track's own start now: a vehicle or scenario the task cannot ride is
  // an error here, when the task is made, not at its first reset.
  env_->reset(scenario_);
  bind_features();
  make_spaces();
}

void LapTask::read_params() {
  io::TableReader root(file_.doc, file_.file);
  const auto episode = root.required_table("episode");
  params_.time_limit_s = episode.number("time_limit_s", io::positive());
  params_.action_repeat = int(episode.integer("action_repeat", 1, 1000));
  params_.max_line_offset_m = episode.number("max_line_offset_m", io::positive());
  params_.finish_m = episode.number("finish_m", io::non_negative());
  params_.search_window_m = episode.number("search_window_m", io::positive());
  episode.finish();
  const auto start = root.required_table("start");
  params_.along_m = read_range(start, "along_m");
  params_.offset_m = read_range(start, "offset_m");
  params_.heading_rad = read_range(start, "heading_deg", io::between(-180, 180));
  params_.heading_rad = {params_.heading_rad.first * kRadPerDeg,
                         params_.heading_rad.second * kRadPerDeg};
  params_.speed_mps = read_range(start, "speed_mps", io::between(0, 100));
  start.finish();
  const auto observation = root.required_table("observation");
  params_.lookahead_m = observation.number_list("lookahead_m", 0, 16, io::positive());
  observation.finish();
  const auto reward = root.required_table("reward");
  params_.progress_per_m = reward.number("progress_per_m");
  params_.fall = reward.number("fall");
  params_.off_line = reward.number("off_line");
  reward.finish();
  root.finish();
}

void LapTask::make_spaces() {
  // The controls a scenario's inputs set, with their ranges (control_specs); steer torque and
  // gears are not the rider's to choose here.
  for (const std::string name : {"throttle", "brake_front", "brake_rear", "lean_deg", "rider_lean"})
    add_control(action_space_, name);
  const auto add = [this](const std::string& name, double lo, double hi) {
    add_to_box(observation_space_, name, lo, hi);
  };
  add("speed_mps", 0, kUnbounded);
  add("roll_rad", -kHalfTurn, kHalfTurn);
  add("roll_rate_rad_s", -kUnbounded, kUnbounded);
  add("pitch_rad", -kHalfTurn, kHalfTurn);
  add("steer_rad", -kHalfTurn, kHalfTurn);
  add("steer_rate_rad_s", -kUnbounded, kUnbounded);
  add("yaw_rate_rad_s", -kUnbounded, kUnbounded);
  add("line_offset_m", -kUnbounded, kUnbounded);
  add("heading_error_rad", -kHalfTurn, kHalfTurn);
  add("ground_roll_rad", -kHalfTurn, kHalfTurn);
  add("mu", 0, kUnbounded);
  add("front_contact", 0, 1);
  add("rear_contact", 0, 1);
  for (double ahead : params_.lookahead_m) {
    const std::string at = "ahead_" + io::format_double(ahead) + "m";
    add(at + "_x_m", -kUnbounded, kUnbounded);
    add(at + "_y_m", -kUnbounded, kUnbounded);
  }
}

LapTask::~LapTask() = default;

const std::string& LapTask::id() const {
  static const std::string id = "Singletrack/Lap-v0";
  return id;
}

std::vector<double> LapTask::reset(std::optional<std::uint64_t> seed) {
  seed_episode(rng_, seeded_, seed);
  // The start: a place along the line near the track's start, off it and turned a little.
  const double s0 = s_track_start_ + draw_uniform(rng_, params_.along_m);
  const double offset = draw_uniform(rng_, params_.offset_m);
  const double turn = draw_uniform(rng_, params_.heading_rad);
  const double speed = draw_uniform(rng_, params_.speed_mps);
  const Vec3d at = line_->point_at(s0);
  const Vec3d next = line_->point_at(s0 + 0.5);
  const double heading = std::atan2(next.y - at.y, next.x - at.x);
  Scenario episode = scenario_;
  episode.start_x = at.x - offset * std::sin(heading);
  episode.start_y = at.y + offset * std::cos(heading);
  episode.start_heading_deg = (heading + turn) * kDegPerRad;
  episode.start_speed_mps = speed;
  const Observation first = env_->reset(episode);
  line_->relocate();
  std::vector<double> obs = observe(first, 0.0);
  s_start_m_ = s_last_m_ = last_place_s_m_;
  progress_m_ = 0;
  last_roll_rad_ = first.body.roll_rad;
  last_roll_rate_ = 0;
  ended_ = false;
  return obs;
}

void LapTask::bind_features() {
  const auto find = [&](const std::string& name) {
    return feature_index(env_->feature_names(), name, file_.file, "Lap-v0");
  };
  feature_.speed = find("speed_mps");
  feature_.steer = find("steer_deg");
  feature_.steer_rate = find("steer_rate_dps");
  feature_.yaw_rate = find("yaw_rate_dps");
  feature_.front_contact = find("front_contact");
  feature_.rear_contact = find("rear_contact");
}

std::vector<double> LapTask::observe(const Observation& o, double roll_rate) {
  const auto place = line_->locate(o.body.position);
  std::vector<double> v;
  v.reserve(observation_space_.size());
  const auto& f = o.features;
  v.push_back(f[feature_.speed]);
  v.push_back(o.body.roll_rad);
  v.push_back(roll_rate);
  v.push_back(o.body.pitch_rad);
  v.push_back(f[feature_.steer] * kRadPerDeg);
  v.push_back(f[feature_.steer_rate] * kRadPerDeg);
  v.push_back(f[feature_.yaw_rate] * kRadPerDeg);
  v.push_back(place.offset_m);
  v.push_back(wrap_angle(place.heading_rad - o.body.heading_rad));
  v.push_back(o.body.ground_roll_rad);
  v.push_back(o.body.mu);
  v.push_back(f[feature_.front_contact]);
  v.push_back(f[feature_.rear_contact]);
  // The line ahead in the rider's frame: x along his heading, y to its left.
  const double c = std::cos(o.body.heading_rad), s = std::sin(o.body.heading_rad);
  for (double ahead : params_.lookahead_m) {
    const Vec3d p = line_->point_at(place.s_m + ahead);
    const double dx = p.x - o.body.position.x, dy = p.y - o.body.position.y;
    v.push_back(c * dx + s * dy);
    v.push_back(-s * dx + c * dy);
  }
  last_offset_m_ = place.offset_m;
  last_place_s_m_ = place.s_m;
  return v;
}

TaskStep LapTask::step(const std::vector<double>& action) {
  if (!seeded_) throw std::logic_error("Lap-v0: reset() before step()");
  if (ended_) throw std::logic_error("Lap-v0: the episode has ended; reset()");
  if (action.size() != action_space_.size())
    throw std::invalid_argument("Lap-v0: an action has " + std::to_string(action_space_.size()) +
                                " components, not " + std::to_string(action.size()));
  // The action as an input entry naming each control (the scenario's own path to the controls).
  InputEntry entry;
  for (std::size_t i = 0; i < action.size(); ++i) {
    if (std::isnan(action[i]))
      throw std::invalid_argument("Lap-v0: action component " + action_space_.names[i] + " is NaN");
    entry.values.emplace_back(action_space_.names[i],
                              std::clamp(action[i], action_space_.low[i], action_space_.high[i]));
  }
  Controls controls;
  apply_input(entry, controls);
  const Observation o = env_->step(controls);
  const double dt = params_.action_repeat / double(scenario_.step_hz);
  const double roll_rate = wrap_angle(o.body.roll_rad - last_roll_rad_) / dt;
  last_roll_rad_ = o.body.roll_rad;
  last_roll_rate_ = roll_rate;

  TaskStep out;
  out.observation = observe(o, roll_rate);
  const double gained = line_->advance_m(s_last_m_, last_place_s_m_);
  s_last_m_ = last_place_s_m_;
  progress_m_ += gained;
  out.reward = params_.progress_per_m * gained;
  out.events = o.events;
  const bool fell = std::find(o.events.begin(), o.events.end(), "fall_start") != o.events.end();
  if (fell) {
    out.reward += params_.fall;
    out.terminated = true;
  }
  if (std::abs(last_offset_m_) > params_.max_line_offset_m) {
    out.reward += params_.off_line;
    out.events.push_back("off_line");
    out.terminated = true;
  }
  if (!line_->closed() && last_place_s_m_ >= line_->length_m() - params_.finish_m) {
    out.events.push_back("finish");
    out.terminated = true;
  }
  out.truncated = !out.terminated && o.done;
  out.t_s = o.t_s;
  out.progress_m = progress_m_;
  out.figures = {{"line_offset_m", last_offset_m_}};
  ended_ = out.terminated || out.truncated;
  return out;
}

// The Lap task's own part of a snapshot.
struct LapTask::Counters {
  std::size_t line_segment = 0;
  bool line_located = false;
  double s_start_m = 0, s_last_m = 0, progress_m = 0, last_roll_rad = 0, last_roll_rate = 0;
};

std::shared_ptr<const TaskSnapshot> LapTask::save() const {
  auto snapshot = std::make_shared<TaskSnapshot>();
  snapshot->task_id = id();
  snapshot->episode = env_->save();
  snapshot->rng = rng_;
  snapshot->ended = ended_;
  Counters c;
  c.line_segment = line_->last_segment();
  c.line_located = line_->located();
  c.s_start_m = s_start_m_;
  c.s_last_m = s_last_m_;
  c.progress_m = progress_m_;
  c.last_roll_rad = last_roll_rad_;
  c.last_roll_rate = last_roll_rate_;
  snapshot->counters = c;
  return snapshot;
}

std::vector<double> LapTask::restore(const TaskSnapshot& snapshot) {
  const Counters* c = std::any_cast<Counters>(&snapshot.counters);
  if (snapshot.task_id != id() || !c)
    throw std::invalid_argument("Lap-v0: a snapshot of " + snapshot.task_id);
  const Observation o = env_->restore(snapshot.episode);
  line_->restore(c->line_segment, c->line_located);
  s_start_m_ = c->s_start_m;
  s_last_m_ = c->s_last_m;
  progress_m_ = c->progress_m;
  last_roll_rad_ = c->last_roll_rad;
  last_roll_rate_ = c->last_roll_rate;
  ended_ = snapshot.ended;
  rng_ = snapshot.rng;
  seeded_ = true;
  return observe(o, last_roll_rate_);
}

}  // namespace singletrack
