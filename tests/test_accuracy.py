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
