"""Body.fmu alone against the rigid body in closed form with prescribed mount forces:
under held forces each step is z += v h + a h^2/2, under ramped forces the cubic term
joins; heave, pitch and roll from the sums of the forces and their moments."""

import numpy as np
import pytest
import fmpy.validation

import drive
from conftest import FMU_DIR

BODY = str(FMU_DIR / "Body.fmu")
P = dict(Ms=1200.0, Ixx=450.0, Iyy=1800.0, a=1.2, b=1.4, tw_f=1.5, tw_r=1.5, x_seat=0.25, y_seat=0.37)
CORNERS = ["fl", "fr", "rl", "rr"]


def mounts(p):
    return [(p["a"], p["tw_f"] / 2), (p["a"], -p["tw_f"] / 2), (-p["b"], p["tw_r"] / 2), (-p["b"], -p["tw_r"] / 2)]


def accelerations(p, forces):
    """(heave, pitch, roll) accelerations for the four mount forces."""
    xy = mounts(p)
    return np.array([sum(forces) / p["Ms"],
                     sum(-x * f for (x, _), f in zip(xy, forces)) / p["Iyy"],
                     sum(y * f for (_, y), f in zip(xy, forces)) / p["Ixx"]])


def outputs(p, q, v, acc):
    y = {"zs": q[0], "pitch": q[1], "roll": q[2], "vs": v[0], "pitch_rate": v[1], "roll_rate": v[2],
         "acc_s": acc[0], "pitch_acc": acc[1], "roll_acc": acc[2],
         "acc_seat": acc[0] - p["x_seat"] * acc[1] + p["y_seat"] * acc[2]}
    for c, (x, yy) in zip(CORNERS, mounts(p)):
        y[f"z_mount_{c}"] = q[0] - x * q[1] + yy * q[2]
        y[f"v_mount_{c}"] = v[0] - x * v[1] + yy * v[2]
    return y


def closed_form(p, times, forces, slopes):
    q, v = np.zeros(3), np.zeros(3)
    rows = [outputs(p, q, v, accelerations(p, forces[0]))]
    for k in range(len(times) - 1):
        h = times[k + 1] - times[k]
        a0, a1 = accelerations(p, forces[k]), accelerations(p, slopes[k])
        q = q + v * h + a0 * h * h / 2 + a1 * h ** 3 / 6
        v = v + a0 * h + a1 * h * h / 2
        rows.append(outputs(p, q, v, accelerations(p, forces[k] + h * slopes[k])))
    return {name: np.array([r[name] for r in rows]) for name in rows[0]}


def run(params, times, forces, slopes, ramped):
    slave = drive.Slave(BODY)
    try:
        fmu = slave.fmu
        fmu.setupExperiment(startTime=0.0, stopTime=times[-1])
        fmu.enterInitializationMode()
        for name, value in params.items():
            fmu.setReal(slave.refs([name]), [value])
        refs = slave.refs([f"F_{c}" for c in CORNERS])
        fmu.setReal(refs, list(forces[0]))
        fmu.exitInitializationMode()
        names = [v.name for v in slave.description.modelVariables if v.causality == "output"]
        rows = [fmu.getReal(slave.refs(names))]
        for k in range(len(times) - 1):
            fmu.setReal(refs, list(forces[k]))
            if ramped:
                fmu.setRealInputDerivatives(refs, [1] * 4, list(slopes[k]))
            fmu.doStep(times[k], times[k + 1] - times[k])
            rows.append(fmu.getReal(slave.refs(names)))
        rows = np.array(rows)
        return {name: rows[:, j] for j, name in enumerate(names)}
    finally:
        slave.close()


@pytest.mark.parametrize("ramped", [False, True], ids=["held", "ramped"])
@pytest.mark.parametrize("params", [{}, {"Ms": 1500.0, "Ixx": 600.0, "a": 1.1, "tw_r": 1.4, "y_seat": -0.3}],
                         ids=["defaults", "other"])
def test_body_matches_the_rigid_body_in_closed_form(params, ramped):
    p = dict(P, **params)
    h = 2e-3
    times = np.arange(501) * h
    rng = np.random.default_rng(11)
    forces = np.stack([300 * np.sin(2 * np.pi * rng.uniform(0.5, 4) * times + rng.uniform(0, 6))
                       for _ in CORNERS], axis=1)
    slopes = np.vstack([np.diff(forces, axis=0) / h, np.zeros((1, 4))]) if ramped else np.zeros_like(forces)
    result = run(params, times, forces, slopes, ramped)
    expected = closed_form(p, times, forces, slopes)
    # The comfort weighting and the running statistics: tests/test_ride_metrics.py.
    ride_metrics = {n for n in result if n.endswith("_wk") or n.startswith(("rms_", "max_"))}
    assert ride_metrics and set(result) - ride_metrics == set(expected)
    for name, want in expected.items():
        peak = np.max(np.abs(want))
        assert peak > 0, name
        assert np.max(np.abs(result[name] - want)) <= 1e-10 * peak, name


def test_body_validates():
    assert fmpy.validation.validate_fmu(BODY) == []
