"""Model Exchange directional derivatives (fmi2GetDirectionalDerivative) against central finite
differences of fmi2GetDerivatives and of the Real outputs.

For every FMU that Model Exchange admits (GearStage, InductionMotor, Load, the massless Shaft and
a Drivetrain with massless and rigid shafts), at 100 random points each (time, states and
inputs, drawn per FMU below) in continuous-time mode:

* the point is made consistent first: the states are set in continuous-time mode, then event
  mode and fmi2NewDiscreteStates settle the discrete mode (contact, noPulling regime, stiffness
  segment, load segment) at that point, and continuous-time mode is entered again. The mode is
  then held fixed, so the right-hand side and the outputs are smooth functions of the states
  and inputs around the point, and a finite difference at fixed mode is the derivative the FMU
  should report;
* the full Jacobian is compared, every column at every point (none is left out): knowns =
  every state variable `state.*` and every input, unknowns = every `der(state.*)` and every
  Real output, one fmi2GetDirectionalDerivative call per column (seed 1 on one known);
* the reference column (`fd_column`) is a central difference of fmi2GetDerivatives and
  fmi2GetReal at steps h, h/2, h/4, Richardson-extrapolated twice (truncation O(h^6)), with
  h = 1e-3 of the known's scale s: the FMU's nominal for a state
  (fmi2GetNominalsOfContinuousStates), max(|u|, 1) for an input. A state larger than its
  nominal is also differenced from 1e-3 of its magnitude (a shaft twist rate of 0.05 rad/s at a
  nominal of 2e-4, whose right-hand side is 1e6), and the one of the two with the smaller error
  estimate (the change between the once-extrapolated values) is taken (for an angle that is
  the nominal's: the mesh varies with it on the scale of a mesh period). An input whose
  admissible range starts within 2h of its value (an impedance Zc = 0) gets the one-sided
  second-order difference, extrapolated the same way;
* the error of a column is `max_i |dd_i - fd_i| / (max_i |fd_i| + floor)`: the largest
  deviation over all unknowns of the column relative to the column's largest entry (max norm),
  with the absolute floor `1e-9 * max_i |f_i(x)| / s` (f the unknowns' values at the point, s
  the known's scale), so that a column that is zero by structure (an input that acts only with
  TLM coupling) is not measured relative to 0. Required: <= 1e-6 for every column at every point.

GearStage points are drawn in three regimes on a random flank, checked on the outputs after the
event update: in contact (`mesh.contact` = +-1, force != 0), in the gap (contact 0), and
noPulling-clamped (`mesh.noPulling` = true, contact +-1, a spring force of 5 to 25 N and a
damping force of 50 to 130 N pulling the teeth together: the force is clamped to exactly 0); a
third of the points has flexible bearings (11 states) and piecewise (rectangular) stiffness.

Also: a seed with several nonzero knowns gives the same linear combination of the single columns
(the directional derivative is linear in the seed), for seeds scaled to the knowns, seeds of 1
and seeds of 1/scale; and malformed calls (an unknown that is a parameter, a known that is an
output or a derivative, nUnknown or nKnown = 2^40, a NaN seed) return fmi2Error, not fmi2Fatal or
a crash, and the instance can then be reset.

Set ME_JACOBIAN_DEBUG=<error> to print every column whose error exceeds it.
"""
import math
import os
from ctypes import c_double

import numpy as np
import pytest
from conftest import ROOT, extracted, model_description, write_report
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Model

POINTS = 100
TOL = 1e-6
STEP = 1e-3
RESULTS = {}
DEBUG = float(os.environ.get("ME_JACOBIAN_DEBUG", "0"))


@pytest.fixture(scope="module", autouse=True)
def write_table():
    yield
    write_report(
        "me_jacobian.md", "Model Exchange directional derivatives against finite differences",
        ["Written by `tests/python/test_me_jacobian.py`. Per FMU and regime: points, columns compared",
         "(knowns: every state and input; unknowns: every derivative and Real output), the largest",
         "column error max_i |dd_i - fd_i| / (max_i |fd_i| + 1e-9 max_i |f_i| / scale) over them",
         "against Richardson-extrapolated central differences (required <= 1e-6). Linearity rows: a",
         "seed on 2 to 6 knowns against the sum of the single columns, in the same norm."],
        ["FMU", "regime", "points", "columns", "max column error"],
        [(f, r, *v) for (f, r), v in sorted(RESULTS.items())])


