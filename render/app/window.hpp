// The window (init and close): GLFW's OpenGL 3.3 core window, GLEW, Dear ImGui with our key
// callback ahead of its own; the screenshot and the start menu (inside an ImGui frame).
#pragma once

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/options.hpp"
#include "input/key_presses.hpp"

namespace singletrack::render {

// Opens the window and loads OpenGL (vsync off and a fixed size when unattended). Throws
// std::runtime_error without a display or OpenGL 3.3.
GLFWwindow* open_window(int width, int height, bool unattended);
// Dear ImGui on the window; key presses are queued into `presses` (which must outlive the
// window) before ImGui sees them.
void start_ui(GLFWwindow* window, KeyPresses& presses);
void close_window(GLFWwindow* window);

// The back buffer as a PNG. Throws std::runtime_error if it cannot be written.
void save_screenshot(const std::string& path, int width, int height);

// The start menu's answer this frame.
enum class MenuChoice { none, ride, watch, quit };
// The start menu: the vehicle, assist, track and input of a ride, the replays kept (newest
// first) to watch, and quit. With MenuChoice::watch, `watch` is the replay chosen.
MenuChoice draw_menu(Options& o, const std::vector<std::string>& tracks,
                     const std::vector<std::filesystem::path>& replays,
                     std::filesystem::path& watch, int width, int height);

}  // namespace singletrack::render
