"""Issue 13: the quarter car's nonlinear effects, each switched by a parameter, against
an independent reference (tests/nonlinear_reference.py: scipy's solve_ivp at rtol 1e-12
with event functions), driven step by step through fmpy with the road held over each
step; the special cases that reduce to closed forms; the FMU state of a flying wheel;
the refusals."""

import numpy as np
import pytest

import drive
import nonlinear_reference as ref
from conftest import QUARTER_CAR_FMU

FMU = str(QUARTER_CAR_FMU)
STATES = ["zs", "vs", "zu", "vu"]


def bump(grid, height=0.05, start=0.1, length=0.1):
    """A half-cosine bump of `height`, sampled on the grid (held over each step)."""
    t = grid
    return np.where((t >= start) & (t < start + length),
                    0.5 * height * (1 - np.cos(2 * np.pi * (t - start) / length)), 0.0)


def run_fmu(params, grid, zr, outputs=tuple(STATES) + ("contact", "tire_force_total", "susp_force")):
    """Step on the grid with zr held over each step; the outputs at the grid points."""
    return drive.run_held(FMU, params, grid, {"zr": zr}, list(outputs))


def compare(params, plant, grid, zr, tolerance=1e-8):
    ours = run_fmu(params, grid, zr)
    states, switches = ref.simulate(plant, grid, zr)
    for i, name in enumerate(STATES):
        peak = np.max(np.abs(states[:, i]))
        assert peak > 1e-4, name
        error = np.max(np.abs(ours[name] - states[:, i]))
        assert error <= tolerance * peak, (name, error / peak)
    return ours, switches


def test_a_bump_lifts_the_wheel_off_and_it_lands_like_the_reference():
    # The case: a 5 cm bump, Ms = 300; linear, the tire would pull 2000 N.
    grid = np.arange(0, 1001) * 1e-3
    zr = bump(grid)
    params = {"Ms": 300.0, "tire_lift_off": True}
    ours, switches = compare(params, ref.Quarter(Ms=300.0, lift_off=True), grid, zr)
    assert len(switches) >= 2
    assert ours["contact"].min() == 0.0 and ours["contact"].max() == 1.0
    assert ours["tire_force_total"].min() == 0.0  # never pulls
    linear = run_fmu({"Ms": 300.0}, grid, zr)
    assert linear["tire_force_total"].min() < -1000.0


def test_stops_and_a_two_rate_damper_like_the_reference():
    grid = np.arange(0, 801) * 1e-3
    zr = bump(grid, height=0.08)
    params = {"tire_lift_off": True, "two_rate_damper": True, "Bs_rebound": 3500.0, "end_stops": True,
              "bump_clearance": 0.03, "rebound_clearance": 0.02, "K_stop": 1.5e5, "B_stop": 800.0}
    plant = ref.Quarter(lift_off=True, Bs_rebound=3500.0, stops=(0.03, 0.02, 1.5e5, 800.0))
    ours, switches = compare(params, plant, grid, zr)
    assert len(switches) >= 6, switches


def test_strut_friction_sticks_and_slips_like_the_reference():
    grid = np.arange(0, 1501) * 1e-3
    zr = bump(grid, height=0.03, length=0.2)
    params = {"F_strut": 150.0}
    ours, switches = compare(params, ref.Quarter(F_strut=150.0), grid, zr)
    assert len(switches) >= 3, switches


def test_a_strut_that_never_slips_is_one_mass_on_the_tire():
    grid = np.arange(0, 301) * 1e-3
    zr = np.full(len(grid), 0.02)
    ours = run_fmu({"F_strut": 1e7}, grid, zr)
    omega = np.sqrt(160000.0 / (250.0 + 35.0))
    z = 0.02 * (1 - np.cos(omega * grid))
    assert np.max(np.abs(ours["zs"] - z)) < 1e-12 and np.max(np.abs(ours["zu"] - z)) < 1e-12


def test_energy_is_conserved_across_lift_off_and_landing_without_damping():
    # The road jumps up 4 cm under a wheel at rest on it and stays: the wheel is thrown
    # up, flies and lands, again and again. With Bs = Bt = 0 the energy stays constant.
    grid = np.arange(0, 1001) * 1e-3
    zr = np.where(grid < 0.1, 0.0, 0.04)
    out = run_fmu({"Bs": 0.0, "tire_lift_off": True}, grid, zr)
    g, ms, mu, ks, kt = 9.81, 250.0, 35.0, 16000.0, 160000.0
    spring0, tire0 = ms * g / ks, (ms + mu) * g / kt  # static deflections
    after = grid > 0.1
    zs, vs, zu, vu = (out[n][after] for n in STATES)
    energy = (0.5 * ms * vs ** 2 + 0.5 * mu * vu ** 2 + 0.5 * ks * (zu - zs + spring0) ** 2
              + 0.5 * kt * np.maximum(0.0, 0.04 - zu + tire0) ** 2 + ms * g * zs + mu * g * zu)
    flying = out["contact"][after] == 0.0
    assert flying.any() and (~flying).any()
    assert np.ptp(energy) <= 1e-10 * np.max(np.abs(energy)), np.ptp(energy) / np.max(np.abs(energy))


def test_a_flying_wheel_restores_bit_exactly_from_a_serialized_state():
    slave = drive.Slave(FMU)
    try:
        fmu = slave.fmu
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        drive.set_parameters(slave, {"tire_lift_off": True})
        fmu.exitInitializationMode()
        zr, watch = slave.refs(["zr"]), slave.refs(["zs", "zu", "contact"])
        fmu.setReal(zr, [-0.05])
        t = 0.0
        for _ in range(5):
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=1e-3)
            t += 1e-3
        assert fmu.getReal(watch)[2] == 0.0, "the wheel flies"
        blob = fmu.serializeFMUstate(fmu.getFMUstate())

        def continue_from(time):
            seen = []
            for k in range(80):
                fmu.doStep(currentCommunicationPoint=time + k * 1e-3, communicationStepSize=1e-3)
                seen.append(fmu.getReal(watch))
            return seen

        first = continue_from(t)
        assert any(row[2] == 1.0 for row in first), "it lands"
        fmu.setFMUstate(fmu.deSerializeFMUstate(blob))
        assert continue_from(t) == first
    finally:
        slave.close()


