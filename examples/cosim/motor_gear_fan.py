"""Users' motor model coupled to GearStage: a DC motor (pythonfmu) drives the pinion, a fan
load (pythonfmu) brakes the wheel. Run-up from rest through three masters:

* libcosim (libcosimpy) CosimExecution, fixed step, three slaves connected in Python;
* libcosim loading the same system from an SSP file (SystemStructure.ssd);
* an FMU container (fmu-manipulation-toolbox) of the three FMUs, run by fmpy.

Writes out/motor_gear_fan.csv and out/motor_gear_fan.png. Used by
tests/python/test_cosim_motor.py, which checks every master against the same system with
the motor and fan laws applied as torque inputs through fmpy."""
import pathlib
import subprocess
import sys
import tempfile

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "python"))
from conftest import GEARSTAGE  # noqa: E402
from masters import build_container, initial_values, open_slave, quiet_libcosim, write_ssp  # noqa: E402

FMU_DIR = ROOT / "out" / "fmus"
STOP, STEP = 0.3, 1e-4
# Motor: tau = k_t*(V - k_e*w)/R; fan: tau = -c*w*|w| (defaults of the pythonfmu scripts).
MOTOR = {"V": 48.0, "R": 0.5, "k_t": 0.5, "k_e": 0.5}
FAN = {"c": 0.05}
GEAR = {"mesh.d_gap": 20.0}  # seed 003 gear, default TE and backlash, from rest
# Connections: output (element, variable) -> input (element, variable). No sign changes.
CONNECTIONS = [
    ("motor", "flange.tau", "gear", "flange_a.tau"),
    ("gear", "flange_a.w", "motor", "flange.w"),
    ("gear", "flange_a.phi", "motor", "flange.phi"),
    ("fan", "flange.tau", "gear", "flange_b.tau"),
    ("gear", "flange_b.w", "fan", "flange.w"),
]
OUTPUTS = ["flange_a.w", "flange_b.w", "mesh.force", "mesh.contact", "flange_a.tau", "flange_b.tau"]


def motor_law(w):
    return MOTOR["k_t"] * (MOTOR["V"] - MOTOR["k_e"] * w) / MOTOR["R"]


def fan_law(w):
    return -FAN["c"] * w * abs(w)


def build_python_fmus():
    """pythonfmu build of examples/cosim/{DCMotor,FanLoad}.py into out/fmus/."""
    FMU_DIR.mkdir(parents=True, exist_ok=True)
    exe = str(pathlib.Path(sys.executable).with_name("pythonfmu"))
    for name in ("DCMotor", "FanLoad"):
        src = ROOT / "examples" / "cosim" / f"{name}.py"
        fmu = FMU_DIR / f"{name}.fmu"
        if not fmu.exists() or fmu.stat().st_mtime < src.stat().st_mtime:
            subprocess.run([exe, "build", "-f", str(src), "-d", str(FMU_DIR), "--no-external-tool"], check=True, capture_output=True)
    return {"motor": FMU_DIR / "DCMotor.fmu", "gear": pathlib.Path(GEARSTAGE), "fan": FMU_DIR / "FanLoad.fmu"}


def _vars(fmu):
    from fmpy import read_model_description

    return {v.name: v for v in read_model_description(str(fmu)).modelVariables}


