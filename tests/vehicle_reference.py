"""An independent reference for HalfCar and FullCar: the equations of motion written out
force by force in physical states (positions q and velocities v), turned into
x' = A x + B u by evaluating them on unit vectors, and stepped exactly with
scipy.linalg.expm. Nothing is shared with the Rust code: no mass matrix is assembled,
the state is (q, v) rather than (q, v - beta u), and a road jump's impulse through a
tire damper is applied explicitly."""

import numpy as np
import scipy.linalg

HALF_DEFAULTS = dict(Ms=1200.0, Iyy=1800.0, a=1.2, b=1.4,
                     Mu_f=70.0, Ks_f=36000.0, Bs_f=3000.0, Kt_f=320000.0, Bt_f=0.0,
                     Mu_r=70.0, Ks_r=40000.0, Bs_r=2800.0, Kt_r=320000.0, Bt_r=0.0, x_seat=0.25)
FULL_DEFAULTS = dict(Ms=1200.0, Ixx=450.0, Iyy=1800.0, a=1.2, b=1.4, tw_f=1.5, tw_r=1.5,
                     Mu_f=35.0, Ks_f=18000.0, Bs_f=1500.0, Kt_f=160000.0, Bt_f=0.0, Karb_f=15000.0,
                     Mu_r=35.0, Ks_r=20000.0, Bs_r=1400.0, Kt_r=160000.0, Bt_r=0.0, Karb_r=5000.0,
                     x_seat=0.25, y_seat=0.37)


