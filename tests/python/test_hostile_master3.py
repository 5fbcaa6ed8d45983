"""The C hostile FMI 3.0 master (tests/c/hostile_master3.c) against the x86_64-linux library of
every dist/fmi3/<Model>.fmu: a Co-Simulation lifecycle (plain, with event mode and early
return, with the intermediate-update callback), the abuse run (NULL and foreign instances on
every function, wrong states, event-mode misuse, NaN/inf/out-of-range values named in the
logger message, wrong nValues with arrays, unknown value references, huge counts, Model
Exchange functions on a CS instance, corrupted serialized states) and the Model Exchange
mode, each under valgrind memcheck with zero errors; and 1,000 load/instantiate/unload cycles
with flat resident memory. The master's arguments (inputs, an output, a ranged parameter, an
array, an enumeration, the ME counts, indicator and time) come from each FMU's own FMI 3.0
modelDescription.xml."""
import math
import pathlib
import re
import shutil
import subprocess

import fmpy
import pytest
from conftest import extracted
from lxml import etree

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMUS = sorted((ROOT / "dist" / "fmi3").glob("*.fmu"))
HEADERS = pathlib.Path(fmpy.__file__).parent / "c-code"  # fmi3FunctionTypes.h etc.
VALGRIND = ["valgrind", "--tool=memcheck", "--error-exitcode=99", "--leak-check=full",
            "--errors-for-leak-kinds=definite"]


@pytest.fixture(scope="module")
def master(tmp_path_factory):
    exe = tmp_path_factory.mktemp("hostile3") / "hostile_master3"
    subprocess.run(
        ["gcc", "-O1", "-g", "-Wall", "-Werror", "-I", str(HEADERS), "-o", str(exe),
         str(ROOT / "tests" / "c" / "hostile_master3.c"), "-ldl", "-lm"],
        check=True,
    )
    return exe


def unpacked(fmu):
    """The x86_64-linux library of the FMU, its instantiationToken and parsed modelDescription."""
    d = pathlib.Path(extracted(fmu))
    md = etree.parse(str(d / "modelDescription.xml")).getroot()
    name = md.find("CoSimulation").get("modelIdentifier")
    lib = d / "binaries" / "x86_64-linux" / f"{name}.so"
    assert lib.exists(), lib
    return lib, md.get("instantiationToken"), md


def _vars(md):
    return list(md.find("ModelVariables"))


def _is_array(v):
    return v.find("Dimension") is not None


def master_args(md, inputs=None):
    """The options of hostile_master3 for this model (see the head of hostile_master3.c): its
    scalar Float64 inputs at their start values (or `inputs[name]`), ..."""
    vs = _vars(md)
    inputs = inputs or {}
    args = []
    for v in vs:
        if v.tag == "Float64" and v.get("causality") == "input" and not _is_array(v):
            x = inputs.get(v.get("name"), float(v.get("start", 0.0)))
            args += ["--in", f"{v.get('valueReference')}={x!r}={v.get('name')}"]
    out = next(v for v in vs if v.tag == "Float64" and v.get("causality") == "output" and not _is_array(v))
    args += ["--out", out.get("valueReference")]
    # A ranged parameter whose name is long enough to be found in a message for what it is.
    ranged = [v for v in vs if v.tag == "Float64" and v.get("causality") == "parameter"
              and not _is_array(v) and v.get("min") and v.get("max")
              and all(math.isfinite(float(v.get(k))) for k in ("min", "max"))]
    ranged = next((v for v in ranged if len(v.get("name")) >= 3), ranged[0] if ranged else None)
    if ranged is not None:
        args += ["--range", f"{ranged.get('valueReference')}={ranged.get('min')}={ranged.get('max')}"
                            f"={ranged.get('name')}"]
    array = next((v for v in vs if v.tag == "Float64" and v.get("causality") == "parameter"
                  and _is_array(v)), None)
    if array is not None:
        n = int(array.find("Dimension").get("start"))
        args += ["--array", f"{array.get('valueReference')}={n}={array.get('name')}"]
    enum = next((v for v in vs if v.tag == "Enumeration" and v.get("causality") == "parameter"
                 and not _is_array(v)), None)
    if enum is not None:
        args += ["--enum", f"{enum.get('valueReference')}={enum.get('name')}"]
    for tag, opt in (("Int32", "--int32"), ("Boolean", "--bool"), ("String", "--string")):
        v = next((v for v in vs if v.tag == tag and not _is_array(v)), None)
        if v is not None:
            args += [opt, v.get("valueReference")]
    time = next((v for v in vs if v.get("causality") == "independent"), None)
    if time is not None:
        args += ["--time", time.get("valueReference")]
    ms = md.find("ModelStructure")
    ders = ms.findall("ContinuousStateDerivative")
    inds = ms.findall("EventIndicator")
    args += ["--nx", str(len(ders)), "--nz", str(len(inds))]
    if inds:
        args += ["--indicator", inds[0].get("valueReference")]
    if ders:
        by_vr = {v.get("valueReference"): v for v in vs}
        der = by_vr[ders[0].get("valueReference")]
        args += ["--der", der.get("valueReference"), "--state", der.get("derivative")]
    return args


