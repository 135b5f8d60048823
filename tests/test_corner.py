"""Corner.fmu alone against an independent reference with prescribed mount motion: the
wheel's equation written out in physical states (zu, vu), stepped exactly with
scipy.linalg.expm (Van Loan) under zero-order hold and with every input ramped
(first-order hold on z_mount, v_mount, zr and Fa)."""

import numpy as np
import pytest
import scipy.linalg
import fmpy.validation

import drive
from conftest import FMU_DIR

CORNER = str(FMU_DIR / "Corner.fmu")
DEFAULTS = dict(Mu=35.0, Ks=16000.0, Bs=1500.0, Kt=160000.0, Bt=0.0)
INPUTS = ["z_mount", "v_mount", "zr", "Fa"]
OUTPUTS = ["F_mount", "zu", "vu", "acc_u", "susp_defl", "tire_defl", "susp_force", "tire_force"]


def model(p):
    """x = (zu, vu); u = (z_mount, v_mount, zr, Fa, zr_dot)."""
    Mu, Ks, Bs, Kt, Bt = (p[k] for k in ("Mu", "Ks", "Bs", "Kt", "Bt"))
    A = np.array([[0.0, 1.0], [-(Ks + Kt) / Mu, -(Bs + Bt) / Mu]])
    B = np.array([[0, 0, 0, 0, 0], [Ks / Mu, Bs / Mu, Kt / Mu, -1 / Mu, Bt / Mu]])
    return A, B


def outputs(p, x, u):
    zu, vu = x
    z_mount, v_mount, zr, fa, zr_dot = u
    susp = p["Ks"] * (zu - z_mount) + p["Bs"] * (vu - v_mount)
    tire = p["Kt"] * (zr - zu) + p["Bt"] * (zr_dot - vu)
    return dict(F_mount=susp + fa, zu=zu, vu=vu, acc_u=(tire - susp - fa) / p["Mu"],
                susp_defl=z_mount - zu, tire_defl=zu - zr, susp_force=susp, tire_force=tire)


def reference(p, times, u, slopes):
    """Exact steps for inputs u[k] (columns z_mount, v_mount, zr, Fa) with slopes[k]
    over each step; the road's rate zr_dot is the zr slope of the step."""
    A, B = model(p)
    n, m = 2, 5
    x = np.zeros(2)
    rows = []
    full = lambda k, at_end: np.append(u[k] + (times[k + 1] - times[k] if at_end else 0.0) * slopes[k],
                                       slopes[k][2])
    rows.append(outputs(p, x, np.append(u[0], slopes[0][2])))
    for k in range(len(times) - 1):
        h = times[k + 1] - times[k]
        M = np.zeros((n + 2 * m, n + 2 * m))
        M[:n, :n], M[:n, n:n + m], M[n:n + m, n + m:] = A, B, np.eye(m)
        E = scipy.linalg.expm(M * h)
        u0, u1 = np.append(u[k], slopes[k][2]), np.append(slopes[k], 0.0)
        x = E[:n, :n] @ x + E[:n, n:n + m] @ u0 + E[:n, n + m:] @ u1
        rows.append(outputs(p, x, full(k, True)))
    return {name: np.array([r[name] for r in rows]) for name in OUTPUTS}


def run(params, times, u, slopes, ramped):
    slave = drive.Slave(CORNER)
    try:
        fmu = slave.fmu
        fmu.setupExperiment(startTime=0.0, stopTime=times[-1])
        fmu.enterInitializationMode()
        for name, value in params.items():
            fmu.setReal(slave.refs([name]), [value])
        refs = slave.refs(INPUTS)
        fmu.setReal(refs, list(u[0]))
        if ramped:
            fmu.setRealInputDerivatives(refs, [1] * 4, list(slopes[0]))
        fmu.exitInitializationMode()
        rows = [fmu.getReal(slave.refs(OUTPUTS))]
        for k in range(len(times) - 1):
            fmu.setReal(refs, list(u[k]))
            if ramped:
                fmu.setRealInputDerivatives(refs, [1] * 4, list(slopes[k]))
            fmu.doStep(times[k], times[k + 1] - times[k])
            rows.append(fmu.getReal(slave.refs(OUTPUTS)))
        rows = np.array(rows)
        return {name: rows[:, j] for j, name in enumerate(OUTPUTS)}
    finally:
        slave.close()


def mount_motion(times):
    """A body bouncing at 1.3 Hz over a road with a 2 cm step, and an actuator."""
    z = 0.02 * np.sin(2 * np.pi * 1.3 * times)
    v = 0.02 * 2 * np.pi * 1.3 * np.cos(2 * np.pi * 1.3 * times)
    zr = np.where(times >= 0.3, 0.02, 0.0) + 0.004 * np.sin(2 * np.pi * 9 * times)
    fa = 200.0 * np.sin(2 * np.pi * 2 * times)
    return np.stack([z, v, zr, fa], axis=1)


@pytest.mark.parametrize("h", [1e-3, 1e-2])
@pytest.mark.parametrize("params", [{}, {"Mu": 42.0, "Bs": 1900.0, "Bt": 120.0}], ids=["defaults", "tire-damper"])
def test_zero_order_hold_matches_the_reference(params, h):
    p = dict(DEFAULTS, **params)
    times = np.arange(int(round(2.0 / h)) + 1) * h
    u = mount_motion(times)
    slopes = np.zeros_like(u)
    if p["Bt"] > 0:  # a held road that jumps passes an impulse through Bt: keep it continuous
        u[:, 2] = u[0, 2]
    result = run(params, times, u, slopes, ramped=False)
    expected = reference(p, times, u, slopes)
    for name in OUTPUTS:
        peak = np.max(np.abs(expected[name]))
        assert np.max(np.abs(result[name] - expected[name])) <= 1e-10 * peak, name


@pytest.mark.parametrize("params", [{}, {"Bt": 150.0}], ids=["defaults", "tire-damper"])
def test_first_order_hold_on_the_mount_matches_the_reference(params):
    """Piecewise-linear inputs set with their slopes: exact under first-order hold."""
    p = dict(DEFAULTS, **params)
    h = 5e-3
    times = np.arange(401) * h
    knots = mount_motion(times)
    slopes = np.vstack([np.diff(knots, axis=0) / h, np.zeros((1, 4))])
    result = run(params, times, knots, slopes, ramped=True)
    expected = reference(p, times, knots, slopes)
    for name in OUTPUTS:
        peak = np.max(np.abs(expected[name]))
        assert np.max(np.abs(result[name] - expected[name])) <= 1e-10 * peak, name
    held = run(params, times, knots, np.zeros_like(slopes), ramped=False)
    assert np.max(np.abs(held["zu"] - result["zu"])) > 1e-5  # the slopes were used


def test_f_mount_is_the_force_on_the_body_at_once():
    """Raise the mount by 1 cm at rest: F_mount = -Ks * 0.01 at once (the spring
    pulls the body down), and +Fa pushes the body up."""
    slave = drive.Slave(CORNER)
    try:
        fmu = drive.initialize(slave, {})
        fmu.setReal(slave.refs(["z_mount", "Fa"]), [0.01, 250.0])
        force, defl = fmu.getReal(slave.refs(["F_mount", "susp_defl"]))
        assert force == pytest.approx(-16000.0 * 0.01 + 250.0, rel=1e-14)
        assert defl == pytest.approx(0.01, rel=1e-14)
    finally:
        slave.close()


def test_corner_validates():
    assert fmpy.validation.validate_fmu(CORNER) == []
