"""The environments' Gymnasium API contract, checked directly (gymnasium is not a Debian
package: these tests run without it), and what the Lap task promises."""

import math

import numpy as np
import pytest

import singletrack

LAP = "Singletrack/Lap-v0"


def zero_action(env, throttle=0.3):
    a = np.zeros(env.action_space.shape)
    a[list(env.action_names).index("throttle")] = throttle
    return a


def test_make_by_id_and_by_class():
    assert LAP in singletrack.ids()
    env = singletrack.make(LAP)
    assert isinstance(env, singletrack.LapEnv)
    assert isinstance(singletrack.LapEnv(), singletrack.SingletrackEnv)
    with pytest.raises(ValueError, match="Lap-v0"):
        singletrack.make("Singletrack/Nothing-v0")


def test_reset_and_step_follow_the_gymnasium_api():
    env = singletrack.make(LAP)
    obs, info = env.reset(seed=0)
    assert isinstance(info, dict)
    assert obs.dtype == np.float64 and obs.shape == env.observation_space.shape
    assert env.observation_space.contains(obs)
    assert len(env.observation_names) == obs.shape[0]
    assert env.action_space.shape == (5,)
    assert list(env.action_names) == ["throttle", "brake_front", "brake_rear", "lean_deg",
                                      "rider_lean"]
    out = env.step(env.action_space.sample())
    assert len(out) == 5
    obs, reward, terminated, truncated, info = out
    assert obs.shape == env.observation_space.shape
    assert isinstance(reward, float) and math.isfinite(reward)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert set(info) >= {"t_s", "progress_m", "line_offset_m", "events"}
    assert info["t_s"] == pytest.approx(env.dt)


def test_the_box_stand_in_has_gymnasiums_fields():
    box = singletrack.Box([0.0, -1.0], [1.0, math.inf], names=("a", "b"))
    assert box.shape == (2,) and box.dtype == np.float64 and box.names == ("a", "b")
    box.seed(4)
    x = box.sample()
    assert box.contains(x) and x in box
    assert not box.contains([2.0, 0.0])


def test_a_seeded_reset_is_reproducible_and_within_the_documented_ranges():
    env = singletrack.make(LAP)
    names = list(env.observation_names)
    starts = []
    for seed in range(12):
        a, _ = env.reset(seed=seed)
        b, _ = env.reset(seed=seed)
        assert np.array_equal(a, b)
        starts.append(a)
        # content/tasks/lap.toml: speed 4..7 m/s, 1 m either side of the line, 3 deg off it.
        assert 4.0 - 1e-6 <= a[names.index("speed_mps")] <= 7.0 + 0.05
        assert abs(a[names.index("line_offset_m")]) <= 1.0 + 1e-6
        assert abs(a[names.index("heading_error_rad")]) <= math.radians(3.0) + 0.02
    assert len({s.tobytes() for s in starts}) == len(starts)  # different seeds, different starts
    # Unseeded resets go on from the generator: a sequence, reproducible from its first seed.
    env.reset(seed=7)
    seq_a = [env.reset()[0] for _ in range(3)]
    env.reset(seed=7)
    seq_b = [env.reset()[0] for _ in range(3)]
    assert all(np.array_equal(x, y) for x, y in zip(seq_a, seq_b))


def test_an_episode_replays_bit_for_bit_from_its_seed():
    def episode():
        env = singletrack.make(LAP, time_limit_s=3.0)
        env.reset(seed=11)
        rng = np.random.default_rng(5)
        out = []
        while True:
            obs, reward, terminated, truncated, _ = env.step(env.action_space.low + rng.random(5)
                                                             * (env.action_space.high - env.action_space.low) * 0.3)
            out.append((obs.tobytes(), reward))
            if terminated or truncated:
                return out
    assert episode() == episode()


def test_the_time_limit_truncates():
    env = singletrack.make(LAP, time_limit_s=1.0, action_repeat=6)
    env.reset(seed=1)
    steps = 0
    while True:
        _, _, terminated, truncated, info = env.step(zero_action(env))
        steps += 1
        if terminated or truncated:
            break
    assert truncated and not terminated
    assert steps == 40  # 1 s x 240 Hz / 6
    assert info["t_s"] == pytest.approx(1.0)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(zero_action(env))


