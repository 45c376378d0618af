// The parameter table (vehicle/vehicle_param_table): every key of the vehicle files is in it;
// each value just outside a parameter's range is refused by the reader naming that key; the
// tuning panel offers the live ones with the same ranges; the write-back takes only table keys;
// the static-load checks use the environment's gravity; and docs/SCENARIOS.md shows the table
// as it is.
#include "vehicle/vehicle_param_table.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>

#include "singletrack/error.hpp"
#include "singletrack/simulation.hpp"
#include "singletrack/vehicle.hpp"
#include "test_support.hpp"
#include "vehicle/tunables.hpp"
#include "vehicle/vehicle_read.hpp"
#include "vehicle_fixture.hpp"

namespace singletrack {
namespace {

namespace fs = std::filesystem;

toml::table vehicle_doc(const std::string& name) {
  return io::parse_toml_file(*find_content("vehicles/" + name + ".toml"));
}

VehicleParams read_doc(const toml::table& doc, const std::string& name) {
  io::TableReader root(doc, name);
  root.accept("kind");
  VehicleParams p = read_vehicle_params(root);
  root.finish();
  return p;
}

bool applies(const ParamSpec& s, const VehicleParams& p) {
  return in_group(s.group, p);
}

// Every leaf key of a TOML table, dotted (arrays are leaves).
void leaf_keys(const toml::table& t, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [k, node] : t) {
    const std::string key =
        prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const toml::table* sub = node.as_table())
      leaf_keys(*sub, key, out);
    else
      out.push_back(key);
  }
}

TEST(VehicleParamTable, EveryKeyOfTheVehicleFilesIsInTheTableWithItsValue) {
  for (const std::string name : {"bicycle", "motocross", "meijaard_benchmark"}) {
    const toml::table doc = vehicle_doc(name);
    const VehicleParams p = read_doc(doc, name);
    std::vector<std::string> keys;
    leaf_keys(doc, "", keys);
    for (const std::string& key : keys) {
      if (key == "kind" || key == "name") continue;
      const ParamSpec* spec = nullptr;
      for (const ParamSpec& s : vehicle_param_table())
        if (s.key == key) spec = &s;
      ASSERT_NE(spec, nullptr) << name << ": " << key << " is not in the table";
      if (spec->kind == ParamKind::number) {
        const auto k = find_param(key);
        ASSERT_TRUE(k);
        EXPECT_EQ(param_value(*k, p), *io::as_number(*doc.at_path(key).node())) << key;
      }
    }
  }
}

// Table-driven: each number (and a vector's first element) pushed just past either end of its
// range is refused, naming its key.
TEST(VehicleParamTable, AValueOutsideItsRangeIsRefusedNamingItsKey) {
  for (const std::string name : {"bicycle", "motocross", "meijaard_benchmark"}) {
    const toml::table doc = vehicle_doc(name);
    const VehicleParams p = read_doc(doc, name);
    int checked = 0;
    for (const ParamSpec& s : vehicle_param_table()) {
      if (!applies(s, p) || (s.kind != ParamKind::number && s.kind != ParamKind::vector)) continue;
      std::vector<double> outside = {s.range.max + std::max(1.0, std::fabs(s.range.max))};
      if (s.range.min > -1e300)
        outside.push_back(s.range.min_exclusive
                              ? s.range.min
                              : s.range.min - std::max(1.0, std::fabs(s.range.min)));
      outside.push_back(std::numeric_limits<double>::quiet_NaN());
      for (double v : outside) {
        toml::table bad = doc;
        if (s.kind == ParamKind::vector) {
          toml::array* arr = bad.at_path(s.key).as_array();
          ASSERT_NE(arr, nullptr) << s.key;
          arr->replace(arr->cbegin(), v);
        } else {
          toml::table* table = bad.at_path(s.table()).as_table();
          ASSERT_NE(table, nullptr) << s.key;
          table->insert_or_assign(s.name(), v);
        }
        try {
          read_doc(bad, name);
          ADD_FAILURE() << name << ": " << s.key << " = " << v << " accepted";
        } catch (const InputError& e) {
          EXPECT_EQ(e.key(), std::string(s.key)) << e.what();
          EXPECT_EQ(e.file(), name);
        }
        ++checked;
      }
    }
    EXPECT_GT(checked, 150) << name;
  }
}

