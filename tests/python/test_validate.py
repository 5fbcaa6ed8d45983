"""fmpy validate reports no problem and fmpy simulate runs the FMU (issue 2, point 1); the
Model Exchange part on its own passes fmpy validate and fmutool -check."""
import pathlib
import re
import subprocess
import sys
import zipfile

import numpy as np
import pytest
from conftest import ROOT
from conftest import model_description
from fmpy.validation import validate_fmu

FMPY = str(pathlib.Path(sys.executable).with_name("fmpy"))
DIST = sorted((ROOT / "dist").glob("*.fmu"))


@pytest.mark.parametrize("fmu", DIST, ids=lambda p: p.stem)
def test_fmpy_validate_reports_no_problem(fmu):
    """Every FMU of dist/ (with its linux64 and win64 binaries, icon and documentation)."""
    assert validate_fmu(str(fmu)) == []
    out = subprocess.run([FMPY, "validate", str(fmu)], capture_output=True, text=True, check=True)
    assert "No problems found" in out.stdout


def test_fmpy_simulate_cli_runs(gearstage, tmp_path):
    csv = tmp_path / "out.csv"
    subprocess.run(
        [
            FMPY, "simulate", gearstage, "--output-file", str(csv), "--stop-time", "0.01",
            "--start-values", "flange_a.tau", "50",
            "--output-variables", "mesh.force", "mesh.contact",
        ],
        check=True,
        capture_output=True,
    )
    data = np.genfromtxt(csv, delimiter=",", names=True)
    assert len(data) > 10
    # From rest in the middle of the gap, the pinion torque closes the gap within ~0.4 ms
    # (delta'' = rb_a*tau_a/J_a) and the drive flanks then carry the load.
    names = data.dtype.names
    force, contact = data[names[1]], data[names[2]]
    assert contact[0] == 0 and force[0] == 0.0
    assert 1 in contact and np.max(force) > 0


ME_FMUS = [f for f in DIST if model_description(f).modelExchange is not None]
FMUTOOL = str(pathlib.Path(sys.executable).with_name("fmutool"))


@pytest.mark.parametrize("fmu", ME_FMUS, ids=lambda p: p.stem)
def test_model_exchange_alone_passes_fmpy_validate_and_fmutool(fmu, tmp_path):
    """The FMU repackaged as a Model Exchange FMU only (its <CoSimulation> element removed,
    everything else byte for byte): what an ME-only importer reads is valid on its own. fmpy
    validate (the XML, the ModelStructure's derivatives and their states, the binaries) and
    fmutool -check (the FMI 2.0 XSD and its semantic checks) find nothing; fmpy reads nx =
    the <Derivatives> and the numberOfEventIndicators; the ModelExchange modelIdentifier is
    the binary's name."""
    me_only = tmp_path / fmu.name
    with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(me_only, "w", zipfile.ZIP_DEFLATED) as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename == "modelDescription.xml":
                text = data.decode()
                text, n = re.subn(r"\s*<CoSimulation\b[^>]*/>", "", text)
                assert n == 1, "one self-closing <CoSimulation/> element"
                data = text.encode()
            dst.writestr(item, data)
    md = model_description(str(me_only))
    assert md.coSimulation is None and md.modelExchange is not None
    assert (fmu.parent / fmu.name).exists() and md.modelExchange.modelIdentifier == fmu.stem
    full = model_description(fmu)
    assert len(md.derivatives) == len(full.derivatives) > 0
    assert md.numberOfEventIndicators == full.numberOfEventIndicators
    assert validate_fmu(str(me_only)) == []  # what `fmpy validate` runs
    out = subprocess.run([FMUTOOL, "-input", str(me_only), "-check"], capture_output=True, text=True, check=True)
    text = out.stdout + out.stderr
    assert "seems to be compliant with FMI-2.0" in text, text
    assert "No semantic error" in text, text
    info = subprocess.run([FMPY, "info", str(me_only)], capture_output=True, text=True, check=True).stdout
    assert re.search(r"FMI Type\s+Model Exchange\s*$", info, re.M), info
    assert re.search(rf"Continuous States\s+{len(md.derivatives)}\s*$", info, re.M), info
