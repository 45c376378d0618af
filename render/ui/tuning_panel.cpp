#include "ui/tuning_panel.hpp"

#include <imgui.h>

#include "singletrack/error.hpp"
#include "singletrack/vehicle.hpp"

namespace singletrack::render {

void TuningPanel::draw(Simulation& sim, int height) {
  const float scale = float(height) / 720.0f;
  ImGui::SetNextWindowPos(ImVec2(16 * scale, 170 * scale), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowBgAlpha(0.8f);
  ImGui::Begin("Tuning (T)", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings);
  std::vector<Tunable> tunables = sim.body().tunables();
  if (tunables.empty()) ImGui::TextUnformatted("this vehicle has nothing to tune");
  for (Tunable& t : tunables) {
    double v = t.value;
    ImGui::PushID(t.key.c_str());
    ImGui::SetNextItemWidth(260 * scale);
    // The table's ranges span decades for the springs and dampers: a logarithmic slider keeps
    // the files' values reachable.
    const ImGuiSliderFlags flags =
        t.min >= 0 && t.max >= 1000 ? ImGuiSliderFlags_Logarithmic : ImGuiSliderFlags_None;
    if (ImGui::SliderScalar(t.key.c_str(), ImGuiDataType_Double, &v, &t.min, &t.max, "%.6g", flags))
      sim.set_tunable(t.key, v);  // kept: the run's replay re-applies it
    ImGui::SameLine();
    ImGui::TextUnformatted(t.unit.c_str());
    ImGui::PopID();
  }
  if (!tunables.empty() && ImGui::Button("Save to the vehicle file")) {
    std::vector<std::pair<std::string, double>> values;
    for (const Tunable& t : sim.body().tunables()) values.emplace_back(t.key, t.value);
    try {
      write_vehicle_values(sim.vehicle_file(), values);
      status_ = "saved to " + sim.vehicle_file();
    } catch (const std::exception& e) {
      status_ = e.what();
    }
  }
  if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
  ImGui::End();
}

}  // namespace singletrack::render
