"""Issue 12, part 3: the FMI 3.0 FMUs (target/fmu/fmi3/), served by the same library
as the FMI 2.0 ones. fmpy validates them and runs them in Co-Simulation and Model
Exchange, bit-identical to the FMI 2.0 FMUs (FMI 3.0 has no input derivatives, so the
comparison holds inputs constant over each step in both); FMU state, output,
directional and adjoint derivatives agree with FMI 2.0 and with each other; a C
program against the official fmi3 headers drives a run and the hostile catalogue."""

import subprocess
import zipfile

import fmpy
import fmpy.fmi3
import fmpy.validation
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

import manifest
from conftest import FMU_DIR, HEADERS, LIBRARY, ROOT

MODELS = manifest.models(model_exchange=True)
FMI3_DIR = FMU_DIR / "fmi3"
C_DIR = ROOT / "tests" / "c"
FMI3_FOLDERS = {"linux64": "x86_64-linux", "win64": "x86_64-windows", "aarch64-linux": "aarch64-linux"}


def fmi3_fmu(model):
    path = FMI3_DIR / f"{model}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run scripts/build-fmu (scripts/test does)")
    return str(path)


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_fmu_validates(model):
    assert fmpy.validation.validate_fmu(fmi3_fmu(model)) == []


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_archive_has_the_standard_platform_folders_and_time(model):
    with zipfile.ZipFile(FMU_DIR / f"{model}.fmu") as fmi2, zipfile.ZipFile(fmi3_fmu(model)) as fmi3:
        for folder, fmi3_folder in FMI3_FOLDERS.items():
            suffix = ".dll" if folder == "win64" else ".so"
            member = f"binaries/{folder}/{model}{suffix}"
            if member in fmi2.namelist():
                # The very same library: it exports both ABIs.
                assert fmi3.read(f"binaries/{fmi3_folder}/{model}{suffix}") == fmi2.read(member)
        assert f"binaries/x86_64-linux/{model}.so" in fmi3.namelist()
        assert not any(name.startswith("binaries/linux64/") for name in fmi3.namelist())
    description = fmpy.read_model_description(fmi3_fmu(model))
    fmi2_description = fmpy.read_model_description(str(FMU_DIR / f"{model}.fmu"))
    assert description.fmiVersion == "3.0"
    assert description.instantiationToken == fmi2_description.guid
    independent = [v for v in description.modelVariables if v.causality == "independent"]
    assert [(v.name, v.type, v.valueReference) for v in independent] == [
        ("time", "Float64", len(fmi2_description.modelVariables))]
    assert description.modelExchange is not None and description.coSimulation is not None
    assert description.coSimulation.providesAdjointDerivatives
    states = [d.variable.derivative.name for d in description.derivatives]
    assert states == [d.variable.derivative.name for d in fmi2_description.derivatives]


def excitation(model):
    """A time-varying input signal for every Float64 input (5 mm, 1.3 Hz, phases apart),
    or None for the road models, whose profiles move by themselves."""
    description = fmpy.read_model_description(str(FMU_DIR / f"{model}.fmu"))
    inputs = [v.name for v in description.modelVariables if v.causality == "input" and v.type == "Real"]
    if not inputs:
        return None
    t = np.linspace(0.0, 2.0, 201)
    columns = [("time", np.float64)] + [(name, np.float64) for name in inputs]
    signal = np.zeros(len(t), dtype=columns)
    signal["time"] = t
    for k, name in enumerate(inputs):
        amplitude = 500.0 if name.startswith("F") else 5e-3
        signal[name] = amplitude * np.sin(2 * np.pi * 1.3 * t + k)
    return signal


@pytest.mark.slow
@pytest.mark.parametrize("interface", ["CoSimulation", "ModelExchange"])
@pytest.mark.parametrize("model", MODELS)
def test_fmi3_run_is_bit_identical_to_fmi2(model, interface):
    signal = excitation(model)
    options = dict(fmi_type=interface, stop_time=2.0, output_interval=0.01, input=signal)
    fmi2 = fmpy.simulate_fmu(str(FMU_DIR / f"{model}.fmu"), **options)
    fmi3 = fmpy.simulate_fmu(fmi3_fmu(model), **options)
    names = [n for n in fmi2.dtype.names if n != "time"]
    assert len(fmi2) == len(fmi3) == 201
    assert np.array_equal(fmi2["time"], fmi3["time"])
    moving = [n for n in names if np.ptp(fmi2[n]) > 0]
    assert moving, "the run does not excite the model"
    for name in names:
        assert np.array_equal(fmi2[name], fmi3[name]), name


