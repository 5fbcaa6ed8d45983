"""The FMI masters of the cross-master matrix, each running the same scenario on one FMU and
returning the outputs at every communication point. Each run records the FMU's call
sequence through the GEARFMU_CALL_LOG trace of the FMI layer.

Model Exchange (ME_SCENARIOS, ME_MASTERS): the scenarios of the matrix that are ODEs with
events (no wave shafts, no TLM ports) and the Drivetrain start-up with massless shafts, run
in Model Exchange by fmpy (simulate_fmu with CVODE) and by the Rust `fmi` crate's ME import
with a DOPRI5 loop of its own (examples/fmi_crate_me.rs); each master runs at a relative
tolerance given to it, so the test can estimate each run's error from a tighter run."""
import contextlib
import os
import pathlib
import subprocess
import tempfile
import zipfile

import fmpy
import numpy as np
from conftest import ROOT, extracted, model_description, read_scenario
from fmpy.fmi2 import FMU2Slave

# Scenario per FMU of dist/ (an FMU without one fails the matrix test).
SCENARIOS = {
    "GearStage": ["seed003_rated", "rect_rattle", "bearings_rattle", "random_backlash", "gear_tlm",
                  "friction_sliding", "friction_rattle"],
    "Shaft": ["shaft_wave", "shaft_massless", "shaft_tlm_wave", "shaft_tlm_massless"],
    "InductionMotor": ["motor_start", "motor_tlm"],
    "Load": ["load_ramp", "load_fan", "load_tlm"],
    "Drivetrain": ["drivetrain_startup", "drivetrain_tlm", "drivetrain_planetary_losses"],
    "PlanetaryStage": ["planetary_rattle", "planetary_tlm", "planetary_loaded"],
}
# Outputs compared across masters, per FMU.
OUTPUTS = {
    "GearStage": ["flange_a.phi", "flange_b.phi", "flange_a.w", "flange_b.w", "mesh.delta", "mesh.force", "mesh.k", "energy.stored"],
    "Shaft": ["flange_a.tau", "flange_b.tau", "tau_mid", "twist", "energy.stored", "energy.input"],
    "InductionMotor": ["flange.phi", "flange.w", "flange.a", "tau_el", "i_s", "slip"],
    "Load": ["flange.phi", "flange.w", "flange.a", "tau_load"],
    "Drivetrain": ["motor.w", "motor.tau_el", "stage[1].force", "stage[2].force", "shaft[1].tau_a", "shaft[5].tau_b", "load.w"],
    "PlanetaryStage": ["sun.phi", "carrier.phi", "sun.w", "carrier.w", "ring.tau_support", "sunMesh.force[1]",
                       "sunMesh.force[2]", "ringMesh.force[3]", "sunMesh.x[1]", "planet.loadSharing[2]", "energy.stored"],
}
# Outputs compared in the TLM scenarios (transmission-line ports, coupling = 2), added to
# those of OUTPUTS: the waves, slopes and impedances the Shaft gives, the torque a TLM flange
# applies (tau_line). A scenario's inputs are told apart by their causality (masters.split),
# so the TLM inputs <flange>.c, .c_rate, .Zc are set like the torque inputs <flange>.tau.
TLM_OUTPUTS = {
    "gear_tlm": ["flange_a.tau_line", "flange_b.tau_line"],
    "shaft_tlm_wave": ["flange_a.c", "flange_a.c_rate", "flange_a.Zc", "flange_b.c", "flange_b.c_rate", "flange_b.Zc"],
    # tlmSlope = false: c_rate is 0 (checked by the TLM scenario test), not compared.
    "shaft_tlm_massless": ["flange_a.c", "flange_a.Zc", "flange_b.c", "flange_b.Zc"],
    "motor_tlm": ["flange.tau_line"],
    "load_tlm": ["flange.tau_line"],
    "drivetrain_tlm": ["motor.tau_line", "load.tau_line"],
    "planetary_tlm": ["sun.tau_line", "carrier.tau_line"],
}
INPUT_SUFFIX = ".tau"