TEST(VehicleParamTable, TheTuningPanelOffersTheLiveOnesWithTheirRanges) {
  const VehicleParams p = test::vehicle_params("motocross");
  const std::vector<Tunable> tunables = vehicle_tunables(p);
  std::size_t expected = 0;
  for (const ParamSpec& s : vehicle_param_table())
    if (s.live && in_group(s.group, p)) expected += s.kind == ParamKind::vector ? s.count : 1;
  ASSERT_EQ(tunables.size(), expected);
  // A free-steering vehicle offers its rider's arms; one without a separate rider no mount.
  const VehicleParams benchmark = test::vehicle_params("meijaard_benchmark");
  bool arms = false, mount = false;
  for (const Tunable& t : vehicle_tunables(benchmark)) {
    arms = arms || t.key == "front_assembly.arm_stiffness_nm_per_rad";
    mount = mount || t.key.rfind("rider.", 0) == 0;
  }
  EXPECT_TRUE(arms);
  EXPECT_FALSE(mount);
  for (const Tunable& t : tunables) {
    const auto k = find_param(t.key);
    ASSERT_TRUE(k) << t.key;
    EXPECT_TRUE(k->spec->live);
    EXPECT_EQ(t.min, k->spec->range.min) << t.key;
    EXPECT_EQ(t.max, k->spec->range.max) << t.key;
    EXPECT_EQ(t.unit, std::string(k->spec->unit)) << t.key;
    EXPECT_EQ(t.value, param_value(*k, p)) << t.key;
  }
  VehicleParams q = p;
  EXPECT_TRUE(set_vehicle_tunable(q, "rider.spring_n_per_m[1]", 12345));
  EXPECT_EQ(q.rider.spring_n_per_m.y, 12345);
  EXPECT_FALSE(set_vehicle_tunable(q, "rider.spring_n_per_m[3]", 1000));  // no such element
  EXPECT_FALSE(set_vehicle_tunable(q, "rider.spring_n_per_m", 1000));     // which element?
  EXPECT_FALSE(set_vehicle_tunable(q, "frame.mass_kg", 50));              // not live
  EXPECT_FALSE(set_vehicle_tunable(q, "steering.cs", 401));               // beyond its range
  EXPECT_FALSE(set_vehicle_tunable(q, "steering.cs", std::nan("")));
}

TEST(VehicleParamTable, TheWriteBackTakesOnlyTableKeysWithinTheirRanges) {
  test::TempDir dir;
  const fs::path file = dir / "bike.toml";
  fs::copy_file(*find_content("vehicles/bicycle.toml"), file);
  EXPECT_THROW(write_vehicle_values(file, {{"steering.nothing", 1.0}}), InputError);
  EXPECT_THROW(write_vehicle_values(file, {{"steering.cs", -1.0}}), InputError);
  EXPECT_THROW(write_vehicle_values(file, {{"stabiliser.roll.enabled", 0.0}}), InputError);
  write_vehicle_values(file, {{"steering.cs", 55.0}, {"rider.spring_n_per_m[2]", 21000.0}});
  const VehicleParams p = read_doc(io::parse_toml_file(file), "bike.toml");
  EXPECT_EQ(p.steering.cs, 55.0);
  EXPECT_EQ(p.rider.spring_n_per_m.z, 21000.0);
}

// The springs must carry the static load: under the Moon's gravity the motocross's preloaded
// rear spring (700 N) is never compressed by its 1/6 of the weight.
TEST(VehicleParamTable, TheStaticLoadChecksUseTheEnvironmentsGravity) {
  const VehicleParams p = test::vehicle_params("motocross");
  EXPECT_NO_THROW(validate_vehicle_params(p, 9.80665, "motocross.toml"));
  try {
    validate_vehicle_params(p, 1.62, "motocross.toml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "rear_wheel.spring_preload_n");
  }
  try {
    Simulation sim(parse_scenario_text(
        "track = \"flat\"\nvehicle = \"motocross\"\nduration_s = 1.0\n[environment]\n"
        "gravity_mps2 = 1.62\n",
        "moon.toml"));
    FAIL() << "accepted on the Moon";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "rear_wheel.spring_preload_n") << e.what();
  }
}

TEST(VehicleParamTable, TheDocsShowTheTableAsItIs) {
  const std::string doc =
      test::read_file(fs::path(SINGLETRACK_SOURCE_CONTENT_DIR) / ".." / "docs" / "SCENARIOS.md");
  const std::string open = "<!-- vehicle-params -->\n", close = "<!-- /vehicle-params -->";
  const auto a = doc.find(open), b = doc.find(close);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(doc.substr(a + open.size(), b - a - open.size()), vehicle_parameter_table_markdown())
      << "docs/SCENARIOS.md's table differs from the parameter table: paste the output of "
         "build/singletrack-run --list-params between its vehicle-params markers";
}

}  // namespace
}  // namespace singletrack
