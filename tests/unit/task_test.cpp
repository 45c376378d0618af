// The tasks for learning controllers (sim/tasks/): the centerline tracker, the worker pool,
// Lap-v0 and Balance-v0 through make_task, as the Python module drives them (tests/python/ holds
// the API's).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numbers>

#include "singletrack/error.hpp"
#include "singletrack/task_env.hpp"
#include "singletrack/vector_task_env.hpp"
#include "tasks/centerline_progress.hpp"
#include "tasks/worker_pool.hpp"

namespace singletrack {
namespace {

// A closed square, 10 m a side, counter-clockwise, points every 1 m.
std::vector<Vec3d> square() {
  std::vector<Vec3d> p;
  const Vec3d corners[] = {{0, 0, 0}, {10, 0, 0}, {10, 10, 0}, {0, 10, 0}};
  for (int side = 0; side < 4; ++side) {
    const Vec3d a = corners[side], b = corners[(side + 1) % 4];
    for (int i = 0; i < 10; ++i)
      p.push_back({a.x + (b.x - a.x) * i / 10.0, a.y + (b.y - a.y) * i / 10.0, 0});
  }
  return p;
}

TEST(CenterlineProgress, PlacesAlongAndAcrossTheLine) {
  CenterlineProgress line(square(), true, 5.0);
  EXPECT_DOUBLE_EQ(line.length_m(), 40.0);
  auto place = line.locate({3.5, 0.4, 0});  // on the first side, left of it (inside the loop)
  EXPECT_NEAR(place.s_m, 3.5, 1e-12);
  EXPECT_NEAR(place.offset_m, 0.4, 1e-12);
  EXPECT_NEAR(place.heading_rad, 0.0, 1e-12);
  place = line.locate({10.3, 6.0, 0});  // the second side, outside: to the right
  EXPECT_NEAR(place.s_m, 16.0, 1e-12);
  EXPECT_NEAR(place.offset_m, -0.3, 1e-12);
  EXPECT_NEAR(place.heading_rad, std::numbers::pi / 2, 1e-12);
  // Across the seam of the loop the advance is the short way round.
  EXPECT_NEAR(line.advance_m(39.0, 1.0), 2.0, 1e-12);
  EXPECT_NEAR(line.advance_m(1.0, 39.0), -2.0, 1e-12);
  const Vec3d p = line.point_at(41.0);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 0.0, 1e-12);
}

TEST(CenterlineProgress, SearchesNearTheLastPlaceOnALineThatDoublesBack) {
  // A hairpin: out along y = 0, back along y = 2 (an open line).
  std::vector<Vec3d> p;
  for (int i = 0; i <= 50; ++i) p.push_back({double(i), 0, 0});
  for (int i = 50; i >= 0; --i) p.push_back({double(i), 2, 0});
  CenterlineProgress line(p, false, 10.0);
  // Riding out at x = 20 slightly nearer the return leg (y = 1.2): still on the way out.
  line.locate({18, 0.1, 0});
  const auto place = line.locate({20, 1.2, 0});
  EXPECT_NEAR(place.s_m, 20.0, 1e-9);
  // Put far away (after a fall), the whole line is searched: the nearest point overall.
  line.relocate();
  EXPECT_NEAR(line.locate({20, 1.2, 0}).s_m, 50 + 2 + 30, 1e-9);
  EXPECT_THROW(CenterlineProgress({{0, 0, 0}}, false, 1.0), std::invalid_argument);
}

TEST(WorkerPool, RunsEveryIndexOnceAndPassesTheFirstErrorOn) {
  WorkerPool pool(3);
  for (int round = 0; round < 50; ++round) {
    std::vector<std::atomic<int>> hits(37);
    pool.run(hits.size(), [&](std::size_t i) { ++hits[i]; });
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1);
  }
  EXPECT_THROW(pool.run(8,
                        [](std::size_t i) {
                          if (i == 5) throw std::runtime_error("five");
                        }),
               std::runtime_error);
  std::atomic<int> after = 0;
  pool.run(4, [&](std::size_t) { ++after; });  // still works after an error
  EXPECT_EQ(after.load(), 4);
}

