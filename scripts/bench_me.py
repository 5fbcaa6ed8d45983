"""Model Exchange benchmark (not a test), part of scripts/bench: the same scenario through
fmpy's Model Exchange import (SUNDIALS CVODE, BDF with Newton, fmpy's own solver loop, the
FMU's directional derivatives unused by fmpy) and through our Co-Simulation FMU (its built-in
DOPRI5, one fmi2DoStep per output interval), in one run, on the same machine.

Work-precision: for each scenario and tolerance, the wall time (best of 3) and the error of
the mesh force (max over the output grid, relative to its range) against a Co-Simulation
reference at rtol 1e-12. Information for users choosing an interface, not a goal: ME pays the
master's solver and one FMI call per right-hand side; CS integrates inside the FMU.
Scenarios: GearStage seed 003 at rated load (smooth, contact all the time), the light rattle
(about 600 impacts per second: state events), and the Drivetrain start-up of one stage on
massless shafts (Krause's motor switched on at rest). Writes out/bench_me.md, .csv and .png.
"""
import csv
import pathlib
import sys
import time

import numpy as np
from fmpy import simulate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[1]
OUT = ROOT / "out"
sys.path.insert(0, str(ROOT / "tests" / "python"))
from conftest import read_scenario  # noqa: E402

RTOLS = [1e-6, 1e-8, 1e-10]
REF_RTOL = 1e-12
OUTPUT_INTERVAL = 1e-4


def log(msg):
    print(f"[bench-me {time.strftime('%H:%M:%S')}] {msg}", flush=True)


def drivetrain_massless():
    """One stage of the default drive on massless shafts (ME refuses the default wave
    shafts), 0.2 s of the start-up."""
    sv = {"n": 1, f"shaft[1].shaftModel": 1, f"shaft[2].shaftModel": 1}
    return 0.2, sv


SCENARIOS = {
    "seed003_rated": ("GearStage", "mesh.force", lambda: read_scenario("seed003_rated")[::2]),
    "light_rattle": ("GearStage", "mesh.force", lambda: read_scenario("light_rattle")[::2]),
    "drivetrain_massless": ("Drivetrain", "stage[1].force", drivetrain_massless),
}


def best_of(n, f):
    walls, res = [], None
    for _ in range(n):
        t0 = time.perf_counter()
        res = f()
        walls.append(time.perf_counter() - t0)
    return min(walls), res


def run(fmu, kind, stop, sv, rtol, out):
    if kind == "CS":
        return simulate_fmu(fmu, fmi_type="CoSimulation", stop_time=stop, start_values={**sv, "rtol": rtol},
                            output_interval=OUTPUT_INTERVAL, output=[out])
    return simulate_fmu(fmu, fmi_type="ModelExchange", solver="CVode", relative_tolerance=rtol, stop_time=stop,
                        start_values=sv, output_interval=OUTPUT_INTERVAL, output=[out])


def error(res, ref, out):
    """Max deviation of `out` from the reference on the reference's grid, over its range (ME
    results carry extra rows at events: interpolated onto the grid)."""
    y = np.interp(ref["time"], res["time"], res[out])
    return float(np.max(np.abs(y - ref[out])) / np.ptp(ref[out]))


def main():
    OUT.mkdir(exist_ok=True)
    rows = []
    for name, (model, out, scenario) in SCENARIOS.items():
        fmu = str(ROOT / "dist" / f"{model}.fmu")
        stop, sv = scenario()
        log(f"{name}: reference (CS, rtol {REF_RTOL:g})")
        ref = run(fmu, "CS", stop, sv, REF_RTOL, out)
        for rtol in RTOLS:
            for kind in ("CS", "ME"):
                wall, res = best_of(3, lambda: run(fmu, kind, stop, sv, rtol, out))
                err = error(res, ref, out)
                rows.append((name, kind, rtol, wall, err))
                log(f"{name}: {kind} rtol {rtol:g}: {wall:.3f} s, error {err:.2e}")
    with open(OUT / "bench_me.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scenario", "interface", "rtol", "wall_s", "force_error_rel"])
        w.writerows(rows)
    lines = ["# Model Exchange (fmpy, CVODE) against Co-Simulation (built-in DOPRI5)", "",
             "Written by `scripts/bench_me.py` (part of `scripts/bench`). Wall time best of 3 on this machine;",
             f"error: mesh force against a Co-Simulation run at rtol {REF_RTOL:g}, max over the output grid",
             f"({OUTPUT_INTERVAL:g} s) relative to its range. The ratio is ME wall time over CS wall time",
             "at the same rtol. Information, not a goal.", "",
             "| scenario | rtol | CS wall [s] | CS error | ME wall [s] | ME error | ME/CS |", "|---|---|---|---|---|---|---|"]
    by = {(r[0], r[1], r[2]): r for r in rows}
    for name in SCENARIOS:
        for rtol in RTOLS:
            cs, me = by[(name, "CS", rtol)], by[(name, "ME", rtol)]
            lines.append(f"| {name} | {rtol:g} | {cs[3]:.3f} | {cs[4]:.1e} | {me[3]:.3f} | {me[4]:.1e} | {me[3] / cs[3]:.1f} |")
    (OUT / "bench_me.md").write_text("\n".join(lines) + "\n")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(SCENARIOS), figsize=(4 * len(SCENARIOS), 3.5))
    for ax, name in zip(axes, SCENARIOS):
        for kind, marker in (("CS", "o-"), ("ME", "s--")):
            pts = [(by[(name, kind, r)][4], by[(name, kind, r)][3]) for r in RTOLS]
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], marker, label=kind)
        ax.set_title(name)
        ax.set_xlabel("mesh force error / range")
        ax.set_ylabel("wall time [s]")
        ax.legend()
    fig.tight_layout()
    fig.savefig(OUT / "bench_me.png", dpi=120)
    log("wrote out/bench_me.md, .csv, .png")


if __name__ == "__main__":
    main()
