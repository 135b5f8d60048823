"""Issue 12, part 2: fmi2GetDirectionalDerivative. The Jacobians of the outputs and
state derivatives with respect to the inputs and states, in Co-Simulation and Model
Exchange, against central differences of the FMU itself and against the matrices of
`suspension analyze`; the ModelStructure dependencies cover every nonzero entry; bad
requests are refused by name."""

import ctypes
import json
import subprocess

import numpy as np
import pytest
import fmpy
from fmpy.fmi2 import FMU2Model

import drive
import manifest
from conftest import FMU_DIR, ROOT, SUSPENSION

LINEAR = manifest.models(linear=True, model_exchange=True)


def names(description, causality):
    return [v.name for v in description.modelVariables if v.causality == causality]


def state_names(description):
    return [d.variable.derivative.name for d in description.derivatives]


def derivative_names(description):
    return [d.variable.name for d in description.derivatives]


def params_of(model):
    return {k: v for k, v in manifest.checks(model, "derivatives").items() if k != "Bt_fl"}


def jacobian(fmu, slave, unknowns, knowns):
    """Column j: the directional derivative for the unit seed of known j."""
    columns = []
    for j in range(len(knowns)):
        seed = [0.0] * len(knowns)
        seed[j] = 1.0
        columns.append(fmu.getDirectionalDerivative(slave.refs(unknowns), slave.refs(knowns), seed))
    return np.array(columns).T


def co_simulation(model):
    slave = drive.Slave(str(FMU_DIR / f"{model}.fmu"))
    drive.initialize(slave, params_of(model))
    return slave


def model_exchange(model):
    slave = drive.Slave(str(FMU_DIR / f"{model}.fmu"))
    slave.fmu.freeInstance()
    fmu = FMU2Model(guid=slave.description.guid, unzipDirectory=slave.unzipdir, modelIdentifier=model,
                    instanceName="me")
    fmu.instantiate(callbacks=slave.callbacks)
    slave.fmu = fmu
    drive.initialize(slave, params_of(model))
    fmu.enterContinuousTimeMode()
    return slave


@pytest.mark.parametrize("model", LINEAR)
def test_output_jacobian_equals_central_differences_in_co_simulation(model):
    slave = co_simulation(model)
    try:
        fmu, d = slave.fmu, slave.description
        inputs, outputs = names(d, "input"), names(d, "output")
        rng = np.random.default_rng(1)
        u0 = rng.normal(scale=0.01, size=len(inputs)) * [300.0 if n.startswith("F") else 1.0 for n in inputs]
        fmu.setReal(slave.refs(inputs), list(u0))
        fmu.doStep(0.0, 0.05)
        got = jacobian(fmu, slave, outputs, inputs)
        want = np.zeros_like(got)
        for j in range(len(inputs)):
            h = 1e-3 * max(abs(u0[j]), 1e-3)
            values = {}
            for sign in (1, -1):
                u = u0.copy()
                u[j] += sign * h
                fmu.setReal(slave.refs(inputs), list(u))
                values[sign] = np.array(fmu.getReal(slave.refs(outputs)))
            want[:, j] = (values[1] - values[-1]) / (2 * h)
            fmu.setReal(slave.refs(inputs), list(u0))
        scale = np.maximum(np.max(np.abs(want), axis=1, keepdims=True), 1e-12)
        assert np.all(np.abs(got - want) <= 1e-6 * scale + 1e-9), np.max(np.abs(got - want) / scale)
        # A model whose structure lists no output depending on an input (the Rig: its
        # valve acts only through the cylinder's pressure) has a zero Jacobian.
        feedthrough = any(dep.causality == "input" for u in d.outputs for dep in u.dependencies or [])
        assert np.any(got != 0) == feedthrough
    finally:
        slave.close()


def analysis(model):
    params = [a for k, v in params_of(model).items() for a in ("--param", f"{k}={v}")]
    run = subprocess.run([str(SUSPENSION), "analyze", "--model", model, *params, "--json"],
                         capture_output=True, text=True, check=True)
    return json.loads(run.stdout)


