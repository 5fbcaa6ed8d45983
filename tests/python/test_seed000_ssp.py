"""The seed 000 start-up assembled from FMUs in an SSP (examples/seed000/startup.py), run by
libcosim from the SSP file for 20 ms: the SSV parameter sets reach every FMU (checked inside
run()), the chain runs, and its natural frequencies are those of an independent eigen-solution."""
import math
import sys

import numpy as np
from conftest import ROOT

sys.path.insert(0, str(ROOT / "examples" / "seed000"))
import startup  # noqa: E402


def test_ssp_start_up_runs_with_the_ssv_parameters():
    data = startup.run(0.02, 1e-5, 1e-3)
    assert data.shape == (20, 1 + len(startup.SIGNALS))
    assert np.all(np.isfinite(data))
    col = {name: data[:, i + 1] for i, (name, _, _) in enumerate(startup.SIGNALS)}
    # Switching on: the air-gap torque pulsates at 60 Hz with peaks above 2 T_b, the rotor starts.
    assert np.max(np.abs(col["motor.tau_el"])) > 2 * 1.98e3
    assert 0 < col["motor.w"][-1] < 10
    # Stage 1 follows the motor through shaft 1 (no divergence of the explicit coupling).
    assert abs(col["stage1.w_a"][-1] - col["motor.w"][-1]) < 0.5


def test_natural_frequency_routine_against_the_transcendental_equation(monkeypatch):
    # Without stages the chain is motor - shaft - load: the lumped routine (64 segments) must
    # give the lowest root of the free-free frequency equation of a shaft between two
    # inertias (as in the Rust wave-shaft test) to 0.1 %.
    monkeypatch.setattr(startup, "STAGES", [])
    monkeypatch.setattr(startup, "SHAFTS", [(1.0, 0.1)])
    monkeypatch.setattr(startup, "LOAD_J", 5.0)
    f = startup.natural_frequencies(segments=64)[0]
    ip = math.pi * 0.1**4 / 32
    k, js = 8.1e10 * ip / 1.0, 7850 * ip * 1.0
    mu1, mu2 = 11.06 / js, 5.0 / js
    # Lowest root of the free-free frequency equation (as in the Rust wave-shaft test).
    g = lambda lam: (mu1 + mu2) * lam * math.cos(lam) + (1 - mu1 * mu2 * lam * lam) * math.sin(lam)
    lo, hi = 1e-4, 0.5
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if g(lo) * g(mid) > 0 else (lo, mid)
    a = math.sqrt(8.1e10 / 7850)
    exact = lo * a / 1.0 / (2 * math.pi)
    assert abs(f - exact) / exact < 1e-3, (f, exact)
