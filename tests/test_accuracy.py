"""Section 3 of the QuarterCar issue: fmpy.simulate_fmu against the exact solution
computed independently with scipy.linalg.expm (tests/reference.py)."""

import numpy as np
import pytest
import fmpy

import drive
import reference

STOP = 5.0
STEP_SIZES = [1e-4, 1e-3, 1e-2, 0.1]
CHECKED = ["zs", "zu", "vs", "vu", "acc_s"]
CUSTOM = {"Ms": 320.0, "Mu": 42.0, "Bs": 1800.0, "Bt": 150.0, "zs0": 0.01, "vu0": -0.2}


def road_step(t):
    return np.where(t >= 0.5 - 1e-9, 0.05, 0.0)


def road_sine(t):
    return 0.02 * np.sin(2 * np.pi * 1.0 * t)


def relative_errors(result, expected, grid_index):
    errors = {}
    for name in CHECKED:
        peak = np.max(np.abs(expected[name]))
        errors[name] = np.max(np.abs(result[name] - expected[name][grid_index])) / peak
    return errors


def run_fmpy(fmu, h, table_times, table_values, params, set_input_derivatives=False):
    signal = np.array(list(zip(table_times, table_values)), dtype=[("time", float), ("zr", float)])
    return fmpy.simulate_fmu(
        fmu,
        stop_time=STOP,
        output_interval=h,
        input=signal,
        start_values=params,
        output=CHECKED,
        set_input_derivatives=set_input_derivatives,
    )


@pytest.mark.slow
@pytest.mark.parametrize("h", STEP_SIZES)
@pytest.mark.parametrize("params", [{}, CUSTOM], ids=["defaults", "custom"])
@pytest.mark.parametrize("road", ["step", "sine"])
def test_zero_order_hold_matches_expm(quarter_car_fmu, road, params, h):
    n = int(round(STOP / h))
    grid = np.arange(n + 1) * h
    if road == "step":
        table_t, table_v = [0.0, 0.5, 0.5, STOP], [0.0, 0.0, 0.05, 0.05]
        zr = road_step(grid)
    else:
        table_t, table_v = grid, road_sine(grid)
        zr = table_v
    result = run_fmpy(quarter_car_fmu, h, table_t, table_v, params)
    grid_index = np.rint(result["time"] / h).astype(int)
    assert np.allclose(result["time"], grid[grid_index], rtol=0, atol=1e-9 * h)
    p = dict(reference.DEFAULTS, **params)
    x0 = (p.get("zs0", 0.0), p.get("zu0", 0.0), p.get("vs0", 0.0), p.get("vu0", 0.0))
    expected = reference.simulate(params, grid, zr, x0=x0)
    errors = relative_errors(result, expected, grid_index)
    print(f"ZOH {road:4s} {('custom' if params else 'defaults'):8s} h={h:g}: "
          + ", ".join(f"{k} {v:.1e}" for k, v in errors.items()))
    assert max(errors.values()) <= 1e-10, errors
    # The response is not trivially small: the road moved the body.
    assert np.max(np.abs(expected["zs"])) > 1e-3


@pytest.mark.slow
@pytest.mark.parametrize("h", STEP_SIZES)
def test_first_order_hold_reproduces_ramp(quarter_car_fmu, h):
    # fmpy 0.3.32's simulate_fmu(set_input_derivatives=True) sizes its derivative
    # buffer for nine inputs and fails for one, so this master loop calls
    # fmi2SetRealInputDerivatives itself. The road is flat, then ramps up 5 cm
    # between 0.5 s and 1.5 s, then is flat again: exact under first-order hold.
    n = int(round(STOP / h))
    grid = np.arange(n + 1) * h
    zr = np.interp(grid, [0.0, 0.5, 1.5, STOP], [0.0, 0.0, 0.05, 0.05])
    slope = np.where((grid >= 0.5 - 1e-9) & (grid < 1.5 - 1e-9), 0.05, 0.0)
    p = dict(reference.DEFAULTS, **CUSTOM)
    x0 = (p["zs0"], 0.0, 0.0, p["vu0"])
    expected = reference.simulate(CUSTOM, grid, zr, zr_slope=slope, x0=x0)
    result = drive.run(quarter_car_fmu, CUSTOM, grid, zr, zr_slope=slope)
    errors = relative_errors(result, expected, np.arange(n + 1))
    print(f"FOH ramp h={h:g}: " + ", ".join(f"{k} {v:.1e}" for k, v in errors.items()))
    assert max(errors.values()) <= 1e-10, errors
    # Without the derivatives the coarse runs are measurably different: the
    # derivatives are really used.
    if h >= 1e-2:
        held = drive.run(quarter_car_fmu, CUSTOM, grid, zr)
        assert np.max(np.abs(held["zs"] - result["zs"])) > 1e-5


