"""singletrack.sweep: the grid's full product, locally and on a Dask cluster, byte for byte."""

import io
import subprocess

import numpy as np
import pandas
import pytest

import singletrack

GRID = {"start.speed_mps": [4.0, 6.0, 8.0], "duration_s": [1.0, 1.5]}


def test_the_table_is_the_programs_sweep_table(runner, regression, tmp_path):
    scenario = regression / "motocross_steady_turn.toml"
    done = subprocess.run([runner, str(scenario), "--sweep", "start.speed_mps=4:8:3", "--sweep",
                           "duration_s=1:1.5:2", "--results", str(tmp_path / "r.csv"), "-q"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    program = pandas.read_csv(tmp_path / "r.csv", keep_default_na=False, na_values=[""],
                              float_precision="round_trip")
    table = singletrack.sweep(scenario, GRID)
    assert len(table) == 6
    assert list(table["run"]) == [f"motocross_steady_turn_{i}" for i in range(6)]
    # The first key varies slowest, as --sweep's first axis.
    assert list(table["start.speed_mps"]) == [4.0, 4.0, 6.0, 6.0, 8.0, 8.0]
    assert table.shape == program.shape
    for c in range(table.shape[1]):
        ours, theirs = table.iloc[:, c], program.iloc[:, c]
        if ours.dtype == object:
            assert list(ours.fillna("")) == list(theirs.fillna("").astype(str)), table.columns[c]
        else:
            a, b = ours.to_numpy(dtype=float), theirs.to_numpy(dtype=float)
            assert ((a == b) | (np.isnan(a) & np.isnan(b))).all(), table.columns[c]


def test_a_dict_scenario_bad_points_and_common_sets():
    scenario = {"track": "flat", "vehicle": "sphere", "duration_s": 1.0,
                "start": {"speed_mps": 2.0}}
    table = singletrack.sweep(scenario, {"start.speed_mps": [1.0, -3.0e9, 3.0]},
                              set={"duration_s": 0.5})
    assert list(table["exit_code"]) == [0, 2, 0]
    assert "start.speed_mps" in table["error"][1] and table["error"][0] == ""
    assert list(table["duration_s"].fillna(0.0)) == [0.5, 0.0, 0.5]  # the common set applied
    with pytest.raises(ValueError, match="grid"):
        singletrack.sweep(scenario, {})
    with pytest.raises(ValueError, match="speed"):
        singletrack.sweep(scenario, {"start.speed_mps": 3.0})
    with pytest.raises(ValueError, match="finite"):
        singletrack.sweep(scenario, {"start.speed_mps": [float("nan")]})


# Debian's tornado under Debian's distributed 2022.12 warns of its own event-loop use.
@pytest.mark.filterwarnings("ignore:make_current is deprecated:DeprecationWarning")
def test_a_dask_cluster_gives_every_runs_telemetry_byte_for_byte(regression):
    import distributed  # python3-distributed, installed by tools/install_deps.sh

    scenario = str(regression / "motocross_steady_turn.toml")
    local, local_telemetry = singletrack.sweep(scenario, GRID, telemetry=True)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        remote, remote_telemetry = singletrack.sweep(scenario, GRID, client=client,
                                                     telemetry=True)
    assert len(remote_telemetry) == len(local_telemetry) == 6
    for a, b in zip(local_telemetry, remote_telemetry):
        assert a.encode() == b.encode()
        assert a.startswith("t,")
    pandas.testing.assert_frame_equal(local, remote)
    # Each run's telemetry is what singletrack.run gives for that point.
    one, _ = singletrack.run(scenario, set={"start.speed_mps": 6.0, "duration_s": 1.5})
    rows = pandas.read_csv(io.StringIO(local_telemetry[3]), float_precision="round_trip")
    assert np.array_equal(rows["speed_mps"].to_numpy(), one["speed_mps"])
