"""singletrack.run: the same numbers as singletrack-run, and bad input as ValueError."""

import csv
import io
import json
import math
import subprocess

import numpy as np
import pytest

import singletrack


def read_csv(text):
    rows = list(csv.reader(io.StringIO(text)))
    return rows[0], rows[1:]


def run_program(runner, *args):
    return subprocess.run([runner, *args], capture_output=True, text=True)


def assert_same_as_program(telemetry, header, rows):
    assert list(telemetry) == header
    assert all(len(telemetry[name]) == len(rows) for name in header)
    for c, name in enumerate(header):
        column = telemetry[name]
        if column.dtype == np.float64:
            program = np.array([float(r[c]) for r in rows])
            # Bit for bit: the CSV holds each number in shortest round-trip form.
            same = (column == program) | (np.isnan(column) & np.isnan(program))
            assert same.all(), f"{name}: first differs at row {int(np.argmin(same))}"
        else:
            assert list(column) == [r[c] for r in rows], name


@pytest.mark.parametrize("case", ["motocross_steady_turn", "autopilot_velodrome_bicycle"])
def test_run_gives_the_numbers_singletrack_run_writes(runner, regression, tmp_path, case):
    scenario = regression / f"{case}.toml"
    out = tmp_path / "t.csv"
    done = run_program(runner, str(scenario), "--out", str(out), "--summary", str(tmp_path / "s.json"))
    assert done.returncode == 0, done.stderr
    telemetry, summary = singletrack.run(scenario)
    assert_same_as_program(telemetry, *read_csv(out.read_text()))
    program_summary = json.loads((tmp_path / "s.json").read_text())
    program_summary.pop("wall_s")
    summary.pop("wall_s")
    assert summary == program_summary


def test_a_dict_scenario_is_the_file_with_the_same_keys(runner, tmp_path):
    text = ('track = "flat"\nvehicle = "bicycle"\nduration_s = 3.0\nstep_hz = 240\n'
            '[start]\nspeed_mps = 5.0\nroll_deg = 2.0\n[[input]]\nt = 0.5\nthrottle = 0.4\n')
    (tmp_path / "s.toml").write_text(text)
    done = run_program(runner, str(tmp_path / "s.toml"), "--out", str(tmp_path / "t.csv"))
    assert done.returncode == 0, done.stderr
    telemetry, _ = singletrack.run({
        "track": "flat", "vehicle": "bicycle", "duration_s": 3.0, "step_hz": 240,
        "start": {"speed_mps": 5.0, "roll_deg": np.float64(2.0)},
        "input": [{"t": 0.5, "throttle": 0.4}]})
    assert_same_as_program(telemetry, *read_csv((tmp_path / "t.csv").read_text()))


def test_set_is_the_programs_set(runner, regression, tmp_path):
    scenario = regression / "motocross_steady_turn.toml"
    done = run_program(runner, str(scenario), "--set", "duration_s=2.5", "--set",
                       "start.speed_mps=9", "--out", str(tmp_path / "t.csv"))
    assert done.returncode == 0, done.stderr
    header, rows = read_csv((tmp_path / "t.csv").read_text())
    as_dict, _ = singletrack.run(scenario, set={"duration_s": 2.5, "start.speed_mps": 9})
    as_list, _ = singletrack.run(str(scenario), set=["duration_s=2.5", "start.speed_mps=9"])
    assert_same_as_program(as_dict, header, rows)
    assert_same_as_program(as_list, header, rows)


# The hostile cases the program is tested with, and more: each must be a ValueError carrying
# exactly the message singletrack-run prints after "error: ".
HOSTILE = {
    "unknown_key": 'track = "flat"\nvehicle = "sphere"\nduration_s = 1.0\nwheels = 3\n',
    "wrong_type": 'track = "flat"\nvehicle = "sphere"\nduration_s = true\n',
    "nan": 'track = "flat"\nvehicle = "sphere"\nduration_s = nan\n',
    "inf": 'track = "flat"\nvehicle = "sphere"\nduration_s = inf\n',
    "negative_duration": 'track = "flat"\nvehicle = "sphere"\nduration_s = -2.0\n',
    "absurd_duration": 'track = "flat"\nvehicle = "sphere"\nduration_s = 1e30\n',
    "absurd_step_hz": 'track = "flat"\nvehicle = "sphere"\nduration_s = 1.0\nstep_hz = 100000000\n',
    "missing_track": 'vehicle = "sphere"\nduration_s = 1.0\n',
    "no_such_track": 'track = "atlantis"\nvehicle = "sphere"\nduration_s = 1.0\n',
    "no_such_vehicle": 'track = "flat"\nvehicle = "unicycle"\nduration_s = 1.0\n',
    "bad_param": 'track = "flat"\nvehicle = "bicycle"\nduration_s = 1.0\n[params]\n"frame.mass_kg" = -5.0\n',
    "bad_input_time": ('track = "flat"\nvehicle = "bicycle"\nduration_s = 1.0\n'
                       '[[input]]\nt = -1.0\nthrottle = 0.5\n'),
    "not_toml": 'track = "flat\nvehicle = sphere\n',
    "huge_procedural": 'track = "flat:size_m=1e12"\nvehicle = "sphere"\nduration_s = 1.0\n',
}


@pytest.mark.parametrize("name", sorted(HOSTILE))
def test_hostile_scenarios_raise_the_programs_message(runner, tmp_path, name):
    path = tmp_path / f"{name}.toml"
    path.write_text(HOSTILE[name])
    done = run_program(runner, str(path))
    assert done.returncode == 2, done.stderr
    program_message = done.stderr.strip().splitlines()[-1]
    assert program_message.startswith("error: ")
    with pytest.raises(ValueError) as raised:
        singletrack.run(path)
    assert str(raised.value) == program_message[len("error: "):]
    # The scenario's own file, even where the bad value lands in a vehicle file ([params]).
    assert str(raised.value).startswith(str(path) + ": ")


@pytest.mark.parametrize("scenario, key", [
    ({"track": "flat", "vehicle": "sphere", "duration_s": math.nan}, "duration_s"),
    ({"track": "flat", "vehicle": "sphere", "duration_s": object()}, "duration_s"),
    ({"track": "flat", "vehicle": "sphere", "duration_s": 1.0, 3: 4}, "3"),
    ({"track": "flat", "vehicle": "sphere", "duration_s": 1.0, "start": {"speed_mps": "fast"}},
     "start.speed_mps"),
])
def test_bad_dicts_raise_naming_the_key(scenario, key):
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        singletrack.run(scenario)


def test_bad_set_and_arguments_raise():
    base = {"track": "flat", "vehicle": "sphere", "duration_s": 1.0}
    with pytest.raises(ValueError, match="nonsense"):
        singletrack.run(base, set={"nonsense": 1})
    with pytest.raises(ValueError, match="KEY=VALUE"):
        singletrack.run(base, set=["duration_s"])
    with pytest.raises(ValueError, match="scenario"):
        singletrack.run(42)
    with pytest.raises(ValueError, match="file"):
        singletrack.run("/nonexistent/scenario.toml")
