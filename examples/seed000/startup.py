"""Seed 000 start-up, assembled from FMUs: InductionMotor - Shaft - GearStage - Shaft - ...
- GearStage - Shaft - Load (n = 4 stages), wired in an SSP 1.0 file and run by libcosim
(libcosimpy, CosimExecution.from_ssp_file).

Writes examples/seed000/SystemStructure.ssd and one SSV parameter set per component in
examples/seed000/parameters/ (the data below, so the committed files always match this script;
libcosim reads SSV bindings per component, without name prefixes), packs them with the FMUs of dist/
into out/seed000.ssp, runs it with progress, and writes out/seed000_startup.csv and
out/seed000_startup.png: motor air-gap torque (seed 000 Fig. 2), dynamic torque through
stages 1 and 2 (Figs. 3 and 5), amplitude spectrum of the stage 1 torque (Fig. 4) with the
mesh and supply frequencies marked.

    .venv/bin/python examples/seed000/startup.py [--stop 4.0] [--step 1e-5]

Stage data (chosen here; the paper does not give them): 4 spur stages, 20 deg pressure angle,
steel disks of the pitch radius as gear inertias, mesh stiffness 2e10 N/m per metre of face
width with a 10 % first harmonic (seed 000: harmonic tooth stiffness only, no backlash), mesh
damping ratio 0.05; total ratio 201 so that the seed's 1.4e5 N.m at the driven machine is
about 700 N.m at the motor, below the starting torque (853 N.m) of Krause's 500 hp motor,
which then reaches nominal speed about 3.5 s after switching on as in the paper; 21 pinion
teeth on stage 1 put its mesh frequency at nominal speed (about 1773 rpm) near 620 Hz.
Shafts: wave-method steel shafts between the stages; their lengths and diameters were fitted
(scipy Powell, lengths within 0.3..2x and diameters 0.5..2x of a first guess) so that the
fourth natural frequency of the linearised drive (the monolithic Drivetrain's
natural_frequency[4], wave shafts exact) is 620 Hz, at the stage 1 mesh frequency as in the
paper (the coupling to the driven machine came out 1.2 m thick: it carries 1.4e5 N.m).

The same data are the monolithic Drivetrain FMU's defaults (src/models/drivetrain/seed000.rs
is generated from drivetrain_parameters() below by `--write-defaults`)."""
import argparse
import math
import pathlib
import sys
import time
import zipfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
HERE = pathlib.Path(__file__).resolve().parent
OUT = ROOT / "out"

RHO_STEEL = 7850.0
C_GAMMA = 2e10  # mesh stiffness per metre of face width [N/m/m]
ZETA = 0.05
# (module [m], z_pinion, z_wheel, face width [m])
STAGES = [(5e-3, 21, 79, 0.10), (8e-3, 22, 83, 0.14), (12e-3, 23, 87, 0.20), (18e-3, 24, 90, 0.30)]
# (length [m], outer diameter [m]) of shafts 1..5: motor-stage 1, ..., stage 4-load
SHAFTS = [(0.68, 0.125), (0.67, 0.195), (0.79, 0.33), (1.27, 0.42), (0.59, 1.2)]
LOAD_J = 2e4
MOTOR_J = 11.06  # Krause's 500 hp rotor (the InductionMotor default)
SHAFT_ZETA = 0.05
# Communication steps per wave cell of the Shaft FMUs, and the default communication step.
STEPS_PER_CELL = 16
DEFAULT_STEP = 5e-6
STOP_FULL = 4.0  # the full start-up [s] (the SSD's DefaultExperiment; --stop runs shorter)
MOTOR = {}  # Krause's 500 hp machine: the InductionMotor defaults


def disk_inertia(r, b):
    return RHO_STEEL * math.pi * b * r**4 / 2


def stage_parameters(m, za, zb, b):
    cos20 = math.cos(math.radians(20))
    ra, rb = m * za / 2, m * zb / 2
    ja, jb = disk_inertia(ra, b), disk_inertia(rb, b)
    rba, rbb = ra * cos20, rb * cos20
    k = C_GAMMA * b
    m_red = 1 / (rba**2 / ja + rbb**2 / jb)
    return {
        "J_a": ja, "J_b": jb, "rb_a": rba, "rb_b": rbb, "z_a": za, "z_b": zb,
        "backlash": 0.0, "mesh.d": 2 * ZETA * math.sqrt(k * m_red), "mesh.stiffnessModel": 2,
        "mesh.k_mean": k, "mesh.k_cos[1]": 0.1 * k, "te.amplitude[1]": 0.0, "maxStep": 1e-4,
    }