class Me:
    """One Model Exchange instance of an FMU, initialized with `params`, in continuous-time
    mode; the value references of its states, derivatives, Real outputs and inputs."""

    def __init__(self, fmu, params, name="me"):
        md = model_description(fmu)
        self.md = md
        self.params = dict(params)
        self.vars = {v.name: v for v in md.modelVariables}
        mv = md.modelVariables
        self.states = [v for v in mv if v.name.startswith("state.")]
        self.ders = [v for v in mv if v.name.startswith("der(state.")]
        self.outputs = [v for v in mv if v.causality == "output" and v.type == "Real"]
        self.inputs = [v for v in mv if v.causality == "input"]
        self.nx = len(self.states)
        self.unknowns = [v.valueReference for v in self.ders + self.outputs]
        self.unknown_names = [v.name for v in self.ders + self.outputs]
        self.knowns = self.states + self.inputs
        self._out_vr = [v.valueReference for v in self.outputs]
        m = FMU2Model(guid=md.guid, unzipDirectory=extracted(fmu),
                      modelIdentifier=md.modelExchange.modelIdentifier, instanceName=name)
        m.instantiate()
        self.m = m
        m.setupExperiment(startTime=0.0)
        m.enterInitializationMode()
        for k, x in params.items():
            self.set(k, x)
        m.exitInitializationMode()
        self.settle()

    def set(self, name, x):
        v = self.vars[name]
        if v.type == "Real":
            self.m.setReal([v.valueReference], [float(x)])
        elif v.type == "Boolean":
            self.m.setBoolean([v.valueReference], [bool(x)])
        else:
            self.m.setInteger([v.valueReference], [int(x)])

    def real(self, name):
        return self.m.getReal([self.vars[name].valueReference])[0]

    def integer(self, name):
        return self.m.getInteger([self.vars[name].valueReference])[0]

    def settle(self):
        """Event mode, the event iteration, continuous-time mode (from either mode)."""
        self.m.enterEventMode()
        for _ in range(20):
            if not self.m.newDiscreteStates()[0]:
                break
        else:
            raise AssertionError("event iteration does not converge")
        self.m.enterContinuousTimeMode()

    def _array(self, f):
        a = (c_double * self.nx)()
        f(self.m.component, a, self.nx)
        return np.array(a)

    def x(self):
        return self._array(self.m.fmi2GetContinuousStates)

    def nominals(self):
        return self._array(self.m.fmi2GetNominalsOfContinuousStates)

    def set_x(self, x):
        self.m.fmi2SetContinuousStates(self.m.component, (c_double * self.nx)(*x), self.nx)

    def f(self):
        """Every unknown at the current point: the derivatives, then the Real outputs."""
        return np.concatenate([self._array(self.m.fmi2GetDerivatives), self.m.getReal(self._out_vr)])

    def u(self):
        return np.array(self.m.getReal([v.valueReference for v in self.inputs]))

    def dd(self, known_vrs, seed):
        return np.array(self.m.getDirectionalDerivative(self.unknowns, list(known_vrs), list(seed)))

    def free(self):
        try:
            self.m.terminate()
        finally:
            self.m.freeInstance()


def richardson(at, h, lo_gap=None):
    """The derivative at 0 of `at(d)` from differences at h, h/2, h/4 (central; forward second
    order when the known's range ends `lo_gap` < 2h below it), extrapolated twice (truncation
    O(h^6) for central differences), and an estimate of its error: the largest change of the
    once-extrapolated values between the step pairs."""
    if lo_gap is not None and lo_gap < 2 * h:
        f0 = at(0.0)
        g = {d: at(d) - f0 for d in (h / 4, h / 2, h, 2 * h)}
        d = [(4 * g[k / 2] - g[k]) / k for k in (h, h / 2)]  # forward, second order in k
        d.insert(0, (4 * g[h] - g[2 * h]) / (2 * h))
    else:
        d = [(at(k) - at(-k)) / (2 * k) for k in (h, h / 2, h / 4)]
    r1, r2 = (4 * d[1] - d[0]) / 3, (4 * d[2] - d[1]) / 3
    return r2 + (r2 - r1) / 15, np.abs(r2 - r1).max()


