"""`suspension analyze --model HalfCar|FullCar` against independent sources: numpy
eigenvalues of the force-by-force model of tests/vehicle_reference.py, its frequency
responses, scipy.signal.ss2tf of the reported matrices, the static load distribution in
closed form, and the FMUs' calculated parameters."""

import csv
import json
import subprocess

import numpy as np
import pytest
import scipy.signal

from conftest import ROOT, SUSPENSION
from test_vehicles import PARAMETER_SETS, run_fmu
from vehicle_reference import Vehicle

GRAVITY = 9.80665
CASES = [(model, name) for model, sets in PARAMETER_SETS.items() for name in sets]


def analyze(model, params, *extra):
    args = [str(SUSPENSION), "analyze", "--model", model, "--json", *extra]
    args += [a for k, v in params.items() for a in ("--param", f"{k}={v!r}")]
    run = subprocess.run(args, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout)


@pytest.fixture(scope="module", params=CASES, ids=lambda c: f"{c[0]}-{c[1]}")
def case(request):
    model, name = request.param
    params = PARAMETER_SETS[model][name]
    return model, params, Vehicle(model, params), analyze(model, params)


def reference_response(vehicle, output, inp, s):
    """The reference model's output/input response at s (a road's velocity acting
    through the tire damper as s times the road)."""
    n, nc = vehicle.n, vehicle.nc
    m = 3 * nc
    # Outputs are linear in (x, u): their rows by unit vectors.
    base = vehicle.outputs(np.zeros(2 * n), np.zeros(m))
    c_row = np.array([vehicle.outputs(np.eye(2 * n)[j], np.zeros(m))[output] - base[output]
                      for j in range(2 * n)])
    d_row = np.array([vehicle.outputs(np.zeros(2 * n), np.eye(m)[k])[output] - base[output]
                      for k in range(m)])
    k = vehicle.inputs.index(inp)
    u = np.zeros(m, complex)
    u[k] = 1.0
    if k < nc:
        u[2 * nc + k] = s  # the road's velocity
    x = np.linalg.solve(s * np.eye(2 * n) - vehicle.A, vehicle.B @ u)
    return c_row @ x + d_row @ u


def test_eigenvalues_and_modes_match_numpy(case):
    model, params, vehicle, j = case
    ours = np.sort_complex(np.array([complex(*l) for l in j["eigenvalues"]]))
    theirs = np.sort_complex(np.linalg.eigvals(vehicle.A))
    assert np.allclose(ours, theirs, rtol=1e-9, atol=1e-9)
    _, modal, _ = run_fmu(model, params, np.array([0.0, 1e-3]), np.zeros((2, vehicle.nc)),
                          np.zeros((2, vehicle.nc)), ["zs"])
    for mode in j["modes"]:
        assert modal[f"{mode['name']}_freq_hz"] == pytest.approx(mode["natural_frequency_hz"], rel=1e-12)
        assert modal[f"{mode['name']}_damping_ratio"] == pytest.approx(mode["damping_ratio"], rel=1e-12)
        assert max(mode["participation"], key=mode["participation"].get) == mode["name"]
    assert j["stable"] and len(j["modes"]) == vehicle.n


@pytest.mark.slow
def test_transfer_functions_match_the_reference_and_ss2tf(case):
    model, params, vehicle, j = case
    A, B, C, D = (np.array(j[k]) for k in "ABCD")
    assert j["transfer_functions"], "no transfer functions reported"
    for name, tf in j["transfer_functions"].items():
        output, inp = name.split("/")
        row, col = j["outputs"].index(output), j["inputs"].index(inp)
        num, den = np.array(tf["num"]), np.array(tf["den"])
        ref_num, ref_den = scipy.signal.ss2tf(A, B, C, D, input=col)
        assert np.allclose(den, ref_den, rtol=1e-9)
        for w in (0.7, 2 * np.pi * 1.3, 2 * np.pi * 11.0, 300.0):
            s = 1j * w
            ours = np.polyval(num, s) / np.polyval(den, s)
            theirs = reference_response(vehicle, output, inp, s)
            assert abs(ours - theirs) <= 1e-7 * max(abs(theirs), 1e-9), (name, w, ours, theirs)


def test_static_deflections_follow_the_load_distribution(case):
    model, params, vehicle, j = case
    p = vehicle.p
    length = p["a"] + p["b"]
    share = {"f": p["b"] / length, "r": p["a"] / length}
    wheels = {"HalfCar": 1, "FullCar": 2}[model]  # corners per axle
    for c, axle, _, _ in vehicle.corners:
        sprung = p["Ms"] * GRAVITY * share[axle] / wheels
        assert j["static_deflection"][f"susp_defl_{c}_m"] == pytest.approx(-sprung / p[f"Ks_{axle}"], rel=1e-9)
        on_tire = sprung + p[f"Mu_{axle}"] * GRAVITY
        assert j["static_deflection"][f"tire_defl_{c}_m"] == pytest.approx(-on_tire / p[f"Kt_{axle}"], rel=1e-9)


