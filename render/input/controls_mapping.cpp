#include "input/controls_mapping.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "input/gamepad_buttons.hpp"
#include "singletrack/content_paths.hpp"
#include "singletrack/error.hpp"
#include "singletrack/toml_reader.hpp"

namespace singletrack::render {

bool known_key(const std::string& name) {
  static const char* const named[] = {
      "up",         "down",         "left",         "right",         "space",  "enter",
      "left_shift", "right_shift",  "left_control", "right_control", "tab",    "page_up",
      "page_down",  "escape",       "home",         "end",           "insert", "delete",
      "backspace",  "left_bracket", "right_bracket"};
  if (name.size() == 1 &&
      ((name[0] >= 'a' && name[0] <= 'z') || (name[0] >= '0' && name[0] <= '9')))
    return true;
  if (name.size() >= 2 && name.size() <= 3 && name[0] == 'f') {  // f1 .. f12
    const std::string digits = name.substr(1);
    if (digits.find_first_not_of("0123456789") == std::string::npos && digits[0] != '0') {
      const int n = std::stoi(digits);
      return n >= 1 && n <= 12;
    }
  }
  for (const char* n : named)
    if (name == n) return true;
  return false;
}

const std::vector<std::string>& hotkey_actions() {
  static const std::vector<std::string> actions = {
      "menu",      "pause",        "help",       "tuning",  "debug_overlay", "camera",
      "reset",     "keep_run",     "watch_last", "gear_up", "gear_down",     "screenshot",
      "seek_back", "seek_forward", "restart",    "slower",  "faster"};
  return actions;
}

namespace {
// A [gamepad.buttons] binding: a list of button names of GLFW's standard layout.
std::vector<std::string> button_list(const io::TableReader& t, const std::string& action) {
  const toml::array* a = t.raw()[action].as_array();
  if (!a) t.fail(action, "missing: a list of button names");
  std::vector<std::string> buttons;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const auto* name = (*a)[i].as_string();
    if (!name || !gamepad_button(name->get()))
      t.fail(action, "entry " + std::to_string(i) +
                         " is not a gamepad button (a, b, x, y, left_bumper, right_bumper, back, "
                         "start, guide, left_thumb, right_thumb, dpad_up/right/down/left)");
    buttons.push_back(name->get());
  }
  t.accept(action);
  return buttons;
}

// A user's copy written before `key` (a table or a binding) existed takes the shipped file's
// settings for it; the shipped file itself must have it.
InputSettings shipped_for_old_copy(const std::filesystem::path& file, const io::TableReader& in,
                                   const std::string& key) {
  const auto shipped = find_content("input.toml");
  std::error_code ec;
  if (!shipped || std::filesystem::equivalent(*shipped, file, ec)) in.fail(key, "missing");
  return InputSettings::load(*shipped);
}

// A [keyboard] or [hotkeys] binding: a list of known key names.
std::vector<std::string> key_list(const io::TableReader& t, const std::string& action) {
  const toml::array* a = t.raw()[action].as_array();
  if (!a) t.fail(action, "missing: a list of key names");
  std::vector<std::string> keys;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const auto* name = (*a)[i].as_string();
    if (!name || !known_key(name->get()))
      t.fail(action,
             "entry " + std::to_string(i) + " is not a known key name (see the file's header)");
    keys.push_back(name->get());
  }
  t.accept(action);
  return keys;
}
}  // namespace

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
  for (const char* action : {"throttle", "brake", "front_brake", "rear_brake", "lean_left",
                             "lean_right", "rider_forward", "rider_back"})
    s.keys[action] = key_list(k, action);
  // The crouch came later than the other keys: a user's older copy rides with the shipped one.
  if (k.raw().contains("crouch") || k.raw().contains("crouch_rate_per_s")) {
    s.crouch_rate_s = k.number("crouch_rate_per_s", io::between(0.1, 100));
    s.keys["crouch"] = key_list(k, "crouch");
  } else {
    const InputSettings shipped = shipped_for_old_copy(file, k, "crouch");
    s.crouch_rate_s = shipped.crouch_rate_s;
    s.keys["crouch"] = shipped.keys.at("crouch");
  }
  k.finish();
  if (const auto h = root.table("hotkeys")) {
    for (const std::string& action : hotkey_actions()) s.hotkeys[action] = key_list(*h, action);
    h->finish();
  } else {
    s.hotkeys = shipped_for_old_copy(file, root, "hotkeys").hotkeys;
  }
  const auto g = root.required_table("gamepad");
  s.gamepad_deadzone = g.number("deadzone", io::between(0, 0.9));
  if (const auto b = g.table("buttons")) {
    for (const std::string& action : hotkey_actions())
      s.gamepad_buttons[action] = button_list(*b, action);
    b->finish();
  } else {
    s.gamepad_buttons = shipped_for_old_copy(file, g, "buttons").gamepad_buttons;
  }
  g.finish();
  const auto j = root.required_table("joystick");
  const std::string mode = j.string("mode");
  if (mode != "2-axis" && mode != "4-axis") j.fail("mode", "must be \"2-axis\" or \"4-axis\"");
  s.joystick_four_axis = mode == "4-axis";
  s.joystick_threshold_deg = j.number("threshold_deg", io::between(0.5, 60));
  s.joystick_major_deg = j.number("major_threshold_deg", io::between(0.5, 60));
  s.joystick_minor_deg = j.number("minor_threshold_deg", io::between(0, 60));
  s.joystick_sensitivity_min = j.number("sensitivity_min", io::between(0.05, 10));
  s.joystick_sensitivity_max =
      j.number("sensitivity_max", io::between(s.joystick_sensitivity_min, 10));
  s.joystick_turn_axis = int(j.integer("turn_axis", 0, 31));
  s.joystick_pedal_axis = int(j.integer("pedal_axis", 0, 31));
  s.joystick_minor_axis = int(j.integer("minor_axis", 0, 31));
  s.joystick_slider_axis = int(j.integer("slider_axis", 0, 31));
  s.joystick_invert_pedal = j.boolean("invert_pedal");
  j.finish();
  const auto w = root.required_table("wheel");
  s.wheel_rotation_deg = w.number("rotation_deg", io::between(90, 3600));
  s.wheel_threshold_deg = w.number("threshold_deg", io::between(1, 90));
  s.wheel_steer_axis = int(w.integer("steer_axis", 0, 31));
  s.wheel_throttle_axis = int(w.integer("throttle_axis", 0, 31));
  s.wheel_brake_axis = int(w.integer("brake_axis", 0, 31));
  s.wheel_device = w.string_or("device", "");
  s.pedals_device = w.string_or("pedals_device", "");
  if (s.wheel_device.size() > 200 || s.pedals_device.size() > 200)
    w.fail(s.wheel_device.size() > 200 ? "device" : "pedals_device", "longer than 200 characters");
  w.finish();
  root.finish();
  return s;
}

