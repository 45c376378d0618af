#include "scene/renderer.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "scene/rider_model.hpp"

namespace singletrack::render {

namespace {

// The sun: direction towards it (z up), colour; sky and fog colours; fog density (1/m).
const glm::vec3 kSunDirection = glm::normalize(glm::vec3(0.45f, -0.3f, 0.85f));
const glm::vec3 kSunColour(1.0f, 0.95f, 0.85f);
const glm::vec3 kAmbient(0.32f, 0.36f, 0.42f);
const glm::vec3 kSkyZenith(0.18f, 0.38f, 0.75f), kSkyHorizon(0.72f, 0.82f, 0.92f);
// How much of the ghost bike shows over what is behind it.
constexpr float kGhostAlpha = 0.35f;
constexpr float kFogDensity = 0.0025f;
constexpr int kShadowSize = 2048;
constexpr float kShadowHalfExtent = 45.0f;  // m around the view target

const char* kLitVs = R"(#version 330 core
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
layout(location = 3) in vec3 a_colour;
uniform mat4 u_model, u_view_proj, u_light_vp;
out vec3 v_world, v_normal, v_colour;
out vec2 v_uv;
out vec4 v_light;
void main() {
  vec4 w = u_model * vec4(a_position, 1.0);
  v_world = w.xyz;
  v_normal = mat3(u_model) * a_normal;
  v_uv = a_uv;
  v_colour = a_colour;
  v_light = u_light_vp * w;
  gl_Position = u_view_proj * w;
})";

const char* kLitFs = R"(#version 330 core
in vec3 v_world, v_normal, v_colour;
in vec2 v_uv;
in vec4 v_light;
uniform vec4 u_colour;
uniform int u_textured;
uniform sampler2D u_texture;
uniform sampler2DShadow u_shadow;
uniform vec3 u_sun_dir, u_sun_colour, u_ambient, u_fog_colour, u_eye;
uniform float u_fog_density;
uniform float u_alpha;
// The ground's splat map (scene/splat_map.hpp): eight surface weights in two textures over the
// track, each slot's look a colour times a layer of u_slot_texture. A ground fragment mixes the
// other slots' looks by their weights with its own look for the rest.
uniform int u_splat, u_self_slot, u_slots;
uniform sampler2D u_splat0, u_splat1;
uniform sampler2DArray u_slot_texture;
uniform vec4 u_splat_rect;  // the map's corner (x, y) and 1 / its extent (x, y), m
uniform vec3 u_slot_colour[8];
out vec4 o_colour;
void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  vec4 base = u_colour * vec4(v_colour, 1.0);
  if (u_textured != 0) base *= texture(u_texture, v_uv);
  if (u_splat != 0) {
    vec2 st = (v_world.xy - u_splat_rect.xy) * u_splat_rect.zw;
    vec4 w0 = texture(u_splat0, st), w1 = texture(u_splat1, st);
    float w[8] = float[8](w0.r, w0.g, w0.b, w0.a, w1.r, w1.g, w1.b, w1.a);
    vec3 mixed = vec3(0.0);
    float rest = 1.0;
    for (int i = 0; i < 8; ++i) {
      if (i >= u_slots || i == u_self_slot) continue;
      mixed += w[i] * u_slot_colour[i] * texture(u_slot_texture, vec3(v_uv, float(i))).rgb;
      rest -= w[i];
    }
    base.rgb = mixed + max(rest, 0.0) * base.rgb;
  }
  vec3 l = v_light.xyz / v_light.w * 0.5 + 0.5;
  float lit = 1.0;
  if (l.x > 0.0 && l.x < 1.0 && l.y > 0.0 && l.y < 1.0 && l.z < 1.0) {
    float bias = 0.0015;
    lit = 0.0;
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        lit += texture(u_shadow, vec3(l.xy + vec2(i, j) / 2048.0, l.z - bias));
    lit /= 9.0;
  }
  float diffuse = max(dot(n, u_sun_dir), 0.0) * lit;
  vec3 c = base.rgb * (u_ambient + u_sun_colour * diffuse);
  float d = length(v_world - u_eye);
  float fog = 1.0 - exp(-u_fog_density * d);
  c = mix(c, u_fog_colour, clamp(fog, 0.0, 1.0));
  o_colour = vec4(pow(c, vec3(1.0 / 2.2)), u_alpha);
})";

