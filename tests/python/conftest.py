"""Shared helpers for the fmpy harness. The FMUs are built by scripts/build-fmus first."""
import math
import os
import pathlib

import fmpy
import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
GEARSTAGE = str(ROOT / "dist" / "GearStage.fmu")

# Seed 003 gear (the FMU defaults): base radii m*z*cos(20 deg)/2.
RB_A = 0.035 * math.cos(math.radians(20))
RB_B = 0.2125 * math.cos(math.radians(20))
J_A, J_B = 0.0011, 1.12
K_MEAN = 5.03e8
W_RATED = 1450 * 2 * math.pi / 60
TAU_RATED = 12e3 / W_RATED  # 12 kW at 1450 rpm on the pinion
M_RED = 1.0 / (RB_A**2 / J_A + RB_B**2 / J_B)


@pytest.fixture(scope="session")
def gearstage():
    if not os.path.exists(GEARSTAGE):
        pytest.fail("dist/GearStage.fmu missing: run scripts/build-fmus")
    return GEARSTAGE


def simulate(fmu, stop_time, step, start_values, outputs, **kw):
    """fmpy simulate_fmu with a fixed communication step; returns the structured array."""
    return fmpy.simulate_fmu(
        fmu,
        stop_time=stop_time,
        output_interval=step,
        step_size=step,
        start_values=start_values,
        output=outputs,
        **kw,
    )


def rel_max_err(a, b):
    """max |a - b| / max |b|."""
    a, b = np.asarray(a), np.asarray(b)
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def read_scenario(name):
    """Scenario file tests/scenarios/<name>.txt -> (stop_time, step, start_values)."""
    vals = {}
    for line in (ROOT / "tests" / "scenarios" / f"{name}.txt").read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            k, v = (p.strip() for p in line.split("=", 1))
            vals[k] = float(v)
    stop, step = vals.pop("stop_time"), vals.pop("step")
    bools = {"startInEquilibrium", "mesh.noPulling"}
    ints = {"excitation", "mesh.stiffnessModel", "z_a", "z_b", "shaftModel", "waveCells", "law", "polePairs"}
    sv = {k: (bool(v) if k in bools else int(v) if k in ints else v) for k, v in vals.items()}
    return stop, step, sv
