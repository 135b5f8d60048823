"""An independent reference for Rig.fmu, written from the equations on its page
(docs/models/Rig.md, not from the Rust code), for nonlinear_reference.simulate:
scipy's solve_ivp at rtol 1e-12 with event functions, one segment per mode, the valve
held over each communication step as the FMU holds it.

Displacements from the rig at rest, up positive; y = (zs, vs, zu, vu, zp, vp, p, p_rod):
    Ms zs''      = S + f_body,           S = (Ks + K_gas)(zu - zs) + Bs (vu - vs)
    Mu zu''      = T - S + f_wheel,      T = Kt (zp - zu)
    M_plate zp'' = A p - A_rod p_rod - B vp - T + seat - W + stop + f_plate, B = B_up
                   while vp >= 0 and B_down while vp < 0
    p'           = (supply_pressure valve - p) / pneumatic_lag
    p_rod'       = (supply_pressure (1 - valve) - p_rod) / pneumatic_lag
    A = pi bore^2 / 4, A_rod = pi (bore^2 - rod^2) / 4; at rest p = 0, p_rod = supply_pressure
    seat = max(0, W + A_rod supply_pressure - K_seat zp - B_seat vp), W = (Ms + Mu + M_plate) g:
           the seat pushes but never pulls, and at rest carries the stack and the rod
           side's pull
    stop = -K_seat (zp - stroke) - B_seat vp while zp > stroke
    f_i  = -F_i sign(v_i) sliding; stuck (v_i = 0) while the other forces on plate i,
           N_i, stay within +-F_i.
The mode is [on the seat, on the stop, plate 1 rising, (stuck 0, up 1, down -1) per
plate with friction].
"""

import math

import numpy as np

BODY, WHEEL, PLATE = 0, 1, 2


class Rig:
    def __init__(self, Ms=4.29, Mu=1.48, M_plate=1.0, Ks=600.0, K_gas=200.0, Bs=12.0, Kt=4000.0,
                 bore=0.02, rod=0.008, supply_pressure=4e5, pneumatic_lag=0.1, B_up=3000.0, B_down=3000.0, F_plate=1.0,
                 F_wheel=0.5, F_body=0.5, gravity=9.81, K_seat=1e6, B_seat=2000.0, stroke=0.05):
        self.m = [Ms, Mu, M_plate]
        self.k_susp, self.bs, self.kt = Ks + K_gas, Bs, Kt
        self.area = math.pi * bore ** 2 / 4
        self.annulus = math.pi * (bore ** 2 - rod ** 2) / 4
        self.ps, self.lag, self.flow = supply_pressure, pneumatic_lag, (B_up, B_down)
        self.weight = (Ms + Mu + M_plate) * gravity
        self.rest_load = self.weight + self.annulus * supply_pressure
        self.k_seat, self.b_seat, self.stroke = K_seat, B_seat, stroke
        self.friction = [F_body, F_wheel, F_plate]
        self.rubbing = [i for i in range(3) if self.friction[i] > 0]

    def net(self, y, mode):
        """The forces on each plate but friction: N_i."""
        zs, vs, zu, vu, zp, vp, p, p_rod = y
        on_seat, on_stop, rising = mode[0], mode[1], mode[2]
        s = self.k_susp * (zu - zs) + self.bs * (vu - vs)
        t = self.kt * (zp - zu)
        flow = self.flow[0] if rising else self.flow[1]
        plate = self.area * p - self.annulus * p_rod - flow * vp - t - self.weight
        if on_seat:
            plate += self.rest_load - self.k_seat * zp - self.b_seat * vp
        if on_stop:
            plate += -self.k_seat * (zp - self.stroke) - self.b_seat * vp
        return [s, t - s, plate]

    def rhs(self, y, valve, mode):
        n = self.net(y, mode)
        acc = [n[i] / self.m[i] for i in range(3)]
        for slot, i in enumerate(self.rubbing):
            state = mode[3 + slot]
            acc[i] = 0.0 if state == 0 else (n[i] - state * self.friction[i]) / self.m[i]
        velocity = [y[1], y[3], y[5]]
        for slot, i in enumerate(self.rubbing):
            if mode[3 + slot] == 0:
                velocity[i] = 0.0
        return [velocity[0], acc[0], velocity[1], acc[1], velocity[2], acc[2],
                (self.ps * valve - y[6]) / self.lag, (self.ps * (1 - valve) - y[7]) / self.lag]

    def guards(self, y, valve, mode):
        zp, vp = y[4], y[5]
        seat = self.rest_load - self.k_seat * zp - self.b_seat * vp
        seat_size = self.rest_load + self.k_seat * abs(zp) + self.b_seat * abs(vp)
        out = [(seat, seat_size) if mode[0] else (-seat, seat_size)]
        out.append((zp - self.stroke, self.stroke + abs(zp)) if mode[1] else (self.stroke - zp, self.stroke + abs(zp)))
        n = self.net(y, mode)
        out.append((vp, abs(vp) + 1e-300) if mode[2] else (-vp, abs(vp) + 1e-300))
        size_n = sum(abs(v) for v in y[:6]) * (self.k_seat + max(self.flow)) + self.area * (abs(y[6]) + abs(y[7])) + self.rest_load
        for slot, i in enumerate(self.rubbing):
            state, f, v = mode[3 + slot], self.friction[i], y[2 * i + 1]
            if state == 0:
                out.extend([(f - n[i], f + size_n), (f + n[i], f + size_n)])
            else:
                out.append((state * v, abs(v) + 1e-300))
        return out

    def switch(self, y, valve, mode, index):
        mode = list(mode)
        if index == 0:
            mode[0] = not mode[0]
            return mode, y
        if index == 1:
            mode[1] = not mode[1]
            return mode, y
        if index == 2:
            mode[2] = not mode[2]
            return mode, y
        k = 3
        for slot, i in enumerate(self.rubbing):
            state = mode[3 + slot]
            count = 2 if state == 0 else 1
            if k <= index < k + count:
                if state == 0:
                    mode[3 + slot] = 1 if index == k else -1  # N passed +F: it slides up
                    return mode, y
                y = np.array(y, dtype=float)
                y[2 * i + 1] = 0.0
                stuck = list(mode)
                stuck[2 + slot] = 0
                n = self.net(y, stuck)[i]
                mode[3 + slot] = 0 if abs(n) <= self.friction[i] else -state
                return mode, y
            k += count
        raise IndexError(index)

    def start_mode(self, y, valve):
        return [True, False, True] + [0] * len(self.rubbing)

    def rest(self):
        """The state at rest: the valve closed, the rod side at the supply pressure."""
        return np.array([0.0] * 7 + [self.ps])
