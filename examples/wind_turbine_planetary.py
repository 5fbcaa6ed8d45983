"""Example: a wind-turbine drive train in the monolithic Drivetrain FMU: the rotor on the
carrier of a planetary stage (3 planets, sun out), two parallel (spur) stages, the generator
as a load linear in speed. Started in its static equilibrium at rated speed and torque; at
t = 0.5 s a gust raises the rotor torque by 20 %. Writes out/wind_turbine_planetary.csv and
out/wind_turbine_planetary.png (speeds, torques, the planets' sun-mesh forces).

Data (see modelDescription/Drivetrain.md, "Example: a wind-turbine drive"): the layout and
tooth numbers of the NREL Gearbox Reliability Collaborative 750 kW gearbox (planetary 21/39/99,
ratio 5.714, parallel stages 82/23 and 88/22, 81.49 in all; rated 22.1 rpm, 325 kN.m at the
rotor, 1800 rpm at the generator); the inertias, stiffnesses and the module of the parallel
stages are order-of-magnitude estimates of a gearbox of that size (steel discs of the pitch
diameters and face widths, c_gamma ~ 20 N/(mm um) times the face width), not the GRC's data.

Run it with scripts/run-example (which builds the FMUs first), or after scripts/build-fmus:
.venv/bin/python examples/wind_turbine_planetary.py"""
import math
import pathlib
import shutil

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
FMU = ROOT / "dist" / "Drivetrain.fmu"

W_ROTOR = 22.1 * 2 * math.pi / 60  # rated rotor speed [rad/s]
T_ROTOR = 325e3  # rated rotor torque [N.m]
RATIO = (1 + 99 / 21) * (82 / 23) * (88 / 22)
# Generator: torque -Zc w through the load flange's TLM coupling with c = 0 (linear in
# speed), balancing the rated torque at rated speed.
ZC_GEN = T_ROTOR / RATIO / (W_ROTOR * RATIO)
DEG = math.pi / 180


def mesh(prefix, k, backlash=2e-4, d=None, k1_rel=0.05):
    """A mesh block: Fourier stiffness k (1 + k1_rel cos(phase)), no transmission error,
    backlash, damping ratio ~5 % of the contact (d given) in N.s/m."""
    v = {f"{prefix}mesh.stiffnessModel": 2, f"{prefix}mesh.k_mean": k,
         f"{prefix}mesh.k_cos[1]": k1_rel * k, f"{prefix}backlash": backlash}
    for j in range(1, 9):
        v[f"{prefix}te.amplitude[{j}]"] = 0.0
        if j > 1:
            v[f"{prefix}mesh.k_cos[{j}]"] = 0.0
    if d is not None:
        v[f"{prefix}mesh.d"] = d
    return v


def parameters():
    p = {"n": 3, "motorModel": 2, "motor.J": 1.0e6, "load.law": 0, "load.J": 30.0,
         "load.coupling": 2, "w_start": W_ROTOR, "startInEquilibrium": True,
         "rtol": 1e-6, "maxStep": 1e-4,
         # Low-speed shaft (rotor to carrier), massless; intermediate shafts rigid;
         # high-speed coupling (to the generator), massless.
         "shaft[1].shaftModel": 1, "shaft[1].c": 1.5e8, "shaft[1].d": 2e5,
         "shaft[2].shaftModel": 0, "shaft[3].shaftModel": 0,
         "shaft[4].shaftModel": 1, "shaft[4].c": 2e5, "shaft[4].d": 20.0,
         # Stage 1: planetary, ring held, carrier in (the rotor), sun out.
         "stage[1].type": 2, "stage[1].N": 3, "stage[1].input": 2,
         "stage[1].z_a": 21, "stage[1].z_b": 39, "stage[1].z_r": 99,
         "stage[1].geometry.module": 10e-3, "stage[1].geometry.pressureAngle": 20 * DEG,
         "stage[1].geometry.helixAngle": 7.5 * DEG, "stage[1].mesh.stiffnessFromGeometry": False,
         "stage[1].J_s": 0.35, "stage[1].J_c": 60.0, "stage[1].J_p": 3.5, "stage[1].m_p": 180.0,
         # Stage 2: 82/23, module 8 mm; stage 3: 88/22, module 5 mm (base radii at 20 deg).
         "stage[2].type": 1, "stage[2].z_a": 82, "stage[2].z_b": 23,
         "stage[2].rb_a": 8e-3 * 82 * math.cos(20 * DEG) / 2,
         "stage[2].rb_b": 8e-3 * 23 * math.cos(20 * DEG) / 2,
         "stage[2].J_a": 25.0, "stage[2].J_b": 0.18, "stage[2].mesh.stiffnessFromGeometry": False,
         "stage[3].type": 1, "stage[3].z_a": 88, "stage[3].z_b": 22,
         "stage[3].rb_a": 5e-3 * 88 * math.cos(20 * DEG) / 2,
         "stage[3].rb_b": 5e-3 * 22 * math.cos(20 * DEG) / 2,
         "stage[3].J_a": 3.5, "stage[3].J_b": 0.0136, "stage[3].mesh.stiffnessFromGeometry": False}
    p.update(mesh("stage[1].", 4.5e9, d=4e4))
    p.update(mesh("stage[1].ringMesh.", 5.0e9, d=4e4))
    p.update(mesh("stage[2].", 3.0e9, d=1.5e4))
    p.update(mesh("stage[3].", 2.0e9, d=3e3))
    return p


