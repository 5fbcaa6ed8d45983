"""Exact dependencies (issue 10): every FMU's <ModelStructure> against numerical perturbation.

For every FMU of dist/ and every configuration (the defaults and each matrix scenario):
* initialization mode: every known (input, and parameter with initial="exact") is changed
  in turn and every output (an initial unknown) is read; a known whose change changes an
  output is an observed dependency of that output;
* step mode: after a few steps and the inputs set again, every input is changed in turn (no
  step in between) and every output is read.
Outputs are compared bit for bit (a non-dependent output is computed from the same numbers).

Required: observed (union over configurations) is contained in the declaration, everywhere;
for Real outputs and inputs they are equal, in both modes (no input dependency declared that
the FMU does not have: that is what creates false algebraic loops in masters). Integer and
Boolean outputs (counters, contact state) change only when a threshold is crossed, and
parameter dependencies can be conditional (a coefficient of a stiffness model that is not
selected), so there only containment is required; the counts of declared-but-not-observed
dependencies are written to out/dependencies.md.
"""
import pathlib

import pytest
from conftest import ROOT, extracted, model_description, read_scenario, write_report
from fmpy.fmi2 import FMU2Slave
from masters import SCENARIOS

DIST = sorted((ROOT / "dist").glob("*.fmu"))
STEPS_BEFORE = 5
RESULTS = {}


@pytest.fixture(scope="module", autouse=True)
def write_table():
    yield
    write_report(
        "dependencies.md", "Declared dependencies against numerical perturbation",
        ["Written by `tests/python/test_dependencies.py`. Pairs (output, known): declared in",
         "`modelDescription.xml`, observed by perturbing the known (union over the defaults and the",
         "matrix scenarios); observed must be declared; for Real outputs and inputs both are equal."],
        ["FMU", "mode", "knowns perturbed", "declared pairs", "observed pairs", "declared, not observed (conservative)"],
        [(fmu, mode, *counts) for (fmu, mode), counts in sorted(RESULTS.items())])


class Runner:
    """One FMU loaded once; fresh instances on demand."""

    def __init__(self, fmu):
        self.md = model_description(fmu)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.unzipped = extracted(fmu)
        self.outputs = [v for v in self.md.modelVariables if v.causality == "output"]
        # read() gets the outputs with one call per type (the same values as one call each):
        # (getter name, positions in self.outputs, value references).
        kinds = {}
        for i, v in enumerate(self.outputs):
            get = {"Real": "getReal", "Boolean": "getBoolean"}.get(v.type, "getInteger")
            kinds.setdefault(get, ([], []))
            kinds[get][0].append(i)
            kinds[get][1].append(v.valueReference)
        self._reads = [(get, pos, vrs) for get, (pos, vrs) in kinds.items()]
        self.slave = None

    def set(self, v, x):
        s = self.slave
        if v.type == "Real":
            s.setReal([v.valueReference], [float(x)])
        elif v.type == "Boolean":
            s.setBoolean([v.valueReference], [bool(x)])
        else:
            s.setInteger([v.valueReference], [int(x)])

    def read(self):
        """Every output's value, in the order of self.outputs."""
        out = [None] * len(self.outputs)
        for get, pos, vrs in self._reads:
            for i, x in zip(pos, getattr(self.slave, get)(vrs)):
                out[i] = x
        return out

    def fresh(self, config, stop):
        """A new instance in initialization mode with `config` set (fmpy's freeInstance also
        unloads the library, so each instance gets its own FMU2Slave)."""
        self.close()
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipped,
                               modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName="deps")
        self.slave.instantiate(loggingOn=False)
        self.slave.setupExperiment(startTime=0.0, stopTime=stop)
        for k, x in config.items():
            self.set(self.vars[k], x)
        self.slave.enterInitializationMode()

    def close(self):
        if self.slave is not None:
            self.slave.freeInstance()
            self.slave = None


def perturbations(v, x):
    """Values near `x` to try for variable `v`, first the preferred one."""
    if v.type == "Boolean":
        return [not bool(x)]
    if v.type in ("Integer", "Enumeration"):
        x = int(x)
        lo = int(v.min) if v.min is not None else None
        hi = int(v.max) if v.max is not None else None
        # the neighbours first, then (for a bounded choice) the other values: a neighbour may
        # be refused for these parameters (a damping law that needs a backlash)
        near = [x + 1, x - 1]
        far = list(range(lo, hi + 1)) if lo is not None and hi is not None and hi - lo < 16 else []
        cand = near + [y for y in far if y not in near and y != x]
        return [y for y in cand if (lo is None or y >= lo) and (hi is None or y <= hi)]
    x = float(x)
    d = 1e-3 * abs(x) if x != 0 else 1e-6
    return [x + d, x - d]


