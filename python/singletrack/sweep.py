"""Sweeps: a scenario run over the full product of a grid of values, on local threads or as one
task per run on a Dask cluster (docs/PYTHON.md). The results table is the one singletrack-run
--sweep writes, as a pandas DataFrame."""

import itertools
import os

from . import _singletrack
from ._singletrack import run_sweep_points


def _value_text(key, value):
    """A value as --set reads it: its TOML text (the module's own conversion, as run(set=))."""
    return _singletrack.toml_value_text(value, "grid", key)


def _points(grid):
    if not isinstance(grid, dict) or not grid:
        raise ValueError("grid: expected a dict of dotted scenario keys to lists of values")
    keys = list(grid)
    lists = []
    for key in keys:
        values = grid[key]
        if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
            raise ValueError(f"grid: {key}: expected a list of values")
        values = list(values)
        if not values:
            raise ValueError(f"grid: {key}: no values")
        lists.append(values)
    combos = list(itertools.product(*lists))  # the first key varying slowest, as --sweep
    sets = [[f"{k}={_value_text(k, v)}" for k, v in zip(keys, combo)] for combo in combos]
    return keys, combos, sets


def _run_on_worker(scenario, assignments, telemetry):
    """One run on a Dask worker (a module-level function: Dask pickles it by name)."""
    return run_sweep_points(scenario, [assignments], 1, telemetry)[0]


def sweep(scenario, grid, client=None, set=None, threads=0, telemetry=False):
    """Runs `scenario` (a path or a dict) at every point of `grid` (a dict from a dotted scenario
    key, as --set takes it, to a list of values; the full product is run, the first key varying
    slowest).

    client: None runs the grid here on `threads` threads (0: one per core); a
    dask.distributed.Client runs one task per point on its cluster (the workers need this
    module and the content: the same machine, or the same installation on each).
    set: --set assignments applied to every run (a dict or a list of "KEY=VALUE").
    Returns the results table (pandas DataFrame: `run`, the grid's keys, `exit_code`, the summary
    figures, `error`), and with telemetry=True also each run's telemetry CSV text (the bytes
    singletrack-run --out writes), as (table, telemetry).
    """
    import pandas

    keys, combos, point_sets = _points(grid)
    common = []
    if isinstance(set, dict):
        common = [f"{k}={_value_text(k, v)}" for k, v in set.items()]
    elif set is not None:
        common = [str(a) for a in set]
    point_sets = [common + p for p in point_sets]
    if isinstance(scenario, os.PathLike):
        scenario = os.fspath(scenario)
    if client is None:
        outcomes = run_sweep_points(scenario, point_sets, int(threads) or (os.cpu_count() or 1),
                                    bool(telemetry))
    else:
        futures = client.map(_run_on_worker, [scenario] * len(point_sets), point_sets,
                             [bool(telemetry)] * len(point_sets), pure=False)
        outcomes = client.gather(futures)

    stem = "scenario" if isinstance(scenario, dict) else os.path.splitext(
        os.path.basename(scenario))[0]
    names = _singletrack.summary_figure_names()
    rows = []
    for i, (combo, (exit_code, error, figures, _)) in enumerate(zip(combos, outcomes)):
        values = dict(figures)
        rows.append([f"{stem}_{i}", *combo, exit_code,
                     *(values.get(name, float("nan")) for name in names), error])
    # The columns of singletrack-run --sweep's table (a swept key may share its name with a
    # summary figure, duration_s say: both columns are kept, in that order).
    table = pandas.DataFrame(rows, columns=["run", *keys, "exit_code", *names, "error"])
    if telemetry:
        return table, [o[3] for o in outcomes]
    return table
