"""The FMI 3.0 FMUs (dist/fmi3) against the FMI 2.0 ones (dist) in fmpy, and the Rust `fmi`
crate's FMI 3.0 import against fmpy's.

1. The FMI 2.0 names of every model map to FMI 3.0 variables or array elements of the same
   kind, causality and start value (fmi3_runs.Fmi3Names.check), which the runs below rely on.
2. Co-Simulation: every scenario of masters.SCENARIOS, run by fmpy's FMU3Slave with the call
   sequence of masters.run_fmpy_slave (fmi3_runs.run_fmpy3_slave), gives the FMI 2.0 run's
   outputs bit for bit at every communication point: both interfaces drive the same instance
   core with the same values in the same order, and the FMU's integrator takes the same steps.
3. Model Exchange: every scenario of masters.ME_SCENARIOS, fmpy.simulate_fmu in ME with CVODE
   at rtol 1e-10 on the FMI 3.0 FMU, equals the same on the FMI 2.0 FMU bit for bit: fmpy's
   ME loop makes the same CVODE calls for both versions (fmpy 0.3.32: setting the states,
   derivatives, event indicators, root finding, event iteration and step completion in the
   same order) and the FMU returns the same derivatives, event indicators, event flags and
   next event times through both interfaces, so CVODE takes the same steps.
4. fmpy validate finds no problem in any dist/fmi3 FMU.
5. examples/fmi3_crate_run.rs (the `fmi` 0.8 crate's FMI 3.0 import, a fixed-step CS loop)
   gives the outputs of fmi3_runs.run_fmpy3_slave bit for bit on every scenario (its CSV
   holds each value's shortest round-trip decimal form).

A second FMI 3.0 Rust master (the `fmi-sim` crate, 0.7.0) is not run: it imports through the
same fmi-schema 0.8, which refuses a Float64 variable with a `unit` attribute, and its build
(arrow and about 240 crates) is not in the offline set."""
import os
import subprocess
import tempfile

import numpy as np
import pytest
from conftest import ROOT
from fmi3_runs import DIST3, fmu2_path, fmu3_path, names_for, run_fmpy3_me, run_fmpy3_slave
from fmpy.validation import validate_fmu
from masters import ME_SCENARIOS, SCENARIOS, outputs_for, run_fmpy_me, run_fmpy_slave

MODELS = list(SCENARIOS)
CS_CASES = [(m, s) for m, scs in SCENARIOS.items() for s in scs]
ME_CASES = [(m, s) for m, scs in ME_SCENARIOS.items() for s in scs]
ME_RTOL = 1e-10  # the matrix's ME tolerance (test_matrix.ME_RTOL)


@pytest.fixture(scope="module", autouse=True)
def fmi3_fmus():
    missing = [m for m in MODELS if not fmu3_path(m).exists()]
    if missing:
        pytest.fail(f"{DIST3}: no FMI 3.0 FMU of {missing}: run scripts/build-fmus")


def _ids(case):
    return f"{case[0]}-{case[1]}"


@pytest.mark.parametrize("model", MODELS)
def test_fmi2_names_map_to_fmi3_elements(model):
    """Every FMI 2.0 variable is an FMI 3.0 variable or array element of the same kind,
    causality and start value; an array's FMI 3.0 value reference is its first element's FMI
    2.0 one. GearStage, Drivetrain and PlanetaryStage have arrays (the Fourier stiffness and TE
    harmonics; the stage rows; the per-planet mesh outputs), the others none."""
    n = names_for(model).check()
    assert (n > 0) == (model in ("GearStage", "Drivetrain", "PlanetaryStage")), f"{model}: {n} FMI 2.0 variables in arrays"


@pytest.mark.parametrize("case", CS_CASES, ids=_ids)
def test_cs_fmi3_equals_fmi2_bit_for_bit(case):
    """fmpy FMU3Slave against fmpy FMU2Slave, the same call sequence: equal outputs at every
    communication point (np.array_equal: no bound)."""
    model, scenario = case
    names = outputs_for(model, scenario)
    got = run_fmpy3_slave(model, scenario, names)
    ref = run_fmpy_slave(fmu2_path(model), scenario, names)
    assert got.shape == ref.shape and len(ref) > 0
    assert np.all(np.isfinite(got))
    diff = np.nonzero(got != ref)
    assert np.array_equal(got, ref), (
        f"{len(diff[0])} values differ; first at row {diff[0][:1]} output {[names[j] for j in diff[1][:1]]}: "
        f"{got[diff][:1]} vs {ref[diff][:1]}")


@pytest.mark.parametrize("case", ME_CASES, ids=_ids)
def test_me_fmi3_equals_fmi2_bit_for_bit(case):
    """fmpy.simulate_fmu in Model Exchange (CVODE, rtol 1e-10) on the FMI 3.0 FMU against the
    same on the FMI 2.0 FMU: equal outputs at every communication point, bit for bit (CVODE
    takes the same steps: see the module docstring, point 3)."""
    model, scenario = case
    names = outputs_for(model, scenario)
    got = run_fmpy3_me(model, scenario, names, ME_RTOL)
    ref = run_fmpy_me(fmu2_path(model), scenario, names, ME_RTOL)
    assert got.shape == ref.shape and len(ref) > 0
    assert np.all(np.isfinite(got))
    assert np.array_equal(got, ref), f"max |ME3 - ME2| = {np.max(np.abs(got - ref))}"


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validate_is_clean(model):
    assert validate_fmu(str(fmu3_path(model))) == []


def run_fmi3_crate(model, scenario, names):
    """examples/fmi3_crate_run on dist/fmi3/<model>.fmu; the outputs after each step.
    GEARFMU_FMI3_CRATE_RUN: a built binary to run instead of cargo."""
    exe = os.environ.get("GEARFMU_FMI3_CRATE_RUN")
    cmd = [exe] if exe else ["cargo", "run", "--quiet", "--release", "--example", "fmi3_crate_run", "--"]
    with tempfile.NamedTemporaryFile(suffix=".csv") as out:
        subprocess.run([*cmd, str(fmu3_path(model)), str(ROOT / "tests" / "scenarios" / f"{scenario}.txt"), out.name, *names],
                       cwd=ROOT, check=True, env=dict(os.environ))
        data = np.loadtxt(out.name, delimiter=",", ndmin=2)
    return data


@pytest.mark.parametrize("case", CS_CASES, ids=_ids)
def test_fmi_crate_fmi3_equals_fmpy_fmi3(case):
    """The `fmi` crate's FMI 3.0 Co-Simulation master against fmpy's FMU3Slave loop: the same
    outputs bit for bit at every communication point, on the time grid i*step."""
    model, scenario = case
    names = outputs_for(model, scenario)
    data = run_fmi3_crate(model, scenario, names)
    ref = run_fmpy3_slave(model, scenario, names)
    assert data.shape == (len(ref) + 1, len(names) + 1)
    step = data[1, 0] - data[0, 0]
    assert np.allclose(data[:, 0], np.arange(len(data)) * step, rtol=0, atol=1e-12)
    assert np.array_equal(data[1:, 1:], ref), f"max |crate - fmpy| = {np.max(np.abs(data[1:, 1:] - ref))}"
