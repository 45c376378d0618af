// Gamepad buttons for play's one-shot actions ([gamepad.buttons] in content/input.toml): the
// buttons' names in GLFW's standard gamepad layout, and presses found from the buttons' state
// polled each frame (GLFW reports gamepads by state, not by events: a press is a button seen up
// at one poll and down at the next; held, it fires once). No window system here: the app polls
// and hands the state over, and the edge finding is tested without a device.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace singletrack::render {

// GLFW's standard layout has 15 buttons, numbered as GLFW_GAMEPAD_BUTTON_A (0) ..
// GLFW_GAMEPAD_BUTTON_DPAD_LEFT (14) (app/devices.cpp checks the numbers against GLFW's).
inline constexpr int kGamepadButtons = 15;
using GamepadButtonState = std::array<bool, kGamepadButtons>;

// "a", "b", "x", "y", "left_bumper", "right_bumper", "back", "start", "guide", "left_thumb",
// "right_thumb", "dpad_up", "dpad_right", "dpad_down", "dpad_left", in GLFW's order.
const std::vector<std::string>& gamepad_button_names();
std::optional<int> gamepad_button(const std::string& name);
// As a pad shows it: "a" -> "A", "left_bumper" -> "LB", "dpad_up" -> "D-pad up".
std::string gamepad_button_label(const std::string& name);

class ButtonPresses {
 public:
  // This frame's poll: the buttons down now. Presses are the ones that were up at the last poll.
  void update(const GamepadButtonState& down);
  // No pad this frame: nothing pressed, and a pad that comes back starts from its state then.
  void lost();
  bool pressed(int button) const { return pressed_[std::size_t(button)]; }
  bool any() const;

 private:
  GamepadButtonState down_{}, pressed_{};
  bool seen_ = false;  // a previous poll to compare with
};

}  // namespace singletrack::render
