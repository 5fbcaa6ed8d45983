"""PlanetaryStage benchmark (not a test), part of scripts/bench: the cost of the PlanetaryStage
FMU per simulated second against the number of planets N = 1..8, and per mesh against a
GearStage running one of its sun-planet meshes. Writes out/bench_planetary.md, .csv and .png.

Sets: single planets of module 3 mm, z_p = 14, and z_s = 34 (z_r = 62) for N = 1, 2, 3, 4, 6,
8; z_s = 36 (z_r = 64) for N = 5 and z_s = 35 (z_r = 63) for N = 7, so that (z_s + z_r)/N is
whole (equally spaced planets assemble) and the planets' tip circles stay apart for every N
(`clearance`: 7.1 mm at N = 8, the closest). Ring held, sun at 100 rad/s, started
in static equilibrium; each sun-planet mesh carries the same force for every N (sun torque
N x 20 N.m, the carrier loaded to run at constant speed), 10 um of TE at mesh order on the sun
and ring meshes, the default Fourier mesh stiffness and backlash, rtol 1e-8 and maxStep 1e-4
(GearStage's defaults). 0.2 s at a communication step of 1e-3 s through the FMI layer
(fmpy's FMU2Slave), best of 3.

Peer on the same work: GearStage with the sun-planet mesh of the same set (pinion = sun:
J_a = J_s, rb_a, z_a = z_s; wheel = planet: J_b = J_p, rb_b), the same mesh rows, TE, rtol and
maxStep, at the same mesh frequency (pinion speed = the sun's speed relative to the carrier)
and the same mesh force (pinion torque 20 N.m), from static equilibrium. A set of N planets
has 2N meshes, so "per mesh" = PlanetaryStage's cost / (2N), against GearStage's cost; the
solvers' step counts are reported too (the set's stiffest mode differs from the pair's), and
the cost per solver step per mesh.

    .venv/bin/python scripts/bench_planetary.py"""
import math
import pathlib
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
OUT = ROOT / "out"
DIST = ROOT / "dist"
STOP, STEP, REPEATS = 0.2, 1e-3, 3
MODULE, ALPHA, Z_P = 3e-3, math.radians(20.0), 14
W_SUN, T_MESH = 100.0, 20.0  # sun speed [rad/s]; sun torque per planet [N.m]
J_S, J_P, M_P = 2.2e-3, 6.4e-5, 0.29  # solid steel discs of the pitch circles, face width 26.5 mm
RTOL, MAX_STEP, TE = 1e-8, 1e-4, 1e-5


def log(msg):
    print(f"[bench-planetary] {msg}", flush=True)


def sun_teeth(n):
    """z_s of the set for N = n planets (see the module docstring)."""
    return {5: 36, 7: 35}.get(n, 34)


def clearance(n, z_s):
    """Distance between neighbouring planets' tip circles [m] (positive: apart)."""
    r_c = MODULE * (z_s + Z_P) / 2
    return (2 * r_c * math.sin(math.pi / n) if n > 1 else math.inf) - 2 * (MODULE * Z_P / 2 + MODULE)


def planetary_values(n):
    z_s = sun_teeth(n)
    z_r = z_s + 2 * Z_P
    assert (z_s + z_r) % n == 0 and clearance(n, z_s) > 0, (n, z_s)
    ratio = 1 + z_r / z_s  # w_s / w_c with the ring held
    return {
        "N": n, "z_s": z_s, "z_p": Z_P, "z_r": z_r, "module": MODULE, "J_s": J_S, "J_p": J_P, "m_p": M_P,
        "w_start": W_SUN, "w_startMember": 1, "startInEquilibrium": True, "rtol": RTOL, "maxStep": MAX_STEP,
        "sunMesh.te.amplitude[1]": TE, "sunMesh.te.order[1]": z_s,
        "ringMesh.te.amplitude[1]": TE, "ringMesh.te.order[1]": Z_P,
        "sun.tau": n * T_MESH, "carrier.tau": -n * T_MESH * ratio,
    }


def gear_values(n):
    z_s = sun_teeth(n)
    z_r = z_s + 2 * Z_P
    rb_a, rb_b = (MODULE * z * math.cos(ALPHA) / 2 for z in (z_s, Z_P))
    return {
        "z_a": z_s, "z_b": Z_P, "rb_a": rb_a, "rb_b": rb_b, "J_a": J_S, "J_b": J_P,
        "w_a_start": W_SUN * z_r / (z_s + z_r), "startInEquilibrium": True, "rtol": RTOL, "maxStep": MAX_STEP,
        "te.amplitude[1]": TE, "te.order[1]": z_s,
        "flange_a.tau": T_MESH, "flange_b.tau": -T_MESH * rb_b / rb_a,
    }


