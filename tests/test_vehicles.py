"""HalfCar and FullCar against the independent numpy model (tests/vehicle_reference.py),
special cases that reduce them to models we already trust, symmetry, statics, and the
importers."""

import numpy as np
import pytest
import fmpy
import fmpy.validation

import drive
import manifest
from conftest import FMU_DIR
from vehicle_reference import Vehicle

PARAMETER_SETS = {
    "HalfCar": {
        "defaults": {},
        "soft-asymmetric": {"Ms": 900.0, "Iyy": 1300.0, "a": 1.05, "b": 1.55, "Ks_f": 25000.0,
                            "Bs_r": 1900.0, "Bt_f": 300.0, "Bt_r": 150.0, "x_seat": -0.2},
        "truck": {"Ms": 6000.0, "Iyy": 22000.0, "a": 1.8, "b": 2.6, "Mu_f": 400.0, "Mu_r": 700.0,
                  "Ks_f": 300000.0, "Ks_r": 500000.0, "Bs_f": 20000.0, "Bs_r": 30000.0,
                  "Kt_f": 1.6e6, "Kt_r": 3.2e6, "Bt_r": 2000.0},
    },
    "FullCar": {
        "defaults": {},
        "tire-damping": {"Bt_f": 250.0, "Bt_r": 180.0, "Karb_r": 0.0, "tw_r": 1.45, "y_seat": -0.4},
        "sporty": {"Ms": 1450.0, "Ixx": 520.0, "Iyy": 2300.0, "a": 1.1, "b": 1.6, "Ks_f": 30000.0,
                   "Ks_r": 26000.0, "Bs_f": 2600.0, "Bs_r": 2100.0, "Karb_f": 30000.0,
                   "Karb_r": 12000.0, "Mu_f": 42.0, "Mu_r": 38.0, "Kt_f": 210000.0},
    },
}
CASES = [(model, name) for model, sets in PARAMETER_SETS.items() for name in sets]


def fmu_path(model):
    return str(FMU_DIR / f"{model}.fmu")


def random_inputs(vehicle, times, seed):
    """A different random road on each wheel (held per step, with bumps) and forces."""
    rng = np.random.default_rng(seed)
    k = len(times)
    zr = np.zeros((k, vehicle.nc))
    fa = np.zeros((k, vehicle.nc))
    for i in range(vehicle.nc):
        phase, freq = rng.uniform(0, 2 * np.pi, 3), rng.uniform(0.5, 15.0, 3)
        zr[:, i] = sum(0.01 * np.sin(2 * np.pi * f * times + p) for f, p in zip(freq, phase))
        zr[:, i] += np.where(times > rng.uniform(0.1, 0.6), 0.02, 0.0)
        fa[:, i] = 300.0 * np.sin(2 * np.pi * rng.uniform(0.5, 5.0) * times + rng.uniform(0, 6))
    return zr, fa


def run_fmu(model, params, times, zr, fa, outputs):
    slave = drive.Slave(fmu_path(model))
    try:
        fmu = slave.fmu
        fmu.setupExperiment(startTime=0.0, stopTime=times[-1])
        fmu.enterInitializationMode()
        drive.set_parameters(slave, params)
        # The damper commands act only with semi_active on (tests/test_semi_active.py).
        vehicle_inputs = [v.name for v in slave.description.modelVariables
                          if v.causality == "input" and not v.name.startswith("Bs_cmd")]
        in_refs = slave.refs(vehicle_inputs)
        fmu.setReal(in_refs, list(zr[0]) + list(fa[0]))
        fmu.exitInitializationMode()
        out_refs = slave.refs(outputs)
        rows = [fmu.getReal(out_refs)]
        for k in range(len(times) - 1):
            fmu.setReal(in_refs, list(zr[k]) + list(fa[k]))
            fmu.doStep(times[k], times[k + 1] - times[k])
            rows.append(fmu.getReal(out_refs))
        calculated = [v.name for v in slave.description.modelVariables
                      if v.causality == "calculatedParameter"]
        modal = dict(zip(calculated, fmu.getReal(slave.refs(calculated))))
        fmu.terminate()
        rows = np.array(rows)
        return {name: rows[:, j] for j, name in enumerate(outputs)}, modal, vehicle_inputs
    finally:
        slave.close()


