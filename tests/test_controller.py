"""Issue 15, parts 2 and 4: Controller.fmu in closed loop with the plant, under a
master written here on fmpy's low-level API (the plant and the controller stepped side
by side, outputs passed at each communication point). Checked against:
- the linear plant with a damper to the sky, written again here and stepped exactly
  with scipy.linalg.expm: the ideal skyhook force converges to it as the controller's
  sample time shrinks, at first order (the one step of delay);
- the published switching conditions of the on/off laws, on a recorded run;
- the plant's own report of the coefficient in force (Bs_applied);
and that bad parameters and Model Exchange are refused by name."""

import shutil
import tempfile

import fmpy
import fmpy.validation
import numpy as np
import pytest
import scipy.linalg
from fmpy.fmi2 import FMU2Model

import drive
from conftest import FMU_DIR
from test_random_road import DEFAULT, quarter_car

PLANT = str(FMU_DIR / "QuarterCar.fmu")
CONTROLLER = str(FMU_DIR / "Controller.fmu")
MEASURED = ["vs", "vu", "acc_s", "susp_defl", "tire_defl"]
COMMANDS = ["Bs_cmd", "Fa"]
LAW = {"passive": 0, "skyhook": 1, "skyhook_continuous": 2, "groundhook": 3, "hybrid": 4, "add": 5,
       "skyhook_force": 6, "lqr": 7}


def bump_road(t):
    """A 4 cm cosine bump 0.1 s to 0.35 s, then rest."""
    inside = (t >= 0.1) & (t < 0.35)
    return np.where(inside, 0.02 * (1 - np.cos(2 * np.pi * (t - 0.1) / 0.25)), 0.0)


def closed_loop(h, stop, controller_params, plant_params, road=bump_road, record=()):
    """Plant and controller on one grid of step h: at each point the plant's measured
    outputs go to the controller and its commands to the plant, then both step. Returns
    the recorded plant and controller variables at the grid points."""
    plant, controller = drive.Slave(PLANT, "plant"), drive.Slave(CONTROLLER, "controller")
    try:
        drive.initialize(plant, plant_params, stop=stop)
        drive.initialize(controller, controller_params, stop=stop)
        times = np.arange(int(round(stop / h)) + 1) * h
        rows = []
        for k, t in enumerate(times):
            plant.fmu.setReal(plant.refs(["zr"]), [float(road(np.array(t)))])
            commands = controller.fmu.getReal(controller.refs(COMMANDS))
            plant.fmu.setReal(plant.refs(COMMANDS), commands)
            measured = plant.fmu.getReal(plant.refs(MEASURED))
            controller.fmu.setReal(controller.refs(MEASURED), measured)
            rows.append(plant.fmu.getReal(plant.refs(list(record))) + commands)
            if k + 1 < len(times):
                plant.fmu.doStep(t, h)
                controller.fmu.doStep(t, h)
        rows = np.array(rows)
        names = list(record) + ["cmd_" + c for c in COMMANDS]
        return times, {n: rows[:, i] for i, n in enumerate(names)}
    finally:
        plant.close()
        controller.close()


def sky_damper_reference(times, c_sky):
    """The quarter car with a damper c_sky from the body to the sky whose force acts
    through the suspension (the wheel takes the reaction, as from an actuator between
    the masses), the road held over each step, exact."""
    a, b, _ = quarter_car(DEFAULT)
    a = a.copy()
    a[1, 1] -= c_sky / DEFAULT["Ms"]
    a[3, 1] += c_sky / DEFAULT["Mu"]
    h = times[1] - times[0]
    m = np.zeros((5, 5))
    m[:4, :4], m[:4, 4] = a * h, b * h
    step = scipy.linalg.expm(m)
    x, states = np.zeros(4), []
    for t in times:
        states.append(x)
        x = (step @ np.append(x, bump_road(np.array(t))))[:4]
    return np.array(states)