def shaft_damping(i):
    """Material damping `d` of shaft i (1-based) [N.m.s/rad]: a damping ratio SHAFT_ZETA of
    the shaft's spring `G I_p/length` on the lighter of the two bodies it joins."""
    length, d = SHAFTS[i - 1]
    c = 8.1e10 * math.pi * d**4 / 32 / length
    left = MOTOR_J if i == 1 else stage_parameters(*STAGES[i - 2])["J_b"]
    right = LOAD_J if i > len(STAGES) else stage_parameters(*STAGES[i - 1])["J_a"]
    return 2 * SHAFT_ZETA * math.sqrt(c * min(left, right))


def wave_cells(length, step):
    """Cells per travel time of a Shaft FMU: each cell spans STEPS_PER_CELL communication
    steps (fewer make the input-holding coupling unstable, see the README)."""
    td = length / math.sqrt(8.1e10 / RHO_STEEL)
    return max(2, int(td / (STEPS_PER_CELL * step)))


def components(step=DEFAULT_STEP):
    """Element name -> (FMU, parameters, Real connectors [(name, kind)])."""
    comps = {"motor": ("InductionMotor", dict(MOTOR), [("flange.tau", "input"), ("flange.phi", "output"), ("flange.w", "output")])}
    for i, (length, d) in enumerate(SHAFTS, 1):
        comps[f"shaft{i}"] = ("Shaft", {"shaftModel": 2, "length": length, "d_outer": d, "waveCells": wave_cells(length, step), "d": shaft_damping(i)},
                              [("flange_a.phi", "input"), ("flange_a.w", "input"), ("flange_b.phi", "input"), ("flange_b.w", "input"),
                               ("flange_a.tau", "output"), ("flange_b.tau", "output")])
    for i, st in enumerate(STAGES, 1):
        comps[f"stage{i}"] = ("GearStage", stage_parameters(*st),
                              [("flange_a.tau", "input"), ("flange_b.tau", "input"), ("flange_a.phi", "output"),
                               ("flange_a.w", "output"), ("flange_b.phi", "output"), ("flange_b.w", "output")])
    comps["load"] = ("Load", {"law": 2, "tau0": -1.4e5, "t_ramp": 0.5, "J": LOAD_J},
                     [("flange.tau", "input"), ("flange.phi", "output"), ("flange.w", "output")])
    return comps


def connections():
    """(from element, output, to element, input); no sign changes anywhere."""
    chain = ["motor"] + [x for i in range(1, 5) for x in (f"shaft{i}", f"stage{i}")] + ["shaft5", "load"]
    conns = []
    for k in range(0, len(chain) - 1, 2):
        left, shaft, right = chain[k], chain[k + 1], chain[k + 2]
        lp = "flange" if left in ("motor", "load") else "flange_b"
        rp = "flange" if right in ("motor", "load") else "flange_a"
        conns += [(left, f"{lp}.phi", shaft, "flange_a.phi"), (left, f"{lp}.w", shaft, "flange_a.w"),
                  (shaft, "flange_a.tau", left, f"{lp}.tau"),
                  (right, f"{rp}.phi", shaft, "flange_b.phi"), (right, f"{rp}.w", shaft, "flange_b.w"),
                  (shaft, "flange_b.tau", right, f"{rp}.tau")]
    return conns


def xml_value(v):
    if isinstance(v, bool):
        return f'<ssv:Boolean value="{str(v).lower()}"/>'
    if isinstance(v, int):
        return f'<ssv:Integer value="{v}"/>'
    return f'<ssv:Real value="{v!r}"/>'


