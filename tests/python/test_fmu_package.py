"""What is inside every dist/*.fmu (issue 10): linux64 and win64 binaries that export the fmi2*
and fmi3* functions and nothing else, a win64 DLL that imports system DLLs only, an identifiable and
reproducible archive, a documentation page that renders, and the icon."""
import datetime
import io
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tomllib
import xml.etree.ElementTree as ET
import zipfile

import fmpy
import numpy as np
import pytest
from conftest import ROOT
from conftest import extracted as cached_extraction
from PIL import Image

sys.path.insert(0, str(ROOT / "scripts"))
import fmupack  # noqa: E402

DIST = sorted((ROOT / "dist").glob("*.fmu"))
XHTML = "http://www.w3.org/1999/xhtml"
MATHML = "http://www.w3.org/1998/Math/MathML"
# The 44 functions of the FMI 2.0 common, Co-Simulation and Model Exchange API.
FMI2 = {
    "fmi2GetTypesPlatform", "fmi2GetVersion", "fmi2SetDebugLogging", "fmi2Instantiate", "fmi2FreeInstance",
    "fmi2SetupExperiment", "fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate",
    "fmi2Reset", "fmi2GetReal", "fmi2GetInteger", "fmi2GetBoolean", "fmi2GetString", "fmi2SetReal",
    "fmi2SetInteger", "fmi2SetBoolean", "fmi2SetString", "fmi2GetFMUstate", "fmi2SetFMUstate",
    "fmi2FreeFMUstate", "fmi2SerializedFMUstateSize", "fmi2SerializeFMUstate", "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative", "fmi2SetRealInputDerivatives", "fmi2GetRealOutputDerivatives",
    "fmi2DoStep", "fmi2CancelStep", "fmi2GetStatus", "fmi2GetRealStatus", "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus", "fmi2GetStringStatus",
    # Model Exchange
    "fmi2EnterEventMode", "fmi2NewDiscreteStates", "fmi2EnterContinuousTimeMode", "fmi2CompletedIntegratorStep",
    "fmi2SetTime", "fmi2SetContinuousStates", "fmi2GetDerivatives", "fmi2GetEventIndicators",
    "fmi2GetContinuousStates", "fmi2GetNominalsOfContinuousStates",
}
# The FMI 3.0 functions, as fmi3Functions.h (shipped with fmpy) names them: the same library
# serves the FMI 3.0 FMUs of dist/fmi3.
FMI3 = set(re.findall(r"#define\s+(fmi3\w+)\s+fmi3FullName\(",
                      (pathlib.Path(fmpy.__file__).parent / "c-code" / "fmi3Functions.h").read_text()))
# DLLs every Windows (7 and later) has; no compiler runtime (libgcc_s, libwinpthread, libstdc++).
SYSTEM_DLLS = {"kernel32.dll", "ntdll.dll", "msvcrt.dll", "userenv.dll", "ws2_32.dll", "advapi32.dll",
               "bcrypt.dll", "bcryptprimitives.dll", "ucrtbase.dll", "user32.dll", "shell32.dll", "ole32.dll"}


def members(fmu):
    with zipfile.ZipFile(fmu) as z:
        return {i.filename: i for i in z.infolist()}


def read(fmu, name):
    with zipfile.ZipFile(fmu) as z:
        return z.read(name)


def model_name(fmu):
    return ET.fromstring(read(fmu, "modelDescription.xml")).attrib["modelName"]


@pytest.fixture(scope="module")
def extracted():
    """Every FMU of dist/ extracted (the harness's shared extraction, read only)."""
    return {fmu.stem: pathlib.Path(cached_extraction(fmu)) for fmu in DIST}


def test_every_model_is_packaged_with_its_documentation_text():
    assert {f.stem for f in DIST} >= set(fmupack.models())
    for name in fmupack.models():
        assert (fmupack.MD_DIR / f"{name}.md").exists(), f"write modelDescription/{name}.md (what it models, equations, signs)"


