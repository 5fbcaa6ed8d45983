"""Physics of GearStage checked against closed forms and conservation laws (issue 2, points 2-5)."""
import math

import numpy as np
import pytest
from conftest import J_A, J_B, K_MEAN, M_RED, RB_A, RB_B, TAU_RATED, W_RATED, rel_max_err, simulate


def closed_form_delta(t, m, c, k, F, A, Om, p):
    """q(t) of m q'' + c q' + k q = F + k e + c e', e = A sin(Om t + p), from rest (q = q' = 0).

    Steady state: F/k + A Im[H e^{i(Om t + p)}], H = (k + i c Om)/(k - m Om^2 + i c Om);
    plus the underdamped homogeneous solution fitted to the initial conditions.
    """
    H = (k + 1j * c * Om) / (k - m * Om**2 + 1j * c * Om)
    qp = lambda tt: F / k + A * np.imag(H * np.exp(1j * (Om * tt + p)))
    dqp0 = A * np.imag(1j * Om * H * np.exp(1j * p))
    wn = math.sqrt(k / m)
    zeta = c / (2 * math.sqrt(k * m))
    wd = wn * math.sqrt(1 - zeta**2)
    C1 = -qp(0.0)
    C2 = (-dqp0 + zeta * wn * C1) / wd
    return qp(t) + np.exp(-zeta * wn * t) * (C1 * np.cos(wd * t) + C2 * np.sin(wd * t))


@pytest.mark.parametrize("rtol", [1e-8, 1e-10])
def test_closed_form_linear_mesh_with_sinusoidal_te(gearstage, rtol):
    A, order, phase, w_ref = 1e-5, 14.0, 0.4, W_RATED
    d = 444.0  # zeta ~ 0.01, so the free vibration lasts through the run
    tau_a, tau_b = 50.0, -200.0
    F = M_RED * (RB_A * tau_a / J_A - RB_B * tau_b / J_B)
    sv = {
        "backlash": 0.0,
        "mesh.stiffnessModel": 1,
        "mesh.k_mean": K_MEAN,
        "mesh.d": d,
        "excitation": 2,
        "w_ref": w_ref,
        "te.amplitude[1]": A,
        "te.order[1]": order,
        "te.phase[1]": phase,
        "flange_a.tau": tau_a,
        "flange_b.tau": tau_b,
        "rtol": rtol,
    }
    stop = 0.02  # ~7 periods of the TE, ~70 of the mesh mode
    r = simulate(gearstage, stop, 1e-5, sv, ["mesh.delta", "mesh.te"])
    ref = closed_form_delta(r["time"], M_RED, d, K_MEAN, F, A, order * w_ref, phase)
    err = rel_max_err(r["mesh.delta"], ref)
    print(f"closed form, rtol {rtol:g}: max rel error {err:.3e}")
    assert err < 1e-6
    assert np.allclose(r["mesh.te"], A * np.sin(order * w_ref * r["time"] + phase), rtol=0, atol=1e-15)


SEED003_LOADED = {
    "w_a_start": W_RATED,
    "startInEquilibrium": True,
    "flange_a.tau": TAU_RATED,
    "flange_b.tau": -TAU_RATED * RB_B / RB_A,
}


def test_step_independence(gearstage):
    out = ["mesh.delta", "mesh.force", "flange_a.w", "flange_b.phi", "mesh.impacts"]
    # Light load (5 % rated) and a large TE: the teeth separate and rattle, with impacts.
    sv = dict(SEED003_LOADED, **{"te.amplitude[1]": 5e-5})
    sv["flange_a.tau"] *= 0.05
    sv["flange_b.tau"] *= 0.05
    fine = simulate(gearstage, 0.02, 1e-6, sv, out)
    coarse = simulate(gearstage, 0.02, 1e-3, sv, out)
    idx = np.searchsorted(fine["time"], coarse["time"] - 1e-12)
    assert np.allclose(fine["time"][idx], coarse["time"], atol=1e-12)
    assert coarse["mesh.impacts"][-1] > 5
    for name in out:
        err = rel_max_err(fine[name][idx], coarse[name])
        print(f"{name}: {err:.2e}")
        assert err < 1e-6, name


