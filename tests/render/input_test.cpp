// Devices to controls without a display: keys ramp into analogue values at the configured
// rates, gamepad axes map through the dead zone.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "input/controls_mapping.hpp"
#include "input/key_presses.hpp"
#include "play/run_recording.hpp"
#include "singletrack/content_paths.hpp"
#include "singletrack/error.hpp"
#include "singletrack/simulation.hpp"
#include "test_support.hpp"
#include "ui/hud.hpp"

namespace singletrack::render {
namespace {

// Edge-triggered keys come from the key events: a tap pressed and released between two frames
// fires once in the next frame (sampled once a frame it was never seen down), a held key's
// repeats fire nothing more, and each press is taken by one frame only.
TEST(KeyPresses, ATapInsideOneFrameFiresOnceAndAHeldKeyOnce) {
  constexpr int kF12 = 301, kC = 67;
  KeyPresses keys;
  keys.on_key(kF12, KeyPresses::kPress);  // both inside one poll: a 50 ms tap at 5 fps
  keys.on_key(kF12, KeyPresses::kRelease);
  EXPECT_TRUE(keys.pressed(kF12));
  EXPECT_FALSE(keys.pressed(kC));
  keys.end_frame();
  EXPECT_FALSE(keys.pressed(kF12)) << "one tap, one frame";

  keys.on_key(kC, KeyPresses::kPress);  // held down over several frames
  EXPECT_TRUE(keys.pressed(kC));
  keys.end_frame();
  for (int frame = 0; frame < 5; ++frame) {
    keys.on_key(kC, KeyPresses::kRepeat);
    EXPECT_FALSE(keys.pressed(kC)) << "a held key fires once";
    keys.end_frame();
  }
  keys.on_key(kC, KeyPresses::kRelease);
  keys.on_key(kC, KeyPresses::kPress);  // released and pressed again: a second press
  EXPECT_TRUE(keys.pressed(kC));
}

// The HUD reads the telemetry by column name: each value it shows is the row's under that name,
// whatever the column's place (the body's columns sit after the common ones).
TEST(Hud, TheValuesAreTheTelemetryColumnsByName) {
  Simulation sim(parse_scenario_text(
      "track = \"flat\"\nvehicle = \"motocross\"\nduration_s = 5.0\n[start]\nspeed_mps = 6.0\n"
      "[[input]]\nt = 0.0\nthrottle = 0.6\n",
      "hud.toml"));
  for (int i = 0; i < 240; ++i) sim.step();
  const std::vector<std::string> columns = sim.columns();
  const TelemetryRow row = sim.peek_row();
  HudValues hud;
  set_columns(hud, columns, row);
  const auto at = [&](const std::string& name) {
    const auto it = std::find(columns.begin(), columns.end(), name);
    EXPECT_NE(it, columns.end()) << name;
    return row.values[std::size_t(it - columns.begin())];
  };
  for (const char* name : {"speed_mps", "power_w", "available_power_w", "gear", "engine_rpm",
                           "lean_danger", "fatigue", "t"})
    EXPECT_EQ(hud.v.at(name), at(name)) << name;
  EXPECT_GT(hud.v.at("speed_mps"), 5.0);
  EXPECT_GT(hud.v.at("engine_rpm"), 0.0);
  EXPECT_EQ(hud.v.count("surface"), 0u);  // a text column, not a number
  // peek_row leaves the events to row().
  EXPECT_EQ(sim.row().values, row.values);
}

TEST(Input, AHeldLeanKeyRampsTheTargetAndReleasedItReturns) {
  const InputSettings s = InputSettings::standard();
  ControlsMapper m(s);
  KeyState k;
  k.lean_right = true;
  Controls c;
  for (int i = 0; i < 30; ++i) c = m.from_keys(k, 0.01);  // 0.3 s held
  EXPECT_NEAR(c.lean_deg, std::min(s.max_lean_deg, 0.3 * s.key_lean_rate_deg_s), 1e-9);
  for (int i = 0; i < 200; ++i) c = m.from_keys(k, 0.01);
  EXPECT_NEAR(c.lean_deg, s.max_lean_deg, 1e-9);  // held long: full deflection
  k.lean_right = false;
  for (int i = 0; i < 10; ++i) c = m.from_keys(k, 0.01);
  EXPECT_NEAR(c.lean_deg, s.max_lean_deg - 0.1 * s.key_lean_return_deg_s, 1e-9);
  k.lean_left = true;
  for (int i = 0; i < 300; ++i) c = m.from_keys(k, 0.01);
  EXPECT_NEAR(c.lean_deg, -s.max_lean_deg, 1e-9);
}

TEST(Input, ThrottleAndSeparateBrakesRamp) {
  const InputSettings s = InputSettings::standard();
  ControlsMapper m(s);
  KeyState k;
  k.throttle = true;
  k.front_brake = true;
  Controls c = m.from_keys(k, 0.1);
  EXPECT_NEAR(c.throttle, 0.1 * s.key_throttle_rate_s, 1e-12);
  EXPECT_NEAR(c.brake_front, std::min(1.0, 0.1 * s.key_brake_rate_s), 1e-12);
  EXPECT_EQ(c.brake_rear, 0.0);
  // What a rider feels he has asked for, from how long he has held them.
  EXPECT_EQ(m.key_throttle(), c.throttle);
  EXPECT_EQ(m.key_brake(), c.brake_front);
  k = KeyState{};
  k.brake = true;  // both
  for (int i = 0; i < 20; ++i) c = m.from_keys(k, 0.1);
  EXPECT_EQ(c.brake_front, 1.0);
  EXPECT_EQ(c.brake_rear, 1.0);
  EXPECT_EQ(c.throttle, 0.0);
}

TEST(Input, GamepadAxesMapThroughTheDeadZone) {
  const InputSettings s = InputSettings::standard();
  const ControlsMapper m(s);
  GamepadState p;
  p.lean_axis = s.gamepad_deadzone * 0.5;  // inside the dead zone
  EXPECT_EQ(m.from_gamepad(p).lean_deg, 0.0);
  p.lean_axis = -1.0;
  EXPECT_NEAR(m.from_gamepad(p).lean_deg, -s.max_lean_deg, 1e-12);
  p.lean_axis = 0.5 * (1 + s.gamepad_deadzone);  // halfway past the dead zone
  EXPECT_NEAR(m.from_gamepad(p).lean_deg, 0.5 * s.max_lean_deg, 1e-9);
  p.throttle_axis = 0.0;  // trigger half pressed
  p.brake_axis = 1.0;
  const Controls c = m.from_gamepad(p);
  EXPECT_NEAR(c.throttle, 0.5, 1e-12);
  EXPECT_EQ(c.brake_front, 1.0);
  EXPECT_EQ(c.brake_rear, 1.0);
}

TEST(Input, JoystickTwoAxisModeTurnsUpToItsThreshold) {
  InputSettings s = InputSettings::standard();
  s.joystick_four_axis = false;
  const ControlsMapper m(s);
  std::vector<double> axes(4, 0.0);
  axes[std::size_t(s.joystick_turn_axis)] = 1.0;
  axes[std::size_t(s.joystick_pedal_axis)] =
      s.joystick_invert_pedal ? -1.0 : 1.0;  // pushed forward
  Controls c = m.from_joystick(axes);
  EXPECT_NEAR(c.lean_deg, s.joystick_threshold_deg, 1e-12);  // seed 001 sec. 3.1: 10 deg
  EXPECT_NEAR(c.throttle, 1.0, 1e-12);
  EXPECT_EQ(c.brake_front, 0.0);
  axes[std::size_t(s.joystick_pedal_axis)] = s.joystick_invert_pedal ? 1.0 : -1.0;  // pulled back
  c = m.from_joystick(axes);
  EXPECT_EQ(c.throttle, 0.0);
  EXPECT_NEAR(c.brake_rear, 1.0, 1e-12);
}

TEST(Input, JoystickFourAxisModeAddsTheMinorAxisScaledByTheSlider) {
  InputSettings s = InputSettings::standard();
  s.joystick_four_axis = true;
  s.gamepad_deadzone = 0.0;
  const ControlsMapper m(s);
  std::vector<double> axes(4, 0.0);
  axes[std::size_t(s.joystick_turn_axis)] = 0.5;
  axes[std::size_t(s.joystick_minor_axis)] = -1.0;
  axes[std::size_t(s.joystick_slider_axis)] = -1.0;  // least sensitive
  EXPECT_NEAR(m.from_joystick(axes).lean_deg,
              (0.5 * s.joystick_major_deg - s.joystick_minor_deg) * s.joystick_sensitivity_min,
              1e-12);
  axes[std::size_t(s.joystick_slider_axis)] = 1.0;  // most
  EXPECT_NEAR(m.from_joystick(axes).lean_deg,
              (0.5 * s.joystick_major_deg - s.joystick_minor_deg) * s.joystick_sensitivity_max,
              1e-12);
}

TEST(Input, SteeringWheelGivesOneDegreeForTenAt900And45) {
  InputSettings s = InputSettings::standard();
  s.wheel_rotation_deg = 900;
  s.wheel_threshold_deg = 45;
  const ControlsMapper m(s);
  std::vector<double> axes(3, -1.0);                     // pedals released
  axes[std::size_t(s.wheel_steer_axis)] = 10.0 / 450.0;  // 10 deg of wheel
  const Controls c = m.from_wheel(axes);
  EXPECT_NEAR(c.lean_deg, 1.0, 1e-12);  // seed 001 sec. 3.2
  EXPECT_EQ(c.throttle, 0.0);
  EXPECT_EQ(c.brake_front, 0.0);
}

TEST(Input, TheUserCopyIsWrittenOnFirstRunAndReadAfter) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("singletrack-config-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
  std::filesystem::path path;
  bool written = false;
  InputSettings::user(path, written);
  EXPECT_TRUE(written);
  EXPECT_EQ(path, dir / "singletrack" / "input.toml");
  // Remapped by the user: read back on the next run, not overwritten.
  std::string text;
  {
    std::ifstream in(path);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  text.replace(text.find("max_lean_deg = 35.0"), 19, "max_lean_deg = 20.0");
  std::ofstream(path) << text;
  const InputSettings again = InputSettings::user(path, written);
  EXPECT_FALSE(written);
  EXPECT_EQ(again.max_lean_deg, 20.0);
  std::filesystem::remove_all(dir);
  unsetenv("XDG_CONFIG_HOME");
}

TEST(Input, BadSettingsFileIsAClearError) {
  const auto dir = std::filesystem::temp_directory_path() / "singletrack-input-test";
  std::filesystem::create_directories(dir);
  const auto expect_error = [&](const std::string& from, const std::string& to,
                                const std::string& why) {
    std::string text;
    {
      std::ifstream in(find_content("input.toml").value());
      text.assign(std::istreambuf_iterator<char>(in), {});
    }
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), from.size(), to);
    std::ofstream(dir / "input.toml") << text;
    try {
      InputSettings::load(dir / "input.toml");
      ADD_FAILURE() << "accepted: " << to;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  expect_error("max_lean_deg = 35.0", "max_lean_deg = 500.0", "max_lean_deg");
  expect_error("throttle = [\"w\", \"up\"]", "throttle = [\"w\", \"warp\"]", "keyboard.throttle");
  expect_error("mode = \"2-axis\"", "mode = \"3-axis\"", "joystick.mode");
  expect_error("deadzone = 0.12", "deadzone = nan", "gamepad.deadzone");
  expect_error("screenshot = [\"f12\"]", "screenshot = [\"f13\"]", "hotkeys.screenshot");
  expect_error("camera = [\"c\"]", "camera = \"c\"", "hotkeys.camera");
  expect_error("faster = [\"right_bracket\"]", "", "hotkeys.faster");
  std::filesystem::remove_all(dir);
}

// Play's one-shot actions are bindings like the riding keys: each action has keys the window
// knows, a user's remap is read, and a copy written before [hotkeys] existed gets the shipped
// bindings.
TEST(Input, HotkeysAreBoundInTheSettingsAndRemappable) {
  const InputSettings shipped = InputSettings::standard();
  for (const std::string& action : hotkey_actions()) {
    ASSERT_TRUE(shipped.hotkeys.count(action)) << action;
    EXPECT_FALSE(shipped.hotkeys.at(action).empty()) << action;
  }
  EXPECT_EQ(shipped.hotkeys.at("screenshot"), std::vector<std::string>{"f12"});
  EXPECT_TRUE(known_key("f1") && known_key("f12") && known_key("escape"));
  EXPECT_FALSE(known_key("f0") || known_key("f13") || known_key("f01"));

  const auto dir = std::filesystem::temp_directory_path() / "singletrack-hotkeys-test";
  std::filesystem::create_directories(dir);
  std::string text;
  {
    std::ifstream in(find_content("input.toml").value());
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::string remapped = text;
  const std::string shot = "screenshot = [\"f12\"]";
  remapped.replace(remapped.find(shot), shot.size(), "screenshot = [\"f9\", \"k\"]");
  std::ofstream(dir / "input.toml") << remapped;
  EXPECT_EQ(InputSettings::load(dir / "input.toml").hotkeys.at("screenshot"),
            (std::vector<std::string>{"f9", "k"}));
  // An old copy without the table.
  std::string old = text;
  old.erase(old.find("[hotkeys]"), old.find("[gamepad]") - old.find("[hotkeys]"));
  std::ofstream(dir / "input.toml", std::ios::trunc) << old;
  EXPECT_EQ(InputSettings::load(dir / "input.toml").hotkeys, shipped.hotkeys);
  std::filesystem::remove_all(dir);
}

// The crouch: a held key gets the rider down at crouch_rate_per_s and released brings him up;
// on a gamepad the right stick pulled back crouches (pushed forward does nothing); a user's copy
// written before the key existed rides with the shipped binding.
TEST(Input, TheCrouchKeyRampsDownAndUpAndTheRightStickBackCrouches) {
  const InputSettings s = InputSettings::standard();
  ASSERT_EQ(s.keys.at("crouch"), std::vector<std::string>{"space"});
  ControlsMapper m(s);
  KeyState k;
  k.crouch = true;
  const double dt = 0.05;
  EXPECT_NEAR(m.from_keys(k, dt).crouch, s.crouch_rate_s * dt, 1e-12);
  Controls c;
  for (int i = 0; i < 100; ++i) c = m.from_keys(k, dt);
  EXPECT_EQ(c.crouch, 1.0);
  k.crouch = false;
  EXPECT_NEAR(m.from_keys(k, dt).crouch, 1.0 - s.crouch_rate_s * dt, 1e-12);

  GamepadState pad;
  pad.crouch_axis = 1.0;  // pulled fully back (GLFW's y points down)
  EXPECT_EQ(m.from_gamepad(pad).crouch, 1.0);
  pad.crouch_axis = 0.5 * s.gamepad_deadzone;
  EXPECT_EQ(m.from_gamepad(pad).crouch, 0.0) << "inside the dead zone";
  pad.crouch_axis = -1.0;
  EXPECT_EQ(m.from_gamepad(pad).crouch, 0.0) << "pushed forward";

  const auto dir = std::filesystem::temp_directory_path() / "singletrack-crouch-test";
  std::filesystem::create_directories(dir);
  std::string text;
  {
    std::ifstream in(find_content("input.toml").value());
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto erase_line = [](std::string& t, const std::string& start) {
    const auto at = t.find(start);
    ASSERT_NE(at, std::string::npos) << start;
    t.erase(at, t.find('\n', at) + 1 - at);
  };
  std::string old = text;
  erase_line(old, "crouch = ");
  erase_line(old, "crouch_rate_per_s = ");
  std::ofstream(dir / "input.toml") << old;
  const InputSettings loaded = InputSettings::load(dir / "input.toml");
  EXPECT_EQ(loaded.keys.at("crouch"), s.keys.at("crouch"));
  EXPECT_EQ(loaded.crouch_rate_s, s.crouch_rate_s);
  std::string bad = text;
  bad.replace(bad.find("crouch = [\"space\"]"), 18, "crouch = [\"nope\"]");
  std::ofstream(dir / "input.toml", std::ios::trunc) << bad;
  try {
    InputSettings::load(dir / "input.toml");
    ADD_FAILURE() << "an unknown key name loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("crouch"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace singletrack::render

// --- Play's recordings (render/play/run_recording): kept runs, watching, the ghost ---------

namespace singletrack::render {
namespace {

Replay record_laps(double duration_s, Simulation** out = nullptr) {
  static std::unique_ptr<Simulation> sim;
  sim = std::make_unique<Simulation>(parse_scenario_text(
      "track = \"velodrome\"\nvehicle = \"bicycle\"\nduration_s = " + std::to_string(duration_s) +
          "\n[start]\nspeed_mps = 10.0\n[autopilot]\nspeed_mps = 14.0\nfatigue_budget = 0.3\n",
      "play"));
  ReplayRecorder rec;
  rec.begin(*sim);
  while (!sim->done()) {
    sim->step();
    rec.after_step(*sim);
  }
  if (out) *out = sim.get();
  return rec.replay();
}

TEST(RunRecording, KeepsTheLastRunsAndFindsTheNewest) {
  test::TempDir dir;
  const Replay r = record_laps(0.5);
  for (int i = 0; i < 5; ++i)
    store_replay(r, dir.path(), "2026121" + std::to_string(i) + "-000000", 3);
  const auto again = store_replay(r, dir.path(), "20261214-000000", 3);  // same stamp: a number
  EXPECT_EQ(again.filename().string(), "run-20261214-000000-2.replay");
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names,
            (std::vector<std::string>{"run-20261213-000000.replay", "run-20261214-000000-2.replay",
                                      "run-20261214-000000.replay"}));
  ASSERT_TRUE(latest_replay(dir.path()));
  EXPECT_EQ(latest_replay(dir.path())->filename().string(), "run-20261214-000000.replay");
  EXPECT_FALSE(latest_replay(dir / "none"));
  EXPECT_EQ(load_replay(again).steps, r.steps);
}

// Watching: any time reached by playing, by scrubbing forwards or back, at any rate, is the
// recorded state there (the state hash is the same).
TEST(RunRecording, WatchingReachesTheRecordedStateAtAnyTime) {
  Simulation* recorded = nullptr;
  const Replay r = record_laps(6.0, &recorded);
  const std::uint64_t end_hash = recorded->state_hash();
  ReplayPlayer player(r, "watch.replay");
  for (const std::string& m : player.mismatches()) ADD_FAILURE() << m;
  EXPECT_DOUBLE_EQ(player.duration_s(), 6.0);
  player.rate = 0.5;
  for (int i = 0; i < 60; ++i) player.advance(1.0 / 60);  // 1 s of slow motion: 0.5 s
  EXPECT_NEAR(player.time_s(), 0.5, 1.0 / 240);
  player.paused = true;
  EXPECT_EQ(player.advance(1.0), 0);
  player.paused = false;
  player.seek(5.0);
  const std::uint64_t at5 = player.simulation().state_hash();
  player.seek(2.0);  // back: a fresh world re-simulated
  EXPECT_NEAR(player.time_s(), 2.0, 1e-9);
  player.seek(5.0);
  EXPECT_EQ(player.simulation().state_hash(), at5);
  player.rate = 4.0;
  while (!player.at_end()) player.advance(1.0 / 60);
  EXPECT_EQ(player.simulation().state_hash(), end_hash);
  player.seek(100.0);  // clamped to the end
  EXPECT_TRUE(player.at_end());
}

// The ghost: after a lap the best lap's poses are there to race, at the lap time asked.
TEST(RunRecording, TheBestLapBecomesTheGhost) {
  Simulation sim(parse_scenario_text(
      "track = \"velodrome\"\nvehicle = \"bicycle\"\nduration_s = 80.0\n[start]\nspeed_mps = "
      "10.0\n[autopilot]\nspeed_mps = 14.0\nfatigue_budget = 0.3\n",
      "play"));
  GhostRecorder ghost(4);
  while (!sim.done() && sim.laps().state().laps < 1) {
    sim.step();
    ghost.after_step(sim);
    if (sim.laps().state().laps == 0) {
      EXPECT_FALSE(ghost.has_ghost());
    }
  }
  ASSERT_TRUE(ghost.has_ghost());
  EXPECT_DOUBLE_EQ(ghost.ghost_lap_s(), sim.laps().state().best_lap_s);
  const auto start = ghost.pose_at(0.0), mid = ghost.pose_at(ghost.ghost_lap_s() / 2);
  ASSERT_TRUE(start && mid);
  EXPECT_GT(std::hypot(mid->frame.position.x - start->frame.position.x,
                       mid->frame.position.y - start->frame.position.y),
            50.0);                                         // half a lap on
  EXPECT_FALSE(ghost.pose_at(ghost.ghost_lap_s() + 1.0));  // past its lap: none
}

}  // namespace
}  // namespace singletrack::render
