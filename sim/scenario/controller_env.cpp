#include "singletrack/controller_env.hpp"

#include <stdexcept>

namespace singletrack {

ControllerEnv::ControllerEnv(int action_repeat) : action_repeat_(action_repeat) {
  if (action_repeat < 1) throw std::invalid_argument("ControllerEnv: action_repeat must be >= 1");
}

ControllerEnv::ControllerEnv(int action_repeat, TrackCache cache) : ControllerEnv(action_repeat) {
  cache_ = std::move(cache);
}

ControllerEnv::~ControllerEnv() = default;

const Simulation& ControllerEnv::simulation() const {
  if (!sim_) throw std::logic_error("ControllerEnv: reset() first");
  return *sim_;
}

void ControllerEnv::start(const Scenario& scenario) {
  sim_.reset();  // the last episode's world goes before the next one is built
  sim_ = std::make_unique<Simulation>(scenario, &cache_);
  scenario_ = scenario;
}

Observation ControllerEnv::reset(const Scenario& scenario) {
  start(scenario);
  sim_->set_live_controls(Controls{});
  const std::vector<std::string> columns = sim_->columns();
  const TelemetryRow first = sim_->row();
  feature_names_.assign(columns.begin(), columns.begin() + std::ptrdiff_t(first.values.size()));
  Observation o = observe();
  o.features = first.values;
  return o;
}

ControllerEnv::Snapshot ControllerEnv::save() const {
  if (!sim_) throw std::logic_error("ControllerEnv: reset() before save()");
  return {scenario_, sim_->save()};
}

Observation ControllerEnv::restore(const Snapshot& snapshot) {
  start(snapshot.scenario);
  sim_->restore(snapshot.simulation);
  const std::vector<std::string> columns = sim_->columns();
  const TelemetryRow here = sim_->row();
  feature_names_.assign(columns.begin(), columns.begin() + std::ptrdiff_t(here.values.size()));
  Observation o = observe();
  o.features = here.values;
  return o;
}

Observation ControllerEnv::step(const Controls& action) {
  if (!sim_) throw std::logic_error("ControllerEnv: reset() before step()");
  if (sim_->done()) throw std::logic_error("ControllerEnv: the episode is done; reset()");
  sim_->set_live_controls(action);
  for (int i = 0; i < action_repeat_ && !sim_->done(); ++i) sim_->step();
  Observation o = observe();
  const TelemetryRow row = sim_->row();
  o.features = row.values;
  std::size_t start = 0;
  while (start < row.events.size()) {
    const std::size_t end = row.events.find(';', start);
    o.events.push_back(row.events.substr(start, end == std::string::npos ? end : end - start));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return o;
}

Observation ControllerEnv::observe() {
  Observation o;
  o.t_s = sim_->time_s();
  o.step = sim_->step_index();
  o.done = sim_->done();
  o.body = sim_->body().state();
  o.effort = sim_->body().effort();
  return o;
}

}  // namespace singletrack