# The mesh-loss scenarios compare the loss outputs too.
LOSS_OUTPUTS = {s: ["loss.power", "loss.energy", "mesh.friction"] for s in ["friction_sliding", "friction_rattle"]}
LOSS_OUTPUTS["drivetrain_planetary_losses"] = ["loss.power", "loss.energy", "stage[1].loss.power",
                                               "stage[1].mesh.friction", "stage[2].loss.power"]


def outputs_for(fmu_stem, scenario):
    """The outputs the matrix compares for `scenario` on the FMU `fmu_stem`."""
    return OUTPUTS[fmu_stem] + TLM_OUTPUTS.get(scenario, []) + LOSS_OUTPUTS.get(scenario, [])


@contextlib.contextmanager
def call_log():
    """Sets GEARFMU_CALL_LOG for FMUs instantiated inside; yields the list of calls after."""
    fd, path = tempfile.mkstemp(suffix=".calls")
    os.close(fd)
    old = os.environ.get("GEARFMU_CALL_LOG")
    os.environ["GEARFMU_CALL_LOG"] = path
    calls = []
    try:
        yield calls
    finally:
        if old is None:
            del os.environ["GEARFMU_CALL_LOG"]
        else:
            os.environ["GEARFMU_CALL_LOG"] = old
        calls.extend(line.split("\t") for line in pathlib.Path(path).read_text().splitlines())
        os.unlink(path)


def open_slave(fmu, name):
    """An instantiated fmpy FMU2Slave of `fmu`, with its model description and value references."""
    md = model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=extracted(fmu), modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    s.instantiate()
    return s, md, vr


def split(sv, md):
    """Scenario start values -> (parameters, inputs)."""
    causality = {v.name: v.causality for v in md.modelVariables}
    params = {k: v for k, v in sv.items() if causality[k] != "input"}
    inputs = {k: v for k, v in sv.items() if causality[k] == "input"}
    return params, inputs


def setter(slave, md):
    vars_ = {v.name: v for v in md.modelVariables}

    def set_(name, value):
        v = vars_[name]
        if v.type == "Boolean":
            slave.setBoolean([v.valueReference], [bool(value)])
        elif v.type in ("Integer", "Enumeration"):
            slave.setInteger([v.valueReference], [int(value)])
        else:
            slave.setReal([v.valueReference], [float(value)])

    return set_


# Every runner returns the outputs at t = step, 2*step, ..., stop (one row each).


def run_fmpy_simulate(fmu, scenario, names):
    stop, step, sv = read_scenario(scenario)
    r = fmpy.simulate_fmu(extracted(fmu), stop_time=stop, output_interval=step, step_size=step, start_values=sv,
                          output=names, model_description=model_description(fmu))
    return np.column_stack([r[n] for n in names])[1:]


_REFERENCES = {}


def reference_run(fmu, scenario, names):
    """run_fmpy_simulate as the reference the matrix compares every master with: run once per
    process for one FMU content, scenario (its values, not its file name) and outputs, and
    returned as a copy (the run is deterministic; the masters' own runs, "fmpy simulate_fmu"
    included, are never taken from here)."""
    stop, step, sv = read_scenario(scenario)
    key = (extracted(fmu), stop, step, tuple(sorted(sv.items())), tuple(names))
    if key not in _REFERENCES:
        _REFERENCES[key] = run_fmpy_simulate(fmu, scenario, names)
    return _REFERENCES[key].copy()


