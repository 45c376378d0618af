// Gamepads and wheels without a device: the buttons' names and presses found from polled state,
// [gamepad.buttons] bindings and their errors, the F1 help's buttons, the gamecontrollerdb.txt
// files found and handed to GLFW, a wheel with pedals on a second device, and the start menu's
// list of kept replays.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "input/controls_mapping.hpp"
#include "input/gamepad_buttons.hpp"
#include "input/gamepad_mappings.hpp"
#include "input/key_help.hpp"
#include "play/run_recording.hpp"
#include "singletrack/content_paths.hpp"
#include "singletrack/error.hpp"
#include "test_support.hpp"

namespace singletrack::render {
namespace {

std::string shipped_input_text() {
  std::ifstream in(find_content("input.toml").value());
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(GamepadButtons, NamesFollowGlfwsLayoutAndPressesAreEdges) {
  EXPECT_EQ(gamepad_button_names().size(), std::size_t(kGamepadButtons));
  EXPECT_EQ(gamepad_button("a"), 0);
  EXPECT_EQ(gamepad_button("left_bumper"), 4);
  EXPECT_EQ(gamepad_button("start"), 7);
  EXPECT_EQ(gamepad_button("dpad_left"), 14);
  EXPECT_FALSE(gamepad_button("turbo"));
  EXPECT_EQ(gamepad_button_label("right_bumper"), "RB");

  ButtonPresses presses;
  GamepadButtonState held{};
  held[7] = true;  // Start already held when the pad is first seen: not a press
  presses.update(held);
  EXPECT_FALSE(presses.any());
  held[7] = false;
  presses.update(held);
  held[5] = true;  // RB goes down: one press ...
  presses.update(held);
  EXPECT_TRUE(presses.pressed(5));
  EXPECT_FALSE(presses.pressed(4));
  presses.update(held);  // ... held over the next polls: no more
  EXPECT_FALSE(presses.pressed(5));
  held[5] = false;
  presses.update(held);
  held[5] = true;
  presses.update(held);
  EXPECT_TRUE(presses.pressed(5)) << "pressed again";
  presses.lost();  // unplugged
  EXPECT_FALSE(presses.any());
  presses.update(held);  // plugged back with RB held: not a press
  EXPECT_FALSE(presses.pressed(5));
}

// Every one-shot action has a [gamepad.buttons] list; the shipped pad has the gears on the
// bumpers, reset and camera on X and Y, pause on Start; the F1 help shows them; a remap is read,
// a bad button name is an error naming it, and a copy from before the table gets the shipped one.
TEST(GamepadButtons, BoundInTheSettingsShownInHelpAndChecked) {
  const InputSettings shipped = InputSettings::standard();
  for (const std::string& action : hotkey_actions())
    EXPECT_TRUE(shipped.gamepad_buttons.count(action)) << action;
  EXPECT_EQ(shipped.gamepad_buttons.at("gear_up"), std::vector<std::string>{"right_bumper"});
  EXPECT_EQ(shipped.gamepad_buttons.at("gear_down"), std::vector<std::string>{"left_bumper"});
  EXPECT_EQ(shipped.gamepad_buttons.at("reset"), std::vector<std::string>{"x"});
  EXPECT_EQ(shipped.gamepad_buttons.at("camera"), std::vector<std::string>{"y"});
  EXPECT_EQ(shipped.gamepad_buttons.at("pause"), std::vector<std::string>{"start"});
  const auto has_line = [](const std::vector<std::string>& lines, const std::string& start,
                           const std::string& what) {
    for (const std::string& l : lines)
      if (l.rfind(start, 0) == 0 && l.find(what) != std::string::npos) return true;
    return false;
  };
  const auto help = key_help_lines(shipped);
  EXPECT_TRUE(has_line(help, "RB", "gear up"));
  EXPECT_TRUE(has_line(help, "Start", "pause"));

  test::TempDir dir;
  const std::string text = shipped_input_text();
  const std::string table = "[gamepad.buttons]";
  const std::size_t at = text.find(table);
  ASSERT_NE(at, std::string::npos);
  std::string remapped = text;
  const std::string camera = "camera = [\"y\"]";
  remapped.replace(remapped.find(camera, at), camera.size(), "camera = [\"b\", \"dpad_up\"]");
  std::ofstream(dir / "input.toml") << remapped;
  const InputSettings mine = InputSettings::load(dir / "input.toml");
  EXPECT_EQ(mine.gamepad_buttons.at("camera"), (std::vector<std::string>{"b", "dpad_up"}));
  EXPECT_TRUE(has_line(key_help_lines(mine), "B / D-pad up", "camera"));

  std::string bad = text;
  bad.replace(bad.find(camera, at), camera.size(), "camera = [\"turbo\"]");
  std::ofstream(dir / "input.toml", std::ios::trunc) << bad;
  try {
    InputSettings::load(dir / "input.toml");
    FAIL() << "a button that is not one was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "gamepad.buttons.camera") << e.what();
    EXPECT_EQ(e.file(), (dir / "input.toml").string());
  }
  std::string old = text;
  old.erase(at, old.find("[joystick]") - at);
  old.insert(at, "\n");
  std::ofstream(dir / "input.toml", std::ios::trunc) << old;
  EXPECT_EQ(InputSettings::load(dir / "input.toml").gamepad_buttons, shipped.gamepad_buttons);
}

// A user's gamecontrollerdb.txt in a content folder and in the settings folder, in that order
// (the later one wins for a pad both map); a file GLFW refuses, or one too large to be
// mappings, is reported by name and the rest still load.
TEST(GamepadMappings, FilesOnTheContentPathAndInTheSettingsFolderAreHandedOver) {
  test::TempDir content, settings;
  std::ofstream(content / "gamecontrollerdb.txt") << "content mapping\n";
  std::ofstream(settings / "gamecontrollerdb.txt") << "settings mapping\n";
  setenv("SINGLETRACK_CONTENT_PATH", content.path().c_str(), 1);
  const auto files = gamepad_mapping_files(settings.path());
  unsetenv("SINGLETRACK_CONTENT_PATH");
  ASSERT_GE(files.size(), 2u);
  EXPECT_EQ(files.front(), content / "gamecontrollerdb.txt");
  EXPECT_EQ(files.back(), settings / "gamecontrollerdb.txt");

  std::vector<std::string> handed;
  auto messages = load_gamepad_mappings(files, [&](const std::string& text) {
    handed.push_back(text);
    return text != "content mapping\n";  // GLFW refuses the first
  });
  EXPECT_EQ(handed.back(), "settings mapping\n");
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_NE(messages[0].find((content / "gamecontrollerdb.txt").string()), std::string::npos);
  EXPECT_NE(messages[0].find("refused"), std::string::npos);

  {
    std::ofstream huge(settings / "gamecontrollerdb.txt", std::ios::binary | std::ios::trunc);
    huge.seekp((5 << 20) - 1);
    huge.put('\n');
  }
  handed.clear();
  messages = load_gamepad_mappings({settings / "gamecontrollerdb.txt", settings / "missing.txt"},
                                   [&](const std::string& text) {
                                     handed.push_back(text);
                                     return true;
                                   });
  EXPECT_TRUE(handed.empty());
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_NE(messages[0].find("too large"), std::string::npos);
  EXPECT_NE(messages[1].find("missing.txt"), std::string::npos);
}

// A wheel and pedals that are two USB devices: each found by a part of its name; the throttle
// and brake come from the pedals' axes; pedals not plugged in are released.
TEST(Wheel, PedalsMayBeASecondDevice) {
  InputSettings s = InputSettings::standard();
  const std::vector<std::string> names = {"", "Logitech G29 Driving Force Racing Wheel", "",
                                          "Heusinkveld Sim Pedals Sprint"};
  WheelDevices d = choose_wheel_devices(names, s);  // defaults: the first, its own pedals
  EXPECT_EQ(d.wheel, 1);
  EXPECT_EQ(d.pedals, 1);
  s.wheel_device = "g29";
  s.pedals_device = "PEDALS";
  d = choose_wheel_devices(names, s);
  EXPECT_EQ(d.wheel, 1);
  EXPECT_EQ(d.pedals, 3);
  s.pedals_device = "fanatec";
  EXPECT_EQ(choose_wheel_devices(names, s).pedals, -1);

  const ControlsMapper mapper(s);
  // Wheel a quarter of its half rotation right; its own pedal axes pressed, the pedals' not.
  const std::vector<double> wheel = {0.25, 1.0, 1.0};
  const std::vector<double> pedals = {0.0, 0.0, -1.0};  // throttle half, brake released
  const Controls c = mapper.from_wheel(wheel, pedals);
  EXPECT_NEAR(c.lean_deg, 0.25 * s.wheel_threshold_deg, 1e-12);
  EXPECT_NEAR(c.throttle, 0.5, 1e-12);
  EXPECT_NEAR(c.brake_front, 0.0, 1e-12);
  const Controls none = mapper.from_wheel(wheel, {});
  EXPECT_EQ(none.throttle, 0.0);
  EXPECT_EQ(none.brake_front, 0.0);
  EXPECT_NEAR(none.lean_deg, c.lean_deg, 1e-12);

  test::TempDir dir;
  std::string text = shipped_input_text();
  text.replace(text.find("pedals_device = \"\""), 18, "pedals_device = 3");
  std::ofstream(dir / "input.toml") << text;
  EXPECT_THROW(InputSettings::load(dir / "input.toml"), InputError);
}

// The start menu lists the last ten runs kept, newest first.
TEST(RunRecording, TheMenuListsTheLastTenNewestFirst) {
  test::TempDir dir;
  for (int day = 10; day < 22; ++day)
    std::ofstream(dir / ("run-202612" + std::to_string(day) + "-120000.replay")) << "x";
  std::ofstream(dir / "notes.txt") << "not a run";
  const auto recent = recent_replays(dir.path());
  ASSERT_EQ(recent.size(), 10u);
  EXPECT_EQ(recent.front().filename().string(), "run-20261221-120000.replay");
  EXPECT_EQ(recent.back().filename().string(), "run-20261212-120000.replay");
  EXPECT_EQ(recent_replays(dir.path(), 3).size(), 3u);
  EXPECT_TRUE(recent_replays(dir / "none").empty());
}

}  // namespace
}  // namespace singletrack::render
