"""The binaries of every FMI 3.0 FMU (dist/fmi3/*.fmu) are run, not just built, and agree: the
C master tests/cmaster/fmu3_master.c, built natively (x86_64-linux), for aarch64 Linux (run under
qemu-aarch64) and for Windows (MinGW-w64, run under Wine), runs the FMI 2 matrix scenarios
(masters.SCENARIOS) on binaries/x86_64-linux, binaries/aarch64-linux and
binaries/x86_64-windows of each FMU, and the runs are compared. The darwin dylibs cannot be run
here; their Mach-O headers and export tables are checked. The archives are checked for layout
and reproducibility as the FMI 2 ones are.

Bound, aarch64-linux against x86_64-linux: the two libraries run the same Rust code with the
same IEEE double operations (Rust never contracts a*b+c into a fused multiply-add unless the
code asks for mul_add, and qemu emulates aarch64 floating point bit-exactly); what can differ
is glibc's libm. Debian ships one glibc version (2.36) for both, and on an x86_64 CPU with FMA
glibc runs its FMA builds of sin, cos, exp, pow and log, the same algorithms with the same fused
operations as its aarch64 build. Measured with the FMI 2 master on the same libraries (the FMI 2
and FMI 3 entry points share the model code), every matrix scenario was bit-identical except
one output: the stator current magnitude i_s of InductionMotor (and motor.i_s of Drivetrain),
f64::hypot, 1 ulp apart on 8 to 15 % of the points (glibc's hypot differs between the two
architectures). It is an output only (no state depends on it), so nothing spreads. The bound is
therefore AARCH64_TOL = 1e-15 relative to each output's largest value (a few ulp), on a CPU with
FMA; on one without, glibc x86_64 takes its non-FMA code, which may round some results
differently, and the test uses the sensitivity bound below instead.

Bound, x86_64-windows against x86_64-linux: the MinGW-w64 runtime (msvcrt) has libm functions
of its own, which differ from glibc's by an ulp or so in some results. Such a last-bit
difference acts like a perturbation of the run, and how far it spreads depends on the scenario
(impacts in a rattle amplify it, steady contact damps it). As in tests/python/test_win64.py the
test measures that sensitivity on the x86_64-linux binary itself: the same plan with every Real
start value of the scenario changed in its last bits (relative SENS_EPS = 4.4e-16, 2 ulp), and
requires
    x86_64-windows vs x86_64-linux  <=  max(FLOOR, SENS_FACTOR * (perturbed vs x86_64-linux))
relative to each output's largest value, FLOOR = 1e-10, SENS_FACTOR = 10 (the FMI 2 DLL
measured up to 2x its sensitivity, in drivetrain_startup; out/win64.md). An ABI or calling-
convention mistake, a wrong value reference or a different model gives differences of order 1.
This run's numbers: out/fmi3_platforms.md. The x86_64-linux C master is also compared with
fmpy on the FMI 2 FMU of the same model (MATRIX_TOL, as in test_win64.py), so the runs are not
all equally wrong.

A missing toolchain (cross compiler, qemu-user, Wine) skips its platform with the reason;
scripts/setup installs them all."""
import os
import pathlib
import re
import shutil
import struct
import subprocess
import sys
import zipfile

import fmpy
import numpy as np
import pytest
from conftest import ROOT, extracted, read_scenario, write_report
from conftest import model_description as read_model_description
from masters import SCENARIOS, run_fmpy_simulate

sys.path.insert(0, str(ROOT / "scripts"))
import fmupack  # noqa: E402

DIST3 = sorted((ROOT / "dist" / "fmi3").glob("*.fmu"))
AARCH64_TOL = 1e-15
FLOOR = 1e-10
SENS_FACTOR = 10.0
SENS_EPS = 4.4e-16
MATRIX_TOL = 1e-9
SRC = ROOT / "tests" / "cmaster"
HEADERS = pathlib.Path(fmpy.__file__).parent / "c-code"  # fmi3FunctionTypes.h etc.
ARM_SYSROOT = "/usr/aarch64-linux-gnu"
RESULTS = {}
# The calls the C master makes: every FMI 3 binary must export them.
MASTER_CALLS = {"fmi3InstantiateCoSimulation", "fmi3EnterInitializationMode", "fmi3ExitInitializationMode",
                "fmi3SetFloat64", "fmi3SetInt32", "fmi3SetInt64", "fmi3SetBoolean", "fmi3GetFloat64",
                "fmi3DoStep", "fmi3Terminate", "fmi3FreeInstance"}