class Fmi3Slave:
    """An FMI 3.0 Co-Simulation instance through fmpy's low-level API, recording the
    messages it logs."""

    def __init__(self, model, tmp_path):
        path = fmi3_fmu(model)
        self.description = fmpy.read_model_description(path)
        self.vr = {v.name: v.valueReference for v in self.description.modelVariables}
        directory = tmp_path / f"{model}-fmi3"
        fmpy.extract(path, str(directory))
        self.messages = []
        self.fmu = fmpy.fmi3.FMU3Slave(
            guid=self.description.instantiationToken,
            unzipDirectory=str(directory),
            modelIdentifier=self.description.coSimulation.modelIdentifier,
            instanceName="fmi3-test")
        self.fmu.instantiate(logMessage=self._log)

    def _log(self, environment, status, category, message):
        self.messages.append(message.decode())

    def start(self, stop=10.0):
        self.fmu.enterInitializationMode(startTime=0.0, stopTime=stop)
        self.fmu.exitInitializationMode()


def fmi2_slave(model, tmp_path):
    path = str(FMU_DIR / f"{model}.fmu")
    description = fmpy.read_model_description(path)
    directory = tmp_path / f"{model}-fmi2"
    fmpy.extract(path, str(directory))
    fmu = FMU2Slave(guid=description.guid, unzipDirectory=str(directory),
                    modelIdentifier=description.coSimulation.modelIdentifier, instanceName="fmi2-test")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0, stopTime=10.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    return fmu, {v.name: v.valueReference for v in description.modelVariables}


def test_fmi3_fmu_state_restores_and_serializes_bit_exactly(tmp_path):
    slave = Fmi3Slave("QuarterCar", tmp_path)
    fmu, vr = slave.fmu, slave.vr
    slave.start()
    outputs = [vr[n] for n in ("zs", "zu", "vs", "vu", "acc_s", "time")]
    drive_from(fmu, vr, 0.0, 30)
    t = fmu.getFloat64([vr["time"]])[0]
    state = fmu.getFMUState()
    blob = fmu.serializeFMUState(state)
    later = drive_from(fmu, vr, t, 20)
    after = fmu.getFloat64(outputs)
    fmu.setFMUState(state)
    assert fmu.getFloat64([vr["time"]]) == [t]
    assert drive_from(fmu, vr, t, 20) == later
    assert fmu.getFloat64(outputs) == after
    restored = fmu.deserializeFMUState(blob)
    fmu.setFMUState(restored)
    drive_from(fmu, vr, t, 20)
    assert fmu.getFloat64(outputs) == after
    fmu.freeFMUState(state)
    fmu.freeFMUState(restored)
    fmu.terminate()
    fmu.freeInstance()


def drive_from(fmu, vr, t, steps, h=0.01):
    """Steps from time t with the same road as `drive`; the outputs after each."""
    seen = []
    for k in range(steps):
        fmu.setFloat64([vr["zr"]], [0.01 * np.sin(7.0 * t)])
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        t += h
        seen.append(fmu.getFloat64([vr["zs"], vr["acc_s"]]))
    return seen


@pytest.mark.parametrize("model", manifest.models(linear=True, model_exchange=True))
def test_fmi3_derivatives_match_fmi2_and_the_adjoint_is_the_transpose(model, tmp_path):
    slave = Fmi3Slave(model, tmp_path)
    fmu3, vr = slave.fmu, slave.vr
    slave.start()
    fmu2, vr2 = fmi2_slave(model, tmp_path)
    assert {k: v for k, v in vr.items() if k != "time"} == vr2
    description = slave.description
    inputs = [v.valueReference for v in description.modelVariables
              if v.causality == "input" and v.type == "Float64"]
    states = [d.variable.derivative.valueReference for d in description.derivatives]
    outputs = [o.variable.valueReference for o in description.outputs]
    derivatives = [d.variable.valueReference for d in description.derivatives]
    unknowns, knowns = outputs + derivatives, inputs + states
    # Move away from equilibrium so that every entry matters.
    for k in range(25):
        values = [0.004 * np.sin(3.0 * k + i) for i in range(len(inputs))]
        fmu3.setFloat64(inputs, values)
        fmu2.setReal(inputs, values)
        fmu3.doStep(currentCommunicationPoint=0.01 * k, communicationStepSize=0.01)
        fmu2.doStep(currentCommunicationPoint=0.01 * k, communicationStepSize=0.01)
    jacobian = np.column_stack([
        fmu3.getDirectionalDerivative(unknowns, [known], [1.0], len(unknowns)) for known in knowns])
    assert np.count_nonzero(jacobian) > len(unknowns)
    fmi2_jacobian = np.column_stack([
        fmu2.getDirectionalDerivative(unknowns, [known], [1.0]) for known in knowns])
    assert np.array_equal(jacobian, fmi2_jacobian)
    seed = np.cos(np.arange(len(unknowns)) + 0.5)
    adjoint = fmu3.getAdjointDerivative(unknowns, knowns, list(seed), len(knowns))
    expected = jacobian.T @ seed
    assert np.max(np.abs(np.array(adjoint) - expected)) <= 1e-12 * np.max(np.abs(expected))
    orders = [1] * len(outputs)
    assert fmu3.getOutputDerivatives(outputs, orders) == fmu2.getRealOutputDerivatives(outputs, orders)
    fmu3.terminate()
    fmu3.freeInstance()
    fmu2.terminate()
    fmu2.freeInstance()


