"""Parameter sweeps on GearStage in the seed 003 dimensionless form.

Per point: after `transient` excitation periods, `samples` periods are sampled `per_period`
times each. Returned: the Poincaré section (u, u' once per period, at mesh phase = 0 mod 2 pi),
max/min/rms of u, u' and any further outputs (over the sampled points), the fraction of the
sampled points on the drive flank, in the gap and on the back flank (seed 004's three mesh
regions; a sampled fraction, accurate to about 1/(samples*per_period)), and the number of
contact onsets (`mesh.impacts`, counted exactly by the FMU's event location).

Two modes: independent runs (every point from the same initial condition, any order, any
executor) and continuation (`up`/`down`: one FMU run through the sorted grid, `w_ref` tuned at
a Poincaré section between points, so the state of the last point starts the next one and
jumps and hysteresis show). Only `omega` can be continued in one run (the one tunable
parameter); other parameters are swept independently.
"""
from dataclasses import dataclass, field, asdict, replace
import math

import numpy as np

from . import nondim
from .fmu import cached_slave, GEARSTAGE


@dataclass(frozen=True)
class Case:
    """A dimensionless case on a gear, with its initial condition and solver tolerance."""

    nd: nondim.Dimensionless = nondim.Dimensionless()
    gear: nondim.Gear = nondim.Gear()
    u0: float = None
    udot0: float = 0.0
    rtol: float = 1e-9
    #: None (seed 003 cosine stiffness) or `nondim.rectangular(eps, kappa)` (seed 004).
    stiffness: tuple = None

    def with_param(self, name, value):
        return replace(self, nd=self.nd.replace(**{name: value}))

    def start_values(self):
        return nondim.to_fmu(self.nd, self.gear, self.u0, self.udot0, self.rtol,
                             stiffness=self.stiffness)


@dataclass(frozen=True)
class Settings:
    transient: int = 300
    samples: int = 64
    per_period: int = 16
    outputs: tuple = ()
    #: Renormalisations of the Lyapunov estimate after the samples (0: none).
    lyapunov: int = 0
    lyapunov_every: int = 1


@dataclass
class Point:
    param: str
    value: float
    u: np.ndarray
    udot: np.ndarray
    stats: dict = field(default_factory=dict)
    frac_drive: float = 0.0
    frac_gap: float = 0.0
    frac_back: float = 0.0
    impacts: int = 0
    lyapunov: float = float("nan")

    def row(self):
        d = asdict(self)
        d["u"], d["udot"] = self.u.tolist(), self.udot.tolist()
        return d


def _advance(slave, t0, T, n):
    for k in range(1, n + 1):
        slave.step_to(t0 + k * T)


def sample(slave, case, settings):
    """Runs the transient and the sampled periods from the slave's current time (a section
    point); returns a Point (param/value left for the caller)."""
    gear = case.gear
    T = nondim.period(case.nd, gear)
    names = ["mesh.x", "mesh.xdot"] + list(settings.outputs)
    vr = slave.vr(names)
    vr_int = slave.vr(["mesh.contact", "mesh.impacts"])
    t0 = slave.t
    _advance(slave, t0, T, settings.transient)
    t1 = t0 + settings.transient * T
    n = settings.samples * settings.per_period
    vals = np.empty((n, len(names)))
    contact = np.empty(n, dtype=int)
    imp0 = slave.get_int(vr_int)[1]
    h = T / settings.per_period
    for k in range(1, n + 1):
        slave.step_to(t1 + k * h)
        vals[k - 1] = slave.get(vr)
        contact[k - 1] = slave.get_int(vr_int)[0]
    imp1 = slave.get_int(vr_int)[1]
    u = vals[:, 0] / gear.b
    udot = vals[:, 1] / (gear.b * gear.omega0)
    sec = slice(settings.per_period - 1, None, settings.per_period)
    stats = {}
    cols = {"u": u, "udot": udot}
    cols.update({nm: vals[:, 2 + i] for i, nm in enumerate(settings.outputs)})
    for nm, c in cols.items():
        stats[nm] = {"max": float(c.max()), "min": float(c.min()), "rms": float(np.sqrt(np.mean(c * c)))}
    return Point(
        param="", value=float("nan"), u=u[sec].copy(), udot=udot[sec].copy(), stats=stats,
        frac_drive=float(np.mean(contact == 1)), frac_gap=float(np.mean(contact == 0)),
        frac_back=float(np.mean(contact == -1)), impacts=int(imp1 - imp0),
    ), (u, udot)


