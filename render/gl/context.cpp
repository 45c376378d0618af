#include "gl/context.hpp"

#include <stdexcept>

#include "gl/gl.hpp"

namespace singletrack::render {

namespace {
int open_windows = 0;  // GLFW is initialised while any window is open
}

GLFWwindow* open_gl_window(const WindowOptions& options) {
  if (open_windows == 0 && !glfwInit())
    throw std::runtime_error("GLFW cannot start (no display? run under Xvfb)");
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, options.resizable ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  GLFWwindow* window =
      glfwCreateWindow(options.width, options.height, "Singletrack", nullptr, nullptr);
  if (!window) {
    if (open_windows == 0) glfwTerminate();
    throw std::runtime_error("cannot open an OpenGL 3.3 core window");
  }
  ++open_windows;
  glfwMakeContextCurrent(window);
  glewExperimental = GL_TRUE;
  if (glewInit() != GLEW_OK) {
    close_gl_window(window);
    throw std::runtime_error("GLEW cannot load OpenGL");
  }
  glGetError();  // GLEW's init may leave one behind
  glfwSwapInterval(options.vsync ? 1 : 0);
  return window;
}

void close_gl_window(GLFWwindow* window) {
  glfwDestroyWindow(window);
  if (--open_windows == 0) glfwTerminate();
}

}  // namespace singletrack::render
