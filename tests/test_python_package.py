"""The Python package suspension_fmu (scripts/test builds it into target/<build>/python): its native
runs against its own FMUs driven by fmpy, bit for bit; its analyses against the CLI's
JSON and scipy; its errors."""

import math

import fmpy
import numpy as np
import pytest
import scipy.signal

from conftest import SUSPENSION
from drive import Slave, set_parameters

try:
    import suspension_fmu as sf
except ImportError as error:  # the package is installed by scripts/test
    pytest.fail(f"suspension_fmu is not installed in this environment ({error}); run scripts/test", pytype=False)


def fmpy_master(model, params, times, road=None, inputs=None, outputs=None):
    """An FMI 2.0 Co-Simulation master of the package's own FMUs in fmpy, doing what
    suspension_fmu.simulate documents: the road model's value and derivative into each
    road input, sampled inputs linear between the times, outputs read at every time
    after its inputs are set."""
    inputs = inputs or {}
    plant = Slave(str(sf.fmu_path(model)))
    variables = sf.variables(model)
    road_links = []
    road_slave = None
    try:
        start, stop = times[0], times[-1]
        if road is not None:
            road_model = "VehicleRoad" if "zr_fl" in variables.index or "zr_f" in variables.index else "Road"
            road_slave = Slave(str(sf.fmu_path(road_model)))
            set_parameters(road_slave, road)
            road_slave.fmu.setupExperiment(startTime=start, stopTime=stop)
            road_slave.fmu.enterInitializationMode()
            road_slave.fmu.exitInitializationMode()
            for name in variables.index[variables.causality == "input"]:
                if not name.startswith("zr"):
                    continue
                source = name if name in road_slave.vr else name + "l"
                stem, _, suffix = source.partition("_")
                slope = f"{stem}_dot" + (f"_{suffix}" if suffix else "")
                road_links.append((plant.vr[name], road_slave.vr[source], road_slave.vr[slope]))
        set_parameters(plant, params)
        fmu = plant.fmu
        fmu.setupExperiment(startTime=start, stopTime=stop)
        fmu.enterInitializationMode()

        def set_inputs(k, slopes):
            for to, value, slope in road_links:
                fmu.setReal([to], road_slave.fmu.getReal([value]))
                if slopes:
                    fmu.setRealInputDerivatives([to], [1], road_slave.fmu.getReal([slope]))
            for name, values in inputs.items():
                fmu.setReal([plant.vr[name]], [values[k]])
                if slopes:
                    slope = (values[k + 1] - values[k]) / (times[k + 1] - times[k]) if k + 1 < len(times) else 0.0
                    fmu.setRealInputDerivatives([plant.vr[name]], [1], [slope])

        set_inputs(0, False)
        fmu.exitInitializationMode()
        set_inputs(0, True)
        names = outputs or list(variables.index[variables.causality == "output"])
        kinds = [variables.loc[n, "type"] for n in names]
        rows = np.empty((len(times), len(names) + 1))
        for k, t in enumerate(times):
            row = [t]
            for name, kind in zip(names, kinds):
                getter = {"Boolean": fmu.getBoolean, "Integer": fmu.getInteger}.get(kind, fmu.getReal)
                row.append(float(getter([plant.vr[name]])[0]))
            rows[k] = row
            if k + 1 < len(times):
                if road_slave is not None:
                    road_slave.fmu.doStep(t, times[k + 1] - t)
                fmu.doStep(t, times[k + 1] - t)
                set_inputs(k + 1, True)
        return ["time"] + names, rows
    finally:
        plant.close()
        if road_slave is not None:
            road_slave.close()


def assert_bitwise(native, columns, rows):
    assert list(native.columns) == columns
    mine = native.to_numpy()
    differ = np.argwhere(mine.view(np.uint64) != rows.view(np.uint64))
    assert differ.size == 0, (
        f"{len(differ)} values differ; first at row {differ[0][0]}, column {columns[differ[0][1]]}: "
        f"native {mine[tuple(differ[0])]!r}, FMU {rows[tuple(differ[0])]!r}"
    )