def run_point(case, settings, param, value, fmu=GEARSTAGE):
    """One independent point: reset, start from the case's initial condition."""
    slave = cached_slave(fmu)
    c = case.with_param(param, value)
    slave.start(c.start_values())
    p, _ = sample(slave, c, settings)
    p.param, p.value = param, float(value)
    _lyapunov(slave, c, settings, p)
    return p


def _lyapunov(slave, case, settings, p):
    if settings.lyapunov > 0:
        from .lyapunov import from_section

        p.lyapunov = from_section(slave, case, settings.lyapunov, settings.lyapunov_every)


def run_continuation(case, settings, values, fmu=GEARSTAGE):
    """Continuation in omega over `values` in the given order: one run, w_ref tuned at a
    Poincaré section between points (the state carries over)."""
    slave = cached_slave(fmu)
    out = []
    for i, w in enumerate(values):
        c = case.with_param("omega", w)
        if i == 0:
            slave.start(c.start_values())
        else:
            slave.set("w_ref", nondim.w_ref(c.nd, c.gear))
        p, _ = sample(slave, c, settings)
        p.param, p.value = "omega", float(w)
        _lyapunov(slave, c, settings, p)
        out.append(p)
    return out


def run_chunk(job):
    """Executor task: a list of independent points or one continuation."""
    kind, case, settings, param, values, fmu = job
    fmu = fmu.path() if hasattr(fmu, "path") else fmu
    if kind == "independent":
        return [run_point(case, settings, param, v, fmu) for v in values]
    return run_continuation(case, settings, values, fmu)


def poincare(case, n=2000, transient=300, fmu=GEARSTAGE):
    """The Poincaré section of one run: `n` points (u, u') once per excitation period."""
    slave = cached_slave(fmu)
    slave.start(case.start_values())
    p, _ = sample(slave, case, Settings(transient=transient, samples=n, per_period=1))
    return p.u, p.udot


def grid(spec):
    """'a:b:n' -> numpy linspace(a, b, n); a list passes through."""
    if isinstance(spec, str):
        a, b, n = spec.split(":")
        return np.linspace(float(a), float(b), int(n))
    return np.asarray(spec, dtype=float)


def sweep(case, param, values, settings=Settings(), mode="independent", executor=None,
          fmu=GEARSTAGE, chunk=8, progress=None):
    """Runs `param` over `values`. mode: 'independent', 'up' or 'down' (continuation in
    omega, sorted ascending or descending). `executor`: None (serial, this process) or an
    `executor.DaskExecutor`. Returns the Points in grid order (continuation: sweep order)."""
    from .executor import SerialExecutor

    values = [float(v) for v in values]
    ex = executor or SerialExecutor()
    if mode == "independent":
        jobs = [("independent", case, settings, param, values[i:i + chunk], None)
                for i in range(0, len(values), chunk)]
    elif mode in ("up", "down"):
        if param != "omega":
            raise ValueError("continuation sweeps run in omega (the tunable w_ref)")
        vs = sorted(values, reverse=(mode == "down"))
        jobs = [("continuation", case, settings, param, vs, None)]
    else:
        raise ValueError(f"mode must be independent, up or down, got {mode!r}")
    results = ex.map(run_chunk, jobs, fmu, progress=progress, sizes=[len(j[4]) for j in jobs])
    return [p for r in results for p in r]
