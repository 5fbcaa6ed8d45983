"""Cross-master matrix (issue 3): every FMU of dist/ through every master on the same
scenario, compared with fmpy.simulate_fmu; fmutool -check on every FMU. Writes
out/compatibility.md (master x FMU: runs / agrees / notes) and out/call-sequences/*.txt.

Model Exchange: every ME-capable scenario (masters.ME_SCENARIOS) in every master of the
matrix that imports ME (masters.ME_MASTERS: fmpy with CVODE, the Rust fmi crate with a DOPRI5
loop), compared with the same CS reference run (test_model_exchange_agrees_with_the_cs_reference,
whose docstring gives the tolerance)."""
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT, write_report
from conftest import model_description, read_scenario
from masters import (MASTERS, ME_MASTERS, ME_SCENARIOS, OUTPUTS, SCENARIOS, call_features, call_log, compress_calls,
                     me_refused, outputs_for, reference_run, run_fmpy_simulate)

DIST = sorted((ROOT / "dist").glob("*.fmu"))
TOL = 1e-9
RESULTS = {}


@pytest.fixture(scope="module", autouse=True)
def write_table():
    yield
    # write_report: under pytest-xdist each worker's rows are merged into one page.
    intro = [
        "Written by `tests/python/test_matrix.py` (part of `scripts/test`). Each FMU of `dist/` runs its",
        "scenarios in each master (GearStage: `tests/scenarios/seed003_rated.txt`, the seed 003 gear at",
        "rated load with TE and backlash, 0.1 s at a communication step of 1e-4 s; `rect_rattle.txt`,",
        "rectangular stiffness at 5 % load with rattle and Integer/Boolean parameters; `random_backlash.txt`,",
        "rattle on flexible bearings with a seeded random backlash, wear, backlash harmonics and polynomial damping;",
        "`friction_sliding.txt`, sliding friction (Benedict-Kelley) at rated load, and `friction_rattle.txt`, the",
        "constant-efficiency mesh with drag in the light rattle (both compare loss.power, loss.energy, mesh.friction too); Shaft:",
        "`shaft_wave.txt`, `shaft_massless.txt`; InductionMotor: `motor_start.txt`; Load: `load_ramp.txt`,",
        "`load_fan.txt`); TLM ports (coupling = 2): `gear_tlm.txt` (both GearStage flanges), `shaft_tlm_wave.txt`,",
        "`shaft_tlm_massless.txt` (the Shaft giving waves, slopes and impedances), `motor_tlm.txt`, `load_tlm.txt`,",
        "`drivetrain_tlm.txt` (TLM flanges with constant c, c_rate, Zc inputs); `drivetrain_planetary_losses.txt`, the",
        "start-up with stage 1 planetary and mesh losses on every mesh (compares the loss outputs too); the outputs of `OUTPUTS` in",
        "`tests/python/masters.py` (GearStage:",
        f"{', '.join(OUTPUTS['GearStage'])}; the TLM scenarios add `TLM_OUTPUTS`: c, c_rate, Zc, tau_line) at every",
        "communication point are compared with `fmpy.simulate_fmu`",
        f"(max |difference| / max |value|, limit {TOL:g}). Call sequences: `out/call-sequences/`.",
        "Model Exchange rows (`(ME)`): the ME-capable scenarios in the masters that import Model Exchange,",
        "against the same CS reference within the sum of both runs' estimated errors (see",
        "`test_model_exchange_agrees_with_the_cs_reference`); agrees = within that bound at every point.",
    ]
    rows = []
    for (master, fmu), res in sorted(RESULTS.items()):
        runs, err, note = res[:3]
        agrees = "yes" if runs and (res[3] if len(res) > 3 else err <= TOL) else "no"
        rows.append((master, fmu, "yes" if runs else "no", agrees, f"{err:.1e}", note))
    write_report("compatibility.md", "Cross-master compatibility matrix", intro,
                 ["master", "FMU", "runs", "agrees", "max rel. difference", "notes"], rows)


