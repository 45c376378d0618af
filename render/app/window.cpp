#include "app/window.hpp"

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <stb_image_write.h>

#include <stdexcept>

#include "gl/context.hpp"
#include "gl/gl.hpp"

namespace singletrack::render {

GLFWwindow* open_window(int width, int height, bool unattended) {
  WindowOptions options;
  options.width = width;
  options.height = height;
  options.resizable = !unattended;
  options.vsync = !unattended;
  return open_gl_window(options);
}

void start_ui(GLFWwindow* window, KeyPresses& presses) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  // The menu answers the keyboard (arrows, space, Enter) and a gamepad (d-pad, A) as well.
  ImGui::GetIO().ConfigFlags |=
      ImGuiConfigFlags_NavEnableKeyboard | ImGuiConfigFlags_NavEnableGamepad;
  ImGui::StyleColorsDark();
  // Our key callback goes in before ImGui's, which chains to it: presses are queued as they
  // come (input/key_presses.hpp), so a tap between two frames is not lost.
  static_assert(KeyPresses::kPress == GLFW_PRESS && KeyPresses::kRepeat == GLFW_REPEAT &&
                KeyPresses::kRelease == GLFW_RELEASE);
  glfwSetWindowUserPointer(window, &presses);
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
    static_cast<KeyPresses*>(glfwGetWindowUserPointer(w))->on_key(key, action);
  });
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330");
}

void close_window(GLFWwindow* window) {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  close_gl_window(window);
}

void save_screenshot(const std::string& path, int width, int height) {
  std::vector<unsigned char> px(std::size_t(width) * std::size_t(height) * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, px.data());
  stbi_flip_vertically_on_write(1);
  if (!stbi_write_png(path.c_str(), width, height, 3, px.data(), width * 3))
    throw std::runtime_error(path + ": cannot write the screenshot");
}

MenuChoice draw_menu(Options& o, const std::vector<std::string>& tracks,
                     const std::vector<std::filesystem::path>& replays,
                     std::filesystem::path& watch, int width, int height) {
  const float scale = float(height) / 720.0f;
  ImGui::GetIO().FontGlobalScale = 1.6f * scale;
  ImGui::SetNextWindowPos(ImVec2(float(width) / 2, float(height) / 2), 0, ImVec2(0.5f, 0.5f));
  ImGui::Begin("Singletrack", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextUnformatted("Vehicle");
  // (The benchmark bicycle is no ride: its knife-edge tyres need 1000+ steps/s, play runs 240.)
  for (const char* v : {"bicycle", "motocross"})
    if (ImGui::RadioButton(v, o.vehicle == v)) o.vehicle = v;
  ImGui::Separator();
  // The stabiliser's assist: the vehicle file's level (0 on the free-steering bicycle, 1 on the
  // motocross, whose bars eq. 3 still sets), or one of the rider's choosing (0: off).
  bool own_assist = o.assist >= 0;
  if (ImGui::Checkbox("Assist of my choosing", &own_assist)) o.assist = own_assist ? 1.0 : -1.0;
  if (own_assist) {
    float level = float(o.assist);
    if (ImGui::SliderFloat("Assist (0 off)", &level, 0.0f, 1.0f, "%.2f")) o.assist = level;
  }
  ImGui::Separator();
  ImGui::TextUnformatted("Track");
  for (const std::string& t : tracks)
    if (ImGui::RadioButton(t.c_str(), o.track == t)) o.track = t;
  ImGui::Separator();
  ImGui::TextUnformatted("Input");
  for (const char* i : {"keyboard", "gamepad", "joystick", "wheel"})
    if (ImGui::RadioButton(i, o.input == i)) o.input = i;
  ImGui::Separator();
  MenuChoice choice = MenuChoice::none;
  if (ImGui::Button("Ride (Enter)") || ImGui::IsKeyPressed(ImGuiKey_Enter))
    choice = MenuChoice::ride;
  ImGui::SameLine();
  if (ImGui::Button("Quit")) choice = MenuChoice::quit;
  ImGui::Separator();
  // The runs kept (F5 in a ride, and every ride left by the menu key), newest first.
  if (replays.empty()) {
    ImGui::TextDisabled("No replays kept yet (F5 in a ride keeps one)");
  } else {
    ImGui::TextUnformatted("Watch a replay");
    for (const std::filesystem::path& r : replays)
      if (ImGui::Button(r.stem().string().c_str())) {
        watch = r;
        choice = MenuChoice::watch;
      }
  }
  ImGui::End();
  return choice;
}

}  // namespace singletrack::render
