"""FMI 3.0 runs of the scenarios of the cross-master matrix on dist/fmi3/<Model>.fmu, each doing
the same work as its FMI 2.0 counterpart in masters.py, so that the two can be compared value
for value.

Names: the scenarios and the compared outputs use the FMI 2.0 names. In FMI 3.0 indexed
scalars of one kind are one array variable (`te.amplitude[1]` -> element 0 of `te.amplitude`
with `<Dimension start="8"/>`; the Drivetrain's stage rows `stage[2].mesh.k_cos[3]` -> the
element (1, 2), row-major, of `stage.mesh.k_cos` with two dimensions); `Fmi3Names` maps an
FMI 2.0 name to (FMI 3.0 variable, flat element index) and checks the map against both model
descriptions (same start value, and the FMI 2.0 value reference of an array's first element is
the array's FMI 3.0 value reference). FMI 3.0 sets an array whole: an array the scenario sets
in part is set with its FMI 3.0 start values in the other elements (the values the FMI 2.0 run
leaves at their starts). Integer choices are Enumerations (fmi3SetInt64), other Integers Int32,
Booleans Python bools.

* run_fmpy3_slave: fmpy's FMU3Slave by hand, the sequence of masters.run_fmpy_slave (inputs
  set in the Instantiated state, parameters in Initialization Mode, the outputs read in
  Initialization Mode and after it, a fixed-step fmi3DoStep loop; no tolerance given, the stop
  time given, as the FMI 2.0 loop's fmi2SetupExperiment).
* run_fmpy3_me: fmpy.simulate_fmu in Model Exchange (CVODE) on the FMI 3.0 FMU, as
  masters.run_fmpy_me on the FMI 2.0 one."""
import math
import os
import pathlib
import re

import fmpy
import numpy as np
from conftest import ROOT, extracted, model_description, read_scenario
from fmpy.fmi3 import FMU3Slave
from masters import on_grid, split

# GEARFMU_FMI3_DIST: a directory of FMI 3.0 FMUs to test instead of dist/fmi3.
DIST3 = pathlib.Path(os.environ.get("GEARFMU_FMI3_DIST", ROOT / "dist" / "fmi3"))
_INDEX = re.compile(r"\[(\d+)\]")


def fmu3_path(stem):
    """dist/fmi3/<stem>.fmu."""
    return DIST3 / f"{stem}.fmu"


def fmu2_path(stem):
    """dist/<stem>.fmu."""
    return ROOT / "dist" / f"{stem}.fmu"


def _size(var):
    return math.prod(d.start for d in var.dimensions) if var.dimensions else 1


def _parse(var, text):
    """A start attribute (a list for arrays) -> Python values of the variable's type."""
    words = text.split()
    if var.type == "Boolean":
        return [w.lower() in ("true", "1") for w in words]
    if var.type in ("Float64", "Float32", "Real"):
        return [float(w) for w in words]
    return [int(w) for w in words]


