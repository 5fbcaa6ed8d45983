"""PlanetaryStage against an independent integration: three single planets, ring held, backlash
on every mesh, a rattling run (every mesh leaves its flank and strikes again) compared with a
scipy model written here from the documented equations (modelDescription/PlanetaryStage.md),
nothing shared with the FMU.

Reference model (Lin and Parker 1999, rotational; absolute angles, ring held, phi_r = 0):
generalised coordinates phi_s, phi_c, phi_1..phi_N, mass matrix diag(J_s, J_c + N m_p r_c^2,
J_p, ..), mesh deflections on the lines of action

    delta_sn = rb_s (phi_s - phi_c) + rb_p (phi_n - phi_c),
    delta_rn = rb_r (0 - phi_c) - rb_p (phi_n - phi_c),

x = delta - e_n (planet mesh error), force F = k(phase) g(x) + d x' in contact, 0 in the gap
(g(x) = x - b, 0, x + b with b half the backlash), or with `noPulling` the Modelica
ElastoBacklash law F = s max(0, fc + min(fc, fd)), fc = s k g, fd = s d x'. Generalised forces
tau - sum F d(delta)/d(phi). Fourier stiffness with one harmonic k = k_mean + k_cos cos(phase),
mesh phases (Parker and Lin 2004) phase_sn = z_s (phi_s - phi_c) + phase0 - 2 pi gamma_sn,
phase_rn = z_p (z_r/z_p) (phi_c - phi_r) + phase0 - 2 pi (gamma_rn + frac(z_p/2 - 1/2)),
gamma_sn = frac(z_s psi_n/2 pi), gamma_rn = frac(-z_r psi_n/2 pi). The tooth numbers 20/28/76
phase the three planets sequentially (gamma_s 0, 2/3, 1/3) and the ring against the sun by 1/2:
the same reference with every mesh in phase differs from the FMU by tens of per cent.

Scenario: the set turning (sun 120 rad/s), every mesh centred in its backlash at the start, a
20 N.m sun torque reversed every 2 ms (set before each communication step), no carrier load,
contact damping ~ 0.2 of critical. Integrated by solve_ivp (DOP853, rtol 1e-12) with an event at
every switch of contact state (and of the noPulling regime), restarted at each event with the
new state.

The rattle is chaotic: a difference in the state grows about tenfold per millisecond (the
reference at rtol 1e-12 against 1e-13 agrees to 1e-9 over the first 6 ms, to 1e-5 at 8 ms, not
at all after 15 ms). The comparison therefore runs 6 ms (3 to 12 impacts per mesh); a longer run
would compare two round-off histories, not two models."""
import math
import os

import numpy as np
import pytest
from conftest import ROOT, Harness
from scipy.integrate import solve_ivp

PLANETARY = str(ROOT / "dist" / "PlanetaryStage.fmu")

N = 3
Z_S, Z_P, Z_R = 20, 28, 76
MODULE, ALPHA = 3e-3, math.radians(20.0)
J_S, J_C, J_P, M_P = 3.64e-4, 0.05, 1.52e-3, 1.5
BACKLASH = 2e-4
# Per kind of mesh: k_mean, k_cos[1], phase0, d.
SUN = dict(k_mean=4.0e8, k_cos=0.8e8, phase0=0.3, d=6000.0)
RING = dict(k_mean=6.0e8, k_cos=1.0e8, phase0=-0.7, d=7500.0)
MESH_ERROR = [0.0, 3e-6, -5e-6]  # m: no two meshes touch at the same instant
TAU_S = 20.0  # N.m on the sun, reversed at every REVERSALS time (communication points)
TAU_C = 0.0
W_START = 120.0  # rad/s, sun
STOP, STEP = 0.006, 2e-5
REVERSALS = np.array([2e-3, 4e-3])
MIN_IMPACTS = 3

RB_S, RB_P, RB_R = (MODULE * z * math.cos(ALPHA) / 2 for z in (Z_S, Z_P, Z_R))
R_C = MODULE * (Z_S + Z_P) / 2


def frac(v):
    return v - math.floor(v)


