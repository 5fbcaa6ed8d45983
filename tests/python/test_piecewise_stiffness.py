"""Stiffness models 3 (rectangular) and 4 (trapezoidal): the switching instants are located as
events. Checked against scipy integrating each smooth piece separately between the known
switching times (time-driven excitation makes them known in advance), and by the energy
balance that includes the spring-energy jumps at the stiffness discontinuities."""
import math

import numpy as np
import pytest
from conftest import J_A, J_B, M_RED, RB_A, RB_B, rel_max_err, simulate
from scipy.integrate import solve_ivp

EPS, KMIN, KMAX, RAMP = 1.569, 3.6e8, 6.1e8, 0.1
Z, W_REF = 14, 151.84364492350667


def k_of_s(s, model):
    """Stiffness at cycle fraction s in [0, 1) (independent of the FMU's implementation)."""
    d = EPS - 1
    if model == 3:
        return KMAX if s < d else KMIN
    r = RAMP / 2
    if s < r:
        return KMIN + (KMAX - KMIN) * (s + r) / RAMP
    if s < d - r:
        return KMAX
    if s < d + r:
        return KMAX + (KMIN - KMAX) * (s - (d - r)) / RAMP
    if s < 1 - r:
        return KMIN
    return KMIN + (KMAX - KMIN) * (s - (1 - r)) / RAMP


def breakpoints(model, t_end):
    fr = [0.0, EPS - 1] if model == 3 else [RAMP / 2, EPS - 1 - RAMP / 2, EPS - 1 + RAMP / 2, 1 - RAMP / 2]
    wm = Z * W_REF  # mesh phase rate
    ts = [(2 * math.pi * (n + f)) / wm for n in range(int(t_end * wm / (2 * math.pi)) + 2) for f in fr]
    return sorted(t for t in ts if 0 < t < t_end)


@pytest.mark.parametrize("model", [3, 4])
def test_piecewise_stiffness_matches_piecewise_scipy(gearstage, model):
    tau_a, tau_b, d = 60.0, -250.0, 300.0
    F = M_RED * (RB_A * tau_a / J_A - RB_B * tau_b / J_B)
    sv = {
        "backlash": 0.0, "te.amplitude[1]": 0.0, "excitation": 2, "w_ref": W_REF, "mesh.stiffnessModel": model,
        "mesh.contactRatio": EPS, "mesh.k_min": KMIN, "mesh.k_max": KMAX, "mesh.rampFraction": RAMP,
        "mesh.d": d, "flange_a.tau": tau_a, "flange_b.tau": tau_b, "rtol": 1e-10,
    }
    stop, step = 0.02, 1e-5
    r = simulate(gearstage, stop, step, sv, ["mesh.delta", "mesh.k", "energy.stored", "energy.input", "energy.dissipated", "energy.excitation"])
    # Reference: m q'' + d q' + k(t) q = F, integrated piece by piece.
    def rhs(t, y, kfun):
        return [y[1], (F - kfun(t) * y[0] - d * y[1]) / M_RED]

    def kfun(t):
        s = (Z * W_REF * t / (2 * math.pi)) % 1.0
        return k_of_s(s, model)

    edges = [0.0] + breakpoints(model, stop) + [stop]
    y = [0.0, 0.0]
    tt, qq = [], []
    for a, b in zip(edges[:-1], edges[1:]):
        mid = 0.5 * (a + b)
        s_mid = (Z * W_REF * mid / (2 * math.pi)) % 1.0
        if model == 3:
            kc = k_of_s(s_mid, 3)
            kf = lambda t, kc=kc: kc  # noqa: E731
        else:
            kf = kfun
        te = r["time"][(r["time"] > a) & (r["time"] < b)]
        sol = solve_ivp(rhs, (a, b), y, args=(kf,), method="DOP853", rtol=1e-12, atol=[1e-18, 1e-14], t_eval=np.append(te, b), dense_output=False)
        tt.extend(sol.t[:-1])
        qq.extend(sol.y[0][:-1])
        y = sol.y[:, -1]
    tt, qq = np.array(tt), np.array(qq)
    ours = np.interp(tt, r["time"], r["mesh.delta"])
    err = rel_max_err(ours, qq)
    print(f"model {model}: max rel error {err:.2e}")
    assert err < 1e-6
    # k output at the sample times follows the stiffness function.
    s = (Z * W_REF * r["time"] / (2 * math.pi)) % 1.0
    want = np.array([k_of_s(v, model) for v in s])
    near_switch = np.min(np.abs(s[:, None] - np.array([0.0, EPS - 1, 1.0])[None, :]), axis=1) < 1e-6
    assert np.allclose(r["mesh.k"][~near_switch], want[~near_switch], rtol=1e-9)
    # Energy balance including the jumps of k g^2/2 at each discontinuity.
    stored = r["energy.stored"] - r["energy.stored"][0]
    bal = r["energy.input"] + r["energy.excitation"] - r["energy.dissipated"] - stored
    turnover = np.max(np.abs(r["energy.input"]) + np.abs(r["energy.dissipated"]) + np.abs(r["energy.excitation"]))
    assert np.max(np.abs(bal)) < 1e-8 * turnover
    if model == 3:
        assert np.max(np.abs(r["energy.excitation"])) > 1e-6 * turnover  # the jumps do work