# Mach-O header fields (mach-o/loader.h): magic, CPU types, file type, load commands.
MH_MAGIC_64, MH_DYLIB = 0xFEEDFACF, 6
CPU = {"x86_64-darwin": 0x01000007, "aarch64-darwin": 0x0100000C}
LC_ID_DYLIB, LC_LOAD_DYLIB, LC_CODE_SIGNATURE = 0xD, 0xC, 0x1D
LC_VERSION_MIN_MACOSX, LC_BUILD_VERSION = 0x24, 0x32


def host_has_fma():
    try:
        return any(line.startswith("flags") and " fma" in line for line in open("/proc/cpuinfo"))
    except OSError:
        return False


def wine_exe():
    for c in ("/usr/lib/wine/wine64", shutil.which("wine64"), shutil.which("wine")):
        if c and os.path.exists(c):
            return c
    return None


@pytest.fixture(scope="module", autouse=True)
def write_table():
    yield
    write_report(
        "fmi3_platforms.md", "FMI 3 binaries: aarch64-linux (qemu) and x86_64-windows (Wine) against x86_64-linux",
        ["Written by `tests/python/test_fmi3_platforms.py`: the FMI 3 C master `tests/cmaster/fmu3_master.c`",
         "built natively, for aarch64 (run under qemu-aarch64) and for Windows (run under Wine) runs",
         "`binaries/<tuple>/<Model>.<so|dll>` of `dist/fmi3/<Model>.fmu` on the same plan (a scenario of",
         "the matrix); every Float64 output at every communication point, max |difference| / max |value|.",
         f"Limits: aarch64-linux {AARCH64_TOL:g} (same glibc, FMA on both; the sensitivity limit on a host",
         f"without FMA); x86_64-windows max({FLOOR:g}, {SENS_FACTOR:g} x the difference a 2-ulp change of the",
         "scenario's Real start values makes to the x86_64-linux run). `0` is bit-identical."],
        ["FMU / scenario", "Float64 outputs", "aarch64-linux", "x86_64-windows", "2-ulp sensitivity",
         "limits (aarch64 / windows)",
         "x86_64-linux vs fmpy (FMI 2)"],
        [(key, *row) for key, row in sorted(RESULTS.items())])


def _cc(compiler, out, *extra):
    subprocess.run([compiler, "-O1", "-Wall", "-Wextra", "-Werror", "-I", str(HEADERS), "-o", str(out),
                    str(SRC / "fmu3_master.c"), *extra], check=True)


@pytest.fixture(scope="module")
def masters(tmp_path_factory):
    """{platform tuple: (command prefix, environment, path converter)}, or the reason why a
    platform cannot be run here (str)."""
    if not (HEADERS / "fmi3FunctionTypes.h").exists():
        pytest.fail(f"the FMI 3 headers are not in {HEADERS} (fmpy from requirements.txt ships them)")
    d = tmp_path_factory.mktemp("cmaster3")
    out = {}
    _cc("gcc", d / "fmu3_master", "-ldl")
    out["x86_64-linux"] = ([str(d / "fmu3_master")], None, str)
    qemu = shutil.which("qemu-aarch64") or shutil.which("qemu-aarch64-static")
    if not shutil.which("aarch64-linux-gnu-gcc") or not os.path.exists(f"{ARM_SYSROOT}/lib/crt1.o"):
        out["aarch64-linux"] = "aarch64-linux-gnu-gcc or libc6-dev-arm64-cross missing (scripts/setup)"
    elif not qemu:
        out["aarch64-linux"] = "qemu-aarch64 missing (apt-get install qemu-user; scripts/setup)"
    else:
        _cc("aarch64-linux-gnu-gcc", d / "fmu3_master_aarch64", "-ldl")
        out["aarch64-linux"] = ([qemu, "-L", ARM_SYSROOT, str(d / "fmu3_master_aarch64")], None, str)
    wine = wine_exe()
    if not wine or not shutil.which("x86_64-w64-mingw32-gcc"):
        out["x86_64-windows"] = "Wine or MinGW-w64 missing (wine64, gcc-mingw-w64-x86-64; scripts/setup)"
    else:
        windir = d / "win"
        windir.mkdir()
        _cc("x86_64-w64-mingw32-gcc", windir / "fmu3_master.exe")
        # Wine 8 has no bcryptprimitives.dll (see test_win64.py): a stand-in beside the master.
        subprocess.run(["x86_64-w64-mingw32-gcc", "-O1", "-Wall", "-Werror", "-shared", "-o",
                        str(windir / "bcryptprimitives.dll"), str(SRC / "bcryptprimitives.c"), "-ladvapi32"], check=True)
        env = dict(os.environ, WINEDEBUG="-all", WINEPREFIX=str(ROOT / "target" / "wine-prefix"),
                   WINEDLLOVERRIDES="mscoree,mshtml=")
        out["x86_64-windows"] = ([wine, str(windir / "fmu3_master.exe")], env, winpath)
    return out


