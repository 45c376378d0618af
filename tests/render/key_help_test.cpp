// The keys overlay (F1) and the first ride's hint list the bindings in force: the shipped
// content/input.toml, or a remapped copy -- not a fixed text.
#include "input/key_help.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace singletrack::render {
namespace {

bool has_line(const std::vector<std::string>& lines, const std::string& start,
              const std::string& part) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) {
    return l.rfind(start, 0) == 0 && l.find(part) != std::string::npos;
  });
}

TEST(KeyHelp, TheOverlayListsTheShippedBindings) {
  const InputSettings s = InputSettings::standard();
  const auto lines = key_help_lines(s);
  EXPECT_TRUE(has_line(lines, "W / Up", "throttle"));
  EXPECT_TRUE(has_line(lines, "A / Left", "lean left"));
  EXPECT_TRUE(has_line(lines, "Esc", "back to the menu"));  // Esc is the menu, not quit
  EXPECT_TRUE(has_line(lines, "PgUp", "gear up"));
  EXPECT_TRUE(has_line(lines, "[", "half the speed"));
  EXPECT_TRUE(has_line(lines, "right trigger", "throttle"));  // the gamepad's too
  // Every hotkey action has its line.
  for (const std::string& action : hotkey_actions()) {
    const auto it = s.hotkeys.find(action);
    ASSERT_NE(it, s.hotkeys.end()) << action;
    EXPECT_TRUE(has_line(lines, key_label(it->second.front()), "")) << action;
  }
}

TEST(KeyHelp, ARemappedKeyShowsAsRemapped) {
  InputSettings s = InputSettings::standard();
  s.keys["throttle"] = {"i"};
  s.keys["lean_left"] = {"j", "left"};
  s.hotkeys["reset"] = {"backspace"};
  s.hotkeys["pause"] = {};
  const auto lines = key_help_lines(s);
  EXPECT_TRUE(has_line(lines, "I ", "throttle"));
  EXPECT_FALSE(has_line(lines, "W / Up", "throttle"));
  EXPECT_TRUE(has_line(lines, "J / Left", "lean left"));
  EXPECT_TRUE(has_line(lines, "Backspace", "last checkpoint"));
  EXPECT_TRUE(has_line(lines, "(no key)", "pause"));
  const auto hint = first_ride_hint_lines(s);
  EXPECT_TRUE(has_line(hint, "I: throttle", ""));
  EXPECT_TRUE(has_line(hint, "J / Left and D / Right: lean", "leaning steers"));
  EXPECT_TRUE(has_line(hint, "F1: every key", "Backspace"));
}

TEST(KeyHelp, KeyLabels) {
  EXPECT_EQ(key_label("w"), "W");
  EXPECT_EQ(key_label("f12"), "F12");
  EXPECT_EQ(key_label("page_down"), "PgDn");
  EXPECT_EQ(key_label("escape"), "Esc");
  EXPECT_EQ(key_label("7"), "7");
}

}  // namespace
}  // namespace singletrack::render
