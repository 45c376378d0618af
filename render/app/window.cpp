#include "app/window.hpp"

#include <imgui.h>
#include <stb_image_write.h>

#include <stdexcept>

#include "gl/gl.hpp"

namespace singletrack::render {

void save_screenshot(const std::string& path, int width, int height) {
  std::vector<unsigned char> px(std::size_t(width) * std::size_t(height) * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, px.data());
  stbi_flip_vertically_on_write(1);
  if (!stbi_write_png(path.c_str(), width, height, 3, px.data(), width * 3))
    throw std::runtime_error(path + ": cannot write the screenshot");
}

bool draw_menu(Options& o, const std::vector<std::string>& tracks, int width, int height) {
  const float scale = float(height) / 720.0f;
  ImGui::GetIO().FontGlobalScale = 1.6f * scale;
  ImGui::SetNextWindowPos(ImVec2(float(width) / 2, float(height) / 2), 0, ImVec2(0.5f, 0.5f));
  ImGui::Begin("Singletrack", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  ImGui::TextUnformatted("Vehicle");
  for (const char* v : {"bicycle", "motocross"})
    if (ImGui::RadioButton(v, o.vehicle == v)) o.vehicle = v;
  ImGui::Separator();
  ImGui::TextUnformatted("Track");
  for (const std::string& t : tracks)
    if (ImGui::RadioButton(t.c_str(), o.track == t)) o.track = t;
  ImGui::Separator();
  ImGui::TextUnformatted("Input");
  for (const char* i : {"keyboard", "gamepad", "joystick", "wheel"})
    if (ImGui::RadioButton(i, o.input == i)) o.input = i;
  ImGui::Separator();
  const bool go = ImGui::Button("Ride (Enter)") || ImGui::IsKeyPressed(ImGuiKey_Enter);
  ImGui::End();
  return go;
}

}  // namespace singletrack::render
