"""Issue 15, part 1: the semi-active damper. With semi_active on, the damper's
coefficient is the command input Bs_cmd clamped to Bs_min..Bs_max and held over each
step. Checked against the quarter car written again here from its equations and
stepped with scipy.linalg.expm for the coefficient of each step; against the passive
plant with the same coefficient; for the statistics, against the same run at another
step size; and for refusals, by name."""

import numpy as np
import pytest
import scipy.linalg

import drive
from conftest import FMU_DIR
from drive import run_held
from test_random_road import DEFAULT, quarter_car

QUARTER_CAR = str(FMU_DIR / "QuarterCar.fmu")
BOUNDS = {"semi_active": True, "Bs_min": 300.0, "Bs_max": 4000.0}
OUTPUTS = ["zs", "vs", "zu", "vu", "acc_s", "susp_force", "Bs_applied"]


def commands(grid):
    """A command that changes every 20 ms, below, inside and above the bounds and back
    to values it held before (the realisations kept for them are used again)."""
    levels = [200.0, 1000.0, 2500.0, 9000.0, 1000.0, -50.0, 2500.0, 3999.0]
    return np.array([levels[int(t / 0.02) % len(levels)] for t in grid])


def road(grid):
    return 0.03 * np.sin(2 * np.pi * 1.7 * grid) + 0.01 * np.sin(2 * np.pi * 9.0 * grid)


def reference(grid, zr, command, bounds):
    """x' = A(c) x + b zr with the clamped command's coefficient c held over each step;
    the outputs at grid point k read with the command that is held then (step k - 1's,
    the first one's at the start)."""
    clamped = np.clip(command, bounds["Bs_min"], bounds["Bs_max"])
    x = np.zeros(4)
    rows = []
    for k in range(len(grid)):
        c = clamped[max(k - 1, 0)]
        a, b, out = quarter_car({**DEFAULT, "Bs": c})
        rows.append([*x, a[1] @ x, out["susp_force"] @ x, c])
        if k + 1 < len(grid):
            a, b, _ = quarter_car({**DEFAULT, "Bs": clamped[k]})
            m = np.zeros((5, 5))
            m[:4, :4], m[:4, 4] = a, b
            x = (scipy.linalg.expm(m * (grid[k + 1] - grid[k])) @ np.append(x, zr[k]))[:4]
    return np.array(rows)


def test_commanded_damper_against_the_equations_stepped_by_scipy():
    grid = np.linspace(0.0, 0.4, 401)
    zr, command = road(grid), commands(grid)
    got = run_held(QUARTER_CAR, BOUNDS, grid, {"zr": zr, "Bs_cmd": command}, OUTPUTS)
    want = reference(grid, zr, command, BOUNDS)
    for j, name in enumerate(OUTPUTS):
        peak = np.max(np.abs(want[:, j]))
        error = np.max(np.abs(got[name] - want[:, j])) / peak
        assert error < 1e-11, (name, error)
    # The clamp: below Bs_min (and negative) gives Bs_min, above Bs_max gives Bs_max.
    assert set(got["Bs_applied"]) == {300.0, 1000.0, 2500.0, 4000.0, 3999.0}


def test_semi_active_at_a_held_command_is_the_passive_damper_of_that_rate():
    grid = np.linspace(0.0, 0.3, 301)
    zr = road(grid)
    active = run_held(QUARTER_CAR, BOUNDS, grid, {"zr": zr, "Bs_cmd": np.full(301, 2200.0)}, OUTPUTS)
    passive = run_held(QUARTER_CAR, {"Bs": 2200.0}, grid, {"zr": zr}, OUTPUTS)
    for name in OUTPUTS:
        assert np.array_equal(active[name], passive[name]), name
    # With semi_active off the command is ignored.
    ignored = run_held(QUARTER_CAR, {"Bs": 2200.0}, grid, {"zr": zr, "Bs_cmd": commands(grid)}, OUTPUTS)
    for name in OUTPUTS:
        assert np.array_equal(ignored[name], passive[name]), name


def test_equal_bounds_make_a_fixed_damper_whatever_the_command():
    """Bs_min = Bs_max is allowed (a damper that cannot be adjusted): every command, below,
    inside or above, gives that rate, and the car is the passive one with Bs at it."""
    grid = np.linspace(0.0, 0.3, 301)
    zr = road(grid)
    fixed = {"semi_active": True, "Bs_min": 2200.0, "Bs_max": 2200.0}
    active = run_held(QUARTER_CAR, fixed, grid, {"zr": zr, "Bs_cmd": commands(grid)}, OUTPUTS)
    passive = run_held(QUARTER_CAR, {"Bs": 2200.0}, grid, {"zr": zr}, OUTPUTS)
    assert set(active["Bs_applied"]) == {2200.0}
    for name in OUTPUTS:
        assert np.array_equal(active[name], passive[name]), name


