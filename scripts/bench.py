"""Benchmark report (not a test): gearfmu through the Rust master and fmpy, against a peer on
the same work: scipy's solve_ivp integrating the same equations (tests/python/reference.py)
at the same tolerance. Prints a table with ratios measured in this one run and writes
out/bench.csv, out/bench.md and out/bench.png."""
import pathlib
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "python"))
import fmpy  # noqa: E402
import numpy as np  # noqa: E402
from conftest import GEARSTAGE, read_scenario  # noqa: E402
from reference import fmu_defaults, seed003_rated  # noqa: E402

REPEATS = 5


def sweep_throughput():
    """Points per second of the 641-point seed 003 bifurcation sweep (scripts/analyze
    defaults: 400 transient periods, 100 section points, 200 Lyapunov renormalisations),
    serial and on a 2-worker LocalCluster, and the Dask per-task overhead."""
    sys.path.insert(0, str(ROOT / "python"))
    from gearfmu import nondim
    from gearfmu.executor import DaskExecutor
    from gearfmu.sweep import Case, Settings, grid, sweep

    case = Case(nondim.Dimensionless())
    st = Settings(transient=400, samples=100, per_period=1, lyapunov=200)
    w = grid("0.4:2.0:641")
    print("[bench] bifurcation sweep, 641 points, serial", flush=True)
    t0 = time.perf_counter()
    serial = sweep(case, "omega", w, st, chunk=4)
    t_serial = time.perf_counter() - t0
    print("[bench] bifurcation sweep, 641 points, LocalCluster of 2 workers", flush=True)
    ex = DaskExecutor(n_workers=2)
    try:
        ex.client.run(lambda: None)
        t0 = time.perf_counter()
        dask = sweep(case, "omega", w, st, executor=ex, chunk=4)
        t_dask = time.perf_counter() - t0
        t0 = time.perf_counter()
        ex.client.gather([ex.client.submit(lambda i: i, i, pure=False) for i in range(400)])
        overhead = (time.perf_counter() - t0) / 400
    finally:
        ex.close()
    same = all(np.array_equal(a.u, b.u) and a.lyapunov == b.lyapunov for a, b in zip(serial, dask))
    print(f"[bench] Dask results identical to serial: {same}")
    return [
        ("bifurcation sweep points/s, 2-worker LocalCluster (641 points)", 641 / t_dask, 641 / t_serial, "serial, same sweep"),
        ("sweep cost per point, serial [s]", t_serial / 641, float("nan"), ""),
        ("Dask per-task overhead, 400 empty tasks [ms]", overhead * 1e3, float("nan"), ""),
    ]


def best_of(n, f, label):
    best = float("inf")
    for i in range(n):
        t0 = time.perf_counter()
        f()
        dt = time.perf_counter() - t0
        best = min(best, dt)
        print(f"  {label} run {i + 1}/{n}: {dt:.4f} s", flush=True)
    return best


def main():
    stop, step, sv = read_scenario("seed003_rated")
    print("[bench] Rust master (fmi crate)", flush=True)
    out = subprocess.run(
        ["cargo", "run", "--quiet", "--release", "--example", "bench_master", "--", GEARSTAGE,
         str(ROOT / "tests/scenarios/seed003_rated.txt"), str(REPEATS)],
        cwd=ROOT, check=True, capture_output=True, text=True,
    )
    sys.stderr.write(out.stderr)
    rust = {k: float(v) for k, v in (l.split("=") for l in out.stdout.split())}

    print("[bench] fmpy simulate_fmu", flush=True)
    outputs = ["mesh.delta", "mesh.force", "flange_a.w", "flange_b.w"]
    t_fmpy = best_of(REPEATS, lambda: fmpy.simulate_fmu(GEARSTAGE, stop_time=stop, output_interval=step, step_size=step, start_values=sv, output=outputs), "fmpy")

    print("[bench] peer: scipy solve_ivp on the same equations, rtol 1e-8", flush=True)
    ode = seed003_rated(sv, fmu_defaults(GEARSTAGE))
    y0 = ode.equilibrium_start(sv["w_a_start"])
    t_eval = np.arange(0, stop + step / 2, step)
    peers = {}
    for method in ["RK45", "DOP853"]:
        ode.rhs_calls = 0
        holder = {}
        t = best_of(REPEATS, lambda: holder.update(r=ode.solve(y0, t_eval, rtol=1e-8, method=method)), method)
        peers[method] = (t, holder["r"].nfev / stop)

    rows = [
        ("simulated s per wall s, Rust master", rust["rust_sim_per_wall"], rust["direct_sim_per_wall"], "model called directly (no FMI layer)"),
        ("simulated s per wall s, Rust master (scipy peer)", rust["rust_sim_per_wall"], stop / peers["RK45"][0], "scipy RK45"),
        ("simulated s per wall s, fmpy", stop / t_fmpy, stop / peers["DOP853"][0], "scipy DOP853"),
        ("RHS evaluations per simulated s", rust["rhs_per_sim_s"], peers["RK45"][1], "scipy RK45"),
        ("RHS evaluations per simulated s (DOP853 peer)", rust["rhs_per_sim_s"], peers["DOP853"][1], "scipy DOP853"),
        ("internal steps per simulated s", rust["steps_per_sim_s"], float("nan"), ""),
        ("fmi2DoStep of zero length [ns]", rust["zero_step_ns"], float("nan"), ""),
        ("fmi2DoStep inside the last internal step [ns]", rust["dense_step_ns"], float("nan"), ""),
        ("fmi2GetReal of 4 outputs [ns]", rust["get_real4_ns"], float("nan"), ""),
    ] + sweep_throughput()
    md = ["| metric | gearfmu | peer | peer value | ratio gearfmu/peer |", "|---|---|---|---|---|"]
    for name, ours, peer, pname in rows:
        ratio = ours / peer if peer == peer else float("nan")
        md.append(f"| {name} | {ours:.4g} | {pname or '-'} | {peer:.4g} | {ratio:.3g} |")
    table = "\n".join(md)
    print()
    print(f"seed 003 gear, 12 kW at 1450 rpm, TE + backlash + Fourier stiffness, rtol 1e-8, {stop} s, communication step {step} s")
    print(table)
    (ROOT / "out").mkdir(exist_ok=True)
    (ROOT / "out" / "bench.md").write_text(table + "\n")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    labels = ["gearfmu\nRust master", "gearfmu\nmodel direct", "gearfmu\nfmpy", "scipy RK45\nsame ODE", "scipy DOP853\nsame ODE"]
    vals = [rust["rust_sim_per_wall"], rust["direct_sim_per_wall"], stop / t_fmpy, stop / peers["RK45"][0], stop / peers["DOP853"][0]]
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.bar(labels, vals, color=["C0", "C0", "C0", "C7", "C7"])
    ax.set_yscale("log")
    ax.set_ylabel("simulated s per wall-clock s")
    ax.set_title("seed 003 gear, 1450 rpm, rated load, rtol 1e-8, 0.1 s at 1e-4 s")
    for i, v in enumerate(vals):
        ax.text(i, v, f"{v:.3g}", ha="center", va="bottom")
    fig.tight_layout()
    fig.savefig(ROOT / "out" / "bench.png", dpi=110)
    with open(ROOT / "out" / "bench.csv", "w") as f:
        f.write("metric,gearfmu,peer,peer_value\n")
        for name, ours, peer, pname in rows:
            f.write(f"{name},{ours},{pname},{peer}\n")


if __name__ == "__main__":
    main()