@pytest.mark.parametrize("fmu", DIST, ids=lambda p: p.stem)
def test_fmu_holds_linux64_and_win64(fmu):
    m = members(fmu)
    name = model_name(fmu)
    assert f"binaries/linux64/{name}.so" in m
    assert f"binaries/win64/{name}.dll" in m, "no win64 binary: install the MinGW-w64 toolchain (scripts/setup)"
    assert read(fmu, f"binaries/win64/{name}.dll")[:2] == b"MZ"
    assert read(fmu, f"binaries/linux64/{name}.so")[:4] == b"\x7fELF"


@pytest.mark.parametrize("fmu", DIST, ids=lambda p: p.stem)
def test_shared_libraries_export_the_fmi_functions_only(fmu, extracted):
    """The 44 FMI 2.0 functions, the 75 of FMI 3.0 (the binary is shared with dist/fmi3), and
    nothing else."""
    assert len(FMI3) == 75
    name = model_name(fmu)
    so = extracted[fmu.stem] / "binaries" / "linux64" / f"{name}.so"
    nm = subprocess.run(["nm", "-D", "--defined-only", str(so)], capture_output=True, text=True, check=True).stdout
    so_syms = {line.split()[-1] for line in nm.splitlines() if line.strip()}
    assert so_syms == FMI2 | FMI3, f"extra: {sorted(so_syms - FMI2 - FMI3)}, missing: {sorted((FMI2 | FMI3) - so_syms)}"
    dll = extracted[fmu.stem] / "binaries" / "win64" / f"{name}.dll"
    dump = subprocess.run(["x86_64-w64-mingw32-objdump", "-p", str(dll)], capture_output=True, text=True, check=True).stdout
    table = dump.split("[Ordinal/Name Pointer] Table", 1)[1].split("\n\n", 1)[0]
    dll_syms = set(re.findall(r"^\s*\[\s*\d+\]\s+(\S+)$", table, re.M))
    assert dll_syms == FMI2 | FMI3, f"extra: {sorted(dll_syms - FMI2 - FMI3)}, missing: {sorted((FMI2 | FMI3) - dll_syms)}"


@pytest.mark.parametrize("fmu", DIST, ids=lambda p: p.stem)
def test_win64_dll_imports_system_dlls_only(fmu, extracted):
    name = model_name(fmu)
    dll = extracted[fmu.stem] / "binaries" / "win64" / f"{name}.dll"
    dump = subprocess.run(["x86_64-w64-mingw32-objdump", "-p", str(dll)], capture_output=True, text=True, check=True).stdout
    assert re.search(r"^Time/Date\s+Thu Jan  1 00:00:00 1970$", dump, re.M), "no link time in the PE header (reproducible)"
    imports = {d.lower() for d in re.findall(r"DLL Name: (\S+)", dump)}
    assert "kernel32.dll" in imports
    foreign = {d for d in imports if d not in SYSTEM_DLLS and not d.startswith("api-ms-win-")}
    assert not foreign, f"non-system DLLs imported: {sorted(foreign)}"


