// Which ground surface a mesh material stands for, when heightmap_bake turns a mesh into a
// surface map: ordered rules from content/bake/materials.toml, each a case-insensitive glob on
// the material's name ("asphalt*" -> asphalt_dry), and a default for names no rule matches.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace singletrack {

struct MaterialRule {
  std::string pattern;  // lower case glob: * any run, ? one character
  std::uint8_t surface = 0;
};

class MaterialRules {
 public:
  // Loads and validates a rules file (every surface known). Throws InputError.
  static MaterialRules load(const std::filesystem::path& file);
  // content/bake/materials.toml from the content search path.
  static MaterialRules standard();

  // The surface of the first rule matching `material` (case-insensitive); nullptr if none.
  const MaterialRule* match(const std::string& material) const;
  std::uint8_t default_surface() const { return default_surface_; }
  void set_default_surface(std::uint8_t id) { default_surface_ = id; }
  const std::vector<MaterialRule>& rules() const { return rules_; }

 private:
  std::vector<MaterialRule> rules_;
  std::uint8_t default_surface_ = 0;
};

}  // namespace singletrack
