"""The drive motor - massless shaft - GearStage - massless shaft - Load assembled from five
Model Exchange FMUs (dist/InductionMotor.fmu, Shaft.fmu twice with shaftModel = 1,
GearStage.fmu, Load.fmu) in the small ME master of me_master.py (scipy Radau, the FMUs'
event indicators as terminal events, time events, the Jacobian from the FMUs' directional
derivatives), against the monolithic Drivetrain FMU with the same data (n = 1 stage, both
shafts massless) run in Co-Simulation by its own Dormand-Prince solver at rtol 1e-10 and
maxStep 1e-5 (a different integrator and its own event location: the reference shares
with the assembly only the physics code).

Data: every parameter of a part is the Drivetrain's start value of the same row (stage[1].*
for GearStage, shaft[1].*, shaft[2].* for the Shafts, motor.*, load.*: the seed 000 drive's
stage 1, shafts 1 and 2 and Krause's 500 hp motor) after the scenario's changes, which both
sides get; the parts' own start parameters (angles, speeds, deflection 0, no start in
equilibrium, rigid bearings) are the Drivetrain's start state. Scenario: switching the motor
on at rest (the electromagnetic transient with its 60 Hz torque pulsation), 100 um of
backlash on the mesh (the pulsation opens and closes it: contact changes and noPulling
regimes are state events), a load of 60 kg.m2 with a torque ramp to -3000 N.m at 0.03 s (its
end is a time event), 0.05 s.

Checked: (1) the assembly equals the Drivetrain to 1e-6 of each signal's range (motor
speed, mesh force, the four shaft end torques, load speed; measured 1e-9..1e-8) and the
contact state is the same at every sample, with the run's real dynamics asserted (air-gap
torque reversals, drive and back flank contacts, state and time events); (2) at three points
of the run (drive contact, gap, back contact) the master's Jacobian from directional
derivatives equals a central finite-difference Jacobian of the master's own right-hand side
to 1e-6 relative on the significant entries, and every entry's error is below 1e-6 of its
row's largest (scaled) entry, so a coupling the chain rule missed fails; (3) the same run with
jac=None (scipy's own finite differences) gives the same result to 1e-6 of the ranges: the
Jacobian changes the cost, not the answer. The rhs and Jacobian counts and run times are
printed (pytest -s); the module runs on one xdist worker (its module fixture is the longest
part). Last, the master refuses a wiring its evaluation order cannot serve."""
import math

import numpy as np
import pytest
from conftest import ROOT, model_description, simulate
from me_master import Master, MeComponent

pytestmark = pytest.mark.xdist_group("me_assembly")

DIST = ROOT / "dist"
SAMPLE = 1e-4
T_OUT = np.arange(1, 501) * SAMPLE
STOP = T_OUT[-1]  # 0.05 s
RTOL = 1e-7  # the master's solver (measured deviation from the Drivetrain 1e-9..1e-8 of the ranges)
BOUND = 1e-6
# The scenario's changes to the Drivetrain defaults, made on both sides.
SCENARIO = {"n": 1, "stage[1].backlash": 1e-4, "load.J": 60.0, "load.law": 2, "load.tau0": -3000.0,
            "load.t_ramp": 0.03}
SHAFTS = (1, 2)  # the chain's shafts (n + 1)
# Jacobian checkpoints [s]: drive contact, gap, back contact in this run (asserted).
CHECKPOINTS = (0.0125, 0.0182, 0.022)
# (assembly component, variable) -> Drivetrain output.
PAIRS = [(("motor", "flange.w"), "motor.w"), (("stage", "mesh.force"), "stage[1].force"),
         (("shaft1", "flange_a.tau"), "shaft[1].tau_a"), (("shaft1", "flange_b.tau"), "shaft[1].tau_b"),
         (("shaft2", "flange_a.tau"), "shaft[2].tau_a"), (("shaft2", "flange_b.tau"), "shaft[2].tau_b"),
         (("load", "flange.w"), "load.w")]