class PlanetaryODE:
    """The set with ring held; state y = [u, u'], phi = w0 t + u (phi_s, phi_c, phi_1..N). Meshes m:
    0..N-1 the sun meshes, N..2N-1 the ring meshes. Mode per mesh: contact (0 gap, 1 drive,
    -1 back) and noPulling regime (0 full, 1 limited, 2 clamped)."""

    def __init__(self, no_pulling, phasing=True):
        self.no_pulling = no_pulling
        nd = 2 + N
        self.nd = nd
        self.M = np.array([J_S, J_C + N * M_P * R_C**2] + [J_P] * N)
        G = np.zeros((2 * N, nd))  # delta = G phi
        A = np.zeros((2 * N, nd))  # mesh phase = A phi + c
        c = np.zeros(2 * N)
        psi = [2 * math.pi * n / N for n in range(N)]
        lag_r = frac(Z_P / 2 - 0.5)
        for n in range(N):
            G[n, 0], G[n, 1], G[n, 2 + n] = RB_S, -RB_S - RB_P, RB_P
            G[N + n, 1], G[N + n, 2 + n] = -RB_R + RB_P, -RB_P
            A[n, 0], A[n, 1] = Z_S, -Z_S
            A[N + n, 1] = Z_P * (Z_R / Z_P)
            g_s = frac(Z_S * psi[n] / (2 * math.pi)) if phasing else 0.0
            g_r = frac(-Z_R * psi[n] / (2 * math.pi)) + lag_r if phasing else 0.0
            c[n] = SUN["phase0"] - 2 * math.pi * g_s
            c[N + n] = RING["phase0"] - 2 * math.pi * g_r
        self.G, self.A, self.c = G, A, c
        self.e = np.array(MESH_ERROR + MESH_ERROR)
        self.k_mean = np.array([SUN["k_mean"]] * N + [RING["k_mean"]] * N)
        self.k_cos = np.array([SUN["k_cos"]] * N + [RING["k_cos"]] * N)
        self.d = np.array([SUN["d"]] * N + [RING["d"]] * N)
        self.b = BACKLASH / 2

        # Start: rigid motion at the sun speed W_START (Willis), ring at rest, every mesh at
        # delta = 0. The angles are integrated as phi = w0 t + u: the same equations
        # M u'' = tau - G^T F, but the solver's error control then acts on the small u, not on
        # the large turned angles (whose rounding would blur the deflections).
        w_c = W_START * Z_S / (Z_S + Z_R)
        w_p = w_c - (Z_S / Z_P) * (W_START - w_c)
        self.w0 = np.array([W_START, w_c] + [w_p] * N)

    def kin(self, t, y):
        u, v = y[: self.nd], y[self.nd:]
        delta = self.G @ u + (self.G @ self.w0) * t
        k = self.k_mean + self.k_cos * np.cos((self.A @ self.w0) * t + self.A @ u + self.c)
        return delta, delta - self.e, self.G @ (self.w0 + v), k

    def forces(self, mode, t, y):
        contact, regime = mode
        _, x, xd, k = self.kin(t, y)
        g = np.where(contact == 1, x - self.b, np.where(contact == -1, x + self.b, 0.0))
        kg, fd = k * g, np.where(contact != 0, self.d * xd, 0.0)
        F = kg + fd
        if self.no_pulling:
            F = np.where(regime == 1, 2 * kg, np.where(regime == 2, 0.0, F))
        return F, kg, fd, x

    def rhs(self, t, y, mode, tau):
        F = self.forces(mode, t, y)[0]
        return np.concatenate([y[self.nd:], (tau - self.G.T @ F) / self.M])

    def indicators(self, mode, t, y):
        """Two contact and two regime indicators per mesh, oriented positive inside the mode
        (1.0 where a slot is unused); an event is a crossing to negative."""
        contact, regime = mode
        _, kg, fd, x = self.forces(mode, t, y)
        b = self.b
        c0 = np.where(contact == 0, b - x, np.where(contact == 1, x - b, -b - x))
        c1 = np.where(contact == 0, x + b, 1.0)
        s = np.where(contact == -1, -1.0, 1.0)
        fc, fds = s * kg, s * fd
        on = (contact != 0) & self.no_pulling
        r0 = np.where(on, np.where(regime == 0, fc - fds, np.where(regime == 1, fds - fc, -(fc + fds))), 1.0)
        r1 = np.where(on & (regime == 0), fc + fds, 1.0)
        return np.concatenate([c0, c1, r0, r1])

    def switch(self, mode, i, y):
        """The mode after indicator i crossed zero at state y."""
        contact, regime = mode[0].copy(), mode[1].copy()
        m, slot = i % (2 * N), i // (2 * N)
        if slot < 2:
            if contact[m] == 0:
                contact[m] = 1 if slot == 0 else -1
                # contact onset: fc = 0, the approach speed makes fd > 0: damping limited
                regime[m] = 1 if self.no_pulling and self.d[m] > 0 else 0
                self.impacts[m] += 1
            else:
                contact[m], regime[m] = 0, 0
        elif slot == 2:
            regime[m] = 1 if regime[m] == 0 else 0
        else:
            regime[m] = 2
        return contact, regime

    def solve(self, t_eval, rtol=1e-12, max_step=5e-6):
        """Samples at t_eval. max_step: in free flight the motion is a parabola, integrated
        exactly in one long step, inside which x could cross the flank and come back unseen."""
        nd = self.nd
        atol = np.array([1e-16] * nd + [1e-13] * nd)
        y = np.zeros(2 * nd)
        mode = (np.zeros(2 * N, int), np.zeros(2 * N, int))
        self.impacts = np.zeros(2 * N, int)
        self.events = 0
        t, t_end = 0.0, t_eval[-1]
        ys, modes, ts = [], [], []
        n_ind = 8 * N

        memo = [None, None]

        def make(i):
            def ev(t, y, mode, tau):
                # every event function is called at the same points: the indicators once
                key = (t, y.tobytes(), id(mode))
                if memo[0] != key:
                    memo[:] = key, self.indicators(mode, t, y)
                return memo[1][i]

            ev.terminal, ev.direction = True, -1
            return ev

        events = [make(i) for i in range(n_ind)]
        while True:
            k = int(np.searchsorted(REVERSALS, t, side="right"))  # input segment
            tau = np.array([TAU_S * (-1) ** k, TAU_C] + [0.0] * N)
            t_stop = min(REVERSALS[k], t_end) if k < len(REVERSALS) else t_end
            te = t_eval[(t_eval >= t) & (t_eval <= t_stop)]
            sol = solve_ivp(self.rhs, (t, t_stop), y, method="DOP853", rtol=rtol, atol=atol, args=(mode, tau),
                            events=events, t_eval=te, max_step=max_step, dense_output=True)
            assert sol.success, sol.message
            if len(sol.t):
                ts.append(sol.t)
                ys.append(sol.y)
                modes += [mode] * len(sol.t)
            if sol.status == 0:
                if t_stop >= t_end:
                    break
                t, y = t_stop, sol.sol(t_stop)  # the sun torque reverses
                continue
            t = min(float(e[0]) for e in sol.t_events if len(e))
            fired = [i for i, e in enumerate(sol.t_events) if len(e) and e[0] == t]
            y = sol.y_events[fired[0]][0]
            for i in fired:
                mode = self.switch(mode, i, y)
            self.events += 1
            # The root lies within rounding of the crossing, maybe still on the old side: the
            # restart is moved along the step (by at most 1e-10 s) until the switched meshes are
            # strictly inside their new state, or a short flight (a grazing separation) that
            # starts on the wrong side of its indicator would go unseen.
            switched = np.isin(np.arange(n_ind) % (2 * N), [i % (2 * N) for i in fired])
            h = 0.0
            while np.min(self.indicators(mode, t + h, sol.sol(t + h))[switched]) <= 0:
                h = 2 * h if h else 1e-16
                assert h < 1e-10, f"no consistent restart after the event at t = {t}"
            t, y = t + h, sol.sol(t + h)
        T = np.concatenate(ts)
        Y = np.concatenate(ys, axis=1).T
        # Drop a sample recorded twice (at a segment end and the next start).
        keep = np.concatenate([[True], np.diff(T) > 0])
        T, Y = T[keep], Y[keep]
        modes = [m for m, k in zip(modes, keep) if k]
        # The reference checks itself: every sample lies inside its mode.
        inside = np.array([self.indicators(m, tt, yy)[: 4 * N] / self.b for m, tt, yy in zip(modes, T, Y)])
        j, i = np.unravel_index(np.argmin(inside), inside.shape)
        assert inside[j, i] > -1e-9, f"reference: mesh {i % (2 * N)} left its contact state at t = {T[j]}"
        W = self.w0 + Y[:, nd:]
        out = {"time": T, "sun.w": W[:, 0], "carrier.w": W[:, 1]}
        F = np.array([self.forces(m, tt, yy)[0] for m, tt, yy in zip(modes, T, Y)])
        delta = np.array([self.kin(tt, yy)[0] for tt, yy in zip(T, Y)])
        for n in range(N):
            out[f"planet.w[{n + 1}]"] = W[:, 2 + n]
            out[f"sunMesh.delta[{n + 1}]"] = delta[:, n]
            out[f"ringMesh.delta[{n + 1}]"] = delta[:, N + n]
            out[f"sunMesh.force[{n + 1}]"] = F[:, n]
            out[f"ringMesh.force[{n + 1}]"] = F[:, N + n]
        return out


