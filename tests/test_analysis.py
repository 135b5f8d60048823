"""Issue 3: `suspension analyze` against independent implementations: numpy eigenvalues,
scipy.signal.ss2tf and freqresp, and the physical-state reference model of
tests/reference.py; the FMU's calculated parameters against the JSON."""

import csv
import json
import subprocess

import numpy as np
import pytest
import scipy.signal

import drive
import reference
from conftest import ROOT, SUSPENSION


PARAMETER_SETS = {
    "defaults": {},
    "heavy truck corner": {"Ms": 4500.0, "Mu": 600.0, "Ks": 400000.0, "Bs": 20000.0, "Kt": 3000000.0},
    "soft": {"Ks": 9000.0, "Bs": 700.0},
    "stiff": {"Ks": 45000.0, "Bs": 4000.0, "Kt": 250000.0},
    "tire damping": {"Bt": 300.0},
    "overdamped": {"Bs": 60000.0},
}

# (name, output index in the FMU's outputs, input index)
TRANSFER_FUNCTIONS = [
    ("zs/zr", 0, 0), ("zu/zr", 1, 0), ("susp_defl/zr", 6, 0), ("tire_defl/zr", 7, 0),
    ("acc_s/zr", 4, 0), ("zs/Fa", 0, 1), ("zu/Fa", 1, 1), ("susp_defl/Fa", 6, 1),
]


def analyze(*args):
    run = subprocess.run([str(SUSPENSION), "analyze", *args], capture_output=True, text=True)
    return run


def analyze_json(params):
    args = ["--json"] + [a for k, v in params.items() for a in ("--param", f"{k}={v!r}")]
    run = analyze(*args)
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout)


def physical_response(params, name, s):
    """The transfer function `name` of the physical-state reference model at s,
    the road velocity acting through Bt as the s-multiple of the zr input."""
    p = dict(reference.DEFAULTS, **params)
    A, B = reference.matrices(p)
    output, source = name.split("/")
    x = np.linalg.solve(s * np.eye(4) - A, B)  # columns: zr, Fa, zr_dot
    if source == "zr":
        x_u, u = x[:, 0] + s * x[:, 2], np.array([1.0, 0.0, s])
    else:
        x_u, u = x[:, 1], np.array([0.0, 1.0, 0.0])
    zs, zu, vs, vu = x_u
    return {
        "zs": zs, "zu": zu, "susp_defl": zs - zu, "tire_defl": zu - u[0],
        "acc_s": (A[2] @ x_u) + B[2] @ u,
    }[output]


@pytest.fixture(scope="module", params=list(PARAMETER_SETS), ids=list(PARAMETER_SETS))
def case(request):
    params = PARAMETER_SETS[request.param]
    return params, analyze_json(params)


def test_json_has_the_documented_keys(case):
    _, j = case
    for key in ["parameters", "A", "B", "C", "D", "states", "inputs", "outputs", "eigenvalues", "modes",
                "stable", "controllability", "observability", "transfer_functions", "dc_gain"]:
        assert key in j, key
    assert j["inputs"] == ["zr", "Fa"]
    assert j["outputs"][:2] == ["zs", "zu"] and len(j["outputs"]) == 10
    assert set(j["controllability"]) == {"zr", "Fa", "zr+Fa"}
    assert set(j["observability"]) == {"susp_defl", "acc_s", "zs", "all outputs"}


def test_eigenvalues_match_numpy_and_the_physical_model(case):
    params, j = case
    printed = np.sort_complex(np.array([complex(re, im) for re, im in j["eigenvalues"]]))
    of_printed_a = np.sort_complex(np.linalg.eigvals(np.array(j["A"])))
    physical_a, _ = reference.matrices(dict(reference.DEFAULTS, **params))
    of_physics = np.sort_complex(np.linalg.eigvals(physical_a))
    scale = np.max(np.abs(of_physics))
    assert np.max(np.abs(printed - of_printed_a)) <= 1e-10 * scale
    assert np.max(np.abs(printed - of_physics)) <= 1e-10 * scale
    assert j["stable"] is True and j["stability"] == "asymptotically stable"


