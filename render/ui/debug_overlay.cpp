#include "ui/debug_overlay.hpp"

#include <imgui.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <vector>

#include "scene/bike_rig.hpp"
#include "singletrack/angles.hpp"
#include "singletrack/world.hpp"

namespace singletrack::render {

namespace {
constexpr float kNewtonsToMetres = 1.0f / 1000.0f;  // force arrows: 1 m per kN

// World point to screen pixels; false behind the camera.
bool project(const glm::mat4& vp, const View& v, glm::vec3 p, ImVec2& out) {
  const glm::vec4 c = vp * glm::vec4(p, 1);
  if (c.w <= 0.01f) return false;
  out = ImVec2((c.x / c.w * 0.5f + 0.5f) * float(v.width),
               (1 - (c.y / c.w * 0.5f + 0.5f)) * float(v.height));
  return true;
}
glm::vec3 g(const Vec3d& v) {
  return {v.x, v.y, v.z};
}
}  // namespace

std::vector<TorqueArrow> torque_arrows(const BodyPose& pose) {
  std::vector<TorqueArrow> out;
  const glm::mat4 frame = pose_matrix(pose.frame);
  const glm::vec3 forward(frame * glm::vec4(1, 0, 0, 0)), right(frame * glm::vec4(0, -1, 0, 0)),
      up(frame * glm::vec4(0, 0, 1, 0)), centre(frame[3]);
  // Half a metre above the frame's centre of mass and ahead of it: clear of the rider's body.
  constexpr float kArm = 0.5f;
  if (pose.steer_torque_nm != 0 && !pose.wheels.empty()) {
    const glm::vec3 hub = g(pose.wheels[0].hub);
    out.push_back({TorqueArrow::Kind::steer, hub,
                   hub + right * float(pose.steer_torque_nm) * kSteerArrowMPerNm});
  }
  if (pose.assist_roll_nm != 0) {
    const glm::vec3 top = centre + up * kArm;
    out.push_back({TorqueArrow::Kind::assist_roll, top,
                   top + right * float(pose.assist_roll_nm) * kAssistArrowMPerNm});
  }
  if (pose.assist_pitch_nm != 0) {
    const glm::vec3 nose = centre + forward * kArm;
    out.push_back({TorqueArrow::Kind::assist_pitch, nose,
                   nose + up * float(pose.assist_pitch_nm) * kAssistArrowMPerNm});
  }
  return out;
}

void DebugOverlay::record(double speed, double roll, const BodyPose& pose) {
  const auto push = [](std::deque<float>& d, double v) {
    d.push_back(float(v));
    if (d.size() > kHistory) d.pop_front();
  };
  push(speed_, speed * 3.6);
  push(roll_, roll * kDegPerRad);
  push(steer_, pose.steer_rad * kDegPerRad);
}

void DebugOverlay::draw(const BodyPose& pose, const View& view) const {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const glm::mat4 vp = view_projection(view);
  const auto line = [&](glm::vec3 a, glm::vec3 b, ImU32 colour, float width) {
    ImVec2 pa, pb;
    if (project(vp, view, a, pa) && project(vp, view, b, pb)) dl->AddLine(pa, pb, colour, width);
  };
  const auto dot = [&](glm::vec3 a, ImU32 colour, float r) {
    ImVec2 pa;
    if (project(vp, view, a, pa)) dl->AddCircleFilled(pa, r, colour);
  };
  for (const WheelPose& w : pose.wheels) {
    if (!w.contact) continue;
    const glm::vec3 c = g(w.contact_point), f = g(w.force_n);
    line(g(w.hub), c, IM_COL32(255, 255, 0, 255), 2);  // suspension and tyre
    dot(c, IM_COL32(255, 40, 40, 255), 5);             // contact
    line(c, c + glm::vec3(0, 0, f.z) * kNewtonsToMetres, IM_COL32(80, 160, 255, 255), 3);  // load
    line(c, c + glm::vec3(f.x, f.y, 0) * kNewtonsToMetres * 5.0f, IM_COL32(255, 120, 0, 255),
         3);  // tyre, x5
  }
  for (const ProbePose& p : pose.probes) {
    const glm::vec3 top(p.x, p.y, p.hit ? p.z + 1.0 : pose.frame.position.z + 1.0);
    line(top, p.hit ? glm::vec3(p.x, p.y, p.z) : top - glm::vec3(0, 0, 3),
         IM_COL32(0, 255, 180, 255), 1.5f);
    if (p.hit) dot({p.x, p.y, p.z}, IM_COL32(0, 255, 180, 255), 3.5f);
  }

  for (const TorqueArrow& a : torque_arrows(pose)) {
    const ImU32 colour = a.kind == TorqueArrow::Kind::steer ? IM_COL32(255, 60, 255, 255)
                                                            : IM_COL32(120, 200, 255, 255);
    line(a.from, a.to, colour, 3);
    dot(a.to, colour, 4);
  }

  const float scale = float(view.height) / 720.0f;
  ImGui::SetNextWindowPos(ImVec2(16 * scale, float(view.height) - 16 * scale), 0, ImVec2(0, 1));
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::Begin("debug", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                   ImGuiWindowFlags_NoInputs | ImGuiWindowFlags_NoSavedSettings);
  const float roll = roll_.empty() ? 0 : roll_.back();
  ImGui::Text("roll %6.1f deg   target %6.1f deg", roll, pose.lean_target_rad * kDegPerRad);
  ImGui::Text("steer torque %6.1f N m (rider)", pose.steer_torque_nm);
  if (pose.assist_roll_nm != 0 || pose.assist_pitch_nm != 0)
    ImGui::Text("assist torque: roll %5.0f N m  pitch %5.0f N m", pose.assist_roll_nm,
                pose.assist_pitch_nm);
  const auto plot = [&](const char* label, const std::deque<float>& d) {
    const std::vector<float> v(d.begin(), d.end());
    char overlay[48];
    std::snprintf(overlay, sizeof overlay, "%s %.1f", label, v.empty() ? 0.0f : v.back());
    ImGui::PlotLines("##", v.data(), int(v.size()), 0, overlay, FLT_MAX, FLT_MAX,
                     ImVec2(320 * scale, 50 * scale));
  };
  plot("speed km/h", speed_);
  plot("roll deg", roll_);
  plot("steer deg", steer_);
  ImGui::TextUnformatted("yellow suspension, red contact, blue load");
  ImGui::TextUnformatted("orange tyre force x5, green probes");
  ImGui::TextUnformatted("magenta steer torque, light blue assist torque");
  ImGui::End();
}

}  // namespace singletrack::render