def run_fmpy_slave(fmu, scenario, names):
    """Hand-written loop on fmpy's FMU2Slave: inputs set before fmi2EnterInitializationMode,
    outputs read in initialization mode, then a fixed-step loop."""
    stop, step, sv = read_scenario(scenario)
    s, md, vr = open_slave(fmu, "fmpy-slave")
    params, inputs = split(sv, md)
    set_ = setter(s, md)
    s.setupExperiment(startTime=0.0, stopTime=stop)
    for k, v in inputs.items():
        set_(k, v)
    s.enterInitializationMode()
    for k, v in params.items():
        set_(k, v)
    in_init = s.getReal([vr[n] for n in names])  # fmi2GetReal in initialization mode
    s.exitInitializationMode()
    assert s.getReal([vr[n] for n in names]) == in_init, "outputs read in initialization mode must equal those after it"
    rows = []
    n = int(round(stop / step))
    for i in range(n):
        s.doStep(i * step, step)
        rows.append(s.getReal([vr[n] for n in names]))
    s.terminate()
    s.freeInstance()
    return np.array(rows)


def quiet_libcosim():
    """libcosim logs every FMI call at trace level by default; keep warnings and errors."""
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level

    log_output_level(CosimLogLevel.WARNING)


def run_libcosim(fmu, scenario, names):
    quiet_libcosim()
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    stop, step, sv = read_scenario(scenario)
    md = model_description(fmu)
    vars_ = {v.name: v for v in md.modelVariables}
    ex = CosimExecution.from_step_size(step_size=int(round(step * 1e9)))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    idx = ex.add_local_slave(CosimLocalSlave(fmu_path=str(fmu), instance_name="libcosim"))
    initial_values(ex, idx, vars_, sv)
    vrs = [vars_[n].valueReference for n in names]
    rows = []
    for _ in range(int(round(stop / step))):
        assert ex.step(), "libcosim step failed"
        rows.append(obs.last_real_values(idx, vrs))
    return np.array(rows)


def initial_values(ex, idx, vars_, sv):
    for k, v in sv.items():
        var = vars_[k]
        if var.type == "Boolean":
            ex.boolean_initial_value(idx, var.valueReference, bool(v))
        elif var.type in ("Integer", "Enumeration"):
            ex.integer_initial_value(idx, var.valueReference, int(v))
        else:
            ex.real_initial_value(idx, var.valueReference, float(v))


def build_container(fmus, name, step, start_values, links=(), outputs=(), outdir=None):
    """An FMU container (fmu-manipulation-toolbox) of `fmus` with parameters baked in as
    start values; unconnected inputs and outputs are exposed under their own names."""
    from fmu_manipulation_toolbox.container import FMUContainer

    outdir = pathlib.Path(outdir or tempfile.mkdtemp(prefix="container-"))
    for f in fmus:
        target = outdir / pathlib.Path(f).name
        if not target.exists():
            target.write_bytes(pathlib.Path(f).read_bytes())
    c = FMUContainer(name, outdir, fmi_version=2)
    for f in fmus:
        c.get_fmu(pathlib.Path(f).name)
    for fmu_name, port, value in start_values:
        c.add_start_value(fmu_name, port, str(value))
    for link in links:
        c.add_link(*link)
    for fmu_name, port, exposed in outputs:
        c.add_output(fmu_name, port, exposed)
    c.add_implicit_rule(auto_input=True, auto_output=True, auto_link=False)
    c.make_fmu(f"{name}.fmu", step_size=step)
    return outdir / f"{name}.fmu"


def run_container(fmu, scenario, names):
    stop, step, sv = read_scenario(scenario)
    md = model_description(fmu)
    params, inputs = split(sv, md)
    base = pathlib.Path(fmu).name
    cont = build_container([fmu], "Container" + md.modelName, step, [(base, k, int(v) if isinstance(v, bool) else v) for k, v in params.items()])
    r = fmpy.simulate_fmu(str(cont), stop_time=stop, output_interval=step, step_size=step, start_values=inputs, output=names)
    return np.column_stack([r[n] for n in names])[1:]