def test_actuator_force_matches_expm(quarter_car_fmu):
    """Fa driven through the FMU (a force sine on top of a road sine) against the
    reference, which takes the force in physical units: catches a flipped sign or a
    missing force term where the FMU reads its inputs."""
    h = 1e-3
    grid = np.arange(int(round(2.0 / h)) + 1) * h
    zr = road_sine(grid)
    fa = 400.0 * np.sin(2 * np.pi * 3.0 * grid) + 150.0
    result = drive.run(quarter_car_fmu, CUSTOM, grid, zr, fa=fa,
                       outputs=("zs", "zu", "vs", "vu", "acc_s", "acc_u", "susp_force"))
    p = dict(reference.DEFAULTS, **CUSTOM)
    expected = reference.simulate(CUSTOM, grid, zr, fa=fa, x0=(p["zs0"], 0.0, 0.0, p["vu0"]))
    without_force = reference.simulate(CUSTOM, grid, zr, x0=(p["zs0"], 0.0, 0.0, p["vu0"]))
    for name in ("zs", "zu", "vs", "vu", "acc_s", "acc_u", "susp_force"):
        peak = np.max(np.abs(expected[name]))
        error = np.max(np.abs(result[name] - expected[name])) / peak
        assert error <= 1e-10, (name, error)
    # The force matters: without it the body moves measurably differently.
    assert np.max(np.abs(expected["zs"] - without_force["zs"])) > 1e-3


def test_force_at_rest_accelerates_the_body_up(quarter_car_fmu):
    """+Fa pushes the body up and the wheel down, at once (direct feedthrough)."""
    slave = drive.Slave(quarter_car_fmu)
    try:
        fmu = drive.initialize(slave, {"Ms": 300.0, "Mu": 40.0})
        fmu.setReal(slave.refs(["Fa"]), [600.0])
        acc_s, acc_u = fmu.getReal(slave.refs(["acc_s", "acc_u"]))
        assert acc_s == pytest.approx(600.0 / 300.0, rel=1e-15)
        assert acc_u == pytest.approx(-600.0 / 40.0, rel=1e-15)
        fmu.doStep(0.0, 1e-3)
        zs, zu = fmu.getReal(slave.refs(["zs", "zu"]))
        assert zs > 0 > zu
    finally:
        slave.close()


def test_nearby_step_sizes_each_get_their_own_matrices(quarter_car_fmu):
    """Step sizes closer than 1e-3 relative (a regular step and a slightly shortened
    one, alternating) in one instance, each against its own exact answer."""
    steps = np.tile([1e-2, 1e-2 * (1 - 2e-4), 1e-2 * (1 + 1e-7)], 100)
    grid = np.concatenate([[0.0], np.cumsum(steps)])
    zr = road_step(grid) + 0.01 * np.sin(7.0 * grid)
    result = drive.run(quarter_car_fmu, CUSTOM, grid, zr)
    p = dict(reference.DEFAULTS, **CUSTOM)
    expected = reference.simulate(CUSTOM, grid, zr, x0=(p["zs0"], 0.0, 0.0, p["vu0"]))
    errors = relative_errors(result, expected, np.arange(len(grid)))
    assert max(errors.values()) <= 1e-11, errors