def test_generation_tool_and_date():
    version = tomllib.loads((ROOT / "Cargo.toml").read_text())["package"]["version"]
    epoch = int(subprocess.run(["git", "log", "-1", "--format=%ct"], cwd=ROOT, capture_output=True, text=True, check=True).stdout)
    when = datetime.datetime.fromtimestamp(epoch, datetime.timezone.utc)
    for fmu in DIST:
        root = ET.fromstring(read(fmu, "modelDescription.xml")).attrib
        assert root["generationTool"] == f"gearfmu {version}"
        assert root["generationDateAndTime"] == when.strftime("%Y-%m-%dT%H:%M:%SZ"), "commit date (rebuild: scripts/build-fmus)"
        dos = when.timetuple()[:5] + (when.second // 2 * 2,)  # zip times have 2 s resolution
        for info in members(fmu).values():
            assert info.date_time == dos, info.filename
        # Everything but generationDateAndTime is the committed file.
        committed = (ROOT / "modelDescription" / f"{fmu.stem}.xml").read_text()
        assert fmupack.stamp_xml(committed, when) == read(fmu, "modelDescription.xml").decode()


def test_two_builds_give_identical_bytes(tmp_path, extracted):
    """Packaging the same binaries again gives the same archive bytes (fixed order, times,
    modes, compression). The binaries themselves come from cargo, deterministic for one
    commit and toolchain."""
    for n in (1, 2):
        bins = []
        for platform, ext in (("linux64", "so"), ("win64", "dll")):
            libs = {f.stem: extracted[f.stem] / "binaries" / platform / f"{model_name(f)}.{ext}" for f in DIST}
            # One shared library serves every model: the binaries of all FMUs are the same file.
            assert len({p.read_bytes() for p in libs.values()}) == 1
            bins.append((platform, str(next(iter(libs.values())))))
        fmupack.build(tmp_path / f"dist{n}", bins)
    for fmu in DIST:
        a = (tmp_path / "dist1" / fmu.name).read_bytes()
        assert a == (tmp_path / "dist2" / fmu.name).read_bytes()
        assert a == fmu.read_bytes(), f"{fmu.name} differs from a rebuild of the same commit"


@pytest.mark.parametrize("fmu", DIST, ids=lambda p: p.stem)
def test_icon(fmu):
    img = Image.open(io.BytesIO(read(fmu, "model.png")))
    assert img.format == "PNG" and img.size == (128, 128)
    alpha = np.asarray(img.convert("RGBA"))[:, :, 3]
    assert 0.2 < (alpha > 0).mean() < 0.9, "a drawn shape on a transparent background"


@pytest.mark.parametrize("fmu", DIST, ids=lambda p: p.stem)
def test_documentation_page_is_strict_xhtml_with_every_variable(fmu):
    page = read(fmu, "documentation/index.html").decode("utf-8")
    assert page.startswith("<!DOCTYPE html>")
    root = ET.fromstring(page.split("\n", 1)[1])  # strict XML parse: every tag closed, entities valid
    ns = {"h": "http://www.w3.org/1999/xhtml"}
    text = "".join(root.itertext())
    md = ET.fromstring(read(fmu, "modelDescription.xml"))
    assert md.attrib["description"] in text
    for sv in md.find("ModelVariables"):
        name = re.sub(r"\[\d+\]$", "", sv.attrib["name"])
        assert name in text, f"variable {name} in the page"
    table = [t for t in root.iter("{http://www.w3.org/1999/xhtml}table") if "causality" in "".join(t.itertext())]
    assert table, "the variable table"
    assert len(table[0].findall(".//h:tr", ns)) == len(fmupack.grouped(list(fmupack.read_model(ROOT / "modelDescription" / f"{fmu.stem}.xml")[1]))) + 1
    for word in ("Sign conventions", "Equations"):
        assert word in text
    # Math typeset as MathML: no TeX delimiters left outside code.
    code = (f"{{{XHTML}}}code", f"{{{XHTML}}}pre")
    prose = "".join((e.text or "") for e in root.iter() if e.tag not in code) + "".join((e.tail or "") for e in root.iter())
    assert "$$" not in prose, "raw $$ in the page"
    if "$" in (ROOT / "modelDescription" / f"{fmu.stem}.md").read_text():
        assert any(True for _ in root.iter(f"{{{MATHML}}}math")), "the model text's math as MathML"
    for img in root.iter("{http://www.w3.org/1999/xhtml}img"):
        assert f"documentation/{img.attrib['src']}" in members(fmu), img.attrib["src"]
    if fmu.stem == "GearStage":
        assert any(True for _ in root.iter("{http://www.w3.org/1999/xhtml}img")), "GearStage shows the example plot"


def chromium():
    for c in ("chromium-headless-shell", "chromium", "chromium-browser", "google-chrome"):
        if shutil.which(c):
            return shutil.which(c)
    return None


@pytest.mark.parametrize("fmu", DIST, ids=lambda p: p.stem)
def test_documentation_page_renders_in_headless_chromium(fmu, extracted, tmp_path):
    exe = chromium()
    if exe is None:
        pytest.fail("no headless Chromium: run scripts/setup (chromium-headless-shell)")
    page = extracted[fmu.stem] / "documentation" / "index.html"
    shot = tmp_path / "shot.png"
    subprocess.run([exe, "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--window-size=1100,6000",
                    f"--screenshot={shot}", page.as_uri()], capture_output=True, check=True, timeout=120)
    px = np.asarray(Image.open(shot).convert("RGB")).astype(int)
    dark = (px.sum(axis=2) < 200).mean()
    assert 0.005 < dark < 0.3, f"text on a light page ({dark:.3f} dark)"
    figure = fmupack.figure(fmu.stem)
    if figure is not None:
        # The picture is drawn: matplotlib's first line colour (#1f77b4) is on the page.
        blue = (np.abs(px - np.array([31, 119, 180])).sum(axis=2) < 30).sum()
        assert blue > 200, "the figure is rendered"


def test_book_chapters_are_generated_from_the_same_text_and_table():
    """docs/src/models/<Model>.md (and the sign conventions, the ranges) are current: the same
    text and variable table as the FMU's page; README's list of the FMUs too."""
    assert fmupack.book(check=True) == [], "run .venv/bin/python scripts/fmupack.py book"
    assert fmupack.readme(check=True) == [], "run .venv/bin/python scripts/fmupack.py readme"
    summary = (ROOT / "docs" / "src" / "SUMMARY.md").read_text()
    for name in fmupack.models():
        chapter = (ROOT / "docs" / "src" / "models" / f"{name}.md").read_text()
        assert fmupack.table_md(fmupack.read_model(fmupack.MD_DIR / f"{name}.xml")[1]) in chapter
        assert f"(models/{name}.md)" in summary, f"add models/{name}.md to docs/src/SUMMARY.md"


# The two tests that run scripts/build-fmus share target/release (one cleans it): one worker.
@pytest.mark.xdist_group("cargo_build")
def test_clean_rebuild_gives_identical_fmus(tmp_path):
    """Two builds of the same commit: the gearfmu crate is compiled again from scratch (linux64
    and win64) and packaged into another folder; every FMU is byte-identical to dist/."""
    for target in ([], ["--target", "x86_64-pc-windows-gnu"]):
        subprocess.run(["cargo", "clean", "--quiet", "--release", "-p", "gearfmu", *target], cwd=ROOT, check=True)
    env = dict(os.environ, GEARFMU_DIST=str(tmp_path))
    subprocess.run(["bash", "scripts/build-fmus"], cwd=ROOT, env=env, check=True, capture_output=True)
    for fmu in DIST:
        assert (tmp_path / fmu.name).read_bytes() == fmu.read_bytes(), f"{fmu.name} differs after a clean rebuild"


@pytest.mark.xdist_group("cargo_build")
def test_without_the_windows_linker_the_build_says_so_and_makes_linux64_fmus(tmp_path):
    env = dict(os.environ, GEARFMU_DIST=str(tmp_path), GEARFMU_MINGW_GCC="no-such-mingw-gcc")
    r = subprocess.run(["bash", "scripts/build-fmus"], cwd=ROOT, env=env, capture_output=True, text=True, check=True)
    notes = [line for line in r.stdout.splitlines() if "win64 skipped" in line]
    assert len(notes) == 1 and "no-such-mingw-gcc not found" in notes[0] and "linux64-only" in notes[0], r.stdout
    from fmpy.validation import validate_fmu

    for fmu in DIST:
        built = tmp_path / fmu.name
        names = set(members(built))
        assert f"binaries/linux64/{model_name(built)}.so" in names
        assert not any(n.startswith("binaries/win64/") for n in names)
        assert validate_fmu(str(built)) == []


def test_gearstage_picture_is_the_example_plot():
    """modelDescription/GearStage.png (the picture in the FMU's page and the README) is the
    plot scripts/run-example draws from the current FMU (examples/seed003_rated.py)."""
    subprocess.run([sys.executable, str(ROOT / "examples" / "seed003_rated.py")], cwd=ROOT, check=True, capture_output=True)
    fresh = np.asarray(Image.open(ROOT / "out" / "seed003_rated.png").convert("RGB")).astype(int)
    kept = np.asarray(Image.open(ROOT / "modelDescription" / "GearStage.png").convert("RGB")).astype(int)
    assert fresh.shape == kept.shape
    assert np.mean(np.abs(fresh - kept)) < 0.5, "regenerate: scripts/run-example, then copy out/seed003_rated.png"