def fd_column(me, j, x0, u0, nom):
    """Reference column of known j (state j < nx, else input j - nx) at the point (x0, u0) and
    the known's scale s: Richardson-extrapolated differences (`richardson`) from the first step
    STEP*s, s the state's nominal or the input's magnitude (at least 1), and for a state larger
    than its nominal also from STEP*|x| (a shaft twist rate of 0.05 rad/s with a nominal of
    2e-4); of the two the one with the smaller error estimate."""
    nx = me.nx
    if j < nx:
        s = nom[j]
        scales = [s] + ([abs(x0[j])] if abs(x0[j]) > s else [])

        def at(d):
            x = x0.copy()
            x[j] += d
            me.set_x(x)
            return me.f()

        lo_gap = None
    else:
        v = me.inputs[j - nx]
        s = max(abs(u0[j - nx]), 1.0)
        scales = [s]

        def at(d):
            me.m.setReal([v.valueReference], [u0[j - nx] + d])
            return me.f()

        lo_gap = u0[j - nx] - float(v.min) if v.min is not None else None
    best = min((richardson(at, STEP * c, lo_gap) for c in scales), key=lambda r: r[1])
    if j < nx:
        me.set_x(x0)
    else:
        me.m.setReal([v.valueReference], [u0[j - nx]])
    return best[0], s


def column_errors(me):
    """Errors of every column at the current point (state, then input columns)."""
    x0, u0, nom = me.x(), me.u(), me.nominals()
    f0 = np.abs(me.f()).max()
    errs = []
    for j, k in enumerate(me.knowns):
        ref, s = fd_column(me, j, x0, u0, nom)
        got = me.dd([k.valueReference], [1.0])
        floor = 1e-9 * f0 / s
        err = np.abs(got - ref).max() / (np.abs(ref).max() + floor)
        errs.append(err)
        if DEBUG and err > DEBUG:
            i = int(np.argmax(np.abs(got - ref)))
            print(f"{k.name} (x {x0[j] if j < me.nx else u0[j - me.nx]:.3e}, scale {s:.3e}) -> "
                  f"{me.unknown_names[i]}: {got[i]!r} vs {ref[i]!r}, "
                  f"column max {np.abs(ref).max():.3e}, error {err:.2e}")
    assert np.array_equal(me.x(), x0), "the finite differences left the states as they were"
    return errs


# ----------------------------------------------------------------------------------------------
# Random points per FMU: each draws the time, the inputs and the states, sets them, settles the
# mode and returns its regime label.

def set_inputs(me, values):
    for k, x in values.items():
        me.set(k, x)


def tlm_inputs(rng, prefixes):
    """Random values of the TLM inputs, which act only with TLM coupling (refused in ME)."""
    out = {}
    for p in prefixes:
        out.update({f"{p}c": rng.uniform(-1e3, 1e3), f"{p}c_rate": rng.uniform(-1e4, 1e4),
                    f"{p}Zc": rng.choice([0.0, rng.uniform(0, 50)])})
    return out


GEAR_RIGID = {"w_a_start": 150.0}
GEAR_FLEX = {"w_a_start": 150.0, "bearings.flexible": True, "mesh.stiffnessModel": 3}


