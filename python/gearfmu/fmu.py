"""Thin driver of a packaged FMU through fmpy's FMU2Slave: instantiated once, reused for
every run with fmi2Reset. Times are passed as exact communication points by the caller.

`find_fmu` locates GearStage.fmu (or another model's FMU by its file name, e.g.
PlanetaryStage.fmu for a planetary case): an explicit path (the command's `--fmu`), else the
environment variable `GEARFMU_FMU`, else `dist/GearStage.fmu` of the source tree this package
runs from (a repository checkout or an editable install), else `./dist/GearStage.fmu`.
"""
from __future__ import annotations

import os
import pathlib
import shutil
import tempfile
from typing import Any, Mapping, Optional, Sequence, Union

PathLike = Union[str, "os.PathLike[str]"]

#: The environment variable naming the FMU (or a directory holding it).
ENV_FMU = "GEARFMU_FMU"
FMU_NAME = "GearStage.fmu"

_PKG = pathlib.Path(__file__).resolve().parent
#: The repository root when the package runs from its source tree (python/gearfmu), else None.
ROOT: Optional[pathlib.Path] = _PKG.parents[1] if _PKG.parent.name == "python" else None
#: dist/GearStage.fmu of the repository (kept for callers of earlier versions; it may not
#: exist: use `find_fmu()`).
GEARSTAGE = str((ROOT or pathlib.Path.cwd()) / "dist" / FMU_NAME)


class FmuNotFound(FileNotFoundError):
    """No FMU where `find_fmu` looked; the message says where and what to do."""


def _resolve(p: PathLike, name: str = FMU_NAME) -> Optional[pathlib.Path]:
    """`p` itself if it is a file, `p/<name>` if `p` is a directory holding one."""
    path = pathlib.Path(p).expanduser()
    if path.is_dir():
        path = path / name
    return path.resolve() if path.is_file() else None


def find_fmu(path: Optional[PathLike] = None, name: str = FMU_NAME) -> str:
    """The FMU to run (file name `name`, default GearStage.fmu), as an absolute path.

    `path` (a file, or a directory holding `name`) wins; without it the environment
    variable `GEARFMU_FMU` (same forms); without that `dist/<name>` of the repository
    the package runs from, then `dist/<name>` under the current directory. A path that
    is given (argument or variable) but does not exist is an error, not skipped. Raises
    `FmuNotFound` with the places tried."""
    if path is not None and str(path) != "":
        found = _resolve(path, name)
        if found is None:
            raise FmuNotFound(f"no FMU at {path!s} (--fmu takes {name} or a directory holding it)")
        return str(found)
    env = os.environ.get(ENV_FMU, "")
    if env:
        found = _resolve(env, name)
        if found is None:
            raise FmuNotFound(f"no FMU at {env} (from ${ENV_FMU}: {name} or a directory holding it)")
        return str(found)
    tried = []
    for d in ([ROOT / "dist"] if ROOT else []) + [pathlib.Path.cwd() / "dist"]:
        tried.append(str(d / name))
        found = _resolve(d, name)
        if found is not None:
            return str(found)
    raise FmuNotFound(
        f"no {name} found (tried {', '.join(dict.fromkeys(tried))}): pass --fmu PATH or set "
        f"${ENV_FMU} to the FMU (or its directory); in the gearfmu repository scripts/build-fmus "
        "builds it into dist/")


def model_description(fmu: PathLike) -> Any:
    """fmpy's `ModelDescription` of `fmu` (its `modelVariables` carry name, type, causality,
    variability, start, min and max)."""
    from fmpy import read_model_description

    return read_model_description(str(fmu))


class Slave:
    """One FMU instance. `start(values)` (re)initializes it at t = 0 with the given start
    values (parameters and inputs by name); `step_to(t)` advances it; `get(vrs)` reads Reals."""

    def __init__(self, fmu: Optional[PathLike] = None, name: str = "gearfmu") -> None:
        from fmpy import extract
        from fmpy.fmi2 import FMU2Slave

        self.fmu = find_fmu(fmu)
        self.md = model_description(self.fmu)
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
        self.values: dict = {}

    def vr(self, names: Sequence[str]) -> list:
        """Value references of the variables `names`."""
        return [self.vars[n].valueReference for n in names]

    def set(self, name: str, value: Any) -> None:
        """Sets one variable by name (parameters before start, inputs and tunables any time)."""
        v = self.vars[name]
        if v.type == "Boolean":
            self.slave.setBoolean([v.valueReference], [bool(value)])
        elif v.type in ("Integer", "Enumeration"):
            self.slave.setInteger([v.valueReference], [int(value)])
        else:
            self.slave.setReal([v.valueReference], [float(value)])
        self.values[name] = value

    def start(self, values: Mapping[str, Any]) -> None:
        """fmi2Reset (unless just instantiated), start values, initialization; t = 0."""
        if not self.fresh:
            self.slave.reset()
        self.fresh = False
        self.values = dict(values)
        by_type: dict = {"Real": ([], []), "Integer": ([], []), "Boolean": ([], [])}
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

    def step_to(self, t: float) -> None:
        """fmi2DoStep from the current time to `t`."""
        self.slave.doStep(currentCommunicationPoint=self.t, communicationStepSize=t - self.t)
        self.t = t

    def get(self, vrs: Sequence[int]) -> list:
        """Real values of the value references `vrs` (list)."""
        return self.slave.getReal(vrs)

    def get_int(self, vrs: Sequence[int]) -> list:
        """Integer values of the value references `vrs` (list)."""
        return self.slave.getInteger(vrs)

    def save(self) -> tuple:
        """(FMU state, time): fmi2GetFMUstate."""
        return self.slave.getFMUstate(), self.t

    def restore(self, saved: tuple) -> None:
        """Back to a state of `save()` (fmi2SetFMUstate) and its time."""
        self.slave.setFMUstate(saved[0])
        self.t = saved[1]

    def free_state(self, saved: tuple) -> None:
        """fmi2FreeFMUstate of a state of `save()`."""
        self.slave.freeFMUstate(saved[0])

    def close(self) -> None:
        """Terminates and frees the instance and removes its extracted files."""
        try:
            self.slave.terminate()
        except Exception:  # not initialized or already terminated
            pass
        self.slave.freeInstance()
        shutil.rmtree(self.dir, ignore_errors=True)


_CACHE: dict = {}


def cached_slave(fmu: Optional[PathLike] = None, name: str = FMU_NAME) -> Slave:
    """The process's instance of `fmu` (default: `find_fmu(None, name)`), one per process and
    FMU path: a Dask worker instantiates once and reuses it, with fmi2Reset between runs."""
    key = find_fmu(fmu, name)
    s = _CACHE.get(key)
    if s is None:
        s = _CACHE[key] = Slave(key, name="gearfmu-worker")
    return s