def fmu_parameters(no_pulling):
    sv = {
        "N": N, "z_s": Z_S, "z_p": Z_P, "z_r": Z_R, "module": MODULE, "pressureAngle": ALPHA,
        "J_s": J_S, "J_c": J_C, "J_p": J_P, "m_p": M_P,
        "w_start": W_START, "w_startMember": 1, "sun.tau": TAU_S, "carrier.tau": TAU_C,
        "rtol": 1e-12, "solver.method": 2, "maxStep": 1e-4,
    }
    for n, e in enumerate(MESH_ERROR):
        sv[f"planet.meshError[{n + 1}]"] = e
    for kind, p in (("sunMesh", SUN), ("ringMesh", RING)):
        sv.update({
            f"{kind}.backlash": BACKLASH, f"{kind}.mesh.stiffnessModel": 2, f"{kind}.mesh.k_mean": p["k_mean"],
            f"{kind}.mesh.k_cos[1]": p["k_cos"], f"{kind}.mesh.phase0": p["phase0"], f"{kind}.mesh.d": p["d"],
            f"{kind}.mesh.noPulling": no_pulling, f"{kind}.te.amplitude[1]": 0.0,
        })
    return sv


SIGNALS = ["sun.w", "carrier.w"] + [
    f"{s}[{n}]" for s in ("planet.w", "sunMesh.delta", "ringMesh.delta", "sunMesh.force", "ringMesh.force")
    for n in range(1, N + 1)]
