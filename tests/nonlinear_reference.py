"""An independent reference for the quarter car's nonlinear effects, written from the
equations on its documentation page (not from the Rust code): scipy's solve_ivp at
rtol 1e-12 with event functions, one segment per mode, the road held constant over
each communication step as the FMU holds it.

Displacements from static equilibrium, up positive, Bt = 0, Fa = 0:
    Ms zs'' = S,    Mu zu'' = T - load - S,    load = (Ms + Mu) g
    S = Ks c + B v + stop + friction,  c = zu - zs, v = zu' - zs' (compression)
    B = Bs while v >= 0, Bs_rebound while v < 0 (with two_rate_damper)
    stop = K_stop (c - bump) + B_stop v beyond the bump clearance,
           K_stop (c + rebound) + B_stop v beyond the rebound clearance
    T = load + Kt (zr - zu) on the ground; 0 in the air (with tire_lift_off): the
    wheel lifts off when T reaches 0 and lands when zu - zr reaches load / Kt.
    friction (F_strut): +-F while sliding (resisting v); stuck while |lambda| <= F,
    lambda the force that keeps v' = 0.
"""

import numpy as np
from scipy.integrate import solve_ivp

RTOL, ATOL = 1e-12, 1e-15


class Quarter:
    def __init__(self, Ms=250.0, Mu=35.0, Ks=16000.0, Bs=1500.0, Kt=160000.0, g=9.81,
                 lift_off=False, Bs_rebound=None, stops=None, F_strut=0.0):
        self.Ms, self.Mu, self.Ks, self.Bs, self.Kt = Ms, Mu, Ks, Bs, Kt
        self.load = (Ms + Mu) * g
        self.lift_off, self.Bs_rebound, self.stops, self.F = lift_off, Bs_rebound, stops, F_strut
        # mode: [ground?, compressing?, stop (0 free, 1 bump, 2 rebound), friction (0 stuck, 1 up, -1 down)]

    def body(self, y, road):
        """The body's (zs, vs): the state's here; the held mount's for a corner."""
        return y[0], y[1]

    def height(self, road):
        """The road height from what is held over a step."""
        return road

    def forces(self, y, road, mode):
        zr, (zs, vs), (zu, vu) = self.height(road), self.body(y, road), y[2:]
        ground, compressing, stop, friction = mode
        c, v = zu - zs, vu - vs
        rate = self.Bs if (compressing or self.Bs_rebound is None) else self.Bs_rebound
        s = self.Ks * c + rate * v
        if self.stops is not None:
            bump, rebound, k, b = self.stops
            if stop == 1:
                s += k * (c - bump) + b * v
            elif stop == 2:
                s += k * (c + rebound) + b * v
        if friction == 1:
            s += self.F
        elif friction == -1:
            s -= self.F
        tire = self.load + self.Kt * (zr - zu) if ground else 0.0
        return s, tire

    def holding(self, y, zr, mode):
        """The strut friction force that keeps v' = 0 while stuck (along compression)."""
        s, tire = self.forces(y, zr, mode)
        # zs'' = (s + f)/Ms and zu'' = (tire - load - s - f)/Mu must be equal.
        return (self.Ms * (tire - self.load - s) - self.Mu * s) / (self.Ms + self.Mu)

    def rhs(self, y, zr, mode):
        s, tire = self.forces(y, zr, mode)
        if mode[3] == 0 and self.F > 0:
            s += self.holding(y, zr, mode)
        return [y[1], s / self.Ms, y[3], (tire - self.load - s) / self.Mu]

    def guards(self, y, road, mode):
        """Functions that the mode keeps >= 0; the first to cross ends it."""
        zr, (zs, vs), (zu, vu) = self.height(road), self.body(y, road), y[2:]
        ground, compressing, stop, friction = mode
        c, v = zu - zs, vu - vs
        out = []
        if self.lift_off:
            out.append(self.load + self.Kt * (zr - zu) if ground else zu - zr - self.load / self.Kt)
        if self.Bs_rebound is not None:
            out.append(v if compressing else -v)
        if self.stops is not None:
            bump, rebound, _, _ = self.stops
            out.extend({0: [bump - c, c + rebound], 1: [c - bump], 2: [-c - rebound]}[stop])
        if self.F > 0:
            if friction == 0:
                lam = self.holding(y, road, mode)
                out.extend([self.F - lam, self.F + lam])
            else:
                out.append(friction * v)
        return out

    def switch(self, y, zr, mode, index):
        """The next mode after guard `index` of `mode` crossed."""
        ground, compressing, stop, friction = mode
        k = 0
        if self.lift_off:
            if index == k:
                return [not ground, compressing, stop, friction]
            k += 1
        if self.Bs_rebound is not None:
            if index == k:
                return [ground, not compressing, stop, friction]
            k += 1
        if self.stops is not None:
            n = 2 if stop == 0 else 1
            if k <= index < k + n:
                return [ground, compressing, (1 if index == k else 2) if stop == 0 else 0, friction]
            k += n
        if friction == 0:
            return [ground, compressing, stop, -1 if index == k else 1]
        stuck = [ground, compressing, stop, 0]
        lam = self.holding(y, zr, stuck)
        return stuck if abs(lam) <= self.F else [ground, compressing, stop, -friction]

    def start_mode(self, y, road):
        zr, (zs, vs), (zu, vu) = self.height(road), self.body(y, road), y[2:]
        c, v = zu - zs, vu - vs
        ground = not self.lift_off or self.load + self.Kt * (zr - zu) >= 0
        stop = 0
        if self.stops is not None:
            bump, rebound, _, _ = self.stops
            stop = 1 if c > bump else 2 if c < -rebound else 0
        mode = [ground, v >= 0, stop, 0]
        if self.F > 0:
            if v != 0:
                mode[3] = 1 if v > 0 else -1
            elif abs(self.holding(y, road, mode)) > self.F:
                mode[3] = -1 if self.holding(y, road, mode) > 0 else 1
        return mode


