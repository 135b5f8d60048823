"""Issue 14, parts 1 and 2: the ISO 2631-1 Wk-weighted acceleration inside the FMUs
and the exact running statistics, against independent references:
- Wk written again here from the standard's factors as polynomials, realised by scipy
  (tf2ss) and fed by the body (or seat) acceleration of the plant written again here
  from its equations, stepped exactly with scipy.linalg.expm;
- magnitude and phase of the FMU's weighting (acc_s_wk over acc_s, from the FMU's
  own Jacobians under Model Exchange) at the standard's one-third-octave frequencies;
- with switched effects on, scipy's filter of the FMU's own acc_s sampled finely."""

import numpy as np
import pytest
import scipy.linalg
import scipy.signal

import manifest
from conftest import FMU_DIR
from drive import run_held
from test_random_road import DEFAULT, quarter_car, wk
from vehicle_reference import Vehicle


def wk_factors():
    """Wk's four factors from the standard, each as (numerator, denominator) in s."""
    w = lambda hz: 2 * np.pi * hz  # noqa: E731
    q = 1 / np.sqrt(2)
    w1, w2, w3, w4, w5, w6 = w(0.4), w(100), w(12.5), w(12.5), w(2.37), w(3.35)
    q4, q5, q6 = 0.63, 0.91, 0.91
    return [([1, 0, 0], [1, w1 / q, w1 ** 2]),                        # high pass at f1
            ([w2 ** 2], [1, w2 / q, w2 ** 2]),                        # low pass at f2
            ([w4 ** 2 / w3, w4 ** 2], [1, w4 / q4, w4 ** 2]),         # a-v transition
            ([1, w5 / q5, w5 ** 2], [1, w6 / q6, w6 ** 2])]           # upward step


def wk_polynomials():
    """Wk = N(s)/D(s), multiplied out from the factors."""
    num, den = [1.0], [1.0]
    for n, d in wk_factors():
        num, den = np.polymul(num, n), np.polymul(den, d)
    return num, den


def wk_state_space():
    """The factors realised one by one by scipy and put in series (a companion form of
    the whole eighth-order polynomial would be too ill-conditioned for 1e-10)."""
    a, b, c, d = np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.eye(1)
    for n, den in wk_factors():
        a2, b2, c2, d2 = scipy.signal.tf2ss(n, den)
        a = np.block([[a, np.zeros((a.shape[0], a2.shape[0]))], [b2 @ c, a2]])
        b = np.vstack([b, b2 @ d])
        c = np.hstack([d2 @ c, c2])
        d = d2 @ d
    return a, b, c, d


def test_the_realised_factors_are_the_standards_weighting():
    num, den = wk_polynomials()
    a, b, c, d = wk_state_space()
    for f in (0.3, 1.0, 6.3, 40.0):
        s = 2j * np.pi * f
        assert np.polyval(num, s) / np.polyval(den, s) == pytest.approx(wk(f), rel=1e-12)
        response = (c @ np.linalg.solve(s * np.eye(8) - a, b) + d).item()
        assert response == pytest.approx(wk(f), rel=1e-12)


def weighted_reference(a, b, c_acc, d_acc, times, u):
    """The plant x' = A x + B u with acc = c x + d u fed into Wk, inputs held over each
    step (u[k] over [t_k, t_k+1]); the weighted acceleration at the grid points."""
    aw, bw, cw, dw = wk_state_space()
    assert np.all(dw == 0)
    n, nw, m = a.shape[0], aw.shape[0], b.shape[1]
    big_a = np.block([[a, np.zeros((n, nw))], [bw @ c_acc[None, :], aw]])
    big_b = np.vstack([b, bw @ d_acc[None, :]])
    x = np.zeros(n + nw)
    out = [0.0]
    cache = {}
    for k in range(len(times) - 1):
        h = times[k + 1] - times[k]
        key = round(h, 15)
        if key not in cache:
            m_ = np.zeros((n + nw + m, n + nw + m))
            m_[:n + nw, :n + nw] = big_a * h
            m_[:n + nw, n + nw:] = big_b * h
            e = scipy.linalg.expm(m_)
            cache[key] = (e[:n + nw, :n + nw], e[:n + nw, n + nw:])
        phi, gamma = cache[key]
        x = phi @ x + gamma @ u[k]
        out.append(float(cw[0] @ x[n:]))
    return np.array(out)