TEST(LapTask, RidesRestoresAndRefusesBadOptions) {
  auto task = make_task("Singletrack/Lap-v0", "time_limit_s = 1.0\n");
  const auto first = task->reset(42);
  ASSERT_EQ(first.size(), task->observation_space().size());
  std::vector<double> ride(task->action_space().size(), 0.0);
  ride[0] = 0.3;
  for (int i = 0; i < 20; ++i) task->step(ride);
  const auto saved = task->save();
  std::vector<TaskStep> on;
  for (int i = 0; i < 40; ++i) on.push_back(task->step(ride));
  EXPECT_TRUE(on.back().truncated);  // 1 s = 60 actions (240 Hz, 4 steps an action)
  task->restore(*saved);
  for (int i = 0; i < 40; ++i) {
    const TaskStep again = task->step(ride);
    ASSERT_EQ(again.observation, on[std::size_t(i)].observation) << i;
    ASSERT_EQ(again.reward, on[std::size_t(i)].reward);
  }
  EXPECT_GT(on.back().progress_m, 3.5);  // 1 s from 4..7 m/s
  EXPECT_EQ(task->reset(42), first);

  EXPECT_THROW(make_task("Singletrack/Nothing-v0"), std::invalid_argument);
  try {
    make_task("Singletrack/Lap-v0", "action_repeat = 0\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "options");
    EXPECT_EQ(e.key(), "episode.action_repeat");
  }
  EXPECT_THROW(make_task("Singletrack/Lap-v0", "track = \"flat\"\n"), InputError);
  EXPECT_THROW(make_task("Singletrack/Lap-v0", "vehicle = \"sphere\"\n"), InputError);
}

// Balance-v0's observation by name (the task's own list, so a reordering does not silently
// feed the controller below the wrong component).
struct BalanceView {
  const Box& space;
  const std::vector<double>& obs;
  double operator[](const std::string& name) const {
    const auto it = std::find(space.names.begin(), space.names.end(), name);
    EXPECT_NE(it, space.names.end()) << name;
    return obs[std::size_t(it - space.names.begin())];
  }
};

// A rider's balance law for a bicycle steered by torque: steer into the fall (torque towards the
// lean and its rate), against the bars' own angle and rate; an outer loop leans towards the goal.
std::vector<double> balance_by_steering(const Box& space, const std::vector<double>& obs,
                                        double goal_gain) {
  const BalanceView o{space, obs};
  const double lean_wanted = std::clamp(-goal_gain * o["goal_bearing_rad"], -0.08, 0.08);
  return {20 * (o["roll_rad"] - lean_wanted) + 4 * o["roll_rate_rad_s"] - 5 * o["steer_rad"] -
              0.5 * o["steer_rate_rad_s"],
          0.0};
}

struct Episode {
  std::vector<TaskStep> steps;
  double total = 0;
};
Episode ride(TaskEnv& task, std::uint64_t seed, double goal_gain, bool hands_off) {
  Episode e;
  std::vector<double> obs = task.reset(seed);
  while (true) {
    const std::vector<double> action =
        hands_off ? std::vector<double>{0.0, 0.0}
                  : balance_by_steering(task.observation_space(), obs, goal_gain);
    e.steps.push_back(task.step(action));
    e.total += e.steps.back().reward;
    obs = e.steps.back().observation;
    if (e.steps.back().terminated || e.steps.back().truncated) return e;
  }
}

bool has_event(const TaskStep& s, const std::string& name) {
  return std::find(s.events.begin(), s.events.end(), name) != s.events.end();
}

// Randløv and Alstrøm's task on the free-steering bicycle: at 10 km/h, below its self-stable
// speeds, with nobody's hands on the bars it falls within seconds; steering into the fall by
// torque alone (at most their 2 N m) holds it up, and leaning towards the goal reaches it.
TEST(BalanceTask, FallsHandsOffBalancesBySteerTorqueAndReachesTheGoal) {
  auto task = make_task("Singletrack/Balance-v0", "time_limit_s = 60.0\ngoal_distance_m = 60.0\n");
  const Box& actions = task->action_space();
  ASSERT_EQ(actions.names, (std::vector<std::string>{"steer_torque_nm", "rider_side_m"}));
  EXPECT_EQ(actions.low, (std::vector<double>{-2.0, -0.02}));
  EXPECT_EQ(actions.high, (std::vector<double>{2.0, 0.02}));
  ASSERT_EQ(task->observation_space().size(), 8u);

  const Episode hands_off = ride(*task, 1, 0.0, true);
  EXPECT_TRUE(hands_off.steps.back().terminated);
  EXPECT_TRUE(has_event(hands_off.steps.back(), "fallen"));
  EXPECT_LT(hands_off.steps.back().t_s, 4.0);
  EXPECT_LT(hands_off.total, -0.9);  // the fall's -1 and a few cm towards the goal

  const Episode balanced = ride(*task, 1, 0.1, false);
  EXPECT_TRUE(has_event(balanced.steps.back(), "goal")) << balanced.steps.back().t_s;
  EXPECT_FALSE(has_event(balanced.steps.back(), "fallen"));
  // 50 m closer at 10 km/h: about 18 s; the reward is 0.01 a metre closer and the goal's +1.
  EXPECT_NEAR(balanced.steps.back().t_s, 50.0 / 2.7778, 4.0);
  EXPECT_NEAR(balanced.total, 0.01 * balanced.steps.back().progress_m + 1.0, 1e-9);
  double max_roll = 0;
  for (const TaskStep& s : balanced.steps)
    for (const auto& [name, value] : s.figures)
      if (name == "roll_deg") max_roll = std::max(max_roll, std::abs(value));
  EXPECT_LT(max_roll, 10.0);  // clear of the 12 deg that is a fall
  // Only the bars' torque balances it: the same law hands-off of the goal (gain 0) rides on up.
  auto longer = make_task("Singletrack/Balance-v0", "time_limit_s = 20.0\n");
  const Episode straight = ride(*longer, 2, 0.0, false);
  EXPECT_TRUE(straight.steps.back().truncated);
}

TEST(BalanceTask, SeededStartsRestoresAndBadOptions) {
  auto task = make_task("Singletrack/Balance-v0", "time_limit_s = 2.0\n");
  const auto first = task->reset(5);
  EXPECT_EQ(task->reset(5), first);
  EXPECT_NE(task->reset(6), first);
  task->reset(5);
  for (int i = 0; i < 10; ++i) task->step(balance_by_steering(task->observation_space(), first, 0));
  const auto saved = task->save();
  std::vector<TaskStep> on;
  for (int i = 0; i < 30; ++i) {
    on.push_back(task->step({0.5, 0.01}));  // the shift's noise comes from the saved generator
  }
  task->restore(*saved);
  for (int i = 0; i < 30; ++i) {
    const TaskStep again = task->step({0.5, 0.01});
    ASSERT_EQ(again.observation, on[std::size_t(i)].observation) << i;
    ASSERT_EQ(again.reward, on[std::size_t(i)].reward);
  }
  // A snapshot of another task is refused.
  auto lap = make_task("Singletrack/Lap-v0", "time_limit_s = 1.0\n");
  lap->reset(1);
  EXPECT_THROW(task->restore(*lap->save()), std::invalid_argument);
  EXPECT_THROW(task->step({0.0}), std::invalid_argument);
  EXPECT_THROW(task->step({std::nan(""), 0.0}), std::invalid_argument);
  for (const char* bad : {"max_lean_deg = 0.0\n", "max_steer_torque_nm = -1.0\n",
                          "roll_deg = [2.0, 1.0]\n", "speed_mps = nan\n"}) {
    try {
      make_task("Singletrack/Balance-v0", bad);
      FAIL() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "options") << bad;
    }
  }
  EXPECT_THROW(make_task("Singletrack/Balance-v0", "vehicle = \"sphere\"\n"), InputError);
}

TEST(VectorTaskEnv, TheThreadCountDoesNotChangeTheResults) {
  const auto run = [](int threads) {
    VectorTaskEnv vec("Singletrack/Lap-v0", 3, "time_limit_s = 0.5\n", threads);
    const std::size_t w = vec.observation_space().size(), a = vec.action_space().size();
    std::vector<double> obs(3 * w), final_obs(3 * w), rewards(3), actions(3 * a, 0.0);
    std::vector<std::uint8_t> terminated(3), truncated(3);
    for (std::size_t i = 0; i < 3; ++i) actions[i * a] = 0.1 * double(i + 1);
    vec.reset(7, obs.data());
    std::vector<double> trace = obs;
    for (int s = 0; s < 45; ++s) {  // through one autoreset (30 actions an episode)
      vec.step(actions.data(),
               {obs.data(), rewards.data(), terminated.data(), truncated.data(), final_obs.data()});
      trace.insert(trace.end(), obs.begin(), obs.end());
      trace.insert(trace.end(), rewards.begin(), rewards.end());
    }
    return trace;
  };
  EXPECT_EQ(run(1), run(3));
}

}  // namespace
}  // namespace singletrack
