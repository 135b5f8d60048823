"""Tunable parameters (springs, dampers, tires, anti-roll bars) set between steps
after initialization, through fmpy and libcosim: the response after the change equals
the independent reference continued from the state at the change; the physical state
is continuous; a non-physical value is refused and changes nothing."""

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

import drive
import reference
from conftest import FMU_DIR

QC = str(FMU_DIR / "QuarterCar.fmu")
OUTPUTS = ["zs", "zu", "vs", "vu", "acc_s", "tire_force"]
BEFORE = {"Ms": 300.0, "Bs": 1200.0}
CHANGE = {"Bs": 2600.0, "Ks": 21000.0, "Kt": 180000.0}
H, STEPS, SWITCH = 1e-3, 1500, 600


def road(times):
    return np.where(times >= 0.2, 0.04, 0.0) + 0.005 * np.sin(2 * np.pi * 3 * times)


def expected_response():
    times = np.arange(STEPS + 1) * H
    zr = road(times)
    first = reference.simulate(BEFORE, times[:SWITCH + 1], zr[:SWITCH + 1])
    x_mid = tuple(first[n][-1] for n in ("zs", "zu", "vs", "vu"))
    second = reference.simulate(dict(BEFORE, **CHANGE), times[SWITCH:] - times[SWITCH], zr[SWITCH:], x0=x_mid)
    return times, zr, {n: np.concatenate([first[n], second[n][1:]]) for n in OUTPUTS}


def test_fmpy_retunes_between_steps_like_the_reference():
    times, zr, expected = expected_response()
    slave = drive.Slave(QC)
    try:
        fmu = drive.initialize(slave, BEFORE, stop=times[-1])
        rows = [fmu.getReal(slave.refs(OUTPUTS))]
        for k in range(STEPS):
            if k == SWITCH:
                fmu.setReal(slave.refs(list(CHANGE)), list(CHANGE.values()))
            fmu.setReal(slave.refs(["zr"]), [zr[k]])
            fmu.doStep(times[k], H)
            rows.append(fmu.getReal(slave.refs(OUTPUTS)))
        rows = np.array(rows)
        # The calculated parameters follow the new values.
        body = fmu.getReal(slave.refs(["body_freq_hz"]))[0]
    finally:
        slave.close()
    for j, name in enumerate(OUTPUTS):
        peak = np.max(np.abs(expected[name]))
        assert np.max(np.abs(rows[:, j] - expected[name])) <= 1e-10 * peak, name
    # Without the change the response differs: the new values were really used.
    unchanged = reference.simulate(BEFORE, times, zr)
    assert np.max(np.abs(unchanged["zs"] - expected["zs"])) > 1e-4
    p = dict(reference.DEFAULTS, **dict(BEFORE, **CHANGE))
    lam = np.linalg.eigvals(reference.matrices(p)[0])
    slow = min((l for l in lam if l.imag > 0), key=abs)
    assert body == pytest.approx(abs(slow) / (2 * np.pi), rel=1e-9)


def test_libcosim_retunes_between_steps_like_the_reference():
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    times, zr, expected = expected_response()
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=int(H * 1e9))
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=QC, instance_name="car"))
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    for name, value in BEFORE.items():
        assert execution.real_initial_value(index, refs[name], value)
    manipulator = CosimManipulator.create_override()
    observer = CosimObserver.create_last_value()
    assert execution.add_manipulator(manipulator) and execution.add_observer(observer)
    rows = []
    for k in range(STEPS):
        if k == SWITCH:
            assert manipulator.slave_real_values(index, [refs[n] for n in CHANGE], list(CHANGE.values()))
        assert manipulator.slave_real_values(index, [refs["zr"]], [float(zr[k])])
        assert execution.step()
        rows.append(observer.last_real_values(index, [refs[n] for n in OUTPUTS]))
    rows = np.array(rows)
    for j, name in enumerate(OUTPUTS):
        peak = np.max(np.abs(expected[name]))
        assert np.max(np.abs(rows[:, j] - expected[name][1:])) <= 1e-10 * peak, name