def random_inputs(times, count, seed, road=0.02, force=300.0):
    rng = np.random.default_rng(seed)
    zr = np.cumsum(rng.normal(0, road / 10, (len(times), count)), axis=0)
    fa = rng.normal(0, force, (len(times), count))
    return zr, fa


def test_quarter_car_wk_against_the_acceleration_fed_filter():
    times = np.concatenate([np.linspace(0, 2, 2001), 2 + np.cumsum(np.full(60, 0.0137))])
    zr, fa = random_inputs(times, 1, seed=3)
    a, b, rows = quarter_car(DEFAULT)
    ms = DEFAULT["Ms"]
    # Inputs (zr, Fa): the reference's b is the road's column; Fa pushes the body up.
    b2 = np.column_stack([b, [0, 1 / ms, 0, -1 / DEFAULT["Mu"]]])
    c_acc = rows["acc_s"]
    d_acc = np.array([0.0, 1 / ms])
    expected = weighted_reference(a, b2, c_acc, d_acc, times, np.column_stack([zr[:, 0], fa[:, 0]]))
    got = run_held(FMU_DIR / "QuarterCar.fmu", {}, times, {"zr": zr[:, 0], "Fa": fa[:, 0]},
                   ("acc_s_wk", "acc_s"))
    peak = np.abs(expected).max()
    assert peak > 0.5
    assert np.abs(got["acc_s_wk"] - expected).max() <= 1e-12 * peak
    # It weighs: different from the raw acceleration.
    assert np.abs(got["acc_s_wk"] - got["acc_s"]).max() > 0.1 * peak


@pytest.mark.parametrize("model", ["HalfCar", "FullCar"])
def test_vehicle_seat_wk_against_the_acceleration_fed_filter(model):
    ref = Vehicle(model, {})
    times = np.linspace(0, 1.5, 1501)
    zr, fa = random_inputs(times, ref.nc, seed=5)
    n, nc = ref.n, ref.nc
    x_seat, y_seat = ref.p["x_seat"], ref.p.get("y_seat", 0.0) if model == "FullCar" else 0.0
    # acc_seat = body point of the accelerations: rows of A and B (zr_dot columns unused).
    seat = np.zeros(n)
    seat[0], seat[1] = 1.0, -x_seat
    if ref.nb == 3:
        seat[2] = y_seat
    c_acc = seat @ ref.A[n:, :]
    d_acc = seat @ ref.B[n:, :2 * nc]
    u = np.column_stack([zr, fa])
    expected = weighted_reference(ref.A, ref.B[:, :2 * nc], c_acc, d_acc, times, u)
    inputs = {name: u[:, i] for i, name in enumerate(ref.inputs)}
    got = run_held(FMU_DIR / f"{model}.fmu", {}, times, inputs, ("acc_seat_wk",))
    peak = np.abs(expected).max()
    assert peak > 0.1
    assert np.abs(got["acc_seat_wk"] - expected).max() <= 1e-12 * peak


THIRD_OCTAVES = [0.1, 0.125, 0.16, 0.2, 0.25, 0.315, 0.4, 0.5, 0.63, 0.8, 1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0,
                 5.0, 6.3, 8.0, 10.0, 12.5, 16.0, 20.0, 25.0, 31.5, 40.0, 50.0, 63.0, 80.0, 100.0, 125.0, 160.0,
                 200.0, 250.0, 315.0, 400.0]


