"""Shared fixtures: where the built FMU, library and headers are.

The tests load the release build that scripts/build-fmu makes (target/release,
target/fmu, target/ssp), or with SUSPENSION_BUILD=quick the fast loop's build that
scripts/test --quick makes and packs under target/quick/. The scripts the tests run are
pointed at the same build through SUSPENSION_FMU_DIR, SUSPENSION_SSP_DIR and
SUSPENSION_BIN."""

import os
import pathlib
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
BUILD = os.environ.get("SUSPENSION_BUILD", "release")
if BUILD not in ("release", "quick"):
    raise pytest.UsageError(f"SUSPENSION_BUILD={BUILD}: expected release or quick")
BINARIES = ROOT / "target" / BUILD
FMU_DIR = ROOT / "target" / "fmu" if BUILD == "release" else BINARIES / "fmu"
SSP_DIR = ROOT / "target" / "ssp" if BUILD == "release" else BINARIES / "ssp"
QUARTER_CAR_FMU = FMU_DIR / "QuarterCar.fmu"
LIBRARY = BINARIES / "libsuspension_fmu.so"
SUSPENSION = BINARIES / "suspension"
HEADERS = ROOT / "fmi-headers"
# The Python package built from this tree (scripts/test installs it there with
# `pip install --target`): first on the path of the tests and of the processes they
# start (Dask's workers), so that a test always sees this tree's build.
PACKAGE_DIR = BINARIES / "python"

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
sys.path.insert(0, str(PACKAGE_DIR))
os.environ.update(SUSPENSION_FMU_DIR=str(FMU_DIR), SUSPENSION_SSP_DIR=str(SSP_DIR), SUSPENSION_BIN=str(SUSPENSION),
                  PYTHONPATH=os.pathsep.join(filter(None, [str(PACKAGE_DIR), os.environ.get("PYTHONPATH")])))


def pytest_configure(config):
    """Temporary files under target/pytest (emptied at each run), not in the system's
    temporary folder, where pytest would keep the last three runs. The marker `slow`
    (left out by scripts/test --quick)."""
    if not config.option.basetemp:
        config.option.basetemp = str(ROOT / "target" / "pytest")
    config.addinivalue_line("markers", "slow: longer than about a second; scripts/test --quick leaves it out")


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