def write_ssd_ssv(step=DEFAULT_STEP, dest=HERE):
    """SystemStructure.ssd and parameters/*.ssv into `dest` (the committed copies in
    examples/seed000 are those of the default step)."""
    comps = components(step)
    (dest / "parameters").mkdir(parents=True, exist_ok=True)
    for name, (_, params, _) in comps.items():
        ssv = ['<?xml version="1.0" encoding="UTF-8"?>',
               '<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" '
               f'version="1.0" name="seed000">',
               "  <ssv:Parameters>"]
        for k, v in params.items():
            ssv.append(f'    <ssv:Parameter name="{k}">{xml_value(v)}</ssv:Parameter>')
        ssv += ["  </ssv:Parameters>", "</ssv:ParameterSet>"]
        (dest / "parameters" / f"{name}.ssv").write_text("\n".join(ssv) + "\n")
    ssd = ['<?xml version="1.0" encoding="UTF-8"?>',
           '<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
           'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="seed000">',
           '  <ssd:System name="drivetrain">',
           "    <ssd:Elements>"]
    for name, (fmu, _, conns) in comps.items():
        ssd.append(f'      <ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" source="resources/{fmu}.fmu">')
        ssd.append("        <ssd:Connectors>")
        for c, kind in conns:
            ssd.append(f'          <ssd:Connector name="{c}" kind="{kind}"><ssc:Real/></ssd:Connector>')
        ssd.append("        </ssd:Connectors>")
        ssd.append("        <ssd:ParameterBindings>")
        ssd.append(f'          <ssd:ParameterBinding source="resources/parameters/{name}.ssv"/>')
        ssd.append("        </ssd:ParameterBindings>")
        ssd.append("      </ssd:Component>")
    ssd += ["    </ssd:Elements>", "    <ssd:Connections>"]
    for a, ac, b, bc in connections():
        ssd.append(f'      <ssd:Connection startElement="{a}" startConnector="{ac}" endElement="{b}" endConnector="{bc}"/>')
    ssd += ["    </ssd:Connections>", "  </ssd:System>",
            f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{STOP_FULL}"/>', "</ssd:SystemStructureDescription>"]
    (dest / "SystemStructure.ssd").write_text("\n".join(ssd) + "\n")


def pack_ssp(src):
    OUT.mkdir(exist_ok=True)
    ssp = OUT / "seed000.ssp"
    with zipfile.ZipFile(ssp, "w") as z:
        z.write(src / "SystemStructure.ssd", "SystemStructure.ssd")
        for name in components():
            z.write(src / "parameters" / f"{name}.ssv", f"resources/parameters/{name}.ssv")
        for fmu in sorted({c[0] for c in components().values()}):
            path = ROOT / "dist" / f"{fmu}.fmu"
            if not path.exists():
                sys.exit(f"{path} missing: run scripts/build-fmus")
            z.write(path, f"resources/{fmu}.fmu")
    return ssp


def drivetrain_parameters():
    """The same drive as start values of the monolithic Drivetrain FMU."""
    p = {"n": 4, "load.law": 2, "load.tau0": -1.4e5, "load.t_ramp": 0.5, "load.J": LOAD_J}
    for i, st in enumerate(STAGES, 1):
        for k, v in stage_parameters(*st).items():
            if k != "maxStep":
                p[f"stage[{i}].{k}"] = v
        # The stage geometry, for mesh.stiffnessFromGeometry (off: the mesh uses k_mean above).
        p[f"stage[{i}].geometry.module"] = st[0]
        p[f"stage[{i}].geometry.faceWidth"] = st[3]
    for j, (length, d) in enumerate(SHAFTS, 1):
        p[f"shaft[{j}].shaftModel"] = 2
        p[f"shaft[{j}].length"] = length
        p[f"shaft[{j}].d_outer"] = d
        p[f"shaft[{j}].d"] = shaft_damping(j)
    return p


def drivetrain_instance(params, name, stop=None):
    """An instance of dist/Drivetrain.fmu (fmpy FMU2Slave) with `params` set, after
    ExitInitializationMode; returns (slave, {name: (value reference, type)})."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    fmu = ROOT / "dist" / "Drivetrain.fmu"
    md = read_model_description(str(fmu))
    vr = {v.name: (v.valueReference, v.type) for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(fmu)), modelIdentifier="Drivetrain", instanceName=name)
    s.instantiate()
    if stop is None:
        s.setupExperiment(startTime=0.0)
    else:
        s.setupExperiment(startTime=0.0, stopTime=stop)
    s.enterInitializationMode()
    for k, v in params.items():
        ref, typ = vr[k]
        if typ in ("Integer", "Enumeration"):
            s.setInteger([ref], [int(v)])
        else:
            s.setReal([ref], [float(v)])
    s.exitInitializationMode()
    return s, vr


def natural_frequencies():
    """Undamped natural frequencies [Hz] of the linearised drive at mean mesh stiffness, wave
    shafts exact: the monolithic Drivetrain's natural_frequency[i] (roots of its transcendental
    equation), read after initialization."""
    s, vr = drivetrain_instance(drivetrain_parameters(), "nf")
    f = s.getReal([vr[f"natural_frequency[{i}]"][0] for i in range(1, 17)])
    s.terminate()
    s.freeInstance()
    return np.array(f)


def write_defaults():
    """src/models/drivetrain/seed000.rs: the Drivetrain's default start values."""
    md = {}
    from fmpy import read_model_description

    for v in read_model_description(str(ROOT / "modelDescription" / "Drivetrain.xml")).modelVariables:
        md[v.name] = v.valueReference
    lines = [f"    ({md[k]}, {float(v)!r}), // {k}" for k, v in drivetrain_parameters().items() if k != "n"]
    text = ("//! Default data of the Drivetrain: the seed 000 start-up drive of `examples/seed000`\n"
            "//! (generated by `examples/seed000/startup.py --write-defaults`, which explains the\n"
            "//! choice): four spur stages, wave-method steel shafts, Krause's 500 hp motor (the\n"
            "//! motor rows' defaults), the seed's load ramp. Pairs (value reference, start value).\n"
            f"pub const VALUES: [(u32, f64); {len(lines)}] = [\n" + "\n".join(lines) + "\n];\n")
    (ROOT / "src" / "models" / "drivetrain" / "seed000.rs").write_text(text)
    print("[seed000] wrote src/models/drivetrain/seed000.rs")