def test_modes_follow_from_the_eigenvalues(case):
    params, j = case
    physical_a, _ = reference.matrices(dict(reference.DEFAULTS, **params))
    lam, vectors = np.linalg.eig(physical_a)  # states zs, zu, vs, vu
    p = dict(reference.DEFAULTS, **params)
    body_energy = p["Ms"] * np.abs(vectors[0]) ** 2
    share = body_energy / (body_energy + p["Mu"] * np.abs(vectors[1]) ** 2)
    # The documented rule: a conjugate pair is a mode; real eigenvalues (overdamped)
    # pair up by the motion that holds most of their kinetic energy (Ms |zs|^2 against
    # Mu |zu|^2); the mode with the larger mean body share is the body's.
    groups = [([l, np.conj(l)], sh) for l, sh in zip(lam, share) if l.imag > 0]
    reals = sorted(((l, sh) for l, sh in zip(lam, share) if l.imag == 0),
                   key=lambda x: (x[1] < 0.5, -max(x[1], 1 - x[1])))
    for i in range(0, len(reals), 2):
        groups.append(([reals[i][0], reals[i + 1][0]], (reals[i][1] + reals[i + 1][1]) / 2))
    assert len(groups) == 2
    (body, _), (wheel, _) = sorted(groups, key=lambda g: -g[1])
    for mode, pair in zip(j["modes"], [body, wheel]):
        wn = np.sqrt(np.real(pair[0] * pair[1]))
        zeta = -np.real(pair[0] + pair[1]) / (2 * wn)
        assert mode["natural_frequency_hz"] == pytest.approx(wn / (2 * np.pi), rel=1e-10)
        assert mode["damping_ratio"] == pytest.approx(zeta, rel=1e-9)
        assert mode["damped_frequency_hz"] == pytest.approx(abs(pair[0].imag) / (2 * np.pi), rel=1e-9, abs=1e-12)
    assert [m["name"] for m in j["modes"]] == ["body bounce", "wheel hop"]
    if params is PARAMETER_SETS["overdamped"]:
        assert any(not m["oscillatory"] and m["damping_ratio"] > 1 for m in j["modes"])


def test_transfer_functions_match_ss2tf_and_physics(case):
    params, j = case
    A, B, C, D = (np.array(j[k]) for k in "ABCD")
    for name, out, inp in TRANSFER_FUNCTIONS:
        tf = j["transfer_functions"][name]
        num, den = np.array(tf["num"]), np.array(tf["den"])
        ref_num, ref_den = scipy.signal.ss2tf(A, B, C, D, input=inp)
        ref_num = ref_num[out]
        assert np.allclose(den, ref_den, rtol=1e-10, atol=1e-10 * np.max(np.abs(ref_den)))
        # ss2tf subtracts two characteristic polynomials; its rounding is relative to them.
        subtracted = np.max(np.abs(np.poly(A - np.outer(B[:, inp], C[out, :]))))
        assert np.allclose(num, ref_num, rtol=1e-8, atol=1e-11 * subtracted), (name, num, ref_num)
        for w in [0.5, 7.0, 40.0, 300.0]:
            s = 1j * w
            got = np.polyval(num, s) / np.polyval(den, s)
            want = physical_response(params, name, s)
            # Road responses are differences of O(1) terms (tire_defl = zu - zr): their
            # rounding is relative to 1, force responses relative to themselves.
            scale = max(abs(want), 1.0) if name.endswith("/zr") else abs(want)
            assert abs(got - want) <= 1e-9 * scale, (name, w, got, want)
        assert j["dc_gain"][name] == pytest.approx(num[-1] / den[-1], rel=1e-12, abs=1e-300)


