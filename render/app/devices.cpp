#include "app/devices.hpp"

#include <utility>

namespace singletrack::render {

namespace {
// The throttle of unattended frames on a track with no line for the autopilot: a gentle ride.
constexpr double kUnattendedThrottle = 0.35;
}  // namespace

int glfw_key(const std::string& name) {
  if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  static const std::pair<const char*, int> named[] = {{"up", GLFW_KEY_UP},
                                                      {"down", GLFW_KEY_DOWN},
                                                      {"left", GLFW_KEY_LEFT},
                                                      {"right", GLFW_KEY_RIGHT},
                                                      {"space", GLFW_KEY_SPACE},
                                                      {"enter", GLFW_KEY_ENTER},
                                                      {"left_shift", GLFW_KEY_LEFT_SHIFT},
                                                      {"right_shift", GLFW_KEY_RIGHT_SHIFT},
                                                      {"left_control", GLFW_KEY_LEFT_CONTROL},
                                                      {"right_control", GLFW_KEY_RIGHT_CONTROL},
                                                      {"tab", GLFW_KEY_TAB},
                                                      {"page_up", GLFW_KEY_PAGE_UP},
                                                      {"page_down", GLFW_KEY_PAGE_DOWN},
                                                      {"escape", GLFW_KEY_ESCAPE},
                                                      {"home", GLFW_KEY_HOME},
                                                      {"end", GLFW_KEY_END},
                                                      {"insert", GLFW_KEY_INSERT},
                                                      {"delete", GLFW_KEY_DELETE},
                                                      {"backspace", GLFW_KEY_BACKSPACE},
                                                      {"left_bracket", GLFW_KEY_LEFT_BRACKET},
                                                      {"right_bracket", GLFW_KEY_RIGHT_BRACKET}};
  for (const auto& [n, k] : named)
    if (name == n) return k;
  if (name.size() >= 2 && name[0] == 'f') return GLFW_KEY_F1 + std::stoi(name.substr(1)) - 1;
  return GLFW_KEY_UNKNOWN;
}

KeyState read_keys(GLFWwindow* w, const InputSettings& settings) {
  const auto held = [&](const char* action) {
    const auto it = settings.keys.find(action);
    if (it == settings.keys.end()) return false;
    for (const std::string& name : it->second)
      if (glfwGetKey(w, glfw_key(name)) == GLFW_PRESS) return true;
    return false;
  };
  KeyState k;
  k.throttle = held("throttle");
  k.brake = held("brake");
  k.front_brake = held("front_brake");
  k.rear_brake = held("rear_brake");
  k.lean_left = held("lean_left");
  k.lean_right = held("lean_right");
  k.rider_forward = held("rider_forward");
  k.rider_back = held("rider_back");
  k.crouch = held("crouch");
  return k;
}

std::vector<double> joystick_axes(int joystick) {
  int n = 0;
  const float* a = joystick >= 0 ? glfwGetJoystickAxes(joystick, &n) : nullptr;
  return a ? std::vector<double>(a, a + n) : std::vector<double>();
}

bool read_joystick(std::vector<double>& axes) {
  for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST; ++j) {
    if (!glfwJoystickPresent(j)) continue;
    axes = joystick_axes(j);
    if (!axes.empty()) return true;
  }
  return false;
}

bool read_gamepad(GamepadState& pad) {
  for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST; ++j) {
    GLFWgamepadstate st;
    if (glfwJoystickIsGamepad(j) && glfwGetGamepadState(j, &st)) {
      pad.lean_axis = st.axes[GLFW_GAMEPAD_AXIS_LEFT_X];
      pad.rider_axis = st.axes[GLFW_GAMEPAD_AXIS_LEFT_Y];
      pad.crouch_axis = st.axes[GLFW_GAMEPAD_AXIS_RIGHT_Y];
      pad.throttle_axis = st.axes[GLFW_GAMEPAD_AXIS_RIGHT_TRIGGER];
      pad.brake_axis = st.axes[GLFW_GAMEPAD_AXIS_LEFT_TRIGGER];
      return true;
    }
  }
  return false;
}

// input/gamepad_buttons.hpp numbers the buttons as GLFW does.
static_assert(GLFW_GAMEPAD_BUTTON_A == 0 && GLFW_GAMEPAD_BUTTON_Y == 3 &&
              GLFW_GAMEPAD_BUTTON_LEFT_BUMPER == 4 && GLFW_GAMEPAD_BUTTON_BACK == 6 &&
              GLFW_GAMEPAD_BUTTON_START == 7 && GLFW_GAMEPAD_BUTTON_GUIDE == 8 &&
              GLFW_GAMEPAD_BUTTON_RIGHT_THUMB == 10 && GLFW_GAMEPAD_BUTTON_DPAD_UP == 11 &&
              GLFW_GAMEPAD_BUTTON_DPAD_LEFT == 14 &&
              GLFW_GAMEPAD_BUTTON_LAST + 1 == kGamepadButtons);

bool read_gamepad_buttons(GamepadButtonState& buttons) {
  for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST; ++j) {
    GLFWgamepadstate st;
    if (glfwJoystickIsGamepad(j) && glfwGetGamepadState(j, &st)) {
      for (int b = 0; b < kGamepadButtons; ++b)
        buttons[std::size_t(b)] = st.buttons[b] == GLFW_PRESS;
      return true;
    }
  }
  return false;
}

Controls sample_controls(GLFWwindow* window, ControlsMapper& mapper, const std::string& input,
                         bool unattended, double dt) {
  GamepadState pad;
  std::vector<double> axes;
  if (input == "gamepad" && read_gamepad(pad)) return mapper.from_gamepad(pad);
  if (input == "joystick" && read_joystick(axes)) return mapper.from_joystick(axes);
  if (input == "wheel") {
    // The wheel and, where they are a device of their own, the pedals.
    std::vector<std::string> names(GLFW_JOYSTICK_LAST + 1);
    for (int j = GLFW_JOYSTICK_1; j <= GLFW_JOYSTICK_LAST; ++j)
      if (glfwJoystickPresent(j)) {
        const char* name = glfwGetJoystickName(j);
        names[std::size_t(j)] = name && *name ? name : "joystick";
      }
    const WheelDevices d = choose_wheel_devices(names, mapper.settings());
    if (d.wheel >= 0) {
      std::vector<double> wheel = joystick_axes(d.wheel);
      std::vector<double> pedals = d.pedals == d.wheel ? wheel : joystick_axes(d.pedals);
      return mapper.from_wheel(wheel, pedals);
    }
  }
  if (unattended) {
    Controls c;
    c.throttle = kUnattendedThrottle;
    return c;
  }
  return mapper.from_keys(read_keys(window, mapper.settings()), dt);
}

}  // namespace singletrack::render