def test_free_rattle_conserves_energy(gearstage):
    sv = {
        "mesh.d": 0.0,
        "mesh.d_gap": 0.0,
        "mesh.stiffnessModel": 1,
        "te.amplitude[1]": 0.0,
        "delta_start": 1e-4 + 2e-5,  # 20 um into the drive flank, at rest
        "rtol": 1e-10,
    }
    r = simulate(gearstage, 0.12, 1e-4, sv, ["energy.stored", "mesh.impacts", "mesh.contact", "energy.input"])
    e = r["energy.stored"]
    drift = np.max(np.abs(e - e[0])) / e[0]
    print(f"impacts {r['mesh.impacts'][-1]}, energy drift {drift:.2e}")
    assert r["mesh.impacts"][-1] >= 100
    assert set(np.unique(r["mesh.contact"])) == {-1, 0, 1}
    assert abs(e[0] - 0.5 * K_MEAN * 2e-5**2) < 1e-12 * e[0]
    assert drift < 1e-8
    assert np.all(r["energy.input"] == 0)


def test_damped_energy_balance(gearstage):
    # Run-up from rest against a partial load, with backlash, TE, Fourier stiffness, damping.
    sv = {"flange_a.tau": TAU_RATED, "flange_b.tau": -0.6 * TAU_RATED * RB_B / RB_A, "mesh.d_gap": 50.0}
    r = simulate(
        gearstage,
        0.1,
        1e-4,
        sv,
        ["energy.stored", "energy.input", "energy.dissipated", "energy.excitation", "mesh.impacts"],
    )
    stored = r["energy.stored"] - r["energy.stored"][0]
    balance = r["energy.input"] + r["energy.excitation"] - r["energy.dissipated"] - stored
    turnover = np.max(np.abs(r["energy.input"]) + np.abs(r["energy.dissipated"]) + np.abs(r["energy.excitation"]))
    print(f"balance {np.max(np.abs(balance)) / turnover:.2e} of {turnover:.3e} J")
    assert r["energy.dissipated"][-1] > 0
    assert np.all(np.diff(r["energy.dissipated"]) >= -1e-15)
    assert np.max(np.abs(balance)) < 1e-6 * turnover


def test_damped_balance_without_excitation_is_input_minus_dissipated(gearstage):
    # Constant stiffness, no TE: nothing but the torques and the damping changes the energy,
    # so input - dissipated - (stored - stored(0)) = 0 and the excitation work is exactly 0.
    sv = {"flange_a.tau": TAU_RATED, "flange_b.tau": -0.6 * TAU_RATED * RB_B / RB_A, "mesh.d_gap": 50.0,
          "mesh.stiffnessModel": 1, "te.amplitude[1]": 0.0}
    r = simulate(gearstage, 0.1, 1e-4, sv, ["energy.stored", "energy.input", "energy.dissipated", "energy.excitation", "mesh.impacts"])
    stored = r["energy.stored"] - r["energy.stored"][0]
    balance = r["energy.input"] - r["energy.dissipated"] - stored
    turnover = np.max(np.abs(r["energy.input"]) + np.abs(r["energy.dissipated"]))
    print(f"balance {np.max(np.abs(balance)) / turnover:.2e}, impacts {r['mesh.impacts'][-1]}")
    assert np.all(r["energy.excitation"] == 0.0)
    assert r["mesh.impacts"][-1] >= 1 and r["energy.dissipated"][-1] > 0
    assert np.max(np.abs(balance)) < 1e-6 * turnover