@pytest.mark.parametrize("model,seat", [("QuarterCar", "acc_s"), ("FullCar", "acc_seat")])
def test_wk_magnitude_and_phase_at_the_one_third_octaves(model, seat):
    """The FMU's own Jacobians (fmi2GetDirectionalDerivative under Model Exchange) give
    the frequency responses of the weighted and the raw acceleration to the first
    road input; their ratio is Wk, at the standard's one-third-octave frequencies
    (nominal values rounded: the exact ones are 10^(k/10))."""
    from test_directional_derivatives import derivative_names, jacobian, model_exchange, names, state_names
    slave = model_exchange(model)
    try:
        d = slave.description
        states, derivatives = state_names(d), derivative_names(d)
        road = names(d, "input")[0]
        outputs = [f"{seat}_wk", seat]
        a = jacobian(slave.fmu, slave, derivatives, states)
        b = jacobian(slave.fmu, slave, derivatives, [road])
        c = jacobian(slave.fmu, slave, outputs, states)
        dd = jacobian(slave.fmu, slave, outputs, [road])
    finally:
        slave.close()
    assert len(states) > 8 and np.all(dd[0] == 0), "the weighted output has no feedthrough"
    exact = 10 ** (np.round(10 * np.log10(THIRD_OCTAVES)) / 10)
    for f in exact:
        s = 2j * np.pi * f
        h = c @ np.linalg.solve(s * np.eye(len(states)) - a, b) + dd
        ratio = h[0, 0] / h[1, 0]
        expected = wk(f)
        assert abs(ratio) == pytest.approx(abs(expected), rel=1e-9), f
        difference = np.degrees(np.angle(ratio / expected))
        assert abs(difference) < 1e-7, f


def test_with_lift_off_the_weighting_follows_the_switched_acceleration():
    """Tire lift-off and a two-rate damper on a big bump: acc_s is continuous with
    kinks, so Wk applied by scipy to acc_s sampled every 0.1 ms agrees closely."""
    h = 1e-4
    times = np.arange(0, 1.2 + h / 2, h)
    zr = np.where((times > 0.1) & (times < 0.16), 0.08 * np.sin(np.pi * (times - 0.1) / 0.06), 0.0)
    params = {"tire_lift_off": True, "two_rate_damper": True}
    got = run_held(FMU_DIR / "QuarterCar.fmu", params, times, {"zr": zr}, ("acc_s_wk", "acc_s", "contact"))
    assert got["contact"].min() == 0.0, "the wheel must fly for this test to mean anything"
    aw, bw, cw, dw = wk_state_space()
    system = scipy.signal.StateSpace(aw, bw, cw, dw)
    _, filtered, _ = scipy.signal.lsim(system, got["acc_s"], times, interp=True)
    peak = np.abs(filtered).max()
    assert np.abs(got["acc_s_wk"] - filtered).max() <= 1e-5 * peak


# Part 2: the running statistics.

def augmented(a, b, c_acc, d_acc):
    """The plant with Wk fed by its acceleration: (A, B) over (x, x_w)."""
    aw, bw, cw, _ = wk_state_space()
    n, nw = a.shape[0], aw.shape[0]
    big_a = np.block([[a, np.zeros((n, nw))], [bw @ c_acc[None, :], aw]])
    big_b = np.vstack([b, bw @ d_acc[None, :]])
    weighted = np.concatenate([np.zeros(n), cw[0]])
    return big_a, big_b, weighted


def dense_statistics(big_a, big_b, rows, times, u, per_step=64):
    """RMS by Simpson's rule and the sampled maximum of y = c x + d u, the inputs held
    over each step, from `per_step` exact sub-steps per step; at every grid point."""
    n, m = big_a.shape[0], big_b.shape[1]
    x = np.zeros(n)
    integral = {k: 0.0 for k in rows}
    peak = {k: 0.0 for k in rows}
    out = {k: [(0.0, 0.0)] for k in rows}
    cache = {}
    for k in range(len(times) - 1):
        h = (times[k + 1] - times[k]) / per_step
        key = round(h, 15)
        if key not in cache:
            mm = np.zeros((n + m, n + m))
            mm[:n, :n], mm[:n, n:] = big_a * h, big_b * h
            e = scipy.linalg.expm(mm)
            cache[key] = (e[:n, :n], e[:n, n:])
        phi, gamma = cache[key]
        samples = {name: [] for name in rows}
        for j in range(per_step + 1):
            for name, (c, d) in rows.items():
                samples[name].append(c @ x + d @ u[k])
            if j < per_step:
                x = phi @ x + gamma @ u[k]
        for name, ys in samples.items():
            ys = np.array(ys)
            weights = np.ones(per_step + 1)
            weights[1:-1:2], weights[2:-1:2] = 4, 2
            integral[name] += h / 3 * weights @ ys ** 2
            peak[name] = max(peak[name], np.abs(ys).max())
            out[name].append((np.sqrt(integral[name] / (times[k + 1] - times[0])), peak[name]))
    return {name: np.array(v) for name, v in out.items()}


