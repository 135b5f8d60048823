"""Issue 13 for the half car, the full car and the corner: the same effects, each
against a simpler model it reduces to or an independent reference.
- A half car whose pitch inertia is Iyy = Ms a b has decoupled axles: each is a quarter
  car with the sprung mass Ms b / (a + b) at the front and Ms a / (a + b) at the rear.
  Its front corner is checked against the independent scipy reference of the quarter
  car (tests/nonlinear_reference.py), with lift-off, stops, a two-rate damper and
  strut friction.
- A full car on a road that is the same under both wheels of an axle moves like the
  half car with every corner parameter doubled (both sides lumped).
- The corner cut at its mount, its mount moved from outside, against the scipy
  reference with the mount's motion held over each step as the FMU holds it.
And the refusals name the per-axle parameters."""

import numpy as np
import pytest

import drive
import nonlinear_reference as ref
from conftest import FMU_DIR
from test_nonlinear import bump

HALF_CAR, FULL_CAR = str(FMU_DIR / "HalfCar.fmu"), str(FMU_DIR / "FullCar.fmu")
CORNER = str(FMU_DIR / "Corner.fmu")
MS, A, B = 1200.0, 1.2, 1.4
DECOUPLED = {"Iyy": MS * A * B}


FRONT_CASES = {
    "lift-off": ({"tire_lift_off": True}, {"lift_off": True}, 0.08),
    "stops and two-rate damper": (
        {"two_rate_damper": True, "Bs_rebound_f": 7000.0, "end_stops": True, "bump_clearance_f": 0.03,
         "rebound_clearance_f": 0.02, "K_stop_f": 3e5, "B_stop_f": 1500.0},
        {"Bs_rebound": 7000.0, "stops": (0.03, 0.02, 3e5, 1500.0)}, 0.08),
    "strut friction": ({"F_strut_f": 300.0}, {"F_strut": 300.0}, 0.03),
}


@pytest.mark.parametrize("case", sorted(FRONT_CASES))
def test_a_decoupled_half_car_front_is_the_quarter_car_reference(case):
    params, effects, height = FRONT_CASES[case]
    grid = np.arange(0, 1201) * 1e-3
    zr = bump(grid, height=height)
    outputs = ["zs", "pitch", "vs", "pitch_rate", "zu_f", "vu_f", "zu_r", "contact_f", "tire_force_total_f"]
    ours = drive.run_held(HALF_CAR, {**DECOUPLED, **params}, grid, {"zr_f": zr, "zr_r": 0 * zr}, outputs)
    plant = ref.Quarter(Ms=MS * B / (A + B), Mu=70.0, Ks=36000.0, Bs=3000.0, Kt=320000.0, **effects)
    states, switches = ref.simulate(plant, grid, zr)
    assert len(switches) >= 2, switches
    front = {"zs": ours["zs"] - A * ours["pitch"], "vs": ours["vs"] - A * ours["pitch_rate"],
             "zu": ours["zu_f"], "vu": ours["vu_f"]}
    for i, name in enumerate(["zs", "vs", "zu", "vu"]):
        peak = np.max(np.abs(states[:, i]))
        error = np.max(np.abs(front[name] - states[:, i]))
        assert error <= 1e-8 * peak, (name, error / peak)
    # The rear axle does not feel the front: it stays at rest.
    assert np.max(np.abs(ours["zu_r"])) < 1e-12
    if case == "lift-off":
        assert ours["contact_f"].min() == 0.0 and ours["tire_force_total_f"].min() == 0.0
        static = MS * 9.81 * B / (A + B) + 70.0 * 9.81
        assert abs(ours["tire_force_total_f"][0] - static) < 1e-9 * static


HALF_OF = {"Mu_f": 35.0, "Ks_f": 18000.0, "Bs_f": 1500.0, "Kt_f": 160000.0,
           "Mu_r": 35.0, "Ks_r": 20000.0, "Bs_r": 1400.0, "Kt_r": 160000.0,
           "Bs_rebound_f": 3000.0, "Bs_rebound_r": 2800.0, "K_stop_f": 2e5, "K_stop_r": 2e5,
           "B_stop_f": 500.0, "B_stop_r": 500.0, "F_strut_f": 60.0, "F_strut_r": 40.0}