IMPACTS = [f"{k}.impacts[{n}]" for k in ("sunMesh", "ringMesh") for n in range(1, N + 1)]


def run_fmu(no_pulling):
    """The FMU stepped by hand (STEP), the sun torque set before every step: the input of the
    scipy model, piecewise constant, reversed at the REVERSALS instants."""
    hx = Harness(PLANETARY)
    s = hx.start(fmu_parameters(no_pulling))
    reals, ints = [hx.vr[k] for k in SIGNALS], [hx.vr[k] for k in IMPACTS]
    n_steps = int(round(STOP / STEP))
    rows = [s.getReal(reals)]
    for i in range(n_steps):
        t = i * STEP
        k = int(np.searchsorted(REVERSALS, t + STEP / 2, side="right"))
        s.setReal([hx.vr["sun.tau"]], [TAU_S * (-1) ** k])
        s.doStep(t, STEP)
        rows.append(s.getReal(reals))
    out = {k: v for k, v in zip(IMPACTS, s.getInteger(ints))}
    s.terminate()
    s.freeInstance()
    rows = np.array(rows)
    out.update({k: rows[:, j] for j, k in enumerate(SIGNALS)})
    out["time"] = np.arange(n_steps + 1) * STEP
    return out


@pytest.mark.parametrize("no_pulling", [False, True], ids=["linear", "noPulling"])
def test_rattling_set_matches_scipy_with_events(no_pulling):
    if not os.path.exists(PLANETARY):
        pytest.fail("dist/PlanetaryStage.fmu missing: run scripts/build-fmus")
    r = run_fmu(no_pulling)
    ode = PlanetaryODE(no_pulling)
    ref = ode.solve(r["time"])
    assert np.allclose(ref["time"], r["time"], rtol=0, atol=1e-12)
    errs = {}
    for s in SIGNALS:
        # speeds: relative to their variation about the mean; deflections, forces: to their peak
        amp = np.max(np.abs(ref[s] - np.mean(ref[s]))) if s.endswith("w") or ".w[" in s else np.max(np.abs(ref[s]))
        errs[s] = float(np.max(np.abs(r[s] - ref[s])) / amp)
    impacts = {k: int(r[k]) for k in IMPACTS}
    print(f"noPulling {no_pulling}: {ode.events} events, impacts FMU {impacts}, scipy {list(ode.impacts)}")
    for s, e in errs.items():
        print(f"  {s:20s} max error {e:.2e} of its amplitude")
    # It rattles: every mesh leaves its flank and strikes again, the same impacts in both.
    assert min(impacts.values()) >= MIN_IMPACTS
    assert [impacts[k] for k in IMPACTS] == list(ode.impacts)
    bad = {s: e for s, e in errs.items() if e > 1e-6}
    assert not bad
    if not no_pulling:
        # The comparison sees the mesh phasing: the reference with every mesh in phase is far off.
        inphase = PlanetaryODE(no_pulling, phasing=False).solve(r["time"])
        off = max(np.max(np.abs(r[s] - inphase[s])) / np.max(np.abs(inphase[s])) for s in SIGNALS if "Mesh" in s)
        print(f"  reference with the meshes in phase: {off:.2e} off")
        assert off > 1e-2
