"""Shared helpers for the fmpy harness. The FMUs are built by scripts/build-fmus first.

The harness runs in parallel (pytest-xdist, `scripts/test`: `-n 2 --dist loadgroup`):
* every FMU is extracted once into a cache keyed by its content (`extracted`, shared by the
  workers and by later sessions: out/.fmu-cache/<name>-<sha256>), its model description read
  once per process (`model_description`);
* `write_report` called on a worker writes that worker's rows to a partial file; the
  controller merges the workers' rows (sorted) into out/<name> at the end of the session;
* modules whose module fixtures are expensive or that share one file or resource run on one
  worker (XDIST_GROUPS)."""
import ctypes
import hashlib
import json
import math
import os
import pathlib
import re
import shutil
import tempfile
import time
import uuid
import zipfile

import fmpy
import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)

ROOT = pathlib.Path(__file__).resolve().parents[2]
GEARSTAGE = str(ROOT / "dist" / "GearStage.fmu")
FMU_CACHE = ROOT / "out" / ".fmu-cache"
REPORT_PARTS = ROOT / "out" / ".report-parts"

_digests = {}
_descriptions = {}


def _digest(fmu):
    """SHA-256 of an FMU file, remembered per (path, size, mtime)."""
    st = os.stat(fmu)
    key = (os.path.realpath(fmu), st.st_size, st.st_mtime_ns, st.st_ino)
    if key not in _digests:
        h = hashlib.sha256()
        with open(fmu, "rb") as f:
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
        _digests[key] = h.hexdigest()
    return _digests[key]


def extracted(fmu):
    """The directory of `fmu` extracted (all of it), one per FMU content: extracted once and
    shared by every test, worker and later session while the FMU's bytes stay the same
    (out/.fmu-cache/<name>-<sha256 prefix>). Read only: a test that changes files of an FMU
    extracts its own copy. A directory passed in is returned as is."""
    fmu = str(fmu)
    if os.path.isdir(fmu):
        return fmu
    digest = _digest(fmu)
    stem = pathlib.Path(fmu).stem
    target = FMU_CACHE / f"{stem}-{digest[:24]}"
    if (target / "modelDescription.xml").exists():
        return str(target)
    FMU_CACHE.mkdir(parents=True, exist_ok=True)
    tmp = pathlib.Path(tempfile.mkdtemp(prefix=f".{stem}-", dir=FMU_CACHE))
    with zipfile.ZipFile(fmu) as z:
        z.extractall(tmp)
    try:
        os.rename(tmp, target)  # atomic: another worker may have won the race
    except OSError:
        shutil.rmtree(tmp, ignore_errors=True)
    # Old extractions of the same model (other bytes), unused for an hour: removed.
    for old in FMU_CACHE.glob(f"{stem}-*"):
        if old != target and old.is_dir() and time.time() - old.stat().st_mtime > 3600:
            shutil.rmtree(old, ignore_errors=True)
    return str(target)


def model_description(fmu):
    """fmpy's read_model_description of `fmu`, read once per process and FMU content (the
    object is shared: read it, do not change it)."""
    fmu = str(fmu)
    key = fmu if os.path.isdir(fmu) else _digest(fmu)
    if key not in _descriptions:
        _descriptions[key] = read_model_description(fmu)
    return _descriptions[key]

# Seed 003 gear (the FMU defaults): base radii m*z*cos(20 deg)/2.
RB_A = 0.035 * math.cos(math.radians(20))
RB_B = 0.2125 * math.cos(math.radians(20))
J_A, J_B = 0.0011, 1.12
K_MEAN = 5.03e8
W_RATED = 1450 * 2 * math.pi / 60
TAU_RATED = 12e3 / W_RATED  # 12 kW at 1450 rpm on the pinion
M_RED = 1.0 / (RB_A**2 / J_A + RB_B**2 / J_B)

# A lightly loaded run with rattle (5 % of rated torque, 50 um of TE) for lifecycle checks.
LOADED = {
    "w_a_start": W_RATED,
    "startInEquilibrium": True,
    "flange_a.tau": TAU_RATED * 0.05,
    "flange_b.tau": -TAU_RATED * 0.05 * RB_B / RB_A,
    "te.amplitude[1]": 5e-5,
}


@pytest.fixture(scope="session")
def gearstage():
    if not os.path.exists(GEARSTAGE):
        pytest.fail("dist/GearStage.fmu missing: run scripts/build-fmus")
    return GEARSTAGE