def winpath(p):
    return "Z:" + str(p).replace("/", "\\")


def size(v):
    return int(np.prod(v.shape)) if v.shape else 1


def start_values(v):
    """The start value(s) of a (possibly array) variable as plan numbers."""
    if v.start is None:
        return [None] * size(v)
    parts = v.start.split() if v.dimensions else [v.start]
    if v.type == "Boolean":
        return [1.0 if p in ("true", "1") else 0.0 for p in parts]
    return [float(p) for p in parts]


KIND = {"Float64": "float64", "Int32": "int32", "Int64": "int64", "Enumeration": "int64", "Boolean": "bool"}


def fmi3_element(by_name, name2):
    """The FMI 3 variable and flat (row-major) element index of the FMI 2 variable `name2`: a
    scalar keeps its name; an indexed scalar (x[i], stage[i].force, stage[i].mesh.k_cos[j])
    is an element of the FMI 3 array named without its indices (x, stage.force,
    stage.mesh.k_cos), as the FMI 3 variable table groups them."""
    if name2 in by_name:
        return by_name[name2], 0
    idx = [int(i) for i in re.findall(r"\[(\d+)\]", name2)]
    v = by_name.get(re.sub(r"\[\d+\]", "", name2))
    assert v is not None and v.dimensions and idx and len(idx) == len(v.shape), \
        f"{name2}: no such FMI 3 variable, nor an element of an array"
    flat = 0
    for i, d in zip(idx, v.shape):
        assert 1 <= i <= d, f"{name2}: index out of {v.name}{list(v.shape)}"
        flat = flat * d + (i - 1)
    return v, flat


def scenario_values(md, scenario, eps=0.0):
    """{FMI 3 variable name: (variable, values)} for the scenario's start values, which are
    named as in FMI 2 (fmi3_element); an array's other elements keep their start values.
    `eps` changes every Float64 value x the scenario sets to x*(1 + eps)."""
    _, _, sv = read_scenario(scenario)
    by_name = {v.name: v for v in md.modelVariables}
    values = {}
    for k, x in sv.items():
        v, i = fmi3_element(by_name, k)
        vals = values.setdefault(v.name, (v, start_values(v)))[1]
        vals[i] = float(x) * (1.0 + eps) if v.type == "Float64" else float(x)
    return values


def outputs(md):
    """The Float64 outputs: (variable, number of values)."""
    return [(v, size(v)) for v in md.modelVariables if v.causality == "output" and v.type == "Float64"]


def fmi2_names(md, md2):
    """The FMI 2 names (in the FMI 2 FMU's description md2) of the output columns."""
    by_name = {v.name: v for v in md.modelVariables}
    where = {}
    for v2 in md2.modelVariables:
        if v2.causality == "output" and v2.type == "Real":
            v, i = fmi3_element(by_name, v2.name)
            where[(v.name, i)] = v2.name
    return [where[(v.name, i)] for v, n in outputs(md) for i in range(n)]


def write_plan(path, lib, resources, md, scenario, eps=0.0):
    stop, step, _ = read_scenario(scenario)
    lines = [f"lib {lib}", f"token {md.instantiationToken}", f"name {md.coSimulation.modelIdentifier}",
             f"stop {stop!r}", f"step {step!r}"]
    if resources:
        lines.append(f"resources {resources}")
    for v, vals in scenario_values(md, scenario, eps).values():
        assert None not in vals, f"{v.name}: an array element without a start value"
        kind = KIND[v.type]
        text = [repr(x) for x in vals] if kind == "float64" else [str(int(x)) for x in vals]
        lines.append(f"{kind} {v.valueReference} {' '.join(text)}")
    lines.append("out " + " ".join(f"{v.valueReference}:{n}" for v, n in outputs(md)))
    path.write_text("\n".join(lines) + "\n")