# Recorded signals: (column, element, variable).
SIGNALS = [("motor.tau_el", "motor", "tau_el"), ("motor.w", "motor", "flange.w"), ("motor.i_s", "motor", "i_s"),
           ("stage1.force", "stage1", "mesh.force"), ("stage2.force", "stage2", "mesh.force"),
           ("stage1.w_a", "stage1", "flange_a.w"), ("load.w", "load", "flange.w"),
           ("shaft1.tau_a", "shaft1", "flange_a.tau"), ("shaft5.tau_b", "shaft5", "flange_b.tau")]


def run(stop, step, sample):
    from fmpy import read_model_description
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)
    build = OUT / "seed000_ssp"
    write_ssd_ssv(step, build)
    ssp = pack_ssp(build)
    ex = CosimExecution.from_ssp_file(str(ssp), step_size=int(round(step * 1e9)))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    comps = components(step)
    vr = {name: {v.name: v.valueReference for v in read_model_description(str(ROOT / "dist" / f"{fmu}.fmu")).modelVariables}
          for name, (fmu, _, _) in comps.items()}
    index = {name: ex.slave_index_from_instance_name(name) for name in comps}
    rows, t, n = [], 0.0, int(round(stop / sample))
    t0 = time.time()
    for i in range(1, n + 1):
        target = i * sample
        ex.simulate_until(target_time=int(round(target * 1e9)))
        if i == 1:
            k1 = obs.last_real_values(index["stage1"], [vr["stage1"]["mesh.k_mean"]])[0]
            want = comps["stage1"][1]["mesh.k_mean"]
            # The parameter binding reached the FMUs.
            assert abs(k1 - want) <= 1e-12 * want, f"SSV parameters not applied: stage1 mesh.k_mean = {k1}, want {want}"
        row = [target]
        for _, el, var in SIGNALS:
            row.append(obs.last_real_values(index[el], [vr[el][var]])[0])
        rows.append(row)
        if i % max(1, n // 20) == 0:
            el = time.time() - t0
            print(f"  t = {target:6.3f} s ({100 * i / n:3.0f} %), motor speed {row[2]:7.2f} rad/s, {el:5.1f} s wall", flush=True)
    return np.array(rows)


def monolithic(stop, sample):
    """The same start-up as the monolithic Drivetrain FMU in fmpy: stage forces."""
    from fmpy import simulate_fmu

    return simulate_fmu(str(ROOT / "dist" / "Drivetrain.fmu"), stop_time=stop, output_interval=sample,
                        step_size=sample, start_values=drivetrain_parameters(),
                        output=["stage[1].force", "stage[2].force", "motor.w"])


def plot(data, path, mono=None):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = data[:, 0]
    col = {name: data[:, i + 1] for i, (name, _, _) in enumerate(SIGNALS)}
    p1 = stage_parameters(*STAGES[0])
    p2 = stage_parameters(*STAGES[1])
    tq1 = col["stage1.force"] * p1["rb_a"]
    tq2 = col["stage2.force"] * p2["rb_a"]
    fig, ax = plt.subplots(4, 1, figsize=(9, 12))
    ax[0].plot(t, col["motor.tau_el"], lw=0.6)
    ax[0].set(title="Motor air-gap torque (seed 000, Fig. 2)", xlabel="t [s]", ylabel="tau_el [N.m]")
    ax[1].plot(t, tq1, lw=0.4, label="assembled (libcosim)")
    if mono is not None:
        ax[1].plot(mono["time"], mono["stage[1].force"] * p1["rb_a"], lw=0.4, ls="--", color="k",
                   label="monolithic Drivetrain (fmpy)")
        ax[2].plot(mono["time"], mono["stage[2].force"] * p2["rb_a"], lw=0.4, ls="--", color="k",
                   label="monolithic Drivetrain (fmpy)")
        ax[1].legend(fontsize=7, loc="upper right")
    ax[1].set(title="Dynamic torque through stage 1, pinion side (Fig. 3)", xlabel="t [s]", ylabel="F rb_a [N.m]")
    ax[2].plot(t, tq2, lw=0.4, color="C1", label="assembled (libcosim)")
    if mono is not None:
        ax[2].legend(fontsize=7, loc="upper right")
    ax[2].set(title="Dynamic torque through stage 2, pinion side (Fig. 5)", xlabel="t [s]", ylabel="F rb_a [N.m]")
    # Spectrum of the stage 1 torque over the last half (near nominal speed).
    half = t >= t[-1] / 2
    x = tq1[half] - tq1[half].mean()
    dt = t[1] - t[0]
    spec = np.abs(np.fft.rfft(x * np.hanning(len(x)))) * 2 / (0.5 * len(x))
    f = np.fft.rfftfreq(len(x), dt)
    ax[3].semilogy(f, spec + 1e-9, lw=0.6)
    w_end = col["stage1.w_a"][-1]
    marks = [(60.0, "supply 60 Hz")]
    ratio = 1.0
    for j, (m, za, zb, b) in enumerate(STAGES, 1):
        marks.append((za * w_end / ratio / (2 * math.pi), f"mesh {j}"))
        ratio *= zb / za
    for j, fn in enumerate(natural_frequencies()[:8], 1):
        ax[3].axvline(fn, color="g", lw=0.6, ls=":")
        ax[3].text(fn, spec.max() / 30, f"f{j}", rotation=90, va="top", fontsize=7, color="g")
    for fm, label in marks:
        ax[3].axvline(fm, color="r", lw=0.6, ls="--")
        ax[3].text(fm, spec.max(), label, rotation=90, va="top", fontsize=7)
    ax[3].set(title=f"Amplitude spectrum of the stage 1 torque, t >= {t[-1] / 2:.2f} s (Fig. 4); red: mesh, green: natural",
              xlabel="f [Hz]",
              ylabel="amplitude [N.m]", xlim=(0, 1500))
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--stop", type=float, default=STOP_FULL, help="simulated time [s]")
    ap.add_argument("--step", type=float, default=DEFAULT_STEP, help="communication step [s]")
    ap.add_argument("--sample", type=float, default=1e-4, help="output interval [s]")
    ap.add_argument("--write-defaults", action="store_true", help="write the Drivetrain defaults and stop")
    a = ap.parse_args()
    if a.write_defaults:
        write_defaults()
        return
    print(f"[seed000] {a.stop} s at a communication step of {a.step} s in libcosim (SSP: out/seed000.ssp)")
    print("[seed000] natural frequencies (monolithic Drivetrain, wave shafts, mean mesh stiffness) [Hz]:",
          np.round(natural_frequencies()[:7], 1))
    write_ssd_ssv(DEFAULT_STEP, HERE)
    data = run(a.stop, a.step, a.sample)
    OUT.mkdir(exist_ok=True)
    header = "t," + ",".join(s[0] for s in SIGNALS)
    np.savetxt(OUT / "seed000_startup.csv", data, delimiter=",", header=header, comments="")
    t0 = time.time()
    mono = monolithic(a.stop, a.sample)
    print(f"[seed000] the same start-up as the monolithic Drivetrain (fmpy): {time.time() - t0:.1f} s wall")
    plot(data, OUT / "seed000_startup.png", mono)
    print("[seed000] wrote out/seed000_startup.csv, out/seed000_startup.png")


if __name__ == "__main__":
    main()
