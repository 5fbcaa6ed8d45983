"""Model Exchange (FMI 2.0) of the gearfmu FMUs in fmpy: the same FMU solved by fmpy's CVODE
(BDF, atol = rtol * the FMU's nominals) against its own Co-Simulation integrator, against
closed forms, and the configurations that have no Model Exchange form refused by name.

1. GearStage `seed003_rated` and `light_rattle` (tests/scenarios): fmpy.simulate_fmu in ME
   against CS at the FMU's rtol = 1e-12, every sample of the flange angles and speeds,
   mesh.delta, mesh.force and the four energy outputs, within 1e-7 of each signal's range over
   the window where the CS run agrees with itself at rtol 1e-11 to 1e-7 of the range (the
   trajectory's own sensitivity: the floor). CVODE's global error at relative_tolerance 1e-10
   is above that limit (1.2e-6 of the force's range at rated load, whose range is 1/27 of its
   mean; 1.9e-4 in the rattle, where every event restarts CVODE at order 1), so the test also
   shows that the difference shrinks as CVODE's tolerance does (ME and CS solve the same
   equations; it is CVODE's error, not a model difference) and asserts the limit at the
   tight CVODE tolerance of each scenario (TIGHT).
2. The state events of an ME run are the impacts: every contact onset counted from CVODE's
   roots equals the FMU's mesh.impacts in ME and in CS.
3. The seed 001 closed form (linear mesh, sinusoidal profile error, test_physics.py) in ME.
4. Wave shafts and TLM couplings are refused at fmi2ExitInitializationMode in ME with a
   message naming the variable; the same configurations run in CS, the fixed ones in ME.
5. The Load ramp's kink at t_ramp is a time event (nextEventTime) in ME: ME against CS and
   against the closed form of the ramp and plateau."""
import re

import numpy as np
import pytest
from conftest import J_A, J_B, K_MEAN, M_RED, RB_A, RB_B, ROOT, W_RATED, read_scenario, rel_max_err, simulate
from fmpy.fmi1 import FMICallException
from masters import outputs_for
from me_runs import Log, cs_loop, me_loop, simulate_cs, simulate_me
from test_physics import closed_form_delta

SIGNALS = ["flange_a.phi", "flange_b.phi", "flange_a.w", "flange_b.w", "mesh.delta", "mesh.force",
           "energy.input", "energy.dissipated", "energy.excitation", "energy.stored"]
CS_RTOL, FLOOR_RTOL = 1e-12, 1e-11  # CS reference; CS at the next tolerance gives the floor
LIMIT = 1e-7  # of each signal's range
# Tight CVODE tolerance per scenario (measured; ME - CS at each in test_me_matches_cs). In the
# rattle, where CVODE restarts at order 1 after each of its ~250 events, 1e-15 is needed to be
# well below the limit (1e-14 leaves 8.3e-8 of the force's range); at rated load 1e-13 is, and
# tighter tolerances only add the round-off of more steps to energy.stored, whose range is
# 2.7e-6 of its value, so that 1e-8 of the range is 3e-14 of the value (1e-15: 5.5e-8).
TIGHT = {"seed003_rated": 1e-13, "light_rattle": 1e-15}
# Smallest number of CS impacts inside the comparison window.
MIN_IMPACTS = {"seed003_rated": 0, "light_rattle": 10}


def range_errors(a, b, names, n=None):
    """Per signal: max |a - b| over the first n samples / range of b (over the whole run)."""
    return {k: float(np.max(np.abs(a[k][:n] - b[k][:n])) / np.ptp(b[k])) for k in names}