@pytest.mark.parametrize("model,damper,wheel", [
    ("QuarterCar", "Bt", "vu"), ("HalfCar", "Bt_f", "vu_f"), ("FullCar", "Bt_r", "vu_rl")])
def test_a_new_tire_damper_keeps_the_wheel_velocity(model, damper, wheel):
    """w = vu - (Bt/Mu) zr is the state: retuning Bt must move it so that the physical
    velocity does not jump; the tire force changes by -dBt vu at once."""
    slave = drive.Slave(str(FMU_DIR / f"{model}.fmu"))
    try:
        fmu = drive.initialize(slave, {damper: 100.0})
        inputs = [v.name for v in slave.description.modelVariables if v.causality == "input"]
        roads = [n for n in inputs if n.startswith("zr")]
        for k in range(40):
            fmu.setReal(slave.refs(roads), [0.02 * np.sin(0.3 * k + i) for i in range(len(roads))])
            fmu.doStep(k * 1e-3, 1e-3)
        force = "tire_force" + wheel[2:]
        before = dict(zip([wheel, force], fmu.getReal(slave.refs([wheel, force]))))
        fmu.setReal(slave.refs([damper]), [400.0])
        after = dict(zip([wheel, force], fmu.getReal(slave.refs([wheel, force]))))
        assert after[wheel] == pytest.approx(before[wheel], rel=1e-12, abs=1e-15)
        assert after[force] - before[force] == pytest.approx(-300.0 * before[wheel], rel=1e-9)
        fmu.doStep(40e-3, 1e-3)  # and it keeps stepping
    finally:
        slave.close()


def test_non_physical_tuning_is_refused_and_writes_nothing():
    slave = drive.Slave(QC)
    try:
        fmu = drive.initialize(slave, {})
        fmu.doStep(0.0, 1e-3)
        before = fmu.getReal(slave.refs(["Bs", "Ks", "zs"]))
        with pytest.raises(FMICallException):
            fmu.setReal(slave.refs(["Ks", "Bs"]), [20000.0, -5.0])
        message = [m for st, _, m in slave.messages if st == 3][-1]
        assert message.startswith("fmi2SetReal: Bs:") and "not physical" in message, message
        assert fmu.getReal(slave.refs(["Bs", "Ks", "zs"])) == before  # in the error state
        # Masses stay fixed.
        fmu.reset()
        drive.initialize(slave, {})
        with pytest.raises(FMICallException):
            fmu.setReal(slave.refs(["Mu"]), [40.0])
        assert '"Mu" is a fixed parameter' in [m for st, _, m in slave.messages if st == 3][-1]
    finally:
        slave.close()


def test_a_tuned_state_rolls_back_bit_identically():
    slave = drive.Slave(QC)
    try:
        fmu = drive.initialize(slave, {})
        for k in range(10):
            fmu.setReal(slave.refs(["zr"]), [0.001 * k])
            fmu.doStep(k * 1e-3, 1e-3)
        fmu.setReal(slave.refs(["Bs", "Bt"]), [2000.0, 50.0])
        state = fmu.getFMUstate()
        first = []
        for k in range(10, 30):
            fmu.doStep(k * 1e-3, 1e-3)
            first.append(fmu.getReal(slave.refs(OUTPUTS)))
        fmu.setReal(slave.refs(["Bs"]), [900.0])
        fmu.setFMUstate(state)
        assert fmu.getReal(slave.refs(["Bs"])) == [2000.0]
        again = []
        for k in range(10, 30):
            fmu.doStep(k * 1e-3, 1e-3)
            again.append(fmu.getReal(slave.refs(OUTPUTS)))
        assert again == first
        fmu.freeFMUstate(state)
    finally:
        slave.close()
