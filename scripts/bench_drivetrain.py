"""Drivetrain benchmark (not a test), part of scripts/bench: the cost of the monolithic
Drivetrain FMU per simulated second against the number of stages n = 1..8, and the wall
time of the seed 000 start-up assembled from FMUs (libcosim) against the monolithic FMU
(fmpy), in one run. Writes out/bench_drivetrain.md, .csv and .png.

Cost scenario: Krause's motor switched on at rest driving n identical stages (seed 000 stage
1) on identical wave shafts (seed 000 shaft 1), no load law, 0.2 s of the start-up at a
communication step of 1e-3 s through the FMI layer (fmpy's FMU2Slave), best of 3.
"""
import math
import pathlib
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
OUT = ROOT / "out"
sys.path.insert(0, str(ROOT / "examples" / "seed000"))
import startup  # noqa: E402


def log(msg):
    print(f"[bench-drivetrain] {msg}", flush=True)


def drive(n):
    """n identical stages (seed 000 stage 1) on identical wave shafts (seed 000 shaft 1):
    the fastest dynamics, and so the solver's step, are the same for every n, so the cost
    per step shows the work per stage."""
    p = {"n": n, "load.law": 0, "load.J": 1.0}
    for k in range(1, n + 1):
        for key, v in startup.stage_parameters(*startup.STAGES[0]).items():
            if key != "maxStep":
                p[f"stage[{k}].{key}"] = v
    for j in range(1, n + 2):
        length, d = startup.SHAFTS[0]
        p[f"shaft[{j}].shaftModel"] = 2
        p[f"shaft[{j}].length"] = length
        p[f"shaft[{j}].d_outer"] = d
        p[f"shaft[{j}].d"] = startup.shaft_damping(1)
    return p


def run_monolithic(params, stop, step):
    s, vr = startup.drivetrain_instance(params, "b", stop)
    t0 = time.perf_counter()
    n = int(round(stop / step))
    for i in range(n):
        s.doStep(currentCommunicationPoint=i * step, communicationStepSize=step)
    wall = time.perf_counter() - t0
    steps = s.getInteger([vr["solver.steps"][0]])[0]
    w = s.getReal([vr["motor.w"][0]])[0]
    s.terminate()
    s.freeInstance()
    return wall, steps, w


def main():
    OUT.mkdir(exist_ok=True)
    stop, step = 0.2, 1e-3
    rows = []
    for n in range(1, 9):
        p = drive(n)
        best = min(run_monolithic(p, stop, step) for _ in range(3))
        wall, steps, w = best
        rows.append((n, wall / stop, stop / wall, steps / stop, steps and wall / steps * 1e6))
        log(f"n = {n}: {wall / stop * 1e3:.1f} ms wall per simulated s ({stop / wall:.1f} sim s per wall s), "
            f"{steps / stop:.0f} solver steps per s, {wall / steps * 1e6:.2f} us per step")
    rows = np.array(rows)
    slope = np.polyfit(rows[:, 0], rows[:, 1], 1)
    lin = np.polyval(slope, rows[:, 0])
    dev = float(np.max(np.abs(lin - rows[:, 1]) / rows[:, 1]))
    log(f"linear fit: {slope[0] * 1e3:.2f} ms per stage + {slope[1] * 1e3:.2f} ms per simulated s (largest deviation {dev:.0%})")
    np.savetxt(OUT / "bench_drivetrain.csv", rows, delimiter=",",
               header="n,wall_per_sim_s,sim_s_per_wall_s,solver_steps_per_sim_s,us_per_step", comments="")

    # Assembled vs monolithic on the seed 000 start-up.
    sim = 0.5
    h = startup.DEFAULT_STEP
    log(f"seed 000 start-up, first {sim} s: assembled (libcosim, h = {h:g} s) ...")
    t0 = time.perf_counter()
    startup.run(sim, h, 1e-3)
    wall_asm = time.perf_counter() - t0
    t0 = time.perf_counter()
    startup.monolithic(sim, 1e-3)
    wall_mono = time.perf_counter() - t0
    log(f"assembled {wall_asm:.2f} s wall, monolithic (fmpy, output every 1 ms) {wall_mono:.2f} s wall: "
        f"ratio {wall_asm / wall_mono:.1f}")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5, 3.5))
    ax.plot(rows[:, 0], rows[:, 1] * 1e3, "o-", label="measured")
    ax.plot(rows[:, 0], lin * 1e3, "--", color="0.5", label="linear fit")
    ax.set(xlabel="stages n", ylabel="wall time per simulated second [ms]",
           title="Drivetrain: cost against the number of stages")
    ax.legend()
    fig.tight_layout()
    fig.savefig(OUT / "bench_drivetrain.png", dpi=100)
    md = ["## Drivetrain", "",
          f"Krause's motor switched on at rest, n identical stages (seed 000 stage 1) on identical wave shafts "
          f"(seed 000 shaft 1), no load law, {stop} s of start-up at a communication step of {step} s through the FMI layer, best of 3.", "",
          "| n | wall per simulated s [ms] | simulated s per wall s | solver steps per s | us per step |",
          "|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r[0]:.0f} | {r[1] * 1e3:.1f} | {r[2]:.1f} | {r[3]:.0f} | {r[4]:.2f} |")
    md += ["", f"Linear fit {slope[0] * 1e3:.2f} ms per stage + {slope[1] * 1e3:.2f} ms; largest deviation {dev:.0%}.", "",
           f"Seed 000 start-up, first {sim} s: assembled from 11 FMUs in libcosim at h = {h:g} s (the largest stable "
           f"step) {wall_asm:.2f} s wall; monolithic Drivetrain in fmpy {wall_mono:.2f} s wall; "
           f"ratio assembled/monolithic **{wall_asm / wall_mono:.1f}**."]
    (OUT / "bench_drivetrain.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))
    log("wrote out/bench_drivetrain.md, .csv, .png")


if __name__ == "__main__":
    main()