@pytest.mark.slow
@pytest.mark.parametrize("h", [1e-3, 1e-2])
@pytest.mark.parametrize("model,parameter_set", CASES)
def test_time_response_matches_the_numpy_model(model, parameter_set, h):
    params = PARAMETER_SETS[model][parameter_set]
    vehicle = Vehicle(model, params)
    times = np.arange(int(round(2.0 / h)) + 1) * h
    zr, fa = random_inputs(vehicle, times, seed=hash((model, parameter_set)) % 1000)
    expected = vehicle.simulate(times, zr, fa)
    result, _, inputs = run_fmu(model, params, times, zr, fa, list(expected))
    assert inputs == vehicle.inputs
    worst = 0.0
    for name, want in expected.items():
        peak = np.max(np.abs(want))
        assert peak > 0, name
        error = np.max(np.abs(result[name] - want)) / peak
        worst = max(worst, error)
        assert error <= 1e-10, (name, error)
    print(f"{model} {parameter_set} h={h:g}: worst {worst:.1e} of the peak over {len(expected)} outputs")


@pytest.mark.parametrize("model,parameter_set", CASES)
def test_modal_figures_match_numpy_eigenvalues(model, parameter_set):
    vehicle = Vehicle(model, PARAMETER_SETS[model][parameter_set])
    lam = np.linalg.eigvals(vehicle.A)
    pairs = sorted(np.sqrt(np.real(l * np.conj(l))) / (2 * np.pi) for l in lam if l.imag > 0)
    _, modal, _ = run_fmu(model, PARAMETER_SETS[model][parameter_set], np.array([0.0, 1e-3]),
                          np.zeros((2, vehicle.nc)), np.zeros((2, vehicle.nc)), ["zs"])
    freqs = sorted(v for k, v in modal.items() if k.endswith("_freq_hz"))
    assert len(pairs) == vehicle.n  # every mode oscillates for these sets
    assert np.allclose(freqs, pairs, rtol=1e-9)
    for k, v in modal.items():
        if k.endswith("_damping_ratio"):
            assert 0.0 < v < 1.0, k
    # Names follow what moves: heave is the lowest body mode unless pitch is lower;
    # the wheel modes are the fast ones.
    body = [modal[f"{m}_freq_hz"] for m in ("heave", "pitch", "roll") if f"{m}_freq_hz" in modal]
    wheels = [v for k, v in modal.items() if k.endswith("_freq_hz") and ("wheel" in k or "axle" in k)]
    assert max(body) < min(wheels)


def quarter_car_run(params, times, zr):
    result = drive.run(str(FMU_DIR / "QuarterCar.fmu"), params, times, zr,
                       outputs=("zs", "zu", "acc_s", "tire_force"))
    return result


def test_half_car_with_dynamic_index_one_is_two_quarter_cars():
    """Iyy = Ms a b decouples front and rear: the body at the front axle moves like a
    QuarterCar of sprung mass Ms b / (a + b) on the front corner, and likewise rear."""
    Ms, a, b = 1100.0, 1.15, 1.45
    params = {"Ms": Ms, "a": a, "b": b, "Iyy": Ms * a * b, "Bt_f": 200.0}
    h = 1e-3
    times = np.arange(2001) * h
    rng = np.random.default_rng(3)
    zr = np.stack([np.where(times > 0.3, 0.03, 0.0) + 0.005 * np.sin(9 * times),
                   0.01 * np.sin(4 * times + rng.uniform())], axis=1)
    outputs = ["zs", "pitch", "zu_f", "zu_r", "tire_force_f", "tire_force_r"]
    half, _, _ = run_fmu("HalfCar", params, times, zr, np.zeros_like(zr), outputs)
    p = Vehicle("HalfCar", params).p
    for axle, x, col, other in (("f", a, 0, b), ("r", -b, 1, a)):
        quarter = {"Ms": Ms * other / (a + b), "Mu": p[f"Mu_{axle}"], "Ks": p[f"Ks_{axle}"],
                   "Bs": p[f"Bs_{axle}"], "Kt": p[f"Kt_{axle}"], "Bt": p[f"Bt_{axle}"]}
        q = quarter_car_run(quarter, times, zr[:, col])
        body = half["zs"] - x * half["pitch"]
        for got, want in ((body, q["zs"]), (half[f"zu_{axle}"], q["zu"]),
                          (half[f"tire_force_{axle}"], q["tire_force"])):
            assert np.max(np.abs(got - want)) <= 1e-10 * np.max(np.abs(want))


