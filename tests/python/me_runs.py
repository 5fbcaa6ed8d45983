"""Model Exchange runs of the gearfmu FMUs for test_me_fmpy.py.

* `simulate_me`: fmpy's own ME master (`fmpy.simulate_fmu(..., fmi_type='ModelExchange',
  solver='CVode')`), sampled on the output grid only (`record_events=False`), so that its
  rows line up with a Co-Simulation run of the same grid;
* `simulate_cs`: the same FMU in Co-Simulation, its own integrator at the tolerance of the
  FMU's `rtol` parameter (the FMUs ignore the experiment tolerance of fmi2SetupExperiment);
* `me_loop`: an ME master of our own on fmpy's FMU2Model and fmpy's CVODE wrapper (the
  same solver object and settings as `simulate_fmu`: BDF, atol = rtol * nominal, max step
  stop/50), written out so that every event is seen: for each event-mode entry it records
  the time, whether it was a state or a time event, the directions of the indicator roots
  CVODE found, and `mesh.contact` / `mesh.impacts` just before fmi2EnterEventMode and just
  after the event iteration; and every nextEventTime the FMU announced.
* `Log`: a logger callback collecting the FMU's messages (status, category, text)."""
import ctypes
from dataclasses import dataclass, field

import fmpy
import numpy as np
from conftest import extracted, model_description, simulate
from fmpy.fmi2 import (
    FMU2Model,
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.sundials import CVodeSolver
from masters import setter, split


class Log:
    """Logger callback (`me_loop(..., logger=Log())`, `cs_loop`): keeps (status, category,
    message) of every message the FMU logs. Not for `fmpy.simulate_fmu(logger=...)`: that
    routes fmpy's one process-wide logger proxy (fmpy/logging) to the callback and leaves it
    there after the run, so every later instance with fmpy's default callbacks calls the freed
    callback and the process crashes."""

    def __init__(self):
        self.messages = []

    def __call__(self, env, instance, status, category, message):
        self.messages.append((int(status), category.decode(), message.decode()))

    def errors(self):
        """The messages logged with fmi2Error (3) or fmi2Fatal (4)."""
        return [m for m in self.messages if m[0] >= 3]


def simulate_me(fmu, stop, step, start_values, outputs, rtol, record_events=False, **kw):
    """fmpy.simulate_fmu in Model Exchange with CVODE at relative tolerance `rtol`, sampled at
    t = 0, step, ..., stop (with `record_events`, fmpy adds two rows per event: the values
    before and after it)."""
    return fmpy.simulate_fmu(
        extracted(fmu),
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=rtol,
        stop_time=stop,
        output_interval=step,
        start_values=start_values,
        output=outputs,
        record_events=record_events,
        model_description=model_description(fmu),
        **kw,
    )


def simulate_cs(fmu, stop, step, start_values, outputs, rtol):
    """The same FMU in Co-Simulation (fmpy simulate_fmu, communication step `step`), its own
    solver at relative tolerance `rtol` (the FMU's `rtol` parameter)."""
    return simulate(fmu, stop, step, dict(start_values, rtol=rtol), outputs)


def callbacks_for(logger):
    """FMI callbacks that hand the FMU's messages to `logger` directly (no fmpy proxy: our
    FMUs pass the message as the whole format string, with no arguments)."""
    libc = ctypes.CDLL(None)
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(libc.calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(libc.free)
    return cb


def cs_loop(fmu, stop, step, start_values, outputs, logger):
    """The FMU in Co-Simulation with fixed steps `step` to `stop`, its messages to `logger`;
    the Real `outputs` at every communication point (a structured array with "time")."""
    md = model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=extracted(fmu), modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName="cs-loop")
    cb = callbacks_for(logger)
    s.instantiate(callbacks=cb)
    try:
        params, inputs = split(start_values, md)
        set_ = setter(s, md)
        s.setupExperiment(startTime=0.0, stopTime=stop)
        for k, v in inputs.items():
            set_(k, v)
        s.enterInitializationMode()
        for k, v in params.items():
            set_(k, v)
        s.exitInitializationMode()
        out_vr = [vr[n] for n in outputs]
        n = int(round(stop / step))
        rows = [[0.0, *s.getReal(out_vr)]]
        for i in range(n):
            s.doStep(currentCommunicationPoint=i * step, communicationStepSize=step)
            rows.append([(i + 1) * step, *s.getReal(out_vr)])
        s.terminate()
    finally:
        s.freeInstance()
    return np.rec.fromarrays(np.array(rows).T, names=["time", *outputs])


@dataclass
class Event:
    """One entry into event mode of `me_loop`."""

    t: float
    state: bool  # CVODE found a root of an event indicator
    time: bool  # the FMU's nextEventTime was reached
    roots: tuple  # per indicator: +1 rose through 0, -1 fell through 0, 0 no root (CVODE's rootsfound)
    before: dict  # tracked discrete outputs in continuous-time mode just before fmi2EnterEventMode
    after: dict  # the same after the event iteration (fmi2NewDiscreteStates until converged)


@dataclass
class LoopRun:
    time: np.ndarray
    values: dict  # output name -> samples at `time`
    events: list = field(default_factory=list)
    next_event_times: list = field(default_factory=list)  # every nextEventTime announced, in order
    initial: dict = field(default_factory=dict)  # tracked discrete outputs after the initial event iteration
    final: dict = field(default_factory=dict)  # and at the end

    def __getitem__(self, name):
        return self.time if name == "time" else self.values[name]


class _NoInput:
    """fmpy's CVodeSolver applies the master's input signals in its root function; the loop
    has none (inputs are constant start values)."""

    def apply(self, *args, **kw):
        pass


def _event_iteration(m, times):
    """fmi2NewDiscreteStates until no new discrete states are needed; the nextEventTime
    (None if not defined). Appends a defined one to `times`."""
    needed, nt = True, None
    while needed:
        needed, terminate, _, _, defined, t_next = m.newDiscreteStates()
        assert not terminate, "the FMU asked to terminate the simulation"
        nt = t_next if defined else None
    if nt is not None:
        times.append(nt)
    return nt


def me_loop(fmu, stop, step, start_values, outputs, rtol, track=("mesh.contact", "mesh.impacts"), logger=None):
    """Model Exchange from 0 to `stop` with CVODE (fmpy's wrapper) at `rtol`, the Real
    `outputs` sampled every `step`; CVODE is stopped at every nextEventTime the FMU announces.
    Records every event (see `Event`) and the `track`ed discrete outputs at the start and the
    end. `logger`: an fmpy logger callback (e.g. `Log()`)."""
    md = model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    track = [n for n in track if n in vr]
    callbacks = None if logger is None else callbacks_for(logger)
    m = FMU2Model(guid=md.guid, unzipDirectory=extracted(fmu), modelIdentifier=md.modelExchange.modelIdentifier,
                  instanceName="me-loop")
    m.instantiate(callbacks=callbacks)
    try:
        params, inputs = split(start_values, md)
        set_ = setter(m, md)
        m.setupExperiment(startTime=0.0, stopTime=stop)
        for k, v in inputs.items():
            set_(k, v)
        m.enterInitializationMode()
        for k, v in params.items():
            set_(k, v)
        m.exitInitializationMode()
        run = LoopRun(time=None, values={})
        nt = _event_iteration(m, run.next_event_times)
        m.enterContinuousTimeMode()
        nx, nz = md.numberOfContinuousStates, md.numberOfEventIndicators
        solver = CVodeSolver(nx=nx, nz=nz, get_x=m.getContinuousStates, set_x=m.setContinuousStates,
                             get_dx=m.getDerivatives, get_z=m.getEventIndicators,
                             get_nominals=m.getNominalsOfContinuousStates, set_time=m.setTime, input=_NoInput(),
                             startTime=0.0, maxStep=stop / 50.0, relativeTolerance=rtol)
        out_vr = [vr[n] for n in outputs]
        discrete = lambda: dict(zip(track, m.getInteger([vr[n] for n in track]))) if track else {}  # noqa: E731
        n = int(round(stop / step))
        times, rows = [0.0], [m.getReal(out_vr)]
        run.initial = discrete()
        t, k = 0.0, 0
        while k < n:
            t_out = (k + 1) * step
            target = t_out
            if nt is not None and nt < target:
                target = nt
            state_event, roots, t = solver.step(t, target)
            m.setTime(t)
            time_event = nt is not None and not state_event and t == nt
            if state_event or time_event:
                before = discrete()
                m.enterEventMode()
                nt = _event_iteration(m, run.next_event_times)
                m.enterContinuousTimeMode()
                run.events.append(Event(t, bool(state_event), bool(time_event), tuple(int(r) for r in roots),
                                        before, discrete()))
                solver.reset(t)
            if t == t_out:
                k += 1
                times.append(t)
                rows.append(m.getReal(out_vr))
        run.final = discrete()
        m.terminate()
        del solver
    finally:
        m.freeInstance()
    rows = np.array(rows)
    run.time = np.array(times)
    run.values = {name: rows[:, i] for i, name in enumerate(outputs)}
    return run