def run(fmu, values, force):
    """Wall time [s] of STOP s in FMU2Slave at STEP, the solver steps and the last `force`."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(str(fmu))
    var = {v.name: v for v in md.modelVariables}
    unzip = run.cache.setdefault(str(fmu), extract(str(fmu)))
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
    s.instantiate()
    s.setupExperiment(startTime=0.0, stopTime=STOP)
    s.enterInitializationMode()
    for k, x in values.items():
        v = var[k]
        if v.type == "Boolean":
            s.setBoolean([v.valueReference], [bool(x)])
        elif v.type in ("Integer", "Enumeration"):
            s.setInteger([v.valueReference], [int(x)])
        else:
            s.setReal([v.valueReference], [float(x)])
    s.exitInitializationMode()
    t0 = time.perf_counter()
    for i in range(int(round(STOP / STEP))):
        s.doStep(currentCommunicationPoint=i * STEP, communicationStepSize=STEP)
    wall = time.perf_counter() - t0
    steps = s.getInteger([var["solver.steps"].valueReference])[0]
    f = s.getReal([var[force].valueReference])[0]
    s.terminate()
    s.freeInstance()
    return wall, steps, f


run.cache = {}


def best(fmu, values, force):
    return min(run(fmu, values, force) for _ in range(REPEATS))


def main():
    OUT.mkdir(exist_ok=True)
    planetary, gear = DIST / "PlanetaryStage.fmu", DIST / "GearStage.fmu"
    for f in (planetary, gear):
        if not f.exists():
            sys.exit(f"{f} missing: run scripts/build-fmus")
    rows = []
    for n in range(1, 9):
        t0 = time.perf_counter()
        wp, sp, fp = best(planetary, planetary_values(n), "sunMesh.force[1]")
        wg, sg, fg = best(gear, gear_values(n), "mesh.force")
        per_mesh = wp / (2 * n) / wg
        per_step_mesh = (wp / sp) / (2 * n) / (wg / sg)
        rows.append((n, sun_teeth(n), wp / STOP, sp / STOP, wp / sp * 1e6, wg / STOP, sg / STOP, wg / sg * 1e6,
                     wp / wg, per_mesh, per_step_mesh, fp, fg))
        log(f"N = {n} (z_s = {sun_teeth(n)}): PlanetaryStage {wp / STOP * 1e3:.1f} ms per simulated s, "
            f"{sp / STOP:.0f} steps/s, {wp / sp * 1e6:.2f} us/step; GearStage {wg / STOP * 1e3:.1f} ms, {sg / STOP:.0f} steps/s; "
            f"ratio {wp / wg:.2f}, per mesh {per_mesh:.2f}, per step and mesh {per_step_mesh:.2f}; "
            f"mesh force {fp:.1f} N vs {fg:.1f} N ({time.perf_counter() - t0:.1f} s)")
    rows = np.array(rows)
    header = ("N,z_s,planetary_wall_per_sim_s,planetary_steps_per_sim_s,planetary_us_per_step,gear_wall_per_sim_s,"
              "gear_steps_per_sim_s,gear_us_per_step,ratio,ratio_per_mesh,ratio_per_step_and_mesh,"
              "planetary_sun_mesh_force,gear_mesh_force")
    np.savetxt(OUT / "bench_planetary.csv", rows, delimiter=",", header=header, comments="")
    slope = np.polyfit(rows[:, 0], rows[:, 4], 1)

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 3.8))
    a1.plot(rows[:, 0], rows[:, 2] * 1e3, "o-", label="PlanetaryStage")
    a1.plot(rows[:, 0], rows[:, 5] * 1e3 * 2 * rows[:, 0], "s--", label="2N x GearStage (same mesh)")
    a1.set(xlabel="planets N", ylabel="wall time per simulated second [ms]", title="cost against N")
    a1.legend()
    a2.plot(rows[:, 0], rows[:, 9], "o-", label="per mesh")
    a2.plot(rows[:, 0], rows[:, 10], "s-", label="per solver step and mesh")
    a2.axhline(1, color="0.5", lw=0.8)
    a2.set(xlabel="planets N", ylabel="PlanetaryStage / GearStage", title="per mesh against GearStage")
    a2.legend()
    fig.tight_layout()
    fig.savefig(OUT / "bench_planetary.png", dpi=100)
    md = ["## PlanetaryStage", "",
          f"N single planets (module 3 mm, z_p = {Z_P}, z_s = 34, 36 for N = 5, 35 for N = 7), ring held, sun at "
          f"{W_SUN:g} rad/s from static equilibrium, {T_MESH:g} N.m of sun torque per planet, {STOP} s at a communication "
          f"step of {STEP} s through fmpy's FMU2Slave, rtol {RTOL:g}, maxStep {MAX_STEP:g}, best of {REPEATS}; peer: "
          "GearStage with the same sun-planet mesh at the same mesh frequency and force.", "",
          "| N | z_s | wall per simulated s [ms] | solver steps per s | us per step | GearStage [ms] | GearStage steps per s "
          "| ratio | per mesh (/2N) | per step and mesh |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r[0]:.0f} | {r[1]:.0f} | {r[2] * 1e3:.1f} | {r[3]:.0f} | {r[4]:.2f} | {r[5] * 1e3:.1f} | {r[6]:.0f} "
                  f"| {r[8]:.2f} | {r[9]:.2f} | {r[10]:.2f} |")
    md += ["", f"Cost per solver step: {slope[0]:.2f} us per planet + {slope[1]:.2f} us (linear fit)."]
    (OUT / "bench_planetary.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))
    log("wrote out/bench_planetary.md, .csv, .png")


if __name__ == "__main__":
    main()
