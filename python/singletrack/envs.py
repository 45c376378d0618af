"""Gymnasium-style environments over Singletrack's tasks (docs/PYTHON.md).

    env = singletrack.make("Singletrack/Lap-v0", track="velodrome", vehicle="bicycle")
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

The task itself (its observation, reward, termination) is C++ (sim/tasks/), so that VectorEnv
steps many worlds without Python between them; these classes give it the Gymnasium API.
"""

import numpy as np

from . import _singletrack
from .spaces import make_box


class SingletrackEnv:
    """A task by id, with the Gymnasium API: reset, step, spaces, render, save/restore."""

    # "rgb_array": render() gives the player's chase view as an array (height, width, 3) of
    # uint8, drawn off screen (needs a display: X11 or Xvfb).
    metadata = {"render_modes": ["rgb_array"], "render_fps": 60}
    task_id = None

    def __init__(self, render_mode=None, width=640, height=360, **options):
        if self.task_id is None:
            raise TypeError("SingletrackEnv is a base: make a task by id (singletrack.make)")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode {render_mode!r} is not available "
                             f"(there are: {', '.join(self.metadata['render_modes'])})")
        self.render_mode = render_mode
        self.render_size = (int(width), int(height))
        self._viewer = None
        self._rendered_t = None
        self.options = dict(options)
        self._task = _singletrack.Task(self.task_id, self.options)
        self.observation_space = make_box(*self._task.observation_box)
        self.action_space = make_box(*self._task.action_box)
        self.np_random = None
        self._started = False

    @property
    def observation_names(self):
        return self._task.observation_box[0]

    @property
    def action_names(self):
        return self._task.action_box[0]

    @property
    def dt(self):
        """Simulated seconds per step (action_repeat physics steps)."""
        return self._task.action_repeat / self._task.step_hz if self._started else None

    def reset(self, *, seed=None, options=None):
        if options:
            raise ValueError(
                "reset options are not taken: make a new environment with them "
                f"(singletrack.make({self.task_id!r}, **options)); got {sorted(options)}")
        if seed is not None:
            seed = int(seed)
            if seed < 0:
                raise ValueError(f"seed must be >= 0, not {seed}")
            self.action_space.seed(seed)
        obs = self._task.reset(seed)
        self._started = True
        return obs, {"t_s": 0.0, "progress_m": 0.0, "events": []}

    def step(self, action):
        action = np.asarray(action, dtype=np.float64).reshape(-1)
        return self._task.step(action)

    def save(self):
        """The whole state now (a Snapshot): restore(s) goes back to it, bit for bit."""
        return self._task.save()

    def restore(self, snapshot):
        """Back to a saved state; returns the observation there."""
        return self._task.restore(snapshot)

    def render(self):
        """The state now as the player's chase camera sees it: an RGB array (height, width, 3)
        of uint8 in render_mode "rgb_array" (the first call opens a hidden OpenGL context:
        RuntimeError without a display); None without a render mode (Gymnasium's
        convention)."""
        if self.render_mode is None:
            return None
        if not self._started:
            raise RuntimeError("reset() before render()")
        if self._viewer is None:
            from . import _singletrack_render
            self._viewer = _singletrack_render.Viewer(*self.render_size)
        t = self._task.time_s
        dt = 0.0 if self._rendered_t is None or t < self._rendered_t else t - self._rendered_t
        self._rendered_t = t
        return self._viewer.draw(self._task._simulation_capsule(), dt)

    def close(self):
        """Closes the render context, if render() opened one."""
        self._viewer = None

    @property
    def state_hash(self):
        """A hash of the simulation's whole state (equal states, equal hashes)."""
        return self._task.state_hash

    @property
    def unwrapped(self):
        return self

    def __repr__(self):
        return f"<{type(self).__name__} {self.task_id} {self.options}>"


