// The regression suite's machinery: [expect] tables, checks that fail when they should, the
// golden-trace diff and the telemetry CSV reader.
#include "singletrack/expectations.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "singletrack/error.hpp"
#include "test_support.hpp"

namespace singletrack {
namespace {

const char* kCase = R"(
track = "incline:grade_pct=8"
vehicle = "sphere"
duration_s = 3.0
output_hz = 10
[start]
heading_deg = 180.0
speed_mps = 1.0
)";

struct Checked {
  CheckReport report;
  int failed = 0;
};

Checked check(const std::string& expect) {
  test::TempDir dir;
  test::write_file(dir / "c.toml", std::string(kCase) + expect);
  const CheckCase c = load_check_case(dir / "c.toml");
  std::ostringstream csv;
  CsvTelemetry sink(csv);
  const RunSummary s = run_scenario(c.scenario, &sink);
  Checked out;
  out.report = check_run(c.expect, s, parse_telemetry_csv(csv.str(), "run"));
  for (const auto& l : out.report.lines) out.failed += l.rfind("FAIL", 0) == 0;
  return out;
}

// 1 + 3 (5/7) g sin(atan 0.08) = 2.676 m/s after 3 s.
TEST(Expectations, PassWhenTheRunMeetsThemAndFailEachKindOtherwise) {
  const Checked good = check(R"(
[expect.summary]
final_speed_mps = [2.60, 2.75]
falls = [0, 0]
[expect.events]
forbidden = ["fall_start"]
[[expect.window]]
column = "speed_mps"
from_s = 1.0
to_s = 2.0
min = 1.4
max = 2.2
mean = [1.7, 1.9]
reaches_max = 2.0
)");
  EXPECT_TRUE(good.report.passed);
  EXPECT_EQ(good.failed, 0);
  EXPECT_EQ(good.report.lines.size(), 7u);

  const Checked bad = check(R"(
[expect.summary]
final_speed_mps = [3.0, 4.0]
best_lap_s = [1.0, 100.0]
[expect.events]
required = ["lap"]
[expect.events.count]
landing = [1, 2]
[[expect.window]]
column = "speed_mps"
from_s = 1.0
to_s = 2.0
max = 1.5
reaches_min = 1.0
[[expect.window]]
column = "no_such_column"
min = 0.0
)");
  EXPECT_FALSE(bad.report.passed);
  EXPECT_EQ(bad.failed, 7);
  const std::string all = [&] {
    std::string s;
    for (const auto& l : bad.report.lines) s += l + "\n";
    return s;
  }();
  EXPECT_NE(all.find("FAIL summary.final_speed_mps = 2.67"), std::string::npos) << all;
  EXPECT_NE(all.find("FAIL summary.best_lap_s = none"), std::string::npos) << all;
  EXPECT_NE(all.find("FAIL event 'lap' required: 0 seen"), std::string::npos) << all;
  EXPECT_NE(all.find("no such column"), std::string::npos) << all;
}

TEST(Expectations, BadTablesAreErrorsNamingTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"[expect.summary]\nspeed = [0, 1]\n", "expect.summary.speed"},
      {"[expect.summary]\nfalls = [2, 1]\n", "expect.summary.falls"},
      {"[expect.summary]\nfalls = [0]\n", "expect.summary.falls"},
      {"[expect.events]\nrequired = \"lap\"\n", "expect.events.required"},
      {"[[expect.window]]\ncolumn = \"x\"\n", "expect.window[0].column"},
      {"[[expect.window]]\ncolumn = \"x\"\nmin = 0\nfrom_s = 5.0\nto_s = 1.0\n",
       "expect.window[0].to_s"},
      {"[expect.golden]\nfile = \"../x.csv\"\ntolerance = 0.0\n", "expect.golden.file"},
      {"[expect.golden]\nfile = \"x.csv\"\n", "expect.golden.tolerance"},
      {"[expect]\nsurprise = 1\n", "expect.surprise"},
      {"", "expect"},
  };
  for (const auto& [text, key] : cases) {
    test::TempDir dir;
    test::write_file(dir / "c.toml", std::string(kCase) + text);
    try {
      load_check_case(dir / "c.toml");
      ADD_FAILURE() << text << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key) << text;
      EXPECT_EQ(e.file(), (dir / "c.toml").string());
    }
  }
}

