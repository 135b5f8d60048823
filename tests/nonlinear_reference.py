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
            # Stuck: the two masses move as one on the tire, their velocities equal.
            together = (tire - self.load) / (self.Ms + self.Mu)
            return [y[1], together, y[3], together]
        return [y[1], s / self.Ms, y[3], (tire - self.load - s) / self.Mu]

    def guards(self, y, road, mode):
        """Functions that the mode keeps >= 0, each with the size of its terms (against
        which a value near zero counts as touched, not crossed); the first to cross ends
        the mode."""
        zr, (zs, vs), (zu, vu) = self.height(road), self.body(y, road), y[2:]
        ground, compressing, stop, friction = mode
        c, v = zu - zs, vu - vs
        size_c, size_v = abs(zu) + abs(zs), abs(vu) + abs(vs)
        out = []
        if self.lift_off:
            tire = self.load + self.Kt * (zr - zu)
            size = self.load + self.Kt * (abs(zr) + abs(zu))
            out.append((tire, size) if ground else (-tire / self.Kt, size / self.Kt))
        if self.Bs_rebound is not None:
            out.append((v if compressing else -v, size_v))
        if self.stops is not None:
            bump, rebound, _, _ = self.stops
            out.extend({0: [(bump - c, bump + size_c), (c + rebound, rebound + size_c)],
                        1: [(c - bump, bump + size_c)], 2: [(-c - rebound, rebound + size_c)]}[stop])
        if self.F > 0:
            if friction == 0:
                lam = self.holding(y, road, mode)
                out.extend([(self.F - lam, self.F + abs(lam)), (self.F + lam, self.F + abs(lam))])
            else:
                out.append((friction * v, size_v))
        return out

    def switch(self, y, zr, mode, index):
        """The next mode after guard `index` of `mode` crossed, and the state to go on
        from: a pair whose sliding ends, or that sticks, has its relative velocity set to
        zero with its momentum kept (the event put it there to within the solver's
        tolerance)."""
        ground, compressing, stop, friction = mode
        k = 0
        if self.lift_off:
            if index == k:
                return [not ground, compressing, stop, friction], y
            k += 1
        if self.Bs_rebound is not None:
            if index == k:
                return [ground, not compressing, stop, friction], y
            k += 1
        if self.stops is not None:
            n = 2 if stop == 0 else 1
            if k <= index < k + n:
                return [ground, compressing, (1 if index == k else 2) if stop == 0 else 0, friction], y
            k += n
        if friction == 0:
            # lambda > F (guard k): the friction gives less than holding needs, so the
            # compression accelerates, d(v')/d(force) being -(1/Ms + 1/Mu) < 0.
            return [ground, compressing, stop, 1 if index == k else -1], y
        y = self.at_rest(y)
        stuck = [ground, compressing, stop, 0]
        lam = self.holding(y, zr, stuck)
        return (stuck if abs(lam) <= self.F else [ground, compressing, stop, -friction]), y

    def at_rest(self, y):
        """The state with the strut's relative velocity zero and the momentum kept."""
        y = np.array(y, dtype=float)
        common = (self.Ms * y[1] + self.Mu * y[3]) / (self.Ms + self.Mu)
        y[1] = y[3] = common
        return y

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
            lam = self.holding(y, road, mode)
            if v != 0:
                mode[3] = 1 if v > 0 else -1
            elif abs(lam) > self.F:
                mode[3] = 1 if lam > 0 else -1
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


TOUCH = 1e-12
"""A guard within this fraction of the size of its terms counts as touched: whether it
crosses is decided by the trajectory, not by the sign of its rounding."""


def settle(plant, t, y, road, mode, probe, entered):
    """The mode that holds at time t, switching at once for every guard that is crossed
    there: one clearly below zero (an input jumped across it), or one touched whose
    trajectory in the mode is below zero `probe` seconds on. A touched guard never
    leads back to a mode already entered at this instant. Returns the mode, the state,
    the touched guards to leave unwatched until t + probe, and the switch count."""
    switches = 0
    while True:
        guards = plant.guards(y, road, mode)
        crossed = [i for i, (g, size) in enumerate(guards) if g < -TOUCH * size]
        touched = [i for i, (g, size) in enumerate(guards) if abs(g) <= TOUCH * size]
        if not crossed and touched:
            ahead = solve_ivp(lambda _t, s, m=list(mode): plant.rhs(s, road, m), (t, t + probe), y,
                              method="DOP853", rtol=RTOL, atol=ATOL).y[:, -1]
            later = plant.guards(ahead, road, mode)
            for i in touched:
                if later[i][0] < 0:
                    following, _ = plant.switch(y, road, mode, i)
                    if tuple(following) not in entered:
                        crossed.append(i)
                        break
        if not crossed:
            return mode, y, touched, switches
        mode, y = plant.switch(y, road, mode, crossed[0])
        entered.add(tuple(mode))
        switches += 1
        assert switches < 100, "the switches at one instant do not settle"


def simulate(plant, grid, zr, y0=(0.0, 0.0, 0.0, 0.0)):
    """States at the grid points, zr[k] held over [grid[k], grid[k+1]); and every
    switch time."""
    y = np.array(y0, dtype=float)
    states, switches = [y.copy()], []
    for k in range(len(grid) - 1):
        t, end, road = grid[k], grid[k + 1], zr[k]
        probe = (end - t) / 4
        if k == 0:
            mode = plant.start_mode(y, road)
        count = 0
        while t < end:
            count += 1
            assert count < 1000, "too many switches in one step"
            mode, y, touched, at_once = settle(plant, t, y, road, mode, probe, {tuple(mode)})
            switches.extend([t] * at_once)
            events = []
            for i in range(len(plant.guards(y, road, mode))):
                def event(time, s, i=i, m=list(mode), quiet=t + probe if i in touched else t):
                    return plant.guards(s, road, m)[i][0] if time > quiet else 1.0
                event.terminal, event.direction = True, -1
                events.append(event)
            solution = solve_ivp(lambda _t, s, m=list(mode): plant.rhs(s, road, m), (t, end), y,
                                 method="DOP853", rtol=RTOL, atol=ATOL, events=events)
            y = solution.y[:, -1]
            if solution.status == 1:
                hit = min((times[0], i) for i, times in enumerate(solution.t_events) if len(times))
                t = hit[0]
                mode, y = plant.switch(solution.y_events[hit[1]][0], road, mode, hit[1])
                switches.append(t)
            else:
                t = end
        states.append(np.array(y))
    return np.array(states), switches
