"""Issue 9: the analysis package gearfmu (python/gearfmu) on dist/GearStage.fmu."""
import math

import numpy as np
import pytest

from gearfmu import nondim
from gearfmu.fmu import Slave
from gearfmu.sweep import Case, Settings, sample, sweep


def test_mapping_round_trips_and_names_every_broken_condition():
    nd = nondim.Dimensionless(h=0.07, alpha=0.1, f_sr=0.3, f_e=0.2, omega=1.3)
    gear = nondim.Gear(J_a=0.002, backlash=3e-4)
    p = nondim.to_fmu(nd, gear)
    back, g2 = nondim.from_fmu(p)
    assert g2 == gear
    for k in ("h", "alpha", "f_sr", "f_e", "omega"):
        assert getattr(back, k) == pytest.approx(getattr(nd, k), rel=1e-14)
    for key, bad, what in [
        ("mesh.noPulling", True, "noPulling"),
        ("mesh.d_gap", 0.0, "d_gap"),
        ("excitation", 1, "excitation"),
        ("te.phase[1]", 0.0, "te.phase[1]"),
        ("flange_b.tau", 0.0, "balance"),
        ("mesh.k_cos[2]", 1.0, "k_cos[2]"),
    ]:
        q = dict(p, **{key: bad})
        with pytest.raises(ValueError, match=what.replace("[", r"\[").replace("]", r"\]")):
            nondim.from_fmu(q)


def test_mapping_puts_the_seed_003_operating_point_where_the_paper_has_it():
    # omega = z_a w_ref / omega_0: 1450 rpm is omega ~ 0.094 on the FMU's defaults.
    gear = nondim.Gear()
    assert 14 * (1450 * 2 * math.pi / 60) / gear.omega0 == pytest.approx(0.0939, abs=1e-4)
    assert nondim.w_ref(nondim.Dimensionless(omega=1.092), gear) == pytest.approx(
        1.092 * gear.omega0 / 14, rel=1e-15)


@pytest.fixture(scope="module")
def slave(gearstage):
    s = Slave(gearstage)
    yield s
    s.close()


def test_linear_case_matches_the_closed_form_to_1e_8(slave):
    """alpha = 0, f_sr = 3 (teeth never separate): u = 1 + f_sr + a cos(omega tau - phi)."""
    worst = 0.0
    for w in np.linspace(0.3, 1.6, 6):
        nd = nondim.Dimensionless(h=0.1, alpha=0.0, f_sr=3.0, f_e=0.1, omega=w)
        case = Case(nd, rtol=1e-11)
        T_tau = 2 * math.pi / w
        transient = int(math.ceil(230.0 / T_tau))  # e^(-h tau) < 1e-10
        slave.start(case.start_values())
        m = 32
        _, (u, udot) = sample(slave, case, Settings(transient=transient, samples=1, per_period=m))
        mean, a, phi = nondim.linear_response(nd)
        tau = 2 * math.pi * np.arange(1, m + 1) / m  # phase of each sample in the period
        want = mean + a * np.cos(tau - phi)
        want_dot = -a * w * np.sin(tau - phi)
        assert u.min() > 1.0
        # First harmonic of the samples: amplitude and phase.
        c = 2.0 / m * np.sum(u * np.exp(-1j * tau))
        worst = max(worst, abs(abs(c) - a), abs(-np.angle(c) - phi) * a,
                    np.max(np.abs(u - want)), np.max(np.abs(udot - want_dot)))
    print(f"linear closed form: worst deviation {worst:.2e}")
    assert worst < 1e-8, worst