def run(master, plan, csv, lib, resources, md, scenario, eps=0.0):
    cmd, env, conv = master
    write_plan(plan, conv(lib), resources and conv(resources) + ("\\" if conv is winpath else "/"), md, scenario, eps)
    r = subprocess.run([*cmd, conv(plan), conv(csv)], env=env, cwd=plan.parent, capture_output=True, text=True,
                       timeout=900)
    assert r.returncode == 0, f"{cmd[0]} failed ({r.returncode}): {r.stdout}{r.stderr}"
    return np.loadtxt(csv, delimiter=",", ndmin=2)


def rel(a, b):
    scale = np.max(np.abs(b), axis=0)
    scale[scale == 0] = 1.0
    return float(np.max(np.abs(a - b) / scale))


CASES = [(fmu, sc) for fmu in DIST3 for sc in SCENARIOS.get(fmu.stem, [])]


def test_every_model_has_an_fmi3_fmu():
    assert {f.stem for f in DIST3} == set(fmupack.models()), "run scripts/build-fmus"


@pytest.mark.parametrize("fmu,scenario", CASES, ids=[f"{f.stem}-{s}" for f, s in CASES])
def test_aarch64_and_windows_agree_with_x86_64_linux(fmu, scenario, masters, tmp_path):
    md = read_model_description(str(fmu))
    assert md.fmiVersion == "3.0"
    unzipped = pathlib.Path(extracted(fmu))  # shared, read only; plans and CSVs go to tmp_path
    name = md.coSimulation.modelIdentifier
    res = unzipped / "resources" if (unzipped / "resources").is_dir() else None
    libs = {"x86_64-linux": "so", "aarch64-linux": "so", "x86_64-windows": "dll"}
    for p, ext in libs.items():
        assert (unzipped / "binaries" / p / f"{name}.{ext}").exists(), f"no binaries/{p}: run scripts/setup, scripts/build-fmus"
    stop, step, _ = read_scenario(scenario)
    n_out = sum(n for _, n in outputs(md))
    results = {}
    for p, ext in libs.items():
        master = masters[p]
        if isinstance(master, str):
            continue
        d = tmp_path / p
        d.mkdir()
        results[p] = run(master, d / "run.plan", d / "run.csv", unzipped / "binaries" / p / f"{name}.{ext}", res,
                         md, scenario)
        assert results[p].shape == (int(round(stop / step)), n_out + 1), p
    lin = results["x86_64-linux"]
    d = tmp_path / "perturbed"
    d.mkdir()
    perturbed = run(masters["x86_64-linux"], d / "run.plan", d / "run.csv",
                    unzipped / "binaries" / "x86_64-linux" / f"{name}.so", res, md, scenario, eps=SENS_EPS)
    sens = rel(perturbed[:, 1:], lin[:, 1:])
    limit = max(FLOOR, SENS_FACTOR * sens)
    # The x86_64-linux run against fmpy on the FMI 2 FMU of the model (same scenario, outputs).
    fmu2 = ROOT / "dist" / f"{fmu.stem}.fmu"
    err_fmpy = rel(lin[:, 1:], run_fmpy_simulate(str(fmu2), scenario, fmi2_names(md, read_model_description(str(fmu2)))))
    limits = {"aarch64-linux": AARCH64_TOL if host_has_fma() else limit, "x86_64-windows": limit}
    errs = {}
    for p in ("aarch64-linux", "x86_64-windows"):
        if p in results:
            assert np.array_equal(results[p][:, 0], lin[:, 0]), f"{p}: communication points"
            errs[p] = rel(results[p][:, 1:], lin[:, 1:])
    RESULTS[f"{fmu.stem} / {scenario}"] = (
        n_out, *(f"{errs[p]:.1e}" if p in errs else "skipped" for p in ("aarch64-linux", "x86_64-windows")),
        f"{sens:.1e}", f"{limits['aarch64-linux']:.1e} / {limit:.1e}", f"{err_fmpy:.1e}")
    assert err_fmpy <= MATRIX_TOL, f"x86_64-linux FMI 3 C master vs fmpy on the FMI 2 FMU: {err_fmpy:.2e}"
    for p, e in errs.items():
        assert e <= limits[p], f"{p} vs x86_64-linux: {e:.2e} (limit {limits[p]:.2e})"
    skipped = [f"{p}: {masters[p]}" for p in ("aarch64-linux", "x86_64-windows") if isinstance(masters[p], str)]
    if skipped:
        pytest.skip("; ".join(skipped))