class Vehicle:
    """corners: list of (suffix, axle, x, y); body dofs: heave, pitch (and roll)."""

    def __init__(self, model, params):
        self.model = model
        if model == "HalfCar":
            self.p = dict(HALF_DEFAULTS, **params)
            p = self.p
            self.corners = [("f", "f", p["a"], 0.0), ("r", "r", -p["b"], 0.0)]
            self.body = ["zs", "pitch"]
        else:
            self.p = dict(FULL_DEFAULTS, **params)
            p = self.p
            self.corners = [("fl", "f", p["a"], p["tw_f"] / 2), ("fr", "f", p["a"], -p["tw_f"] / 2),
                            ("rl", "r", -p["b"], p["tw_r"] / 2), ("rr", "r", -p["b"], -p["tw_r"] / 2)]
            self.body = ["zs", "pitch", "roll"]
        self.nb = len(self.body)
        self.nc = len(self.corners)
        self.n = self.nb + self.nc  # degrees of freedom
        self.inputs = [f"zr_{c[0]}" for c in self.corners] + [f"Fa_{c[0]}" for c in self.corners]
        self.A, self.B = self._linearise()

    def corner_param(self, name, axle):
        return self.p[f"{name}_{axle}"]

    def body_point(self, q, x, y):
        z = q[0] - x * q[1]
        if self.nb == 3:
            z += y * q[2]
        return z

    def forces(self, q, v, zr, fa, zr_dot):
        """Suspension forces on the body (+ up) and tire forces on the wheels."""
        susp, tire = [], []
        for i, (c, axle, x, y) in enumerate(self.corners):
            zu, vu = q[self.nb + i], v[self.nb + i]
            zb, vb = self.body_point(q, x, y), self.body_point(v, x, y)
            ks, bs = self.corner_param("Ks", axle), self.corner_param("Bs", axle)
            kt, bt = self.corner_param("Kt", axle), self.corner_param("Bt", axle)
            susp.append(ks * (zu - zb) + bs * (vu - vb))
            tire.append(kt * (zr[i] - zu) + bt * (zr_dot[i] - vu))
        return susp, tire

    def accelerations(self, q, v, u):
        nc = self.nc
        zr, fa, zr_dot = u[:nc], u[nc:2 * nc], u[2 * nc:]
        susp, tire = self.forces(q, v, zr, fa, zr_dot)
        p = self.p
        acc = np.zeros(self.n)
        heave_force = pitch_moment = roll_moment = 0.0
        for i, (c, axle, x, y) in enumerate(self.corners):
            f_body = susp[i] + fa[i]
            heave_force += f_body
            pitch_moment += -x * f_body
            roll_moment += y * f_body
            acc[self.nb + i] = (tire[i] - f_body) / self.corner_param("Mu", axle)
        if self.nb == 3:
            for axle, left, right, tw in (("f", 0, 1, p["tw_f"]), ("r", 2, 3, p["tw_r"])):
                torque = p[f"Karb_{axle}"] * (q[2] - (q[3 + left] - q[3 + right]) / tw)
                roll_moment -= torque
                mu = self.corner_param("Mu", axle)
                acc[3 + left] += torque / tw / mu
                acc[3 + right] -= torque / tw / mu
            acc[2] = roll_moment / p["Ixx"]
        acc[0] = heave_force / p["Ms"]
        acc[1] = pitch_moment / p["Iyy"]
        return acc

    def _linearise(self):
        """x = (q, v), u = (zr, Fa, zr_dot): columns by unit vectors (the model is linear)."""
        n, m = self.n, 3 * self.nc
        A = np.zeros((2 * n, 2 * n))
        B = np.zeros((2 * n, m))
        for j in range(2 * n):
            x = np.zeros(2 * n)
            x[j] = 1.0
            A[:n, j] = x[n:]
            A[n:, j] = self.accelerations(x[:n], x[n:], np.zeros(m))
        for k in range(m):
            u = np.zeros(m)
            u[k] = 1.0
            B[n:, k] = self.accelerations(np.zeros(n), np.zeros(n), u)
        return A, B

    def outputs(self, x, u):
        n, nc = self.n, self.nc
        q, v = x[:n], x[n:]
        zr, fa, zr_dot = u[:nc], u[nc:2 * nc], u[2 * nc:]
        acc = self.accelerations(q, v, u)
        susp, tire = self.forces(q, v, zr, fa, zr_dot)
        y = {"zs": q[0], "pitch": q[1], "vs": v[0], "pitch_rate": v[1],
             "acc_s": acc[0], "pitch_acc": acc[1]}
        if self.nb == 3:
            y.update(roll=q[2], roll_rate=v[2], roll_acc=acc[2])
            y["acc_seat"] = self.body_point(acc, self.p["x_seat"], self.p["y_seat"])
        else:
            y["acc_seat"] = self.body_point(acc, self.p["x_seat"], 0.0)
        for i, (c, axle, x_, y_) in enumerate(self.corners):
            zu = q[self.nb + i]
            y.update({f"zu_{c}": zu, f"vu_{c}": v[self.nb + i], f"acc_u_{c}": acc[self.nb + i],
                      f"susp_defl_{c}": self.body_point(q, x_, y_) - zu, f"tire_defl_{c}": zu - zr[i],
                      f"susp_force_{c}": susp[i], f"tire_force_{c}": tire[i],
                      f"vs_{c}": self.body_point(v, x_, y_), f"acc_s_{c}": self.body_point(acc, x_, y_)})
        return y

    def simulate(self, times, zr, fa):
        """Exact response to zr[k], fa[k] (arrays of shape (len(times), corners)) held
        over each step; a road jump at a grid point passes through the tire damper as
        an impulse. Returns a dict of output arrays at the grid points."""
        n, nc = self.n, self.nc
        x = np.zeros(2 * n)
        cache = {}
        rows = []
        zr_prev = zr[0]
        for k in range(len(times)):
            if k > 0:
                h = times[k] - times[k - 1]
                key = round(h, 15)
                if key not in cache:
                    M = np.zeros((2 * n + 3 * nc, 2 * n + 3 * nc))
                    M[:2 * n, :2 * n] = self.A
                    M[:2 * n, 2 * n:] = self.B
                    E = scipy.linalg.expm(M * h)
                    cache[key] = E[:2 * n, :2 * n], E[:2 * n, 2 * n:]
                Phi, G = cache[key]
                u = np.concatenate([zr[k - 1], fa[k - 1], np.zeros(nc)])
                x = Phi @ x + G @ u
                rows.append(self.outputs(x, u))
                zr_prev = zr[k - 1]
            else:
                rows.append(self.outputs(x, np.concatenate([zr[0], fa[0], np.zeros(nc)])))
            if k + 1 < len(times):
                for i, (c, axle, _, _) in enumerate(self.corners):
                    jump = zr[k][i] - zr_prev[i]
                    x[n + self.nb + i] += self.corner_param("Bt", axle) / self.corner_param("Mu", axle) * jump
                zr_prev = zr[k]
        return {name: np.array([r[name] for r in rows]) for name in rows[0]}