def test_w_ref_is_tunable_through_fmi_and_travels_in_the_fmu_state(slave):
    case = Case(nondim.Dimensionless(omega=0.8))
    slave.start(case.start_values())
    T = nondim.period(case.nd)
    vr = slave.vr(["mesh.phase", "mesh.te", "mesh.delta"])
    slave.step_to(3 * T)
    before = slave.get(vr)
    w2 = nondim.w_ref(case.nd.replace(omega=0.9))
    slave.set("w_ref", w2)  # step mode: accepted
    assert slave.get(vr)[:2] == before[:2]  # phase and TE continuous at the change
    saved = slave.save()
    slave.step_to(3 * T + 1e-4)
    after = slave.get(vr)
    assert after[0] == pytest.approx(before[0] + 14 * w2 * 1e-4, rel=1e-12)
    slave.restore(saved)
    slave.step_to(3 * T + 1e-4)
    assert slave.get(vr) == after  # the restored state carries the phase accumulator
    slave.free_state(saved)
    with pytest.raises(Exception):
        slave.set("J_a", 0.5)  # fixed parameters stay refused in step mode


@pytest.mark.parametrize("omega,period", [(0.4, 1), (0.6, 1), (0.8, 2), (1.82, 1)])
def test_poincare_points_match_the_scipy_reference_on_periodic_attractors(slave, omega, period):
    """Independent scipy integration of eq. 6 (regions with their own RHS, events at |u| = 1)
    and the FMU from the same start: 6 section points after 130 periods agree to 1e-8.
    0.4: no contact loss; 0.6 and 1.82: period 1 with one impact a period; 0.8: period 2."""
    from nondim_reference import sections

    nd = nondim.Dimensionless(omega=omega)
    ref = sections(nd, 1.044, 0.0, 130, 6)
    assert np.max(np.abs(ref[period:] - ref[:-period])) < 1e-7  # periodic attractor
    if period == 2:
        assert abs(ref[1, 0] - ref[0, 0]) > 0.1  # and truly period 2
    case = Case(nd, rtol=1e-11, u0=1.044)
    slave.start(case.start_values())
    p, _ = sample(slave, case, Settings(transient=130, samples=6, per_period=1))
    d = max(np.max(np.abs(p.u - ref[:, 0])), np.max(np.abs(p.udot - ref[:, 1])))
    print(f"omega={omega}: FMU vs scipy {d:.2e}, impacts in 6 periods {p.impacts}")
    assert d < 1e-8
    assert (p.impacts > 0) == (omega != 0.4)


def test_lyapunov_of_the_linear_case_is_minus_h():
    from gearfmu.lyapunov import largest

    lam = largest(Case(nondim.Dimensionless(h=0.1, alpha=0.0, f_sr=3.0, f_e=0.1, omega=0.9), rtol=1e-10),
                  transient=50, n=300)
    print(f"linear case: lambda = {lam:.6f}, exact -0.1")
    assert abs(lam + 0.1) < 1e-3


def test_seed_003_chaos_above_resonance_and_none_below():
    """Seed 003, Fig. 2 / Fig. 10: h=0.06, alpha=0.065, f_sr=0.044, f_e=0.1. A strange
    attractor (positive largest exponent) at omega = 1.092; negative exponents below resonance."""
    from gearfmu.lyapunov import largest

    lam = {w: largest(Case(nondim.Dimensionless(omega=w), rtol=1e-10), transient=300, n=300)
           for w in (0.5, 0.7, 0.9, 1.092)}
    print("seed 003 exponents:", {k: round(v, 4) for k, v in lam.items()})
    assert lam[1.092] > 0.01
    assert all(lam[w] < -0.005 for w in (0.5, 0.7, 0.9))


def test_a_sweep_on_a_two_worker_local_cluster_equals_the_serial_sweep():
    from gearfmu.executor import DaskExecutor

    case = Case(nondim.Dimensionless())
    st = Settings(transient=40, samples=8, per_period=4, lyapunov=5)
    w = np.linspace(0.5, 1.6, 12)
    serial = sweep(case, "omega", w, st, chunk=3)
    ex = DaskExecutor(n_workers=2)
    try:
        dask = sweep(case, "omega", w, st, executor=ex, chunk=3)
        ran_on = ex.client.run(lambda: __import__("os").getpid())
    finally:
        ex.close()
    assert len(ran_on) == 2
    assert [p.value for p in dask] == [p.value for p in serial]
    for a, b in zip(serial, dask):
        assert np.array_equal(a.u, b.u) and np.array_equal(a.udot, b.udot)
        assert a.stats == b.stats and a.impacts == b.impacts
        assert a.frac_gap == b.frac_gap and a.lyapunov == b.lyapunov


