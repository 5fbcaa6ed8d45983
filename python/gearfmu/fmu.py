"""Thin driver of a packaged FMU through fmpy's FMU2Slave: instantiated once, reused for
every run with fmi2Reset. Times are passed as exact communication points by the caller."""
import pathlib
import shutil
import tempfile

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[2]
GEARSTAGE = str(ROOT / "dist" / "GearStage.fmu")


class Slave:
    """One FMU instance. `start(values)` (re)initializes it at t = 0 with the given start
    values (parameters and inputs by name); `step_to(t)` advances it; `get(names)` reads Reals."""

    def __init__(self, fmu=GEARSTAGE, name="gearfmu"):
        self.fmu = str(fmu)
        self.md = read_model_description(self.fmu)
        self.dir = extract(self.fmu, unzipdir=tempfile.mkdtemp(prefix="gearfmu_"))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.slave = FMU2Slave(
            guid=self.md.guid,
            unzipDirectory=self.dir,
            modelIdentifier=self.md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.slave.instantiate()
        self.fresh = True
        self.t = 0.0
        self.values = {}

    def vr(self, names):
        return [self.vars[n].valueReference for n in names]

    def set(self, name, value):
        """Sets one variable by name (parameters before start, inputs and tunables any time)."""
        v = self.vars[name]
        if v.type == "Boolean":
            self.slave.setBoolean([v.valueReference], [bool(value)])
        elif v.type in ("Integer", "Enumeration"):
            self.slave.setInteger([v.valueReference], [int(value)])
        else:
            self.slave.setReal([v.valueReference], [float(value)])
        self.values[name] = value

    def start(self, values):
        """fmi2Reset (unless just instantiated), start values, initialization; t = 0."""
        if not self.fresh:
            self.slave.reset()
        self.fresh = False
        self.values = dict(values)
        by_type = {"Real": ([], []), "Integer": ([], []), "Boolean": ([], [])}
        for k, x in values.items():
            v = self.vars[k]
            t = "Integer" if v.type == "Enumeration" else v.type
            by_type[t][0].append(v.valueReference)
            by_type[t][1].append(x)
        r, i, b = by_type["Real"], by_type["Integer"], by_type["Boolean"]
        if r[0]:
            self.slave.setReal(r[0], [float(x) for x in r[1]])
        if i[0]:
            self.slave.setInteger(i[0], [int(x) for x in i[1]])
        if b[0]:
            self.slave.setBoolean(b[0], [bool(x) for x in b[1]])
        self.slave.setupExperiment(startTime=0.0)
        self.slave.enterInitializationMode()
        self.slave.exitInitializationMode()
        self.t = 0.0

    def step_to(self, t):
        """fmi2DoStep from the current time to `t`."""
        self.slave.doStep(currentCommunicationPoint=self.t, communicationStepSize=t - self.t)
        self.t = t

    def get(self, vrs):
        """Real values of the value references `vrs` (list)."""
        return self.slave.getReal(vrs)

    def get_int(self, vrs):
        return self.slave.getInteger(vrs)

    def save(self):
        """(FMU state, time): fmi2GetFMUstate."""
        return self.slave.getFMUstate(), self.t

    def restore(self, saved):
        self.slave.setFMUstate(saved[0])
        self.t = saved[1]

    def free_state(self, saved):
        self.slave.freeFMUstate(saved[0])

    def close(self):
        try:
            self.slave.terminate()
        except Exception:  # not initialized or already terminated
            pass
        self.slave.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


_CACHE = {}


def cached_slave(fmu=GEARSTAGE):
    """The process's instance of `fmu` (one per process and FMU path: a Dask worker
    instantiates once and reuses it, with fmi2Reset between runs)."""
    s = _CACHE.get(fmu)
    if s is None:
        s = _CACHE[fmu] = Slave(fmu, name="gearfmu-worker")
    return s