def run_fmi_crate(fmu, scenario, names):
    # GEARFMU_FMI_CRATE_RUN: a built examples/fmi_crate_run binary to run instead of cargo
    # (e.g. target/release/examples/fmi_crate_run, when another build must not be disturbed).
    exe = os.environ.get("GEARFMU_FMI_CRATE_RUN")
    cmd = [exe] if exe else ["cargo", "run", "--quiet", "--release", "--example", "fmi_crate_run", "--"]
    with tempfile.NamedTemporaryFile(suffix=".csv") as out:
        subprocess.run(
            [*cmd, str(fmu), str(ROOT / "tests" / "scenarios" / f"{scenario}.txt"), out.name, *names],
            cwd=ROOT, check=True, env=dict(os.environ),
        )
        data = np.loadtxt(out.name, delimiter=",", ndmin=2)
    return data[1:, 1:]


# Model Exchange -------------------------------------------------------------------------------

# The ME-capable scenarios of SCENARIOS (all but the wave shafts and the TLM ports, which
# Model Exchange refuses by design) and the Drivetrain's start-up with massless shafts.
ME_SCENARIOS = {
    "GearStage": ["seed003_rated", "rect_rattle", "bearings_rattle", "random_backlash"],
    "Shaft": ["shaft_massless"],
    "InductionMotor": ["motor_start"],
    "Load": ["load_ramp", "load_fan"],
    "Drivetrain": ["drivetrain_massless"],
    "PlanetaryStage": ["planetary_rattle", "planetary_loaded"],
}


def me_refused(fmu, scenario):
    """Whether the FMU refuses the scenario in Model Exchange (fmi2ExitInitializationMode returns
    fmi2Error, as for wave shafts and TLM couplings, set or by default): asked of the FMU."""
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Model

    _, _, sv = read_scenario(scenario)
    md = model_description(fmu)
    m = FMU2Model(guid=md.guid, unzipDirectory=extracted(fmu), modelIdentifier=md.modelExchange.modelIdentifier,
                  instanceName="me-refused")
    m.instantiate()
    try:
        m.setupExperiment(startTime=0.0)
        m.enterInitializationMode()
        set_ = setter(m, md)
        for k, v in sv.items():
            set_(k, v)
        try:
            m.exitInitializationMode()
            return False
        except FMICallException:
            return True
    finally:
        m.freeInstance()


def on_grid(times, values, stop, step):
    """The rows at t = step, 2 step, ..., stop of an ME result that also has rows at events
    (the last row of each communication time: after the event iteration there)."""
    n = int(round(stop / step))
    out = np.empty((n, values.shape[1]))
    for i in range(n):
        k = np.nonzero(np.abs(times - (i + 1) * step) <= 1e-9 * step)[0]
        assert len(k), f"no output row at t = {(i + 1) * step}"
        out[i] = values[k[-1]]
    return out


def run_fmpy_me(fmu, scenario, names, rtol):
    """fmpy.simulate_fmu in Model Exchange with CVODE at relative tolerance `rtol` (fmpy's
    absolute tolerance: rtol times each state's nominal)."""
    stop, step, sv = read_scenario(scenario)
    r = fmpy.simulate_fmu(extracted(fmu), fmi_type="ModelExchange", solver="CVode", relative_tolerance=rtol,
                          stop_time=stop, output_interval=step, start_values=sv, output=names,
                          model_description=model_description(fmu))
    return on_grid(r["time"], np.column_stack([r[n] for n in names]), stop, step)


def run_fmi_crate_me(fmu, scenario, names, rtol):
    """The Rust `fmi` crate's Model Exchange import (instantiate_me) with the DOPRI5 loop of
    examples/fmi_crate_me.rs at relative tolerance `rtol`."""
    exe = os.environ.get("GEARFMU_FMI_CRATE_ME")
    cmd = [exe] if exe else ["cargo", "run", "--quiet", "--release", "--example", "fmi_crate_me", "--"]
    with tempfile.NamedTemporaryFile(suffix=".csv") as out:
        subprocess.run(
            [*cmd, str(fmu), str(ROOT / "tests" / "scenarios" / f"{scenario}.txt"), out.name, repr(rtol), *names],
            cwd=ROOT, check=True, env=dict(os.environ), capture_output=True,
        )
        data = np.loadtxt(out.name, delimiter=",", ndmin=2)
    return data[1:, 1:]


