"""FMI 3.0 Co-Simulation with event mode and early return, and the intermediate-update
callback, on GearStage in the rattle scenario tests/scenarios/rect_rattle.txt (5 % load, 50 um
of transmission error, rectangular stiffness: contact onsets, separations, noPulling regime
changes and stiffness-segment switches in every mesh cycle), in fmpy's FMU3Slave.

The master of the early-return run instantiates with eventModeUsed = earlyReturnAllowed =
true, leaves the event mode after initialization (fmi3UpdateDiscreteStates,
fmi3EnterStepMode), and steps to each grid point i*step; on every early return
(earlyReturn = eventHandlingNeeded = true) it calls fmi3EnterEventMode,
fmi3UpdateDiscreteStates (until no update is needed), fmi3EnterStepMode, and goes on from
lastSuccessfulTime to the grid point. The plain run is fmi3_runs' loop without event mode.

(a) The outputs at the grid points equal the plain run's bit for bit (the FMU's integrator
    takes the same internal steps whether it returns early or not).
(b) Every impact (increment of mesh.impacts, contact from 0 to +-1) happens at an early
    return: per grid interval the plain run's impacts are the onset returns inside it. At an
    onset return the teeth are on the flank: the contact indicator of the model is the
    relative displacement x = delta - e (output mesh.x; with transmission error the flank is
    not at |mesh.delta| = b) against the half gap b = backlash.current/2, so
    ||mesh.x| - b| <= |mesh.xdot| * 1e-12 s + 1e-18 m is the return landing on the impact time
    to 1e-12 s (1e-18 m: the rounding of x = delta - e at |x| ~ 1e-4 m).
(c) The number of contact-onset early returns equals the increase of mesh.impacts.
The callback: called at increasing times inside each step, outputs read there with
fmi3GetFloat64 are finite, and the grid results equal the plain run's bit for bit; a request
for early return from the callback makes fmi3DoStep return earlyReturn = true (without
eventHandlingNeeded) at the callback's time, and the run goes on from there to the same grid
results."""
import math

import numpy as np
import pytest
from conftest import read_scenario
from fmi3_runs import fmu3_path, open_slave3
from masters import OUTPUTS, split

MODEL, SCENARIO = "GearStage", "rect_rattle"
FLOATS = OUTPUTS[MODEL] + ["mesh.x", "mesh.xdot", "backlash.current"]
INTS = ["mesh.contact", "mesh.impacts"]
EVENT_TIME_TOL = 1e-12  # s


@pytest.fixture(scope="module", autouse=True)
def fmi3_fmu():
    if not fmu3_path(MODEL).exists():
        pytest.fail(f"{fmu3_path(MODEL)} missing: run scripts/build-fmus")


class Run:
    """An FMU3Slave of GearStage started with the scenario; reads FLOATS and INTS."""

    def __init__(self, name, event_mode=False, **instantiate):
        self.stop, self.step, sv = read_scenario(SCENARIO)
        self.n = int(round(self.stop / self.step))
        self.s, names = open_slave3(MODEL, name, eventModeUsed=event_mode, **instantiate)
        v = names.vars3
        self.fvr = [v[n].valueReference for n in FLOATS]
        self.ivr = [v[n].valueReference for n in INTS]
        params, inputs = split(sv, names.md2)
        set_ = names.setter(self.s)
        set_(inputs)
        self.s.enterInitializationMode(tolerance=None, startTime=0.0, stopTime=self.stop)
        set_(params)
        self.s.exitInitializationMode()
        if event_mode:
            # CS with event mode starts in Event Mode after initialization.
            self.update()
            self.s.enterStepMode()

    def floats(self):
        return self.s.getFloat64(self.fvr)

    def ints(self):
        return self.s.getInt32(self.ivr)

    def update(self):
        for _ in range(100):
            need, terminate, *_ = self.s.updateDiscreteStates()
            assert not terminate
            if not need:
                return
        raise AssertionError("fmi3UpdateDiscreteStates still needs an update after 100 calls")

    def free(self):
        self.s.terminate()
        self.s.freeInstance()


def plain_run():
    r = Run("plain")
    fl, it = [], []
    for i in range(r.n):
        flags = r.s.doStep(i * r.step, r.step)
        assert flags == (False, False, False, i * r.step + r.step), f"step {i}: {flags}"
        fl.append(r.floats())
        it.append(r.ints())
    r.free()
    return np.array(fl), np.array(it)


def early_return_run():
    """The grid rows and every early return: (time, floats at the return, contact and
    impacts before the step, contact and impacts after the event handling)."""
    r = Run("early", event_mode=True, earlyReturnAllowed=True)
    fl, it, events = [], [], []
    t = 0.0
    before = r.ints()
    for i in range(r.n):
        target = i * r.step + r.step
        while True:
            event, terminate, early, last = r.s.doStep(t, target - t)
            assert not terminate
            if not early:
                assert not event and last == target, f"step to {target}: event {event}, last {last}"
                break
            assert event, f"early return at {last} without eventHandlingNeeded"
            assert t < last <= target, f"lastSuccessfulTime {last} outside ({t}, {target}]"
            at = r.floats()
            r.s.enterEventMode()
            r.update()
            after = r.ints()
            r.s.enterStepMode()
            events.append((last, at, before, after))
            before = after
            t = last
        t = target
        fl.append(r.floats())
        it.append(r.ints())
        before = it[-1]
    r.free()
    return np.array(fl), np.array(it), events


@pytest.fixture(scope="module")
def plain():
    return plain_run()


@pytest.fixture(scope="module")
def early():
    return early_return_run()


def onsets(events):
    """The early returns at which a contact started (mesh.impacts went up)."""
    return [e for e in events if e[3][1] > e[2][1]]


