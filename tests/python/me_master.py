"""A small Model Exchange master for several FMI 2.0 FMUs, for the tests: the FMUs' continuous
states stacked into one ODE and integrated by scipy's `solve_ivp` (Radau by default), with the
FMUs' event indicators as terminal scipy events, time events from `nextEventTime`, and the
FMUs' directional derivatives composed into the global Jacobian.

    comps = [MeComponent(path, "motor", {...}, inputs=["flange.tau"], outputs=["flange.phi", "flange.w"]), ...]
    master = Master(comps, [("motor", "flange.phi", "shaft1", "flange_a.phi"), ...])
    res = master.simulate(0.1, t_out, record={"motor": ["flange.w"]}, rtol=1e-9)

Right-hand side at (t, y): every FMU gets the time and its slice of y; the components without
direct feedthrough (inertia type: angles and speeds out, depending on their states only) give
their outputs first, then the feedthrough components (the massless Shafts: torques from the
end angles and speeds) in list order, each after its inputs are set; last the inputs of the
components without feedthrough are set and every FMU's derivatives read. A feedthrough
component whose input comes from another feedthrough component later in the list is refused
(an algebraic loop or a wrong order).

Why Radau (not BDF): Radau IIA is a one-step method of order 5 and L-stable; BDF is a
multistep method of variable order 1..5 (orders 3..5 not A-stable). A one-step method
restarts at full order after each event (the test run has 25), where BDF restarts at order 1,
and the lightly damped stiff modes of a drive (mesh and shaft modes at a few kHz, damping
ratio 0.05, eigenvalues near the imaginary axis) are no stability concern for it. Measured on
the first 0.02 s of test_me_assembly's scenario: Radau at rtol 1e-7 is 4e-8 of the ranges off
the Drivetrain (1.3k steps, 11.6k rhs); BDF needs rtol 1e-9 for 6e-8 (3.4k steps, 8.5k rhs) and
is 3e-6 off at rtol 1e-7; the wall times are alike, so the choice is the accuracy a tolerance
buys and the restarts, not cost.

Events: each event indicator of each FMU is a terminal scipy event. When one changes sign,
solve_ivp stops at the root (brentq on the dense output, to machine precision in time). That
root may lie on either side of the crossing, so the master moves it, on the last step's dense
output, to the first time where the indicator that fired has left the sign it had at the
step's start (an FMU at a point on the old side keeps its mode, and the same root is found
again). There the master sets every FMU to that point (time, states, inputs), calls
fmi2EnterEventMode on every FMU, then fmi2NewDiscreteStates on every FMU and passes outputs to
inputs again, until no FMU needs another iteration, then fmi2EnterContinuousTimeMode, reads
the states back if an FMU says they changed, and restarts the integration there. Time events:
each segment is integrated up to the smallest nextEventTime of the FMUs (or the stop time),
where the same event iteration runs. More than 100 events without time advancing stop the
run with an error. completedIntegratorStep is not called (the FMUs declare
completedIntegratorStepNotNeeded).

Jacobian (`jac`): per FMU, fmi2GetDirectionalDerivative with a unit seed on one known (a
state or a connected input) at a time gives the columns of d(der)/dx, d(der)/du, dy/dx, dy/du
(y the connected outputs). With u = P y (the connections), the outputs satisfy
dy = Hx dx + Hu P dy, so dy/dx = (I - Hu P)^-1 Hx, and the global Jacobian is
J = Fx + Fu P (I - Hu P)^-1 Hx: the chain rule through the connections, whatever the order."""
import ctypes
import time

import numpy as np
from conftest import extracted, model_description
from fmpy.fmi2 import (
    FMU2Model,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Real,
    fmi2ValueReference,
)
from scipy.integrate import solve_ivp


def _vr_array(refs):
    return (fmi2ValueReference * len(refs))(*refs)