TEST(Expectations, AGoldenTraceCatchesAColumnThatMoved) {
  test::TempDir dir;
  test::write_file(dir / "c.toml", std::string(kCase) +
                                       "[expect.golden]\nfile = \"g.csv\"\ntolerance = 1e-9\n"
                                       "[expect.golden.tolerances]\nz = 0.5\n");
  const CheckCase c = load_check_case(dir / "c.toml");
  std::ostringstream csv;
  CsvTelemetry sink(csv);
  const RunSummary s = run_scenario(c.scenario, &sink);
  test::write_file(dir / "g.csv", csv.str());
  const TelemetryTable run = parse_telemetry_csv(csv.str(), "run");
  EXPECT_TRUE(check_run(c.expect, s, run).passed);
  // Nudge x in one row and z (within its own tolerance) in another.
  TelemetryTable moved = run;
  moved.rows[12][std::size_t(moved.index("x"))] = "1234.5";
  moved.rows[20][std::size_t(moved.index("z"))] = "0.25";
  const CheckReport r = check_run(c.expect, s, moved);
  EXPECT_FALSE(r.passed);
  int moved_columns = 0;
  for (const ColumnDiff& d : r.golden_diffs)
    if (d.moved) {
      ++moved_columns;
      EXPECT_EQ(d.column, "x");
      EXPECT_DOUBLE_EQ(d.first_t, 1.2);
    }
  EXPECT_EQ(moved_columns, 1);
}

TEST(TelemetryDiff, NamesTheColumnsThatMovedAndRefusesOtherShapes) {
  const TelemetryTable a = parse_telemetry_csv("t,x,y,event\n0,1,2,\n0.1,1.5,2,lap\n", "a");
  const TelemetryTable b = parse_telemetry_csv("t,x,y,event\n0,1,2.25,\n0.1,1.5,2,landing\n", "b");
  const auto d = diff_telemetry(a, b, {{"y", 0.5}}, 0.0);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_FALSE(d[0].moved);  // x
  EXPECT_FALSE(d[1].moved);  // y within 0.5
  EXPECT_DOUBLE_EQ(d[1].max_abs_diff, 0.25);
  EXPECT_TRUE(d[2].moved);  // event text
  EXPECT_NE(d[2].note.find("'lap' became 'landing'"), std::string::npos);
  EXPECT_TRUE(diff_telemetry(a, b, {}, 0.0)[1].moved);
  EXPECT_THROW(diff_telemetry(a, parse_telemetry_csv("t,x\n0,1\n", "c"), {}, 0.0), InputError);
  EXPECT_THROW(
      diff_telemetry(a, parse_telemetry_csv("t,x,y,event\n0,1,2,\n0.2,1,2,\n", "d"), {}, 0.0),
      InputError);
  const auto missing =
      diff_telemetry(a, parse_telemetry_csv("t,x,event\n0,1,\n0.1,1.5,lap\n", "e"), {}, 0.0);
  EXPECT_TRUE(missing[1].moved);
  EXPECT_NE(missing[1].note.find("missing"), std::string::npos);
}

TEST(TelemetryCsv, MalformedFilesAreRefusedWithTheLine) {
  for (const auto& [text, line] :
       std::vector<std::pair<std::string, std::string>>{{"", "line 0"},
                                                        {"x,y\n1,2\n", "line 1"},
                                                        {"t,,y\n", "line 1"},
                                                        {"t,x\n0,1\n0.1\n", "line 3"},
                                                        {"t,x\nnan,1\n", "line 2"},
                                                        {"t,x\nabc,1\n", "line 2"}}) {
    try {
      parse_telemetry_csv(text, "f.csv");
      ADD_FAILURE() << text << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), line) << text;
    }
  }
  const TelemetryTable t = parse_telemetry_csv("t,x,surface\r\n0,1,grass\r\n0.5,2,dirt\r\n", "ok");
  EXPECT_EQ(t.numbers("x"), (std::vector<double>{1, 2}));
  EXPECT_TRUE(t.numeric("x"));
  EXPECT_FALSE(t.numeric("surface"));
  EXPECT_THROW(t.numbers("nope"), InputError);
}

}  // namespace
}  // namespace singletrack