const char* kDepthVs = R"(#version 330 core
layout(location = 0) in vec3 a_position;
uniform mat4 u_model, u_light_vp;
void main() { gl_Position = u_light_vp * u_model * vec4(a_position, 1.0); })";
const char* kDepthFs = R"(#version 330 core
void main() {})";

// The sky: a full-screen triangle, the colour from the view ray's elevation.
const char* kSkyVs = R"(#version 330 core
out vec2 v_ndc;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  v_ndc = p;
  gl_Position = vec4(p, 0.9999, 1.0);
})";
const char* kSkyFs = R"(#version 330 core
in vec2 v_ndc;
uniform mat4 u_inv_view_proj;
uniform vec3 u_zenith, u_horizon, u_sun_dir, u_eye;
out vec4 o_colour;
void main() {
  vec4 far = u_inv_view_proj * vec4(v_ndc, 1.0, 1.0);
  vec3 dir = normalize(far.xyz / far.w - u_eye);
  float h = clamp(dir.z, 0.0, 1.0);
  vec3 c = mix(u_horizon, u_zenith, pow(h, 0.6));
  c += vec3(1.0, 0.9, 0.7) * pow(max(dot(dir, u_sun_dir), 0.0), 400.0) * 2.0;
  if (dir.z < 0.0) c = u_horizon * 0.9;
  o_colour = vec4(pow(c, vec3(1.0 / 2.2)), 1.0);
})";

// Every sampler of the lit shader on a unit of its own, the splat map's off: samplers of
// different types may not share a unit even when a draw does not read them.
void set_splat_units(Shader& shader) {
  shader.set("u_splat", 0);
  shader.set("u_splat0", kSplatUnit);
  shader.set("u_splat1", kSplatUnit + 1);
  shader.set("u_slot_texture", kSlotTextureUnit);
}

}  // namespace

glm::mat4 view_projection(const View& view) {
  const glm::mat4 proj = glm::perspective(glm::radians(view.fov_deg),
                                          float(view.width) / float(view.height), 0.1f, 3000.0f);
  return proj * glm::lookAt(view.eye, view.target, view.up);
}

