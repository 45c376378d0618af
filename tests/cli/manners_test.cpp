// Every program's manners (tools/common/program_cli.hpp, progress.hpp): --version names the
// project's and the physics' versions, --help shows the defaults, a misuse of the command line
// is one clean line and exit 2, and the long runs show their progress only when asked or on a
// terminal -- never into a pipe, never with --quiet.
#include <gtest/gtest.h>

#include <algorithm>

#include "progress.hpp"
#include "singletrack/replay.hpp"
#include "singletrack/version.hpp"
#include "test_support.hpp"

namespace singletrack {
namespace {

const std::vector<std::pair<std::string, std::string>> kPrograms = {
    {SINGLETRACK_RUN_PATH, "singletrack-run"}, {HEIGHTMAP_BAKE_PATH, "heightmap_bake"},
    {MAKE_TRACK_PATH, "make_track"},           {MAKE_HILLS_PATH, "make_hills"},
    {PLOT_TELEMETRY_PATH, "plot_telemetry"},   {CONTROLLER_EXAMPLE_PATH, "controller_example"},
    {TRACK_PREVIEW_PATH, "track_preview"},     {MAKE_MODELS_PATH, "make_models"},
    {CHAOS_RUNNER_PATH, "chaos_runner"},       {PLAYER_PATH, "singletrack"}};

TEST(ProgramManners, EveryProgramAnswersVersion) {
  for (const auto& [path, name] : kPrograms) {
    const auto r = test::run_process({path, "--version"});
    EXPECT_EQ(r.exit_code, 0) << name << r.err;
    EXPECT_EQ(r.out, name + " " + kVersion + " (" + kPhysicsVersion + ")\n") << name;
  }
}

TEST(ProgramManners, HelpShowsTheDefaults) {
  const auto run = test::run_process({SINGLETRACK_RUN_PATH, "--help"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("--jobs INT:INT in [1 - 1024]=1"), std::string::npos) << run.out;
  // The modes are groups, with examples at the end.
  for (const char* group : {"Batch and sweep:", "Replay:", "Regression check:", "Examples:"})
    EXPECT_NE(run.out.find(group), std::string::npos) << group;
  const auto bake = test::run_process({HEIGHTMAP_BAKE_PATH, "--help"});
  EXPECT_EQ(bake.exit_code, 0);
  EXPECT_NE(bake.out.find("--pick TEXT:{highest,lowest}=highest"), std::string::npos) << bake.out;
  const auto play = test::run_process({PLAYER_PATH, "--help"});
  EXPECT_NE(play.out.find("--width INT:INT in [320 - 7680]=1280"), std::string::npos) << play.out;
}

TEST(ProgramManners, AMisuseIsOneCleanLine) {
  for (const auto& [path, name] : kPrograms) {
    const auto r = test::run_process({path, "--no-such-option"});
    EXPECT_EQ(r.exit_code, 2) << name;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << name << ": " << r.err;
    EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << name << ": " << r.err;
    // What is wrong first: the unknown option, or a required one missing.
    EXPECT_TRUE(r.err.find("--no-such-option") != std::string::npos ||
                r.err.find("required") != std::string::npos)
        << name << ": " << r.err;
    EXPECT_NE(r.err.find("--help"), std::string::npos) << name;
  }
  // The runner's own rules name the option once.
  test::TempDir dir;
  test::write_file(dir / "a.toml", "track = \"flat\"\nvehicle = \"sphere\"\nduration_s = 0.1\n");
  test::write_file(dir / "b.toml", "track = \"flat\"\nvehicle = \"sphere\"\nduration_s = 0.1\n");
  const auto r = test::run_process(
      {SINGLETRACK_RUN_PATH, (dir / "a.toml").string(), (dir / "b.toml").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "error: command line: --out-dir: several scenarios need a folder for their "
            "outputs\n");
}

TEST(ProgramManners, ProgressShowsOnlyWhenAskedOrOnATerminal) {
  EXPECT_EQ(progress_line(37, 120, 10.0, "runs"), "  37/120 runs  3.7/s  0:22 left");
  EXPECT_EQ(progress_line(0, 5, 0.0, "runs"), "  0/5 runs  0/s");
  EXPECT_EQ(progress_line(5, 5, 2.0, "episodes"), "  5/5 episodes  2.5/s");
  test::TempDir dir;
  test::write_file(dir / "s.toml", "track = \"flat\"\nvehicle = \"sphere\"\nduration_s = 0.2\n");
  const std::vector<std::string> sweep = {
      SINGLETRACK_RUN_PATH, (dir / "s.toml").string(), "--sweep", "start.speed_mps=0:2:4",
      "--results",          (dir / "r.csv").string()};
  // Into a pipe (the test's): nothing on stderr.
  const auto piped = test::run_process(sweep);
  ASSERT_EQ(piped.exit_code, 0) << piped.err;
  EXPECT_EQ(piped.err, "");
  std::vector<std::string> asked = sweep;
  asked.push_back("--progress");
  const auto shown = test::run_process(asked);
  ASSERT_EQ(shown.exit_code, 0);
  EXPECT_NE(shown.err.find("4/4 runs"), std::string::npos) << shown.err;
  asked.push_back("--quiet");
  EXPECT_EQ(test::run_process(asked).err, "");
  const auto chaos =
      test::run_process({CHAOS_RUNNER_PATH, "--episodes-per-pair", "1", "--duration", "0.2",
                         "--tracks", "flat", "--vehicles", "sphere", "--progress"});
  EXPECT_EQ(chaos.exit_code, 0) << chaos.out << chaos.err;
  EXPECT_NE(chaos.err.find("1/1 episodes"), std::string::npos) << chaos.err;
}

}  // namespace
}  // namespace singletrack
