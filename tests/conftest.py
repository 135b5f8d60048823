"""Shared fixtures: where the built FMU, library and headers are."""

import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
FMU_DIR = ROOT / "target" / "fmu"
QUARTER_CAR_FMU = FMU_DIR / "QuarterCar.fmu"
LIBRARY = ROOT / "target" / "release" / "libsuspension_fmu.so"
HEADERS = ROOT / "fmi-headers"

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))


def pytest_configure(config):
    """Temporary files under target/pytest (emptied at each run), not in the system's
    temporary folder, where pytest would keep the last three runs."""
    if not config.option.basetemp:
        config.option.basetemp = str(ROOT / "target" / "pytest")


@pytest.fixture
def script_tmpdir(tmp_path_factory):
    """A temporary folder of a script's own, given to it as TMPDIR: whatever it leaves
    behind shows there alone, whatever the other tests beside it do."""
    return tmp_path_factory.mktemp("tmpdir")


def with_tmpdir(folder):
    """The environment that makes a subprocess keep its temporary files in `folder`."""
    import os

    return {**os.environ, "TMPDIR": str(folder)}


@pytest.fixture(scope="session")
def quarter_car_fmu():
    if not QUARTER_CAR_FMU.is_file():
        pytest.fail(f"{QUARTER_CAR_FMU} is missing: run scripts/build-fmu (scripts/test does)")
    return str(QUARTER_CAR_FMU)


@pytest.fixture(scope="session")
def quarter_car_description(quarter_car_fmu):
    import fmpy

    return fmpy.read_model_description(quarter_car_fmu)