class MeComponent:
    """One ME instance of an FMU: `params` set in initialization mode (bool/int/float/str by
    the variable's type), `inputs` the inputs the master connects, `outputs` those it reads
    for connections; `feedthrough` whether some output depends directly on an input."""

    def __init__(self, path, name, params=None, inputs=(), outputs=(), feedthrough=False):
        self.name = name
        self.md = model_description(path)
        self.dir = extracted(path)
        self.params = dict(params or {})
        self.inputs = list(inputs)
        self.outputs = list(outputs)
        self.feedthrough = feedthrough
        # A component declared without feedthrough whose modelDescription says a connected
        # output depends on an input would be evaluated in the wrong order: refused.
        deps = {u.variable.name: u.dependencies for u in self.md.outputs}
        for o in self.outputs:
            d = deps.get(o)
            if not feedthrough and (d is None or any(v.causality == "input" for v in d)):
                raise ValueError(f"{name}.{o}: the modelDescription gives it a dependency on an input "
                                 "(or none declared): the component has feedthrough")
        self.var = {v.name: v for v in self.md.modelVariables}
        self.vr = {k: v.valueReference for k, v in self.var.items()}
        # Continuous states in the order of <Derivatives> (FMI 2.0, 2.2.8).
        ders = [d.variable for d in self.md.derivatives]
        self.der_vrs = [d.valueReference for d in ders]
        self.state_vrs = [d.derivative.valueReference for d in ders]
        self.state_names = [d.derivative.name for d in ders]
        self.nx = len(ders)
        self.nz = self.md.numberOfEventIndicators
        self.messages = []
        self.fmu = None
        # Preallocated buffers for the calls of the right-hand side.
        self.x = np.zeros(self.nx)
        self.dx = np.zeros(self.nx)
        self.z = np.zeros(self.nz)
        self.u = np.zeros(len(self.inputs))
        self.y = np.zeros(len(self.outputs))
        self._px = self.x.ctypes.data_as(ctypes.POINTER(fmi2Real))
        self._pdx = self.dx.ctypes.data_as(ctypes.POINTER(fmi2Real))
        self._pz = self.z.ctypes.data_as(ctypes.POINTER(fmi2Real))
        self._pu = self.u.ctypes.data_as(ctypes.POINTER(fmi2Real))
        self._py = self.y.ctypes.data_as(ctypes.POINTER(fmi2Real))
        self._in_vrs = _vr_array([self.vr[k] for k in self.inputs])
        self._out_vrs = _vr_array([self.vr[k] for k in self.outputs])
        self._unknowns = self.der_vrs + [self.vr[k] for k in self.outputs]
        self._knowns = self.state_vrs + [self.vr[k] for k in self.inputs]

    def _log(self, env, name, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))

    def last_error(self):
        errs = [m[2] for m in self.messages if m[0] >= 2]
        return errs[-1] if errs else ""

    def instantiate(self, t0):
        """Instantiate, set the parameters, initialize; leaves the FMU in event mode."""
        self._cb = fmi2CallbackFunctions()
        self._cb.logger = fmi2CallbackLoggerTYPE(self._log)
        libc = ctypes.CDLL(None)
        self._cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(libc.calloc)
        self._cb.freeMemory = fmi2CallbackFreeMemoryTYPE(libc.free)
        self.fmu = FMU2Model(guid=self.md.guid, unzipDirectory=self.dir,
                             modelIdentifier=self.md.modelExchange.modelIdentifier, instanceName=self.name)
        self.fmu.instantiate(callbacks=self._cb, loggingOn=False)
        self.c = self.fmu.component
        self.fmu.setupExperiment(startTime=t0)
        self.fmu.enterInitializationMode()
        for k, v in self.params.items():
            ref, typ = [self.vr[k]], self.var[k].type
            if typ == "Boolean":
                self.fmu.setBoolean(ref, [bool(v)])
            elif typ in ("Integer", "Enumeration"):
                self.fmu.setInteger(ref, [int(v)])
            elif typ == "String":
                self.fmu.setString(ref, [str(v)])
            else:
                self.fmu.setReal(ref, [float(v)])
        self.fmu.exitInitializationMode()

    def free(self):
        if self.fmu is not None:
            try:
                self.fmu.terminate()
            except Exception:  # after an error the instance may only be freed
                pass
            self.fmu.freeInstance()
            self.fmu = None

    # The calls of the right-hand side, on the preallocated buffers.
    def set_time_states(self, t, x):
        self.fmu.fmi2SetTime(self.c, t)
        if self.nx:
            self.x[:] = x
            self.fmu.fmi2SetContinuousStates(self.c, self._px, self.nx)

    def get_states(self):
        if self.nx:
            self.fmu.fmi2GetContinuousStates(self.c, self._px, self.nx)
        return self.x.copy()

    def get_nominals(self):
        if self.nx:
            self.fmu.fmi2GetNominalsOfContinuousStates(self.c, self._px, self.nx)
        return self.x.copy()

    def set_inputs(self, u):
        if len(self.inputs):
            self.u[:] = u
            self.fmu.fmi2SetReal(self.c, self._in_vrs, len(self.inputs), self._pu)

    def get_outputs(self):
        if len(self.outputs):
            self.fmu.fmi2GetReal(self.c, self._out_vrs, len(self.outputs), self._py)
        return self.y

    def derivatives(self):
        if self.nx:
            self.fmu.fmi2GetDerivatives(self.c, self._pdx, self.nx)
        return self.dx

    def indicators(self):
        if self.nz:
            self.fmu.fmi2GetEventIndicators(self.c, self._pz, self.nz)
        return self.z

    def partials(self):
        """d(der, outputs)/d(states, inputs) at the current point: one directional
        derivative per known (a unit seed). Returns (Fx, Fu, Hx, Hu)."""
        nk, nu = len(self._knowns), len(self._unknowns)
        m = np.zeros((nu, nk))
        unk = _vr_array(self._unknowns)
        one = (fmi2Real * 1)(1.0)
        out = (fmi2Real * nu)()
        for j, k in enumerate(self._knowns):
            self.fmu.fmi2GetDirectionalDerivative(self.c, unk, nu, _vr_array([k]), 1, one, out)
            m[:, j] = out[:]
        nx = self.nx
        return m[:nx, :nx], m[:nx, nx:], m[nx:, :nx], m[nx:, nx:]


