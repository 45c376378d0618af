// Play's one-shot actions (menu, pause, help, tuning, debug overlay, camera, reset, keep the
// run, watch the last, gears, screenshot, the replay's transport): the key presses queued
// since the last frame (input/key_presses.hpp) through the [hotkeys] bindings of the input
// settings, and what each does to the session and the frame's flags.
#pragma once

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <optional>
#include <string>

#include "app/options.hpp"
#include "app/session.hpp"
#include "input/controls_mapping.hpp"
#include "input/gamepad_buttons.hpp"
#include "input/key_presses.hpp"
#include "ui/camera.hpp"

namespace singletrack::render {

class Hotkeys {
 public:
  Hotkeys(const KeyPresses& presses, const ButtonPresses& buttons, const InputSettings& settings)
      : presses_(presses), buttons_(buttons), settings_(settings) {}
  // Any key or gamepad button bound to the action was pressed since the last frame.
  bool action(const char* name) const;
  // The GLFW key was pressed since the last frame (the digit keys' gears, Shift+D).
  bool pressed(int glfw_key) const { return presses_.pressed(glfw_key); }

 private:
  const KeyPresses& presses_;
  const ButtonPresses& buttons_;
  const InputSettings& settings_;
};

// What play shows beside the run, toggled by the hotkeys.
struct PlayFlags {
  bool paused = false, help = false, debug = false, tuning = false;
  std::string message;  // a line for the player, until message_until (glfwGetTime's clock)
  double message_until = 0;
};

enum class AfterHotkeys {
  draw,       // go on with this frame
  new_frame,  // the session was left or replaced: start the next frame
};

// The riding session's hotkeys for this frame; `screenshot` says whether one was asked for.
AfterHotkeys ride_hotkeys(const Hotkeys& keys, GLFWwindow* window, const Options& o,
                          std::optional<Session>& session, Camera& camera, PlayFlags& flags,
                          double now, bool& screenshot);

}  // namespace singletrack::render