@pytest.mark.parametrize("fmu", DIST, ids=lambda p: p.stem)
def test_every_fmu_has_a_scenario(fmu):
    assert fmu.stem in SCENARIOS, f"add a matrix scenario for {fmu.stem} in tests/python/masters.py"


CASES = [(fmu, sc) for fmu in DIST for sc in SCENARIOS.get(fmu.stem, [])]


@pytest.mark.parametrize("fmu,scenario", CASES, ids=[f"{f.stem}-{s}" for f, s in CASES])
@pytest.mark.parametrize("master", list(MASTERS))
def test_master_agrees_with_fmpy(master, fmu, scenario):
    run, note = MASTERS[master]
    outputs = outputs_for(fmu.stem, scenario)
    ref = reference_run(str(fmu), scenario, outputs)  # computed once per worker for the five masters
    RESULTS[(master, f"{fmu.stem} / {scenario}")] = (False, float("nan"), note)
    with call_log() as calls:
        got = run(str(fmu), scenario, outputs)
    assert got.shape == ref.shape, f"{got.shape} vs {ref.shape}"
    # Relative to each output's largest value (absolute for an output that stays 0, e.g. the
    # work on a TLM shaft whose end angles are held).
    scale = [float(np.max(np.abs(ref[:, j]))) or 1.0 for j in range(len(outputs))]
    err = max(float(np.max(np.abs(got[:, j] - ref[:, j]))) / scale[j] for j in range(len(outputs)))
    seq = compress_calls(calls)
    folder = ROOT / "out" / "call-sequences"
    folder.mkdir(parents=True, exist_ok=True)
    (folder / f"{master.replace(' ', '_').replace('(', '').replace(')', '')}-{fmu.stem}-{scenario}.txt").write_text("\n".join(seq) + "\n")
    feats = call_features(calls)
    if master != "fmpy simulate_fmu" and err > 0:
        feats.append("ulp-level difference: masters round the communication times differently (t_c + h vs (i+1)*h)")
    RESULTS[(master, f"{fmu.stem} / {scenario}")] = (True, err, note + "; " + ", ".join(feats))
    assert any("fmi2DoStep" in c for c in seq), "the master really stepped our FMU"
    assert not any(c[2] != "0" for c in calls if len(c) > 2), "every call returned fmi2OK"
    assert err <= TOL


@pytest.mark.parametrize("fmu", DIST, ids=lambda p: p.stem)
def test_fmutool_check(fmu):
    exe = str(pathlib.Path(sys.executable).with_name("fmutool"))
    out = subprocess.run([exe, "-input", str(fmu), "-check"], capture_output=True, text=True, check=True)
    text = out.stdout + out.stderr
    assert "seems to be compliant with FMI-2.0" in text, text
    assert "No semantic error" in text, text
    RESULTS[("fmutool -check", fmu.stem)] = (True, 0.0, "XSD conformity and semantic checks: no error")


def test_tlm_mid_torque_at_a_cell_boundary_is_master_independent(tmp_path):
    """shaft_tlm_massless with tlmDelay = 4e-4 s = 4 h: tau_mid is sampled at t - T/2, exactly
    at a wave-cell boundary, where fmpy (t + h) and libcosim (integer nanoseconds) round the
    communication time differently; it must not pick one side or the other of a wave jump."""
    from masters import run_libcosim

    scen = (ROOT / "tests" / "scenarios" / "shaft_tlm_massless.txt").read_text().replace("tlmDelay = 3.5e-4", "tlmDelay = 4e-4")
    path = tmp_path / "shaft_tlm_massless_boundary.txt"
    path.write_text(scen)
    fmu = str(ROOT / "dist" / "Shaft.fmu")
    names = ["tau_mid", "flange_a.c", "flange_b.c"]
    ref, got = run_fmpy_simulate(fmu, path, names), run_libcosim(fmu, path, names)
    diff = np.max(np.abs(got - ref), axis=0) / np.max(np.abs(ref), axis=0)
    assert diff[1] < 1e-12 and diff[2] < 1e-12, diff  # the waves agree
    assert diff[0] <= TOL, f"tau_mid differs by {diff[0]:.2f} of its range"


