// The surface table (seed 001 table 2.3) and the environment (air density from altitude).
#include <gtest/gtest.h>

#include <cmath>

#include "singletrack/content_tables.hpp"
#include "singletrack/environment.hpp"
#include "singletrack/error.hpp"
#include "singletrack/surfaces.hpp"
#include "test_support.hpp"

namespace singletrack {
namespace {

TEST(Surfaces, FrictionFollowsSeedTable2_3) {
  const SurfaceTable& t = SurfaceTable::standard();
  struct Range {
    const char* name;
    double lo, hi;
  };
  for (const Range& r :
       {Range{"asphalt_dry", 0.8, 0.9}, Range{"concrete", 0.8, 0.9}, Range{"asphalt_wet", 0.4, 0.7},
        Range{"gravel", 0.6, 0.7}, Range{"sand", 0.3, 0.4}, Range{"ice", 0.1, 0.2}}) {
    const Surface* s = t.find(r.name);
    ASSERT_NE(s, nullptr) << r.name;
    EXPECT_GE(s->mu, r.lo) << r.name;
    EXPECT_LE(s->mu, r.hi) << r.name;
  }
  // Seed 001 sec. 2.5.2: crr 0.005-0.01 on concrete.
  EXPECT_GE(t.find("concrete")->crr, 0.005);
  EXPECT_LE(t.find("concrete")->crr, 0.01);
  for (const char* name : {"grass", "dirt"}) EXPECT_NE(t.find(name), nullptr);
}

TEST(Surfaces, BadFilesAreRejectedWithTheKey) {
  test::TempDir dir;
  const auto file = dir / "surfaces.toml";
  test::write_file(file, "[[surface]]\nid = 0\nname = \"asphalt_dry\"\nmu = 0.85\ncrr = 0.005\n");
  try {
    SurfaceTable::load(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing required surface"), std::string::npos);
  }
  test::write_file(file, "[[surface]]\nid = 0\nname = \"x\"\nmu = -1.0\ncrr = 0.005\n");
  try {
    SurfaceTable::load(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "surface[0].mu");
  }
}

TEST(Environment, SeaLevelDensityAtTwentyDegrees) {
  const Environment e = load_environment(nullptr, "test");
  // Seed 001 sec. 2.5.4: about 1.2 kg/m^3 at sea level and 20 deg C; rho = p / (R T).
  EXPECT_NEAR(e.air_density(), 101325.0 / (287.05 * 293.15), 1e-9);
  EXPECT_NEAR(e.air_density(), 1.2, 0.01);
}

TEST(Environment, DensityFallsWithAltitudeByTheBarometricFormula) {
  toml::table overrides;
  overrides.insert("altitude_m", 2000.0);
  overrides.insert("temperature_c", 5.0);
  const Environment e = load_environment(&overrides, "scenario.toml");
  const double p =
      101325.0 * std::pow(1 - 0.0065 * 2000 / 288.15, 9.80665 * 0.0289644 / (8.3144598 * 0.0065));
  EXPECT_NEAR(e.pressure_pa(), p, 1e-6);
  EXPECT_NEAR(p, 79495, 10);  // the standard atmosphere's table value at 2000 m
  EXPECT_NEAR(e.air_density(), p / (287.05 * 278.15), 1e-9);
}

TEST(Environment, UnknownOrBadOverridesNameTheScenarioKey) {
  toml::table unknown;
  unknown.insert("humidity", 0.5);
  try {
    load_environment(&unknown, "scenario.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "scenario.toml");
    EXPECT_EQ(e.key(), "environment.humidity");
  }
  toml::table high;
  high.insert("altitude_m", 50000.0);
  try {
    load_environment(&high, "scenario.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "scenario.toml");
    EXPECT_EQ(e.key(), "environment.altitude_m");
  }
}

}  // namespace
}  // namespace singletrack