def _run_execution(ex, index, fmus, progress):
    from libcosimpy.CosimObserver import CosimObserver

    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    gv = _vars(fmus["gear"])
    for name, params in (("motor", MOTOR), ("fan", FAN), ("gear", GEAR)):
        initial_values(ex, index[name], _vars(fmus[name]), params)
    vrs = [gv[n].valueReference for n in OUTPUTS if gv[n].type == "Real"]
    int_vrs = [gv["mesh.contact"].valueReference]
    rows = []
    n = int(round(STOP / STEP))
    for i in range(n):
        assert ex.step(), "libcosim step failed"
        real = obs.last_real_values(index["gear"], vrs)
        contact = obs.last_integer_values(index["gear"], int_vrs)[0]
        rows.append([real[0], real[1], real[2], contact, real[3], real[4]])
        if progress and (i + 1) % (n // 5) == 0:
            print(f"  {100 * (i + 1) / n:5.1f} %", flush=True)
    return np.array(rows)


def run_libcosim(fmus, progress=False):
    quiet_libcosim()
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimSlave import CosimLocalSlave

    ex = CosimExecution.from_step_size(step_size=int(round(STEP * 1e9)))
    index = {name: ex.add_local_slave(CosimLocalSlave(fmu_path=str(f), instance_name=name)) for name, f in fmus.items()}
    var = {name: _vars(f) for name, f in fmus.items()}
    for a, av, b, bv in CONNECTIONS:
        ex.connect_real_variables(index[a], var[a][av].valueReference, index[b], var[b][bv].valueReference)
    return _run_execution(ex, index, fmus, progress)


def run_libcosim_ssp(fmus, progress=False):
    quiet_libcosim()
    from libcosimpy.CosimExecution import CosimExecution

    comps = {}
    for name, f in fmus.items():
        v = _vars(f)
        comps[name] = (f, [(n, x.causality) for n, x in v.items() if x.causality in ("input", "output") and x.type == "Real"])
    tmp = pathlib.Path(tempfile.mkdtemp(prefix="ssp-"))
    ssp = write_ssp(tmp / "drivetrain.ssp", comps, CONNECTIONS, STEP, STOP)
    ex = CosimExecution.from_ssp_file(str(ssp), step_size=int(round(STEP * 1e9)))
    index = {name: ex.slave_index_from_instance_name(name) for name in fmus}
    return _run_execution(ex, index, fmus, progress)


def run_container(fmus):
    import fmpy

    names = {k: pathlib.Path(f).name for k, f in fmus.items()}
    starts = [(names["motor"], k, v) for k, v in MOTOR.items()] + [(names["fan"], k, v) for k, v in FAN.items()]
    starts += [(names["gear"], k, v) for k, v in GEAR.items()]
    links = [(names[a], av, names[b], bv) for a, av, b, bv in CONNECTIONS]
    # The speeds are linked to the motor and the fan, so expose them explicitly.
    outs = ["flange_a.w", "flange_b.w", "mesh.force", "mesh.contact"]
    exposed = [(names["gear"], o, "gear." + o) for o in outs]
    cont = build_container(list(fmus.values()), "MotorGearFan", STEP, starts, links, outputs=exposed)
    r = fmpy.simulate_fmu(str(cont), stop_time=STOP, output_interval=STEP, step_size=STEP, output=[e[2] for e in exposed])
    pick = {o: "gear." + o for o in outs}
    return np.column_stack([r[pick[o]] for o in outs])[1:]


def run_reference():
    """GearStage alone in fmpy, the motor and fan laws applied as torque inputs with the same
    coupling as the fixed-step masters: every FMU steps with the inputs transferred after the
    previous step, and the pythonfmu FMUs compute their torque in doStep from the speed they
    were given, so the torque applied over step k comes from the speeds at t_(k-1)."""
    s, _, vr = open_slave(GEARSTAGE, "ref")
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for k, v in GEAR.items():
        s.setReal([vr[k]], [v])
    s.exitInitializationMode()
    w_a, w_b = s.getReal([vr["flange_a.w"], vr["flange_b.w"]])
    prev = (w_a, w_b)
    rows = []
    t = 0.0
    for i in range(int(round(STOP / STEP))):
        tau_a, tau_b = motor_law(prev[0]), fan_law(prev[1])
        s.setReal([vr["flange_a.tau"], vr["flange_b.tau"]], [tau_a, tau_b])
        prev = (w_a, w_b)
        s.doStep(t, STEP)
        t = (i + 1) * STEP
        w_a, w_b, f = s.getReal([vr["flange_a.w"], vr["flange_b.w"], vr["mesh.force"]])
        contact = s.getInteger([vr["mesh.contact"]])[0]
        rows.append([w_a, w_b, f, contact, tau_a, tau_b])
    s.terminate()
    s.freeInstance()
    return np.array(rows)


def main():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fmus = build_python_fmus()
    print(f"DC motor (pythonfmu) -> GearStage -> fan (pythonfmu), run-up from rest, {STOP} s at {STEP} s, libcosim")
    r = run_libcosim(fmus, progress=True)
    t = np.arange(1, len(r) + 1) * STEP
    out = ROOT / "out"
    names = ["time"] + OUTPUTS
    np.savetxt(out / "motor_gear_fan.csv", np.column_stack([t, r]), delimiter=",", header=",".join(names), comments="", fmt="%.12g")
    fig, ax = plt.subplots(3, 1, sharex=True, figsize=(9, 7))
    ax[0].plot(t, r[:, 0], label="pinion (motor) speed")
    ax[0].plot(t, r[:, 1] * 85 / 14, "--", label="wheel speed x 85/14")
    ax[0].set_ylabel("rad/s")
    ax[0].legend()
    ax[0].set_title("DC motor + GearStage + fan (libcosim, fixed step 1e-4 s)")
    ax[1].plot(t, r[:, 2], lw=0.7)
    ax[1].set_ylabel("mesh force [N]")
    ax[2].step(t, r[:, 3], where="post", lw=0.7)
    ax[2].set_yticks([-1, 0, 1], ["back", "gap", "drive"])
    ax[2].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(out / "motor_gear_fan.png", dpi=110)
    print(f"final pinion speed {r[-1, 0]:.3f} rad/s (motor no-load speed {MOTOR['V'] / MOTOR['k_e']:.0f} rad/s)")
    print(f"wrote {out / 'motor_gear_fan.csv'} and {out / 'motor_gear_fan.png'}")


if __name__ == "__main__":
    main()