class LapEnv(SingletrackEnv):
    """Singletrack/Lap-v0: ride a track's centerline (content/tasks/lap.toml).

    Action: throttle, brake_front, brake_rear (0..1), lean_deg (the lean target, deg, + = right),
    rider_lean (-1..1, back..forward); clipped to the action space. Observation: the rider's
    state and the centerline ahead in his frame (observation_names). Reward: metres gained along
    the centerline each step, a penalty at a fall or on leaving the line (both end the episode);
    the time limit truncates it."""

    task_id = "Singletrack/Lap-v0"


class BalanceEnv(SingletrackEnv):
    """Singletrack/Balance-v0: the bicycle task of Randløv and Alstrøm (1998): balance a bicycle
    rolling at 10 km/h, hands off the bars' own loop, and ride it to a goal
    (content/tasks/balance.toml).

    Action: steer_torque_nm (the torque on the bars, N m, + = right, up to 2 N m) and
    rider_side_m (the rider's weight shifted sideways, m, + = right, up to 2 cm, plus a uniform
    noise of up to 2 cm); clipped to the action space. The legs hold the speed. Observation: the
    bars' angle and rate, the lean, its rate and acceleration, the speed, and the goal's bearing
    and distance (observation_names). Reward: 0.01 per metre the goal came closer, -1 at a fall
    (the lean past 12 deg), +1 on reaching the goal (both end the episode); the time limit
    truncates it."""

    task_id = "Singletrack/Balance-v0"


_ENVS = {LapEnv.task_id: LapEnv, BalanceEnv.task_id: BalanceEnv}


def make(id, **options):
    """Creates an environment by id, with or without gymnasium installed."""
    try:
        cls = _ENVS[id]
    except KeyError:
        raise ValueError(f"no environment {id!r} (there are: {', '.join(sorted(_ENVS))})") from None
    return cls(**options)


def ids():
    return sorted(_ENVS)


def register_with_gymnasium():
    """Registers every id with gymnasium (when it is importable): gymnasium.make works too."""
    try:
        import gymnasium
    except ImportError:
        return False
    for env_id, cls in _ENVS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=f"{cls.__module__}:{cls.__name__}")
    return True


class VectorEnv:
    """n worlds of one task stepped together on a pool of C++ threads, batched numpy arrays in and
    out. An episode that ends starts again at once (Gymnasium's autoreset): its row of the
    returned observations is the new episode's first, infos["final_observation"][i] its last
    (NaN rows elsewhere) and infos["_final_observation"] says which rows ended."""

    def __init__(self, num_envs, id="Singletrack/Lap-v0", threads=0, **options):
        if id not in _ENVS:
            raise ValueError(f"no environment {id!r} (there are: {', '.join(sorted(_ENVS))})")
        self.num_envs = int(num_envs)
        self._vector = _singletrack.Vector(id, self.num_envs, dict(options), int(threads))
        self.single_observation_space = make_box(*self._vector.observation_box)
        self.single_action_space = make_box(*self._vector.action_box)
        names, low, high = self._vector.observation_box
        self.observation_space = make_box(names, np.tile(low, (self.num_envs, 1)),
                                          np.tile(high, (self.num_envs, 1)))
        names, low, high = self._vector.action_box
        self.action_space = make_box(names, np.tile(low, (self.num_envs, 1)),
                                     np.tile(high, (self.num_envs, 1)))

    @property
    def threads(self):
        return self._vector.threads

    def reset(self, *, seed=None, options=None):
        if options:
            raise ValueError("reset options are not taken: make a new VectorEnv with them")
        obs = self._vector.reset(None if seed is None else int(seed))
        return obs, {}

    def step(self, actions):
        actions = np.ascontiguousarray(actions, dtype=np.float64)
        obs, rewards, terminated, truncated, final = self._vector.step(actions)
        ended = terminated | truncated
        infos = {}
        if ended.any():
            infos = {"final_observation": final, "_final_observation": ended}
        return obs, rewards, terminated, truncated, infos

    def step_in_cpp(self, actions, steps):
        """Steps `steps` times with fixed actions without returning to Python (the benchmark's
        measure of what the Python loop costs). Returns the wall time, s."""
        return self._vector.step_in_cpp(np.ascontiguousarray(actions, dtype=np.float64), steps)

    def close(self):
        pass