NONLINEAR_QUARTER_CAR = {"tire_lift_off": True, "end_stops": True, "two_rate_damper": True,
                         "F_strut": 40.0, "Ms": 260.0, "bump_clearance": 0.02, "rebound_clearance": 0.02}


def test_simulate_equals_the_fmu_through_fmpy_bit_for_bit_on_a_rough_road_with_every_effect():
    times = np.arange(0, 1201) * 1e-3
    road = sf.iso_road("F", seed=3, speed=25.0)
    native = sf.simulate("QuarterCar", NONLINEAR_QUARTER_CAR, t=times, road=road)
    columns, rows = fmpy_master("QuarterCar", NONLINEAR_QUARTER_CAR, times.tolist(), road=road)
    assert_bitwise(native, columns, rows)
    # The run is not trivial: the wheel leaves the road and the stops engage.
    assert native["contact"].min() == 0.0
    assert native["max_susp_defl"].iloc[-1] > 0.02


@pytest.mark.slow
def test_simulate_equals_the_fmu_for_the_full_car_on_its_road_and_the_half_car_by_axle():
    times = (np.arange(0, 601) * 2e-3).tolist()
    road = {"profile": 2, "bump_height": 0.06, "bump_start": 0.1, "speed": 15.0}
    params = {"tire_lift_off": True, "Ms": 1300.0}
    for model in ("FullCar", "HalfCar"):
        native = sf.simulate(model, params, t=times, road=road)
        columns, rows = fmpy_master(model, params, times, road=road)
        assert_bitwise(native, columns, rows)
        assert native["zs"].abs().max() > 1e-3


def test_simulate_with_sampled_inputs_on_uneven_times_equals_the_fmu():
    rng = np.random.default_rng(5)
    times = np.cumsum(np.concatenate([[0.0], rng.uniform(1e-3, 4e-3, 300)])).tolist()
    inputs = {"zr": (0.01 * np.sin(7.0 * np.asarray(times))).tolist(), "Fa": rng.normal(0, 50, len(times)).tolist()}
    native = sf.simulate("QuarterCar", {"Bs": 1800.0}, t=times, inputs=inputs, outputs=["zs", "tire_force", "rms_tire_force"])
    columns, rows = fmpy_master("QuarterCar", {"Bs": 1800.0}, times, inputs=inputs,
                                outputs=["zs", "tire_force", "rms_tire_force"])
    assert_bitwise(native, columns, rows)


def test_simulate_reduces_to_scipy_for_the_linear_quarter_car():
    """Independent check: with no effects, a step of Fa is scipy's lsim of paper 1's
    state space (zero-order hold is exact for a held input)."""
    params = {"Ms": 250.0, "Mu": 35.0, "Ks": 16000.0, "Bs": 1500.0, "Kt": 160000.0}
    times = np.linspace(0, 2, 401)
    native = sf.simulate("QuarterCar", {**params, "Fa": 100.0, "comfort_filter": False}, t=times, outputs=["zs", "zu"])
    ms, mu, ks, bs, kt = params.values()
    a = [[0, 1, 0, 0], [-ks / ms, -bs / ms, ks / ms, bs / ms], [0, 0, 0, 1], [ks / mu, bs / mu, -(ks + kt) / mu, -bs / mu]]
    b = [[0], [1 / ms], [0], [-1 / mu]]
    system = scipy.signal.StateSpace(a, b, [[1, 0, 0, 0], [0, 0, 1, 0]], [[0], [0]])
    _, y, _ = scipy.signal.lsim(system, np.full_like(times, 100.0), times, interp=False)
    np.testing.assert_allclose(native[["zs", "zu"]].to_numpy(), y, rtol=0, atol=1e-12 * np.abs(y).max())


def test_the_fmu_paths_load_in_fmpy_and_validate():
    for version in (2, 3):
        for model in sf.models():
            path = sf.fmu_path(model, fmi_version=version)
            description = fmpy.read_model_description(str(path), validate=True)
            assert description.modelName == model
            assert description.fmiVersion == f"{version}.0"
    result = fmpy.simulate_fmu(str(sf.fmu_path("QuarterCar")), stop_time=0.5, output_interval=0.01)
    assert len(result) == 51


