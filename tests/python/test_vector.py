"""VectorEnv: n worlds stepped on C++ threads give what n single environments give."""

import numpy as np
import pytest

import singletrack

LAP = "Singletrack/Lap-v0"


def actions_for(space, rng, n):
    low, high = space.low[0], space.high[0]
    return low + rng.random((n, low.shape[0])) * (high - low) * 0.3


def test_shapes_and_spaces():
    vec = singletrack.VectorEnv(3, time_limit_s=2.0)
    obs, info = vec.reset(seed=5)
    assert obs.shape == (3,) + vec.single_observation_space.shape
    assert vec.action_space.shape == (3, 5)
    out = vec.step(np.zeros((3, 5)))
    assert [x.shape for x in out[:4]] == [obs.shape, (3,), (3,), (3,)]
    assert out[2].dtype == np.bool_ and out[3].dtype == np.bool_
    with pytest.raises(ValueError, match="shape"):
        vec.step(np.zeros((2, 5)))
    with pytest.raises(ValueError):
        singletrack.VectorEnv(0)
    with pytest.raises(ValueError, match="warp"):
        singletrack.VectorEnv(2, warp=1)


def test_rows_are_the_single_environments_and_threads_do_not_matter():
    n, steps = 4, 120
    rng = np.random.default_rng(3)
    space = singletrack.VectorEnv(n, time_limit_s=1.5).action_space
    actions = [actions_for(space, rng, n) for _ in range(steps)]
    results = []
    for threads in (1, 3):
        vec = singletrack.VectorEnv(n, threads=threads, time_limit_s=1.5)
        obs, _ = vec.reset(seed=20)
        trace = [obs]
        for a in actions:
            obs, rewards, terminated, truncated, _ = vec.step(a)
            trace.append(np.concatenate([obs.ravel(), rewards, terminated, truncated]))
        results.append(np.concatenate([t.ravel() for t in trace]))
    assert results[0].tobytes() == results[1].tobytes()

    # Row i is a single environment reset with seed 20 + i and stepped alike (until its first
    # episode ends: after that the vector starts it again from its own generator).
    vec = singletrack.VectorEnv(n, time_limit_s=1.5)
    vobs, _ = vec.reset(seed=20)
    singles = [singletrack.make(LAP, time_limit_s=1.5) for _ in range(n)]
    sobs = [e.reset(seed=20 + i)[0] for i, e in enumerate(singles)]
    assert all(np.array_equal(vobs[i], sobs[i]) for i in range(n))
    running = [True] * n
    compared = 0
    for a in actions[:80]:
        vobs, vrew, vterm, vtrunc, infos = vec.step(a)
        for i, e in enumerate(singles):
            if not running[i]:
                continue
            o, r, term, trunc, _ = e.step(a[i])
            if term or trunc:  # the vector's row starts again: its last is the final observation
                running[i] = False
                assert infos["final_observation"][i].tobytes() == o.tobytes()
            else:
                assert o.tobytes() == vobs[i].tobytes()
            assert r == vrew[i] and (term, trunc) == (bool(vterm[i]), bool(vtrunc[i]))
            compared += 1
    assert compared > 100


def test_an_ended_episode_starts_again_and_keeps_its_last_observation():
    vec = singletrack.VectorEnv(2, time_limit_s=0.5)
    vec.reset(seed=1)
    for step in range(1, 100):
        obs, _, terminated, truncated, infos = vec.step(np.zeros((2, 5)))
        if truncated.any():
            break
    assert step == 30 and truncated.all()  # 0.5 s x 240 Hz / 4
    assert infos["_final_observation"].all()
    final = infos["final_observation"]
    assert final.shape == obs.shape and np.isfinite(final).all()
    assert not np.array_equal(final, obs)  # obs: the next episode's first
    obs, *_ = vec.step(np.zeros((2, 5)))
    assert np.isfinite(obs).all()
