"""Parameter sweeps in the dimensionless form of Margielewicz, Gąska and Wojnar (2017) (see
`nondim`), on GearStage or on another model through the case's `target` (`target.py`: the
FMU, the observed mesh, the tuned frequency parameters and the scales).

Per point: after `transient` excitation periods, `samples` periods are sampled `per_period`
times each. Returned: the Poincaré section (u, u' once per period, at mesh phase = 0 mod 2 pi),
max/min/rms of u, u' and any further outputs (over the sampled points), the fraction of the
sampled points on the drive flank, in the gap and on the back flank (the three mesh regions
of the combined-damping study: normal mesh, tooth separation, back-flank mesh; a sampled
fraction, accurate to about 1/(samples*per_period)), and the number of contact onsets
(`mesh.impacts`, counted exactly by the FMU's event location). `u = x/b` is the observed
mesh's deflection per half gap (GearStage's `mesh.x`; a planetary case's `sunMesh.x[n]`).

Two modes: independent runs (every point from the same initial condition, any order, any
executor) and continuation (`up`/`down`: one FMU run through the sorted grid, the target's
frequency parameters (`w_ref`) tuned at a Poincaré section between points, so the state of the last point starts the next one and
jumps and hysteresis show). Only `omega` can be continued in one run (the one tunable
parameter); other parameters are swept independently.

`Case.overrides` sets any further FMU start values (e.g. the polynomial damping terms
`mesh.k1` .. `mesh.k3m`) on top of the dimensionless mapping, in every instance a sweep
starts, on every executor.
"""
from __future__ import annotations

from dataclasses import dataclass, field, asdict, replace
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import nondim
from .fmu import PathLike, Slave, cached_slave
from .target import GearStageTarget

#: Grid values: a sequence of floats or a 1-d array.
Values = Union[Sequence[float], np.ndarray]


@dataclass(frozen=True)
class Case:
    """A dimensionless case on a gear, with its initial condition, solver tolerance and
    further FMU start values (`overrides`: (name, value) pairs applied after the mapping)."""

    nd: nondim.Dimensionless = nondim.Dimensionless()
    gear: nondim.Gear = nondim.Gear()
    u0: Optional[float] = None
    udot0: float = 0.0
    rtol: float = 1e-9
    #: None (the cosine stiffness of `nondim`) or `nondim.rectangular(eps, kappa)`.
    stiffness: Optional[tuple] = None
    #: FMU start values (name, value) set after `nondim.to_fmu`'s, so they win.
    overrides: Tuple[Tuple[str, Any], ...] = ()
    #: The model the case runs on (`target.GearStageTarget`, `planetary.PlanetaryTarget`).
    target: Any = GearStageTarget()

    def with_param(self, name: str, value: float) -> "Case":
        """The case with the dimensionless parameter `name` (h, alpha, f_sr, f_e, omega) = `value`."""
        return replace(self, nd=self.nd.replace(**{name: value}))

    def with_overrides(self, overrides: Union[Dict[str, Any], Sequence[Tuple[str, Any]]]) -> "Case":
        """The case with these FMU start values added to (and replacing) its overrides."""
        items = overrides.items() if isinstance(overrides, dict) else overrides
        merged = dict(self.overrides)
        merged.update(items)
        return replace(self, overrides=tuple(merged.items()))

    def start_values(self) -> Dict[str, Any]:
        """FMU start values: the target's mapping (GearStage: `nondim.to_fmu`), then `overrides`."""
        p = self.target.start_values(self)
        p.update(self.overrides)
        return p

    def period(self) -> float:
        """Excitation (mesh) period [s]."""
        return self.target.period(self)

    @property
    def b(self) -> float:
        """Half gap of the observed mesh [m] (u = x/b)."""
        return self.target.b(self)

    @property
    def omega0(self) -> float:
        """Natural frequency of the dimensionless form [rad/s] (tau = omega0 t)."""
        return self.target.omega0(self)

    def slave(self, fmu: Optional[PathLike] = None) -> Slave:
        """This process's cached instance of the target's FMU (`fmu`: a path, default found by name)."""
        return cached_slave(fmu, self.target.fmu_name)


@dataclass(frozen=True)
class Settings:
    """How each point is run: `transient` periods, then `samples` periods sampled `per_period`
    times; `outputs` further Real outputs to take statistics of; `lyapunov` renormalisations
    of the exponent estimate after the samples (0: none), one per `lyapunov_every` periods."""

    transient: int = 300
    samples: int = 64
    per_period: int = 16
    outputs: tuple = ()
    lyapunov: int = 0
    lyapunov_every: int = 1
    #: Non-empty: a continuation prints a line per point to stderr with this prefix (the
    #: executor reports whole jobs only, and a continuation is one job).
    report: str = ""


@dataclass
class Point:
    """One sweep point: the parameter's `value`, the Poincaré section `u`, `udot`, `stats`
    (name -> max/min/rms), the sampled mesh-region fractions, the contact onsets and the
    largest Lyapunov exponent (NaN if not computed)."""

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

    def row(self) -> dict:
        """The point as a plain dict (arrays as lists)."""
        d = asdict(self)
        d["u"], d["udot"] = self.u.tolist(), self.udot.tolist()
        return d


def _advance(slave: Slave, t0: float, T: float, n: int) -> None:
    for k in range(1, n + 1):
        slave.step_to(t0 + k * T)