RECORD = {"motor": ["flange.w", "tau_el"], "stage": ["mesh.force", "mesh.contact"],
          "shaft1": ["flange_a.tau", "flange_b.tau"], "shaft2": ["flange_a.tau", "flange_b.tau"], "load": ["flange.w"]}


def fmu(name):
    path = DIST / f"{name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} missing: run scripts/build-fmus")
    return path


def typed(v):
    """A model variable's start value as Python bool/int/float (None for String)."""
    if v.type == "Boolean":
        return str(v.start).lower() in ("true", "1")
    if v.type in ("Integer", "Enumeration"):
        return int(v.start)
    if v.type == "String":
        return None
    return float(v.start)


def drivetrain_data():
    """The Drivetrain's parameters: its start values with SCENARIO and massless shafts whose
    stiffness is that of the row's steel shaft, c = G I_p / length."""
    md = model_description(fmu("Drivetrain"))
    data = {v.name: typed(v) for v in md.modelVariables if v.causality == "parameter"}
    changes = dict(SCENARIO)
    for j in SHAFTS:
        row = lambda k: data[f"shaft[{j}].{k}"]  # noqa: E731
        ip = math.pi * (row("d_outer") ** 4 - row("d_inner") ** 4) / 32
        changes[f"shaft[{j}].shaftModel"] = 1
        changes[f"shaft[{j}].c"] = row("G") * ip / row("length")
    data.update(changes)
    return data, changes


def part_parameters(name, prefix, data):
    """The parameters of part `name` taken from the Drivetrain rows `prefix`*: every
    parameter the part shares with the Drivetrain (String ones are empty in both)."""
    out = {}
    for v in model_description(fmu(name)).modelVariables:
        key = prefix + v.name
        if v.causality == "parameter" and key in data:
            if v.type == "String":
                assert data[key] is None or data[key] == "", key
                continue
            out[v.name] = data[key]
    return out


def assembly():
    """The five components and their connections (outputs straight to inputs, no sign
    changes: modelDescription/SIGN_CONVENTIONS.md, as examples/seed000/startup.connections)."""
    data, _ = drivetrain_data()
    ends = ["flange_a.phi", "flange_a.w", "flange_b.phi", "flange_b.w"]
    comps = [
        MeComponent(fmu("InductionMotor"), "motor", part_parameters("InductionMotor", "motor.", data),
                    inputs=["flange.tau"], outputs=["flange.phi", "flange.w"]),
        MeComponent(fmu("Shaft"), "shaft1", part_parameters("Shaft", "shaft[1].", data),
                    inputs=ends, outputs=["flange_a.tau", "flange_b.tau"], feedthrough=True),
        MeComponent(fmu("GearStage"), "stage", part_parameters("GearStage", "stage[1].", data),
                    inputs=["flange_a.tau", "flange_b.tau"],
                    outputs=["flange_a.phi", "flange_a.w", "flange_b.phi", "flange_b.w"]),
        MeComponent(fmu("Shaft"), "shaft2", part_parameters("Shaft", "shaft[2].", data),
                    inputs=ends, outputs=["flange_a.tau", "flange_b.tau"], feedthrough=True),
        MeComponent(fmu("Load"), "load", part_parameters("Load", "load.", data),
                    inputs=["flange.tau"], outputs=["flange.phi", "flange.w"]),
    ]
    conns = []
    for left, lp, shaft, right, rp in [("motor", "flange", "shaft1", "stage", "flange_a"),
                                       ("stage", "flange_b", "shaft2", "load", "flange")]:
        for v in ("phi", "w"):
            conns += [(left, f"{lp}.{v}", shaft, f"flange_a.{v}"), (right, f"{rp}.{v}", shaft, f"flange_b.{v}")]
        conns += [(shaft, "flange_a.tau", left, f"{lp}.tau"), (shaft, "flange_b.tau", right, f"{rp}.tau")]
    return Master(comps, conns)


