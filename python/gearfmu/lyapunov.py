"""Largest Lyapunov exponent of the dimensionless gear-pair equation (`nondim`) on the FMU,
by two nearby trajectories (Benettin's method) with renormalisation once per `every`
excitation periods.

Method. The time-driven excitation depends on the mesh phase only, and at a Poincaré section
the phase is a multiple of 2 pi, so the state in the (u, u') plane at a section is the whole
state of the x-dynamics. At each section: the reference state is saved (fmi2GetFMUstate);
the instance is reset and started at the section's state displaced by `d0` along the current
unit direction v (through `delta_start`/`ddelta_start`, local time 0 = phase 0); after
`every` periods its (u, u') is read; the reference is restored (fmi2SetFMUstate) and advanced
by the same periods. With `d` the distance of the two in the (u, u') plane, `ln(d/d0)` is
summed, v = difference/d, and `lambda = sum / (n * every * T_tau)`, per unit of the
dimensionless time tau = omega_0 t (multiply by omega_0 for 1/s).

Contact changes (non-smooth events) are located by the FMU's solver in both trajectories, so
the separation grows across them as the saltation matrices make it, provided the trajectories
stay on the same side of an event between renormalisations, i.e. `d0` small (default 1e-7 of
the half gap; the solver error, ~1e-10 per period at rtol = 1e-10, is 1e-3 of it).
Accuracy: the linear case has lambda = -h exactly; the estimate over 300 renormalisations is
within 1e-3 of it (tests/python/test_analysis.py); the statistical error of a chaotic
estimate falls as 1/sqrt(n).
"""
from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING, Optional

import numpy as np

from . import nondim
from .fmu import PathLike, Slave, cached_slave

if TYPE_CHECKING:
    from .sweep import Case


def _check(case: "Case") -> None:
    if not case.target.lyapunov:
        raise ValueError(f"no Lyapunov exponent on {case.target.model}: the section state (u, u') is not the "
                         "whole state of the model, so the restart through delta_start does not apply")


def largest(case: "Case", transient: int = 300, n: int = 300, every: int = 1, d0: float = 1e-7,
            fmu: Optional[PathLike] = None) -> float:
    """Largest Lyapunov exponent (per unit tau) of `case` after `transient` periods, from
    `n` renormalisations `every` periods apart, initial separation `d0` (per half gap)."""
    _check(case)
    slave = cached_slave(fmu)
    T = nondim.period(case.nd, case.gear)
    slave.start(case.start_values())
    for k in range(1, transient + 1):
        slave.step_to(k * T)
    return from_section(slave, case, n, every, d0)


def from_section(slave: Slave, case: "Case", n: int = 300, every: int = 1, d0: float = 1e-7) -> float:
    """Largest exponent from the slave's current state, which must be at a Poincaré section
    of `case`; the slave is left on the reference trajectory, `n*every` periods later."""
    _check(case)
    gear = case.gear
    T = nondim.period(case.nd, gear)
    T_tau = 2.0 * math.pi / case.nd.omega
    vr = slave.vr(["mesh.x", "mesh.xdot"])
    sx, sv = 1.0 / gear.b, 1.0 / (gear.b * gear.omega0)

    def read() -> np.ndarray:
        x, xd = slave.get(vr)
        return np.array([x * sx, xd * sv])

    v = np.array([1.0, 1.0]) / math.sqrt(2.0)
    total = 0.0
    for _ in range(n):
        t_ref = slave.t
        u = read()
        saved = slave.save()
        p = u + d0 * v
        slave.start(replace(case, u0=p[0], udot0=p[1]).start_values())
        for k in range(1, every + 1):
            slave.step_to(k * T)
        up = read()
        slave.restore(saved)
        slave.free_state(saved)
        for k in range(1, every + 1):
            slave.step_to(t_ref + k * T)
        diff = up - read()
        d = math.hypot(diff[0], diff[1])
        total += math.log(d / d0)
        v = diff / d
    return total / (n * every * T_tau)