@pytest.mark.parametrize("model,corners", [
    ("HalfCar", {"_f": ("Bs_f", 3000.0), "_r": ("Bs_r", 2800.0)}),
    ("FullCar", {"_fl": ("Bs_f", 1500.0), "_fr": ("Bs_f", 1500.0), "_rl": ("Bs_r", 1400.0), "_rr": ("Bs_r", 1400.0)}),
])
def test_car_commands_act_on_their_own_corner(model, corners):
    """Every corner commanded to one rate per axle is the passive car with those rates;
    the start values of the commands are the passive rates."""
    path = str(FMU_DIR / f"{model}.fmu")
    grid = np.linspace(0.0, 0.3, 151)
    roads = {f"zr{s}": 0.02 * np.sin(2 * np.pi * (1.0 + i) * grid) for i, s in enumerate(corners)}
    outputs = [f"susp_force{s}" for s in corners] + ["acc_seat", "acc_seat_wk"]
    rates = {"_f": 2100.0, "_r": 900.0}
    cmds = {f"Bs_cmd{s}": np.full(len(grid), rates[s[:2]]) for s in corners}
    active = run_held(path, {"semi_active": True, "Bs_max": 9000.0}, grid, {**roads, **cmds}, outputs)
    passive = run_held(path, {"Bs_f": 2100.0, "Bs_r": 900.0}, grid, roads, outputs)
    for name in outputs:
        assert np.allclose(active[name], passive[name], rtol=0, atol=1e-13 * np.max(np.abs(passive[name]))), name
    default = run_held(path, {"semi_active": True}, grid, roads, outputs)
    plain = run_held(path, {}, grid, roads, outputs)
    for name in outputs:
        assert np.array_equal(default[name], plain[name]), name
    # One corner's command moves that corner's damper only: its force changes first.
    first = next(iter(corners))
    one = run_held(path, {"semi_active": True}, grid, {**roads, f"Bs_cmd{first}": np.full(len(grid), 700.0)},
                   outputs + [f"Bs_applied{s}" for s in corners])
    assert one[f"Bs_applied{first}"][-1] == 700.0
    assert all(one[f"Bs_applied{s}"][-1] == corners[s][1] for s in corners if s != first)
    assert not np.allclose(one[f"susp_force{first}"], plain[f"susp_force{first}"])


def test_running_statistics_under_a_switching_command_do_not_depend_on_the_step():
    """The command and the road change on a 10 ms grid; stepped at 5 ms and at 1 ms
    (both held the same), the exact statistics agree."""
    figures = {}
    for h in (5e-3, 1e-3):
        grid = np.linspace(0.0, 0.5, int(round(0.5 / h)) + 1)
        command = np.array([3500.0 if int(t / 0.01 + 1e-9) % 2 else 400.0 for t in grid])
        zr = road(np.floor(grid / 0.01 + 1e-9) * 0.01)
        got = run_held(QUARTER_CAR, BOUNDS, grid, {"zr": zr, "Bs_cmd": command},
                       ["rms_acc_s_wk", "rms_susp_defl", "rms_tire_force", "max_susp_defl", "susp_defl"])
        figures[h] = {k: v[-1] for k, v in got.items() if k != "susp_defl"}
    for name, coarse in figures[5e-3].items():
        assert coarse == pytest.approx(figures[1e-3][name], rel=1e-10), name
    # And they are the run's: the trapezoid rule on the 1 ms samples of susp_defl.
    samples = got["susp_defl"]
    trapezoid = np.sqrt(np.sum((samples[1:] ** 2 + samples[:-1] ** 2) / 2) * 1e-3 / 0.5)
    assert figures[1e-3]["rms_susp_defl"] == pytest.approx(trapezoid, rel=1e-4)
    assert 0 <= figures[1e-3]["max_susp_defl"] - np.max(np.abs(samples)) < 1e-3 * np.max(np.abs(samples))


@pytest.mark.parametrize("params,variable,text", [
    ({"semi_active": True, "Bs_min": -1.0}, "Bs_min", "can only dissipate"),
    ({"semi_active": True, "Bs_min": 500.0, "Bs_max": 400.0}, "Bs_max", "must be >= Bs_min = 500"),
    ({"semi_active": True, "two_rate_damper": True}, "Bs_cmd", "two_rate_damper must be off"),
])
def test_bad_bounds_are_refused_by_name(params, variable, text):
    message = drive.refusal(QUARTER_CAR, params)
    assert f": {variable}: " in message, message
    assert text in message, message


def test_bounds_off_while_passive_are_not_checked():
    """The bounds matter only with semi_active on: a passive car accepts any."""
    slave = drive.Slave(QUARTER_CAR)
    try:
        drive.initialize(slave, {"Bs_min": -1.0, "Bs_max": -2.0})
    finally:
        slave.close()


def test_model_exchange_with_a_held_command_is_the_passive_damper():
    """Under Model Exchange (CVode) the commanded damper (9000 clamped to 4000) runs as
    the passive damper of 4000, and not as the default 1500."""
    import fmpy

    common = dict(stop_time=1.0, output_interval=0.01, output=["zs", "susp_force", "Bs_applied"])
    road = np.array([(0.0, 0.0), (0.3, 0.0), (0.3, 0.02), (1.0, 0.02)], dtype=[("time", float), ("zr", float)])
    me = fmpy.simulate_fmu(QUARTER_CAR, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10,
                           start_values={"semi_active": True, "Bs_cmd": 9000.0}, input=road, **common)
    passive = fmpy.simulate_fmu(QUARTER_CAR, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10,
                                start_values={"Bs": 4000.0}, input=road, **common)
    assert np.all(me["Bs_applied"] == 4000.0)
    for name in ("zs", "susp_force"):
        assert np.max(np.abs(me[name] - passive[name])) < 1e-9 * np.max(np.abs(passive[name])), name
    default = fmpy.simulate_fmu(QUARTER_CAR, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10,
                                input=road, **common)
    assert np.max(np.abs(me["zs"] - default["zs"])) > 1e-3 * np.max(np.abs(default["zs"]))