def jacobian_check(master):
    """Directional-derivative Jacobian J against central differences D of the master's rhs at
    the current point (the FMUs' modes held, as in any rhs call), steps h_j = 1e-6 of the
    state's scale s_j = max(|y_j|, nominal_j). On the scaled entries |J_ij| s_j, an entry is
    significant above 1e-6 of its row's largest. Returns (largest |D - J|/|J| on the
    significant entries, largest |D - J| s_j / row maximum over all entries (a coupling the
    chain rule missed shows here), number of significant entries)."""
    t, y = master.t, master.y.copy()
    scale = np.maximum(np.abs(y), np.abs(master.nominals()))
    jac = master.jac(t, y)
    fd = np.zeros_like(jac)
    for j in range(master.n):
        h = 1e-6 * scale[j]
        e = np.zeros(master.n)
        e[j] = h
        fd[:, j] = (master.rhs(t, y + e) - master.rhs(t, y - e)) / (2 * h)
    master.evaluate(t, y)
    row = (np.abs(jac) * scale).max(axis=1, keepdims=True)
    zero = row[:, 0] == 0  # derivatives that depend on nothing (unused bearing states)
    assert np.all(fd[zero] == 0), "rows the Jacobian gives as 0 are not 0 in the differences"
    significant = (np.abs(jac) * scale > 1e-6 * row) & ~zero[:, None]
    rel = np.abs(fd - jac)[significant] / np.abs(jac)[significant]
    scaled_err = (np.abs(fd - jac) * scale)[~zero] / row[~zero]
    return float(rel.max()), float(scaled_err.max()), int(significant.sum())


def run_with_checks():
    """The assembled run with the master's Jacobian, stopping at CHECKPOINTS for the
    Jacobian check and to read the contact state there (the checks' own rhs/jac calls are
    not counted). Returns (rows, counts, checks, contacts)."""
    master = assembly()
    rows, checks, contacts = {}, [], []
    master.start(rtol=RTOL, use_jac=True)
    try:
        for t_stop in (*CHECKPOINTS, STOP):
            part = master.advance(t_stop, T_OUT, RECORD)
            for k, v in part.items():
                rows[k] = np.where(np.isnan(v), rows.get(k, v), v)
            if t_stop != STOP:
                st = master.by_name["stage"]
                contacts.append(st.fmu.getInteger([st.vr["mesh.contact"]])[0])
                saved = dict(master.counts)
                checks.append(jacobian_check(master))
                master.counts = saved
        counts = dict(master.counts, **{f"scipy_{k}": v for k, v in master.scipy.items()})
    finally:
        master.free()
    return rows, counts, checks, contacts


@pytest.fixture(scope="module")
def reference():
    import time

    _, changes = drivetrain_data()
    wall = time.perf_counter()
    r = simulate(str(fmu("Drivetrain")), STOP, SAMPLE, {**changes, "rtol": 1e-10, "maxStep": 1e-5},
                 [m for _, m in PAIRS] + ["stage[1].contact", "motor.tau_el"])
    wall = time.perf_counter() - wall
    assert np.allclose(r["time"][1:], T_OUT, rtol=0, atol=1e-12)
    print(f"\n[me_assembly] Drivetrain (CS, rtol 1e-10, maxStep 1e-5): {wall:.2f} s")
    return {k: r[k][1:] for k in r.dtype.names}


@pytest.fixture(scope="module")
def with_jac():
    import time

    wall = time.perf_counter()
    out = run_with_checks()
    return (*out, time.perf_counter() - wall)


def deviations(rows, ref):
    return {m: float(np.max(np.abs(rows[a] - ref[m])) / np.ptp(ref[m])) for a, m in PAIRS}


def report(label, dev, counts, wall):
    print(f"\n[me_assembly] {label}: {wall:.1f} s wall; rhs {counts['rhs']} (scipy nfev {counts['scipy_nfev']}), "
          f"jac {counts['jac']} (scipy njev {counts['scipy_njev']}), LU {counts['scipy_nlu']}, "
          f"steps {counts['scipy_steps']}, state events {counts['state_events']}, "
          f"time events {counts['time_events']}")
    for m, e in dev.items():
        print(f"    {m:16s} max deviation / range {e:.2e}")


