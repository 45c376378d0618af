// From devices to the rider's controls (seed 001 chapter 3). No window system here: the app
// samples keys and axes and hands them over, so the mapping is tested without a display. The
// lean target it produces goes through the simulation's own gradual-leaning filter (seed 001
// sec. 3.4), as scenario inputs do.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "singletrack/body.hpp"

namespace singletrack::render {

// The tunables of every device mode (content/input.toml).
struct InputSettings {
  double max_lean_deg = 35;           // the lean target at full deflection, deg
  double key_lean_rate_deg_s = 60;    // a held lean key moves the target this fast, deg/s
  double key_lean_return_deg_s = 90;  // and released, back to upright this fast, deg/s
  double key_throttle_rate_s = 2.0;   // throttle rises/falls this fraction per second
  double key_brake_rate_s = 4.0;      // brakes likewise
  double rider_lean_rate_s = 2.0;     // rider lean forward/back keys, per second
  double crouch_rate_s = 2.0;         // the crouch key: down (held) and up again, per second
  double gamepad_deadzone = 0.12;     // stick travel ignored around the centre, fraction
  // Play's one-shot actions on the gamepad's buttons ([gamepad.buttons]) -> button names
  // (input/gamepad_buttons.hpp).
  std::map<std::string, std::vector<std::string>> gamepad_buttons;
  // Keyboard bindings: action name -> key names (content/input.toml lists them).
  std::map<std::string, std::vector<std::string>> keys;
  // Play's one-shot actions ([hotkeys]: screenshot, help, camera, ...) -> key names.
  std::map<std::string, std::vector<std::string>> hotkeys;
  // Joysticks (seed 001 sec. 3.1).
  bool joystick_four_axis = false;
  double joystick_threshold_deg = 10, joystick_major_deg = 20, joystick_minor_deg = 5;
  double joystick_sensitivity_min = 0.5, joystick_sensitivity_max = 1.5;
  int joystick_turn_axis = 0, joystick_pedal_axis = 1, joystick_minor_axis = 2,
      joystick_slider_axis = 3;
  bool joystick_invert_pedal = true;
  // Steering wheels (seed 001 sec. 3.2).
  double wheel_rotation_deg = 900, wheel_threshold_deg = 45;
  int wheel_steer_axis = 0, wheel_throttle_axis = 1, wheel_brake_axis = 2;
  // Which joysticks they are, by a part of the device's name (case ignored): the wheel (empty:
  // the first joystick) and separate pedals (empty: the wheel's own axes).
  std::string wheel_device, pedals_device;

  static InputSettings load(const std::filesystem::path& file);
  static InputSettings standard();  // content/input.toml on the content path
  // The user's copy ($XDG_CONFIG_HOME or ~/.config, singletrack/input.toml), written from
  // content/input.toml on first run; `written` says whether it was just created.
  static InputSettings user(std::filesystem::path& path, bool& written);
};

// The user's settings folder: $XDG_CONFIG_HOME/singletrack, else ~/.config/singletrack.
std::filesystem::path settings_folder();

// Whether a key name is one content/input.toml may bind (a-z, 0-9, arrows, f1-f12, ...).
bool known_key(const std::string& name);

// The one-shot actions of play that [hotkeys] binds, each fired once per key press.
const std::vector<std::string>& hotkey_actions();

// The joysticks a wheel and its pedals are read from, as indexes into `names` (the joysticks
// plugged in, by slot; "" where none is): -1 where the device is not found.
struct WheelDevices {
  int wheel = -1, pedals = -1;
};
WheelDevices choose_wheel_devices(const std::vector<std::string>& names,
                                  const InputSettings& settings);

// What the keyboard holds at one instant.
struct KeyState {
  bool throttle = false, brake = false, front_brake = false, rear_brake = false;
  bool lean_left = false, lean_right = false;
  bool rider_forward = false, rider_back = false;
  bool crouch = false;
};

// A gamepad's axes at one instant (GLFW's standard mapping, -1..1; triggers -1 released).
struct GamepadState {
  double lean_axis = 0;       // left stick x, + = right
  double throttle_axis = -1;  // right trigger
  double brake_axis = -1;     // left trigger
  double rider_axis = 0;      // left stick y, + = back (GLFW's y points down)
  double crouch_axis = 0;     // right stick y, + = pulled back: crouch (the released stick: 0)
};

// Keeps the smoothed state of the digital keys between frames.
class ControlsMapper {
 public:
  explicit ControlsMapper(InputSettings settings) : s_(settings) {}
  // Keyboard: digital keys ramped into analogue values.
  Controls from_keys(const KeyState& keys, double dt);
  // Gamepad: axes read directly (with the dead zone).
  Controls from_gamepad(const GamepadState& pad) const;
  // A joystick's raw axes (-1..1) in its 2-axis or 4-axis mode.
  Controls from_joystick(const std::vector<double>& axes) const;
  // A steering wheel's raw axes: the wheel's angle scaled by threshold / half its rotation.
  // The throttle and brake axes come from `pedal_axes` (separate pedals; the wheel's own axes
  // when they are one device); no pedals (empty): released.
  Controls from_wheel(const std::vector<double>& axes) const { return from_wheel(axes, axes); }
  Controls from_wheel(const std::vector<double>& wheel_axes,
                      const std::vector<double>& pedal_axes) const;
  const InputSettings& settings() const { return s_; }
  // The lean target the keys have ramped to so far, deg (what a rider feels from how long he
  // has held them).
  double key_lean_deg() const { return lean_deg_; }
  // Likewise the throttle and the (front) brake the keys have ramped to, 0..1.
  double key_throttle() const { return throttle_; }
  double key_brake() const { return brake_front_; }

 private:
  InputSettings s_;
  double lean_deg_ = 0, throttle_ = 0, brake_front_ = 0, brake_rear_ = 0, rider_lean_ = 0,
         crouch_ = 0;
};

}  // namespace singletrack::render