def test_closed_form_for_zs_over_zr(case):
    """Zs/Zr = (Bs s + Ks)(Bt s + Kt) / (Ms Mu s^4 + (Ms (Bs+Bt) + Mu Bs) s^3
    + (Ms (Ks+Kt) + Mu Ks + Bs Bt) s^2 + (Bs Kt + Ks Bt) s + Ks Kt), which is seed 1's
    formula for Bt = 0."""
    params, j = case
    p = dict(reference.DEFAULTS, **params)
    Ms, Mu, Ks, Bs, Kt, Bt = (p[k] for k in ("Ms", "Mu", "Ks", "Bs", "Kt", "Bt"))
    den = np.array([Ms * Mu, Ms * (Bs + Bt) + Mu * Bs, Ms * (Ks + Kt) + Mu * Ks + Bs * Bt,
                    Bs * Kt + Ks * Bt, Kt * Ks])
    num = np.array([0, 0, Bs * Bt, Bs * Kt + Ks * Bt, Ks * Kt])
    if Bt == 0:
        seed1 = np.array([Ms * Mu, (Ms + Mu) * Bs, Kt * Ms + (Ms + Mu) * Ks, Kt * Bs, Kt * Ks])
        assert np.allclose(den, seed1, rtol=1e-15)
    tf = j["transfer_functions"]["zs/zr"]
    assert np.allclose(np.array(tf["den"]) * den[0], den, rtol=1e-10)
    assert np.allclose(np.array(tf["num"]) * den[0], num, rtol=1e-10, atol=1e-10 * num[-1])


def test_rank_tests_match_numpy(case):
    _, j = case
    A, B, C = (np.array(j[k]) for k in "ABC")
    # Krylov blocks scaled by the largest eigenvalue magnitude, as documented: unscaled,
    # A^3 B spans eight decades more than B and numpy's rank judges by units.
    w = np.max(np.abs(np.linalg.eigvals(A)))
    ctrb = lambda b: np.hstack([np.linalg.matrix_power(A / w, k) @ b for k in range(4)])
    obsv = lambda c: np.vstack([c @ np.linalg.matrix_power(A / w, k) for k in range(4)])
    inputs = {"zr": [0], "Fa": [1], "zr+Fa": [0, 1]}
    outputs = {"susp_defl": [6], "acc_s": [4], "zs": [0], "all outputs": list(range(10))}
    for name, cols in inputs.items():
        assert j["controllability"][name]["rank"] == np.linalg.matrix_rank(ctrb(B[:, cols])) == 4
        assert len(j["controllability"][name]["singular_values"]) == 4
    for name, rows in outputs.items():
        assert j["observability"][name]["rank"] == np.linalg.matrix_rank(obsv(C[rows, :])) == 4


# freqresp converts to polynomials and warns about the leading zero coefficients of
# the numerators; the comparison below is what counts.
@pytest.mark.filterwarnings("ignore::scipy.signal.BadCoefficients")
def test_bode_csv_matches_scipy_freqresp(tmp_path):
    params = PARAMETER_SETS["tire damping"]
    path = tmp_path / "bode.csv"
    args = ["--bode", str(path), "--fmin", "0.2", "--fmax", "60", "--points", "150"]
    args += [a for k, v in params.items() for a in ("--param", f"{k}={v}")]
    run = analyze(*args)
    assert run.returncode == 0, run.stderr
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    freq = np.array([float(r["frequency_hz"]) for r in rows])
    assert len(freq) == 150 and freq[0] == pytest.approx(0.2) and freq[-1] == pytest.approx(60.0)
    assert np.allclose(np.diff(np.log10(freq)), np.log10(300) / 149)
    j = analyze_json(params)
    A, B, C, D = (np.array(j[k]) for k in "ABCD")
    for name, out, inp in TRANSFER_FUNCTIONS:
        system = scipy.signal.StateSpace(A, B[:, [inp]], C[[out], :], D[[out], [inp]])
        _, h = scipy.signal.freqresp(system, w=2 * np.pi * freq)
        mag = np.array([float(r[f"{name}_magnitude_db"]) for r in rows])
        phase = np.array([float(r[f"{name}_phase_deg"]) for r in rows])
        assert np.allclose(mag, 20 * np.log10(np.abs(h)), atol=1e-8), name
        ref_phase = np.degrees(np.unwrap(np.angle(h)))
        assert np.allclose(phase, ref_phase, atol=1e-7), name


