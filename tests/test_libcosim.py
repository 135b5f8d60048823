"""libcosim (through libcosimpy), a second and independent importer: it loads the FMU,
drives zr through an override manipulator, and agrees with fmpy."""

import numpy as np
import pytest
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimManipulator import CosimManipulator
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

import drive

STEP_NS = 1_000_000  # 1 ms
STEPS = 2000
OUTPUTS = ["zs", "zu", "vs", "vu", "acc_s", "susp_defl", "tire_force"]
PARAMS = {"Ms": 300.0, "Bs": 1700.0}


def road(t):
    """A 3 cm step at 0.3 s plus a 4 Hz ripple of 5 mm from 1 s on."""
    return 0.03 * (t >= 0.3 - 1e-12) + np.where(t >= 1.0, 0.005 * np.sin(2 * np.pi * 4 * (t - 1.0)), 0.0)


def run_libcosim(fmu_path, zr):
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=STEP_NS)
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=fmu_path, instance_name="quarter_car"))
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    for name, value in PARAMS.items():
        assert execution.real_initial_value(index, refs[name], value)
    manipulator = CosimManipulator.create_override()
    observer = CosimObserver.create_last_value()
    assert execution.add_manipulator(manipulator)
    assert execution.add_observer(observer)
    out_refs = [refs[n] for n in OUTPUTS]
    samples = np.empty((STEPS, len(OUTPUTS)))
    for k in range(STEPS):
        assert manipulator.slave_real_values(index, [refs["zr"]], [float(zr[k])])
        assert execution.step(), f"libcosim step {k} failed"
        samples[k] = observer.last_real_values(index, out_refs)
    status = execution.status()
    assert status.current_time == STEPS * STEP_NS
    return samples


def test_libcosim_agrees_with_fmpy(quarter_car_fmu):
    grid = np.arange(STEPS + 1) * (STEP_NS * 1e-9)
    zr = road(grid)
    cosim = run_libcosim(quarter_car_fmu, zr)
    fmpy_run = drive.run(quarter_car_fmu, PARAMS, grid, zr, outputs=OUTPUTS)
    for i, name in enumerate(OUTPUTS):
        expected = fmpy_run[name][1:]
        peak = np.max(np.abs(expected))
        assert peak > 0
        error = np.max(np.abs(cosim[:, i] - expected)) / peak
        print(f"libcosim vs fmpy {name}: {error:.1e}")
        assert error <= 1e-12, (name, error)


FULL_CAR_CASES = {
    "linear": ({"Bt_f": 150.0, "Karb_r": 8000.0}, 1.0),
    # Issue 13: lift-off, stops, two-rate dampers and front strut friction on a road
    # that lifts the wheels off.
    "effects": ({"tire_lift_off": True, "end_stops": True, "two_rate_damper": True, "F_strut_f": 50.0,
                 "bump_clearance_r": 0.03}, 5.0),
}


@pytest.mark.slow
@pytest.mark.parametrize("case", sorted(FULL_CAR_CASES))
def test_libcosim_runs_the_full_car_like_fmpy(case):
    """The FullCar under libcosim: a road on each wheel through the override
    manipulator, parameters as initial values; the same as fmpy's run."""
    from conftest import FMU_DIR
    from test_vehicles import run_fmu

    path = str(FMU_DIR / "FullCar.fmu")
    params, scale = FULL_CAR_CASES[case]
    steps = 1000
    grid = np.arange(steps + 1) * (STEP_NS * 1e-9)
    corners = ["fl", "fr", "rl", "rr"]
    zr = scale * np.stack([road(grid - 0.1 * i) for i in range(4)], axis=1)
    outputs = ["zs", "pitch", "roll", "acc_seat", "zu_fl", "tire_force_rr", "contact_rl"]
    log_output_level(CosimLogLevel.WARNING)
    execution = CosimExecution.from_step_size(step_size=STEP_NS)
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=path, instance_name="full_car"))
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    for name, value in params.items():
        if isinstance(value, bool):
            assert execution.boolean_initial_value(index, refs[name], value)
        else:
            assert execution.real_initial_value(index, refs[name], value)
    manipulator = CosimManipulator.create_override()
    observer = CosimObserver.create_last_value()
    assert execution.add_manipulator(manipulator) and execution.add_observer(observer)
    road_refs = [refs[f"zr_{c}"] for c in corners]
    samples = np.empty((steps, len(outputs)))
    for k in range(steps):
        assert manipulator.slave_real_values(index, road_refs, [float(v) for v in zr[k]])
        assert execution.step(), f"libcosim step {k} failed"
        samples[k] = observer.last_real_values(index, [refs[n] for n in outputs])
    expected, _, _ = run_fmu("FullCar", params, grid, zr, np.zeros_like(zr), outputs)
    assert (expected["contact_rl"].min() == 0.0) == (case == "effects")
    for i, name in enumerate(outputs):
        peak = np.max(np.abs(expected[name][1:]))
        assert peak > 0
        error = np.max(np.abs(samples[:, i] - expected[name][1:])) / peak
        assert error <= 1e-12, (name, error)


def test_libcosim_runs_the_nonlinear_effects_like_fmpy(quarter_car_fmu):
    """Issue 13: with lift-off, a two-rate damper and stops the switches stay inside
    the step, and libcosim sees normal steps that agree with fmpy's."""
    log_output_level(CosimLogLevel.WARNING)
    grid = np.arange(STEPS + 1) * (STEP_NS * 1e-9)
    zr = 0.07 * ((grid >= 0.3 - 1e-12) & (grid < 0.8))
    execution = CosimExecution.from_step_size(step_size=STEP_NS)
    index = execution.add_local_slave(CosimLocalSlave(fmu_path=quarter_car_fmu, instance_name="quarter_car"))
    refs = {v.name.decode(): v.reference for v in execution.slave_variables(index)}
    flags = ["tire_lift_off", "two_rate_damper", "end_stops"]
    for name in flags:
        assert execution.boolean_initial_value(index, refs[name], True)
    manipulator = CosimManipulator.create_override()
    observer = CosimObserver.create_last_value()
    assert execution.add_manipulator(manipulator) and execution.add_observer(observer)
    names = ["zs", "zu", "contact", "tire_force_total"]
    samples = np.empty((STEPS, len(names)))
    for k in range(STEPS):
        assert manipulator.slave_real_values(index, [refs["zr"]], [float(zr[k])])
        assert execution.step(), f"libcosim step {k} failed"
        samples[k] = observer.last_real_values(index, [refs[n] for n in names])
    theirs = drive.Slave(quarter_car_fmu)
    try:
        fmu = theirs.fmu
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        drive.set_parameters(theirs, {name: True for name in flags})
        fmu.exitInitializationMode()
        ours = []
        for k in range(STEPS):
            fmu.setReal(theirs.refs(["zr"]), [float(zr[k])])
            fmu.doStep(currentCommunicationPoint=grid[k], communicationStepSize=grid[1])
            ours.append(fmu.getReal(theirs.refs(names)))
    finally:
        theirs.close()
    ours = np.array(ours)
    assert samples[:, 2].min() == 0.0, "the wheel flies"
    assert np.max(np.abs(samples - ours)) <= 1e-12 * np.max(np.abs(ours))