@pytest.mark.parametrize("scenario", ["seed003_rated", "light_rattle"])
def test_me_matches_cs(gearstage, scenario):
    """ME (fmpy CVODE) against CS (rtol 1e-12) on the scenario's grid, over the window where
    CS at rtol 1e-11 stays within 1e-7 of the range of CS at 1e-12 (all signals); the window
    must be non-trivial (at least MIN_IMPACTS impacts; rated load: the whole run). Asserted:
    every signal within 1e-7 of its range at the TIGHT CVODE tolerance; the difference
    decreasing from relative_tolerance 1e-10 over 1e-12 to TIGHT, by at least 100 in all (so
    the 1e-10 difference is CVODE's error); mesh.impacts equal to CS's at every output point
    of the window (TIGHT) and at the end (every tolerance)."""
    stop, step, sv = read_scenario(scenario)
    outs = SIGNALS + ["mesh.impacts"]
    cs = simulate_cs(gearstage, stop, step, sv, outs, CS_RTOL)
    cs_floor = simulate_cs(gearstage, stop, step, sv, outs, FLOOR_RTOL)
    floor = np.max([np.abs(cs_floor[k] - cs[k]) / np.ptp(cs[k]) for k in SIGNALS], axis=0)
    above = np.flatnonzero(floor > LIMIT)
    n = int(above[0]) if len(above) else len(floor)
    t_window, impacts_window = float(cs["time"][n - 1]), int(cs["mesh.impacts"][n - 1])
    print(f"\n{scenario}: floor window {t_window:.4f} s of {stop} s, {impacts_window} impacts, "
          f"max floor {floor[:n].max():.1e}")
    assert impacts_window >= MIN_IMPACTS[scenario]
    if MIN_IMPACTS[scenario] == 0:
        assert n == len(floor), "no impacts: the trajectory should not be sensitive at all"
    errs = {}
    for rtol in (1e-10, 1e-12, TIGHT[scenario]):
        me = simulate_me(gearstage, stop, step, sv, outs, rtol)
        assert np.array_equal(me["time"], cs["time"])
        errs[rtol] = range_errors(me, cs, SIGNALS, n)
        print(f"  ME rtol {rtol:g}: " + ", ".join(f"{k} {v:.1e}" for k, v in errs[rtol].items())
              + f"; impacts ME {me['mesh.impacts'][-1]}, CS {cs['mesh.impacts'][-1]}")
        assert me["mesh.impacts"][-1] == cs["mesh.impacts"][-1]
    assert np.array_equal(me["mesh.impacts"][:n], cs["mesh.impacts"][:n])
    tight = errs[TIGHT[scenario]]
    assert max(tight.values()) < LIMIT, tight
    for k in ("flange_a.w", "mesh.delta", "mesh.force"):
        e = [errs[r][k] for r in (1e-10, 1e-12, TIGHT[scenario])]
        assert e[0] > e[1] > e[2] and e[0] > 100 * e[2], (k, e)


def test_me_state_events_are_the_impacts(gearstage):
    """light_rattle in an ME loop of our own on FMU2Model and fmpy's CVODE (me_runs.me_loop,
    rtol 1e-12), every event-mode entry recorded.

    Counted: the contact onsets, i.e. events at which CVODE reports a root of the drive-flank
    indicator z0 rising through 0 or of the back-flank indicator z1 falling through 0 while
    the mesh was in the gap (mesh.contact = 0 in continuous-time mode before the event). The
    separations (z0 falling in drive contact, z1 rising in back contact) and the noPulling
    regime switches (z2, z3) are zero crossings too, but no impacts. Asserted, each of which
    the FMU could fail: every onset switches the contact to that flank and increments
    mesh.impacts by exactly 1; every other event leaves mesh.impacts unchanged and every
    separation ends in the gap; separations - onsets = contact at the start - contact at the
    end; the number of onsets equals mesh.impacts at the end of this run, of fmpy's own ME
    master (simulate_fmu) and of the CS run; fmpy's master handles as many events as the loop
    (two extra rows per event with record_events); both flanks are hit."""
    stop, step, sv = read_scenario("light_rattle")
    run = me_loop(gearstage, stop, step, sv, ["mesh.x"], 1e-12)
    onsets = drive = back = separations = 0
    for e in run.events:
        assert e.state and not e.time and any(e.roots), e
        c0, c1 = e.before["mesh.contact"], e.after["mesh.contact"]
        di = e.after["mesh.impacts"] - e.before["mesh.impacts"]
        onset_d = e.roots[0] == 1 and c0 == 0
        onset_b = e.roots[1] == -1 and c0 == 0
        if onset_d or onset_b:
            onsets += 1
            drive += onset_d
            back += onset_b
            assert c1 == (1 if onset_d else -1) and di == 1, e
        else:
            assert di == 0, e
            if (e.roots[0] == -1 and c0 == 1) or (e.roots[1] == 1 and c0 == -1):
                separations += 1
                assert c1 == 0, e
    me = simulate_me(gearstage, stop, step, sv, ["mesh.impacts", "mesh.contact"], 1e-12)
    me_events = simulate_me(gearstage, stop, step, sv, ["mesh.impacts"], 1e-12, record_events=True)
    cs = simulate_cs(gearstage, stop, step, sv, ["mesh.impacts", "mesh.contact"], CS_RTOL)
    impacts_loop = run.events[-1].after["mesh.impacts"]
    n_fmpy_events = (len(me_events) - len(me)) // 2
    print(f"\nevents {len(run.events)} (fmpy's master {n_fmpy_events}), onsets {onsets} "
          f"(drive {drive}, back {back}), separations {separations}; mesh.impacts: loop {impacts_loop}, "
          f"simulate_fmu ME {me['mesh.impacts'][-1]}, CS {cs['mesh.impacts'][-1]}")
    assert drive > 0 and back > 0
    assert onsets == impacts_loop == me["mesh.impacts"][-1] == cs["mesh.impacts"][-1]
    assert n_fmpy_events == len(run.events)
    assert run.final == {"mesh.contact": int(me["mesh.contact"][-1]), "mesh.impacts": impacts_loop}
    assert separations - onsets == abs(run.initial["mesh.contact"]) - abs(run.final["mesh.contact"])


