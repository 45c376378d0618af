// Batch runs and sweeps: independent worlds on several threads give what one-at-a-time runs
// give; the sweep's grid and results table.
#include "singletrack/batch.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "singletrack/error.hpp"
#include "test_support.hpp"

namespace singletrack {
namespace {

TEST(Batch, TwoThreadsGiveTheBytesOfOneAtATime) {
  test::TempDir dir;
  std::vector<std::string> texts = {
      "track = \"velodrome\"\nvehicle = \"bicycle\"\nduration_s = 6.0\n[autopilot]\nspeed_mps = "
      "11.0\n",
      "track = \"incline:grade_pct=6\"\nvehicle = \"motocross\"\nduration_s = 5.0\n[[input]]\nt = "
      "0.0\nthrottle = 0.4\n",
      "track = \"flat\"\nvehicle = \"sphere\"\nduration_s = 5.0\n[start]\nspeed_mps = 3.0\n",
      "track = \"bank:angle_deg=20\"\nvehicle = \"bicycle\"\nduration_s = 5.0\n[start]\nspeed_mps "
      "= 7.0\n"};
  std::vector<BatchJob> serial, parallel;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    // (the number named first: GCC 12 warns falsely of "literal" + std::string&& once inlined)
    const std::string n = std::to_string(i);
    const auto s = dir / ("s" + n + ".toml");
    test::write_file(s, texts[i]);
    serial.push_back({s, {}, dir / ("a" + n + ".csv"), {}});
    parallel.push_back({s, {}, dir / ("b" + n + ".csv"), {}});
  }
  const auto one = run_batch(serial, 1), two = run_batch(parallel, 2);
  for (std::size_t i = 0; i < texts.size(); ++i) {
    ASSERT_EQ(one[i].exit_code, 0) << one[i].error;
    ASSERT_EQ(two[i].exit_code, 0) << two[i].error;
    EXPECT_EQ(test::read_file(serial[i].csv), test::read_file(parallel[i].csv)) << i;
    EXPECT_EQ(one[i].summary.distance_m, two[i].summary.distance_m);
  }
}

TEST(Batch, ABadScenarioFailsAloneWithItsError) {
  test::TempDir dir;
  test::write_file(dir / "good.toml", "track = \"flat\"\nvehicle = \"sphere\"\nduration_s = 1.0\n");
  test::write_file(dir / "bad.toml", "track = \"flat\"\nvehicle = \"sphere\"\nduration_s = -1.0\n");
  const auto r = run_batch({{dir / "good.toml", {}, {}, {}},
                            {dir / "bad.toml", {}, {}, {}},
                            {dir / "none.toml", {}, {}, {}}},
                           2);
  EXPECT_EQ(r[0].exit_code, 0);
  EXPECT_EQ(r[1].exit_code, 2);
  EXPECT_NE(r[1].error.find("duration_s"), std::string::npos) << r[1].error;
  EXPECT_EQ(r[2].exit_code, 2);
}

// A job may carry its scenario as text (a Python dict's) and keep its telemetry in memory: the
// same bytes as the file's run writes, and an error names the text's name.
TEST(Batch, AScenarioAsTextKeepsItsTelemetryInMemory) {
  test::TempDir dir;
  const std::string text =
      "track = \"flat\"\nvehicle = \"sphere\"\nduration_s = 1.0\n[start]\nspeed_mps = 2.0\n";
  test::write_file(dir / "s.toml", text);
  BatchJob from_file{dir / "s.toml", {"start.speed_mps=3"}, dir / "file.csv", {}};
  BatchJob from_text{dir.path(), {"start.speed_mps=3"}, {}, {}};
  from_text.scenario_text = text;
  from_text.scenario_name = "scenario (dict)";
  from_text.keep_telemetry = true;
  BatchJob bad = from_text;
  bad.assignments = {"duration_s=-1"};
  const auto r = run_batch({from_file, from_text, bad}, 2);
  ASSERT_EQ(r[0].exit_code, 0) << r[0].error;
  ASSERT_EQ(r[1].exit_code, 0) << r[1].error;
  EXPECT_EQ(r[1].telemetry_csv, test::read_file(dir / "file.csv"));
  EXPECT_TRUE(r[0].telemetry_csv.empty());  // written to its file, not kept
  EXPECT_EQ(r[2].exit_code, 2);
  EXPECT_NE(r[2].error.find("scenario (dict)"), std::string::npos) << r[2].error;
}

TEST(Sweep, AxesAndGrid) {
  const SweepAxis a = parse_sweep("start.speed_mps=2:8:4");
  EXPECT_EQ(a.key, "start.speed_mps");
  EXPECT_EQ(a.value(0), 2.0);
  EXPECT_EQ(a.value(1), 4.0);
  EXPECT_EQ(a.value(3), 8.0);
  const SweepAxis b = parse_sweep("environment.altitude_m=0:1000:2");
  const auto grid = sweep_grid({a, b});
  ASSERT_EQ(grid.size(), 8u);
  EXPECT_EQ(grid[0], (std::vector<double>{2, 0}));
  EXPECT_EQ(grid[1], (std::vector<double>{2, 1000}));
  EXPECT_EQ(grid[7], (std::vector<double>{8, 1000}));
  EXPECT_EQ(sweep_assignments({a, b}, grid[3]),
            (std::vector<std::string>{"start.speed_mps=4", "environment.altitude_m=1000"}));
  EXPECT_EQ(parse_sweep("x=5:5:1").value(0), 5.0);
  for (const char* bad : {"x", "=1:2:3", "x=1:2", "x=1:2:3:4", "x=a:2:3", "x=1:2:0", "x=1:2:2.5",
                          "x=nan:2:3", "x=1:inf:3", "x=1:2:100000"})
    EXPECT_THROW(parse_sweep(bad), InputError) << bad;
  EXPECT_THROW(sweep_grid({parse_sweep("a=0:1:10000"), parse_sweep("b=0:1:10000")}), InputError);
}

// The sweep's table: a row per run with the swept values; the physics shows through (a faster
// start rolls farther).
TEST(Sweep, ResultsTableHasARowPerRun) {
  test::TempDir dir;
  test::write_file(dir / "s.toml", "track = \"flat\"\nvehicle = \"sphere\"\nduration_s = 3.0\n");
  const std::vector<SweepAxis> axes = {parse_sweep("start.speed_mps=1:4:3")};
  const auto grid = sweep_grid(axes);
  std::vector<BatchJob> jobs;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    jobs.push_back({dir / "s.toml", sweep_assignments(axes, grid[i]), {}, {}});
    names.push_back("s_" + std::to_string(i));
  }
  const auto results = run_batch(jobs, 2);
  std::ostringstream table;
  write_results_table(table, axes, grid, names, results);
  std::istringstream in(table.str());
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("run,start.speed_mps,exit_code,duration_s,steps,distance_m,", 0), 0u);
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].rfind("s_1,2.5,0,3,720,", 0), 0u) << rows[1];
  EXPECT_LT(results[0].summary.distance_m, results[1].summary.distance_m);
  EXPECT_LT(results[1].summary.distance_m, results[2].summary.distance_m);
}

}  // namespace
}  // namespace singletrack