def test_the_reward_is_progress_along_the_centerline():
    env = singletrack.make(LAP, time_limit_s=5.0, progress_per_m=2.0)
    obs, _ = env.reset(seed=2)
    names = list(env.observation_names)
    total = 0.0
    for _ in range(300):
        obs, reward, terminated, truncated, info = env.step(zero_action(env, 0.5))
        total += reward
        if terminated or truncated:
            break
    assert not terminated
    assert info["progress_m"] > 20.0  # 5 s at 4..7 m/s
    assert total == pytest.approx(2.0 * info["progress_m"])
    assert obs[names.index("speed_mps")] > 3.0


def test_a_fall_terminates_with_its_penalty():
    # Hard on the front brake at speed: the bicycle pitches over (seed 001 sec. 2.6).
    env = singletrack.make(LAP, speed_mps=[9.0, 9.0], fall=-25.0, time_limit_s=10.0)
    env.reset(seed=3)
    action = zero_action(env, 0.0)
    action[list(env.action_names).index("brake_front")] = 1.0
    for _ in range(600):
        _, reward, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            break
    assert terminated and not truncated
    assert "fall_start" in info["events"]
    assert reward < -20.0


def test_leaving_the_line_terminates():
    env = singletrack.make(LAP, max_line_offset_m=1.5, off_line=-3.0)
    env.reset(seed=4)
    action = zero_action(env, 0.4)
    action[list(env.action_names).index("lean_deg")] = 15.0
    for _ in range(900):
        _, reward, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            break
    assert terminated and "off_line" in info["events"]
    assert abs(info["line_offset_m"]) > 1.5


def test_save_and_restore_go_back_bit_for_bit():
    env = singletrack.make(LAP)
    env.reset(seed=9)
    rng = np.random.default_rng(1)
    # Riding on: some throttle, a little lean either way.
    actions = [np.array([0.2 + 0.3 * rng.random(), 0, 0, rng.uniform(-4, 4), rng.uniform(-1, 1)])
               for _ in range(80)]
    for a in actions[:30]:
        env.step(a)
    snapshot = env.save()
    assert isinstance(snapshot, singletrack.Snapshot)
    first = [env.step(a) for a in actions[30:]]
    back = env.restore(snapshot)
    assert back.shape == env.observation_space.shape
    again = [env.step(a) for a in actions[30:]]
    for x, y in zip(first, again):
        assert x[0].tobytes() == y[0].tobytes() and x[1:4] == y[1:4]
    # A snapshot carries across environments of the same task.
    other = singletrack.make(LAP)
    other.restore(snapshot)
    assert other.step(actions[30])[0].tobytes() == first[0][0].tobytes()


def test_bad_actions_and_options_are_value_errors():
    env = singletrack.make(LAP)
    env.reset(seed=0)
    with pytest.raises(ValueError, match="NaN"):
        env.step([math.nan, 0, 0, 0, 0])
    with pytest.raises(ValueError, match="5 components"):
        env.step([0.1, 0.2])
    # Out of the box: clipped, not refused.
    env.step([5.0, -1.0, 0.0, 500.0, 3.0])
    for options, key in [({"time_limit_s": -1.0}, "options: episode.time_limit_s: must be"),
                         ({"warp_drive": 1}, "warp_drive"),
                         ({"action_repeat": 0}, "action_repeat"),
                         ({"time_limit_s": "long"}, "time_limit_s"),
                         ({"speed_mps": [7.0, 4.0]}, "speed_mps"),
                         ({"track": "atlantis"}, "track"),
                         ({"vehicle": "sphere"}, "single-track"),
                         ({"track": "flat"}, "centerline"),
                         ({"episode.nothing": 1}, "episode.nothing")]:
        with pytest.raises(ValueError, match=key):
            singletrack.make(LAP, **options)
    with pytest.raises(ValueError):
        env.reset(seed=0, options={"track": "offroad"})
    with pytest.raises(ValueError):
        env.reset(seed=-1)
    assert env.render() is None
    with pytest.raises(ValueError, match="render_mode 'ansi'"):
        singletrack.make(LAP, render_mode="ansi")


def test_options_choose_the_track_vehicle_and_observation():
    env = singletrack.make(LAP, track="offroad", vehicle="motocross", lookahead_m=[8.0, 16.0])
    obs, _ = env.reset(seed=0)
    assert env.observation_names[-4:] == ["ahead_8m_x_m", "ahead_8m_y_m", "ahead_16m_x_m",
                                          "ahead_16m_y_m"]
    assert obs.shape == (13 + 4,)
    # A scenario table over the task's.
    env = singletrack.make(LAP, scenario={"track": "mountain_road", "step_hz": 480})
    env.reset(seed=0)
    assert env.dt == pytest.approx(4 / 480)