def me_parameters(md):
    """The parameters that make the default configuration an ODE (the Drivetrain's wave shafts
    massless), as for the FMI 2.0 hostile master."""
    args = []
    for v in _vars(md):
        if v.tag == "Enumeration" and v.get("name").endswith("shaftModel"):
            n = int(v.find("Dimension").get("start")) if _is_array(v) else 1
            args += ["--enum-set", f"{v.get('valueReference')}={n}=1"]
    return args


# The memcheck runs unload the library at the end (dlclose), so memory a static of the library
# kept would show as lost; test_fmi3_loading_and_unloading_1000_times_leaks_nothing measures
# the resident memory over many loads.


def run_under_valgrind(master, fmu, mode, extra=()):
    assert shutil.which("valgrind"), "valgrind is installed by scripts/setup"
    lib, token, md = unpacked(fmu)
    r = subprocess.run([*VALGRIND, str(master), str(lib), token, mode, *master_args(md), *extra],
                       capture_output=True, text=True, timeout=1800)
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-5000:]
    assert f"{mode}: 0 failures" in r.stdout, r.stderr[-3000:]
    assert "ERROR SUMMARY: 0 errors" in r.stderr, r.stderr[-2000:]
    return r


def test_there_are_fmi3_fmus():
    # One FMI 3.0 FMU per model, that is per FMI 2.0 modelDescription.
    models = sorted(p.stem for p in (ROOT / "modelDescription").glob("*.xml"))
    assert [p.stem for p in FMUS] == models, FMUS


@pytest.mark.parametrize("fmu", FMUS, ids=lambda p: p.stem)
@pytest.mark.parametrize("mode", ["lifecycle", "abuse"])
def test_every_fmi3_function_is_memcheck_clean(master, fmu, mode):
    run_under_valgrind(master, fmu, mode)


@pytest.mark.parametrize("fmu", FMUS, ids=lambda p: p.stem)
def test_fmi3_model_exchange_is_memcheck_clean(master, fmu):
    lib, token, md = unpacked(fmu)
    assert md.find("ModelExchange") is not None
    run_under_valgrind(master, fmu, "me", me_parameters(md))


def test_gearstage_returns_early_at_its_contact_events(master):
    """Driven by opposite torques, the GearStage rattles through its backlash within 20 ms:
    the event-mode lifecycle returns early at those contact events and handles each in event
    mode (the loop is not vacuous), and the intermediate-update callback runs."""
    fmu = ROOT / "dist" / "fmi3" / "GearStage.fmu"
    lib, token, md = unpacked(fmu)
    drive = {"flange_a.tau": 1.0, "flange_b.tau": -1.0}
    r = subprocess.run([str(master), str(lib), token, "lifecycle", *master_args(md, drive)],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "lifecycle: 0 failures" in r.stdout
    events = int(r.stdout.split("events: ")[1].split()[0])
    assert events > 0, r.stdout
    assert int(r.stdout.split("intermediate updates: ")[1].split()[0]) > 0, r.stdout


# The Drivetrain's arrays gather the stage rows `stage[i].J_a` into the FMI 3.0 variable
# `stage.J_a`; a refused element is named by its FMI 2.0 scalar name 'stage[8].J_a', which is
# no name of the FMI 3.0 modelDescription.


@pytest.mark.parametrize("fmu", FMUS, ids=lambda p: p.stem)
def test_fmi3_refusals_name_the_fmi3_variable(master, fmu):
    """Every value refused in the abuse run (NaN, inf, out of range, not an enumeration item,
    an array element) gives a logger message naming the variable by its FMI 3.0 name."""
    lib, token, md = unpacked(fmu)
    r = subprocess.run([str(master), str(lib), token, "abuse", *master_args(md)],
                       capture_output=True, text=True, timeout=600)
    assert "abuse: 0 failures" in r.stdout, r.stderr[-3000:]
    assert "abuse: 0 naming failures" in r.stdout, r.stderr[-3000:]


@pytest.mark.parametrize("fmu", FMUS, ids=lambda p: p.stem)
def test_fmi3_loading_and_unloading_1000_times_leaks_nothing(master, fmu):
    lib, token, md = unpacked(fmu)
    r = subprocess.run([str(master), str(lib), token, "cycles", "1000", *master_args(md)],
                       capture_output=True, text=True, timeout=900)
    assert r.returncode == 0, r.stderr
    kb = dict(line.split() for line in r.stdout.splitlines())
    at10, end = int(kb["rss_kb_after_10pct"]), int(kb["rss_kb_end"])
    print(f"RSS after 100 cycles {at10} kB, after 1000 {end} kB")
    assert end - at10 < 256, (at10, end)



@pytest.mark.parametrize("fmu", FMUS, ids=lambda p: p.stem)
def test_the_master_knows_every_exported_fmi3_function(fmu):
    """Every fmi3* symbol the library exports is in the master's function list (looked up,
    so called by the NULL/foreign-instance sweep or the runs): a new export is covered."""
    lib, _, _ = unpacked(fmu)
    nm = subprocess.run(["nm", "-D", "--defined-only", str(lib)], capture_output=True, text=True,
                        check=True).stdout
    exported = {line.split()[-1] for line in nm.splitlines() if line.split()[-1].startswith("fmi3")}
    source = (ROOT / "tests" / "c" / "hostile_master3.c").read_text()
    known = set(re.findall(r"X\((fmi3\w+)\)", source))
    assert len(exported) >= 70, exported
    assert exported <= known, sorted(exported - known)
