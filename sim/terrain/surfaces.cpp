#include "singletrack/surfaces.hpp"

#include <algorithm>
#include <stdexcept>

#include "singletrack/content_paths.hpp"
#include "singletrack/error.hpp"
#include "singletrack/toml_reader.hpp"

namespace singletrack {

namespace {
// The surface names the rest of the project refers to; a surfaces file must define them all.
constexpr const char* kRequiredSurfaces[] = {"asphalt_dry", "asphalt_wet", "concrete", "gravel",
                                             "sand",        "grass",       "dirt",     "ice",
                                             "wood",        "rock"};
}  // namespace

SurfaceTable SurfaceTable::load(const std::filesystem::path& file) {
  const std::string name = file.string();
  const toml::table doc = io::parse_toml_file(file);
  io::TableReader root(doc, name);
  SurfaceTable table;
  std::fill(std::begin(table.index_), std::end(table.index_), -1);
  for (const auto& entry : root.array_of_tables("surface")) {
    Surface s;
    s.id = static_cast<std::uint8_t>(entry.integer("id", 0, 255));
    s.name = entry.string("name");
    s.mu = entry.number("mu", {0.0, 2.0, true});
    s.crr = entry.number("crr", io::between(0.0, 1.0));
    if (entry.has("colour")) {
      const std::vector<double> c = entry.numbers("colour", 3, io::between(0.0, 255.0));
      s.colour_srgb = {c[0], c[1], c[2]};
    }
    entry.finish();
    if (table.index_[s.id] >= 0) entry.fail("id", "duplicate surface id " + std::to_string(s.id));
    if (table.find(s.name)) entry.fail("name", "duplicate surface name '" + s.name + "'");
    table.index_[s.id] = static_cast<int>(table.surfaces_.size());
    table.surfaces_.push_back(s);
  }
  root.finish();
  for (const char* required : kRequiredSurfaces)
    if (!table.find(required))
      throw InputError(name, "surface", std::string("missing required surface '") + required + "'");
  return table;
}

const SurfaceTable& SurfaceTable::standard() {
  static const SurfaceTable table = [] {
    const auto file = find_content("surfaces.toml");
    if (!file) throw InputError("surfaces.toml", "file", "not found on the content search path");
    return load(*file);
  }();
  return table;
}

const Surface& SurfaceTable::by_id(std::uint8_t id) const {
  if (index_[id] < 0) throw std::out_of_range("unknown surface id " + std::to_string(id));
  return surfaces_[static_cast<std::size_t>(index_[id])];
}

const Surface* SurfaceTable::find(const std::string& name) const {
  for (const auto& s : surfaces_)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace singletrack
