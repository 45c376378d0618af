// Replays: recorded runs re-simulate bit for bit in a fresh world (state hashes each second and
// the telemetry's bytes), the header pins the content, and bad replay files are refused.
#include "singletrack/replay.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "singletrack/error.hpp"
#include "test_support.hpp"

namespace singletrack {
namespace {

namespace fs = std::filesystem;

struct Recorded {
  Replay replay;
  std::string csv;
};

Recorded record(const Scenario& scenario) {
  std::ostringstream csv;
  CsvTelemetry sink(csv);
  ReplayRecorder recorder;
  run_scenario(scenario, &sink, &recorder);
  return {recorder.replay(), csv.str()};
}

std::string replay_csv(const Replay& replay, ReplayOutcome* outcome = nullptr, bool force = false) {
  std::ostringstream csv;
  CsvTelemetry sink(csv);
  const ReplayOutcome o = run_replay(replay, "test.replay", &sink, force);
  if (outcome) *outcome = o;
  return csv.str();
}

// The autopilot on the velodrome, and scripted inputs on the motocross that crash and reset:
// each replay reproduces every state hash and the telemetry byte for byte.
TEST(Replay, ReproducesTheRecordedRunBitForBit) {
  const std::vector<std::string> scenarios = {
      "track = \"velodrome\"\nvehicle = \"bicycle\"\nduration_s = 12.0\noutput_hz = 20\n"
      "[autopilot]\nspeed_mps = 12.0\n",
      "track = \"wall:distance_m=15,height_m=1.0,angle_deg=90\"\nvehicle = \"motocross\"\n"
      "duration_s = 9.0\noutput_hz = 50\n[start]\nspeed_mps = 6.0\n[[input]]\nt = 0.0\n"
      "throttle = 0.3\n[[input]]\nt = 1.0\nlean_deg = 5.0\nrider_lean = 0.5\n[[input]]\nt = 1.5\n"
      "lean_deg = 0.0\nbrake_front = 0.2\n",
      // Every control reaches the replay: the rider's steer torque, his sideways shift and his
      // crouch too (format 4; before it they were dropped and such a run diverged).
      "track = \"flat\"\nvehicle = \"bicycle\"\nduration_s = 6.0\noutput_hz = 20\n[start]\n"
      "speed_mps = 7.0\n[[input]]\nt = 0.0\npower_w = 150.0\ncrouch = 1.0\n[[input]]\nt = 1.0\n"
      "steer_torque_nm = 3.0\nrider_side_m = 0.02\n[[input]]\nt = 1.2\nsteer_torque_nm = 0.0\n"
      "crouch = 0.5\n"};
  for (const std::string& text : scenarios) {
    const Recorded rec = record(parse_scenario_text(text, "s.toml"));
    ASSERT_GT(rec.replay.state_hashes.size(), 5u);
    ReplayOutcome o;
    const std::string csv = replay_csv(rec.replay, &o);
    EXPECT_EQ(o.hashes_checked, int(rec.replay.state_hashes.size()));
    EXPECT_EQ(o.hashes_differing, 0) << "first at step " << o.first_divergence_step;
    EXPECT_EQ(csv, rec.csv);
  }
}

// Through the file: what is written reads back as the same replay.
TEST(Replay, WritesAndReadsBackExactly) {
  const Recorded rec = record(parse_scenario_text(
      "track = \"velodrome\"\nvehicle = \"bicycle\"\nduration_s = 3.0\n[autopilot]\nspeed_mps = "
      "10.0\n",
      "s.toml", ".", {"duration_s=4.0"}));
  std::ostringstream a;
  write_replay(rec.replay, a);
  const Replay back = parse_replay(a.str(), "r");
  std::ostringstream b;
  write_replay(back, b);
  EXPECT_EQ(a.str(), b.str());
  EXPECT_EQ(back.steps, 4 * 240);
  EXPECT_EQ(back.header.assignments, std::vector<std::string>{"duration_s=4.0"});
  EXPECT_EQ(replay_csv(back), rec.csv);
}

// Play drives the simulation live and may reset it (R): recorded and replayed alike.
TEST(Replay, LiveControlsAndResetsReplay) {
  const Scenario s = parse_scenario_text(
      "track = \"velodrome\"\nvehicle = \"bicycle\"\nduration_s = 3600.0\noutput_hz = 10\n", "s");
  Simulation sim(s);
  ReplayRecorder recorder;
  recorder.begin(sim);
  MemoryTelemetry live;
  live.begin(sim.columns());
  for (int i = 0; i < 240 * 8; ++i) {
    Controls c;
    c.throttle = 0.6;
    c.lean_deg = i > 480 ? 4.0 * std::sin(i * 0.01) : 0.0;
    sim.set_live_controls(c);
    if (i == 1200) {
      sim.reset_to_checkpoint();
      recorder.after_reset(sim);
    }
    sim.step();
    recorder.after_step(sim);
  }
  ASSERT_EQ(recorder.replay().resets.size(), 1u);
  ReplayOutcome o;
  replay_csv(recorder.replay(), &o);
  EXPECT_EQ(o.hashes_checked, 8);
  EXPECT_EQ(o.hashes_differing, 0);
  EXPECT_EQ(o.summary.final_state.position.x, sim.body().state().position.x);
  EXPECT_EQ(o.summary.final_state.position.y, sim.body().state().position.y);
}

// Play's tuning panel changes parameters mid-run: the replay keeps each change at its step and
// re-applies it, so a tuned run replays bit for bit; without the changes it would not.
TEST(Replay, LiveTuningIsRecordedAndReplayed) {
  const Scenario s = parse_scenario_text(
      "track = \"velodrome\"\nvehicle = \"bicycle\"\nduration_s = 3600.0\noutput_hz = 10\n", "s");
  Simulation sim(s);
  ReplayRecorder recorder;
  recorder.begin(sim);
  std::ostringstream live_csv;
  CsvTelemetry live(live_csv);
  live.begin(sim.columns());
  live.row(sim.row());
  for (int i = 0; i < 240 * 6; ++i) {
    Controls c;
    c.throttle = 0.6;
    c.lean_deg = i > 480 ? 6.0 * std::sin(i * 0.01) : 0.0;
    sim.set_live_controls(c);
    if (i == 600) {
      EXPECT_TRUE(sim.set_tunable("steering.cs", 25.0));
    }
    if (i == 900) {
      EXPECT_TRUE(sim.set_tunable("stabiliser.roll.damping_nm_s_per_rad", 40.0));
      EXPECT_FALSE(sim.set_tunable("steering.cs", 1e9));  // out of range: refused, not kept
    }
    sim.step();
    recorder.after_step(sim);
    if (sim.step_index() % 24 == 0) live.row(sim.row());
  }
  const Replay& replay = recorder.replay();
  ASSERT_EQ(replay.tunings.size(), 2u);
  EXPECT_EQ(replay.tunings[0].step, 600);
  EXPECT_EQ(replay.tunings[1].key, "stabiliser.roll.damping_nm_s_per_rad");

  // Kept as a file and read back, replayed headless: the same telemetry, every hash.
  std::ostringstream file;
  write_replay(replay, file);
  EXPECT_NE(file.str().find("t 600 steering.cs 25\n"), std::string::npos);
  const Replay back = parse_replay(file.str(), "tuned.replay");
  ReplayOutcome o;
  EXPECT_EQ(replay_csv(back, &o), live_csv.str());
  EXPECT_EQ(o.hashes_checked, 6);
  EXPECT_EQ(o.hashes_differing, 0);

  Replay untuned = back;
  untuned.tunings.clear();
  replay_csv(untuned, &o);
  EXPECT_GT(o.hashes_differing, 0);
  EXPECT_EQ(o.first_divergence_step, 720);  // the first hash after the first change

  Replay wrong = back;
  wrong.tunings[0].key = "steering.nothing";
  EXPECT_THROW(replay_csv(wrong), InputError);
}

// The header pins the vehicle file: change it and the replay is refused, naming what changed;
// forced, it runs and the difference shows in the hashes.
TEST(Replay, RefusesContentThatChangedUnlessForced) {
  test::TempDir dir;
  std::string vehicle =
      test::read_file(fs::path(SINGLETRACK_SOURCE_CONTENT_DIR) / "vehicles/bicycle.toml");
  test::write_file(dir / "bike.toml", vehicle);
  const std::string text =
      "track = \"velodrome\"\nvehicle = \"bike.toml\"\nduration_s = 4.0\n[autopilot]\nspeed_mps = "
      "10.0\n";
  test::write_file(dir / "s.toml", text);
  const Recorded rec = record(load_scenario(dir / "s.toml"));
  EXPECT_EQ(replay_csv(rec.replay), rec.csv);  // unchanged: fine

  const auto at = vehicle.find("p_max_w = 800.0");
  ASSERT_NE(at, std::string::npos);
  vehicle.replace(at, 15, "p_max_w = 900.0");
  test::write_file(dir / "bike.toml", vehicle);
  try {
    replay_csv(rec.replay);
    FAIL() << "a changed vehicle file was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "header");
    EXPECT_NE(std::string(e.what()).find("vehicle 'bike.toml'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos);
  }
  ReplayOutcome o;
  replay_csv(rec.replay, &o, true);
  ASSERT_EQ(o.mismatches.size(), 1u);
  EXPECT_GT(o.hashes_differing, 0);  // more power: another run
}

TEST(Replay, OtherPhysicsVersionsAreRefused) {
  Recorded rec = record(
      parse_scenario_text("track = \"flat\"\nvehicle = \"sphere\"\nduration_s = 1.0\n", "s.toml"));
  rec.replay.header.physics_version = "singletrack-physics-0";
  EXPECT_THROW(replay_csv(rec.replay), InputError);
  ReplayOutcome o;
  EXPECT_EQ(replay_csv(rec.replay, &o, true), rec.csv);
  EXPECT_EQ(o.mismatches.size(), 1u);
}

// Every malformed file is an InputError naming the line.
TEST(Replay, MalformedFilesAreRefusedWithTheLine) {
  const Recorded rec = record(
      parse_scenario_text("track = \"flat\"\nvehicle = \"sphere\"\nduration_s = 2.0\n", "s.toml"));
  std::ostringstream good_out;
  write_replay(rec.replay, good_out);
  const std::string good = good_out.str();
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"empty", ""},
      {"magic", replaced("singletrack-replay 4", "singletrack-replay-x 4")},
      {"format", replaced("singletrack-replay 4", "singletrack-replay 7")},
      {"step_hz", replaced("step_hz 240", "step_hz -1")},
      {"bytes", replaced("scenario_bytes ", "scenario_bytes 99999")},
      {"truncated", good.substr(0, good.size() / 2)},
      {"no end", good.substr(0, good.rfind("end "))},
      {"nan", replaced("c 0 0 0 0 0 0 0 0 0 0 0 0", "c 0 nan 0 0 0 0 0 0 0 0 0 0")},
      {"range", replaced("c 0 0 0 0 0 0 0 0 0 0 0 0", "c 0 0 0 0 0 0 95 0 0 0 0 0")},
      {"gear", replaced("c 0 0 0 0 0 0 0 0 0 0 0 0", "c 0 0 0 0 0 0 0 0 1.5 0 0 0")},
      {"short", replaced("c 0 0 0 0 0 0 0 0 0 0 0 0", "c 0 0 0 0 0 0 0 0 0")},
      {"crouch range", replaced("c 0 0 0 0 0 0 0 0 0 0 0 0", "c 0 0 0 0 0 0 0 0 0 0 0 2")},
      {"steer torque range", replaced("c 0 0 0 0 0 0 0 0 0 0 0 0", "c 0 0 0 0 0 0 0 0 0 900 0 0")},
      {"extra", replaced("c 0 0 0 0 0 0 0 0 0 0 0 0", "c 0 0 0 0 0 0 0 0 0 0 0 0 7")},
      {"kind", replaced("h 240 ", "x 240 ")},
      {"hash", replaced("h 240 ", "h 240 zz")},
      {"back", replaced("h 480 ", "h 2 ")},
      {"huge step", replaced("end 480", "end 99999999999999")},
      {"tuning key", replaced("h 240 ", "t 240 steering.cs;rm 1\nh 240 ")},
      {"tuning value", replaced("h 240 ", "t 240 steering.cs nan\nh 240 ")},
      {"tuning short", replaced("h 240 ", "t 240 steering.cs\nh 240 ")},
      {"escape", replaced("\nvehicle sphere", "\nvehicle sph\\qere")},
      {"cut escape", replaced("\nvehicle sphere", "\nvehicle sphere\\")},
      {"tuning in format 1", replaced("singletrack-replay 4", "singletrack-replay 1")
                                 .replace(good.find("h 240 "), 6, "t 240 steering.cs 5\nh 240 ")},
  };
  for (const auto& [name, text] : cases) {
    try {
      parse_replay(text, "bad.replay");
      ADD_FAILURE() << name << ": accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "bad.replay") << name;
      EXPECT_EQ(e.key().rfind("line ", 0), 0u) << name << ": " << e.key();
    }
  }
}

// A format 3 file (before the steer torque, the sideways shift and the crouch were recorded)
// still reads: its controls have eight numbers and those three are 0.
TEST(Replay, AFormatThreeFileStillReads) {
  const Recorded rec = record(
      parse_scenario_text("track = \"flat\"\nvehicle = \"sphere\"\nduration_s = 2.0\n", "s.toml"));
  std::ostringstream out;
  write_replay(rec.replay, out);
  std::string text = out.str();
  text.replace(text.find("singletrack-replay 4"), 20, "singletrack-replay 3");
  const std::string four = "c 0 0 0 0 0 0 0 0 0 0 0 0\n";
  ASSERT_NE(text.find(four), std::string::npos);
  text.replace(text.find(four), four.size(), "c 0 0 0 0 0 0 0 0 0\n");
  const Replay back = parse_replay(text, "old.replay");
  EXPECT_EQ(back.header.format, 3);
  ASSERT_FALSE(back.controls.empty());
  EXPECT_EQ(back.controls.front().controls.crouch, 0.0);
  EXPECT_EQ(replay_csv(back), rec.csv);
}

// The header's values read back whatever they hold: a scenario named with quotes, a backslash,
// a comma, a line break and non-ASCII letters keeps its name and folder through the file.
TEST(Replay, HeaderValuesWithAnyCharactersReadBack) {
  const std::string name = "my \"quoted\", back\\slash\nline two: Zürich Øre";
  const Recorded rec = record(parse_scenario_text(
      "track = \"flat\"\nvehicle = \"sphere\"\nduration_s = 0.5\n", name, "dir\nwith\\odd\r"));
  std::ostringstream out;
  write_replay(rec.replay, out);
  const Replay back = parse_replay(out.str(), "x.replay");
  EXPECT_EQ(back.header.scenario_name, name);
  EXPECT_EQ(back.header.scenario_name, rec.replay.header.scenario_name);
  EXPECT_EQ(back.header.scenario_dir, rec.replay.header.scenario_dir);
  EXPECT_EQ(back.header.track, rec.replay.header.track);
  EXPECT_EQ(back.controls.size(), rec.replay.controls.size());
}

TEST(ContentHash, FolderHashFollowsEveryFileAndName) {
  test::TempDir dir;
  fs::create_directories(dir / "t/sub");
  test::write_file(dir / "t/a.txt", "one");
  test::write_file(dir / "t/sub/b.txt", "two");
  const std::string h0 = content_hash_of_path(dir / "t");
  EXPECT_EQ(h0, content_hash_of_path(dir / "t"));
  test::write_file(dir / "t/sub/b.txt", "twO");
  const std::string h1 = content_hash_of_path(dir / "t");
  EXPECT_NE(h0, h1);
  fs::rename(dir / "t/sub/b.txt", dir / "t/sub/c.txt");
  EXPECT_NE(h1, content_hash_of_path(dir / "t"));
  EXPECT_THROW(content_hash_of_path(dir / "missing"), InputError);
}

}  // namespace
}  // namespace singletrack