def sample(slave: Slave, case: Case, settings: Settings) -> Tuple[Point, Tuple[np.ndarray, np.ndarray]]:
    """Runs the transient and the sampled periods from the slave's current time (a section
    point); returns a Point (param/value left for the caller) and all samples (u, u')."""
    tg = case.target
    T = case.period()
    b, omega0 = case.b, case.omega0
    names = [tg.x, tg.xdot] + list(settings.outputs)
    vr = slave.vr(names)
    vr_int = slave.vr([tg.contact, tg.impacts])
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
    u = vals[:, 0] / b
    udot = vals[:, 1] / (b * omega0)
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


def run_point(case: Case, settings: Settings, param: str, value: float,
              fmu: Optional[PathLike] = None) -> Point:
    """One independent point: reset, start from the case's initial condition."""
    slave = case.slave(fmu)
    c = case.with_param(param, value)
    slave.start(c.start_values())
    p, _ = sample(slave, c, settings)
    p.param, p.value = param, float(value)
    _lyapunov(slave, c, settings, p)
    return p


def _lyapunov(slave: Slave, case: Case, settings: Settings, p: Point) -> None:
    if settings.lyapunov > 0:
        from .lyapunov import from_section

        p.lyapunov = from_section(slave, case, settings.lyapunov, settings.lyapunov_every)


def run_continuation(case: Case, settings: Settings, values: Values,
                     fmu: Optional[PathLike] = None) -> List[Point]:
    """Continuation in omega over `values` in the given order: one run, the target's frequency
    parameters (`w_ref`) tuned at a Poincaré section between points (the state carries over)."""
    slave = case.slave(fmu)
    out = []
    for i, w in enumerate(values):
        c = case.with_param("omega", w)
        if i == 0:
            slave.start(c.start_values())
        else:
            for name, v in c.target.tune(c):
                slave.set(name, v)
        p, _ = sample(slave, c, settings)
        p.param, p.value = "omega", float(w)
        _lyapunov(slave, c, settings, p)
        out.append(p)
        if settings.report:
            import sys

            print(f"{settings.report} {i + 1}/{len(values)} omega={w:.4f} max u={p.stats['u']['max']:.4f} "
                  f"min u={p.stats['u']['min']:.4f}", file=sys.stderr, flush=True)
    return out


def run_chunk(job: tuple) -> List[Point]:
    """Executor task `(kind, case, settings, param, values, fmu)`: a list of independent
    points (kind 'independent') or one continuation; `fmu` a path or an `FmuBlob`."""
    kind, case, settings, param, values, fmu = job
    fmu = fmu.path() if hasattr(fmu, "path") else fmu
    if kind == "independent":
        return [run_point(case, settings, param, v, fmu) for v in values]
    return run_continuation(case, settings, values, fmu)


def poincare(case: Case, n: int = 2000, transient: int = 300,
             fmu: Optional[PathLike] = None) -> Tuple[np.ndarray, np.ndarray]:
    """The Poincaré section of one run: `n` points (u, u') once per excitation period."""
    slave = case.slave(fmu)
    slave.start(case.start_values())
    p, _ = sample(slave, case, Settings(transient=transient, samples=n, per_period=1))
    return p.u, p.udot


def grid(spec: Union[str, Sequence[float], np.ndarray]) -> np.ndarray:
    """'a:b:n' -> numpy linspace(a, b, n); a sequence passes through as a float array."""
    if isinstance(spec, str):
        a, b, n = spec.split(":")
        return np.linspace(float(a), float(b), int(n))
    return np.asarray(spec, dtype=float)


def sweep(case: Case, param: str, values: Values, settings: Settings = Settings(),
          mode: str = "independent", executor: Any = None, fmu: Optional[PathLike] = None,
          chunk: int = 8, progress: Optional[Callable[[str], None]] = None) -> List[Point]:
    """Runs `param` over `values`. mode: 'independent', 'up' or 'down' (continuation in
    omega, sorted ascending or descending). `executor`: None (serial, this process) or an
    `executor.DaskExecutor`; `fmu`: the target's FMU (default `fmu.find_fmu(None,
    case.target.fmu_name)`, GearStage.fmu for a GearStage case). Returns the
    Points in grid order (continuation: sweep order)."""
    from .executor import SerialExecutor
    from .fmu import find_fmu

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
    results = ex.map(run_chunk, jobs, find_fmu(fmu, case.target.fmu_name), progress=progress, sizes=[len(j[4]) for j in jobs])
    return [p for r in results for p in r]


def sweep_up_down(case: Case, values: Values, settings: Settings = Settings(), executor: Any = None,
                  fmu: Optional[PathLike] = None,
                  progress: Optional[Callable[[str], None]] = None) -> Tuple[List[Point], List[Point]]:
    """(up, down): the two continuations in omega of `sweep(..., mode='up')` and
    `mode='down'`, submitted together (on a Dask executor they run side by side)."""
    from .executor import SerialExecutor
    from .fmu import find_fmu

    values = [float(v) for v in values]
    jobs = [("continuation", case, replace(settings, report=settings.report and f"{settings.report} {m}"),
             "omega", sorted(values, reverse=(m == "down")), None) for m in ("up", "down")]
    ex = executor or SerialExecutor()
    up, down = ex.map(run_chunk, jobs, find_fmu(fmu, case.target.fmu_name), progress=progress,
                      sizes=[len(values)] * 2)
    return up, down
