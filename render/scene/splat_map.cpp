#include "scene/splat_map.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "singletrack/content_paths.hpp"
#include "singletrack/error.hpp"
#include "singletrack/toml_reader.hpp"

namespace singletrack::render {

namespace {

// A running-sum box filter of half-width k along one axis of a w x h plane, edges clamped:
// each value becomes the mean of the 2k+1 values around it (a straight border becomes a ramp
// (2k+1) texels wide, monotonic).
void box_filter(std::vector<float>& plane, int w, int h, int k, bool along_x) {
  if (k <= 0) return;
  const int n = along_x ? w : h, lines = along_x ? h : w;
  std::vector<float> line(static_cast<std::size_t>(n)), out(static_cast<std::size_t>(n));
  const auto at = [&](int line_index, int i) -> float& {
    return along_x ? plane[std::size_t(line_index) * std::size_t(w) + std::size_t(i)]
                   : plane[std::size_t(i) * std::size_t(w) + std::size_t(line_index)];
  };
  const float scale = 1.0f / float(2 * k + 1);
  for (int l = 0; l < lines; ++l) {
    for (int i = 0; i < n; ++i) line[std::size_t(i)] = at(l, i);
    const auto clamped = [&](int i) { return line[std::size_t(std::clamp(i, 0, n - 1))]; };
    double sum = 0;
    for (int i = -k; i <= k; ++i) sum += clamped(i);
    for (int i = 0; i < n; ++i) {
      out[std::size_t(i)] = float(sum) * scale;
      sum += clamped(i + k + 1) - clamped(i - k);
    }
    for (int i = 0; i < n; ++i) at(l, i) = out[std::size_t(i)];
  }
}

}  // namespace

GroundBlend load_ground_blend(const std::filesystem::path& file) {
  const toml::table doc = io::parse_toml_file(file);
  const io::TableReader root(doc, file.string());
  const io::TableReader ground = root.required_table("ground");
  GroundBlend g;
  g.blend_width_m = ground.number("blend_width_m", io::between(0, 100));
  g.ground_tolerance_m = ground.number("ground_tolerance_m", io::between(0, 10));
  ground.finish();
  root.finish();
  return g;
}

GroundBlend shipped_ground_blend() {
  const auto file = find_content("render.toml");
  if (!file) throw InputError("render.toml", "file", "not found on the content search path");
  return load_ground_blend(*file);
}

SplatMap::SplatMap(const Heightmap& hm, double blend_width_m) {
  const int stride = std::max(1, (std::max(hm.width(), hm.height()) + kMaxTexels - 1) / kMaxTexels);
  width_ = (hm.width() + stride - 1) / stride;
  height_ = (hm.height() + stride - 1) / stride;
  texel_m_ = hm.cell_m() * stride;
  origin_x_ = hm.origin_x() + 0.5 * (stride - 1) * hm.cell_m();
  origin_y_ = hm.origin_y() + 0.5 * (stride - 1) * hm.cell_m();

  // The slots: the commonest surfaces first (ties by id, so the order is the same every run).
  std::map<int, long> count;
  for (int r = 0; r < hm.height(); ++r)
    for (int c = 0; c < hm.width(); ++c) ++count[hm.surface(c, r)];
  std::vector<std::pair<long, int>> by_count;
  for (const auto& [id, n] : count) by_count.emplace_back(-n, id);
  std::sort(by_count.begin(), by_count.end());
  for (std::size_t i = 0; i < by_count.size() && i < std::size_t(kSlots); ++i)
    slot_surfaces_.push_back(by_count[i].second);

  const std::size_t texels = std::size_t(width_) * std::size_t(height_);
  for (auto& l : layers_) l.assign(texels * 4, 0);
  // The box's half-width in texels: the box ((2k+1) texels) and the GPU's bilinear filter (one
  // more) together ramp a border over about the blend width.
  const int k = std::max(0, int(std::lround(0.5 * blend_width_m / texel_m_ - 1.0)));
  std::vector<float> plane(texels);
  for (std::size_t s = 0; s < slot_surfaces_.size(); ++s) {
    // The share of the texel's samples that are this surface, then the box around it.
    std::fill(plane.begin(), plane.end(), 0.0f);
    std::vector<int> samples(texels, 0);
    for (int r = 0; r < hm.height(); ++r)
      for (int c = 0; c < hm.width(); ++c) {
        const std::size_t t =
            std::size_t(r / stride) * std::size_t(width_) + std::size_t(c / stride);
        ++samples[t];
        if (hm.surface(c, r) == slot_surfaces_[s]) plane[t] += 1.0f;
      }
    for (std::size_t t = 0; t < texels; ++t) plane[t] /= float(samples[t]);
    box_filter(plane, width_, height_, k, true);
    box_filter(plane, width_, height_, k, false);
    std::vector<std::uint8_t>& layer = layers_[s / 4];
    for (std::size_t t = 0; t < texels; ++t)
      layer[t * 4 + s % 4] = std::uint8_t(std::lround(std::clamp(plane[t], 0.0f, 1.0f) * 255.0f));
  }
}

int SplatMap::slot_of(int surface_id) const {
  const auto it = std::find(slot_surfaces_.begin(), slot_surfaces_.end(), surface_id);
  return it == slot_surfaces_.end() ? -1 : int(it - slot_surfaces_.begin());
}

double SplatMap::weight(int slot, int i, int j) const {
  const std::size_t t = std::size_t(j) * std::size_t(width_) + std::size_t(i);
  return layers_[std::size_t(slot / 4)][t * 4 + std::size_t(slot % 4)] / 255.0;
}

double SplatMap::weight_at(int slot, double x, double y) const {
  const double u = (x - origin_x_) / texel_m_, v = (y - origin_y_) / texel_m_;
  const double fu = std::floor(u), fv = std::floor(v);
  const double a = u - fu, b = v - fv;
  const auto w = [&](double i, double j) {
    return weight(slot, std::clamp(int(i), 0, width_ - 1), std::clamp(int(j), 0, height_ - 1));
  };
  return (1 - b) * ((1 - a) * w(fu, fv) + a * w(fu + 1, fv)) +
         b * ((1 - a) * w(fu, fv + 1) + a * w(fu + 1, fv + 1));
}

}  // namespace singletrack::render