std::filesystem::path settings_folder() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  const std::filesystem::path base =
      xdg && *xdg ? std::filesystem::path(xdg)
                  : std::filesystem::path(home && *home ? home : ".") / ".config";
  return base / "singletrack";
}

InputSettings InputSettings::user(std::filesystem::path& path, bool& written) {
  path = settings_folder() / "input.toml";
  written = false;
  if (!std::filesystem::exists(path)) {
    const auto defaults = find_content("input.toml");
    if (!defaults) throw InputError("input.toml", "", "not found on the content search path");
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    std::filesystem::copy_file(*defaults, path, ec);
    if (ec) return load(*defaults);  // a read-only home: play with the defaults
    written = true;
  }
  return load(path);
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
  crouch_ = approach(crouch_, k.crouch ? 1.0 : 0.0, s_.crouch_rate_s, dt);
  Controls c;
  c.lean_deg = lean_deg_;
  c.throttle = throttle_;
  c.brake_front = brake_front_;
  c.brake_rear = brake_rear_;
  c.rider_lean = rider_lean_;
  c.crouch = crouch_;
  return c;
}

namespace {
double axis(const std::vector<double>& axes, int i) {
  return i >= 0 && std::size_t(i) < axes.size() ? std::clamp(axes[std::size_t(i)], -1.0, 1.0) : 0.0;
}
}  // namespace