def quarter_car_with_wk():
    a, b, rows = quarter_car(DEFAULT)
    ms, mu, kt = DEFAULT["Ms"], DEFAULT["Mu"], DEFAULT["Kt"]
    b2 = np.column_stack([b, [0, 1 / ms, 0, -1 / mu]])
    big_a, big_b, weighted = augmented(a, b2, rows["acc_s"], np.array([0.0, 1 / ms]))
    pad = lambda row: np.concatenate([row, np.zeros(8)])  # noqa: E731
    outputs = {"acc_s_wk": (weighted, np.zeros(2)),
               "tire_force": (pad([0, 0, -kt, 0]), np.array([kt, 0.0])),
               "susp_defl": (pad([1, 0, -1, 0]), np.zeros(2))}
    return big_a, big_b, outputs


STATISTICS = ["rms_acc_s_wk", "max_acc_s_wk", "rms_tire_force", "rms_susp_defl", "max_susp_defl"]


def test_quarter_car_statistics_against_a_fine_quadrature():
    times = np.arange(0, 1.5 + 1e-9, 2e-3)
    zr, fa = random_inputs(times, 1, seed=8)
    u = np.column_stack([zr[:, 0], fa[:, 0]])
    got = run_held(FMU_DIR / "QuarterCar.fmu", {}, times, {"zr": zr[:, 0], "Fa": fa[:, 0]}, STATISTICS)
    big_a, big_b, outputs = quarter_car_with_wk()
    expected = dense_statistics(big_a, big_b, outputs, times, u)
    for name, values in expected.items():
        rms, peak = values[:, 0], values[:, 1]
        assert rms[-1] > 0 and peak[-1] > 0, name
        assert got[f"rms_{name}"][0] == 0.0
        # Compared as integrals (rms^2 times the elapsed time): early RMS values divide
        # by a short time.
        elapsed = times - times[0]
        integral, want = got[f"rms_{name}"] ** 2 * elapsed, rms ** 2 * elapsed
        assert np.abs(integral - want).max() <= 1e-9 * want[-1], name
        if f"max_{name}" in got:
            # The sampled maximum can only miss the peak by a little.
            error = got[f"max_{name}"][1:] - peak[1:]
            assert error.min() >= -1e-12 * peak[-1] and error.max() <= 1e-6 * peak[-1], name


def test_statistics_do_not_depend_on_the_step_size():
    """The same road held over 10 ms, stepped at 10 ms and at 1 ms: the statistics at
    the common points agree to rounding."""
    coarse = np.arange(0, 1.0 + 1e-9, 1e-2)
    fine = np.arange(0, 1.0 + 1e-9, 1e-3)
    zr, fa = random_inputs(coarse, 1, seed=9)
    hold = lambda v: np.repeat(v[:, 0], 10)[:len(fine)]  # noqa: E731
    a = run_held(FMU_DIR / "QuarterCar.fmu", {}, coarse, {"zr": zr[:, 0], "Fa": fa[:, 0]}, STATISTICS)
    b = run_held(FMU_DIR / "QuarterCar.fmu", {}, fine, {"zr": hold(zr), "Fa": hold(fa)}, STATISTICS)
    for name in STATISTICS:
        assert np.abs(a[name] - b[name][::10]).max() <= 1e-10 * a[name].max(), name


