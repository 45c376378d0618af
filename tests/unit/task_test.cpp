// The tasks for learning controllers (sim/tasks/): the centerline tracker, the worker pool and
// Lap-v0 through make_task, as the Python module drives them (tests/python/ holds the API's).
#include <gtest/gtest.h>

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
