"""An independent reference for the quarter car: the equations of motion in physical
states (zs, zu, vs, vu), stepped exactly with scipy.linalg.expm.

Nothing here is shared with the Rust code: the state choice differs (the FMU uses
w = vu - (Bt/Mu) zr), and the tire damper's impulse at a road jump is applied
explicitly."""

import numpy as np
import scipy.linalg

DEFAULTS = dict(Ms=250.0, Mu=35.0, Ks=16000.0, Bs=1500.0, Kt=160000.0, Bt=0.0)
OUTPUTS = ["zs", "zu", "vs", "vu", "acc_s", "acc_u", "susp_defl", "tire_defl", "susp_force", "tire_force"]


def matrices(p):
    """x' = A x + B [zr, Fa, zr_dot] for x = (zs, zu, vs, vu)."""
    Ms, Mu, Ks, Bs, Kt, Bt = (p[k] for k in ("Ms", "Mu", "Ks", "Bs", "Kt", "Bt"))
    A = np.array([
        [0, 0, 1, 0],
        [0, 0, 0, 1],
        [-Ks / Ms, Ks / Ms, -Bs / Ms, Bs / Ms],
        [Ks / Mu, -(Ks + Kt) / Mu, Bs / Mu, -(Bs + Bt) / Mu],
    ])
    B = np.array([
        [0, 0, 0],
        [0, 0, 0],
        [0, 1 / Ms, 0],
        [Kt / Mu, -1 / Mu, Bt / Mu],
    ])
    return A, B


def outputs(p, x, zr, fa, zr_dot=0.0):
    Ms, Mu, Ks, Bs, Kt, Bt = (p[k] for k in ("Ms", "Mu", "Ks", "Bs", "Kt", "Bt"))
    zs, zu, vs, vu = x
    susp_force = Ks * (zu - zs) + Bs * (vu - vs)
    tire_force = Kt * (zr - zu) + Bt * (zr_dot - vu)
    return dict(
        zs=zs, zu=zu, vs=vs, vu=vu,
        acc_s=(susp_force + fa) / Ms,
        acc_u=(tire_force - susp_force - fa) / Mu,
        susp_defl=zs - zu, tire_defl=zu - zr,
        susp_force=susp_force, tire_force=tire_force,
    )


def step_matrices(A, B, h):
    """Van Loan: x(h) = Phi x + G0 u0 + G1 u1 for u(s) = u0 + s u1."""
    n, m = B.shape
    M = np.zeros((n + 2 * m, n + 2 * m))
    M[:n, :n] = A
    M[:n, n:n + m] = B
    M[n:n + m, n + m:] = np.eye(m)
    E = scipy.linalg.expm(M * h)
    return E[:n, :n], E[:n, n:n + m], E[:n, n + m:]


def simulate(params, times, zr, fa=None, zr_slope=None, x0=(0.0, 0.0, 0.0, 0.0)):
    """Exact response on the grid `times` to inputs given at the grid points and held
    (zero-order hold) or ramped with `zr_slope` (first-order hold) over each step.
    Returns a dict of output arrays sampled at `times`, each output computed with
    the input value in force at the end of the step as the FMU reports it."""
    p = dict(DEFAULTS, **params)
    A, B = matrices(p)
    n = len(times)
    fa = np.zeros(n) if fa is None else np.asarray(fa, float)
    zr_slope = np.zeros(n) if zr_slope is None else np.asarray(zr_slope, float)
    x = np.array(x0, float)
    cache = {}
    out = {k: np.empty(n) for k in OUTPUTS}
    zr_prev = zr[0]
    for k in range(n):
        if k > 0:
            h = times[k] - times[k - 1]
            key = round(h, 15)
            if key not in cache:
                cache[key] = step_matrices(A, B, h)
            Phi, G0, G1 = cache[key]
            u0 = np.array([zr[k - 1], fa[k - 1], zr_slope[k - 1]])
            u1 = np.array([zr_slope[k - 1], 0.0, 0.0])
            x = Phi @ x + G0 @ u0 + G1 @ u1
            zr_end = zr[k - 1] + h * zr_slope[k - 1]
            y = outputs(p, x, zr_end, fa[k - 1], zr_slope[k - 1])
            zr_prev = zr_end
        else:
            y = outputs(p, x, zr[0], fa[0], zr_slope[0])
        for name in OUTPUTS:
            out[name][k] = y[name]
        # A road jump at this grid point passes through the tire damper as an impulse.
        if k + 1 < n:
            jump = zr[k] - zr_prev
            x[3] += p["Bt"] / p["Mu"] * jump
            zr_prev = zr[k]
    return out