@pytest.mark.parametrize("rtol, limit", [(1e-10, 1e-6), (1e-12, 1e-7)])
def test_seed001_closed_form_in_me(gearstage, rtol, limit):
    """test_physics.py's closed form (the seed 001 relative displacement with a profile error:
    no backlash, constant stiffness, sinusoidal TE, time-driven; m q'' + c q' + k q = F + k e
    + c e' from rest) with the FMU in Model Exchange: the CS test's limit 1e-6 at its tighter
    tolerance 1e-10, 1e-7 at 1e-12."""
    A, order, phase, w_ref = 1e-5, 14.0, 0.4, W_RATED
    d, tau_a, tau_b = 444.0, 50.0, -200.0
    F = M_RED * (RB_A * tau_a / J_A - RB_B * tau_b / J_B)
    sv = {"backlash": 0.0, "mesh.stiffnessModel": 1, "mesh.k_mean": K_MEAN, "mesh.d": d, "excitation": 2,
          "w_ref": w_ref, "te.amplitude[1]": A, "te.order[1]": order, "te.phase[1]": phase,
          "flange_a.tau": tau_a, "flange_b.tau": tau_b}
    r = simulate_me(gearstage, 0.02, 1e-5, sv, ["mesh.delta", "mesh.te"], rtol)
    ref = closed_form_delta(r["time"], M_RED, d, K_MEAN, F, A, order * w_ref, phase)
    err = rel_max_err(r["mesh.delta"], ref)
    print(f"\nclosed form in ME, CVODE rtol {rtol:g}: max rel error {err:.3e}")
    assert err < limit
    assert np.allclose(r["mesh.te"], A * np.sin(order * w_ref * r["time"] + phase), rtol=0, atol=1e-15)


DRIVE_MASSLESS = {f"shaft[{k}].shaftModel": 1 for k in range(1, 10)}
# (FMU, scenario, changes, the variable the refusal must name, changes that make it ME-able)
REFUSED = [
    ("Shaft", "shaft_wave", {}, "shaftModel", {"shaftModel": 1}),
    ("Shaft", "shaft_tlm_massless", {}, "coupling", {"coupling": 1}),
    ("GearStage", "gear_tlm", {}, "flange_a.coupling", {"flange_a.coupling": 1, "flange_b.coupling": 1}),
    ("Load", "load_tlm", {}, "flange.coupling", {"flange.coupling": 1}),
    ("InductionMotor", "motor_tlm", {}, "flange.coupling", {"flange.coupling": 1}),
    ("Drivetrain", "drivetrain_startup", {}, "shaft[1].shaftModel", DRIVE_MASSLESS),  # the default: wave shafts
    ("Drivetrain", "drivetrain_startup", dict(DRIVE_MASSLESS, **{"shaft[3].shaftModel": 2}), "shaft[3].shaftModel",
     {"shaft[3].shaftModel": 1}),
    ("Drivetrain", "drivetrain_tlm", DRIVE_MASSLESS, "motor.coupling", {"motor.coupling": 1, "load.coupling": 1}),
]


@pytest.mark.parametrize("fmu_stem, scenario, changes, variable, fix", REFUSED,
                         ids=[f"{r[0]}-{r[3]}" for r in REFUSED])
def test_wave_and_tlm_refused_in_me(fmu_stem, scenario, changes, variable, fix):
    """In ME, fmi2ExitInitializationMode returns fmi2Error and logs one error message that
    starts with the function's name and names the refused variable (and no other of the
    kind); the same configuration runs in CS without an error message and with finite
    outputs; with `fix` it runs in ME (the refusal is specific). Drivetrain runs: 5 ms."""
    fmu = str(ROOT / "dist" / f"{fmu_stem}.fmu")
    stop, step, sv = read_scenario(scenario)
    stop = min(stop, 5e-3)
    sv.update(changes)
    log = Log()
    with pytest.raises(FMICallException) as exc:
        me_loop(fmu, stop, step, sv, [], 1e-8, logger=log)
    assert exc.value.function == "fmi2ExitInitializationMode" and exc.value.status == 3
    errors = log.errors()
    assert len(errors) == 1, log.messages
    msg = errors[0][2]
    print(f"\n{fmu_stem}: {msg}")
    assert msg.startswith("fmi2ExitInitializationMode")
    named = re.findall(r"(?<![\w.\[\]])([\w\[\]]+(?:\.[\w\[\]]+)*):", msg)
    assert variable in named, (variable, named)
    assert not [v for v in named if v != variable and v.split(".")[-1] in ("shaftModel", "coupling")], named
    # CS: the same configuration runs.
    outs = outputs_for(fmu_stem, scenario)
    cs_log = Log()
    r = cs_loop(fmu, stop, step, sv, outs, cs_log)
    assert not cs_log.errors(), cs_log.errors()
    assert len(r) == int(round(stop / step)) + 1 and all(np.all(np.isfinite(r[k])) for k in outs)
    # ME with the fix: runs.
    me = me_loop(fmu, stop, step, dict(sv, **fix), outs, 1e-8)
    assert me.time[-1] == pytest.approx(stop) and all(np.all(np.isfinite(me[k])) for k in outs)