def test_ideal_skyhook_converges_to_the_damper_to_the_sky():
    """Fa = -c_sky vs sampled at T = h: the error against the exact sky-damper plant
    halves with the step (first order: the command acts one step late)."""
    c_sky = 2500.0
    errors = []
    for h in (2e-3, 1e-3, 5e-4, 2.5e-4):
        times, got = closed_loop(h, 1.0, {"law": LAW["skyhook_force"], "sample_time": h, "c_sky": c_sky},
                                 {}, record=("zs", "vs"))
        want = sky_damper_reference(times, c_sky)
        errors.append(np.max(np.abs(got["zs"] - want[:, 0])) / np.max(np.abs(want[:, 0])))
        # And the force the plant got was -c_sky vs one step before.
        assert np.allclose(got["cmd_Fa"][1:], -c_sky * got["vs"][:-1], rtol=0, atol=1e-12)
    ratios = [errors[i] / errors[i + 1] for i in range(len(errors) - 1)]
    print("ideal skyhook, error of zs against the sky damper:", errors, "ratios", ratios)
    assert all(1.8 < r < 2.2 for r in ratios), ratios
    assert errors[-1] < 2e-3
    # Without the controller (passive car) the difference is large: the test can fail.
    times, passive = closed_loop(1e-3, 1.0, {"law": LAW["passive"]}, {}, record=("zs",))
    want = sky_damper_reference(times, c_sky)
    assert np.max(np.abs(passive["zs"] - want[:, 0])) / np.max(np.abs(want[:, 0])) > 0.05


@pytest.mark.parametrize("law,condition,strict", [
    ("skyhook", lambda m: m["vs"] * (m["vs"] - m["vu"]), False),
    ("groundhook", lambda m: -m["vu"] * (m["vs"] - m["vu"]), False),
    ("add", lambda m: m["acc_s"] * (m["vs"] - m["vu"]), True),
])
def test_on_off_laws_switch_when_their_condition_says(law, condition, strict):
    bounds = {"semi_active": True, "Bs_min": 300.0, "Bs_max": 4000.0}
    times, run = closed_loop(1e-3, 1.0, {"law": LAW[law], "c_min": 300.0, "c_max": 4000.0},
                             bounds, record=MEASURED + ["Bs_applied"])
    value = condition(run)[:-1]
    on = value > 0 if strict else value >= 0
    # The command read at point k + 1 is the law of what was measured at point k.
    expected = np.where(on, 4000.0, 300.0)
    assert np.array_equal(run["cmd_Bs_cmd"][1:], expected)
    # Both values occur, and the plant applied each command it was given.
    assert {300.0, 4000.0} <= set(run["cmd_Bs_cmd"][1:])
    assert np.array_equal(run["Bs_applied"], run["cmd_Bs_cmd"])


def test_continuous_skyhook_follows_the_clipped_ratio():
    bounds = {"semi_active": True, "Bs_min": 300.0, "Bs_max": 4000.0}
    times, run = closed_loop(1e-3, 1.0, {"law": LAW["skyhook_continuous"], "c_sky": 2500.0}, bounds,
                             record=MEASURED)
    vs, v_rel = run["vs"][:-1], (run["vs"] - run["vu"])[:-1]
    with np.errstate(divide="ignore", invalid="ignore"):
        expected = np.where(vs * v_rel > 0, np.clip(2500.0 * vs / v_rel, 300.0, 4000.0), 300.0)
    assert np.allclose(run["cmd_Bs_cmd"][1:], expected, rtol=1e-15, atol=0)
    assert np.sum((expected > 300.0) & (expected < 4000.0)) > 10