@pytest.mark.parametrize("model", LINEAR)
def test_model_exchange_jacobians_are_the_analysis_matrices(model):
    slave = model_exchange(model)
    try:
        fmu, d = slave.fmu, slave.description
        states, derivatives = state_names(d), derivative_names(d)
        inputs, outputs = names(d, "input"), names(d, "output")
        report = analysis(model)
        # The analysis covers the plant's linear outputs; the quarter car's contact flag
        # and total tire force (tire_force plus the static load) are outside it, and so
        # are the comfort weighting (its states come last) and the running statistics:
        # tests/test_ride_metrics.py checks those. The damper commands are no linear
        # inputs (they scale the damper; while it is passive their columns are zero, which
        # the last check below sees) and Bs_applied* only reports them.
        commands = [n for n in inputs if n.startswith("Bs_cmd")]
        inputs = [n for n in inputs if n not in commands]
        assert report["inputs"] == inputs
        outside = {n for n in outputs if n.endswith("_wk") or n.startswith(("rms_", "max_", "Bs_applied"))}
        assert set(outputs) - set(report["outputs"]) - outside <= {"contact", "tire_force_total"}
        outputs = report["outputs"]
        states, derivatives = states[:len(report["states"])], derivatives[:len(report["states"])]
        A, B, C, D = (np.array(report[k]) for k in ("A", "B", "C", "D"))
        for got, want in ((jacobian(fmu, slave, derivatives, states), A),
                          (jacobian(fmu, slave, derivatives, inputs), B),
                          (jacobian(fmu, slave, outputs, states), C),
                          (jacobian(fmu, slave, outputs, inputs), D)):
            assert got.shape == want.shape
            assert np.allclose(got, want, rtol=1e-12, atol=1e-12 * np.max(np.abs(want)))
        # A seed over several knowns is the matching combination of columns.
        seed = np.linspace(-1.0, 1.0, len(states) + len(inputs))
        combined = fmu.getDirectionalDerivative(slave.refs(derivatives), slave.refs(states + inputs), list(seed))
        assert np.allclose(combined, np.hstack([A, B]) @ seed, rtol=1e-12, atol=1e-9)
        if commands:
            assert np.all(jacobian(fmu, slave, derivatives + outputs, commands) == 0)
    finally:
        slave.close()


@pytest.mark.parametrize("model", LINEAR)
def test_model_structure_lists_every_nonzero_entry(model):
    description = fmpy.read_model_description(str(FMU_DIR / f"{model}.fmu"))
    listed = {u.variable.name: {k.name for k in u.dependencies}
              for u in description.outputs + description.derivatives}
    slave = model_exchange(model)
    try:
        d = slave.description
        knowns = state_names(d) + names(d, "input")
        unknowns = names(d, "output") + derivative_names(d)
        J = jacobian(slave.fmu, slave, unknowns, knowns)
        for i, unknown in enumerate(unknowns):
            nonzero = {knowns[j] for j in np.flatnonzero(J[i])}
            assert nonzero <= listed[unknown], (unknown, nonzero - listed[unknown])
    finally:
        slave.close()


@pytest.mark.parametrize("unknown,known,seed,message", [
    ("zr", "zr", 1.0, 'unknown "zr" (value reference 10) is neither an output nor a state derivative'),
    ("zs", "zs", 1.0, 'known "zs" (value reference 12) is neither an input nor a continuous state'),
    ("zs", "Ms", 1.0, 'known "Ms"'),
    ("zs", "zr", float("nan"), 'the seed of "zr" = NaN is not finite'),
])
def test_bad_requests_are_refused_by_name(unknown, known, seed, message):
    slave = co_simulation("QuarterCar")
    try:
        with pytest.raises(Exception):
            slave.fmu.getDirectionalDerivative(slave.refs([unknown]), slave.refs([known]), [seed])
        assert message in [m for st, _, m in slave.messages if st == 3][-1]
    finally:
        slave.close()
