"""Issue 8: the new mesh physics is off by default and the defaults keep the results of the
model before it bit for bit. Each case of `defaults_golden.CASES` (GearStage at rated load
and in two rattles, with `noPulling` events; the Drivetrain start-up) is run in today's FMU
and its outputs are hashed: the hashes must equal those written from the FMUs of commit
c17bfea, the last commit before issue 8 (`tests/golden/pre_issue8.json`)."""
import json
import pathlib

import pytest
from conftest import ROOT
from defaults_golden import CASES, key, run

GOLDEN = json.loads((pathlib.Path(__file__).parents[1] / "golden" / "pre_issue8.json").read_text())


@pytest.mark.parametrize("fmu,scenario,stop,outs", CASES, ids=[key(c[0], c[1]) for c in CASES])
def test_default_results_are_those_before_issue_8_bit_for_bit(fmu, scenario, stop, outs):
    now = run(ROOT / "dist", fmu, scenario, stop, outs)
    then = GOLDEN[key(fmu, scenario)]
    assert now["rows"] == then["rows"]
    changed = {n: (then["final"][n], now["final"][n]) for n in outs
               if now["final"][n] != then["final"][n]}
    assert now["sha256"] == then["sha256"], f"outputs differ from before issue 8; final values (then, now): {changed}"