def test_default_bode_range(tmp_path):
    path = tmp_path / "bode.csv"
    assert analyze("--bode", str(path)).returncode == 0
    freq = np.loadtxt(path, delimiter=",", skiprows=1, usecols=0)
    assert len(freq) == 400 and freq[0] == pytest.approx(0.1) and freq[-1] == pytest.approx(100.0)


@pytest.mark.parametrize("name", list(PARAMETER_SETS))
def test_fmu_calculated_parameters_match_analyze(quarter_car_fmu, name):
    params = PARAMETER_SETS[name]
    j = analyze_json(params)
    slave = drive.Slave(quarter_car_fmu)
    try:
        fmu = drive.initialize(slave, params)
        names = ["body_freq_hz", "wheel_freq_hz", "body_damping_ratio", "wheel_damping_ratio"]
        got = fmu.getReal(slave.refs(names))
    finally:
        slave.close()
    body, wheel = j["modes"]
    want = [body["natural_frequency_hz"], wheel["natural_frequency_hz"], body["damping_ratio"], wheel["damping_ratio"]]
    assert got == pytest.approx(want, rel=1e-12)


def test_calculated_parameters_are_initial_unknowns(quarter_car_description):
    names = {u.variable.name for u in quarter_car_description.initialUnknowns}
    assert {"body_freq_hz", "wheel_freq_hz", "body_damping_ratio", "wheel_damping_ratio"} <= names


@pytest.mark.parametrize("args,message", [
    (["--param", "Xs=1"], 'unknown parameter "Xs"'),
    (["--param", "Ms=heavy"], '"heavy" is not a finite number'),
    (["--param", "Ms"], "expected NAME=VALUE"),
    (["--param", "Ks=0"], "Ks = 0 is not physical"),
    (["--param", "Bs=-3"], "Bs = -3 is not physical"),
    (["--param", "Mu=nan"], "is not a finite number"),
    (["--points", "50"], "need --bode"),
    (["--bode", "x.csv", "--points", "1"], "is not an integer >= 2"),
    (["--bode", "x.csv", "--fmin", "10", "--fmax", "1"], "0 < fmin < fmax"),
    (["--bode"], "--bode needs a value"),
    (["--frobnicate", "1"], 'unknown argument "--frobnicate"'),
])
def test_bad_arguments_exit_2_and_write_nothing(tmp_path, args, message):
    args = [a.replace("x.csv", str(tmp_path / "x.csv")) for a in args]
    run = subprocess.run([str(SUSPENSION), "analyze", *args, "--json"], capture_output=True, text=True, cwd=tmp_path)
    assert run.returncode == 2
    assert run.stdout == ""
    assert message in run.stderr and len(run.stderr.strip().splitlines()) == 1, run.stderr
    assert list(tmp_path.iterdir()) == []


def test_text_report_is_readable():
    run = analyze("--param", "Ms=300")
    assert run.returncode == 0
    for text in ["Ms = 300", "body bounce", "wheel hop", "asymptotically stable", "rank 4/4",
                 "controllable", "observable", "zs/zr:", "num: ", "static deflection"]:
        assert text in run.stdout, text


@pytest.mark.slow
def test_plot_bode_writes_a_png(tmp_path):
    csv_path, json_path, png = tmp_path / "b.csv", tmp_path / "a.json", tmp_path / "b.png"
    run = analyze("--json", "--bode", str(csv_path))
    json_path.write_text(run.stdout)
    plot = subprocess.run([str(ROOT / "scripts" / "plot-bode"), str(csv_path), str(json_path), str(png)],
                          capture_output=True, text=True)
    assert plot.returncode == 0, plot.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 20000
    bad = subprocess.run([str(ROOT / "scripts" / "plot-bode"), str(json_path), str(json_path), str(png)],
                         capture_output=True, text=True)
    assert bad.returncode != 0 and "plot-bode:" in bad.stderr
