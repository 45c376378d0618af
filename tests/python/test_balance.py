"""Singletrack/Balance-v0 through Python: the bicycle task of Randløv and Alstrøm (1998) with
the Gymnasium API (checked directly, without gymnasium), and what the task promises -- hands
off the bicycle falls, balanced by steer torque alone it reaches the goal."""

import math

import numpy as np
import pytest

import singletrack

BALANCE = "Singletrack/Balance-v0"


def steer_into_the_fall(env, obs, goal_gain=0.1):
    """A rider's balance law by torque on the bars: towards the lean and its rate, against the
    bars' own angle and rate; an outer loop leans towards the goal."""
    o = dict(zip(env.observation_names, obs))
    lean_wanted = float(np.clip(-goal_gain * o["goal_bearing_rad"], -0.08, 0.08))
    torque = (20 * (o["roll_rad"] - lean_wanted) + 4 * o["roll_rate_rad_s"] - 5 * o["steer_rad"]
              - 0.5 * o["steer_rate_rad_s"])
    return np.array([torque, 0.0])


def episode(env, policy, seed):
    obs, _ = env.reset(seed=seed)
    total = 0.0
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        total += reward
        if terminated or truncated:
            return total, terminated, truncated, info


def test_made_by_id_and_class_with_the_gymnasium_api():
    assert BALANCE in singletrack.ids()
    env = singletrack.make(BALANCE)
    assert isinstance(env, singletrack.BalanceEnv)
    assert list(env.action_names) == ["steer_torque_nm", "rider_side_m"]
    assert env.action_space.low.tolist() == [-2.0, -0.02]
    assert env.action_space.high.tolist() == [2.0, 0.02]
    assert list(env.observation_names) == [
        "steer_rad", "steer_rate_rad_s", "roll_rad", "roll_rate_rad_s", "roll_accel_rad_s2",
        "speed_mps", "goal_bearing_rad", "goal_distance_m"]
    obs, info = env.reset(seed=3)
    assert env.observation_space.contains(obs)
    assert obs[-1] == pytest.approx(100.0, abs=0.5)  # the goal 100 m from the start
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    assert isinstance(reward, float) and math.isfinite(reward)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert set(info) >= {"t_s", "progress_m", "goal_distance_m", "roll_deg", "events"}


def test_hands_off_it_falls_and_steering_into_the_fall_reaches_the_goal():
    env = singletrack.make(BALANCE, goal_distance_m=40.0, time_limit_s=40.0)
    total, terminated, _, info = episode(env, lambda obs: np.zeros(2), seed=1)
    assert terminated and "fallen" in info["events"] and info["t_s"] < 4.0
    assert total < -0.9
    total, terminated, _, info = episode(env, lambda obs: steer_into_the_fall(env, obs), seed=1)
    assert terminated and "goal" in info["events"], info
    assert total == pytest.approx(0.01 * info["progress_m"] + 1.0)
    # The legs hold Randløv and Alstrøm's 10 km/h.
    assert info["progress_m"] / info["t_s"] == pytest.approx(10 / 3.6, rel=0.1)


def test_seeded_episodes_repeat_and_save_restore_goes_back():
    env = singletrack.make(BALANCE, time_limit_s=2.0)
    a = [episode(env, lambda obs: steer_into_the_fall(env, obs), seed=9)[0] for _ in range(2)]
    assert a[0] == a[1]
    obs, _ = env.reset(seed=9)
    for _ in range(10):
        obs = env.step(steer_into_the_fall(env, obs))[0]
    saved = env.save()
    after = [env.step(np.array([0.3, 0.01]))[0] for _ in range(20)]
    env.restore(saved)
    again = [env.step(np.array([0.3, 0.01]))[0] for _ in range(20)]
    assert all(np.array_equal(x, y) for x, y in zip(after, again))


def test_bad_options_and_actions_are_value_errors():
    with pytest.raises(ValueError, match="max_lean_deg"):
        singletrack.make(BALANCE, max_lean_deg=0.0)
    env = singletrack.make(BALANCE)
    env.reset(seed=0)
    with pytest.raises(ValueError):
        env.step(np.array([0.0]))
    with pytest.raises(ValueError):
        env.step(np.array([math.nan, 0.0]))