@pytest.mark.parametrize("alpha", [0.0, 0.2, 1.0])
def test_the_hybrid_law_weighs_sky_and_ground_by_alpha(alpha):
    """Its published form, G (alpha s_sky + (1 - alpha) s_gnd) / v_rel clipped, with
    s_sky = vs while vs v_rel >= 0 and s_gnd = -vu while -vu v_rel >= 0 (else 0), on a
    recorded run; alpha away from 0.5 tells the two terms apart."""
    bounds = {"semi_active": True, "Bs_min": 300.0, "Bs_max": 4000.0}
    gain = 2500.0
    times, run = closed_loop(1e-3, 1.0, {"law": LAW["hybrid"], "alpha": alpha, "G_hybrid": gain}, bounds,
                             record=MEASURED)
    vs, vu = run["vs"][:-1], run["vu"][:-1]
    v_rel = vs - vu
    sky = np.where(vs * v_rel >= 0, vs, 0.0)
    ground = np.where(-vu * v_rel >= 0, -vu, 0.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        expected = np.where(v_rel != 0, np.clip(gain * (alpha * sky + (1 - alpha) * ground) / v_rel, 300.0, 4000.0),
                            300.0)
    assert np.allclose(run["cmd_Bs_cmd"][1:], expected, rtol=1e-14, atol=0)
    assert np.sum((expected > 300.0) & (expected < 4000.0)) > 10


@pytest.mark.parametrize("sample_time, step", [(1e-3, 7e-4), (1e-3, 1.3e-3), (2e-3, 5e-4)])
def test_a_sample_is_taken_at_the_first_step_at_or_after_it_is_due(sample_time, step):
    """The controller alone, its measured vs a new value at every communication point
    (vs = the point's index): after each step its command is -c_sky vs of the last point
    at or after a due sample time j T. Steps that do not divide T (T = 1 ms, h = 0.7 ms)
    must still take every sample at the first point that reaches it (a long step may
    reach two at once)."""
    c_sky = 1000.0
    slave = drive.Slave(CONTROLLER, "controller")
    try:
        drive.initialize(slave, {"law": LAW["skyhook_force"], "c_sky": c_sky, "sample_time": sample_time})
        points = np.arange(60) * step
        commands = []
        for k, t in enumerate(points):
            slave.fmu.setReal(slave.refs(["vs", "vu"]), [float(k), 0.0])
            slave.fmu.doStep(t, step)
            commands.append(slave.fmu.getReal(slave.refs(["Fa"]))[0])
    finally:
        slave.close()
    sampled, due = [], 0.0
    for k, t in enumerate(points):
        if t >= due - 1e-9 * sample_time:
            while due <= t + 1e-9 * sample_time:
                due += sample_time
            sampled.append(k)
        else:
            sampled.append(sampled[-1])
    assert commands == [-c_sky * k for k in sampled]
    assert len(set(sampled)) >= 15


def test_skyhook_beats_the_passive_car_on_the_bump():
    """The semi-active skyhook settles the body faster than the passive damper: the
    body's RMS velocity after the bump, from the plant's own running statistic of ride
    comfort, is lower (Karnopp's result, qualitatively)."""
    bounds = {"semi_active": True, "Bs_min": 300.0, "Bs_max": 4000.0}
    _, passive = closed_loop(1e-3, 2.0, {"law": LAW["passive"]}, bounds, record=("rms_acc_s_wk", "vs"))
    _, sky = closed_loop(1e-3, 2.0, {"law": LAW["skyhook"]}, bounds, record=("rms_acc_s_wk", "vs"))
    tail = slice(500, None)
    assert np.sqrt(np.mean(sky["vs"][tail] ** 2)) < 0.7 * np.sqrt(np.mean(passive["vs"][tail] ** 2))


@pytest.mark.parametrize("params,variable,text", [
    ({"law": 9}, "law", "not one of the laws 0..7"),
    ({"sample_time": -1e-3}, "sample_time", "must be finite and > 0 s"),
    ({"sample_time": 0.0}, "sample_time", "must be finite and > 0 s"),
    ({"c_min": 5000.0}, "c_max", "must be finite and >= c_min = 5000"),
    ({"c_min": -1.0}, "c_min", ">= 0"),
    ({"alpha": 1.5}, "alpha", "must be in [0, 1]"),
])
def test_bad_parameters_are_refused_by_name(params, variable, text):
    message = drive.refusal(CONTROLLER, params)
    assert f": {variable}: " in message and text in message, message


def test_model_exchange_is_refused_with_a_reason():
    description = fmpy.read_model_description(CONTROLLER)
    assert description.modelExchange is None and description.coSimulation is not None
    unzipdir = tempfile.mkdtemp(prefix="fmu-")
    try:
        fmpy.extract(CONTROLLER, unzipdir)
        fmu = FMU2Model(guid=description.guid, unzipDirectory=unzipdir,
                        modelIdentifier="Controller", instanceName="me")
        messages = []
        callbacks = drive.logging_callbacks(messages)
        try:
            with pytest.raises(Exception):
                fmu.instantiate(callbacks=callbacks)
            assert any("offers Co-Simulation only" in m for _, _, m in messages), messages
        finally:
            drive.forget_callbacks(callbacks)
            fmu.freeLibrary()
    finally:
        shutil.rmtree(unzipdir, ignore_errors=True)


@pytest.mark.parametrize("path", [CONTROLLER, str(FMU_DIR / "fmi3" / "Controller.fmu")], ids=["fmi2", "fmi3"])
def test_fmpy_validates_and_simulates_it(path):
    assert fmpy.validation.validate_fmu(path) == []
    inputs = np.array([(0.0, 0.3, -0.1), (1.0, 0.3, -0.1)],
                      dtype=[("time", float), ("vs", float), ("vu", float)])
    result = fmpy.simulate_fmu(path, stop_time=0.01, output_interval=1e-3, input=inputs,
                               start_values={"law": 1}, output=["Bs_cmd", "Fa"])
    # vs v_rel = 0.3 * 0.4 >= 0: the on/off skyhook's c_max from the first sample on.
    assert result["Bs_cmd"][0] == 1500.0 and np.all(result["Bs_cmd"][1:] == 4000.0)
    assert np.all(result["Fa"] == 0.0)
