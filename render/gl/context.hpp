// A GLFW window with an OpenGL 3.3 core context, current on this thread, and GLEW loaded: the
// player's window, or a hidden one that only holds the context (offscreen drawing).
#pragma once

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace singletrack::render {

struct WindowOptions {
  int width = 1280, height = 720;
  bool visible = true;
  bool resizable = true;
  bool vsync = true;
};

// Throws std::runtime_error without a display or OpenGL 3.3. Every window opened is closed
// with close_gl_window (GLFW itself ends with the last one).
GLFWwindow* open_gl_window(const WindowOptions& options);
void close_gl_window(GLFWwindow* window);

}  // namespace singletrack::render