def test_a_full_car_on_an_even_road_is_the_half_car_with_both_sides_lumped():
    grid = np.arange(0, 1201) * 1e-3
    front = bump(grid, height=0.09)
    rear = bump(grid, height=0.09, start=0.3)
    effects = {"tire_lift_off": True, "two_rate_damper": True, "end_stops": True,
               "bump_clearance_f": 0.04, "bump_clearance_r": 0.03}
    full = drive.run_held(FULL_CAR, {**HALF_OF, **effects}, grid,
               {"zr_fl": front, "zr_fr": front, "zr_rl": rear, "zr_rr": rear},
               ["zs", "pitch", "roll", "zu_fl", "zu_fr", "zu_rr", "contact_fl", "contact_rr",
                "tire_force_total_fl", "tire_force_total_rr", "susp_force_rl"])
    half = drive.run_held(HALF_CAR, {**{k: 2 * v for k, v in HALF_OF.items()}, **effects}, grid,
               {"zr_f": front, "zr_r": rear},
               ["zs", "pitch", "zu_f", "zu_r", "contact_f", "contact_r", "tire_force_total_f",
                "tire_force_total_r", "susp_force_r"])
    pairs = [("zs", "zs", 1), ("pitch", "pitch", 1), ("zu_fl", "zu_f", 1), ("zu_fr", "zu_f", 1),
             ("zu_rr", "zu_r", 1), ("tire_force_total_fl", "tire_force_total_f", 0.5),
             ("tire_force_total_rr", "tire_force_total_r", 0.5), ("susp_force_rl", "susp_force_r", 0.5)]
    for mine, theirs, factor in pairs:
        peak = np.max(np.abs(half[theirs]))
        error = np.max(np.abs(full[mine] - factor * half[theirs]))
        assert error <= 1e-8 * peak, (mine, error / peak)
    assert np.array_equal(full["contact_fl"], half["contact_f"])
    assert np.array_equal(full["contact_rr"], half["contact_r"])
    assert half["contact_f"].min() == 0.0 and half["contact_r"].min() == 0.0
    # The two sides' simultaneous switches are taken one after the other, and where a
    # choice is rounding noise (a stuck strut's damper state) the sides may choose
    # differently: they agree to the reference's 1e-8, not bit for bit.
    assert np.max(np.abs(full["roll"])) < 1e-8 * np.max(np.abs(full["pitch"]))


CORNER_CASES = {
    "lift-off": ({"tire_lift_off": True, "body_load": 2000.0}, {"lift_off": True, "body_load": 2000.0}),
    "stops and two-rate damper": (
        {"tire_lift_off": True, "two_rate_damper": True, "Bs_rebound": 4000.0, "end_stops": True,
         "bump_clearance": 0.025, "rebound_clearance": 0.02},
        {"lift_off": True, "Bs_rebound": 4000.0, "stops": (0.025, 0.02, 2e5, 500.0)}),
}


@pytest.mark.parametrize("case", sorted(CORNER_CASES))
def test_a_corner_under_a_moving_mount_is_the_reference(case):
    params, effects = CORNER_CASES[case]
    grid = np.arange(0, 1001) * 1e-3
    zr = bump(grid, height=0.07)
    z_mount = 0.02 * np.sin(2 * np.pi * 1.5 * grid)
    v_mount = 0.02 * 2 * np.pi * 1.5 * np.cos(2 * np.pi * 1.5 * grid)
    ours = drive.run_held(CORNER, params, grid, {"zr": zr, "z_mount": z_mount, "v_mount": v_mount},
                          ["zu", "vu", "contact", "tire_force_total", "F_mount"])
    plant = ref.Corner(**effects)
    states, switches = ref.simulate(plant, grid, list(zip(zr, z_mount, v_mount)))
    assert len(switches) >= 2, switches
    for i, name in [(2, "zu"), (3, "vu")]:
        peak = np.max(np.abs(states[:, i]))
        error = np.max(np.abs(ours[name] - states[:, i]))
        assert error <= 1e-8 * peak, (name, error / peak)
    assert ours["contact"].min() == 0.0 and ours["tire_force_total"].min() == 0.0
    assert ours["tire_force_total"][0] == pytest.approx(plant.load, rel=1e-12)


@pytest.mark.parametrize("path,params,culprit", [
    (CORNER, {"body_load": -1.0}, "body_load"),
    (CORNER, {"end_stops": True, "B_stop": -1.0}, "B_stop"),
    (HALF_CAR, {"two_rate_damper": True, "Bs_rebound_r": -1.0}, "Bs_rebound_r"),
    (HALF_CAR, {"end_stops": True, "K_stop_f": 0.0}, "K_stop_f"),
    (HALF_CAR, {"F_strut_r": -2.0}, "F_strut_r"),
    (FULL_CAR, {"end_stops": True, "rebound_clearance_r": 0.0}, "rebound_clearance_r"),
    (FULL_CAR, {"gravity": -1.0}, "gravity"),
])
def test_bad_effect_parameters_of_the_cars_are_refused_naming_them(path, params, culprit):
    message = drive.refusal(path, params)
    assert culprit in message, message


@pytest.mark.slow
def test_a_stuck_strut_with_a_two_rate_damper_does_not_chatter():
    """While a strut is stuck its damper's rate is zero in either damper state, and its
    sign is rounding noise: deciding the damper's state by that sign switched it back
    and forth at one instant until the bound (FullCar, rear strut friction; the C
    catalogue with its effects on found it: this is its run of variant 2, with the same
    fixed step h = 3 ms, and it failed at step 318)."""
    params = {"end_stops": True, "two_rate_damper": True, "tire_lift_off": True, "gravity": 0.5,
              "bump_clearance_f": 0.002, "rebound_clearance_f": 0.002, "bump_clearance_r": 0.002,
              "rebound_clearance_r": 0.002, "F_strut_r": 20.0}
    slave = drive.Slave(FULL_CAR)
    try:
        fmu = drive.initialize(slave, params, stop=10.0)
        road, contact = slave.refs(["zr_fl"]), slave.refs(["contact_fl"])
        h, flips, last = 3e-3, 0, 1.0
        for k in range(1000):
            fmu.setReal(road, [0.03 * np.sin(0.03 * k)])
            fmu.doStep(k * h, h)
            now = fmu.getReal(contact)[0]
            flips, last = flips + (now != last), now
        assert flips >= 2 and np.isfinite(fmu.getReal(slave.refs(["zs"]))[0])
    finally:
        slave.close()