def test_with_lift_off_the_statistics_do_not_depend_on_the_step_size():
    """The wheel flies over a bump: the statistics over steps of 5 ms with the switches
    inside them equal those over 0.1 ms steps under the same held road, and the
    trapezoidal rule over a fine run's own outputs."""
    h = 1e-4
    fine = np.arange(0, 1.0 + h / 2, h)
    zr = np.where((fine > 0.1) & (fine < 0.16), 0.08 * np.sin(np.pi * (fine - 0.1) / 0.06), 0.0)
    params = {"tire_lift_off": True, "two_rate_damper": True, "end_stops": True, "bump_clearance": 0.03}
    names = STATISTICS + ["acc_s_wk", "tire_force", "susp_defl", "contact"]
    a = run_held(FMU_DIR / "QuarterCar.fmu", params, fine, {"zr": zr}, names)
    assert a["contact"].min() == 0.0
    coarse = fine[::50]
    b = run_held(FMU_DIR / "QuarterCar.fmu", params, coarse, {"zr": zr[::50]}, names)
    # The coarse run holds zr over 5 ms: compare it with a fine run holding the same.
    held = np.repeat(zr[::50], 50)[:len(fine)]
    c = run_held(FMU_DIR / "QuarterCar.fmu", params, fine, {"zr": held}, names)
    for name in STATISTICS:
        assert np.abs(b[name] - c[name][::50]).max() <= 1e-9 * b[name].max(), name
    # The trapezoidal rule over the fine run's outputs at 0.1 ms, for the outputs
    # without feedthrough (the samples of tire_force are left limits of a held input).
    for name in ("acc_s_wk", "susp_defl"):
        y = a[name]
        trapezoid = np.sum((y[1:] ** 2 + y[:-1] ** 2) / 2) * h
        assert a[f"rms_{name}"][-1] == pytest.approx(np.sqrt(trapezoid / fine[-1]), rel=2e-5), name


def test_statistics_travel_in_the_fmu_state():
    import drive
    slave = drive.Slave(str(FMU_DIR / "QuarterCar.fmu"))
    try:
        drive.initialize(slave)
        fmu = slave.fmu
        refs = slave.refs(STATISTICS)
        messages = slave.messages
        road = slave.refs(["zr"])
        t = 0.0
        for k in range(300):
            fmu.setReal(road, [0.02 * np.sin(9 * t)])
            fmu.doStep(t, 1e-3)
            t += 1e-3
        state = fmu.getFMUstate()
        blob = fmu.serializeFMUstate(state)
        saved_t = t

        def go_on(t):
            for k in range(200):
                fmu.setReal(road, [0.02 * np.sin(9 * t)])
                fmu.doStep(t, 1e-3)
                t += 1e-3
            return fmu.getReal(refs)

        first = go_on(t)
        assert not messages, messages
        fmu.setFMUstate(state)
        assert go_on(saved_t) == first
        restored = fmu.deSerializeFMUstate(blob)
        fmu.setFMUstate(restored)
        assert go_on(saved_t) == first
        fmu.freeFMUstate(restored)
        assert all(v > 0 for v in first)
        fmu.freeFMUstate(state)
    finally:
        slave.close()


@pytest.mark.parametrize("fmi_version", ["2.0", "3.0"])
def test_model_exchange_statistics_follow_the_integrator(fmi_version):
    """Under Model Exchange the statistics accumulate at each completed integrator step,
    exactly from the state the integrator reached: with CVode at rtol 1e-10 they agree
    with Co-Simulation's."""
    import fmpy
    path = str(FMU_DIR / ("fmi3" if fmi_version == "3.0" else "") / "QuarterCar.fmu")
    start = {"zs0": 0.02, "vu0": -0.3}
    cs = fmpy.simulate_fmu(path, stop_time=2.0, output_interval=1e-3, start_values=start, output=STATISTICS)
    me = fmpy.simulate_fmu(path, fmi_type="ModelExchange", stop_time=2.0, output_interval=1e-3,
                           relative_tolerance=1e-10, start_values=start, output=STATISTICS)
    for name in STATISTICS:
        assert me[name][-1] == pytest.approx(cs[name][-1], rel=1e-6), name