def test_full_car_with_equal_sides_is_the_half_car_and_does_not_roll():
    """Left and right roads equal: no roll, no axle roll, and heave, pitch and wheels as
    the HalfCar whose axles carry both wheels (masses, springs, dampers, tires doubled)."""
    full_params = PARAMETER_SETS["FullCar"]["tire-damping"]
    full = Vehicle("FullCar", full_params).p
    half_params = {"Ms": full["Ms"], "Iyy": full["Iyy"], "a": full["a"], "b": full["b"],
                   "x_seat": full["x_seat"]}
    for axle in "fr":
        for name in ("Mu", "Ks", "Bs", "Kt", "Bt"):
            half_params[f"{name}_{axle}"] = 2 * full[f"{name}_{axle}"]
    h = 2e-3
    times = np.arange(1001) * h
    front = np.where(times > 0.2, 0.04, 0.0) + 0.01 * np.sin(11 * times)
    rear = np.where(times > 0.2 + 2.6 / 15, 0.04, 0.0) + 0.01 * np.sin(11 * times - 1.0)
    force = 200.0 * np.cos(3 * times)
    zr_full = np.stack([front, front, rear, rear], axis=1)
    fa_full = np.stack([force, force, -force, -force], axis=1)
    outputs = ["zs", "pitch", "roll", "roll_rate", "zu_fl", "zu_fr", "zu_rl", "zu_rr", "tire_force_fl"]
    f, _, _ = run_fmu("FullCar", full_params, times, zr_full, fa_full, outputs)
    half, _, _ = run_fmu("HalfCar", half_params, times, zr_full[:, [0, 2]],
                         2 * fa_full[:, [0, 2]], ["zs", "pitch", "zu_f", "zu_r", "tire_force_f"])
    # Roll stays at round-off (the left and right sums round differently).
    assert np.max(np.abs(f["roll"])) <= 1e-11 * np.max(np.abs(f["pitch"]))
    for left, right in (("zu_fl", "zu_fr"), ("zu_rl", "zu_rr")):
        assert np.max(np.abs(f[left] - f[right])) <= 1e-11 * np.max(np.abs(f[left]))
    for got, want in ((f["zs"], half["zs"]), (f["pitch"], half["pitch"]), (f["zu_fl"], half["zu_f"]),
                      (f["zu_rl"], half["zu_r"]), (2 * f["tire_force_fl"], half["tire_force_f"])):
        assert np.max(np.abs(got - want)) <= 1e-10 * np.max(np.abs(want))


@pytest.mark.parametrize("model", ["HalfCar", "FullCar"])
def test_a_raised_front_road_tilts_the_body_statically(model):
    """A 3 cm step under the front wheels: at rest again the springs are unloaded, so
    the body at the front axle is 3 cm up and at the rear 0: pitch = -0.03 / (a + b)
    (nose up), heave 0.03 b / (a + b), the front wheels 3 cm up, every force zero."""
    vehicle = Vehicle(model, {})
    a, b = vehicle.p["a"], vehicle.p["b"]
    times = np.concatenate([[0.0], np.cumsum(np.full(200, 0.1))])  # 20 s
    front = [i for i, c in enumerate(vehicle.corners) if c[1] == "f"]
    zr = np.zeros((len(times), vehicle.nc))
    zr[:, front] = 0.03
    names = ["zs", "pitch"] + [f"susp_force_{c[0]}" for c in vehicle.corners] \
        + [f"zu_{c[0]}" for c in vehicle.corners]
    result, _, _ = run_fmu(model, {}, times, zr, np.zeros_like(zr), names)
    final = {name: values[-1] for name, values in result.items()}
    assert final["pitch"] == pytest.approx(-0.03 / (a + b), rel=1e-9)
    assert final["zs"] == pytest.approx(0.03 * b / (a + b), rel=1e-9)
    for i, (c, axle, _, _) in enumerate(vehicle.corners):
        assert abs(final[f"susp_force_{c}"]) < 1e-8
        assert final[f"zu_{c}"] == pytest.approx(0.03 if axle == "f" else 0.0, abs=1e-12)


