// The keys overlay (F1): the bindings in force -- content/input.toml or the user's remapped copy
// -- with what each does, and the gamepad's controls. No window system: tested headless.
#pragma once

#include <string>
#include <vector>

#include "input/controls_mapping.hpp"

namespace singletrack::render {

// One line per action: "W / Up            throttle (pedal harder)"; an action bound to no key
// says so.
std::vector<std::string> key_help_lines(const InputSettings& settings);

// The first ride's hint (no settings file yet): the few keys that matter, from the bindings.
std::vector<std::string> first_ride_hint_lines(const InputSettings& settings);

// A key name of content/input.toml as the keyboard shows it: "w" -> "W", "page_up" -> "PgUp".
std::string key_label(const std::string& name);

}  // namespace singletrack::render