def start_of(v, config):
    if v.name in config:
        return config[v.name]
    s = v.start
    if v.type == "Boolean":
        return s in (True, "true", "1", 1)
    return float(s) if v.type == "Real" else int(s)


# Extra start points where a dependency shows that the defaults and the scenarios hide: the
# motor's slip depends on frequencyScale only once the rotor turns (at rest it is 1).
# The seed 000 drive has no backlash: the backlash variation rows (refused with a zero
# backlash) are perturbed at a start point with one.
# TLM ports: the waves and impedances are read only in TLM mode (a port with an impedance, the
# GearStage one with startInEquilibrium too, where the start deflection reads the start torque
# c - Zc*w); the Shaft's TLM waves start from its static twist and end speeds.
TLM = ("tlm", 0.01, 1e-4)
def _planetary_equilibrium(held, torques, tlm):
    """A PlanetaryStage start point in static equilibrium with `held` ("sun", "carrier" or
    "ring") held and the flange torques `torques` (balanced for the teeth below; loaded enough
    for every planet to stay on its flanks against the default TE), as inputs or as TLM waves
    `c` with impedances `Zc`; 8 double planets (teeth 40/10/10/72), so that every planet's
    outputs and every mesh kind are seen."""
    free = {"sun": 2, "carrier": 1, "ring": 1}[held]
    sv = {"N": 8, "sunFixed": held == "sun", "carrierFixed": held == "carrier", "ringFixed": held == "ring",
          "startInEquilibrium": True, "w_start": 100.0, "w_startMember": free,
          "planet.meshError[2]": 1e-6}
    sv.update({"planetType": 2, "z_s": 40, "z_p": 10, "z_p2": 10, "z_r": 72})
    for (f, tau), zc in zip(torques.items(), (0.02, 2.0, 5.0)):
        if tlm:
            sv.update({f"{f}.coupling": 2, f"{f}.c": tau, f"{f}.Zc": zc})
        else:
            sv[f"{f}.tau"] = tau
    name = f"{held} held, {'tlm, ' if tlm else ''}equilibrium"
    return (name, 0.01, 1e-4, sv)


PLANETARY_EQUILIBRIA = [
    _planetary_equilibrium(held, torques, tlm)
    for held, torques in (("ring", {"sun": 2000.0, "carrier": 1600.0, "ring": -3600.0}),
                          ("sun", {"sun": 12500.0, "carrier": 10000.0, "ring": -22500.0}),
                          ("carrier", {"sun": 2000.0, "carrier": 1600.0, "ring": -3600.0}))
    for tlm in (False, True)
]
# The mesh losses on every kind (the loss power and the friction forces read the start mesh
# forces, so the flange torques, or the waves and impedances): ring or sun held, torque and TLM (the
# efficiency and drag: sliding friction on 8 double pairs would pass the solver's 160 event
# indicators, which the model refuses).
_LOSSES = {"sunMesh.mesh.frictionModel": 1, "ringMesh.mesh.frictionModel": 1, "planetMesh.mesh.frictionModel": 1,
           "sunMesh.drag.c_a": 1e-3, "ringMesh.drag.T_b": 0.1}
PLANETARY_EQUILIBRIA += [(f"{name}, losses", stop, step, dict(sv, **_LOSSES))
                         for name, stop, step, sv in PLANETARY_EQUILIBRIA[:4]]


