"""Issue 15, part 4: `suspension analyze --lqr` against scipy. The active quarter car
is written again here in the regulator's coordinates x = (susp_defl, vs, tire_defl,
vu); scipy.linalg.solve_continuous_are with the cross term gives P, the gains follow,
and numpy's eigenvalues of A - B K are the closed loop's. Controller.fmu's default
gains are the default regulator's, and bad weights are refused by name."""

import json
import subprocess

import fmpy
import numpy as np
import pytest
import scipy.linalg

from conftest import FMU_DIR, ROOT, SUSPENSION

CASES = [({}, {}),
         ({"Ms": 400.0, "Mu": 45.0, "Ks": 22000.0, "Bs": 900.0, "Kt": 190000.0, "Bt": 120.0},
          {"--q-travel": 3e3, "--q-tire": 4e5, "--r-force": 1e-7})]


def lqr(params, weights):
    args = [str(SUSPENSION), "analyze", "--lqr", "--json"]
    for k, v in params.items():
        args += ["--param", f"{k}={v}"]
    for k, v in weights.items():
        args += [k, repr(v)]
    return json.loads(subprocess.run(args, capture_output=True, text=True, check=True).stdout)


def problem(p, w):
    ms, mu, ks, bs, kt, bt = (p.get(k, d) for k, d in
                              (("Ms", 250.0), ("Mu", 35.0), ("Ks", 16000.0), ("Bs", 1500.0),
                               ("Kt", 160000.0), ("Bt", 0.0)))
    a = np.array([[0, 1, 0, -1],
                  [-ks / ms, -bs / ms, 0, bs / ms],
                  [0, 0, 0, 1],
                  [ks / mu, bs / mu, -kt / mu, -(bs + bt) / mu]])
    b = np.array([[0], [1 / ms], [0], [-1 / mu]])
    c = a[1]  # acc_s = c x + Fa / Ms
    q = np.outer(c, c) + np.diag([w.get("--q-travel", 1e4), 0, w.get("--q-tire", 1e5), 0])
    n = (c / ms)[:, None]
    r = np.array([[1 / ms ** 2 + w.get("--r-force", 1e-8)]])
    return a, b, q, n, r


@pytest.mark.parametrize("params,weights", CASES, ids=["defaults", "heavy-car"])
def test_gains_and_poles_against_scipy(params, weights):
    got = lqr(params, weights)
    a, b, q, n, r = problem(params, weights)
    assert np.allclose(got["A"], a, rtol=1e-15, atol=0)
    assert np.allclose(got["Q"], q, rtol=1e-13, atol=0)
    p = scipy.linalg.solve_continuous_are(a, b, q, r, s=n)
    k = np.linalg.solve(r, b.T @ p + n.T).ravel()
    assert np.allclose(got["P"], p, rtol=1e-9, atol=1e-12 * np.max(np.abs(p)))
    gains = [got["gains"][name] for name in ("K_susp_defl", "K_vs", "K_tire_defl", "K_vu")]
    assert np.allclose(gains, k, rtol=1e-9, atol=0)
    poles = np.sort_complex(np.linalg.eigvals(a - b @ k[None, :]))
    ours = np.sort_complex(np.array([complex(re, im) for re, im in got["closed_loop_eigenvalues"]]))
    assert np.allclose(ours, poles, rtol=1e-9)
    assert np.all(poles.real < 0)
    assert got["riccati_residual"] < 1e-10


def test_the_controllers_default_gains_are_the_default_regulator():
    gains = lqr({}, {})["gains"]
    description = fmpy.read_model_description(str(FMU_DIR / "Controller.fmu"))
    start = {v.name: float(v.start) for v in description.modelVariables if v.name in gains}
    for name, value in gains.items():
        assert start[name] == pytest.approx(value, rel=1e-12), name


@pytest.mark.parametrize("args,message", [
    (["--lqr", "--q-tire", "-1"], "--q-tire: -1 must be >= 0"),
    (["--q-tire", "3"], "--q-tire needs --lqr"),
    (["--lqr", "--model", "HalfCar"], "--lqr is for the QuarterCar"),
    (["--lqr", "--road", "iso:C", "--speed", "20"], "--lqr does not go with --road"),
    (["--lqr", "--param", "Ms=-3"], "Ms"),
])
def test_bad_arguments_are_refused_on_one_line(args, message):
    run = subprocess.run([str(SUSPENSION), "analyze", *args], capture_output=True, text=True)
    assert run.returncode == 2 and run.stdout == ""
    assert message in run.stderr and run.stderr.count("\n") == 1, run.stderr
