"""Issue 14, part 3 (QuarterCar so far): `suspension analyze --road iso:X --speed V`
against independent references:
- the classic closed forms for a quarter car on a white road velocity of intensity q
  (E[w(t) w(t + tau)] = q delta(tau)): E[(zs - zu)^2] = q (Ms + Mu) / (2 Bs), and
  E[zs''^2] = q/2 (Kt Bs / Ms^2 + Ks^2 (Ms + Mu) / (Ms^2 Bs)), both with Bt = 0;
- scipy's solve_continuous_lyapunov on the quarter car written again here from its
  equations;
- the frequency-domain integral of |H(j w)|^2 times the ISO 8608 road spectrum, with
  the ISO 2631-1 Wk weighting written again here from the standard's factors."""

import json
import subprocess

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.linalg import solve_continuous_lyapunov

from conftest import ROOT, SUSPENSION

DEFAULT = {"Ms": 250.0, "Mu": 35.0, "Ks": 16000.0, "Bs": 1500.0, "Kt": 160000.0}
N0 = 0.1


def analyze(*args):
    result = subprocess.run([str(SUSPENSION), "analyze", *args, "--json"], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def params_args(p):
    return [a for name, v in p.items() for a in ("--param", f"{name}={v}")]


def intensity(gd, speed):
    """q of the road velocity: its one-sided density 4 pi^2 Gd n0^2 V per Hz, halved."""
    return 2 * np.pi ** 2 * gd * N0 ** 2 * speed


CASES = [DEFAULT, {"Ms": 400.0, "Mu": 50.0, "Ks": 30000.0, "Bs": 900.0, "Kt": 250000.0}]


@pytest.mark.parametrize("p", CASES, ids=["default", "other"])
@pytest.mark.parametrize("road,speed", [("C", 20.0), ("B", 7.5), ("F", 31.0)])
def test_closed_forms_of_the_quarter_car(p, road, speed):
    out = analyze("--road", f"iso:{road}", "--speed", str(speed), *params_args(p))
    gd = 16e-6 * 4 ** "ABCDEFGH".index(road)
    q = intensity(gd, speed)
    assert out["road"]["velocity_intensity"] == pytest.approx(q, rel=1e-14)
    ms, mu, ks, bs, kt = (p[k] for k in ("Ms", "Mu", "Ks", "Bs", "Kt"))
    rattle = np.sqrt(q * (ms + mu) / (2 * bs))
    comfort = np.sqrt(q / 2 * (kt * bs / ms ** 2 + ks ** 2 * (ms + mu) / (ms ** 2 * bs)))
    assert out["rms"]["susp_defl"] == pytest.approx(rattle, rel=1e-10)
    assert out["rms"]["acc_s"] == pytest.approx(comfort, rel=1e-10)
    assert out["follows_the_road"] == ["zs", "zu"]


def quarter_car(p):
    """x = (zs, vs, zu, vu), input the road height; A and b written from the equations."""
    ms, mu, ks, bs, kt = (p[k] for k in ("Ms", "Mu", "Ks", "Bs", "Kt"))
    a = np.array([[0, 1, 0, 0],
                  [-ks / ms, -bs / ms, ks / ms, bs / ms],
                  [0, 0, 0, 1],
                  [ks / mu, bs / mu, -(ks + kt) / mu, -bs / mu]])
    b = np.array([0, 0, 0, kt / mu])
    rows = {"vs": [0, 1, 0, 0], "vu": [0, 0, 0, 1], "susp_defl": [1, 0, -1, 0],
            "susp_force": [-ks, -bs, ks, bs], "acc_s": list(a[1]), "acc_u": list(a[3])}
    # tire_defl = zu - zr and tire_force = kt (zr - zu) carry the road: in x~ = x - x_inf zr
    # with x_inf = (1, 0, 1, 0) they are zu~ and -kt zu~.
    rows["tire_defl"], rows["tire_force"] = [0, 0, 1, 0], [0, 0, -kt, 0]
    return a, b, {k: np.array(v, dtype=float) for k, v in rows.items()}


@pytest.mark.parametrize("p", CASES, ids=["default", "other"])
def test_against_scipy_lyapunov(p):
    out = analyze("--road", "iso:D", "--speed", "25", *params_args(p))
    q = intensity(1024e-6, 25.0)
    a, b, rows = quarter_car(p)
    x_inf = -np.linalg.solve(a, b)
    assert np.allclose(x_inf, [1, 0, 1, 0])
    covariance = solve_continuous_lyapunov(a, -q * np.outer(x_inf, x_inf))
    for name, row in rows.items():
        expected = np.sqrt(row @ covariance @ row)
        assert out["rms"][name] == pytest.approx(expected, rel=1e-9), name


def wk(f):
    """ISO 2631-1 Wk written from the standard's factors (s = j 2 pi f)."""
    s = 2j * np.pi * f
    w = lambda hz: 2 * np.pi * hz  # noqa: E731
    q = 1 / np.sqrt(2)
    h = s ** 2 / (s ** 2 + s * w(0.4) / q + w(0.4) ** 2) * w(100) ** 2 / (s ** 2 + s * w(100) / q + w(100) ** 2)
    h *= (1 + s / w(12.5)) / (1 + s / (w(12.5) * 0.63) + s ** 2 / w(12.5) ** 2)
    h *= (1 + s / (w(2.37) * 0.91) + s ** 2 / w(2.37) ** 2) / (1 + s / (w(3.35) * 0.91) + s ** 2 / w(3.35) ** 2) \
        * (w(2.37) / w(3.35)) ** 2
    return h


def test_the_wk_weighting_against_iso_8041():
    # ISO 8041's table of Wk: 1.054 at 6.3 Hz, 0.531 at 1 Hz ... (three decimals).
    assert abs(wk(6.3)) == pytest.approx(1.054, abs=5e-4)


@pytest.mark.parametrize("p", CASES, ids=["default", "other"])
def test_comfort_figure_against_the_frequency_domain(p):
    """sigma^2 = int |Wk H_acc|^2 G(f) df with the road height's one-sided density
    G(f) = Gd n0^2 V / f^2 (waviness 2), H_acc the body acceleration per road height."""
    gd, speed = 256e-6, 20.0
    out = analyze("--road", "iso:C", "--speed", str(speed), *params_args(p))
    a, b, rows = quarter_car(p)

    def h_acc(f):
        x = np.linalg.solve(2j * np.pi * f * np.eye(4) - a, b)
        return rows["acc_s"] @ x

    density = lambda f: gd * N0 ** 2 * speed / f ** 2  # noqa: E731

    def integral(weighted):
        def g(log_f):
            f = np.exp(log_f)
            h = h_acc(f) * (wk(f) if weighted else 1.0)
            return abs(h) ** 2 * density(f) * f
        return quad(g, np.log(1e-4), np.log(1e4), limit=2000, epsabs=0, epsrel=1e-12)[0]

    assert out["rms"]["acc_s"] == pytest.approx(np.sqrt(integral(False)), rel=1e-7)
    assert out["comfort"]["output"] == "acc_s" and out["comfort"]["weighting"] == "Wk"
    assert out["comfort"]["rms"] == pytest.approx(np.sqrt(integral(True)), rel=1e-7)
    assert out["comfort"]["rms"] < out["rms"]["acc_s"]


@pytest.mark.parametrize("args,message", [
    (["--road", "iso:Q", "--speed", "20"], "iso:A to iso:H"),
    (["--road", "iso:C"], "--road needs --speed"),
    (["--speed", "20"], "--speed needs --road"),
    (["--road", "iso:C", "--speed", "-3"], "must be > 0"),
    (["--road", "iso:C", "--speed", "fast"], "--speed"),
    (["--model", "Body", "--road", "iso:C", "--speed", "20"], "no road input"),
    (["--road", "iso:C", "--speed", "20", "--param", "Bs=-1"], "Bs"),
])
def test_bad_road_options_are_refused_in_one_line(args, message):
    result = subprocess.run([str(SUSPENSION), "analyze", *args], capture_output=True, text=True)
    assert result.returncode != 0 and message in result.stderr, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and result.stdout == ""


def test_a_decoupled_half_car_is_two_quarter_cars_in_the_frequency_domain():
    """With Iyy = Ms a b the axles decouple: each corner of the half car (frequency
    domain, the rear delayed) equals a quarter car with sprung mass Ms b/(a+b) at the
    front and Ms a/(a+b) at the rear (Lyapunov), and the closed form holds."""
    ms, a, b = 1200.0, 1.2, 1.4
    half = analyze("--model", "HalfCar", "--road", "iso:C", "--speed", "20", "--param", f"Iyy={ms * a * b}")
    q = intensity(256e-6, 20.0)
    for axle, share, mu, ks, bs, kt in [("f", b, 70.0, 36000.0, 3000.0, 320000.0),
                                         ("r", a, 70.0, 40000.0, 2800.0, 320000.0)]:
        body = ms * share / (a + b)
        quarter = analyze("--road", "iso:C", "--speed", "20",
                          *params_args({"Ms": body, "Mu": mu, "Ks": ks, "Bs": bs, "Kt": kt}))
        for name in ["susp_defl", "tire_defl", "vu", "acc_u", "susp_force", "tire_force"]:
            assert half["rms"][f"{name}_{axle}"] == pytest.approx(quarter["rms"][name], rel=1e-8), name
        assert half["rms"][f"susp_defl_{axle}"] == pytest.approx(np.sqrt(q * (body + mu) / (2 * bs)), rel=1e-8)
    assert half["method"]["rear_delay"] == pytest.approx((a + b) / 20.0)


def test_the_coupled_half_car_with_its_rear_delay_against_the_frequency_domain():
    """The default half car (coupled pitch and heave), its rear road the front's
    delayed by (a + b)/V: the variance integral written again here from the half
    car's equations, taken by 40-point Gauss-Legendre on pieces of a quarter of the
    delay's period up to 2 kHz (the delay makes the integrand oscillate), then on log f
    to 1 MHz. The project's figures are exact (Lyapunov equations along the delay)."""
    ms, iyy, a, b = 1200.0, 1800.0, 1.2, 1.4
    mu, ks_f, bs_f, ks_r, bs_r, kt = 70.0, 36000.0, 3000.0, 40000.0, 2800.0, 320000.0
    gd, speed = 256e-6, 20.0
    out = analyze("--model", "HalfCar", "--road", "iso:C", "--speed", str(speed))
    # q = (zs, pitch, zu_f, zu_r); pitch positive nose down: the body at x is zs - x pitch.
    g_f, g_r = np.array([-1.0, a, 1.0, 0.0]), np.array([-1.0, -b, 0.0, 1.0])  # wheel - body point
    m = np.diag([ms, iyy, mu, mu])
    k = ks_f * np.outer(g_f, g_f) + ks_r * np.outer(g_r, g_r) + np.diag([0, 0, kt, kt])
    c = bs_f * np.outer(g_f, g_f) + bs_r * np.outer(g_r, g_r)
    inputs = np.array([[0, 0, kt, 0], [0, 0, 0, kt]], dtype=float).T
    delay = (a + b) / speed
    # Each output as a row over q, and the power of j w it is multiplied by.
    outputs = {"pitch": (np.array([0.0, 1.0, 0.0, 0.0]), 0), "acc_s": (np.array([1.0, 0.0, 0.0, 0.0]), 2),
               "susp_defl_f": (-g_f, 0), "susp_defl_r": (-g_r, 0)}

    def density(f):
        w = 2 * np.pi * f
        x = np.linalg.solve((-w * w)[:, None, None] * m + (1j * w)[:, None, None] * c + k, inputs)
        for name, (row, power) in outputs.items():
            h = (1j * w)[:, None] ** power * (row @ x)
            yield name, abs(h[:, 0] + h[:, 1] * np.exp(-1j * w * delay)) ** 2 * gd * N0 ** 2 * speed / f ** 2

    nodes, weights = np.polynomial.legendre.leggauss(40)

    def rule(edges):
        lo, hi = edges[:-1, None], edges[1:, None]
        return ((lo + hi) / 2 + (hi - lo) / 2 * nodes).ravel(), ((hi - lo) / 2 * weights).ravel()

    f, wf = rule(np.arange(0, 2000 * 4 * delay + 1) / (4 * delay))
    log_f, wl = rule(np.linspace(np.log(f[-1]), np.log(1e6), 2001))
    linear, logarithmic = dict(density(f)), dict(density(np.exp(log_f)))
    for name in outputs:
        variance = linear[name] @ wf + logarithmic[name] @ (wl * np.exp(log_f))
        assert out["rms"][name] == pytest.approx(np.sqrt(variance), rel=1e-10), name
    assert out["method"] == {"name": "lyapunov with delays", "tracks": 1, "rear_delay": pytest.approx(delay)}


@pytest.mark.slow
def test_the_full_car_on_two_independent_tracks_heaves_and_pitches_as_the_half_car_over_root_two():
    """The default full car is symmetric left to right, so its heave and pitch follow the
    mean of the two tracks and its roll their difference. Two independent tracks of
    density G have a mean of density G / 2; the half car (both sides lumped, one track
    under both) sees G. So every heave and pitch figure of the full car is the half
    car's over sqrt(2); one track under both sides would give the half car's."""
    full = analyze("--model", "FullCar", "--road", "iso:C", "--speed", "20")
    half = analyze("--model", "HalfCar", "--road", "iso:C", "--speed", "20")
    assert full["method"]["tracks"] == 2 and half["method"]["tracks"] == 1
    for name in ["acc_s", "pitch", "pitch_rate", "pitch_acc"]:
        assert full["rms"][name] == pytest.approx(half["rms"][name] / np.sqrt(2), rel=1e-9), name
    assert full["rms"]["roll_rate"] > 0.1 * full["rms"]["pitch_rate"]  # the difference rolls it


@pytest.mark.slow
def test_a_long_run_through_the_fmu_agrees_within_its_statistical_error():
    """The QuarterCar FMU driven by a white road velocity: each 1 ms step the road
    ramps (fmi2SetRealInputDerivatives, stepped exactly) at a slope drawn with variance
    q / h, which is white noise of intensity q far below 1/h = 1000 Hz. The mean
    square of each output over 1000 s, in 50 batches of 20 s, against the Lyapunov
    figure: within four standard errors of the batch mean (estimated from the batches),
    and that error is small enough to mean something."""
    import drive
    from conftest import QUARTER_CAR_FMU

    q = intensity(256e-6, 20.0)
    exact = analyze("--road", "iso:C", "--speed", "20")["rms"]
    names = ["susp_defl", "acc_s", "vs"]
    h, steps, settle, batches = 1e-3, 1_005_000, 5_000, 50
    rng = np.random.default_rng(2024)
    slopes = rng.normal(0.0, np.sqrt(q / h), steps)
    slave = drive.Slave(str(QUARTER_CAR_FMU))
    try:
        fmu = drive.initialize(slave, {}, stop=steps * h)
        road, outputs = slave.refs(["zr"]), slave.refs(names)
        zr, rows = 0.0, np.empty((steps, len(names)))
        for k in range(steps):
            fmu.setReal(road, [zr])
            fmu.setRealInputDerivatives(road, [1], [slopes[k]])
            fmu.doStep(k * h, h)
            zr += slopes[k] * h
            rows[k] = fmu.getReal(outputs)
    finally:
        slave.close()
    for i, name in enumerate(names):
        squares = rows[settle:, i] ** 2
        means = squares.reshape(batches, -1).mean(axis=1)
        error = means.std(ddof=1) / np.sqrt(batches)
        expected = exact[name] ** 2
        assert error < 0.03 * expected, (name, error / expected)
        print(f"{name}: run {means.mean() / expected:.4f} of the Lyapunov mean square, standard error {error / expected:.4f}")
        assert abs(means.mean() - expected) < 4 * error, (name, means.mean() / expected, error / expected)