def test_grid_outputs_equal_the_plain_run(plain, early):
    """(a) bit for bit, floats and the contact state and impact count."""
    fl, it, events = early
    assert len(events) > 100, f"only {len(events)} early returns in the rattle"
    assert np.array_equal(fl, plain[0]), f"max |early - plain| = {np.max(np.abs(fl - plain[0]))}"
    assert np.array_equal(it, plain[1])


def test_every_impact_is_an_early_return(plain, early):
    """(b), first part: in every grid interval the plain run's new impacts are contact-onset
    early returns inside it, each from the gap (contact 0) onto a flank (+-1), one impact each."""
    _, it_plain = plain
    _, _, events = early
    stop, step, _ = read_scenario(SCENARIO)
    on = onsets(events)
    assert it_plain[-1][1] > 10, "the rattle has impacts"
    per_interval = np.zeros(len(it_plain), dtype=int)
    for t, _, before, after in on:
        assert before[0] == 0 and after[0] in (1, -1), f"onset at {t}: contact {before[0]} -> {after[0]}"
        assert after[1] == before[1] + 1, f"onset at {t}: impacts {before[1]} -> {after[1]}"
        per_interval[int(math.ceil(t / step - 1e-9)) - 1] += 1
    expected = np.diff(np.concatenate([[0], it_plain[:, 1]]))
    assert np.array_equal(per_interval, expected), "impacts of the plain run not at early returns"


def test_onset_returns_land_on_the_flank(early):
    """(b), second part: at every contact-onset return ||mesh.x| - b| <= |mesh.xdot| * 1e-12 s
    + 1e-18 m, b = backlash.current / 2 (the model's contact indicator; see the module
    docstring)."""
    _, _, events = early
    ix, iv, ib = (FLOATS.index(n) for n in ("mesh.x", "mesh.xdot", "backlash.current"))
    bad = []
    for t, at, _, _ in onsets(events):
        miss = abs(abs(at[ix]) - at[ib] / 2)
        if miss > abs(at[iv]) * EVENT_TIME_TOL + 1e-18:
            bad.append((t, miss, miss / abs(at[iv])))
    assert not bad, f"{len(bad)} of {len(onsets(events))} onset returns off the flank; first (t, |x|-b, time): {bad[:3]}"


def test_onset_returns_count_the_impacts(early):
    """(c) the contact-onset early returns are as many as mesh.impacts went up by, and no
    impact happened between early returns (outside event handling)."""
    _, it, events = early
    on = onsets(events)
    assert len(on) == it[-1][1] - 0 and len(on) > 10
    # Outside the event handling, impacts never change: each return's count before it is the
    # count after the previous event handling (or the last grid point).
    assert sum(e[3][1] - e[2][1] for e in events) == it[-1][1]


# The intermediate-update callback -------------------------------------------------------------


class Callback:
    """An intermediateUpdate callback recording (time, outputs) and optionally asking for an
    early return at its `request_at`-th call."""

    def __init__(self, request_at=None):
        self.calls, self.request_at, self.run, self.flags = [], request_at, None, []

    def __call__(self, env, time, set_requested, get_allowed, step_finished, can_return_early, early_req, early_time):
        self.flags.append((set_requested, get_allowed, step_finished, can_return_early))
        self.calls.append((time, self.run.floats()))
        if self.request_at is not None and len(self.calls) == self.request_at:
            early_req[0] = True
            early_time[0] = time


def callback_run(cb, early_allowed=False):
    r = Run("callback", earlyReturnAllowed=early_allowed, intermediateUpdate=cb)
    cb.run = r
    fl, per_step, returns = [], [], []
    t = 0.0
    for i in range(r.n):
        target = i * r.step + r.step
        k0 = len(cb.calls)
        while True:
            event, terminate, early, last = r.s.doStep(t, target - t)
            assert not (event or terminate)
            if not early:
                assert last == target
                break
            returns.append((last, len(cb.calls), r.floats()))
            t = last
        t = target
        per_step.append((i * r.step, target, cb.calls[k0:]))
        fl.append(r.floats())
    r.free()
    return np.array(fl), per_step, returns


def test_intermediate_update_callback(plain):
    cb = Callback()
    fl, per_step, _ = callback_run(cb)
    assert len(cb.calls) > len(per_step), "the callback is called after internal steps"
    assert all(f == (False, True, True, False) for f in cb.flags), set(cb.flags)
    for t0, t1, calls in per_step:
        times = [c[0] for c in calls]
        assert all(t0 < a <= t1 for a in times), f"callback times {times} outside ({t0}, {t1}]"
        assert all(a < b for a, b in zip(times, times[1:])), f"callback times not increasing in ({t0}, {t1}]"
        assert all(np.all(np.isfinite(c[1])) for c in calls)
    assert np.array_equal(fl, plain[0]), f"max |callback - plain| = {np.max(np.abs(fl - plain[0]))}"


def test_callback_requests_early_return(plain):
    """The 25th callback asks to return early: fmi3DoStep returns there (earlyReturn, not
    eventHandlingNeeded, lastSuccessfulTime = the callback's time, the outputs those the
    callback read); the master goes on to the grid point and the run ends as the plain one."""
    cb = Callback(request_at=25)
    fl, _, returns = callback_run(cb, early_allowed=True)
    assert len(returns) == 1, returns
    last, n_calls, at = returns[0]
    assert n_calls == 25 and last == cb.calls[24][0] and at == cb.calls[24][1]
    assert cb.flags[24][3] is True, "canReturnEarly with earlyReturnAllowed"
    assert np.array_equal(fl, plain[0]), f"max |callback - plain| = {np.max(np.abs(fl - plain[0]))}"
