// From devices to the rider's controls (seed 001 chapter 3). No window system here: the app
// samples keys and axes and hands them over, so the mapping is tested without a display. The
// lean target it produces goes through the simulation's own gradual-leaning filter (seed 001
// sec. 3.4), as scenario inputs do.
#pragma once

#include <filesystem>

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
  double gamepad_deadzone = 0.12;     // stick travel ignored around the centre, fraction
  static InputSettings load(const std::filesystem::path& file);
  static InputSettings standard();  // content/input.toml on the content path
};

// What the keyboard holds at one instant.
struct KeyState {
  bool throttle = false, brake = false, front_brake = false, rear_brake = false;
  bool lean_left = false, lean_right = false;
  bool rider_forward = false, rider_back = false;
};

// A gamepad's axes at one instant (GLFW's standard mapping, -1..1; triggers -1 released).
struct GamepadState {
  double lean_axis = 0;       // left stick x, + = right
  double throttle_axis = -1;  // right trigger
  double brake_axis = -1;     // left trigger
  double rider_axis = 0;      // left stick y, + = back (GLFW's y points down)
};

// Keeps the smoothed state of the digital keys between frames.
class ControlsMapper {
 public:
  explicit ControlsMapper(InputSettings settings) : s_(settings) {}
  // Keyboard: digital keys ramped into analogue values.
  Controls from_keys(const KeyState& keys, double dt);
  // Gamepad: axes read directly (with the dead zone).
  Controls from_gamepad(const GamepadState& pad) const;
  const InputSettings& settings() const { return s_; }

 private:
  InputSettings s_;
  double lean_deg_ = 0, throttle_ = 0, brake_front_ = 0, brake_rear_ = 0, rider_lean_ = 0;
};

}  // namespace singletrack::render
