"""The Python module's tests run from ctest (tests/CMakeLists.txt) against the build's package:
PYTHONPATH holds build/python, SINGLETRACK_RUN the build's singletrack-run."""

import os
import pathlib

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture
def runner():
    path = os.environ.get("SINGLETRACK_RUN")
    if not path:
        pytest.fail("SINGLETRACK_RUN is not set (run these tests through ctest)")
    return path


@pytest.fixture
def regression():
    return SOURCE / "tests" / "regression"