def gear_point(me, rng, regime):
    """A GearStage point in `regime` (contact, gap, clamped) on a random flank: the mesh's
    relative displacement x = delta + y1 - y2 - e and its rate are chosen, delta and delta'
    follow from the transmission error e(phi_a), its rate and the half gap b (backlash.current/2)
    read from the FMU."""
    me.m.setTime(rng.uniform(0.0, 0.5))
    set_inputs(me, {"flange_a.tau": rng.uniform(-200, 200), "flange_b.tau": rng.uniform(-1200, 1200),
                    **tlm_inputs(rng, ["flange_a.", "flange_b."])})
    x = np.zeros(me.nx)
    # pinion angle and speed relative to the start rotation (w_a0 = 150 rad/s)
    x[0], x[1] = rng.uniform(-30, 30), rng.uniform(-130, 150)
    x[4:7] = rng.uniform(-1e3, 1e3, 3)
    if me.params.get("bearings.flexible"):
        x[7:11] = [rng.uniform(-2e-5, 2e-5), rng.uniform(-5e-3, 5e-3),
                   rng.uniform(-2e-5, 2e-5), rng.uniform(-5e-3, 5e-3)]
    me.set_x(x)
    e, e_dot, b = me.real("mesh.te"), me.real("mesh.te_rate"), me.real("backlash.current") / 2
    side = rng.choice([1, -1])
    if regime == "contact":
        xm, xd = side * (b + rng.uniform(1e-6, 4e-5)), rng.uniform(-0.01, 0.01)
    elif regime == "gap":
        xm, xd = rng.uniform(-0.9, 0.9) * b, rng.uniform(-0.05, 0.05)
    else:  # clamped: spring force k*g of 5 to 25 N, damping force d*x' of 50 to 130 N pulling
        xm, xd = side * (b + rng.uniform(1e-8, 5e-8)), -side * rng.uniform(0.02, 0.05)
    x[2] = xm + e - (x[7] - x[9])
    x[3] = xd + e_dot - (x[8] - x[10])
    me.set_x(x)
    me.settle()
    contact, force = me.integer("mesh.contact"), me.real("mesh.force")
    assert math.isclose(me.real("mesh.x"), xm, rel_tol=1e-6, abs_tol=1e-12)
    want = {"contact": (side, force != 0.0), "gap": (0, force == 0.0), "clamped": (side, force == 0.0)}[regime]
    assert (contact, want[1]) == want, f"{regime}: contact {contact}, force {force}"
    return regime


def motor_point(me, rng):
    me.m.setTime(rng.uniform(0.0, 1.0))
    set_inputs(me, {"flange.tau": rng.uniform(-3000, 3000), "voltageScale": rng.uniform(0.3, 1.2),
                    "frequencyScale": rng.uniform(0.3, 1.2), **tlm_inputs(rng, ["flange."])})
    me.set_x(np.concatenate([rng.uniform(-8, 8, 4), [rng.uniform(-50, 200), rng.uniform(-100, 100)]]))
    me.settle()
    return "running"


def load_point(me, rng):
    me.m.setTime(rng.uniform(0.0, 1.0))
    set_inputs(me, {"flange.tau": rng.uniform(-1e5, 1e5), "tau_ext": rng.uniform(-1e4, 1e4),
                    **tlm_inputs(rng, ["flange."])})
    w = rng.choice([1, -1]) * rng.uniform(0.5, 100)
    me.set_x([rng.uniform(-100, 100), w])
    me.settle()
    return f"law {me.params.get('law', 2)}"


def shaft_point(me, rng):
    me.m.setTime(rng.uniform(0.0, 1.0))
    set_inputs(me, {"flange_a.phi": rng.uniform(-10, 10), "flange_a.w": rng.uniform(-100, 100),
                    "flange_b.phi": rng.uniform(-10, 10), "flange_b.w": rng.uniform(-100, 100)})
    me.set_x(rng.uniform(-1e3, 1e3, 2))
    me.settle()
    return "massless"


# Three stages: shaft 1 massless, shaft 2 rigid (motor side of stage 2 joined to wheel 1),
# shafts 3 and 4 massless; backlash on stages 1 and 3, none on stage 2 (two-flank contact);
# transmission error on every stage (the mesh phase reads the pinion angles), the fan load.
DRIVE = {"n": 3, "shaft[1].shaftModel": 1, "shaft[2].shaftModel": 0, "shaft[3].shaftModel": 1,
         "shaft[4].shaftModel": 1, "stage[1].backlash": 1e-4, "stage[3].backlash": 2e-4,
         "stage[1].te.amplitude[1]": 1e-5, "stage[2].te.amplitude[1]": 1e-5,
         "stage[3].te.amplitude[1]": 1e-5, "load.law": 3, "load.c_fan": 1.0, "w_start": 100.0}
# conns: shaft 1, mesh 1, mesh 2 (shaft 2 rigid), shaft 3, mesh 3, shaft 4; half backlashes
DRIVE_CONNS = [("shaft", 0), ("mesh", 0.5e-4), ("mesh", 0.0), ("shaft", 0), ("mesh", 1e-4), ("shaft", 0)]


