"""What the Python tests share: where the source tree and the taugait binary are."""
import os
import pathlib

import pytest

SOURCE = pathlib.Path(os.environ.get("TAUGAIT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
RESULTS = SOURCE / "docs" / "results"


@pytest.fixture
def taugait_bin():
    path = os.environ.get("TAUGAIT_BIN")
    assert path and os.access(path, os.X_OK), "TAUGAIT_BIN must name the built taugait binary (ctest sets it)"
    return path


@pytest.fixture
def isolated():
    # Tests that start a DDS participant run only inside the test command's private namespace.
    assert os.environ.get("TAUGAIT_ISOLATED") == "1", "run inside scripts/isolated (the README's test command does)"
