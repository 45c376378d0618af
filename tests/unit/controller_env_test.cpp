// The controller API: reset/step, actions that act, episodes that do not depend on what ran
// before them (each a fresh world; the shared track and probe scene change nothing), events.
#include "singletrack/controller_env.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "singletrack/error.hpp"

namespace singletrack {
namespace {

Scenario episode(const std::string& track = "flat:size_m=300", double duration = 3.0) {
  return parse_scenario_text("track = \"" + track + "\"\nvehicle = \"bicycle\"\nduration_s = " +
                                 std::to_string(duration) + "\n[start]\nspeed_mps = 5.0\n",
                             "episode");
}

std::vector<std::vector<double>> rollout(ControllerEnv& env, const Scenario& s, double lean) {
  std::vector<std::vector<double>> features;
  Observation o = env.reset(s);
  features.push_back(o.features);
  while (!o.done) {
    Controls c;
    c.throttle = 0.3;
    c.lean_deg = lean;
    o = env.step(c);
    features.push_back(o.features);
  }
  return features;
}

TEST(ControllerEnv, StepsAnEpisodeToItsEndWithActionsThatAct) {
  ControllerEnv env(4);
  Observation o = env.reset(episode());
  EXPECT_EQ(o.step, 0);
  EXPECT_FALSE(o.done);
  EXPECT_EQ(o.features.size(), env.feature_names().size());
  EXPECT_EQ(env.feature_names().front(), "t");
  int steps = 0;
  Controls hard;
  hard.throttle = 1.0;
  while (!o.done) {
    o = env.step(hard);
    ++steps;
  }
  EXPECT_EQ(o.step, 3 * 240);
  EXPECT_EQ(steps, 3 * 240 / 4);
  EXPECT_GT(std::hypot(o.body.velocity.x, o.body.velocity.y), 6.0);  // full effort sped it up
  EXPECT_GT(o.effort.fatigue, 0.0);
  EXPECT_THROW(env.step(hard), std::logic_error);
  EXPECT_THROW(ControllerEnv(0), std::invalid_argument);
}

// Episode 3 of an env that ran others on the same track gives what a fresh env's first gives.
TEST(ControllerEnv, EpisodesDoNotDependOnTheOnesBefore) {
  // The velodrome's probe scene is windowed (its grid is large): the windows the earlier
  // episodes left must not change a result.
  ControllerEnv used(2), fresh(2);
  rollout(used, episode("velodrome"), 10.0);
  rollout(used, episode("velodrome"), -20.0);
  EXPECT_EQ(rollout(used, episode("velodrome"), 15.0), rollout(fresh, episode("velodrome"), 15.0));
  rollout(used, episode("incline:grade_pct=5,size_m=300"), 0.0);  // another track between
  EXPECT_EQ(rollout(used, episode(), 15.0), rollout(fresh, episode(), 15.0));
}

TEST(ControllerEnv, EventsComeWithTheObservation) {
  ControllerEnv env(1);
  Observation o = env.reset(episode("wall:distance_m=4,height_m=1,angle_deg=90,size_m=200", 2.0));
  std::vector<std::string> events;
  Controls c;
  c.throttle = 0.5;
  while (!o.done) {
    o = env.step(c);
    events.insert(events.end(), o.events.begin(), o.events.end());
  }
  EXPECT_NE(std::find(events.begin(), events.end(), "over_the_bars"), events.end());
  EXPECT_NE(std::find(events.begin(), events.end(), "fall_start"), events.end());
  EXPECT_THROW(env.reset(parse_scenario_text("track = \"nowhere\"\nvehicle = \"bicycle\"\n"
                                             "duration_s = 1.0\n",
                                             "s")),
               InputError);
}

// save() / restore(): a branch taken from a saved point rides exactly as the episode would
// have from there, whatever ran in between (another branch, another scenario).
TEST(ControllerEnv, ARestoredEpisodeStepsOnAsTheSavedOneWould) {
  ControllerEnv env(4);
  EXPECT_THROW(env.save(), std::logic_error);
  Observation o = env.reset(episode("wall:distance_m=4,height_m=1,angle_deg=90,size_m=200", 3.0));
  Controls c;
  c.throttle = 0.5;
  c.lean_deg = 5.0;
  for (int i = 0; i < 20; ++i) o = env.step(c);
  const ControllerEnv::Snapshot saved = env.save();
  const Observation at_save = o;
  std::vector<std::vector<double>> first;
  while (!o.done) first.push_back((o = env.step(c)).features);

  env.reset(episode("velodrome"));  // something else in between
  env.step(Controls{});
  o = env.restore(saved);
  EXPECT_EQ(o.step, at_save.step);
  EXPECT_EQ(o.features, at_save.features);
  std::vector<std::vector<double>> again;
  while (!o.done) again.push_back((o = env.step(c)).features);
  EXPECT_EQ(again, first);
}

}  // namespace
}  // namespace singletrack