def test_full_car_statistics_against_a_fine_quadrature():
    ref = Vehicle("FullCar", {})
    times = np.arange(0, 1.0 + 1e-9, 2e-3)
    zr, fa = random_inputs(times, ref.nc, seed=12)
    n, nc = ref.n, ref.nc
    seat = np.zeros(n)
    seat[0], seat[1], seat[2] = 1.0, -ref.p["x_seat"], ref.p["y_seat"]
    big_a, big_b, weighted = augmented(ref.A, ref.B[:, :2 * nc], seat @ ref.A[n:, :], seat @ ref.B[n:, :2 * nc])
    outputs = {"acc_seat_wk": (weighted, np.zeros(2 * nc))}
    for i, (c, axle, x, y) in enumerate(ref.corners):
        kt = ref.corner_param("Kt", axle)
        tire = np.zeros(2 * n + 8)  # Bt = 0: no velocity terms
        tire[ref.nb + i] = -kt
        d = np.zeros(2 * nc)
        d[i] = kt
        outputs[f"tire_force_{c}"] = (tire, d)
        defl = np.zeros(2 * n + 8)
        defl[0], defl[1] = 1.0, -x
        defl[2] = y
        defl[ref.nb + i] = -1.0
        outputs[f"susp_defl_{c}"] = (defl, np.zeros(2 * nc))
    u = np.column_stack([zr, fa])
    expected = dense_statistics(big_a, big_b, outputs, times, u, per_step=64)
    names = [f"{kind}_{name}" for name in outputs for kind in ("rms", "max")
             if kind == "rms" or not name.startswith("tire")]
    inputs = {name: u[:, i] for i, name in enumerate(ref.inputs)}
    got = run_held(FMU_DIR / "FullCar.fmu", {}, times, inputs, names)
    elapsed = times - times[0]
    for name, values in expected.items():
        integral, want = got[f"rms_{name}"] ** 2 * elapsed, values[:, 0] ** 2 * elapsed
        assert np.abs(integral - want).max() <= 1e-9 * want[-1], name
        if f"max_{name}" in got:
            error = got[f"max_{name}"][1:] - values[1:, 1]
            assert error.min() >= -1e-12 * values[-1, 1] and error.max() <= 1e-5 * values[-1, 1], name


def test_statistics_of_a_plant_held_at_rest():
    """At rest the RMS and the maximum of an output are its magnitude. An output that is
    a small difference of large terms (the tire force, Kt (zr - zu) with zr = zu)
    comes out at its terms' size times sqrt(eps), the limit of a quadratic form: the
    README says so."""
    zr, fa, kt = 0.02, 150.0, DEFAULT["Kt"]
    times = np.arange(0, 2.0 + 1e-9, 0.1)
    got = run_held(FMU_DIR / "QuarterCar.fmu", {"start_in_equilibrium": True}, times,
                   {"zr": np.full(len(times), zr), "Fa": np.full(len(times), fa)},
                   STATISTICS + ["susp_defl", "tire_force"])
    deflection = abs(got["susp_defl"][-1])
    assert deflection == pytest.approx(fa / DEFAULT["Ks"], rel=1e-12)
    assert got["rms_susp_defl"][-1] == pytest.approx(deflection, rel=1e-7)
    assert got["max_susp_defl"][-1] == pytest.approx(deflection, rel=1e-12)
    assert abs(got["tire_force"][-1]) <= 1e-9 * kt * zr
    assert got["rms_tire_force"][-1] <= 1e-7 * kt * zr
    assert got["rms_acc_s_wk"][-1] <= 1e-7 and got["max_acc_s_wk"][-1] <= 1e-12