def test_excitation_follows_the_rotation(gearstage):
    # Constant accelerating torque, no load: the stiffness is periodic in phi_a, not in time.
    kc, z, phase0 = 3.27e7, 14, 0.3
    sv = {"flange_a.tau": 50.0, "te.amplitude[1]": 0.0, "mesh.phase0": phase0, "backlash": 0.0}
    r = simulate(gearstage, 0.2, 1e-4, sv, ["mesh.k", "flange_a.phi", "flange_a.w"])
    phi = r["flange_a.phi"]
    assert phi[-1] > 4 * 2 * math.pi  # several revolutions
    assert np.allclose(r["mesh.k"], K_MEAN + kc * np.cos(z * phi + phase0), rtol=1e-12, atol=0)
    # In time, the mesh period shrinks as the pinion speeds up: successive maxima of k get closer.
    k = r["mesh.k"]
    peaks = np.where((k[1:-1] > k[:-2]) & (k[1:-1] >= k[2:]))[0] + 1
    gaps = np.diff(r["time"][peaks])
    assert gaps[-1] < 0.5 * gaps[1]
    # And each peak sits at the same mesh phase.
    ph = np.mod(z * phi[peaks] + phase0 + math.pi, 2 * math.pi) - math.pi
    assert np.max(np.abs(ph)) < 2 * math.pi * 0.05


def test_a_brief_contact_driven_by_a_fast_te_is_not_missed(gearstage):
    # In free flight delta is constant and the solver would take its largest steps, but the
    # contact indicator follows the TE. Two TE terms of orders 112 and 113 beat: the teeth
    # touch only near the envelope maximum (t ~ 19 ms), during ~16 us (half a TE period is 180 us).
    A, w, b = 1e-5, W_RATED, 1e-4
    e = lambda t: A * (math.sin(112 * w * t) + math.sin(113 * w * t + math.pi))  # noqa: E731
    ts = np.linspace(0.0, 0.03, 3_000_001)
    ev = A * (np.sin(112 * w * ts) + np.sin(113 * w * ts + math.pi))
    thr = ev.max() - 0.02 * A
    i = int(np.argmax(ev > thr))
    from scipy.optimize import brentq

    t_first = brentq(lambda t: e(t) - thr, ts[i - 1], ts[i])
    sv = {
        "excitation": 2, "w_ref": w, "mesh.d": 0.0, "mesh.stiffnessModel": 1,
        "te.amplitude[1]": A, "te.order[1]": 112.0, "te.amplitude[2]": A, "te.order[2]": 113.0, "te.phase[2]": math.pi,
        "delta_start": -b + thr,  # back flank touches when e > thr
    }
    r = simulate(gearstage, 0.03, 1e-6, sv, ["mesh.impacts", "mesh.contact"])
    first = int(np.argmax(r["mesh.impacts"] > 0))
    assert r["mesh.impacts"][-1] >= 1
    assert r["time"][first - 1] < t_first <= r["time"][first] + 1e-12
    assert r["mesh.contact"][first] == -1


@pytest.mark.parametrize("t_m", 1.25e-3 + 1e-4 * np.arange(7))
def test_a_graze_from_the_flight_itself_is_not_missed(gearstage, t_m):
    # Pinion torque ramp tau_a = c0 + c1*t (given by its derivative): the relative motion in
    # the gap is the cubic x = x0 + K*(c0 t^2/2 + c1 t^3/6), K = rb_a/J_a, which turns back at
    # t_m = -2 c0/c1 after touching the drive flank by eps = 0.1 um for ~50 us. The solver
    # steps up to 1e-4 s there (the cubic is integrated exactly), so only the interior
    # indicator samples can see the touch.
    from masters import open_slave
    from scipy.optimize import brentq

    K, c0, eps, b = RB_A / J_A, 10.0, 1e-7, 1e-4
    c1 = -2 * c0 / t_m
    x0 = b - K * c0 * t_m**2 / 6 + eps
    x = lambda t: x0 + K * (c0 * t**2 / 2 + c1 * t**3 / 6)  # noqa: E731
    t_touch = brentq(lambda t: x(t) - b, 0.0, t_m)
    s, _, vr = open_slave(gearstage, "graze")
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setReal([vr["te.amplitude[1]"], vr["mesh.d"], vr["delta_start"]], [0.0, 0.0, x0])
    s.exitInitializationMode()
    s.setReal([vr["flange_a.tau"]], [c0])
    s.setRealInputDerivatives([vr["flange_a.tau"]], [1], [c1])
    s.doStep(0.0, 2.5e-3)  # one communication step: the solver chooses its own steps
    impacts = s.getInteger([vr["mesh.impacts"]])[0]
    s.terminate()
    s.freeInstance()
    assert impacts >= 1, f"the graze of the drive flank at t = {t_touch:.6f} s was missed"
