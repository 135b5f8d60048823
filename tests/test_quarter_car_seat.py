"""QuarterCarSeat, the 3-DOF quarter car with a seat, against a model of our own in
numpy: its mass, damping and stiffness matrices written from the equations of
documentation.md, stepped exactly with inputs held over each step (scipy's expm of
the augmented matrix), Wk from the standard's factors; its modes against numpy's
eigenvalues; and in the limit of a rigid cushion, QuarterCar with the seat's mass on
the body."""

import numpy as np
import pytest
import scipy.linalg

from conftest import FMU_DIR
from drive import run_held
from test_ride_metrics import random_inputs, weighted_reference

FMU = FMU_DIR / "QuarterCarSeat.fmu"
DEFAULT = dict(M_seat=75.0, K_seat=45000.0, B_seat=800.0, Ms=250.0, Mu=35.0, Ks=16000.0,
               Bs=1500.0, Kt=160000.0)
OUTPUTS = ("z_seat", "v_seat", "acc_seat", "seat_defl", "zs", "vs", "acc_s", "zu", "vu", "acc_u",
           "susp_defl", "tire_defl", "susp_force", "tire_force")


def plant(p):
    """x = (zs, zu, z_seat, vs, vu, v_seat), u = (zr, Fa): A, B and each output's row
    (c, d) with y = c x + d u."""
    m = np.diag([p["Ms"], p["Mu"], p["M_seat"]])
    ks, kt, k_seat = p["Ks"], p["Kt"], p["K_seat"]
    bs, b_seat = p["Bs"], p["B_seat"]
    k = np.array([[ks + k_seat, -ks, -k_seat], [-ks, ks + kt, 0.0], [-k_seat, 0.0, k_seat]])
    c = np.array([[bs + b_seat, -bs, -b_seat], [-bs, bs, 0.0], [-b_seat, 0.0, b_seat]])
    forces = np.array([[0.0, 1.0], [kt, -1.0], [0.0, 0.0]])  # zr pulls the wheel; Fa body up, wheel down
    mi = np.linalg.inv(m)
    a = np.block([[np.zeros((3, 3)), np.eye(3)], [-mi @ k, -mi @ c]])
    b = np.vstack([np.zeros((3, 2)), mi @ forces])
    e = np.eye(6)
    rows = {
        "zs": (e[0], [0, 0]), "zu": (e[1], [0, 0]), "z_seat": (e[2], [0, 0]),
        "vs": (e[3], [0, 0]), "vu": (e[4], [0, 0]), "v_seat": (e[5], [0, 0]),
        "acc_s": (a[3], b[3]), "acc_u": (a[4], b[4]), "acc_seat": (a[5], b[5]),
        "seat_defl": (e[2] - e[0], [0, 0]), "susp_defl": (e[0] - e[1], [0, 0]),
        "tire_defl": (e[1], [-1, 0]), "tire_force": (-kt * e[1], [kt, 0]),
        "susp_force": (ks * (e[1] - e[0]) + bs * (e[4] - e[3]), [0, 0]),
    }
    return a, b, {name: (np.asarray(cr, float), np.asarray(dr, float)) for name, (cr, dr) in rows.items()}


def held_response(a, b, times, u):
    """The state at the grid points, u[k] held over [t_k, t_k+1], from rest."""
    n, m = b.shape
    x, states = np.zeros(n), [np.zeros(n)]
    for k in range(len(times) - 1):
        big = np.zeros((n + m, n + m))
        big[:n, :n], big[:n, n:] = a, b
        step = scipy.linalg.expm(big * (times[k + 1] - times[k]))
        x = step[:n, :n] @ x + step[:n, n:] @ u[k]
        states.append(x)
    return np.array(states)


@pytest.fixture(scope="module")
def grid_and_inputs():
    times = np.concatenate([np.linspace(0, 1.5, 1501), 1.5 + np.cumsum(np.full(40, 0.0113))])
    zr, fa = random_inputs(times, 1, seed=21)
    return times, np.column_stack([zr[:, 0], fa[:, 0]])


