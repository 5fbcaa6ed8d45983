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
