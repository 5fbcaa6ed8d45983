"""Amplitude spectrum of u in the dimensionless form (`nondim`), frequencies per omega_0 (so
the natural frequency is 1 and the mesh harmonics are k*omega)."""
from __future__ import annotations

from typing import Optional, Tuple

import numpy as np

from .fmu import PathLike
from .sweep import Case, Settings, sample


def amplitude(case: Case, periods: int = 256, per_period: int = 32, transient: int = 300,
              fmu: Optional[PathLike] = None) -> Tuple[np.ndarray, np.ndarray]:
    """(frequencies per omega_0, single-sided amplitudes of u - mean): `periods` whole
    excitation periods sampled `per_period` times (no window: the record is periodic for a
    periodic response, so mesh harmonics fall on bins)."""
    slave = case.slave(fmu)
    slave.start(case.start_values())
    _, (u, _) = sample(slave, case, Settings(transient=transient, samples=periods, per_period=per_period))
    n = len(u)
    a = np.abs(np.fft.rfft(u - u.mean())) * 2.0 / n
    T_tau = 2.0 * np.pi / case.nd.omega
    f = np.fft.rfftfreq(n, d=T_tau / per_period) * 2.0 * np.pi
    return f, a