OUTPUTS = ["motor.w", "load.w", "shaft[1].tau_b", "shaft[4].tau_a", "stage[1].force",
           "stage[1].sunMesh.force[1]", "stage[1].sunMesh.force[2]", "stage[1].sunMesh.force[3]",
           "stage[1].loadSharing[1]", "stage[2].force", "stage[3].force"] + [
               f"natural_frequency[{j}]" for j in (1, 2, 3)]


def main(stop=4.0, step=1e-3, t_gust=0.5):
    md = read_model_description(FMU)
    vrs = {v.name: v for v in md.modelVariables}
    unzipped = extract(FMU)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="wt")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()

    def put(name, x):
        v = vrs[name]
        if v.type == "Real":
            fmu.setReal([v.valueReference], [float(x)])
        elif v.type == "Boolean":
            fmu.setBoolean([v.valueReference], [bool(x)])
        else:
            fmu.setInteger([v.valueReference], [int(x)])

    for k, x in parameters().items():
        put(k, x)
    put("motor.tau", T_ROTOR)
    put("load.c", 0.0)
    put("load.Zc", ZC_GEN)
    fmu.exitInitializationMode()
    refs = [vrs[n].valueReference for n in OUTPUTS]
    rows = [[0.0] + fmu.getReal(refs)]
    t = 0.0
    print(f"Drivetrain, wind-turbine drive (total ratio {RATIO:.2f}), {stop} s, gust at {t_gust} s")
    while t < stop - 1e-12:
        if abs(t - t_gust) < 0.5 * step:
            put("motor.tau", 1.2 * T_ROTOR)
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        t += step
        rows.append([t] + fmu.getReal(refs))
    steps = fmu.getInteger([vrs["solver.steps"].valueReference])[0]
    fmu.terminate()
    fmu.freeInstance()
    shutil.rmtree(unzipped, ignore_errors=True)
    r = np.array(rows)
    out = ROOT / "out"
    out.mkdir(exist_ok=True)
    np.savetxt(out / "wind_turbine_planetary.csv", r, delimiter=",",
               header=",".join(["time"] + OUTPUTS), comments="", fmt="%.12g")
    c = {n: r[:, i + 1] for i, n in enumerate(OUTPUTS)}
    time = r[:, 0]
    fig, (a1, a2, a3) = plt.subplots(3, 1, sharex=True, figsize=(9, 9))
    a1.plot(time, c["motor.w"] * 60 / (2 * math.pi), label="rotor [rpm]")
    a1.plot(time, c["load.w"] * 60 / (2 * math.pi) / RATIO, "--", label=f"generator / {RATIO:.2f} [rpm]")
    a1.set_ylabel("speed [rpm]")
    a1.legend()
    a1.set_title("Wind-turbine drive: rotor -> planetary (carrier in, 3 planets) -> 2 spur stages -> generator")
    a2.plot(time, -c["shaft[4].tau_a"] * RATIO / 1e3, color="C1", lw=0.8, label=f"high-speed coupling x {RATIO:.2f} [kN.m]")
    a2.plot(time, c["shaft[1].tau_b"] / 1e3, color="C0", lw=1.2, label="low-speed shaft [kN.m]")
    a2.set_ylabel("torque [kN.m]")
    a2.legend()
    for n in (1, 2, 3):
        a3.plot(time, -c[f"stage[1].sunMesh.force[{n}]"] / 1e3, lw=0.8, label=f"planet {n}")
    a3.set_ylabel("sun-mesh force [kN]")
    a3.set_xlabel("time [s]")
    a3.legend()
    fig.tight_layout()
    fig.savefig(out / "wind_turbine_planetary.png", dpi=120)
    print(f"wrote {out / 'wind_turbine_planetary.csv'} and .png; {steps} solver steps")
    print("lowest natural frequencies [Hz]: " + ", ".join(f"{c[f'natural_frequency[{j}]'][0]:.3f}" for j in (1, 2, 3)))
    print(f"rotor {c['motor.w'][0] * 30 / math.pi:.3f} -> {c['motor.w'][-1] * 30 / math.pi:.3f} rpm, "
          f"load sharing at the end {c['stage[1].loadSharing[1]'][-1]:.6f}")


if __name__ == "__main__":
    main()