Controls ControlsMapper::from_joystick(const std::vector<double>& axes) const {
  Controls c;
  const double turn = deadzone(axis(axes, s_.joystick_turn_axis), s_.gamepad_deadzone);
  if (s_.joystick_four_axis) {
    // Major and minor turning axes, both scaled by the slider (seed 001 sec. 3.1).
    const double slider = 0.5 * (axis(axes, s_.joystick_slider_axis) + 1.0);
    const double sensitivity = s_.joystick_sensitivity_min +
                               (s_.joystick_sensitivity_max - s_.joystick_sensitivity_min) * slider;
    const double minor = deadzone(axis(axes, s_.joystick_minor_axis), s_.gamepad_deadzone);
    c.lean_deg = (turn * s_.joystick_major_deg + minor * s_.joystick_minor_deg) * sensitivity;
  } else {
    c.lean_deg = turn * s_.joystick_threshold_deg;
  }
  double pedal = deadzone(axis(axes, s_.joystick_pedal_axis), s_.gamepad_deadzone);
  if (s_.joystick_invert_pedal) pedal = -pedal;
  c.throttle = std::max(0.0, pedal);
  c.brake_front = c.brake_rear = std::max(0.0, -pedal);
  return c;
}

Controls ControlsMapper::from_wheel(const std::vector<double>& wheel_axes,
                                    const std::vector<double>& pedal_axes) const {
  Controls c;
  // The wheel's angle, then 1 deg of target per (half rotation / threshold) deg of wheel.
  const double half_rotation = s_.wheel_rotation_deg / 2;
  const double wheel_deg = axis(wheel_axes, s_.wheel_steer_axis) * half_rotation;
  c.lean_deg = wheel_deg * s_.wheel_threshold_deg / half_rotation;
  if (pedal_axes.empty()) return c;  // no pedals: released
  c.throttle = 0.5 * (axis(pedal_axes, s_.wheel_throttle_axis) + 1.0);
  c.brake_front = c.brake_rear = 0.5 * (axis(pedal_axes, s_.wheel_brake_axis) + 1.0);
  return c;
}

namespace {
std::string lower(std::string s) {
  for (char& ch : s) ch = char(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}
// The first plugged-in joystick whose name holds `part` (any, for an empty part).
int find_device(const std::vector<std::string>& names, const std::string& part) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (!names[i].empty() && lower(names[i]).find(lower(part)) != std::string::npos) return int(i);
  return -1;
}
}  // namespace

WheelDevices choose_wheel_devices(const std::vector<std::string>& names,
                                  const InputSettings& settings) {
  WheelDevices d;
  d.wheel = find_device(names, settings.wheel_device);
  d.pedals = settings.pedals_device.empty() ? d.wheel : find_device(names, settings.pedals_device);
  return d;
}

Controls ControlsMapper::from_gamepad(const GamepadState& p) const {
  Controls c;
  c.lean_deg = deadzone(std::clamp(p.lean_axis, -1.0, 1.0), s_.gamepad_deadzone) * s_.max_lean_deg;
  c.throttle = std::clamp(0.5 * (p.throttle_axis + 1.0), 0.0, 1.0);
  const double brake = std::clamp(0.5 * (p.brake_axis + 1.0), 0.0, 1.0);
  c.brake_front = c.brake_rear = brake;
  c.rider_lean = -deadzone(std::clamp(p.rider_axis, -1.0, 1.0), s_.gamepad_deadzone);
  c.crouch = std::max(0.0, deadzone(std::clamp(p.crouch_axis, -1.0, 1.0), s_.gamepad_deadzone));
  return c;
}

}  // namespace singletrack::render