EXTRA_CONFIGS = {"InductionMotor": [("running", 0.01, 1e-4, {"w_start": 150.0}),
                                    (*TLM, {"flange.coupling": 2, "flange.Zc": 20.0, "w_start": 10.0})],
                 "Load": [(*TLM, {"flange.coupling": 2, "flange.Zc": 20.0, "w_start": 10.0})],
                 "GearStage": [(*TLM, {"flange_a.coupling": 2, "flange_b.coupling": 2, "flange_a.Zc": 1.0,
                                       "flange_b.Zc": 5.0, "flange_a.c": 10.0, "flange_b.c": -60.0,
                                       "w_a_start": 100.0, "startInEquilibrium": True,
                                       "bearings.flexible": True}),
                               # The mesh losses: sliding friction (Benedict-Kelley) with TLM
                               # flanges at an equilibrium start, and the efficiency model with
                               # drag on both members.
                               ("tlm, sliding friction", 0.01, 1e-4,
                                {"flange_a.coupling": 2, "flange_b.coupling": 2, "flange_a.Zc": 1.0,
                                 "flange_b.Zc": 5.0, "flange_a.c": 10.0, "flange_b.c": -60.0,
                                 "w_a_start": 100.0, "startInEquilibrium": True,
                                 "mesh.frictionModel": 2, "friction.muModel": 2}),
                               ("efficiency, drag", 0.01, 1e-4,
                                {"w_a_start": 100.0, "startInEquilibrium": True, "flange_a.tau": 50.0,
                                 "flange_b.tau": -250.0, "mesh.frictionModel": 1, "drag.c_a": 1e-3,
                                 "drag.T_a": 0.1, "drag.c_ch_a": 1e-5, "drag.c_b": 1e-2, "drag.T_b": 0.5,
                                 "drag.c_ch_b": 1e-4})],
                 "Shaft": [(*TLM, {"coupling": 2, "shaftModel": 2, "d": 10.0, "flange_a.w": 1.0,
                                   "flange_b.phi": 1e-3})],
                 # A planetary set's tooth numbers, planet type and held member change together
                 # (a ring of z_s + 2 z_p teeth; one member held): each alone is perturbed in a
                 # set that admits it, one planet (any angle assembles) with the ring free, and
                 # one double-planet pair.
                 "PlanetaryStage": [("single planet, ring free", 0.01, 1e-4,
                                     {"N": 1, "ringFixed": False, "sun.tau": 5.0}),
                                    ("double planet", 0.01, 1e-4,
                                     {"N": 1, "planetType": 2, "z_s": 30, "z_p": 18, "z_p2": 18, "z_r": 90,
                                      "w_start": 50.0, "sun.tau": 5.0}),
                                    # The static start with each member held, with torque and
                                    # with TLM couplings on every flange (a held flange's c
                                    # enters its support; its Zc meets w = 0): planet 2 sits
                                    # further open, so the sharing reads the torques too.
                                    *PLANETARY_EQUILIBRIA],
                 "Drivetrain": [("running", 0.01, 1e-4, {"w_start": 150.0}),
                                ("backlash", 0.01, 1e-4,
                                 {f"stage[{i}].backlash": 1e-4 for i in range(1, 9)}),
                                (*TLM, {"motor.coupling": 2, "load.coupling": 2, "motor.Zc": 2.0,
                                        "load.Zc": 3.0, "w_start": 150.0}),
                                # The static start reads the flange torques (and the waves and
                                # impedances in TLM mode) into the start state of every stage and
                                # shaft (8 stages: all of them used; stages 5 to 8 have a
                                # transmission error, whose start rate moves the load speed and
                                # the fan law on it); the load-side values are large enough for
                                # their perturbation to reach the motor through the ratios.
                                ("equilibrium", 0.01, 1e-4, {"n": 8, "startInEquilibrium": True,
                                                             "motor.tau": 500.0, "load.tau": -2e4,
                                                             "load.law": 3, "load.c_fan": 1e6,
                                                             "w_start": 150.0}),
                                ("tlm, equilibrium", 0.01, 1e-4,
                                 {"n": 8, "motor.coupling": 2, "load.coupling": 2, "motor.c": 1e3,
                                  "motor.Zc": 2.0, "load.c": -2e4, "load.Zc": 1e5, "load.law": 3,
                                  "load.c_fan": 1e6, "w_start": 150.0, "startInEquilibrium": True}),
                                # the load flange's c - Zc w reads motor.tau through the load speed
                                ("load tlm, equilibrium", 0.01, 1e-4,
                                 {"n": 8, "motor.tau": 500.0, "load.coupling": 2, "load.c": -2e4,
                                  "load.Zc": 1e5, "w_start": 150.0, "startInEquilibrium": True}),
                                # Mesh losses (the efficiency model on every stage): the loss
                                # powers and friction forces read the static start's mesh
                                # forces, so the flange torques (and waves and impedances).
                                ("losses, equilibrium", 0.01, 1e-4,
                                 {"n": 8, "startInEquilibrium": True, "motor.tau": 500.0,
                                  "load.tau": -2e4, "w_start": 150.0,
                                  **{f"stage[{i}].mesh.frictionModel": 1 for i in range(1, 9)}}),
                                ("losses, tlm, equilibrium", 0.01, 1e-4,
                                 {"n": 8, "motor.coupling": 2, "load.coupling": 2, "motor.c": 1e3,
                                  "motor.Zc": 2.0, "load.c": -2e4, "load.Zc": 1e5, "w_start": 150.0,
                                  "startInEquilibrium": True,
                                  **{f"stage[{i}].mesh.frictionModel": 1 for i in range(1, 9)}}),
                                # Every default stage planetary (2 planets each, ring teeth
                                # z_a + 2 z_b of the default stages, sun and carrier the
                                # stage's pinion and wheel inertias, planets a tenth of the
                                # wheel's): stage[i].type can be perturbed back to a spur stage.
                                ("planetary", 0.01, 1e-4,
                                 {**{f"stage[{i}].type": 2 for i in range(1, 5)},
                                  **{f"stage[{i}].N": 2 for i in range(1, 5)},
                                  **{f"stage[{i}].z_r": z for i, z in zip(range(1, 5), (179, 188, 197, 204))},
                                  **{f"stage[{i}].J_s": j for i, j in zip(range(1, 5), (0.009367565692915924, 0.10352571962836533, 0.8944084117940847, 8.052408397897013))},
                                  **{f"stage[{i}].J_c": j for i, j in zip(range(1, 5), (1.876108424534512, 20.97345141161364, 183.1055640455569, 1592.3952154044389))},
                                  **{f"stage[{i}].J_p": j / 10 for i, j in zip(range(1, 5), (1.876108424534512, 20.97345141161364, 183.1055640455569, 1592.3952154044389))},
                                  **{f"stage[{i}].m_p": m for i, m in zip(range(1, 5), (11.0, 43.0, 152.0, 550.0))},
                                  "w_start": 150.0})]}


