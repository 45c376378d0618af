// The window system's devices, sampled each frame: the keyboard's held keys as bound in the
// input settings, the first joystick's axes, the first gamepad's (GLFW's standard mapping).
// One-shot keys come from the key events instead (input/key_presses.hpp).
#pragma once

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>
#include <vector>

#include "input/controls_mapping.hpp"
#include "input/gamepad_buttons.hpp"

namespace singletrack::render {

// A key name of content/input.toml (known_key) as GLFW's key code (GLFW_KEY_UNKNOWN if none).
int glfw_key(const std::string& name);
// The riding keys held now.
KeyState read_keys(GLFWwindow* window, const InputSettings& settings);
// The first joystick plugged in (one plugged in later is found the next frame), its raw axes.
bool read_joystick(std::vector<double>& axes);
// A joystick's raw axes by its slot (empty when it is not plugged in).
std::vector<double> joystick_axes(int joystick);
bool read_gamepad(GamepadState& pad);
// The first gamepad's buttons (GLFW's standard layout); false with no gamepad plugged in.
bool read_gamepad_buttons(GamepadButtonState& buttons);

// This frame's controls from the device `input` names (keyboard, gamepad, joystick, wheel),
// the keyboard's where that device is not plugged in; unattended (--frames) a gentle ride.
Controls sample_controls(GLFWwindow* window, ControlsMapper& mapper, const std::string& input,
                         bool unattended, double dt);

}  // namespace singletrack::render
