"""Golden hashes of the default-physics runs: `defaults_golden.py <dist> <out.json>` runs each
case of CASES in the FMUs of <dist> and writes, per case, the SHA-256 of the outputs (float64,
little endian, in the order of the names) and their final values. The committed
`tests/golden/pre_issue8.json` was written from the FMUs of commit c17bfea (before issue 8);
`test_defaults_unchanged.py` checks today's FMUs against it."""
import hashlib
import json
import pathlib
import sys

import numpy as np
from conftest import read_scenario
from fmpy import simulate_fmu

# (FMU, scenario, stop time or None for the scenario's, outputs)
GS = ["flange_a.phi", "flange_b.phi", "flange_a.w", "flange_b.w", "flange_a.a", "flange_b.a",
      "mesh.delta", "mesh.te", "mesh.force", "mesh.k", "energy.stored", "energy.dissipated",
      "energy.input", "energy.excitation", "mesh.contact", "mesh.impacts"]
DT = ["motor.w", "motor.tau_el", "stage[1].force", "stage[2].force", "stage[3].force",
      "stage[4].force", "shaft[1].tau_a", "shaft[5].tau_b", "load.w"]
CASES = [
    ("GearStage", "seed003_rated", None, GS),
    ("GearStage", "rect_rattle", None, GS),
    ("GearStage", "light_rattle", None, GS),
    ("Drivetrain", "drivetrain_startup", 0.05, DT),
]


def run(dist, fmu, scenario, stop, outs):
    s_stop, step, sv = read_scenario(scenario)
    r = simulate_fmu(str(pathlib.Path(dist) / f"{fmu}.fmu"), stop_time=stop or s_stop,
                     output_interval=step, step_size=step, start_values=sv, output=outs,
                     fmi_type="CoSimulation")
    data = np.column_stack([r[n].astype("<f8") for n in outs])
    return {"sha256": hashlib.sha256(data.tobytes()).hexdigest(), "rows": len(r),
            "final": {n: float(r[n][-1]) for n in outs}}


def key(fmu, scenario):
    return f"{fmu}/{scenario}"


if __name__ == "__main__":
    dist, out = sys.argv[1], sys.argv[2]
    res = {}
    for fmu, scenario, stop, outs in CASES:
        print(f"[golden] {fmu} {scenario}", flush=True)
        res[key(fmu, scenario)] = run(dist, fmu, scenario, stop, outs)
    pathlib.Path(out).write_text(json.dumps(res, indent=1) + "\n")