def drive_point(me, rng):
    me.m.setTime(rng.uniform(0.0, 1.0))
    set_inputs(me, {"motor.tau": rng.uniform(-1e3, 1e3), "load.tau": rng.uniform(-1e4, 1e4),
                    "motor.voltageScale": rng.uniform(0.3, 1.2), "motor.frequencyScale": rng.uniform(0.3, 1.2),
                    **tlm_inputs(rng, ["motor.", "load."])})
    x = np.zeros(me.nx)
    x[0], x[1] = rng.uniform(-20, 20), rng.uniform(20, 180)
    for k in range(17):
        kind, b = DRIVE_CONNS[k] if k < len(DRIVE_CONNS) else ("unused", 0)
        if kind == "mesh":
            x[2 + 2 * k] = rng.uniform(-3, 3) * b + rng.uniform(-2e-5, 2e-5)
            x[3 + 2 * k] = rng.uniform(-0.02, 0.02)
        else:  # shaft twist and rate; unused states random too (they must not act)
            x[2 + 2 * k] = rng.uniform(-1e-3, 1e-3)
            x[3 + 2 * k] = rng.uniform(-0.1, 0.1)
    x[36:40] = rng.uniform(-8, 8, 4)
    me.set_x(x)
    me.settle()
    codes = [me.integer(f"stage[{i}].contact") for i in (1, 3)]
    return "stages 1, 3 " + ("gap" if 0 in codes else "contact")


CASES = {
    "GearStage": [(GEAR_RIGID, "rigid", 66), (GEAR_FLEX, "flexible", 34)],
    "InductionMotor": [({}, None, 100)],
    "Load": [({"law": 3, "c_fan": 0.5, "J": 2.0}, 3, 50), ({}, 2, 50)],
    "Shaft": [({"shaftModel": 1, "d": 50.0}, None, 100)],
    "Drivetrain": [(DRIVE, None, 100)],
}
assert all(sum(c[2] for c in cs) == POINTS for cs in CASES.values())


def points(name, me, rng, n):
    for i in range(n):
        if name == "GearStage":
            yield gear_point(me, rng, ("contact", "gap", "clamped")[i % 3])
        elif name == "InductionMotor":
            yield motor_point(me, rng)
        elif name == "Load":
            yield load_point(me, rng)
        elif name == "Shaft":
            yield shaft_point(me, rng)
        else:
            yield drive_point(me, rng)


@pytest.mark.parametrize("name", list(CASES))
def test_directional_derivatives_match_finite_differences(name):
    fmu = ROOT / "dist" / f"{name}.fmu"
    rng = np.random.default_rng(20240 + len(name))
    worst = {}
    for params, tag, n in CASES[name]:
        me = Me(fmu, params)
        try:
            for regime in points(name, me, rng, n):
                errs = column_errors(me)
                key = f"{regime}, {tag} bearings" if name == "GearStage" else regime
                w = worst.setdefault(key, [0, 0, 0.0])
                w[0] += 1
                w[1] += len(errs)
                w[2] = max(w[2], max(errs))
        finally:
            me.free()
    for key, (npts, ncols, err) in worst.items():
        RESULTS[(name, key)] = (npts, ncols, f"{err:.2e}")
    bad = {k: v[2] for k, v in worst.items() if not v[2] <= TOL}
    assert not bad, f"column errors above {TOL}: {bad}"


SEEDS = {
    # each known moved by a like fraction of its scale s (nominal or |u|): a master's scaled seed
    "scaled": lambda s: s,
    # 1 in the known's unit, as column compression (graph colouring) seeds
    "ones": lambda s: np.ones_like(s),
    # 1/s: the knowns' relative moves differ by the square of their scales' ratio (1e14 for a
    # mesh deflection, nominal 1e-5 m, against a torque of 1e2 N.m)
    "inverse": lambda s: 1.0 / s,
}