@pytest.mark.parametrize("model", ["HalfCar", "FullCar"])
def test_fmpy_validate_and_simulate(model):
    assert fmpy.validation.validate_fmu(fmu_path(model)) == []
    result = fmpy.simulate_fmu(fmu_path(model), stop_time=0.5, output_interval=1e-3)
    assert len(result) == 501 and np.all(result["zs"] == 0.0)


@pytest.mark.parametrize("model,name,value", [
    ("HalfCar", "Iyy", 0.0), ("HalfCar", "a", -1.0), ("HalfCar", "Ks_r", 0.0), ("HalfCar", "Bt_f", -1.0),
    ("FullCar", "Ixx", -5.0), ("FullCar", "tw_f", 0.0), ("FullCar", "Karb_r", -1.0),
    ("FullCar", "Mu_r", 0.0), ("FullCar", "Kt_f", float("inf")),
])
def test_non_physical_parameters_are_refused_by_name(model, name, value):
    slave = drive.Slave(fmu_path(model))
    try:
        slave.fmu.setupExperiment(startTime=0.0)
        slave.fmu.enterInitializationMode()
        if value == float("inf"):
            with pytest.raises(fmpy.fmi1.FMICallException):
                slave.fmu.setReal(slave.refs([name]), [value])
            assert f'"{name}"' in [m for st, _, m in slave.messages if st == 3][-1]
            return
        slave.fmu.setReal(slave.refs([name]), [value])
        with pytest.raises(fmpy.fmi1.FMICallException):
            slave.fmu.exitInitializationMode()
        message = [m for st, _, m in slave.messages if st == 3][-1]
        assert message.startswith(f"fmi2ExitInitializationMode: {name}:") and "not physical" in message
    finally:
        slave.close()


@pytest.mark.parametrize("model", manifest.models(switch="start_in_equilibrium"))
def test_start_in_equilibrium_starts_at_rest_on_the_road(model):
    """start_in_equilibrium: the state solves A x + B u = 0 for the inputs set in
    initialization mode, so nothing moves when they are held; for the quarter car in
    closed form: zu = zr and zs = zr + Fa/Ks."""
    slave = drive.Slave(str(FMU_DIR / f"{model}.fmu"))
    try:
        fmu = slave.fmu
        variables = slave.description.modelVariables
        inputs = [v.name for v in variables if v.causality == "input"]
        # The running statistics (rms_*, max_*) are of the run, not of the state: 0 before
        # the first step, then the magnitude of a held output (tests/test_ride_metrics.py).
        statistics = {s["name"] for s in manifest.MODELS[model]["statistics"]}
        outputs = [v.name for v in variables if v.causality == "output"
                   and v.name not in statistics and not v.name.startswith("Bs_applied")]
        values = [0.02 + 0.01 * i if n.startswith("zr") else 150.0 * (i + 1) for i, n in enumerate(inputs)]
        fmu.setupExperiment(startTime=0.0, stopTime=2.0)
        fmu.enterInitializationMode()
        fmu.setBoolean(slave.refs([manifest.MODELS[model]["switches"]["start_in_equilibrium"]]), [True])
        fmu.setReal(slave.refs(inputs), values)
        fmu.exitInitializationMode()
        start = dict(zip(outputs, fmu.getReal(slave.refs(outputs))))
        for k in range(20):
            fmu.doStep(0.1 * k, 0.1)
        end = dict(zip(outputs, fmu.getReal(slave.refs(outputs))))
        scale = max(abs(v) for v in start.values())
        for name in outputs:
            assert abs(end[name] - start[name]) <= 1e-9 * scale, name
            if name.startswith(("acc", "pitch_acc", "roll_acc")) or name.endswith("_rate") or name.startswith("v"):
                assert abs(start[name]) <= 1e-9 * scale, name
        if model == "QuarterCar":
            zr, fa = values[:2]
            assert start["zu"] == pytest.approx(zr, rel=1e-12)
            assert start["zs"] == pytest.approx(zr + fa / 16000.0, rel=1e-12)
            assert start["tire_force"] == pytest.approx(0.0, abs=1e-9)
    finally:
        slave.close()