ME_MASTERS = {
    "fmpy simulate_fmu ME": (run_fmpy_me, "fmpy's Model Exchange driver, CVODE (BDF) with its root finding"),
    "fmi crate ME (Rust)": (run_fmi_crate_me, "fmi 0.8 instantiate_me, DOPRI5 loop with bisection on the dense output"),
}

MASTERS = {
    "fmpy simulate_fmu": (run_fmpy_simulate, "fmpy's fixed-step CS driver; inputs from start values"),
    "fmpy FMU2Slave": (run_fmpy_slave, "hand loop: inputs before EnterInitializationMode, GetReal in init mode"),
    "libcosim CosimExecution": (run_libcosim, "fixed-step algorithm (libcosimpy), initial values via the execution"),
    "FMU container in fmpy": (run_container, "fmu-manipulation-toolbox container (fixed step) run by fmpy"),
    "fmi crate (Rust)": (run_fmi_crate, "fmi 0.8 Rust master, fixed step"),
}


def write_ssp(path, components, connections, step, stop):
    """A minimal SSP (SystemStructure.ssd + resources/*.fmu): `components` maps element
    name -> (fmu path, [(connector, kind)])."""
    ssd = ['<?xml version="1.0" encoding="UTF-8"?>',
           '<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" '
           'xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="gearfmu">',
           '  <ssd:System name="drivetrain">', "    <ssd:Elements>"]
    for name, (fmu, connectors) in components.items():
        ssd.append(f'      <ssd:Component name="{name}" type="application/x-fmu-sharedlibrary" source="resources/{pathlib.Path(fmu).name}">')
        ssd.append("        <ssd:Connectors>")
        for conn, kind in connectors:
            ssd.append(f'          <ssd:Connector name="{conn}" kind="{kind}"><ssc:Real/></ssd:Connector>')
        ssd.append("        </ssd:Connectors>")
        ssd.append("      </ssd:Component>")
    ssd.append("    </ssd:Elements>")
    ssd.append("    <ssd:Connections>")
    for a, ac, b, bc in connections:
        ssd.append(f'      <ssd:Connection startElement="{a}" startConnector="{ac}" endElement="{b}" endConnector="{bc}"/>')
    ssd += ["    </ssd:Connections>", "  </ssd:System>",
            f'  <ssd:DefaultExperiment startTime="0.0" stopTime="{stop}"/>', "</ssd:SystemStructureDescription>"]
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("SystemStructure.ssd", "\n".join(ssd) + "\n")
        for name, (fmu, _) in components.items():
            z.write(fmu, f"resources/{pathlib.Path(fmu).name}")
    return path


def call_features(calls):
    """What a call sequence does that the standard allows and a master may or may not do."""
    names = [c[1] for c in calls if len(c) > 1]
    feats = []
    if "fmi2EnterInitializationMode" in names:
        i = names.index("fmi2EnterInitializationMode")
        if any(n.startswith("fmi2Set") for n in names[:i]):
            feats.append("sets values before EnterInitializationMode")
        j = names.index("fmi2ExitInitializationMode") if "fmi2ExitInitializationMode" in names else len(names)
        if any(n.startswith("fmi2Get") for n in names[i:j]):
            feats.append("reads outputs in initialization mode")
    for n, label in (("fmi2SetDebugLogging", "switches debug logging"), ("fmi2Reset", "resets"), ("fmi2Terminate", "terminates"), ("fmi2FreeInstance", "frees")):
        if n in names:
            feats.append(label)
    return feats


def compress_calls(calls):
    """Call names with runs of the same call folded: ['fmi2DoStep x1000', ...]."""
    out = []
    for c in calls:
        name = c[1] if len(c) > 1 else c[0]
        if out and out[-1][0] == name:
            out[-1][1] += 1
        else:
            out.append([name, 1])
    return [f"{n} x{k}" if k > 1 else n for n, k in out]
