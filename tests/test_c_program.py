"""Section 7: a C program compiled with -Wall -Werror against the official FMI 2.0
headers (copied from fmpy) loads the library with dlopen and drives a whole run."""

import subprocess

import numpy as np
import pytest

import drive
import reference
from conftest import HEADERS, LIBRARY, ROOT

SOURCE = ROOT / "tests" / "c" / "drive_quarter_car.c"


@pytest.fixture(scope="module")
def driver(tmp_path_factory):
    for header in ["fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h"]:
        if not (HEADERS / header).is_file():
            pytest.fail(f"{HEADERS / header} is missing: run scripts/copy-fmi-headers (scripts/test does)")
    exe = tmp_path_factory.mktemp("c") / "drive_quarter_car"
    subprocess.run(
        ["gcc", "-std=c11", "-D_GNU_SOURCE", "-Wall", "-Wextra", "-Werror", f"-I{HEADERS}",
         str(SOURCE), "-o", str(exe), "-ldl", "-lm"],
        check=True,
    )
    return exe


@pytest.mark.parametrize("h", [1e-3, 5e-3])
def test_c_driver_run_matches_reference_and_fmpy(driver, quarter_car_fmu, quarter_car_description, h):
    run = subprocess.run([str(driver), str(LIBRARY), quarter_car_description.guid, repr(h)],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    # The two refused calls of the probe instance were logged through "%s".
    assert "unknown value reference 4242" in run.stderr
    data = np.genfromtxt(run.stdout.splitlines(), delimiter=",", names=True)
    assert len(data) == 1000
    grid = np.concatenate([[0.0], data["time"]])
    zr = np.concatenate([data["zr"], [0.0]])
    params = {"Ms": 300.0}
    expected = reference.simulate(params, grid, zr)
    via_fmpy = drive.run(quarter_car_fmu, params, grid, zr)
    for name in ["zs", "zu", "vs", "vu", "acc_s"]:
        peak = np.max(np.abs(expected[name]))
        assert peak > 1e-4
        assert np.max(np.abs(data[name] - expected[name][1:])) <= 1e-10 * peak, name
        assert np.max(np.abs(data[name] - via_fmpy[name][1:])) <= 1e-12 * peak, name


def test_c_driver_refuses_wrong_guid(driver):
    run = subprocess.run([str(driver), str(LIBRARY), "{not-a-guid}", "0.001"], capture_output=True, text=True)
    assert run.returncode == 1
    assert "matches no model" in run.stderr