def assert_same_numbers(mine, theirs, path="", rtol=0.0):
    """The same structure, and every number within rtol of the largest in its array
    (by default the same number)."""
    if isinstance(theirs, dict):
        assert mine.keys() == theirs.keys(), path
        for key in theirs:
            assert_same_numbers(mine[key], theirs[key], f"{path}.{key}", rtol)
    elif isinstance(theirs, list) and theirs and all(isinstance(v, (int, float)) for v in theirs):
        scale = max(abs(v) for v in theirs)
        np.testing.assert_allclose(mine, theirs, rtol=0, atol=rtol * scale, err_msg=path)
    elif isinstance(theirs, list):
        assert len(mine) == len(theirs), path
        for k, (a, b) in enumerate(zip(mine, theirs)):
            assert_same_numbers(a, b, f"{path}[{k}]", rtol)
    elif isinstance(theirs, float):
        assert math.isclose(mine, theirs, rel_tol=rtol, abs_tol=1e-300), path
    else:
        assert mine == theirs, path


def test_analyze_equals_the_cli_json(tmp_path):
    import json
    import subprocess

    cases = (("QuarterCar", {"Ms": 310.0, "Bs": 1700.0}, []), ("FullCar", {"Ms": 1350.0, "Bs_r": 1700.0}, []),
             ("QuarterCar", {"Ms": 310.0, "Bs": 1700.0}, ["--road", "iso:D", "--speed", "17.0"]))
    for model, params, flags in cases:
        command = [str(SUSPENSION), "analyze", "--model", model, "--json", *flags]
        for name, value in params.items():
            command += ["--param", f"{name}={value!r}"]
        cli = json.loads(subprocess.run(command, check=True, capture_output=True, text=True).stdout)
        if flags:
            mine = sf.random_road(model, params, road_class="D", speed=17.0)
            assert_same_numbers(mine.raw, cli)
            assert math.isclose(mine.comfort_rms, cli["comfort"]["rms"], rel_tol=1e-12)
        else:
            mine = sf.analyze(model, params)
            assert_same_numbers(mine.raw, cli)
            np.testing.assert_array_equal(mine.A, np.array(cli["A"]))
            np.testing.assert_allclose([m.natural_frequency_hz for m in mine.modes],
                                       [m["natural_frequency_hz"] for m in cli["modes"]], rtol=1e-12)


def test_transfer_function_and_frequency_response_agree_with_paper_one_and_scipy():
    params = {"Ms": 250.0, "Mu": 35.0, "Ks": 16000.0, "Bs": 1500.0, "Kt": 160000.0}
    tf = sf.transfer_functions("QuarterCar", params)["zs/zr"]
    ms, mu, ks, bs, kt = params.values()
    # Paper 1's Zs/Zr, made monic.
    den = np.array([ms * mu, (ms + mu) * bs, kt * ms + (ms + mu) * ks, kt * bs, kt * ks])
    num = np.array([kt * bs, kt * ks])
    np.testing.assert_allclose(tf.den, den / den[0], rtol=1e-12)
    np.testing.assert_allclose(tf.num[-2:], num / den[0], rtol=1e-12)
    frequencies = np.array([0.3, 1.2, 9.0, 40.0])
    response = sf.frequency_response("QuarterCar", params, frequencies)
    _, h = scipy.signal.freqs(num, den, worN=2 * np.pi * frequencies)
    np.testing.assert_allclose(response["zs/zr_magnitude_db"], 20 * np.log10(np.abs(h)), atol=1e-10)


