#include "singletrack/environment.hpp"

#include <cmath>

#include "io/overrides.hpp"
#include "singletrack/content_paths.hpp"
#include "singletrack/content_tables.hpp"
#include "singletrack/error.hpp"
#include "singletrack/toml_reader.hpp"

namespace singletrack {

double Environment::pressure_pa() const {
  const double base = 1.0 - lapse_rate_k_per_m * altitude_m / sea_level_temperature_k;
  const double exponent =
      gravity_mps2 * molar_mass_air_kg_per_mol / (universal_gas_constant * lapse_rate_k_per_m);
  return sea_level_pressure_pa * std::pow(base, exponent);
}

double Environment::air_density() const {
  return pressure_pa() / (specific_gas_constant * (temperature_c + 273.15));
}

Environment read_environment(const toml::table& doc, const std::string& file);

Environment load_environment(const toml::table* overrides, const std::string& overrides_file) {
  const auto path = find_content("environment.toml");
  if (!path) throw InputError("environment.toml", "file", "not found on the content search path");
  toml::table doc = io::parse_toml_file(*path);
  if (overrides) io::apply_dotted_overrides(doc, *overrides, overrides_file, "environment");
  try {
    return read_environment(doc, path->string());
  } catch (const InputError& err) {
    // A bad value that came from the scenario is reported against the scenario.
    if (overrides && overrides->contains(err.key()))
      throw InputError(overrides_file, "environment." + err.key(), err.reason());
    throw;
  }
}

Environment read_environment(const toml::table& doc, const std::string& file) {
  io::TableReader r(doc, file);
  Environment e;
  e.gravity_mps2 = r.number("gravity_mps2", {0.0, 100.0, true});
  // The troposphere formula holds up to 11 km; below the Dead Sea is -430 m.
  e.altitude_m = r.number("altitude_m", io::between(-500.0, 11000.0));
  e.temperature_c = r.number("temperature_c", io::between(-80.0, 60.0));
  e.sea_level_pressure_pa = r.number("sea_level_pressure_pa", io::positive());
  e.sea_level_temperature_k = r.number("sea_level_temperature_k", io::positive());
  e.lapse_rate_k_per_m = r.number("lapse_rate_k_per_m", {0.0, 0.1, true});
  e.molar_mass_air_kg_per_mol = r.number("molar_mass_air_kg_per_mol", io::positive());
  e.universal_gas_constant = r.number("universal_gas_constant", io::positive());
  e.specific_gas_constant = r.number("specific_gas_constant", io::positive());
  r.finish();
  return e;
}

}  // namespace singletrack
