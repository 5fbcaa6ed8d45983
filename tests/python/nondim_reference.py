"""Independent reference of the seed 003 dimensionless equation (scipy), written from the
paper's eq. 6, not from the FMU:

    u'' + 2 h u' + [1 + alpha cos(omega tau)] f(u) = f_sr + f_e omega^2 cos(omega tau)

Each mesh region has its own smooth right-hand side (drive flank f = u - 1, gap f = 0, back
flank f = u + 1); a region is left at an event |u| = 1 (located by solve_ivp) and the
integration restarts in the next region. DOP853 at rtol = atol = 1e-12.
"""
import math

import numpy as np
from scipy.integrate import solve_ivp

DRIVE, GAP, BACK = 1, 0, -1


def _rhs(nd, region):
    def f(tau, y):
        u, v = y
        c = math.cos(nd.omega * tau)
        spring = (u - 1.0) if region == DRIVE else (u + 1.0) if region == BACK else 0.0
        return [v, nd.f_sr + nd.f_e * nd.omega**2 * c - 2.0 * nd.h * v - (1.0 + nd.alpha * c) * spring]
    return f


def _events(region):
    def up(tau, y):  # gap -> drive when u rises through 1
        return y[0] - 1.0

    def down(tau, y):  # gap -> back when u falls through -1
        return y[0] + 1.0

    up.terminal = down.terminal = True
    if region == GAP:
        up.direction, down.direction = 1.0, -1.0
        return [up, down], [DRIVE, BACK]
    if region == DRIVE:
        up.direction = -1.0
        return [up], [GAP]
    down.direction = 1.0
    return [down], [GAP]


def region_of(u, v):
    if u > 1.0 or (u == 1.0 and v > 0):
        return DRIVE
    if u < -1.0 or (u == -1.0 and v < 0):
        return BACK
    return GAP


class Reference:
    """The state (tau, u, u', region) of one trajectory, advanced with `to(tau)`."""

    def __init__(self, nd, u0, v0, tau0=0.0, rtol=1e-12, atol=1e-12):
        self.nd, self.tau, self.y = nd, tau0, np.array([u0, v0], float)
        self.region = region_of(u0, v0)
        self.rtol, self.atol = rtol, atol
        self.events = 0

    def to(self, tau_end):
        while self.tau < tau_end:
            evs, nxt = _events(self.region)
            r = solve_ivp(_rhs(self.nd, self.region), (self.tau, tau_end), self.y, method="DOP853",
                          rtol=self.rtol, atol=self.atol, events=evs)
            if r.status == 1:
                i = next(k for k, e in enumerate(r.t_events) if len(e))
                self.tau, self.y = float(r.t_events[i][0]), r.y_events[i][0].copy()
                self.region = nxt[i]
                self.events += 1
                if tau_end - self.tau < 1e-14:
                    self.tau = tau_end
            else:
                self.tau, self.y = tau_end, r.y[:, -1].copy()
        return self.y

    def set_omega(self, omega):
        """Continuation: a new frequency at a section point (phase omega*tau continuous)."""
        from dataclasses import replace

        # tau restarts at 0 so that omega*tau is again 0 mod 2 pi at the sections.
        self.nd = replace(self.nd, omega=omega)
        self.tau = 0.0


def sections(nd, u0, v0, n_transient, n):
    """Poincaré points (u, u') at tau = k T, k = n_transient+1 .. n_transient+n."""
    ref = Reference(nd, u0, v0)
    T = 2.0 * math.pi / nd.omega
    ref.to(n_transient * T)
    pts = [ref.to((n_transient + k) * T).copy() for k in range(1, n + 1)]
    return np.array(pts)


def continuation(nd, omegas, u0, v0, n_transient, n_samples, per_period):
    """Up or down sweep in the order of `omegas`, the state carried from one frequency to the
    next at a section point: per frequency the sampled max of u after the transient."""
    from dataclasses import replace

    ref = Reference(replace(nd, omega=omegas[0]), u0, v0, rtol=1e-10, atol=1e-12)
    out = []
    for i, w in enumerate(omegas):
        if i:
            ref.set_omega(w)
        T = 2.0 * math.pi / w
        ref.to(n_transient * T)
        h = T / per_period
        t0 = ref.tau
        us = [ref.to(t0 + k * h)[0] for k in range(1, n_samples * per_period + 1)]
        out.append(max(us))
        ref.tau = 0.0  # a section point: restart the phase
    return np.array(out)