def test_modes_and_lqr_are_the_closed_forms():
    # Mu -> tiny and Kt -> huge: the body alone on Ks and Bs.
    ms, ks, bs = 250.0, 16000.0, 1500.0
    body = sf.modes("QuarterCar", {"Ms": ms, "Ks": ks, "Bs": bs, "Mu": 1e-3, "Kt": 1e10})
    bounce = min(body, key=lambda m: m.natural_frequency_hz)
    assert math.isclose(bounce.natural_frequency_hz, math.sqrt(ks / ms) / (2 * math.pi), rel_tol=1e-6)
    assert math.isclose(bounce.damping_ratio, bs / (2 * math.sqrt(ks * ms)), rel_tol=1e-5)
    regulator = sf.lqr()
    closed = np.linalg.eigvals(regulator.raw["A"] - np.outer(regulator.raw["B"], regulator.K))
    np.testing.assert_allclose(np.sort_complex(closed), np.sort_complex(regulator.closed_loop_eigenvalues), rtol=1e-9)
    assert sf.stability().stable


def test_a_sweep_is_a_dataframe_of_the_random_road_figures():
    frame = sf.sweep("QuarterCar", {"Bs": [800.0, 1500.0, 3000.0], "Ks": [12000.0, 20000.0]}, road_class="C", speed=20.0)
    assert list(frame.columns[:2]) == ["Bs", "Ks"] and len(frame) == 6
    one = sf.random_road("QuarterCar", {"Bs": 1500.0, "Ks": 20000.0}, road_class="C", speed=20.0)
    row = frame[(frame.Bs == 1500.0) & (frame.Ks == 20000.0)].iloc[0]
    assert math.isclose(row.rms_tire_force, one.rms["tire_force"], rel_tol=1e-12)
    assert math.isclose(row.rms_acc_s_wk, one.comfort_rms, rel_tol=1e-12)


@pytest.mark.parametrize(
    "call, parameter, words",
    [
        (lambda: sf.simulate("QuarterCar", {"Ms": -250.0}, t=[0, 0.1]), "Ms", "sprung mass"),
        (lambda: sf.simulate("QuarterCar", {"Mass": 1.0}, t=[0, 0.1]), "Mass", "no parameter"),
        (lambda: sf.simulate("QuarterCar", {"tire_lift_off": 0.5}, t=[0, 0.1]), "tire_lift_off", "Boolean"),
        (lambda: sf.simulate("QuarterCar", t=[0, 0.2, 0.1]), "t", "increase"),
        (lambda: sf.simulate("QuarterCar", {"Kt": float("nan")}, t=[0, 0.1]), "Kt", "finite"),
        (lambda: sf.simulate("QuarterCar", road={"iso_class": 12, "profile": 5}, t=[0, 0.1]), "iso_class", "class"),
        (lambda: sf.simulate("QuarterCar", {"zr": 0.1}, road="iso:C", t=[0, 0.1]), "zr", "road"),
        (lambda: sf.simulate("Body", road="iso:C", t=[0, 0.1]), "road", "no road input"),
        (lambda: sf.simulate("QuarterCar", t=[0, 0.1], outputs=["nope"]), "outputs", "no output"),
        (lambda: sf.simulate("Nope", t=[0, 0.1]), "model", "unknown model"),
        (lambda: sf.analyze("QuarterCar", {"Ks": -5.0}), "Ks", "Ks"),
        (lambda: sf.sweep("QuarterCar", {"Bs": [1000.0, -1.0]}), "Bs", "Bs"),
        (lambda: sf.sweep("QuarterCar", {"Bs": [1000.0]}, road_class="Z"), "road_class", "A to H"),
        (lambda: sf.fmu_path("QuarterCar", fmi_version=4), "fmi_version", "2 or 3"),
    ],
)
def test_bad_input_raises_a_value_error_naming_the_parameter(call, parameter, words):
    with pytest.raises(sf.SuspensionError) as caught:
        call()
    assert isinstance(caught.value, ValueError)
    assert caught.value.parameter == parameter
    assert words in str(caught.value)


def test_a_panic_in_the_core_comes_back_as_a_runtime_error_not_a_panic():
    from suspension_fmu import _native

    with pytest.raises(RuntimeError, match="internal error .*the panic boundary's own test"):
        _native.panic_inside_the_boundary()
    assert sf.models()  # the module still works afterwards