def simulate(fmu, stop_time, step, start_values, outputs, **kw):
    """fmpy simulate_fmu with a fixed communication step; returns the structured array. The FMU
    runs from its shared extracted directory (`extracted`)."""
    kw.setdefault("model_description", model_description(fmu))
    return fmpy.simulate_fmu(
        extracted(fmu),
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
    """Scenario file tests/scenarios/<name>.txt (or a pathlib.Path) -> (stop_time, step, start_values)."""
    vals = {}
    path = name if isinstance(name, pathlib.Path) else ROOT / "tests" / "scenarios" / f"{name}.txt"
    for line in path.read_text().splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            k, v = (p.strip() for p in line.split("=", 1))
            vals[k] = float(v)
    stop, step = vals.pop("stop_time"), vals.pop("step")
    bools = {"startInEquilibrium", "mesh.noPulling", "bearings.flexible", "mesh.stiffnessFromGeometry", "tlmSlope",
             "sunFixed", "carrierFixed", "ringFixed", "equallySpaced"}
    ints = {"excitation", "mesh.stiffnessModel", "mesh.dampingModel", "backlash.seed", "z_a", "z_b", "shaftModel",
            "waveCells", "law", "polePairs", "coupling", "N", "planetType", "w_startMember", "z_s", "z_p", "z_p2", "z_r",
            "mesh.frictionModel", "friction.muModel"}
    ints |= {"type", "input"}
    # PlanetaryStage's mesh blocks: GearStage's mesh rows behind a prefix (sunMesh.mesh.stiffnessModel);
    # the Drivetrain's stage rows behind stage[i]. (its ring mesh blocks behind stage[i].ringMesh.).
    blocks = ("sunMesh.", "ringMesh.", "planetMesh.")

    def row(k):
        k = re.sub(r"^stage\[\d+\]\.", "", k)
        return next((k[len(b):] for b in blocks if k.startswith(b)), k)

    def is_int(k):
        # The TLM coupling choice of every flange: <flange>.coupling (flange_a, motor, ...).
        return row(k) in ints or k.endswith(".coupling") or k.endswith(".shaftModel")

    sv = {k: (bool(v) if row(k) in bools else int(v) if is_int(k) else v) for k, v in vals.items()}
    return stop, step, sv


def _render_report(name, title, intro, header, rows):
    out = ROOT / "out"
    out.mkdir(exist_ok=True)
    table = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    table += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    (out / name).write_text("\n".join([f"# {title}", "", *intro, "", *table]) + "\n")


def write_report(name, title, intro, header, rows):
    """out/<name>: a markdown page with a title, intro lines and a table (header, rows).

    On a pytest-xdist worker the rows are this worker's part (the module's tests are spread
    over the workers): they go to a partial file of this run and worker (written again with
    all the worker's rows each time), and the controller writes out/<name> with the rows of
    every worker, sorted, when the session ends (`pytest_sessionfinish`). Callers pass rows
    sorted by a unique key in their first cells, so the merged page is the serial run's."""
    worker, run = os.environ.get("PYTEST_XDIST_WORKER"), os.environ.get("PYTEST_XDIST_TESTRUNUID")
    if worker and run:
        part = REPORT_PARTS / run / name
        part.mkdir(parents=True, exist_ok=True)
        doc = {"title": title, "intro": list(intro), "header": list(header),
               "rows": [[str(c) for c in r] for r in rows]}
        tmp = part / f".{worker}.json"
        tmp.write_text(json.dumps(doc))
        os.replace(tmp, part / f"{worker}.json")
        return
    _render_report(name, title, intro, header, rows)


def merge_reports(run):
    """Writes every report of the xdist run `run` from its workers' partial files."""
    base = REPORT_PARTS / run
    if not base.is_dir():
        return
    for part in sorted(p for p in base.iterdir() if p.is_dir()):
        docs = [json.loads(f.read_text()) for f in sorted(part.glob("*.json"))]
        if docs:
            rows = sorted(r for d in docs for r in d["rows"])
            _render_report(part.name, docs[0]["title"], docs[0]["intro"], docs[0]["header"], rows)
    shutil.rmtree(base, ignore_errors=True)
    try:
        REPORT_PARTS.rmdir()
    except OSError:
        pass


class Harness:
    """One extracted FMU; makes instances whose log messages are collected."""

    def __init__(self, fmu):
        self.md = model_description(fmu)
        self.dir = extracted(fmu)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = []
        self._cb = fmi2CallbackFunctions()
        self._cb.logger = fmi2CallbackLoggerTYPE(self._log)
        libc = ctypes.CDLL(None)
        self._cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(libc.calloc)
        self._cb.freeMemory = fmi2CallbackFreeMemoryTYPE(libc.free)

    def _log(self, env, name, status, category, message):
        self.messages.append((status, category.decode(), message.decode()))

    def slave(self, name="gear", guid=None, logging=False):
        s = FMU2Slave(
            guid=guid or self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        s.instantiate(callbacks=self._cb, loggingOn=logging)
        return s

    def start(self, params=None, name="gear"):
        s = self.slave(name)
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        self.set(s, params or {})
        s.exitInitializationMode()
        return s

    def set(self, s, params):
        for k, v in params.items():
            if isinstance(v, bool):
                s.setBoolean([self.vr[k]], [v])
            elif isinstance(v, int):
                s.setInteger([self.vr[k]], [v])
            else:
                s.setReal([self.vr[k]], [v])

    def run(self, s, t0, n, h, names):
        out = []
        t = t0
        for _ in range(n):
            s.doStep(t, h)
            t += h
            out.append(s.getReal([self.vr[k] for k in names]))
        return np.array(out), t

    def last_error(self):
        errs = [m for m in self.messages if m[0] >= 3]
        return errs[-1][2] if errs else ""

    def last_warning_or_error(self):
        msgs = [m for m in self.messages if m[0] >= 1]
        return msgs[-1][2] if msgs else ""


def refused(fmu, params):
    """(status, last error message) of an instance given `params` in initialization mode:
    refused where a value is set (outside its declared range, not finite) or at
    fmi2ExitInitializationMode (which must fail)."""
    from fmpy.fmi1 import FMICallException

    hx = Harness(fmu)
    s = hx.slave()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    try:
        hx.set(s, params)
    except FMICallException as e:
        return e.status, hx.last_error()
    with pytest.raises(FMICallException) as e:
        s.exitInitializationMode()
    return e.value.status, hx.last_error()


# ----------------------------------------------------------------------------------------------
# pytest-xdist: groups, order, reports.

# Modules run whole on one worker (`--dist loadgroup`): expensive module fixtures that would be
# computed again on every worker the module is spread over, or one shared resource.
XDIST_GROUPS = {
    "test_analysis.py": "analysis",            # one Slave fixture; the dask sweep starts 2 workers
    "test_campaign.py": "campaign",            # the campaign binary and the fake FMU, built once
    "test_cosim_motor.py": "cosim_motor",      # pythonfmu FMUs and the reference run; its own out/ page
    "test_tlm_exactness.py": "tlm_exactness",  # the free-vibration runs of mode_runs
    "test_tlm_massless.py": "tlm_massless",    # the rotor FMUs, the 5e-6 s reference, the seed 000 sweep
    "test_seed000_tlm.py": "seed000_tlm",      # the TLM convergence runs of `differences`
    "test_win64.py": "win64",                  # one Wine prefix (target/wine-prefix), its first start
}


def pytest_configure(config):
    # The controller names the run, so that it and its workers find the partial reports.
    if not hasattr(config, "workerinput") and getattr(config.option, "numprocesses", None):
        if getattr(config.option, "testrunuid", "") is None:
            config.option.testrunuid = uuid.uuid4().hex


# The longest work first (`--no-loadscope-reorder` keeps this order): the groups and single
# tests that take longest are handed out at the start, the many short tests fill the workers'
# ends. Module name or module::test-name prefix -> rank (lower first); the rest keep their
# collection order after these. From --durations of a 2-worker run (scripts/test).
FIRST = [
    "test_dependencies.py::test_declared_dependencies_match_perturbation[Drivetrain]",
    "test_hostile_master.py::test_every_api_function_is_memcheck_clean[abuse-Drivetrain]",
    "test_fmu_package.py::test_clean_rebuild_gives_identical_fmus",  # group cargo_build
    "test_fmu_package.py::test_without_the_windows_linker",
    "test_campaign.py",
    "test_hostile_master.py::test_loading_and_unloading_1000_times_leaks_nothing[Drivetrain]",
    "test_tlm_massless.py",
    "test_tlm_exactness.py",
    "test_analysis.py",
    "test_win64.py",
    "test_fmu_package.py::test_two_builds_give_identical_bytes",
    "test_validate.py::test_fmpy_validate_reports_no_problem[Drivetrain]",
    "test_hostile_master.py::test_every_api_function_is_memcheck_clean[lifecycle-Drivetrain]",
    "test_seed000_tlm.py",
    "test_seed000_ssp.py",
    "test_robustness.py",
    "test_hostile_master.py",
    "test_matrix.py",
]


def _rank(item):
    name = item.path.name
    test = f"{name}::{item.name}"
    for i, key in enumerate(FIRST):
        if test.startswith(key) if "::" in key else name == key:
            return i
    return len(FIRST)


def pytest_collection_modifyitems(config, items):
    for item in items:
        group = XDIST_GROUPS.get(item.path.name)
        if group:
            item.add_marker(pytest.mark.xdist_group(group))
    if getattr(config.option, "numprocesses", None) or hasattr(config, "workerinput"):
        # stable: a module's tests keep their order
        items[:] = [it for _, it in sorted(enumerate(items), key=lambda p: (_rank(p[1]), p[0]))]


def pytest_sessionfinish(session, exitstatus):
    config = session.config
    if hasattr(config, "workerinput"):
        return
    run = getattr(config.option, "testrunuid", None)
    if getattr(config.option, "numprocesses", None) and run:
        merge_reports(run)