@pytest.mark.parametrize("model", ["QuarterCar", "FullCar"])
def test_statistics_read_every_step_equal_those_read_once(model):
    """Issue 16, then 28: each step adds its share at once, through the low-rank
    factors of its length's integrals, whether or not anybody reads the figures in
    between. Reading every step and reading only at the end agree to the last bit over
    2,000 steps."""
    import drive

    def final(read_every_step):
        slave = drive.Slave(str(FMU_DIR / f"{model}.fmu"))
        try:
            drive.initialize(slave)
            fmu = slave.fmu
            names = [v.name for v in slave.description.modelVariables
                     if v.causality == "output" and v.name.startswith(("rms_", "max_"))]
            refs = slave.refs(names)
            road = slave.refs([next(v.name for v in slave.description.modelVariables
                                    if v.causality == "input")])
            t = 0.0
            for k in range(2000):
                fmu.setReal(road, [0.02 * np.sin(9 * t) + 0.005 * np.sin(61 * t)])
                fmu.doStep(t, 1e-3)
                t += 1e-3
                if read_every_step:
                    fmu.getReal(refs)
            assert not slave.messages, slave.messages
            return dict(zip(names, fmu.getReal(refs)))
        finally:
            slave.close()

    every, once = final(True), final(False)
    assert len(every) >= 5
    for name, value in every.items():
        assert value > 0, name
        assert value == once[name], (name, value, once[name])


def rollback_inputs(slave):
    """The inputs a rollback test drives (not the damper commands), and a road for
    each: smooth, with a bump, so that the statistics and peaks move."""
    names = [v.name for v in slave.description.modelVariables
             if v.causality == "input" and not v.name.startswith("Bs_cmd")]
    return slave.refs(names), lambda t: [0.02 * np.sin((9 + 2 * k) * t) + 0.01 * np.exp(-((t - 0.25) / 0.02) ** 2)
                                         for k in range(len(names))]


@pytest.mark.parametrize("read_every_step", [True, False], ids=["read-every-step", "read-at-the-end"])
@pytest.mark.parametrize("model", manifest.models(switch="statistics"))
def test_rollback_continues_bit_for_bit(model, read_every_step):
    """Issue 28: 600 steps, fmi2GetFMUstate, 100 steps, fmi2SetFMUstate, the same 100
    steps again: every output, the statistics included, bit-identical; and the same
    through a serialized state in another instance. Two step sizes alternate, 300 steps
    each before the state is taken: past the 256 a length takes by its Taylor series,
    so both paths and the switch between them are in the run."""
    import drive
    fmu_path = str(FMU_DIR / f"{model}.fmu")
    first, other = drive.Slave(fmu_path), drive.Slave(fmu_path)
    try:
        outputs = [v.name for v in first.description.modelVariables if v.causality == "output"]
        refs = first.refs(outputs)
        inputs, road = rollback_inputs(first)
        sizes = (1e-3, 2e-3)

        def steps(slave, t, count, k0):
            seen = []
            for k in range(k0, k0 + count):
                h = sizes[k % 2]
                slave.fmu.setReal(inputs, road(t))
                slave.fmu.doStep(t, h)
                t += h
                if read_every_step or k == k0 + count - 1:
                    seen.append(slave.fmu.getReal(refs))
            return t, seen

        drive.initialize(first)
        t, _ = steps(first, 0.0, 600, 0)
        state = first.fmu.getFMUstate()
        blob = first.fmu.serializeFMUstate(state)
        _, once = steps(first, t, 100, 600)
        first.fmu.setFMUstate(state)
        _, again = steps(first, t, 100, 600)
        assert again == once
        drive.initialize(other)
        restored = other.fmu.deSerializeFMUstate(blob)
        other.fmu.setFMUstate(restored)
        _, elsewhere = steps(other, t, 100, 600)
        assert elsewhere == once
        statistics = [outputs.index(s["name"]) for s in manifest.MODELS[model]["statistics"]]
        assert all(once[-1][i] > 0 for i in statistics)
        assert not first.messages and not other.messages, first.messages + other.messages
        other.fmu.freeFMUstate(restored)
        first.fmu.freeFMUstate(state)
    finally:
        first.close()
        other.close()


