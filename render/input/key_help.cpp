#include "input/key_help.hpp"

#include <cctype>
#include <map>
#include <utility>

#include "input/gamepad_buttons.hpp"

namespace singletrack::render {

namespace {

// What each action does, in the order the overlay lists them: riding first, then play's keys.
const std::vector<std::pair<std::string, std::string>> kRiding = {
    {"throttle", "throttle (the bicycle: pedal harder)"},
    {"brake", "both brakes"},
    {"front_brake", "front brake"},
    {"rear_brake", "rear brake"},
    {"lean_left", "lean left (the bars countersteer for you)"},
    {"lean_right", "lean right"},
    {"rider_back", "rider's weight back"},
    {"rider_forward", "rider's weight forward"},
    {"crouch", "crouch low (less drag: the bicycle ~10 % faster for the same power)"},
};
const std::vector<std::pair<std::string, std::string>> kPlay = {
    {"gear_up", "gear up (1-5 pick one, 0 automatic)"},
    {"gear_down", "gear down"},
    {"camera", "camera: chase / first person / orbit (mouse drag)"},
    {"reset", "back to the last checkpoint"},
    {"pause", "pause"},
    {"debug_overlay", "debug overlay: contacts, forces, torques, graphs (also Shift+D)"},
    {"tuning", "tuning panel"},
    {"keep_run", "keep this run as a replay"},
    {"watch_last", "watch the last kept replay"},
    {"screenshot", "screenshot (PNG)"},
    {"help", "this help"},
    {"menu", "back to the menu (quit when started with options)"},
    {"seek_back", "replay: 5 s back"},
    {"seek_forward", "replay: 5 s on"},
    {"restart", "replay: from the start"},
    {"slower", "replay: half the speed"},
    {"faster", "replay: twice the speed"},
};

std::string keys_of(const std::map<std::string, std::vector<std::string>>& bindings,
                    const std::string& action) {
  const auto it = bindings.find(action);
  if (it == bindings.end() || it->second.empty()) return "(no key)";
  std::string out;
  for (const std::string& k : it->second) out += (out.empty() ? "" : " / ") + key_label(k);
  return out;
}

std::string buttons_of(const InputSettings& s, const std::string& action) {
  const auto it = s.gamepad_buttons.find(action);
  if (it == s.gamepad_buttons.end() || it->second.empty()) return "";
  std::string out;
  for (const std::string& b : it->second)
    out += (out.empty() ? "" : " / ") + gamepad_button_label(b);
  return out;
}

std::string line(const std::string& keys, const std::string& what) {
  constexpr std::size_t kColumn = 18;
  return keys + std::string(keys.size() < kColumn ? kColumn - keys.size() : 1, ' ') + what;
}

}  // namespace

std::string key_label(const std::string& name) {
  static const std::map<std::string, std::string> kNames = {{"up", "Up"},
                                                            {"down", "Down"},
                                                            {"left", "Left"},
                                                            {"right", "Right"},
                                                            {"space", "Space"},
                                                            {"enter", "Enter"},
                                                            {"escape", "Esc"},
                                                            {"tab", "Tab"},
                                                            {"backspace", "Backspace"},
                                                            {"page_up", "PgUp"},
                                                            {"page_down", "PgDn"},
                                                            {"home", "Home"},
                                                            {"end", "End"},
                                                            {"insert", "Ins"},
                                                            {"delete", "Del"},
                                                            {"left_bracket", "["},
                                                            {"right_bracket", "]"},
                                                            {"left_shift", "Left Shift"},
                                                            {"right_shift", "Right Shift"},
                                                            {"left_control", "Left Ctrl"},
                                                            {"right_control", "Right Ctrl"}};
  if (const auto it = kNames.find(name); it != kNames.end()) return it->second;
  std::string out = name;
  for (char& c : out) c = char(std::toupper(static_cast<unsigned char>(c)));
  return out;  // letters, digits, F1-F12
}

std::vector<std::string> first_ride_hint_lines(const InputSettings& s) {
  return {"Welcome to Singletrack.",
          keys_of(s.keys, "throttle") + ": throttle    " + keys_of(s.keys, "brake") + ": brake",
          keys_of(s.keys, "lean_left") + " and " + keys_of(s.keys, "lean_right") +
              ": lean -- leaning steers: the bike turns the way it leans,",
          "  and the rider countersteers into the lean for you.",
          keys_of(s.hotkeys, "help") + ": every key    " + keys_of(s.hotkeys, "reset") +
              ": back to the last checkpoint",
          "Press any key to ride."};
}

std::vector<std::string> key_help_lines(const InputSettings& s) {
  std::vector<std::string> out = {"Keyboard (your input.toml):"};
  for (const auto& [action, what] : kRiding) out.push_back(line(keys_of(s.keys, action), what));
  for (const auto& [action, what] : kPlay) out.push_back(line(keys_of(s.hotkeys, action), what));
  out.push_back("");
  out.push_back("Gamepad (your input.toml's [gamepad.buttons]):");
  out.push_back(line("left stick x", "lean left / right"));
  out.push_back(line("left stick y", "rider's weight forward / back"));
  out.push_back(line("right stick back", "crouch low"));
  out.push_back(line("right trigger", "throttle"));
  out.push_back(line("left trigger", "both brakes"));
  for (const auto& [action, what] : kPlay)
    if (const std::string buttons = buttons_of(s, action); !buttons.empty())
      out.push_back(line(buttons, what));
  out.push_back("");
  out.push_back("Leaning steers: hold a lean key and the bike leans and turns that way.");
  return out;
}

}  // namespace singletrack::render
