#include "input/controls_mapping.hpp"

#include <algorithm>
#include <cmath>

#include "io/toml_reader.hpp"
#include "singletrack/content_paths.hpp"
#include "singletrack/error.hpp"

namespace singletrack::render {

InputSettings InputSettings::load(const std::filesystem::path& file) {
  const toml::table doc = io::parse_toml_file(file);
  const io::TableReader root(doc, file.string());
  InputSettings s;
  s.max_lean_deg = root.number("max_lean_deg", io::between(1, 60));
  const auto k = root.required_table("keyboard");
  s.key_lean_rate_deg_s = k.number("lean_rate_deg_s", io::between(1, 1000));
  s.key_lean_return_deg_s = k.number("lean_return_deg_s", io::between(1, 1000));
  s.key_throttle_rate_s = k.number("throttle_rate_per_s", io::between(0.1, 100));
  s.key_brake_rate_s = k.number("brake_rate_per_s", io::between(0.1, 100));
  s.rider_lean_rate_s = k.number("rider_lean_rate_per_s", io::between(0.1, 100));
  k.finish();
  const auto g = root.required_table("gamepad");
  s.gamepad_deadzone = g.number("deadzone", io::between(0, 0.9));
  g.finish();
  root.finish();
  return s;
}

InputSettings InputSettings::standard() {
  const auto p = find_content("input.toml");
  if (!p) throw InputError("input.toml", "", "not found on the content search path");
  return load(*p);
}

namespace {
// Moves v towards target by at most rate * dt.
double approach(double v, double target, double rate, double dt) {
  const double step = rate * dt;
  return v < target ? std::min(target, v + step) : std::max(target, v - step);
}
double deadzone(double v, double dz) {
  const double a = std::fabs(v);
  return a <= dz ? 0.0 : std::copysign((a - dz) / (1 - dz), v);
}
}  // namespace

Controls ControlsMapper::from_keys(const KeyState& k, double dt) {
  const double lean_target =
      (k.lean_right ? s_.max_lean_deg : 0.0) - (k.lean_left ? s_.max_lean_deg : 0.0);
  const double rate = lean_target != 0.0 ? s_.key_lean_rate_deg_s : s_.key_lean_return_deg_s;
  lean_deg_ = approach(lean_deg_, lean_target, rate, dt);
  throttle_ = approach(throttle_, k.throttle ? 1.0 : 0.0, s_.key_throttle_rate_s, dt);
  brake_front_ =
      approach(brake_front_, (k.brake || k.front_brake) ? 1.0 : 0.0, s_.key_brake_rate_s, dt);
  brake_rear_ =
      approach(brake_rear_, (k.brake || k.rear_brake) ? 1.0 : 0.0, s_.key_brake_rate_s, dt);
  const double rider_target = (k.rider_forward ? 1.0 : 0.0) - (k.rider_back ? 1.0 : 0.0);
  rider_lean_ = approach(rider_lean_, rider_target, s_.rider_lean_rate_s, dt);
  Controls c;
  c.lean_deg = lean_deg_;
  c.throttle = throttle_;
  c.brake_front = brake_front_;
  c.brake_rear = brake_rear_;
  c.rider_lean = rider_lean_;
  return c;
}

Controls ControlsMapper::from_gamepad(const GamepadState& p) const {
  Controls c;
  c.lean_deg = deadzone(std::clamp(p.lean_axis, -1.0, 1.0), s_.gamepad_deadzone) * s_.max_lean_deg;
  c.throttle = std::clamp(0.5 * (p.throttle_axis + 1.0), 0.0, 1.0);
  const double brake = std::clamp(0.5 * (p.brake_axis + 1.0), 0.0, 1.0);
  c.brake_front = c.brake_rear = brake;
  c.rider_lean = -deadzone(std::clamp(p.rider_axis, -1.0, 1.0), s_.gamepad_deadzone);
  return c;
}

}  // namespace singletrack::render