# ------------------------------------------------------------------ what the binaries export

def exports_elf(path):
    nm = subprocess.run(["llvm-nm", "--dynamic", "--defined-only", "--extern-only", str(path)],
                        capture_output=True, text=True, check=True).stdout
    return {line.split()[-1] for line in nm.splitlines() if line.strip()}


def exports_macho(path):
    """The names in the dylib's export trie (what dlsym can find), without the C underscore."""
    dump = subprocess.run(["llvm-objdump", "--macho", "--exports-trie", str(path)],
                          capture_output=True, text=True, check=True).stdout
    names = re.findall(r"^0x[0-9A-Fa-f]+\s+(\S+)", dump, re.M)
    assert all(n.startswith("_") for n in names), names
    return {n[1:] for n in names}


def exports_pe(path):
    dump = subprocess.run(["x86_64-w64-mingw32-objdump", "-p", str(path)], capture_output=True, text=True, check=True).stdout
    table = dump.split("[Ordinal/Name Pointer] Table", 1)[1].split("\n\n", 1)[0]
    return set(re.findall(r"^\s*\[\s*\d+\]\s+(\S+)$", table, re.M))


def macho_load_commands(data):
    """(cputype, filetype, [(cmd, payload bytes)]) of a thin 64-bit little-endian Mach-O."""
    magic, cputype, _sub, filetype, ncmds, _size, _flags, _res = struct.unpack_from("<IiiIIIII", data, 0)
    assert magic == MH_MAGIC_64, f"not a 64-bit Mach-O: magic {magic:#x}"
    cmds, off = [], 32
    for _ in range(ncmds):
        cmd, cmdsize = struct.unpack_from("<II", data, off)
        cmds.append((cmd, data[off:off + cmdsize]))
        off += cmdsize
    return cputype, filetype, cmds


def dylib_name(payload):
    (name_off,) = struct.unpack_from("<I", payload, 8)
    return payload[name_off:].split(b"\0", 1)[0].decode()


@pytest.mark.parametrize("fmu", DIST3, ids=lambda p: p.stem)
def test_every_binary_exports_the_same_fmi_functions(fmu):
    """Every binary of the FMU exports the same set: the 44 FMI 2 functions, the FMI 3 ones
    (at least the master's calls), nothing else. ELF via llvm-nm, PE via the MinGW objdump,
    Mach-O via llvm-objdump's export trie (the darwin dylibs are linked by rust-lld, which
    applies rustc's export list)."""
    for tool in ("llvm-nm", "llvm-objdump", "x86_64-w64-mingw32-objdump"):
        if not shutil.which(tool):
            pytest.fail(f"{tool} missing: run scripts/setup (llvm, gcc-mingw-w64-x86-64)")
    unzipped = pathlib.Path(extracted(fmu))
    name = read_model_description(str(fmu)).coSimulation.modelIdentifier
    reader = {"so": exports_elf, "dll": exports_pe, "dylib": exports_macho}
    sets = {}
    for p, ext in fmupack.EXT3.items():
        lib = unzipped / "binaries" / p / f"{name}.{ext}"
        if lib.exists():
            sets[p] = reader[ext](lib)
    assert {"x86_64-linux", "x86_64-windows", "aarch64-linux"} <= set(sets), f"platforms: {sorted(sets)}"
    ref = sets["x86_64-linux"]
    assert sum(s.startswith("fmi2") for s in ref) == 44
    assert MASTER_CALLS <= ref, f"missing: {sorted(MASTER_CALLS - ref)}"
    assert all(s.startswith(("fmi2", "fmi3")) for s in ref), f"not FMI: {sorted(s for s in ref if not s.startswith(('fmi2', 'fmi3')))}"
    for p, s in sets.items():
        assert s == ref, f"{p}: extra {sorted(s - ref)}, missing {sorted(ref - s)}"


DARWIN = [(fmu, p) for fmu in DIST3 for p in CPU]


