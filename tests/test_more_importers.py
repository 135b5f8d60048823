"""Issue 12, part 5: two more independent importers and checkers. The Ecos
co-simulation engine (ecospy) runs Road + QuarterCar in-process and out-of-process
(proxyfmu), as FMI 2.0 and as FMI 3.0 FMUs, and agrees with our fmpy master of the
same ordering; it runs Vehicle.ssp with its bindings and agrees with fmpy's SSP
master; fmu-manipulation-toolbox's `fmutool -check` (XSD and semantic checks) passes
every FMU of both standards."""

import ctypes
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

from conftest import FMU_DIR, ROOT, SSP_DIR

sys.path.insert(0, str(ROOT / "scripts"))
import cosim  # noqa: E402
from vehicle_cosim import fmpy_bindings  # noqa: E402

MODELS = sorted(p.stem for p in FMU_DIR.glob("*.fmu"))
VENV_BIN = pathlib.Path(sys.executable).parent


def ecos():
    """ecospy, with the tbb library its engine links against loaded first (the tbb
    wheel puts libtbb.so.12 in the environment's lib folder, off the loader's path)."""
    ctypes.CDLL(os.path.join(sys.prefix, "lib", "libtbb.so.12"), mode=ctypes.RTLD_GLOBAL)
    import ecospy

    return ecospy


@pytest.mark.slow
@pytest.mark.parametrize("version", ["2.0", "3.0"])
@pytest.mark.parametrize("model", MODELS)
def test_fmutool_finds_no_error(model, version):
    assert len(MODELS) >= 7
    fmu = FMU_DIR / f"{model}.fmu" if version == "2.0" else FMU_DIR / "fmi3" / f"{model}.fmu"
    run = subprocess.run([str(VENV_BIN / "fmutool"), "-input", str(fmu), "-check"],
                         capture_output=True, text=True, timeout=120)
    report = run.stdout + run.stderr
    assert run.returncode == 0, report
    assert f"seems to be compliant with FMI-{version}" in report and "No semantic error" in report, report
    assert "ERROR" not in report.upper().replace("NO SEMANTIC ERROR", ""), report


ROAD = {"profile": 2, "bump_start": 0.1, "bump_height": 0.04}
# Outputs without direct feedthrough: Ecos reads outputs after it has passed the new
# road value on, our master before, so tire_defl and tire_force differ by that timing.
STATE_OUTPUTS = ["zs", "zu", "vs", "vu", "acc_s", "susp_defl"]


@pytest.mark.slow
@pytest.mark.parametrize("version", ["2.0", "3.0"])
@pytest.mark.parametrize("process", ["in-process", "out-of-process"])
def test_ecos_runs_road_and_quarter_car_like_our_master(process, version, tmp_path, monkeypatch):
    """Both standards' FMUs against the same fmpy master of FMI 2.0 FMUs: FMI 3.0
    Co-Simulation holds inputs like FMI 2.0 without input derivatives."""
    monkeypatch.chdir(tmp_path)  # proxyfmu writes logs/<instance>.txt where it runs
    ecospy = ecos()
    prefix = "proxyfmu://localhost?file=" if process == "out-of-process" else ""
    folder = FMU_DIR if version == "2.0" else FMU_DIR / "fmi3"
    structure = ecospy.EcosSimulationStructure()
    structure.add_model("road", f"{prefix}{folder / 'Road.fmu'}")
    structure.add_model("car", f"{prefix}{folder / 'QuarterCar.fmu'}")
    structure.make_real_connection("road::zr", "car::zr")
    structure.add_parameter_set("init", {f"road::{k}": v for k, v in ROAD.items()})
    simulation = ecospy.EcosSimulation(structure=structure, step_size=1e-3)
    simulation.init(parameter_set="init")
    theirs = []
    for _ in range(600):
        simulation.step()
        theirs.append([simulation.get_real(f"car::{v}") for v in STATE_OUTPUTS])
    simulation.terminate()
    simulation.free()
    rows = cosim.run_fmpy(ROAD, {}, 0.6, 1e-3)[1:]
    ours = np.column_stack([rows[:, 2 + cosim.CAR_OUTPUTS.index(v)] for v in STATE_OUTPUTS])
    theirs = np.array(theirs)
    peak = np.max(np.abs(ours), axis=0)
    assert np.all(peak > 0)
    assert np.all(np.max(np.abs(theirs - ours), axis=0) <= 1e-13 * peak)


def test_ecos_runs_vehicle_ssp_with_its_bindings_like_fmpy(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    from fmpy.ssp.simulation import simulate_ssp

    ssp = SSP_DIR / "Vehicle.ssp"
    ecospy = ecos()
    simulation = ecospy.EcosSimulation(ssp_path=str(ssp), step_size=1e-3)
    simulation.init(parameter_set="initialValues")
    # No feedthrough (F_mount has some: both masters read it at different moments).
    names = ["Body.roll", "Body.zs", "Body.z_mount_rl", "Corner_rl.zu"]
    theirs = []
    for _ in range(1500):
        simulation.step()
        theirs.append([simulation.get_real(n.replace(".", "::")) for n in names])
    simulation.terminate()
    simulation.free()
    bindings = fmpy_bindings(ssp)
    fmpy_rows = simulate_ssp(str(ssp), stop_time=1.5, step_size=1e-3, parameter_set=bindings)
    theirs = np.array(theirs)
    for j, name in enumerate(names):
        # fmpy labels the values after a step with the step's start time.
        reference = fmpy_rows[name][:len(theirs)]
        peak = np.max(np.abs(reference))
        assert peak > 0 and np.max(np.abs(theirs[:, j] - reference)) <= 1e-12 * peak, name
