#include "singletrack/material_rules.hpp"

#include <fnmatch.h>

#include <algorithm>

#include "singletrack/content_paths.hpp"
#include "singletrack/error.hpp"
#include "singletrack/surfaces.hpp"
#include "singletrack/toml_reader.hpp"

namespace singletrack {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::uint8_t surface_id(const io::TableReader& t, const std::string& key) {
  const std::string name = t.string(key);
  const Surface* s = SurfaceTable::standard().find(name);
  if (!s) t.fail(key, "unknown surface '" + name + "' (content/surfaces.toml)");
  return s->id;
}

}  // namespace

MaterialRules MaterialRules::load(const std::filesystem::path& file) {
  const toml::table doc = io::parse_toml_file(file);
  io::TableReader root(doc, file.string());
  MaterialRules rules;
  rules.default_surface_ = surface_id(root, "default");
  for (const auto& r : root.array_of_tables("rule")) {
    MaterialRule rule;
    rule.pattern = lower(r.string("match"));
    if (rule.pattern.empty()) r.fail("match", "an empty pattern matches nothing");
    rule.surface = surface_id(r, "surface");
    r.finish();
    rules.rules_.push_back(rule);
  }
  root.finish();
  return rules;
}

MaterialRules MaterialRules::standard() {
  const auto path = find_content("bake/materials.toml");
  if (!path) throw InputError("bake/materials.toml", "", "not found on the content search path");
  return load(*path);
}

const MaterialRule* MaterialRules::match(const std::string& material) const {
  const std::string name = lower(material);
  for (const MaterialRule& r : rules_)
    if (fnmatch(r.pattern.c_str(), name.c_str(), 0) == 0) return &r;
  return nullptr;
}

}  // namespace singletrack
