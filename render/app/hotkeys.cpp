#include "app/hotkeys.hpp"

#include <algorithm>

#include "app/devices.hpp"
#include "singletrack/error.hpp"

namespace singletrack::render {

namespace {
constexpr double kScrubS = 5.0;           // a replay's seek_back / seek_forward jump, s
constexpr double kMinReplayRate = 0.125;  // slowest slow motion
constexpr double kMaxReplayRate = 4.0;    // fastest fast forward
}  // namespace

bool Hotkeys::action(const char* name) const {
  const auto it = settings_.hotkeys.find(name);
  if (it == settings_.hotkeys.end()) return false;
  for (const std::string& key : it->second)
    if (presses_.pressed(glfw_key(key))) return true;
  if (const auto b = settings_.gamepad_buttons.find(name); b != settings_.gamepad_buttons.end())
    for (const std::string& button : b->second)
      if (buttons_.pressed(*gamepad_button(button))) return true;
  return false;
}

AfterHotkeys ride_hotkeys(const Hotkeys& keys, GLFWwindow* window, const Options& o,
                          std::optional<Session>& session, Camera& camera, PlayFlags& flags,
                          double now, bool& screenshot) {
  Session& s = *session;
  if (keys.action("menu")) {
    if (o.menu) {
      flags.message = keep_run(s);
      flags.message_until = now + 5;
      session.reset();
      return AfterHotkeys::new_frame;
    }
    glfwSetWindowShouldClose(window, 1);
  }
  if (keys.action("pause")) flags.paused = !flags.paused;
  if (s.player) {
    // Watching: pause, scrub 5 s, slow motion and fast forward, restart.
    s.player->paused = flags.paused;
    if (keys.action("seek_back")) s.player->seek(s.player->time_s() - kScrubS);
    if (keys.action("seek_forward")) s.player->seek(s.player->time_s() + kScrubS);
    if (keys.action("restart")) s.player->seek(0);
    if (keys.action("slower")) s.player->rate = std::max(kMinReplayRate, s.player->rate / 2);
    if (keys.action("faster")) s.player->rate = std::min(kMaxReplayRate, s.player->rate * 2);
  } else {
    if (keys.action("keep_run")) {
      flags.message = keep_run(s);
      flags.message_until = now + 5;
    }
    if (keys.action("watch_last")) {
      // Watch the last run kept (F5 keeps the one in progress first).
      if (const auto newest = latest_replay(replay_folder())) {
        Options watch = o;
        watch.replay = newest->string();
        try {
          session = start_session(watch);
        } catch (const InputError& e) {
          flags.message = e.what();
          flags.message_until = now + 5;
        }
        return AfterHotkeys::new_frame;
      }
      flags.message = "no replay kept yet (F5 keeps this run)";
      flags.message_until = now + 5;
    }
  }
  if (keys.action("tuning")) flags.tuning = !flags.tuning;
  if (keys.action("help")) flags.help = !flags.help;
  // D leans right in WASD: the overlay is Shift+D (or F3).
  const bool shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                     glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  if ((keys.pressed(GLFW_KEY_D) && shift) || keys.action("debug_overlay"))
    flags.debug = !flags.debug;
  if (keys.action("camera")) camera.cycle();
  if (keys.action("reset") && !s.player) {
    s.sim().reset_to_checkpoint();
    s.recorder.after_reset(s.sim());
    s.ghost.restart_lap();
    s.previous = s.current = s.sim().body().pose();
  }
  int& gear = s.gear;
  for (int g = 0; g <= 5; ++g)
    if (keys.pressed(GLFW_KEY_0 + g)) gear = g;
  if (keys.action("gear_up")) gear = std::min(gear + 1, 5);
  if (keys.action("gear_down")) gear = std::max(gear - 1, 0);
  screenshot = keys.action("screenshot");
  return AfterHotkeys::draw;
}

}  // namespace singletrack::render