LOAD = str(ROOT / "dist" / "Load.fmu")


def ramp_closed_form(t, J, tau0, t_ramp, tau_flange, tau_ext, phi0, w0):
    """J w' = T + tau0 min(t/t_ramp, 1) (T = flange.tau + tau_ext, constant), w(0) = w0,
    phi(0) = phi0: up to t_ramp w = w0 + (T t + tau0 t^2/(2 t_ramp))/J, phi = phi0 + w0 t +
    (T t^2/2 + tau0 t^3/(6 t_ramp))/J; after it constant acceleration (T + tau0)/J from
    the values at t_ramp. Returns phi, w, a, tau_load (= the law's torque + tau_ext)."""
    t = np.asarray(t, float)
    T = tau_flange + tau_ext
    u = np.minimum(t, t_ramp)
    s = np.maximum(t - t_ramp, 0.0)
    w1 = w0 + (T * u + tau0 * u**2 / (2 * t_ramp)) / J
    p1 = phi0 + w0 * u + (T * u**2 / 2 + tau0 * u**3 / (6 * t_ramp)) / J
    M = tau0 * np.minimum(t / t_ramp, 1.0)
    return p1 + w1 * s + (T + tau0) * s**2 / (2 * J), w1 + (T + tau0) * s / J, (T + M) / J, M + tau_ext


def test_load_ramp_kink_is_a_time_event():
    """Load law 2 (tau0 min(t/t_ramp, 1)), load_ramp scenario with t_ramp = 0.4567891 s off the
    0.01 s output grid, start angle and speed not 0. Asserted: the FMU announces nextEventTime
    = t_ramp at initialization and nothing after it; our ME loop has exactly one event, a time
    event at t = t_ramp; fmpy's master stops there too (a recorded row at t_ramp); ME at CVODE
    rtol 1e-10 within 1e-9 of the range of CS (rtol 1e-12) for angle, speed, acceleration and
    tau_load; ME at rtol 1e-12 and CS within 1e-10 of the range of the closed form
    (ramp_closed_form)."""
    stop, _, sv = read_scenario("load_ramp")
    step, t_ramp = 0.01, 0.4567891
    J, tau0, phi0, w0 = 500.0, -1.4e5, 0.2, 3.0
    sv.update({"law": 2, "t_ramp": t_ramp, "J": J, "tau0": tau0, "phi_start": phi0, "w_start": w0})
    outs = ["flange.phi", "flange.w", "flange.a", "tau_load"]
    loop = me_loop(LOAD, stop, step, sv, outs, 1e-12)
    print(f"\nnextEventTime announced: {loop.next_event_times}; events: {[(e.t, e.time) for e in loop.events]}")
    assert loop.next_event_times == [t_ramp]
    assert len(loop.events) == 1 and loop.events[0].time and not loop.events[0].state
    assert loop.events[0].t == t_ramp
    recorded = simulate_me(LOAD, stop, step, sv, ["flange.w"], 1e-10, record_events=True)
    assert np.any(recorded["time"] == t_ramp) and not np.any(np.isclose(np.arange(0, stop + step / 2, step), t_ramp))
    cs = simulate_cs(LOAD, stop, step, sv, outs, 1e-12)
    me = simulate_me(LOAD, stop, step, sv, outs, 1e-10)
    assert np.array_equal(me["time"], cs["time"])
    e_cs = range_errors(me, cs, outs)
    print("ME (1e-10) vs CS: " + ", ".join(f"{k} {v:.1e}" for k, v in e_cs.items()))
    assert max(e_cs.values()) < 1e-9, e_cs
    ref = dict(zip(outs, ramp_closed_form(loop.time, J, tau0, t_ramp, sv["flange.tau"], sv["tau_ext"], phi0, w0)))
    for name, run in (("ME loop (1e-12)", loop), ("CS", cs)):
        e = {k: float(np.max(np.abs(run[k] - ref[k])) / np.ptp(ref[k])) for k in outs}
        print(f"{name} vs closed form: " + ", ".join(f"{k} {v:.1e}" for k, v in e.items()))
        assert max(e.values()) < 1e-10, (name, e)