class Corner(Quarter):
    """The corner cut at its mount: the body side is the mount, whose displacement and
    velocity are held over each step with the road (road = (zr, z_mount, v_mount));
    the tire's static load is body_load + Mu g. No strut friction."""

    def __init__(self, body_load=2452.5, Mu=35.0, g=9.81, **kw):
        super().__init__(Mu=Mu, g=g, **kw)
        self.load = body_load + Mu * g

    def body(self, y, road):
        return road[1], road[2]

    def height(self, road):
        return road[0]

    def rhs(self, y, road, mode):
        s, tire = self.forces(y, road, mode)
        return [0.0, 0.0, y[3], (tire - self.load - s) / self.Mu]


def simulate(plant, grid, zr, y0=(0.0, 0.0, 0.0, 0.0)):
    """States at the grid points, zr[k] held over [grid[k], grid[k+1]); and every
    switch time."""
    y = np.array(y0, dtype=float)
    mode = plant.start_mode(y, zr[0])
    states, switches = [y.copy()], []
    for k in range(len(grid) - 1):
        t, end, road = grid[k], grid[k + 1], zr[k]
        if k == 0:
            mode = plant.start_mode(y, road)
        # A road value that jumped across a guard switches at once.
        count = 0
        while True:
            violated = [i for i, g in enumerate(plant.guards(y, road, mode)) if g < 0]
            if not violated:
                break
            mode = plant.switch(y, road, mode, violated[0])
            switches.append(t)
            count += 1
            assert count < 100, "the start of a step does not settle"
        count = 0
        while t < end:
            count += 1
            assert count < 1000, "too many switches in one step"
            at_start = plant.guards(y, road, mode)
            ahead = plant.guards(np.asarray(y) + 1e-9 * np.asarray(plant.rhs(y, road, mode)), road, mode)
            events, watched = [], []
            for i in range(len(at_start)):
                if at_start[i] == 0.0 and ahead[i] >= 0.0:
                    continue  # touched while rising (a mass at rest): not a crossing
                def event(_t, s, i=i, m=list(mode)):
                    return plant.guards(s, road, m)[i]
                event.terminal, event.direction = True, -1
                events.append(event)
                watched.append(i)
            solution = solve_ivp(lambda _t, s, m=list(mode): plant.rhs(s, road, m), (t, end), y,
                                 method="DOP853", rtol=RTOL, atol=ATOL, events=events)
            y = solution.y[:, -1]
            if solution.status == 1:
                hit = min((times[0], i) for i, times in enumerate(solution.t_events) if len(times))
                t = hit[0]
                y = [s for s in solution.y_events[hit[1]]][0]
                mode = plant.switch(y, road, mode, watched[hit[1]])
                switches.append(t)
            else:
                t = end
        states.append(np.array(y))
    return np.array(states), switches
