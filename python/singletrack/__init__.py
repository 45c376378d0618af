"""Singletrack: single-track vehicle dynamics on Bullet, from Python (docs/PYTHON.md).

    import singletrack
    telemetry, summary = singletrack.run("tests/regression/steady_turn.toml")
    env = singletrack.make("Singletrack/Lap-v0")
"""

from ._singletrack import Snapshot, __version__, physics_version
from ._singletrack import run as _run
from .envs import BalanceEnv, LapEnv, SingletrackEnv, VectorEnv, ids, make, register_with_gymnasium
from .spaces import Box
from .sweep import sweep


def run(scenario, set=None):
    """Runs a scenario to its end, as `singletrack-run` does.

    scenario: a scenario file's path, or a dict with the keys a scenario file holds.
    set: a dict of dotted keys to values ({"start.speed_mps": 6}), or a list of "KEY=VALUE"
    strings, applied over it as --set is.
    Returns (telemetry, summary): telemetry a dict of numpy arrays by column name (text columns
    as object arrays), summary the run's summary (the JSON singletrack-run prints) as a dict.
    Bad input raises ValueError with the message the programs print (file, key, reason).
    """
    return _run(scenario, set)


register_with_gymnasium()

__all__ = ["run", "sweep", "make", "ids", "BalanceEnv", "LapEnv", "SingletrackEnv", "VectorEnv", "Box", "Snapshot",
           "__version__", "physics_version", "register_with_gymnasium"]