# ----------------------------------------------------------------------------------------------
# Model Exchange

ME_RTOL, ME_TIGHT_RTOL, CS_TIGHT_RTOL = 1e-10, 1e-12, 1e-11
ME_FACTOR, ME_FLOOR = 10.0, 100 * ME_RTOL
ME_CASES = [(fmu, sc) for fmu in DIST for sc in ME_SCENARIOS.get(fmu.stem, [])]
_CS_TIGHT = {}


def test_every_me_capable_scenario_runs_in_model_exchange():
    """Each scenario of the CS matrix runs in ME too unless the FMU refuses it in Model Exchange
    (wave shafts and TLM couplings, set by the scenario or by default: the Drivetrain start-up's
    wave shafts, whose ME variant is drivetrain_massless); every ME scenario is accepted."""
    for fmu in DIST:
        if model_description(str(fmu)).modelExchange is None:
            continue
        assert ME_SCENARIOS.get(fmu.stem), f"add a Model Exchange scenario for {fmu.stem}"
        for sc in SCENARIOS.get(fmu.stem, []):
            assert sc in ME_SCENARIOS[fmu.stem] or me_refused(str(fmu), sc), (fmu.stem, sc)
        for sc in ME_SCENARIOS[fmu.stem]:
            assert not me_refused(str(fmu), sc), (fmu.stem, sc)


def cs_tight(fmu, scenario, names):
    """The CS reference's scenario at rtol = 1e-11 (the FMU's own solver tolerance, 1e-8 by
    default); for an FMU without `rtol` (the massless Shaft, a closed form per step) the
    reference itself."""
    stop, step, sv = read_scenario(scenario)
    if "rtol" not in {v.name for v in model_description(fmu).modelVariables}:
        return reference_run(fmu, scenario, names)
    key = (fmu, scenario, tuple(names))
    if key not in _CS_TIGHT:
        import fmpy
        from conftest import extracted
        r = fmpy.simulate_fmu(extracted(fmu), stop_time=stop, output_interval=step, step_size=step,
                              start_values=dict(sv, rtol=CS_TIGHT_RTOL), output=names,
                              model_description=model_description(fmu))
        _CS_TIGHT[key] = np.column_stack([r[n] for n in names])[1:]
    return _CS_TIGHT[key]