def test_controllability_and_observability(case):
    model, params, vehicle, j = case
    n = 2 * vehicle.n
    for name, r in j["controllability"].items():
        assert r["full_rank"] == (r["rank"] == n)
    # Any one road or force reaches every mode of these asymmetric or coupled cars,
    # and the suspension deflections of all corners see every state.
    assert all(r["full_rank"] for r in j["controllability"].values()) or model == "FullCar"
    assert j["observability"]["susp_defl"]["full_rank"]
    assert j["observability"]["all outputs"]["full_rank"]
    if model == "FullCar":
        # One wheel's road excites heave, pitch and roll and all wheels.
        assert j["controllability"]["zr_fl"]["full_rank"]


def test_bode_csv_matches_the_transfer_functions(tmp_path):
    path = tmp_path / "full.csv"
    j = analyze("FullCar", {}, "--bode", str(path), "--points", "25")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 25
    for name, tf in list(j["transfer_functions"].items())[:12]:
        for row in rows[::6]:
            s = 2j * np.pi * float(row["frequency_hz"])
            g = np.polyval(tf["num"], s) / np.polyval(tf["den"], s)
            if abs(g) > 1e-12:
                assert float(row[f"{name}_magnitude_db"]) == pytest.approx(20 * np.log10(abs(g)), abs=1e-6)


@pytest.mark.parametrize("args,message", [
    (["--model", "HalfCar", "--param", "Iyy=0"], "Iyy = 0 is not physical"),
    (["--model", "FullCar", "--param", "Mu=35"], 'unknown parameter "Mu" of FullCar'),
    (["--model", "Road"], '"Road" is not a linear model'),
    (["--model"], "--model needs a value"),
    (["--model", "HalfCar", "--param", "a=x"], 'not a finite number'),
])
def test_bad_arguments_exit_2_and_write_nothing(tmp_path, args, message):
    run = subprocess.run([str(SUSPENSION), "analyze", *args, "--bode", str(tmp_path / "x.csv")],
                         capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 2 and run.stdout == ""
    assert message in run.stderr and len(run.stderr.strip().splitlines()) == 1, run.stderr
    assert list(tmp_path.iterdir()) == []


def test_text_report_names_the_modes():
    run = subprocess.run([str(SUSPENSION), "analyze", "--model", "FullCar"], capture_output=True, text=True)
    assert run.returncode == 0
    for text in ["heave", "pitch", "roll", "wheel_hop_f", "axle_roll_r", "rank 14/14",
                 "static deflections under gravity"]:
        assert text in run.stdout, text


@pytest.mark.slow
def test_plot_bode_plots_the_full_car(tmp_path):
    csv_path, json_path, png = tmp_path / "b.csv", tmp_path / "a.json", tmp_path / "b.png"
    run = subprocess.run([str(SUSPENSION), "analyze", "--model", "FullCar", "--json", "--bode", str(csv_path)],
                         capture_output=True, text=True)
    assert run.returncode == 0
    json_path.write_text(run.stdout)
    plot = subprocess.run([str(ROOT / "scripts" / "plot-bode"), str(csv_path), str(json_path), str(png)],
                          capture_output=True, text=True)
    assert plot.returncode == 0, plot.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20000
    missing = subprocess.run([str(ROOT / "scripts" / "plot-bode"), str(tmp_path / "none.csv"), str(json_path),
                              str(png)], capture_output=True, text=True)
    assert missing.returncode != 0 and missing.stderr.startswith("plot-bode: cannot read")
    assert len(missing.stderr.strip().splitlines()) == 1


def test_plot_bode_refuses_an_unwritable_png(tmp_path):
    csv_path, json_path = tmp_path / "b.csv", tmp_path / "a.json"
    run = subprocess.run([str(SUSPENSION), "analyze", "--json", "--bode", str(csv_path), "--points", "5"],
                         capture_output=True, text=True)
    json_path.write_text(run.stdout)
    plot = subprocess.run([str(ROOT / "scripts" / "plot-bode"), str(csv_path), str(json_path),
                           "/nonexistent/folder/b.png"], capture_output=True, text=True)
    assert plot.returncode != 0 and plot.stderr.startswith("plot-bode: cannot write /nonexistent/folder/b.png")
    assert len(plot.stderr.strip().splitlines()) == 1
