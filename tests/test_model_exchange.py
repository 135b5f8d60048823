"""Issue 12, part 1: Model Exchange in the same FMUs. The derivatives against the
quarter car's equations of motion written again in tests/reference.py; fmpy's Model
Exchange simulation (CVode, and its forward Euler at first order) against the exact
Co-Simulation result; a time-driven road with no states; states and derivatives
declared in the model description as FMI 2.0 requires."""

import ctypes

import numpy as np
import pytest
import fmpy
import fmpy.validation

import drive
import manifest
import reference
from conftest import FMU_DIR

MODELS = manifest.models(model_exchange=True)
# The mechanical states, then (for the models with a seat or a body) the 8 states of
# the comfort weighting Wk, as the manifest lists them.
STATES = {model: len(manifest.states(model)) for model in MODELS}


@pytest.mark.parametrize("model", MODELS)
def test_every_fmu_offers_model_exchange_with_its_states(model):
    path = str(FMU_DIR / f"{model}.fmu")
    assert fmpy.validation.validate_fmu(path) == []
    description = fmpy.read_model_description(path)
    assert description.modelExchange.modelIdentifier == model
    derivatives = description.derivatives
    assert len(derivatives) == STATES[model]
    for unknown in derivatives:
        state = unknown.variable.derivative
        assert unknown.variable.name == f"der({state.name})" and state.causality == "local"


def me_slave(params):
    """A QuarterCar Model Exchange instance in continuous-time mode at t = 0."""
    slave = drive.Slave(str(FMU_DIR / "QuarterCar.fmu"))
    slave.fmu.freeInstance()
    from fmpy.fmi2 import FMU2Model

    model = FMU2Model(guid=slave.description.guid, unzipDirectory=slave.unzipdir,
                      modelIdentifier="QuarterCar", instanceName="me")
    model.instantiate(callbacks=slave.callbacks)
    model.setupExperiment(startTime=0.0)
    model.enterInitializationMode()
    for name, value in params.items():
        model.setReal(slave.refs([name]), [value])
    model.exitInitializationMode()
    model.newDiscreteStates()
    model.enterContinuousTimeMode()
    slave.fmu = model
    return slave


def test_derivatives_are_the_equations_of_motion():
    p = dict(reference.DEFAULTS, Bt=120.0, Bs=1700.0)
    slave = me_slave({k: p[k] for k in ("Bt", "Bs")})
    try:
        rng = np.random.default_rng(4)
        A, B = reference.matrices(p)
        beta = p["Bt"] / p["Mu"]
        n = STATES["QuarterCar"]
        for _ in range(20):
            # x_zs, x_vs, x_zu, x_vu, then the weighting's states (checked in
            # tests/test_ride_metrics.py).
            x = np.concatenate([rng.normal(scale=[0.01, 0.1, 0.01, 0.3]), rng.normal(scale=1e-3, size=n - 4)])
            zr, fa = rng.normal(scale=0.02), rng.normal(scale=300.0)
            slave.fmu.setReal(slave.refs(["zr", "Fa"]), [zr, fa])
            slave.fmu.setContinuousStates((ctypes.c_double * n)(*x), n)
            dx = (ctypes.c_double * n)()
            slave.fmu.getDerivatives(dx, n)
            got = np.array(dx)[:4]
            physical = np.array([x[0], x[2], x[1], x[3] + beta * zr])  # zs, zu, vs, vu
            rates = A @ physical + B @ np.array([zr, fa, 0.0])  # zr' = 0: no input rates in ME
            want = np.array([rates[0], rates[2], rates[1], rates[3]])
            assert np.allclose(got, want, rtol=1e-13, atol=1e-12), (got, want)
            back = (ctypes.c_double * n)()
            slave.fmu.getContinuousStates(back, n)
            assert np.array_equal(np.array(back), x)
            outputs = reference.outputs(p, physical, zr, fa)
            for name in ("zs", "vu", "acc_s", "tire_force"):
                value = slave.fmu.getReal(slave.refs([name]))[0]
                assert value == pytest.approx(outputs[name], rel=1e-12, abs=1e-12), name
    finally:
        slave.close()


FREE = {"zs0": 0.02, "vu0": -0.3, "Bt": 100.0}


def exact(stop=2.0, interval=1e-3):
    return fmpy.simulate_fmu(str(FMU_DIR / "QuarterCar.fmu"), stop_time=stop, output_interval=interval,
                             start_values=FREE, output=["zs", "zu", "vu", "acc_s"])


def model_exchange(solver, stop=2.0, interval=1e-3):
    """fmpy's Euler steps from one output point to the next: its step is the interval."""
    return fmpy.simulate_fmu(str(FMU_DIR / "QuarterCar.fmu"), fmi_type="ModelExchange", solver=solver,
                             stop_time=stop, output_interval=interval, step_size=interval,
                             relative_tolerance=1e-10, start_values=FREE, output=["zs", "zu", "vu", "acc_s"])


def worst(a, b, every=1):
    return max(np.max(np.abs(a[n] - b[n][::every])) / np.max(np.abs(b[n])) for n in ("zs", "zu", "vu", "acc_s"))


def test_cvode_matches_the_exact_solution():
    error = worst(model_exchange("CVode"), exact())
    print(f"QuarterCar ME with CVode (rtol 1e-10) against the exact CS run: {error:.2e}")
    assert error < 1e-6


def test_forward_euler_converges_at_first_order():
    reference_run = exact(stop=0.2, interval=1e-5)
    coarse = worst(model_exchange("Euler", 0.2, 2e-5), reference_run, every=2)
    fine = worst(model_exchange("Euler", 0.2, 1e-5), reference_run)
    print(f"QuarterCar ME with Euler: {coarse:.3e} at 2e-5 s, {fine:.3e} at 1e-5 s")
    assert 1.8 < coarse / fine < 2.2 and fine < 0.05


def test_full_car_step_response_under_cvode():
    params = {"Fa_fl": 800.0, "Bt_r": 60.0}
    outputs = ["zs", "pitch", "roll", "zu_fl", "vu_rr", "acc_seat"]
    path = str(FMU_DIR / "FullCar.fmu")
    cs = fmpy.simulate_fmu(path, stop_time=1.5, output_interval=1e-3, start_values=params, output=outputs)
    me = fmpy.simulate_fmu(path, fmi_type="ModelExchange", solver="CVode", relative_tolerance=1e-10,
                           stop_time=1.5, output_interval=1e-3, start_values=params, output=outputs)
    for name in outputs:
        peak = np.max(np.abs(cs[name]))
        assert peak > 0 and np.max(np.abs(me[name] - cs[name])) < 1e-6 * peak, name


def test_a_road_without_states_runs_in_model_exchange():
    params = {"profile": 3, "sine_frequency": 2.0}
    path = str(FMU_DIR / "Road.fmu")
    cs = fmpy.simulate_fmu(path, stop_time=1.0, output_interval=1e-2, start_values=params, output=["zr", "zr_dot"])
    me = fmpy.simulate_fmu(path, fmi_type="ModelExchange", stop_time=1.0, output_interval=1e-2,
                           start_values=params, output=["zr", "zr_dot"])
    assert np.allclose(me["zr"], cs["zr"], rtol=0, atol=1e-15) and np.max(me["zr"]) > 0.019
