"""Each model's outputs on a fixed scenario against the CSV recorded in tests/reference/
(as the Reference-FMUs keep one per model): catches any change of behaviour through a
refactor. The scenario drives every input with its own signal, sets input derivatives
on some steps, changes the step size, and sets non-default parameters.

To record a model's CSV again (only when its behaviour is meant to change, and say why
in the commit): SUSPENSION_RECORD_REFERENCE=1 pytest tests/test_reference_csv.py"""

import csv
import os

import numpy as np
import pytest

import drive
import manifest
from conftest import FMU_DIR, ROOT

REFERENCE_DIR = ROOT / "tests" / "reference"
RELATIVE_TOLERANCE = 1e-14

# Every model runs; its folder's checks.toml may set parameters off their defaults
# ([reference]).
SCENARIOS = {model: manifest.checks(model, "reference") for model in manifest.MODELS}


# Every RECORD_EVERY-th row is kept (one per cycle of the four step sizes), to keep the
# files small.
RECORD_EVERY = 4


def grid():
    """2 s in steps of 1 ms, 2.5 ms and a shortened 0.7 ms, mixed."""
    steps = np.tile([1e-3, 1e-3, 2.5e-3, 0.7e-3], 320)
    return np.concatenate([[0.0], np.cumsum(steps)])


def signal(k, index, t):
    """Input number `index` at step k: a different sine and jump per input."""
    return (0.01 * (index + 1) * np.sin((3.0 + 2.0 * index) * t)
            + (0.02 if t >= 0.5 + 0.3 * index else 0.0))


def scale(name):
    return 400.0 if name.startswith("F") else 1.0


def run(model):
    path = FMU_DIR / f"{model}.fmu"
    slave = drive.Slave(str(path))
    try:
        variables = slave.description.modelVariables
        inputs = [v.name for v in variables if v.causality == "input"]
        outputs = [v.name for v in variables if v.causality == "output"]
        times = grid()
        fmu = slave.fmu
        fmu.setupExperiment(startTime=0.0, stopTime=times[-1])
        fmu.enterInitializationMode()
        for name, value in SCENARIOS[model].items():
            setter = fmu.setInteger if slave.description.modelVariables[slave.vr[name]].type == "Integer" \
                else fmu.setReal
            setter(slave.refs([name]), [value])
        fmu.exitInitializationMode()
        rows = [[0.0] + fmu.getReal(slave.refs(outputs))]
        for k in range(len(times) - 1):
            t, h = times[k], times[k + 1] - times[k]
            if inputs:
                fmu.setReal(slave.refs(inputs), [scale(n) * signal(k, i, t) for i, n in enumerate(inputs)])
                if k % 3 == 0:
                    fmu.setRealInputDerivatives(slave.refs(inputs), [1] * len(inputs),
                                                [scale(n) * 0.05 * (i + 1) for i, n in enumerate(inputs)])
                elif k % 3 == 1:
                    fmu.setRealInputDerivatives(slave.refs(inputs), [1] * len(inputs), [0.0] * len(inputs))
            fmu.doStep(t, h)
            rows.append([times[k + 1]] + fmu.getReal(slave.refs(outputs)))
        fmu.terminate()
        return ["time"] + outputs, np.array(rows[::RECORD_EVERY])
    finally:
        slave.close()


@pytest.mark.parametrize("model", sorted(SCENARIOS))
def test_outputs_equal_the_recorded_reference(model):
    header, values = run(model)
    path = REFERENCE_DIR / f"{model}.csv"
    if os.environ.get("SUSPENSION_RECORD_REFERENCE") == "1":
        REFERENCE_DIR.mkdir(exist_ok=True)
        with open(path, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(header)
            writer.writerows([[repr(float(v)) for v in row] for row in values])
        pytest.skip(f"recorded {path}")
    if not path.is_file():
        pytest.fail(f"{path} is missing: record it with SUSPENSION_RECORD_REFERENCE=1")
    with open(path, newline="") as f:
        reader = csv.reader(f)
        recorded_header = next(reader)
        recorded = np.array([[float(v) for v in row] for row in reader])
    assert recorded_header == header
    assert recorded.shape == values.shape
    for j, name in enumerate(header):
        peak = max(np.max(np.abs(recorded[:, j])), 1e-300)
        error = np.max(np.abs(values[:, j] - recorded[:, j])) / peak
        assert error <= RELATIVE_TOLERANCE, (name, error)
        constant = manifest.checks(model, "reference_outputs").get("constant", [])
        assert peak > 1e-6 or name == "time" or name in constant, f"{name} never moves in the scenario"