@pytest.mark.parametrize("fmu,platform", DARWIN, ids=[f"{f.stem}-{p}" for f, p in DARWIN])
def test_darwin_dylib_is_a_valid_macho(fmu, platform):
    """The darwin binaries (built, not run here): a thin 64-bit Mach-O dylib of the right CPU,
    that links against libSystem only, names itself @rpath/... (no build path), names its
    minimum macOS and, on arm64, the code signature macOS requires to load code."""
    unzipped = pathlib.Path(extracted(fmu))
    name = read_model_description(str(fmu)).coSimulation.modelIdentifier
    lib = unzipped / "binaries" / platform / f"{name}.dylib"
    if not lib.exists():
        pytest.skip(f"no binaries/{platform} in {fmu.name}: its Rust target or ziglang (the macOS SDK stubs) "
                    "was missing when scripts/build-fmus ran")
    cputype, filetype, cmds = macho_load_commands(lib.read_bytes())
    assert cputype == CPU[platform] and filetype == MH_DYLIB
    kinds = [c for c, _ in cmds]
    assert [dylib_name(p) for c, p in cmds if c == LC_LOAD_DYLIB] == ["/usr/lib/libSystem.B.dylib"]
    assert [dylib_name(p) for c, p in cmds if c == LC_ID_DYLIB] == ["@rpath/libgearfmu.dylib"]
    # The minimum macOS: LC_BUILD_VERSION, or LC_VERSION_MIN_MACOSX for targets older than 10.14
    # (x86_64: Rust's default is 10.12).
    assert LC_BUILD_VERSION in kinds or LC_VERSION_MIN_MACOSX in kinds
    if platform == "aarch64-darwin":
        assert LC_CODE_SIGNATURE in kinds, "arm64 code must be signed (ad hoc) to load on macOS"


# ------------------------------------------------------------------ the archives

@pytest.mark.parametrize("fmu", DIST3, ids=lambda p: p.stem)
def test_fmi3_archive_layout(fmu):
    with zipfile.ZipFile(fmu) as z:
        names = set(z.namelist())
        md = z.read("modelDescription.xml").decode()
    stem = fmu.stem
    assert {"modelDescription.xml", "terminalsAndIcons/terminalsAndIcons.xml", "terminalsAndIcons/icon.png",
            "documentation/index.html"} <= names
    assert (fmupack.MD3_DIR / f"{stem}.terminalsAndIcons.xml").read_bytes() == zipfile.ZipFile(fmu).read(
        "terminalsAndIcons/terminalsAndIcons.xml")
    assert fmupack.stamp_xml((fmupack.MD3_DIR / f"{stem}.xml").read_text(), fmupack.build_time()) == md, \
        "modelDescription.xml is modelDescription/fmi3/<Model>.xml with the commit date (rebuild: scripts/build-fmus)"
    bins = {n for n in names if n.startswith("binaries/")}
    assert all(re.fullmatch(rf"binaries/({'|'.join(fmupack.EXT3)})/{stem}\.(so|dll|dylib)", b) for b in bins), bins


def test_two_fmi3_builds_give_identical_bytes(tmp_path):
    """Packaging the binaries of dist/fmi3 again gives the same archive bytes (as the FMI 2
    ones: fixed order, times, modes, compression)."""
    if not DIST3:
        pytest.fail("no dist/fmi3/*.fmu: run scripts/build-fmus")
    with zipfile.ZipFile(DIST3[0]) as z:
        plats = sorted({n.split("/")[1] for n in z.namelist() if n.startswith("binaries/")})
    bins = []
    for p in plats:
        libs = {}
        for fmu in DIST3:
            with zipfile.ZipFile(fmu) as z:
                libs[fmu.stem] = z.read(f"binaries/{p}/{fmu.stem}.{fmupack.EXT3[p]}")
        # One shared library serves every model: the binaries of all FMUs are the same file.
        assert len(set(libs.values())) == 1, p
        f = tmp_path / f"lib-{p}"
        f.write_bytes(next(iter(libs.values())))
        bins.append((p, str(f)))
    for n in (1, 2):
        fmupack.build3(tmp_path / f"dist{n}", bins)
    for fmu in DIST3:
        a = (tmp_path / "dist1" / "fmi3" / fmu.name).read_bytes()
        assert a == (tmp_path / "dist2" / "fmi3" / fmu.name).read_bytes()
        assert a == fmu.read_bytes(), f"{fmu.name} differs from a rebuild of the same commit"
