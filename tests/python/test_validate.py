"""fmpy validate reports no problem and fmpy simulate runs the FMU (issue 2, point 1)."""
import pathlib
import subprocess
import sys

import numpy as np
import pytest
from conftest import ROOT
from fmpy.validation import validate_fmu

FMPY = str(pathlib.Path(sys.executable).with_name("fmpy"))


@pytest.mark.parametrize("fmu", sorted((ROOT / "dist").glob("*.fmu")), ids=lambda p: p.stem)
def test_every_fmu_passes_fmpy_validate(fmu):
    assert validate_fmu(str(fmu)) == []
    out = subprocess.run([FMPY, "validate", str(fmu)], capture_output=True, text=True, check=True)
    assert "No problems found" in out.stdout


def test_fmpy_validate_reports_no_problem(gearstage):
    assert validate_fmu(gearstage) == []
    out = subprocess.run([FMPY, "validate", gearstage], capture_output=True, text=True, check=True)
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