class Master:
    """The components (list of MeComponent) and the connections
    [(from component, output, to component, input)]: every input of a component's `inputs`
    must be connected once, from one of the other component's `outputs`."""

    def __init__(self, components, connections):
        self.comps = list(components)
        self.by_name = {c.name: c for c in self.comps}
        off = 0
        self.slices = []
        for c in self.comps:
            self.slices.append(slice(off, off + c.nx))
            off += c.nx
        self.n = off
        # Global output and input indices; P (inputs x outputs) maps outputs to inputs.
        self.out_index, self.in_index = {}, {}
        for c in self.comps:
            for o in c.outputs:
                self.out_index[c.name, o] = len(self.out_index)
            for i in c.inputs:
                self.in_index[c.name, i] = len(self.in_index)
        self.P = np.zeros((len(self.in_index), len(self.out_index)))
        self.source = {}
        for a, ao, b, bi in connections:
            if (b, bi) in self.source:
                raise ValueError(f"input {b}.{bi} connected twice")
            self.source[b, bi] = (a, ao)
            self.P[self.in_index[b, bi], self.out_index[a, ao]] = 1.0
        for key in self.in_index:
            if key not in self.source:
                raise ValueError(f"input {key[0]}.{key[1]} is not connected")
        # Evaluation order: components without feedthrough first, then the feedthrough ones
        # in list order; a feedthrough input must come from a component evaluated before.
        self.order = [c for c in self.comps if not c.feedthrough] + [c for c in self.comps if c.feedthrough]
        done = {c.name for c in self.comps if not c.feedthrough}
        for c in self.comps:
            if c.feedthrough:
                for i in c.inputs:
                    src = self.source[c.name, i][0]
                    if src not in done:
                        raise ValueError(f"{c.name}.{i} comes from {src}, not evaluated before {c.name} "
                                         "(an algebraic loop or a wrong order)")
                done.add(c.name)
        self._src_comp = {c.name: [(self.by_name[self.source[c.name, i][0]],
                                    self.by_name[self.source[c.name, i][0]].outputs.index(self.source[c.name, i][1]))
                                   for i in c.inputs] for c in self.comps}
        self.nz = sum(c.nz for c in self.comps)
        self.counts = {"rhs": 0, "jac": 0, "events": 0, "state_events": 0, "time_events": 0, "indicators": 0}
        self._cache_key = None
        self._z = np.zeros(self.nz)

    # ------------------------------------------------------------------ evaluation
    def _inputs_of(self, c):
        return [src.y[k] for src, k in self._src_comp[c.name]]

    def _propagate(self):
        """Outputs to inputs in evaluation order (the components' states and time set)."""
        for c in self.order:
            if c.feedthrough:
                c.set_inputs(self._inputs_of(c))
            c.get_outputs()
        for c in self.comps:
            if not c.feedthrough:
                c.set_inputs(self._inputs_of(c))

    def evaluate(self, t, y):
        """Sets every FMU to (t, y) and passes the outputs to the inputs."""
        for c, s in zip(self.comps, self.slices):
            c.set_time_states(t, y[s])
        self._propagate()
        self._cache_key = None

    def rhs(self, t, y):
        self.counts["rhs"] += 1
        self.evaluate(t, y)
        out = np.empty(self.n)
        for c, s in zip(self.comps, self.slices):
            out[s] = c.derivatives()
        return out

    def indicators(self, t, y):
        """All event indicators at (t, y) (cached: scipy calls one event function per
        indicator with the same point)."""
        key = (t, y.tobytes())
        if key != self._cache_key:
            self.counts["indicators"] += 1
            self.evaluate(t, y)
            k = 0
            for c in self.comps:
                self._z[k:k + c.nz] = c.indicators()
                k += c.nz
            self._cache_key = key
        return self._z

    def jac(self, t, y):
        """The global Jacobian from the FMUs' directional derivatives (module docs)."""
        self.counts["jac"] += 1
        self.evaluate(t, y)
        nu, ny = self.P.shape
        Fx = np.zeros((self.n, self.n))
        Fu = np.zeros((self.n, nu))
        Hx = np.zeros((ny, self.n))
        Hu = np.zeros((ny, nu))
        for c, s in zip(self.comps, self.slices):
            fx, fu, hx, hu = c.partials()
            iu = [self.in_index[c.name, i] for i in c.inputs]
            iy = [self.out_index[c.name, o] for o in c.outputs]
            Fx[s, s] = fx
            if iu:
                Fu[s, iu] = fu
            if iy:
                Hx[np.ix_(iy, range(s.start, s.stop))] = hx
                if iu:
                    Hu[np.ix_(iy, iu)] = hu
        dydx = np.linalg.solve(np.eye(ny) - Hu @ self.P, Hx)
        return Fx + Fu @ self.P @ dydx

    def read(self, record):
        """{(component, variable): value} of the recorded variables at the current point."""
        out = {}
        get = {"Integer": "getInteger", "Enumeration": "getInteger", "Boolean": "getBoolean"}
        for name, names in record.items():
            c = self.by_name[name]
            for k in names:
                out[name, k] = getattr(c.fmu, get.get(c.var[k].type, "getReal"))([c.vr[k]])[0]
        return out

    # ------------------------------------------------------------------ events
    def _event_iteration(self):
        """fmi2EnterEventMode on every FMU, fmi2NewDiscreteStates until none needs more,
        fmi2EnterContinuousTimeMode. Returns (states changed, next time event or inf)."""
        for c in self.comps:
            c.fmu.enterEventMode()
        return self._discrete_states()

    def _discrete_states(self):
        changed, t_next = False, np.inf
        for _ in range(100):
            needed = False
            t_next = np.inf
            for c in self.comps:
                nds, term, _, vals, defined, nxt = c.fmu.newDiscreteStates()
                if term:
                    raise RuntimeError(f"{c.name} asked to terminate: {c.last_error()}")
                needed |= nds
                changed |= vals
                if defined:
                    t_next = min(t_next, nxt)
            self._propagate()
            if not needed:
                break
        else:
            raise RuntimeError("event iteration did not converge in 100 rounds")
        for c in self.comps:
            c.fmu.enterContinuousTimeMode()
        return changed, t_next

    def _past_the_crossing(self, sol):
        """The event point of a terminal scipy event, moved (on the dense output of the last
        step) to the first time where the indicator that fired has left the sign it had at
        the step's start: scipy's brentq may return a root on either side, and an FMU at a
        point on the old side keeps its mode, after which the same root is found again (an
        endless loop at a grazing crossing, where the indicator turns back at once).
        Returns (t, y)."""
        t_r = sol.t[-1]
        fired = [k for k, te in enumerate(sol.t_events) if len(te) and te[-1] == t_r]
        if len(sol.t) < 2 or not fired:
            return t_r, sol.y[:, -1]
        before = np.sign(self.indicators(sol.t[-2], sol.y[:, -2])[fired].copy())
        t, dt = t_r, 4 * np.finfo(float).eps * max(abs(t_r), 1e-300)
        for _ in range(60):
            y = sol.sol(t)
            z = self.indicators(t, y)[fired]
            if np.all((before == 0) | (np.sign(z) == -before)):
                return t, y
            t = t_r + dt
            dt *= 2
        raise RuntimeError(f"no point past the crossing of indicators {fired} near t = {t_r}")

    def state(self):
        return np.concatenate([c.get_states() for c in self.comps])

    def nominals(self):
        return np.concatenate([c.get_nominals() for c in self.comps])

    # ------------------------------------------------------------------ run
    def start(self, t0=0.0, rtol=1e-9, atol=None, use_jac=True, method="Radau", max_step=np.inf):
        """Instantiates and initializes every FMU at t0, runs the initial event iteration
        (after fmi2ExitInitializationMode each FMU is in event mode) and sets the solver
        options. atol: per state (default rtol times the FMUs' nominal values)."""
        self.counts = dict.fromkeys(self.counts, 0)
        self._stalled = 0
        self._cache_key = None
        for c in self.comps:
            c.instantiate(t0)
        self._propagate()
        _, self.t_next = self._discrete_states()
        self.t, self.y = t0, self.state()
        self.opts = dict(method=method, rtol=rtol, max_step=max_step,
                         atol=rtol * np.abs(self.nominals()) if atol is None else atol)
        self.use_jac = use_jac
        self.scipy = {"nfev": 0, "njev": 0, "nlu": 0, "steps": 0, "segments": 0}
        self._events = []
        for k in range(self.nz):
            def ev(t, yy, k=k):
                return self.indicators(t, yy)[k]
            ev.terminal = True
            self._events.append(ev)

    def advance(self, stop, t_out=(), record=None):
        """Integrates from the current point to `stop` (events handled on the way) and
        returns {(component, variable): values at t_out} for the `record` variables
        ({component: [variables]}), each read from the dense output of the segment holding
        that time (the left limit at an event time). The FMUs stay instantiated."""
        t_out = np.asarray(t_out, dtype=float)
        record = record or {}
        rows = {(n, v): np.full(len(t_out), np.nan) for n, vs in record.items() for v in vs}
        i_out = int(np.searchsorted(t_out, self.t, side="right"))
        try:
            while self.t < stop:
                t_end = min(stop, self.t_next)
                if t_end <= self.t:  # a time event at the current time: no integration
                    self._handle_event(self.t, self.y, "time_events")
                    continue
                sol = solve_ivp(self.rhs, (self.t, t_end), self.y, jac=self.jac if self.use_jac else None,
                                events=self._events or None, dense_output=True, **self.opts)
                if sol.status < 0:
                    raise RuntimeError(f"solve_ivp failed at t = {sol.t[-1]}: {sol.message}")
                for k in ("nfev", "njev", "nlu"):
                    self.scipy[k] += getattr(sol, k)
                self.scipy["steps"] += len(sol.t) - 1
                self.scipy["segments"] += 1
                t_stop, y_stop = sol.t[-1], sol.y[:, -1]
                if sol.status == 1:
                    t_stop, y_stop = self._past_the_crossing(sol)
                # Outputs of this segment (the FMUs are still in its mode).
                while i_out < len(t_out) and t_out[i_out] <= t_stop:
                    ts = t_out[i_out]
                    self.evaluate(ts, sol.sol(ts) if ts != t_stop else y_stop)
                    for key, v in self.read(record).items():
                        rows[key][i_out] = v
                    i_out += 1
                if sol.status == 1:
                    self._handle_event(t_stop, y_stop, "state_events")
                elif t_stop >= self.t_next:
                    self._handle_event(t_stop, y_stop, "time_events")
                else:
                    self.t, self.y = t_stop, y_stop.copy()
        except Exception as e:
            msgs = "; ".join(f"{c.name}: {c.last_error()}" for c in self.comps if c.last_error())
            raise RuntimeError(f"{e} [{msgs}]") from e
        return rows

    def _handle_event(self, t, y, kind):
        # Events that do not let time advance: a loop of the event logic, not a simulation.
        self._stalled = self._stalled + 1 if t == self.t else 0
        if self._stalled > 100:
            raise RuntimeError(f"more than 100 events at t = {t} without progress")
        self.evaluate(t, y)
        self.counts["events"] += 1
        self.counts[kind] += 1
        changed, self.t_next = self._event_iteration()
        self.t, self.y = t, (self.state() if changed else np.array(y, dtype=float))

    def free(self):
        for c in self.comps:
            c.free()

    def simulate(self, stop, t_out, record, **options):
        """start (options: those of `start`), advance to `stop` recording `record` at
        `t_out`, free. Returns {"time": t_out, (component, variable): array, "counts": the
        master's and scipy's counts, "wall": seconds}."""
        wall = time.perf_counter()
        self.start(**options)
        try:
            rows = self.advance(stop, t_out, record)
        finally:
            self.free()
        res = {"time": np.asarray(t_out, dtype=float), **rows}
        res["counts"] = dict(self.counts, **{f"scipy_{k}": v for k, v in self.scipy.items()})
        res["wall"] = time.perf_counter() - wall
        return res