def test_seed_003_more_damping_stiffness_modulation_or_load_remove_the_chaos():
    """Seed 003, Figs. 3, 5, 6 and its conclusions, at omega = 1.092: raising h, alpha or f_sr
    makes the largest exponent negative; raising f_e (Fig. 4) keeps it positive."""
    from gearfmu.lyapunov import largest

    base = nondim.Dimensionless(omega=1.092)
    lam = {k: largest(Case(base.replace(**{k: v}), rtol=1e-10), transient=300, n=200)
           for k, v in (("h", 0.12), ("alpha", 0.2), ("f_sr", 0.2), ("f_e", 0.2))}
    print("omega=1.092 exponents:", {k: round(v, 4) for k, v in lam.items()})
    assert lam["h"] < -0.01 and lam["alpha"] < -0.01 and lam["f_sr"] < -0.01
    assert lam["f_e"] > 0.01


def test_continuation_shows_the_softening_jump_and_hysteresis_where_scipy_does():
    """Primary resonance of a backlash case (h=0.05, alpha=0, f_sr=0.1, f_e=0.1), up and down
    sweeps carrying the state (w_ref tuned at a section). The FMU's max u per frequency and the
    jump frequencies equal those of the scipy continuation of eq. 6."""
    from nondim_reference import continuation
    from gearfmu.plots import jumps

    nd = nondim.Dimensionless(h=0.05, alpha=0.0, f_sr=0.1, f_e=0.1)
    w = np.round(np.arange(0.54, 0.781, 0.02), 10)
    st = Settings(transient=40, samples=4, per_period=16)
    case = Case(nd, rtol=1e-10)
    found = {}
    for mode, order in (("up", w), ("down", w[::-1])):
        pts = sweep(case, "omega", w, st, mode=mode)
        fmu_max = np.array([p.stats["u"]["max"] for p in pts])
        ref_max = continuation(nd, list(order), 1.1, 0.0, 40, 4, 16)
        diff = np.max(np.abs(fmu_max - ref_max))
        print(f"continuation {mode}: max u FMU vs scipy {diff:.2e}")
        assert diff < 1e-6, diff
        j = jumps(pts, "max", 0.1)
        ref_j = [i for i in range(len(ref_max) - 1) if abs(ref_max[i + 1] - ref_max[i]) > 0.1]
        assert j == ref_j and len(j) == 1
        found[mode] = (pts[j[0]].value, pts[j[0] + 1].value)
    print("jumps (from, to):", found)
    # Hysteresis: the up sweep jumps at a higher frequency than the down sweep.
    assert min(found["up"]) > max(found["down"])


def test_continuation_across_a_stiffness_switch_keeps_the_stiffness_switching():
    """Regression: seed 004's rectangular stiffness switches at phase 2 pi n, exactly at the
    Poincaré sections where continuation tunes w_ref. Before the fix the mode after the tuning
    could stay in the old segment for ever (u constant at the k_min equilibrium)."""
    from gearfmu.cli import CASES

    case = CASES["seed004"].with_param("f_sr", 0.3)
    st = Settings(transient=100, samples=5, per_period=32)
    up = sweep(case, "omega", [0.6, 0.62, 0.64], st, mode="up")
    ind = sweep(case, "omega", [0.6, 0.62, 0.64], st)
    for a, b in zip(up, ind):
        assert a.stats["u"]["max"] - a.stats["u"]["min"] > 0.1
        assert a.stats["u"]["max"] == pytest.approx(b.stats["u"]["max"], abs=1e-6)