class Fmi3Names:
    """FMI 2.0 names -> (FMI 3.0 variable, flat element index) for one model."""

    def __init__(self, stem):
        self.md3 = model_description(fmu3_path(stem))
        self.md2 = model_description(fmu2_path(stem))
        self.vars3 = {v.name: v for v in self.md3.modelVariables}
        self.vars2 = {v.name: v for v in self.md2.modelVariables}

    def element(self, name2):
        """(FMI 3.0 variable, flat row-major index) of the FMI 2.0 variable `name2`."""
        if name2 in self.vars3:
            return self.vars3[name2], 0
        base = _INDEX.sub("", name2)
        var = self.vars3.get(base)
        if var is None or not var.dimensions:
            raise KeyError(f"{name2}: no FMI 3.0 variable {base!r} with dimensions")
        idx = [int(k) - 1 for k in _INDEX.findall(name2)]
        dims = [d.start for d in var.dimensions]
        assert len(idx) == len(dims), f"{name2}: {len(idx)} indices for {var.name}'s {len(dims)} dimensions"
        flat = 0
        for i, n in zip(idx, dims):
            assert 0 <= i < n, f"{name2}: index {i + 1} outside {var.name}'s dimension {n}"
            flat = flat * n + i
        return var, flat

    def start(self, var):
        """The FMI 3.0 start values of `var` (a list, one per element)."""
        vals = _parse(var, var.start)
        assert len(vals) == _size(var), f"{var.name}: {len(vals)} start values for {_size(var)} elements"
        return vals

    # -- setting ----------------------------------------------------------------------------

    def setter(self, slave):
        """set_(values2): sets the FMI 2.0-named values on an FMU3Slave or FMU3Model, arrays whole."""

        def set_(values2):
            arrays = {}
            for name2, value in values2.items():
                var, i = self.element(name2)
                if var.name not in arrays:
                    arrays[var.name] = (var, self.start(var) if var.dimensions else [None])
                arrays[var.name][1][i] = value
            for var, vals in arrays.values():
                if var.type == "Boolean":
                    slave.setBoolean([var.valueReference], [bool(v) for v in vals])
                elif var.type == "Enumeration":
                    slave.setInt64([var.valueReference], [int(v) for v in vals])
                elif var.type == "Int32":
                    slave.setInt32([var.valueReference], [int(v) for v in vals])
                elif var.type == "Float64":
                    slave.setFloat64([var.valueReference], [float(v) for v in vals])
                else:
                    raise TypeError(f"{var.name}: {var.type} not set by the scenarios")

        return set_

    def start_values(self, values2):
        """FMI 2.0-named values -> fmpy.simulate_fmu start values of the FMI 3.0 FMU (arrays as
        lists of every element, the unset ones at their start)."""
        out = {}
        for name2, value in values2.items():
            var, i = self.element(name2)
            if var.dimensions:
                out.setdefault(var.name, self.start(var))[i] = value
            else:
                out[var.name] = value
        return out

    # -- reading ----------------------------------------------------------------------------

    def reader(self, slave, names2):
        """get_(): the Float64 values of the FMI 2.0-named outputs `names2` (one fmi3GetFloat64
        call over the variables they are elements of)."""
        elems = [self.element(n) for n in names2]
        vars_ = []
        for var, _ in elems:
            assert var.type == "Float64", f"{var.name}: {var.type}, not Float64"
            if var not in vars_:
                vars_.append(var)
        offset, total = {}, 0
        for var in vars_:
            offset[var.name] = total
            total += _size(var)
        vrs = [v.valueReference for v in vars_]
        pick = [offset[var.name] + i for var, i in elems]

        def get_():
            vals = slave.getFloat64(vrs, total)
            return [vals[k] for k in pick]

        return get_

    def columns(self, result, names2):
        """The FMI 2.0-named columns of an fmpy result of the FMI 3.0 FMU."""
        cols = []
        for n in names2:
            var, i = self.element(n)
            col = result[var.name]
            cols.append(col.reshape(len(col), -1)[:, i] if var.dimensions else col)
        return np.column_stack(cols)

    def check(self):
        """Every FMI 2.0 variable maps to an FMI 3.0 element of the same kind and start value,
        and the FMI 2.0 value reference of an element is the array's FMI 3.0 value reference
        for the first element. Returns the number of FMI 2.0 variables that are array elements."""
        kinds = {"Real": {"Float64"}, "Integer": {"Int32", "Enumeration"}, "Enumeration": {"Enumeration"},
                 "Boolean": {"Boolean"}, "String": {"String"}}
        n_elements = 0
        for v2 in self.md2.modelVariables:
            var, i = self.element(v2.name)
            assert var.type in kinds[v2.type], f"{v2.name}: FMI 2 {v2.type}, FMI 3 {var.type}"
            assert var.causality == v2.causality, f"{v2.name}: causality {v2.causality} -> {var.causality}"
            if var.dimensions:
                n_elements += 1
                if i == 0:
                    assert var.valueReference == v2.valueReference, f"{v2.name}: vr {v2.valueReference} -> {var.valueReference}"
            else:
                assert var.valueReference == v2.valueReference, f"{v2.name}: vr {v2.valueReference} -> {var.valueReference}"
            if v2.start is not None and var.start is not None and var.type != "String":
                s2 = _parse(var, str(v2.start))[0] if v2.type != "Boolean" else str(v2.start).lower() in ("true", "1")
                s3 = self.start(var)[i]
                assert s2 == s3, f"{v2.name}: start {v2.start} -> {var.name}[{i}] = {s3}"
        return n_elements


_NAMES = {}


def names_for(stem):
    """Fmi3Names of the model `stem`, one per process."""
    if stem not in _NAMES:
        _NAMES[stem] = Fmi3Names(stem)
    return _NAMES[stem]


def open_slave3(stem, name, **instantiate):
    """An instantiated fmpy FMU3Slave of dist/fmi3/<stem>.fmu and its Fmi3Names."""
    fmu = fmu3_path(stem)
    names = names_for(stem)
    s = FMU3Slave(guid=names.md3.guid, unzipDirectory=extracted(fmu),
                  modelIdentifier=names.md3.coSimulation.modelIdentifier, instanceName=name)
    s.instantiate(**instantiate)
    return s, names


def run_fmpy3_slave(stem, scenario, names2):
    """The loop of masters.run_fmpy_slave on FMU3Slave: inputs set before
    fmi3EnterInitializationMode (Instantiated state), parameters in Initialization Mode, the
    outputs read there and after fmi3ExitInitializationMode (equal), then fmi3DoStep from
    t = i*step by step; returns the outputs after each step (one row each)."""
    stop, step, sv = read_scenario(scenario)
    s, names = open_slave3(stem, "fmpy3-slave")
    params, inputs = split(sv, names.md2)
    set_ = names.setter(s)
    get_ = names.reader(s, names2)
    set_(inputs)
    s.enterInitializationMode(tolerance=None, startTime=0.0, stopTime=stop)
    set_(params)
    in_init = get_()
    s.exitInitializationMode()
    assert get_() == in_init, "outputs read in initialization mode must equal those after it"
    rows = []
    for i in range(int(round(stop / step))):
        event, terminate, early, _ = s.doStep(i * step, step)
        assert not (event or terminate or early), f"doStep at t = {i * step}: flags {event, terminate, early} without event mode"
        rows.append(get_())
    s.terminate()
    s.freeInstance()
    return np.array(rows)


def run_fmpy3_me(stem, scenario, names2, rtol):
    """masters.run_fmpy_me on dist/fmi3/<stem>.fmu: fmpy.simulate_fmu in Model Exchange with
    CVODE at relative tolerance `rtol`, the outputs on the communication grid."""
    stop, step, sv = read_scenario(scenario)
    fmu = fmu3_path(stem)
    names = names_for(stem)
    outs3 = list(dict.fromkeys(names.element(n)[0].name for n in names2))
    r = fmpy.simulate_fmu(extracted(fmu), fmi_type="ModelExchange", solver="CVode", relative_tolerance=rtol,
                          stop_time=stop, output_interval=step, start_values=names.start_values(sv), output=outs3,
                          model_description=names.md3)
    return on_grid(r["time"], names.columns(r, names2), stop, step)