Renderer::Renderer() {
  lit_ = std::make_unique<Shader>(kLitVs, kLitFs, "lit");
  depth_ = std::make_unique<Shader>(kDepthVs, kDepthFs, "depth");
  sky_ = std::make_unique<Shader>(kSkyVs, kSkyFs, "sky");
  skinned_lit_ = std::make_unique<Shader>(kSkinnedLitVs, kLitFs, "skinned lit");
  skinned_depth_ = std::make_unique<Shader>(kSkinnedDepthVs, kDepthFs, "skinned depth");
  glGenVertexArrays(1, &sky_vao_);
  glGenTextures(1, &shadow_map_);
  glBindTexture(GL_TEXTURE_2D, shadow_map_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, kShadowSize, kShadowSize, 0,
               GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glGenFramebuffers(1, &shadow_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_map_, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Renderer::~Renderer() {
  glDeleteFramebuffers(1, &shadow_fbo_);
  glDeleteTextures(1, &shadow_map_);
  glDeleteVertexArrays(1, &sky_vao_);
}

DrawStats Renderer::draw(const View& view, const TrackScene& track, const BikeModel* bike,
                         const BodyPose* pose, const RiderModel* rider, const BodyPose* ghost) {
  DrawStats stats;
  // The frame goes where the caller bound it (the window's, or an offscreen framebuffer).
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  // The sun's view: an orthographic box around the target, looking down the sun's direction.
  const glm::mat4 light_view =
      glm::lookAt(view.target + kSunDirection * 150.0f, view.target, glm::vec3(0, 0, 1));
  const glm::mat4 light_proj = glm::ortho(-kShadowHalfExtent, kShadowHalfExtent, -kShadowHalfExtent,
                                          kShadowHalfExtent, 1.0f, 400.0f);
  const glm::mat4 light_vp = light_proj * light_view;
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo_);
  glViewport(0, 0, kShadowSize, kShadowSize);
  glClear(GL_DEPTH_BUFFER_BIT);
  depth_->use();
  depth_->set("u_light_vp", light_vp);
  track.draw_depth(*depth_, view.target, stats);
  if (bike && pose) bike->draw(*depth_, *pose, stats);
  std::vector<glm::mat4> bones;
  if (bike && pose && rider && bike->rider_skeleton() && pose->has_rider) {
    bones = bike->rider_bones(*pose);
    skinned_depth_->use();
    skinned_depth_->set("u_light_vp", light_vp);
    rider->draw(*skinned_depth_, bones);
    ++stats.draw_calls;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(target));

  glViewport(0, 0, view.width, view.height);
  glClearColor(kSkyHorizon.r, kSkyHorizon.g, kSkyHorizon.b, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const glm::mat4 proj = glm::perspective(glm::radians(view.fov_deg),
                                          float(view.width) / float(view.height), 0.1f, 3000.0f);
  const glm::mat4 view_m = glm::lookAt(view.eye, view.target, view.up);
  const glm::mat4 vp = proj * view_m;

  glDepthMask(GL_FALSE);
  sky_->use();
  sky_->set("u_inv_view_proj", glm::inverse(vp));
  sky_->set("u_zenith", kSkyZenith);
  sky_->set("u_horizon", kSkyHorizon);
  sky_->set("u_sun_dir", kSunDirection);
  sky_->set("u_eye", view.eye);
  glBindVertexArray(sky_vao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  ++stats.draw_calls;
  glDepthMask(GL_TRUE);

  lit_->use();
  lit_->set("u_view_proj", vp);
  lit_->set("u_light_vp", light_vp);
  lit_->set("u_sun_dir", kSunDirection);
  lit_->set("u_sun_colour", kSunColour);
  lit_->set("u_ambient", kAmbient);
  lit_->set("u_fog_colour", kSkyHorizon);
  lit_->set("u_fog_density", kFogDensity);
  lit_->set("u_eye", view.eye);
  lit_->set("u_texture", 0);
  lit_->set("u_shadow", 1);
  set_splat_units(*lit_);
  lit_->set("u_alpha", 1.0f);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, shadow_map_);
  glActiveTexture(GL_TEXTURE0);
  track.draw(*lit_, view.eye, stats);
  if (bike && pose) bike->draw(*lit_, *pose, stats);
  if (!bones.empty()) {
    Shader& sk = *skinned_lit_;
    sk.use();
    sk.set("u_view_proj", vp);
    sk.set("u_light_vp", light_vp);
    sk.set("u_sun_dir", kSunDirection);
    sk.set("u_sun_colour", kSunColour);
    sk.set("u_ambient", kAmbient);
    sk.set("u_fog_colour", kSkyHorizon);
    sk.set("u_fog_density", kFogDensity);
    sk.set("u_eye", view.eye);
    sk.set("u_texture", 0);
    sk.set("u_shadow", 1);
    set_splat_units(sk);
    sk.set("u_alpha", 1.0f);
    rider->draw(sk, bones);
    ++stats.draw_calls;
    stats.triangles += rider->triangles();
  }
  if (bike && ghost) {
    // The ghost last, translucent over everything drawn, not hiding what is behind it.
    lit_->use();
    lit_->set("u_alpha", kGhostAlpha);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    bike->draw(*lit_, *ghost, stats);
    lit_->set("u_alpha", 1.0f);
    if (!bones.empty() && ghost->has_rider) {
      // The ghost's rider, skinned to the ghost's pose (the shader's other uniforms were set
      // for the rider above).
      Shader& sk = *skinned_lit_;
      sk.use();
      sk.set("u_alpha", kGhostAlpha);
      rider->draw(sk, bike->rider_bones(*ghost));
      ++stats.draw_calls;
      sk.set("u_alpha", 1.0f);
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }
  glBindVertexArray(0);
  return stats;
}

}  // namespace singletrack::render