def test_every_output_equals_the_numpy_model(grid_and_inputs):
    times, u = grid_and_inputs
    a, b, rows = plant(DEFAULT)
    x = held_response(a, b, times, u)
    got = run_held(FMU, {}, times, {"zr": u[:, 0], "Fa": u[:, 1]}, OUTPUTS + ("tire_force_total",))
    # An output at t_k (k >= 1) reads the input held over the step that ended there.
    held = np.vstack([u[:1], u[:-1]])
    for name in OUTPUTS:
        c, d = rows[name]
        expected = x @ c + held @ d
        peak = np.abs(expected).max()
        assert peak > 0, name
        assert np.abs(got[name] - expected).max() <= 1e-11 * peak, name
    # The tire carries the weight of all three masses.
    weight = (DEFAULT["M_seat"] + DEFAULT["Ms"] + DEFAULT["Mu"]) * 9.81
    assert np.allclose(got["tire_force_total"], weight + got["tire_force"], rtol=1e-14, atol=1e-9)


def test_comfort_at_the_seat_is_its_acceleration_through_wk(grid_and_inputs):
    times, u = grid_and_inputs
    a, b, rows = plant(DEFAULT)
    c_acc, d_acc = rows["acc_seat"]
    expected = weighted_reference(a, b, c_acc, d_acc, times, u)
    got = run_held(FMU, {}, times, {"zr": u[:, 0], "Fa": u[:, 1]}, ("acc_seat_wk",))
    peak = np.abs(expected).max()
    assert peak > 0.1
    assert np.abs(got["acc_seat_wk"] - expected).max() <= 1e-11 * peak


def test_the_modes_are_numpys_eigenvalues():
    import drive
    a, _, _ = plant(DEFAULT)
    lam = np.linalg.eigvals(a)
    upper = lam[lam.imag > 0]
    expected = sorted((abs(l) / (2 * np.pi), -l.real / abs(l)) for l in upper)
    slave = drive.Slave(str(FMU))
    try:
        fmu = drive.initialize(slave, {})
        names = [f"{m}_{kind}" for m in ("body", "seat", "wheel") for kind in ("freq_hz", "damping_ratio")]
        values = dict(zip(names, fmu.getReal(slave.refs(names))))
    finally:
        slave.close()
    got = sorted((values[f"{m}_freq_hz"], values[f"{m}_damping_ratio"]) for m in ("body", "seat", "wheel"))
    assert np.allclose(got, expected, rtol=1e-10, atol=0)
    # Named by what moves most: the body bounces slowest, the wheel hops fastest.
    assert values["body_freq_hz"] < values["seat_freq_hz"] < values["wheel_freq_hz"]


def test_a_rigid_cushion_makes_it_the_quarter_car_with_the_seat_on_the_body():
    times = np.linspace(0, 2, 2001)
    bump = np.where((times >= 0.2) & (times < 0.4), 0.02 * (1 - np.cos(2 * np.pi * (times - 0.2) / 0.2)), 0.0)
    k_seat = 1e9
    rigid = {"K_seat": k_seat, "B_seat": 0.6 * np.sqrt(k_seat * DEFAULT["M_seat"])}
    seat = run_held(FMU, rigid, times, {"zr": bump}, ("zs", "zu", "z_seat", "tire_force"))
    car = run_held(FMU_DIR / "QuarterCar.fmu", {"Ms": DEFAULT["Ms"] + DEFAULT["M_seat"]}, times, {"zr": bump},
                   ("zs", "zu", "tire_force"))
    for name in ("zs", "zu", "tire_force"):
        peak = np.abs(car[name]).max()
        assert np.abs(seat[name] - car[name]).max() <= 1e-4 * peak, name
    assert np.abs(seat["z_seat"] - seat["zs"]).max() <= 1e-4 * np.abs(seat["zs"]).max()