@pytest.mark.parametrize("kind", list(SEEDS))
@pytest.mark.parametrize("name", list(CASES))
def test_seed_with_several_knowns_is_the_sum_of_single_columns(name, kind):
    """At 10 points per FMU: a seed with 2 to 6 nonzero knowns (random states and inputs, random
    weights in +-[0.5, 2] times SEEDS[kind] of their scale) gives sum_j seed_j * column_j of the
    single-known calls (the directional derivative is linear in the seed), within the column
    norm above, max_i |dd_i - sum_i| / (max_i |sum_i| + 1e-9 max_i |f_i|) <= 1e-6."""
    fmu = ROOT / "dist" / f"{name}.fmu"
    rng = np.random.default_rng(77 + len(name))
    params, _, _ = CASES[name][-1]
    me = Me(fmu, params)
    try:
        for _ in points(name, me, rng, 10):
            x0, u0, nom = me.x(), me.u(), me.nominals()
            scale = np.concatenate([nom, np.maximum(np.abs(u0), 1.0)])
            pick = rng.choice(len(me.knowns), size=min(len(me.knowns), rng.integers(2, 7)), replace=False)
            seed = rng.choice([-1, 1], len(pick)) * rng.uniform(0.5, 2.0, len(pick)) * SEEDS[kind](scale[pick])
            vrs = [me.knowns[j].valueReference for j in pick]
            together = me.dd(vrs, seed)
            single = sum(w * me.dd([vr], [1.0]) for vr, w in zip(vrs, seed))
            floor = 1e-9 * np.abs(me.f()).max()
            err = np.abs(together - single).max() / (np.abs(single).max() + floor)
            key = (name, f"linearity, {kind} seeds")
            n_before, _, worst = RESULTS.get(key, (0, "-", "0"))
            RESULTS[key] = (n_before + 1, "-", f"{max(err, float(worst)):.2e}")
            assert err <= TOL, f"{[me.knowns[j].name for j in pick]}, seed {seed}: {err:.2e}"
    finally:
        me.free()


def raw_dd(me, unknowns, n_unknown, knowns, n_known, seed):
    """fmi2GetDirectionalDerivative with the counts given separately from the arrays."""
    from ctypes import c_uint
    u = (c_uint * max(len(unknowns), 1))(*unknowns)
    k = (c_uint * max(len(knowns), 1))(*knowns)
    dv = (c_double * max(len(seed), 1))(*seed)
    out = (c_double * max(len(unknowns), 1))()
    return me.m.fmi2GetDirectionalDerivative(me.m.component, u, n_unknown, k, n_known, dv, out)


@pytest.mark.parametrize("name", list(CASES))
def test_malformed_directional_derivative_calls_return_fmi2Error(name):
    """An unknown that is a parameter, a known that is an output, a known that is a derivative,
    nUnknown = 2^40 or nKnown = 2^40 with one-element arrays, a NaN seed: each returns
    fmi2Error (not fmi2Fatal, not a crash, nothing read past the arrays: the counts are checked
    first), and the instance is then reset (fmi2Reset OK) and freed."""
    fmu = ROOT / "dist" / f"{name}.fmu"
    params, _, _ = CASES[name][0]
    md = model_description(fmu)
    param = next(v for v in md.modelVariables if v.causality == "parameter")
    output = next(v for v in md.modelVariables if v.causality == "output")
    huge = 1 << 40
    for label, call in [
        ("unknown is a parameter", lambda me: raw_dd(me, [param.valueReference], 1,
                                                     [me.states[0].valueReference], 1, [1.0])),
        ("known is an output", lambda me: raw_dd(me, me.unknowns[:1], 1, [output.valueReference], 1, [1.0])),
        ("known is a derivative", lambda me: raw_dd(me, me.unknowns[:1], 1, [me.ders[0].valueReference], 1, [1.0])),
        ("huge nUnknown", lambda me: raw_dd(me, me.unknowns[:1], huge, [me.states[0].valueReference], 1, [1.0])),
        ("huge nKnown", lambda me: raw_dd(me, me.unknowns[:1], 1, [me.states[0].valueReference], huge, [1.0])),
        ("NaN seed", lambda me: raw_dd(me, me.unknowns[:1], 1, [me.states[0].valueReference], 1, [math.nan])),
    ]:
        me = Me(fmu, params)
        try:
            with pytest.raises(FMICallException) as e:
                call(me)
            assert e.value.status == 3, f"{label}: status {e.value.status}, not fmi2Error"
            me.m.reset()
        finally:
            me.m.freeInstance()
