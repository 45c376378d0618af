// The window's own parts: the screenshot and the start menu (inside an ImGui frame).
#pragma once

#include <string>
#include <vector>

#include "app/options.hpp"

namespace singletrack::render {

// The back buffer as a PNG. Throws std::runtime_error if it cannot be written.
void save_screenshot(const std::string& path, int width, int height);

// The start menu: returns true when the player starts a run.
bool draw_menu(Options& o, const std::vector<std::string>& tracks, int width, int height);

}  // namespace singletrack::render
