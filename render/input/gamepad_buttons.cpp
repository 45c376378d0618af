#include "input/gamepad_buttons.hpp"

#include <algorithm>

namespace singletrack::render {

const std::vector<std::string>& gamepad_button_names() {
  static const std::vector<std::string> names = {
      "a",          "b",         "x",        "y",          "left_bumper", "right_bumper",
      "back",       "start",     "guide",    "left_thumb", "right_thumb", "dpad_up",
      "dpad_right", "dpad_down", "dpad_left"};
  return names;
}

std::optional<int> gamepad_button(const std::string& name) {
  const auto& names = gamepad_button_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  return int(it - names.begin());
}

std::string gamepad_button_label(const std::string& name) {
  static const std::pair<const char*, const char*> labels[] = {{"a", "A"},
                                                               {"b", "B"},
                                                               {"x", "X"},
                                                               {"y", "Y"},
                                                               {"left_bumper", "LB"},
                                                               {"right_bumper", "RB"},
                                                               {"back", "Back"},
                                                               {"start", "Start"},
                                                               {"guide", "Guide"},
                                                               {"left_thumb", "LS click"},
                                                               {"right_thumb", "RS click"},
                                                               {"dpad_up", "D-pad up"},
                                                               {"dpad_right", "D-pad right"},
                                                               {"dpad_down", "D-pad down"},
                                                               {"dpad_left", "D-pad left"}};
  for (const auto& [n, label] : labels)
    if (name == n) return label;
  return name;
}

void ButtonPresses::update(const GamepadButtonState& down) {
  for (std::size_t i = 0; i < down.size(); ++i) pressed_[i] = seen_ && down[i] && !down_[i];
  down_ = down;
  seen_ = true;
}

void ButtonPresses::lost() {
  pressed_.fill(false);
  seen_ = false;
}

bool ButtonPresses::any() const {
  return std::any_of(pressed_.begin(), pressed_.end(), [](bool p) { return p; });
}

}  // namespace singletrack::render