def test_fmi3_messages_name_the_fmi3_function_and_state(tmp_path):
    slave = Fmi3Slave("QuarterCar", tmp_path)
    fmu = slave.fmu
    with pytest.raises(FMICallException):
        fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    assert slave.messages[-1] == 'fmi3DoStep may not be called in state "instantiated"'
    fmu.freeInstance()
    slave = Fmi3Slave("QuarterCar", tmp_path)
    slave.start(stop=1.0)
    with pytest.raises(FMICallException):
        slave.fmu.getInt32([slave.vr["zr"]])
    assert slave.messages[-1] == 'fmi3GetInt32: variable "zr" (value reference 10) is of type Float64, not Int32'
    slave.fmu.freeInstance()


@pytest.fixture(scope="module")
def fmi3_driver(tmp_path_factory):
    for header in ["fmi3Functions.h", "fmi3FunctionTypes.h", "fmi3PlatformTypes.h"]:
        if not (HEADERS / header).is_file():
            pytest.fail(f"{HEADERS / header} is missing: run scripts/copy-fmi-headers (scripts/test does)")
    exe = tmp_path_factory.mktemp("c3") / "drive_fmi3"
    subprocess.run(["gcc", "-std=c11", "-D_GNU_SOURCE", "-Wall", "-Wextra", "-Werror", f"-I{HEADERS}",
                    str(C_DIR / "drive_fmi3.c"), "-o", str(exe), "-ldl", "-lm"], check=True)
    return exe


@pytest.fixture(scope="module")
def fmi2_driver(tmp_path_factory):
    exe = tmp_path_factory.mktemp("c2") / "drive_quarter_car"
    subprocess.run(["gcc", "-std=c11", "-D_GNU_SOURCE", "-Wall", "-Wextra", "-Werror", f"-I{HEADERS}",
                    str(C_DIR / "drive_quarter_car.c"), "-o", str(exe), "-ldl", "-lm"], check=True)
    return exe


def quarter_car_token():
    description = fmpy.read_model_description(fmi3_fmu("QuarterCar"))
    assert len(description.modelVariables) - 1 == 78  # the C driver's VR_TIME
    return description.instantiationToken


@pytest.mark.parametrize("h", [1e-3, 5e-3])
def test_c_program_against_fmi3_headers_matches_the_fmi2_c_program(fmi3_driver, fmi2_driver, h):
    token = quarter_car_token()
    ours = subprocess.run([str(fmi3_driver), "run", str(LIBRARY), token, repr(h)], capture_output=True, text=True)
    assert ours.returncode == 0, ours.stderr
    fmi2 = subprocess.run([str(fmi2_driver), str(LIBRARY), token, repr(h)], capture_output=True, text=True)
    assert fmi2.returncode == 0, fmi2.stderr
    assert len(ours.stdout.splitlines()) == 1001
    assert ours.stdout == fmi2.stdout


def test_c_program_hostile_catalogue_for_fmi3(fmi3_driver):
    run = subprocess.run([str(fmi3_driver), "hostile", str(LIBRARY), quarter_car_token()],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stdout + run.stderr
    cases = run.stdout.splitlines()
    assert len(cases) >= 40
    logged = [line for line in run.stderr.splitlines() if line.startswith("[")]
    assert len(logged) >= 35
    # Every refusal names the FMI 3.0 function it came from.
    assert all("): fmi3" in line for line in logged), logged
    assert any('"Ms" = NaN is not finite' in line for line in logged)
    assert any('"time" is the independent variable' in line for line in logged)
