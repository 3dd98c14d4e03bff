"""Shared setup of the pytest suite of the paa module (tests/python/).

CTest runs it with PYTHONPATH=<build>/python, PAA_SOURCE_DIR and PAA_BINARY_DIR set
(tests/python/CMakeLists.txt); run by hand from the repository root it falls back to build/.
"""
import os
import pathlib
import sys

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("PAA_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
BINARY_DIR = pathlib.Path(os.environ.get("PAA_BINARY_DIR", SOURCE_DIR / "build"))
sys.path.insert(0, str(BINARY_DIR / "python"))


@pytest.fixture(scope="session")
def paa_cli():
    """The command line built beside the module."""
    path = BINARY_DIR / "paa"
    if not path.exists():
        pytest.fail(f"{path}: the paa command is not built")
    return path


# A small sweep of the default device (grid 2 x 4 = 8 points in chunks of 2): a few tenths of
# a second on one thread; chunks of 2 give the progress callback several reports.
SMALL_SWEEP = {
    "test": {"drive": "impact", "mass": 3.0, "speed": 5.0},
    "sweep": {
        "design": "grid",
        "chunk_size": 2,
        "rtol": 1e-8,
        "parameter": [
            {"name": "test.speed", "values": [3.0, 5.0]},
            {"name": "initial.pressure", "min": 2.0e5, "max": 8.0e5, "points": 4},
        ],
        "limits": {"stroke_used": {"max": 0.095}},
    },
}


@pytest.fixture
def small_sweep():
    import copy
    return copy.deepcopy(SMALL_SWEEP)
