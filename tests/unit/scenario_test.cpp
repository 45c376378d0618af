// Scenario files: the format, --set overrides, the input timeline, and bad input.
#include "singletrack/scenario.hpp"

#include <gtest/gtest.h>

#include "singletrack/content_tables.hpp"
#include "singletrack/error.hpp"
#include "test_support.hpp"

namespace singletrack {
namespace {

const char* kFull = R"(
track = "incline:grade_pct=8"
vehicle = "sphere"
duration_s = 20.0
step_hz = 240
output_hz = 100
[start]
x = 1.0
y = 2.0
heading_deg = 90.0
speed_mps = 3.0
[environment]
altitude_m = 1000.0
temperature_c = 15.0
[params]
"sphere.radius_m" = 0.4
[[input]]
t = 0.0
throttle = 0.5
[[input]]
t = 2.0
lean_deg = -10.0
)";

TEST(Scenario, ReadsEveryKey) {
  const Scenario s = parse_scenario_text(kFull, "s.toml");
  EXPECT_EQ(s.track, "incline:grade_pct=8");
  EXPECT_EQ(s.vehicle, "sphere");
  EXPECT_DOUBLE_EQ(s.duration_s, 20.0);
  EXPECT_EQ(s.step_hz, 240);
  EXPECT_EQ(s.output_hz, 100);
  EXPECT_DOUBLE_EQ(*s.start_x, 1.0);
  EXPECT_DOUBLE_EQ(*s.start_heading_deg, 90.0);
  EXPECT_DOUBLE_EQ(s.start_speed_mps, 3.0);
  ASSERT_EQ(s.inputs.size(), 2u);
  EXPECT_EQ(s.inputs[1].values[0].first, "lean_deg");
  Controls c;
  apply_input(s.inputs[0], c);
  apply_input(s.inputs[1], c);
  EXPECT_DOUBLE_EQ(c.throttle, 0.5);  // kept from the first entry
  EXPECT_DOUBLE_EQ(c.lean_deg, -10.0);
}

TEST(Scenario, AbsentStartKeysTakeTheTrackStart) {
  const Scenario s =
      parse_scenario_text("track = \"flat\"\nvehicle = \"sphere\"\nduration_s = 1.0\n", "s.toml");
  EXPECT_FALSE(s.start_x.has_value());
  EXPECT_EQ(s.step_hz, 240);
  EXPECT_EQ(s.output_hz, 100);
}

TEST(Scenario, SetOverridesAnyKey) {
  const Scenario s =
      parse_scenario_text(kFull, "s.toml", ".",
                          {"duration_s=5", "params.sphere.mass_kg=10", "start.x=-3.5",
                           "track=incline:grade_pct=2", "environment.altitude_m=2000"});
  EXPECT_DOUBLE_EQ(s.duration_s, 5.0);
  EXPECT_EQ(s.track, "incline:grade_pct=2");
  EXPECT_DOUBLE_EQ(*s.start_x, -3.5);
  EXPECT_DOUBLE_EQ(toml_of(s.params).get("sphere.mass_kg")->value_or(0.0), 10.0);
  EXPECT_DOUBLE_EQ(toml_of(s.environment).get("altitude_m")->value_or(0.0), 2000.0);
}

// The public Scenario holds its override tables opaque (no TOML type in the public headers):
// copies are independent values, and a moved-from table is empty, not broken.
TEST(Scenario, OverrideTablesAreIndependentValues) {
  Scenario a = parse_scenario_text(kFull, "s.toml", ".", {"params.sphere.mass_kg=10"});
  EXPECT_TRUE(a.params.sets("sphere.mass_kg"));   // nested, from --set
  EXPECT_TRUE(a.params.sets("sphere.radius_m"));  // a quoted dotted key in the file
  EXPECT_FALSE(a.params.sets("sphere.drag_cd"));
  EXPECT_FALSE(a.environment.empty());
  EXPECT_TRUE(
      parse_scenario_text("vehicle = \"sphere\"\ntrack = \"flat\"\nduration_s = 1\n", "t.toml")
          .environment.empty());
  Scenario b = a;
  toml_of(b.params).insert_or_assign("sphere.mass_kg", 20.0);
  EXPECT_DOUBLE_EQ(toml_of(a.params).get("sphere.mass_kg")->value_or(0.0), 10.0);
  EXPECT_DOUBLE_EQ(toml_of(b.params).get("sphere.mass_kg")->value_or(0.0), 20.0);
  EXPECT_NE(a.params.to_toml().find("10"), std::string::npos);
  OverrideTable moved = std::move(b.params);
  EXPECT_TRUE(moved.sets("sphere.mass_kg"));
  EXPECT_TRUE(b.params.empty());  // NOLINT(bugprone-use-after-move): the state is specified
  b.params = a.params;
  EXPECT_TRUE(b.params.sets("sphere.mass_kg"));
}

TEST(Scenario, ParamsReachTheRun) {
  const test::Run run = test::run_text(
      kFull, {"duration_s=0.5", "params.sphere.mass_kg=10", "environment.altitude_m=2000"});
  EXPECT_DOUBLE_EQ(run.summary.params.at("mass_kg"), 10.0);
  EXPECT_DOUBLE_EQ(run.summary.params.at("radius_m"), 0.4);
  EXPECT_DOUBLE_EQ(run.summary.params.at("altitude_m"), 2000.0);
  EXPECT_LT(run.summary.params.at("air_density"), 1.05);
}

struct BadCase {
  const char* what;
  std::string text;
  std::vector<std::string> sets;
  std::string key;
};

// gtest prints parameters by name, not as bytes.
void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.what;
}

class BadScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenario, IsAnErrorNamingTheKey) {
  const BadCase& c = GetParam();
  try {
    const Scenario s = parse_scenario_text(c.text, "bad.toml", ".", c.sets);
    // Some errors only show once the content is resolved.
    MemoryTelemetry sink;
    run_scenario(s, &sink);
    ADD_FAILURE() << c.what << ": accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.key().find(c.key), std::string::npos) << c.what << ": " << e.what();
  }
}

const std::string kBase = "track = \"flat\"\nvehicle = \"sphere\"\nduration_s = 1.0\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, BadScenario,
    ::testing::Values(
        BadCase{"unknown key", kBase + "speed = 3\n", {}, "speed"},
        BadCase{"wrong type",
                "track = \"flat\"\nvehicle = \"sphere\"\nduration_s = \"long\"\n",
                {},
                "duration_s"},
        BadCase{
            "nan", "track = \"flat\"\nvehicle = \"sphere\"\nduration_s = nan\n", {}, "duration_s"},
        BadCase{"negative duration",
                "track = \"flat\"\nvehicle = \"sphere\"\nduration_s = -1.0\n",
                {},
                "duration_s"},
        BadCase{"missing track", "vehicle = \"sphere\"\nduration_s = 1.0\n", {}, "track"},
        BadCase{"no such track", kBase + "", {"track=atlantis"}, "track"},
        BadCase{"bad procedural", kBase, {"track=incline:grade_pct=x"}, "track"},
        BadCase{"no such vehicle", kBase, {"vehicle=unicycle"}, "vehicle"},
        BadCase{"zero step rate", kBase + "step_hz = 0\n", {}, "step_hz"},
        BadCase{"output faster than physics",
                kBase + "step_hz = 100\noutput_hz = 200\n",
                {},
                "output_hz"},
        BadCase{"unknown start key", kBase + "[start]\nz = 3.0\n", {}, "start.z"},
        BadCase{"start infinite", kBase + "[start]\nx = inf\n", {}, "start.x"},
        BadCase{"start off the terrain", kBase + "[start]\nx = 5000.0\n", {}, "start"},
        BadCase{
            "unknown control", kBase + "[[input]]\nt = 0.0\nnitro = 1.0\n", {}, "input[0].nitro"},
        BadCase{"control out of range",
                kBase + "[[input]]\nt = 0.0\nthrottle = 2.0\n",
                {},
                "input[0].throttle"},
        BadCase{"crouch out of range",
                kBase + "[[input]]\nt = 0.0\ncrouch = 1.5\n",
                {},
                "input[0].crouch"},
        BadCase{"input without t", kBase + "[[input]]\nthrottle = 0.5\n", {}, "input[0].t"},
        BadCase{"times not increasing",
                kBase + "[[input]]\nt = 1.0\nthrottle = 0.5\n[[input]]\nt = 1.0\nthrottle = 0.2\n",
                {},
                "input[1].t"},
        BadCase{"unknown param", kBase, {"params.sphere.colour=3"}, "params.sphere.colour"},
        BadCase{
            "param wrong type", kBase, {"params.sphere.mass_kg=heavy"}, "params.sphere.mass_kg"},
        BadCase{"param out of range", kBase, {"params.sphere.mass_kg=-1"}, "sphere.mass_kg"},
        BadCase{
            "unknown environment key", kBase + "[environment]\nfog = 1.0\n", {}, "environment.fog"},
        BadCase{"set unknown key", kBase, {"colour=3"}, "colour"},
        BadCase{"set without value", kBase, {"duration_s"}, "duration_s"},
        BadCase{"malformed toml", "track = \"flat\nvehicle = 1\n", {}, "line 1"}),
    [](const ::testing::TestParamInfo<BadCase>& p) {
      std::string n = p.param.what;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

}  // namespace
}  // namespace singletrack