@pytest.mark.parametrize("params, culprit", [
    ({"two_rate_damper": True, "Bs_rebound": -1.0}, "Bs_rebound"),
    ({"end_stops": True, "bump_clearance": 0.0}, "bump_clearance"),
    ({"F_strut": -5.0}, "F_strut"),
    ({"tire_lift_off": True, "gravity": -1.0}, "gravity"),
])
def test_bad_effect_parameters_are_refused_naming_them(params, culprit):
    message = drive.refusal(FMU, params)
    assert culprit in message


def test_model_exchange_refuses_the_effects_with_a_reason():
    import shutil
    import tempfile

    import fmpy
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Model

    description = fmpy.read_model_description(FMU)
    directory = tempfile.mkdtemp(prefix="fmu-")
    messages = []
    callbacks = drive.logging_callbacks(messages)
    try:
        fmpy.extract(FMU, directory)
        fmu = FMU2Model(guid=description.guid, unzipDirectory=directory,
                        modelIdentifier=description.modelExchange.modelIdentifier, instanceName="me")
        fmu.instantiate(callbacks=callbacks)
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        vr = {v.name: v.valueReference for v in description.modelVariables}
        fmu.setBoolean([vr["tire_lift_off"]], [True])
        # Refused when initialization ends, before the importer integrates anything.
        with pytest.raises(FMICallException, match="fmi2ExitInitializationMode"):
            fmu.exitInitializationMode()
        assert "Model Exchange is not offered" in messages[-1][2], messages
        assert "use Co-Simulation" in messages[-1][2]
        fmu.freeInstance()
    finally:
        drive.forget_callbacks(callbacks)
        shutil.rmtree(directory, ignore_errors=True)


def road_from_fmu(params, grid):
    """Road.fmu's profile sampled on the grid (the value a master passes at each step)."""
    import fmpy
    from conftest import FMU_DIR

    result = fmpy.simulate_fmu(str(FMU_DIR / "Road.fmu"), stop_time=grid[-1], output_interval=grid[1] - grid[0],
                               start_values=params, output=["zr"])
    assert np.allclose(result["time"], grid)
    return np.array(result["zr"])


@pytest.mark.parametrize("name, road, params, plant", [
    # Seed 2's pulse train, 6 cm: the wheel lifts off at each falling edge.
    ("pulse", {"profile": 1, "pulse_amplitude": 0.06, "pulse_time_constant": 0.01},
     {"tire_lift_off": True, "end_stops": True, "bump_clearance": 0.03, "rebound_clearance": 0.03},
     dict(lift_off=True, stops=(0.03, 0.03, 2e5, 500.0))),
    # An ISO 8608 class F road at 20 m/s: lift-off, both stops, strut stick-slip.
    ("iso", {"profile": 5, "iso_class": 6, "speed": 20.0},
     {"tire_lift_off": True, "end_stops": True, "bump_clearance": 0.03, "rebound_clearance": 0.03,
      "F_strut": 60.0},
     dict(lift_off=True, stops=(0.03, 0.03, 2e5, 500.0), F_strut=60.0)),
])
def test_pulse_and_iso_roads_like_the_reference(name, road, params, plant):
    grid = np.arange(0, 1501) * 1e-3
    zr = road_from_fmu(road, grid)
    ours, switches = compare(params, ref.Quarter(**plant), grid, zr)
    assert ours["contact"].min() == 0.0, f"{name}: the wheel never flies"
    compression = ours["zu"] - ours["zs"]
    assert compression.max() > 0.03 and compression.min() < -0.03, f"{name}: a stop is never reached"
    assert len(switches) >= 10, switches


@pytest.mark.parametrize("flying", [True, False])
def test_output_derivatives_are_right_in_the_air_and_on_the_ground(flying):
    """fmi2GetRealOutputDerivatives in a mode with switched elements: against the
    central difference of the outputs over a short stretch without a switch."""
    slave = drive.Slave(FMU)
    try:
        fmu = slave.fmu
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        drive.set_parameters(slave, {"tire_lift_off": True, "two_rate_damper": True, "end_stops": True})
        fmu.exitInitializationMode()
        road = slave.refs(["zr"])
        fmu.setReal(road, [-0.05 if flying else 0.01])
        names = ["zs", "zu", "vs", "vu", "susp_force", "tire_force_total"]
        refs = slave.refs(names)
        t = 0.0
        for _ in range(3):
            fmu.doStep(currentCommunicationPoint=t, communicationStepSize=1e-3)
            t += 1e-3
        assert fmu.getReal(slave.refs(["contact"]))[0] == (0.0 if flying else 1.0)
        derivative = np.array(fmu.getRealOutputDerivatives(refs, [1] * len(refs)))
        state = fmu.getFMUstate()
        delta = 1e-6
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=delta)
        ahead = np.array(fmu.getReal(refs))
        fmu.setFMUstate(state)
        before = np.array(fmu.getReal(refs))
        difference = (ahead - before) / delta
        scale = np.maximum(np.abs(derivative), 1e-3)
        assert np.all(np.abs(difference - derivative) <= 1e-3 * scale + 1e-6), (names, difference, derivative)
        fmu.freeFMUstate(state)
    finally:
        slave.close()