def test_assembly_equals_the_drivetrain(reference, with_jac):
    rows, counts, _, _, wall = with_jac
    dev = deviations(rows, reference)
    report("assembly with the directional-derivative Jacobian vs Drivetrain", dev, counts, wall)
    # Real dynamics: the start-up torque pulsation reverses the air-gap torque, the mesh
    # leaves and closes its backlash (drive and back flank), the load ramp ends.
    tau_el = reference["motor.tau_el"]
    assert tau_el.min() < -0.2 * tau_el.max(), (tau_el.min(), tau_el.max())
    contact = reference["stage[1].contact"]
    assert set(np.unique(contact)) == {-1, 0, 1}
    assert np.count_nonzero(np.diff(contact)) >= 8
    assert counts["state_events"] >= 10 and counts["time_events"] >= 1, counts
    # The contact state is the Drivetrain's at every sample, the signals agree to 1e-6.
    assert np.array_equal(rows["stage", "mesh.contact"], contact)
    assert max(dev.values()) < BOUND, dev


def test_jacobian_from_directional_derivatives_matches_differences(with_jac):
    _, _, checks, contacts, _ = with_jac
    assert sorted(contacts) == [-1, 0, 1], contacts  # the checkpoints cover every contact state
    for t, c, (rel, scaled, n) in zip(CHECKPOINTS, contacts, checks):
        print(f"\n[me_assembly] Jacobian at t = {t} (contact {c:+d}): {n} significant entries, "
              f"max rel. error {rel:.1e}; max error / row maximum over all entries {scaled:.1e}")
        assert n > 40
        assert rel <= 1e-6, (t, rel)
        assert scaled <= 1e-6, (t, scaled)


def test_without_the_jacobian_the_result_is_the_same(reference, with_jac):
    # The plain path: simulate() (start, advance to STOP, free), no checkpoints.
    r = assembly().simulate(STOP, T_OUT, RECORD, rtol=RTOL, use_jac=False)
    dev = deviations(r, reference)
    report("assembly with jac=None (scipy's finite differences) vs Drivetrain", dev, r["counts"], r["wall"])
    rows = r
    same = {m: float(np.max(np.abs(rows[a] - with_jac[0][a])) / np.ptp(reference[m])) for a, m in PAIRS}
    print("    jac=None vs directional-derivative Jacobian: " + ", ".join(f"{m} {e:.1e}" for m, e in same.items()))
    assert np.array_equal(rows["stage", "mesh.contact"], reference["stage[1].contact"])
    assert max(dev.values()) < BOUND, dev
    assert max(same.values()) < BOUND, same


def test_master_refuses_wrong_wiring():
    # The master's evaluation order rests on which components have feedthrough: a Shaft
    # declared without it (its torques depend on its inputs in the modelDescription), an
    # unconnected input, an input connected twice are refused before anything runs.
    ends = ["flange_a.phi", "flange_a.w", "flange_b.phi", "flange_b.w"]
    with pytest.raises(ValueError, match="dependency on an input"):
        MeComponent(fmu("Shaft"), "s", {}, inputs=ends, outputs=["flange_a.tau"], feedthrough=False)
    load = MeComponent(fmu("Load"), "load", {}, inputs=["flange.tau"], outputs=["flange.w"])
    motor = MeComponent(fmu("InductionMotor"), "motor", {}, inputs=["flange.tau"], outputs=["flange.w"])
    with pytest.raises(ValueError, match="not connected"):
        Master([load, motor], [("load", "flange.w", "motor", "flange.tau")])
    with pytest.raises(ValueError, match="connected twice"):
        Master([load, motor], [("load", "flange.w", "motor", "flange.tau"), ("motor", "flange.w", "motor", "flange.tau"),
                               ("motor", "flange.w", "load", "flange.tau")])