def configs(name):
    out = [("defaults", 0.01, 1e-4, {})] + EXTRA_CONFIGS.get(name, [])
    for sc in SCENARIOS.get(name, []):
        stop, step, sv = read_scenario(sc)
        out.append((sc, stop, step, sv))
    return out


def observe_init(r, config, stop, knowns, perturbed):
    """{output name: set of known names} observed in initialization mode; the names of the
    knowns some value near the start was admitted for are added to `perturbed`."""
    r.fresh(config, stop)
    base = r.read()
    seen = {v.name: set() for v in r.outputs}
    for k in knowns:
        x0 = start_of(k, config)
        for y in perturbations(k, x0):
            try:
                r.set(k, y)
                got = r.read()
            except Exception:  # a value the model refuses: try the other side
                r.fresh(config, stop)
                continue
            for v, a, b in zip(r.outputs, got, base):
                if a != b:
                    seen[v.name].add(k.name)
            r.set(k, x0)
            assert r.read() == base, f"setting {k.name} back restores the outputs"
            perturbed.add(k.name)
            break
    return seen


def observe_step(r, config, stop, step, inputs):
    """{output name: set of input names} observed at a communication point."""
    r.fresh(config, stop)
    r.slave.exitInitializationMode()
    for i in range(STEPS_BEFORE):
        r.slave.doStep(i * step, step)
    # The inputs of the coming step set, as a master does (a TLM flange shows the end of the
    # last step's ramp until its wave is set, then the coming step's start): the outputs are
    # then a function of the inputs' values.
    for k in inputs:
        r.set(k, start_of(k, config))
    base = r.read()
    seen = {v.name: set() for v in r.outputs}
    for k in inputs:
        x0 = start_of(k, config)
        r.set(k, perturbations(k, x0)[0])
        got = r.read()
        for v, a, b in zip(r.outputs, got, base):
            if a != b:
                seen[v.name].add(k.name)
        r.set(k, x0)
        assert r.read() == base, f"setting {k.name} back restores the outputs"
    return seen


def declared(unknowns):
    return {u.variable.name: {d.name for d in (u.dependencies or [])} for u in unknowns}


