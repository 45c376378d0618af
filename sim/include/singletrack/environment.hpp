// The air and gravity a run takes place in. Constants live in content/environment.toml;
// a scenario's [environment] table overrides any of them by name.
#pragma once

namespace singletrack {

struct Environment {
  double gravity_mps2 = 0.0;             // standard gravity, m/s^2
  double altitude_m = 0.0;               // above sea level, m
  double temperature_c = 0.0;            // air temperature, deg C
  double sea_level_pressure_pa = 0.0;    // p0 of the standard atmosphere, Pa
  double sea_level_temperature_k = 0.0;  // T0 of the standard atmosphere, K
  double lapse_rate_k_per_m = 0.0;       // L, temperature fall with height in the troposphere, K/m
  double molar_mass_air_kg_per_mol = 0.0;  // M, kg/mol
  double universal_gas_constant = 0.0;     // R*, J/(mol K)
  double specific_gas_constant = 0.0;      // R for dry air, J/(kg K)

  // Barometric formula of the standard atmosphere: p = p0 (1 - L h / T0)^(g M / (R* L)).
  double pressure_pa() const;
  // Ideal gas law for dry air (seed 001 sec. 2.5.4): rho = p / (R T), kg/m^3.
  double air_density() const;
};

// Read from content/environment.toml with a scenario's [environment] over it by
// load_environment (singletrack/content_tables.hpp, inside the library).

}  // namespace singletrack
