"""Example: the seed 003 gear at rated load (12 kW, 1450 rpm) with transmission error and
backlash, run through fmpy. Writes out/seed003_rated.csv and out/seed003_rated.png (mesh
force and contact state over time).

Run it with scripts/run-example (which builds the FMUs first)."""
import pathlib
import sys

import fmpy
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "python"))
from conftest import GEARSTAGE, read_scenario  # noqa: E402

OUTPUTS = ["mesh.force", "mesh.contact", "mesh.delta", "mesh.te", "mesh.k", "flange_a.w", "flange_b.w", "mesh.impacts", "solver.steps"]


def main():
    stop, step, sv = read_scenario("seed003_rated")
    marks = {"next": 0.1}

    def progress(time, recorder):
        if time >= marks["next"] * stop - 1e-12:
            print(f"  {100 * time / stop:5.1f} %  t = {time:.4f} s", flush=True)
            marks["next"] += 0.1
        return True

    print(f"GearStage, seed 003 gear at rated load, {stop} s at a communication step of {step} s")
    r = fmpy.simulate_fmu(GEARSTAGE, stop_time=stop, output_interval=step, step_size=step, start_values=sv, output=OUTPUTS, step_finished=progress)
    out = ROOT / "out"
    out.mkdir(exist_ok=True)
    csv = out / "seed003_rated.csv"
    names = ["time"] + OUTPUTS
    np.savetxt(csv, np.column_stack([r[n] for n in names]), delimiter=",", header=",".join(names), comments="", fmt="%.12g")
    f0 = sv["flange_a.tau"] / 0.0328892417275068
    fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(9, 6))
    a1.plot(r["time"] * 1e3, r["mesh.force"], lw=0.8, label="mesh.force")
    a1.axhline(f0, color="k", ls="--", lw=0.8, label=f"rated tooth force {f0:.0f} N")
    a1.set_ylabel("mesh force [N]")
    a1.legend(loc="upper right")
    a1.set_title("GearStage: seed 003 gear, 12 kW at 1450 rpm, TE 10 um at mesh order, backlash 0.2 mm")
    a2.step(r["time"] * 1e3, r["mesh.contact"], where="post", lw=0.8)
    a2.set_yticks([-1, 0, 1], ["back flank", "gap", "drive flank"])
    a2.set_xlabel("time [ms]")
    a2.set_ylabel("contact")
    fig.tight_layout()
    png = out / "seed003_rated.png"
    fig.savefig(png, dpi=120)
    print(f"wrote {csv} and {png}")
    print(f"mesh force: mean {np.mean(r['mesh.force']):.1f} N, min {np.min(r['mesh.force']):.1f} N, max {np.max(r['mesh.force']):.1f} N; "
          f"impacts {r['mesh.impacts'][-1]}; internal steps {r['solver.steps'][-1]}")


if __name__ == "__main__":
    main()