def compare(fmu, mode, decl, seen, outputs, knowns):
    inputs = {k.name for k in knowns if k.causality == "input"}
    problems = []
    for v in outputs:
        extra = seen[v.name] - decl[v.name]
        if extra:
            problems.append(f"{mode}: {v.name} changes with {sorted(extra)}, not declared")
        if v.type == "Real" and (decl[v.name] & inputs) != (seen[v.name] & inputs):
            problems.append(f"{mode}: {v.name} declares inputs {sorted(decl[v.name] & inputs)}, "
                            f"observed {sorted(seen[v.name] & inputs)}")
    n_decl = sum(len(decl[v.name]) for v in outputs)
    n_obs = sum(len(seen[v.name]) for v in outputs)
    RESULTS[(fmu.stem, mode)] = (len(knowns), n_decl, n_obs, n_decl - n_obs)
    return problems


@pytest.mark.parametrize("fmu", DIST, ids=lambda p: p.stem)
def test_declared_dependencies_match_perturbation(fmu):
    r = Runner(fmu)
    try:
        md = r.md
        inputs = [v for v in md.modelVariables if v.causality == "input"]
        # String parameters (a table file) are not perturbed numerically; they are declared
        # with every parameter by the conservative default.
        params = [v for v in md.modelVariables
                  if v.causality == "parameter" and v.initial == "exact" and v.type != "String"]
        # The outputs, then the Model Exchange states and derivatives (checked by
        # test_me_structure.py).
        outputs = {v.name for v in r.outputs}
        local = {u.variable.name for u in md.initialUnknowns if u.variable.causality == "local"}
        assert {u.variable.name for u in md.initialUnknowns} - local == outputs
        assert all(n.startswith(("state.", "der(state.")) for n in local)
        for u in md.initialUnknowns:
            assert u.dependencies is not None, f"{u.variable.name}: InitialUnknowns must declare dependencies"
        seen_init = {v.name: set() for v in r.outputs}
        seen_step = {v.name: set() for v in r.outputs}
        perturbed = set()
        for _, stop, step, config in configs(fmu.stem):
            for k, s in observe_init(r, config, stop, inputs + params, perturbed).items():
                seen_init[k] |= s
            for k, s in observe_step(r, config, stop, step, inputs).items():
                seen_step[k] |= s
        # every known is perturbed in at least one configuration (a value may be refused at
        # one start point: a backlash variation where the backlash is 0)
        never = sorted({k.name for k in inputs + params} - perturbed)
        assert not never, f"no admissible perturbation in any configuration of {never}"
        initial = [u for u in md.initialUnknowns if u.variable.causality == "output"]
        problems = compare(fmu, "initialization", declared(initial), seen_init, r.outputs, inputs + params)
        problems += compare(fmu, "step", declared(md.outputs), seen_step, r.outputs, inputs)
        assert not problems, "\n".join(problems)
    finally:
        r.close()


def test_motor_gear_fan_has_no_algebraic_loop():
    """The system of the coupling example, with GearStage's declared dependencies and the worst
    case for the motor and the fan (their torques depend directly on the speeds and angles they
    read): the graph output -> input -> output has no cycle, in both modes."""
    fmu = ROOT / "dist" / "GearStage.fmu"
    md = model_description(fmu)
    links = [("motor.flange.tau", "gear.flange_a.tau"), ("gear.flange_a.w", "motor.flange.w"),
             ("gear.flange_a.phi", "motor.flange.phi"), ("fan.flange.tau", "gear.flange_b.tau"),
             ("gear.flange_b.w", "fan.flange.w")]
    for unknowns in (md.outputs, md.initialUnknowns):
        edges = {}
        for a, b in links:
            edges.setdefault(a, set()).add(b)
        for out, deps in declared(unknowns).items():
            for d in deps:
                edges.setdefault(f"gear.{d}", set()).add(f"gear.{out}")
        for comp in ("motor", "fan"):
            for inp in ("flange.w", "flange.phi"):
                edges.setdefault(f"{comp}.{inp}", set()).add(f"{comp}.flange.tau")
        state = {}

        def cyclic(n):
            state[n] = 1
            for m in edges.get(n, ()):
                if state.get(m) == 1 or (m not in state and cyclic(m)):
                    return True
            state[n] = 2
            return False

        assert not any(cyclic(n) for n in list(edges) if n not in state), "algebraic loop"


def test_dependency_table_is_complete():
    """Every FMU of dist/ was checked (a new FMU gets the test automatically)."""
    assert DIST, "no FMU in dist/"
    assert all(pathlib.Path(f).suffix == ".fmu" for f in DIST)