@pytest.mark.parametrize("fmu,scenario", ME_CASES, ids=[f"{f.stem}-{s}" for f, s in ME_CASES])
@pytest.mark.parametrize("master", list(ME_MASTERS))
def test_model_exchange_agrees_with_the_cs_reference(master, fmu, scenario):
    """The ME run against the CS reference of the matrix (fmpy.simulate_fmu in CS, the FMU's
    own solver at its default rtol), at every communication point, relative to each output's
    largest value. The master runs at rtol 1e-10 and at 1e-12; both approximate one solution
    with the CS reference, so the difference of the converged run (1e-12) is bounded by the sum
    of their errors:
    - the CS reference's error, estimated from the same run at rtol 1e-11 (whose own error is
      about 1/1000 of it): e_cs = |CS - CS(1e-11)|, as its running maximum over time (a
      difference that happens to cross 0 is no smaller error), with a factor 10 for an
      estimate that understates;
    - the ME run's error: the same dynamics amplify its local errors by as much as the CS
      run's (inside the factor 10), plus its own accumulated error where nothing amplifies:
      1e-8, 10^4 times the tolerance of the converged run. A solver's global error on lightly
      damped oscillations can be hundreds of times its tolerance: CVODE (BDF) at 1e-10 on the
      PlanetaryStage's mesh modes excited by the TE, ~20 steps per period, measured 3.4e-8
      (planetary_loaded, ring.tau_support; 7e-10 at 1e-12), so the bound is put on the
      converged run and the 1e-10 run's difference is reported.
    So: |ME(1e-12) - CS| <= 10 e_cs + 1e-8. The bound deliberately does not use the ME run's
    own estimate e_me = |ME(1e-10) - ME(1e-12)| (reported): an FMU defect that makes the ME
    result depend on where the solver stops inflates e_me and would loosen the bound (the stale
    stiffness segment of rect_rattle before the fix: 41 % at t = 3.1 ms, with e_me as large,
    where 10 e_cs + 1e-8 is 8e-7); such a defect does not go away at a tighter tolerance. In
    the rattling scenarios (rect_rattle, bearings_rattle, random_backlash, planetary_rattle)
    the impacts amplify every error and the CS reference itself is accurate only at first: the
    bound stays below 1e-6 for the first 0.2 ms (random_backlash), 1.5 ms (bearings_rattle)
    and 5.5 ms (rect_rattle), and e_cs grows to O(1) by the end; the bound follows it, tight
    while the reference is."""
    run, note = ME_MASTERS[master]
    fmu = str(fmu)
    outputs = outputs_for(pathlib.Path(fmu).stem, scenario)
    ref = reference_run(fmu, scenario, outputs)
    ref_tight = cs_tight(fmu, scenario, outputs)
    label = (master, f"{pathlib.Path(fmu).stem} / {scenario} (ME)")
    RESULTS[label] = (False, float("nan"), note)
    with call_log() as calls:
        got = run(fmu, scenario, outputs, ME_RTOL)
    tight = run(fmu, scenario, outputs, ME_TIGHT_RTOL)
    assert got.shape == ref.shape == tight.shape, (got.shape, ref.shape, tight.shape)
    names = [c[1] for c in calls if len(c) > 1]
    assert "fmi2GetDerivatives" in names and "fmi2DoStep" not in names, "the master ran our FMU in Model Exchange"
    assert not any(c[2] != "0" for c in calls if len(c) > 2), "every call returned fmi2OK"
    scale = np.max(np.abs(ref), axis=0)
    scale[scale == 0] = 1.0
    err = np.abs(got - ref) / scale
    e_cs = np.maximum.accumulate(np.abs(ref - ref_tight) / scale, axis=0)
    e_me = np.maximum.accumulate(np.abs(got - tight) / scale, axis=0)
    bound = ME_FACTOR * e_cs + ME_FLOOR
    err_tight = np.abs(tight - ref) / scale
    # Where the bound is tight (1e-6 or below at every output): the share of the run.
    strict = np.all(bound <= 1e-6, axis=1)
    window = len(strict) if strict.all() else int(np.argmin(strict))
    in_window = float(err_tight[:window].max()) if window else float("nan")
    RESULTS[label] = (True, float(err_tight.max()), f"{note}; rtol 1e-12; bound 10 e_cs + 1e-8 <= 1e-6 over "
                      f"{window / len(strict):.0%} of the run, max difference there {in_window:.1e}; max difference / "
                      f"bound {float((err_tight / bound).max()):.2f}; at rtol 1e-10 max difference {float(err.max()):.1e}, "
                      f"ME's own estimate e_me up to {float(e_me.max()):.1e}",
                      bool(np.all(err_tight <= bound)))
    i, j = np.unravel_index(np.argmax(err_tight / bound), err.shape)
    assert np.all(err_tight <= bound), (
        f"{outputs[j]} at row {i} (t = {(i + 1) * read_scenario(scenario)[1]:g}): difference {err_tight[i, j]:.2e} of its "
        f"range, bound {bound[i, j]:.2e} (e_cs {e_cs[i, j]:.1e}, e_me {e_me[i, j]:.1e})")