@pytest.mark.parametrize("model", manifest.models(switch="statistics"))
def test_statistics_switched_off_leave_every_other_output_unchanged(model):
    """Issue 16: with the Boolean parameter statistics off the rms_* and max_* outputs
    stay 0 and every other output is bit-identical to a run with them on."""
    from fmpy import read_model_description
    path = FMU_DIR / f"{model}.fmu"
    variables = read_model_description(str(path)).modelVariables
    outputs = [v.name for v in variables if v.causality == "output"]
    inputs = [v.name for v in variables if v.causality == "input" and not v.name.startswith("Bs_cmd")]
    statistics = [s["name"] for s in manifest.MODELS[model]["statistics"]]
    assert statistics and set(statistics) <= set(outputs)
    grid = np.arange(0, 0.5 + 1e-9, 1e-3)
    rng = np.random.default_rng(16)
    drive_inputs = {name: np.cumsum(rng.normal(0, 1e-3, len(grid))) for name in inputs}
    on = run_held(path, {}, grid, drive_inputs, outputs)
    off = run_held(path, {manifest.MODELS[model]["switches"]["statistics"]: False}, grid, drive_inputs, outputs)
    for name in outputs:
        if name in statistics:
            assert on[name][-1] > 0, name
            assert np.all(off[name] == 0.0), name
        else:
            assert np.array_equal(on[name], off[name]), name


def test_a_step_too_long_for_the_maxima_is_refused_naming_the_way_out():
    """Issue 28: the running maxima resolve the plant's fastest time scale, so a step
    spanning more than their bound of them is refused at once, saying what to change,
    never searched for minutes; with statistics off the same step is taken."""
    import drive
    from fmpy.fmi1 import FMICallException
    fmu_path = str(FMU_DIR / "QuarterCar.fmu")
    for statistics, long_step_ok in ((True, False), (False, True)):
        slave = drive.Slave(fmu_path)
        try:
            drive.initialize(slave, {"statistics": statistics})
            fmu = slave.fmu
            fmu.setReal(slave.refs(["zr"]), [0.01])
            fmu.doStep(0.0, 0.1)
            if long_step_ok:
                fmu.doStep(0.1, 60.0)
                assert all(np.isfinite(fmu.getReal(slave.refs(["zs", "zu", "tire_force"]))))
                assert not slave.messages, slave.messages
            else:
                with pytest.raises(FMICallException):
                    fmu.doStep(0.1, 60.0)
                message = slave.messages[-1][2]
                assert "time scales" in message and "statistics = false" in message, message
        finally:
            slave.close()


@pytest.mark.parametrize("model", manifest.models(switch="comfort_filter"))
def test_comfort_filter_switched_off_holds_it_at_rest_and_changes_nothing_else(model):
    """Issue 28: with the Boolean parameter comfort_filter off the Wk states stay 0, and
    so do the comfort figure and its statistics; every other output is bit-identical to
    a run with the filter on (the filter is driven by the plant and never feeds back)."""
    from fmpy import read_model_description
    path = FMU_DIR / f"{model}.fmu"
    variables = read_model_description(str(path)).modelVariables
    outputs = [v.name for v in variables if v.causality == "output"]
    filter_states = [s for s in manifest.states(model) if s.startswith("x_wk")]
    assert len(filter_states) == 8
    comfort = [n for n in outputs if n.endswith("_wk")]
    comfort += [s["name"] for s in manifest.MODELS[model]["statistics"] if s["of"] in comfort]
    inputs = [v.name for v in variables if v.causality == "input" and not v.name.startswith("Bs_cmd")]
    grid = np.arange(0, 0.5 + 1e-9, 1e-3)
    rng = np.random.default_rng(28)
    drive_inputs = {name: np.cumsum(rng.normal(0, 1e-3, len(grid))) for name in inputs}
    watched = outputs + filter_states
    on = run_held(path, {}, grid, drive_inputs, watched)
    off = run_held(path, {manifest.MODELS[model]["switches"]["comfort_filter"]: False}, grid, drive_inputs,
                   watched)
    for name in watched:
        if name in comfort or name in filter_states:
            assert np.any(on[name] != 0.0), name
            assert np.all(off[name] == 0.0), name
        else:
            assert np.array_equal(on[name], off[name]), name


def test_every_model_with_a_comfort_figure_can_switch_it_off():
    """A model whose table has the Wk states has the comfort_filter switch."""
    with_filter = [m for m in manifest.MODELS if any(s.startswith("x_wk") for s in manifest.states(m))]
    assert with_filter and set(with_filter) == set(manifest.models(switch="comfort_filter"))
