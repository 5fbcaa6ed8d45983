"""`scripts/analyze`: named analysis cases on dist/GearStage.fmu, with progress on stderr.

    scripts/analyze bifurcation --case seed003 --omega 0.4:2.0:641 --out out/seed003
    scripts/analyze poincare    --case seed003 --omega-at 1.092 --out out/seed003
    scripts/analyze spectrum    --case seed003 --omega-at 1.092 --out out/seed003
    scripts/analyze resonance   --case seed003 --omega 0.6:1.4:81 --out out/resonance
    scripts/analyze regions     --case seed003 --omega 0.4:2.0:41 --vary f_sr:0:0.6:25 --out out/regions

Every command writes CSV next to its PNG. `--scheduler tcp://host:8786` runs the sweep on an
existing Dask cluster, `--workers N` on a LocalCluster of N processes, `--serial` here.
"""
import argparse
import csv
import math
import pathlib
import sys
import time

import numpy as np

from . import nondim, plots
from .executor import DaskExecutor, stderr_progress
from .fmu import GEARSTAGE
from .sweep import Case, Settings, grid, poincare, sweep

def _seed004_gear():
    """Seed 004: m_red = 3.123e-3 kg (the seed 003 gear's inertias scaled), C_max = 4e5 N/mm,
    eps = 1.569, kappa = 0.5879, so the mean (median) stiffness C_s = C_max (kappa + (eps-1)(1-kappa))."""
    g = nondim.Gear()
    s = 3.123e-3 / g.m_red
    c_s = 4e8 * (0.5879 + 0.569 * (1 - 0.5879))
    return nondim.Gear(J_a=g.J_a * s, J_b=g.J_b * s, k_mean=c_s)


CASES = {
    # Seed 003, Fig. 2: h = 0.06, alpha = 0.065, f_sr = 0.044, f_e = 0.1.
    "seed003": Case(nondim.Dimensionless(h=0.06, alpha=0.065, f_sr=0.044, f_e=0.1, omega=1.092)),
    # Seed 004: rectangular stiffness the only excitation (no TE), linear damping D = 0.062 in
    # contact and in the gap (k = k_m), omega = nu_s = mesh frequency / sqrt(C_s/m_red). The
    # static load is not given by the paper: f_sr = 1 (static deflection = half the backlash).
    "seed004": Case(nondim.Dimensionless(h=0.062, alpha=0.0, f_sr=1.0, f_e=0.0, omega=0.9),
                    gear=_seed004_gear(), stiffness=nondim.rectangular(1.569, 0.5879)),
}


def case_of(a):
    from dataclasses import replace

    base = replace(CASES[a.case], rtol=a.rtol)
    nd = base.nd
    for k in ("h", "alpha", "f_sr", "f_e"):
        v = getattr(a, k)
        if v is not None:
            nd = nd.replace(**{k: v})
    if getattr(a, "omega_at", None) is not None:
        nd = nd.replace(omega=a.omega_at)
    return replace(base, nd=nd)


def executor_of(a):
    if a.serial:
        return None
    return DaskExecutor(scheduler=a.scheduler, n_workers=a.workers)


def title(case):
    nd = case.nd
    return f"h={nd.h:g}, alpha={nd.alpha:g}, f_sr={nd.f_sr:g}, f_e={nd.f_e:g}"


def cmd_bifurcation(a, out):
    case = case_of(a)
    st = Settings(transient=a.transient, samples=a.samples, per_period=1, lyapunov=a.lyapunov)
    ex = executor_of(a)
    t0 = time.time()
    param = a.param
    values = grid(a.values if a.values else a.omega)
    pts = sweep(case, param, values, st, executor=ex, progress=stderr_progress(), chunk=a.chunk)
    dt = time.time() - t0
    if ex:
        ex.close()
    name = "bifurcation" if param == "omega" else f"bifurcation_{param}"
    with open(out / f"{name}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow([param, "u", "udot", "lyapunov"])
        for p in pts:
            for u, ud in zip(p.u, p.udot):
                w.writerow([repr(p.value), repr(float(u)), repr(float(ud)), repr(p.lyapunov)])
    at = "" if param == "omega" else f"omega={case.nd.omega:g}, "
    plots.bifurcation(pts, out / f"{name}.png", title=f"seed 003 form: {at}{title(case)}", xlabel=param)
    print(f"[analyze] {len(pts)} points in {dt:.1f} s ({len(pts) / dt:.1f} points/s): "
          f"{out / (name + '.csv')}, {out / (name + '.png')}", file=sys.stderr)



def cmd_poincare(a, out):
    case = case_of(a)
    u, ud = poincare(case, n=a.n, transient=a.transient)
    from .sweep import sample
    from .fmu import cached_slave

    s = cached_slave(GEARSTAGE)
    s.start(case.start_values())
    _, orbit = sample(s, case, Settings(transient=a.transient, samples=min(a.n, 200), per_period=64))
    name = f"poincare_{case.nd.omega:g}"
    np.savetxt(out / f"{name}.csv", np.column_stack([u, ud]), delimiter=",", header="u,udot", comments="")
    plots.poincare(u, ud, out / f"{name}.png", title=f"omega={case.nd.omega:g}, {title(case)}", orbit=orbit)
    print(f"[analyze] {len(u)} section points: {out / (name + '.png')}", file=sys.stderr)


def cmd_spectrum(a, out):
    from .spectrum import amplitude

    case = case_of(a)
    f, amp = amplitude(case, periods=a.n, transient=a.transient)
    name = f"spectrum_{case.nd.omega:g}"
    np.savetxt(out / f"{name}.csv", np.column_stack([f, amp]), delimiter=",", header="frequency,amplitude", comments="")
    plots.spectrum(f, amp, case.nd.omega, out / f"{name}.png", title=f"omega={case.nd.omega:g}, {title(case)}")
    print(f"[analyze] spectrum: {out / (name + '.png')}", file=sys.stderr)


def cmd_resonance(a, out):
    case = case_of(a)
    st = Settings(transient=a.transient, samples=a.samples, per_period=32)
    ex = executor_of(a)
    w = grid(a.omega)
    up = sweep(case, "omega", w, st, mode="up", executor=ex, progress=stderr_progress("[analyze up]"))
    down = sweep(case, "omega", w, st, mode="down", executor=ex, progress=stderr_progress("[analyze down]"))
    if ex:
        ex.close()
    with open(out / "resonance.csv", "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["direction", "omega", "u_max", "u_min", "u_rms", "frac_drive", "frac_gap", "frac_back", "impacts", "region"])
        for d, pts in (("up", up), ("down", down)):
            for p in pts:
                s = p.stats["u"]
                wr.writerow([d, p.value, s["max"], s["min"], s["rms"], p.frac_drive, p.frac_gap, p.frac_back, p.impacts, plots.region(p)])
    plots.resonance(up, down, out / "resonance.png", title=f"continuation up/down: {title(case)}")
    for d, pts in (("up", up), ("down", down)):
        for i in plots.jumps(pts):
            print(f"[analyze] jump {d} between omega {pts[i].value:.4f} and {pts[i + 1].value:.4f}", file=sys.stderr)


def cmd_regions(a, out):
    case = case_of(a)
    name, lo, hi, n = a.vary.split(":")
    ys = np.linspace(float(lo), float(hi), int(n))
    xs = grid(a.omega)
    st = Settings(transient=a.transient, samples=a.samples, per_period=32)
    ex = executor_of(a)
    classes = []
    with open(out / "regions.csv", "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["omega", name, "frac_drive", "frac_gap", "frac_back", "impacts", "region"])
        for y in ys:
            pts = sweep(case.with_param(name, y), "omega", xs, st, executor=ex,
                        progress=stderr_progress(f"[analyze {name}={y:g}]"))
            classes.append([plots.region(p) for p in pts])
            for p in pts:
                wr.writerow([p.value, y, p.frac_drive, p.frac_gap, p.frac_back, p.impacts, plots.region(p)])
    if ex:
        ex.close()
    plots.region_map(xs, ys, classes, out / "regions.png", "omega", name, title=f"mesh regions: {title(case)}")


def main(argv=None):
    ap = argparse.ArgumentParser(prog="scripts/analyze", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("command", choices=["bifurcation", "poincare", "spectrum", "resonance", "regions"])
    ap.add_argument("--case", default="seed003", choices=sorted(CASES))
    ap.add_argument("--omega", default="0.4:2.0:641", help="grid a:b:n")
    ap.add_argument("--omega-at", type=float, default=None, help="single omega (poincare, spectrum, bifurcation in another parameter)")
    ap.add_argument("--param", default="omega", help="bifurcation parameter: omega, h, alpha, f_sr, f_e")
    ap.add_argument("--values", default=None, help="grid a:b:n of --param (default: --omega)")
    ap.add_argument("--vary", default="f_sr:0:0.6:13", help="regions: name:a:b:n")
    for k in ("h", "alpha", "f_sr", "f_e"):
        ap.add_argument(f"--{k}", type=float, default=None)
    ap.add_argument("--transient", type=int, default=400, help="excitation periods before sampling")
    ap.add_argument("--samples", type=int, default=100, help="section points per omega")
    ap.add_argument("--lyapunov", type=int, default=200, help="renormalisations per omega (0: none)")
    ap.add_argument("--n", type=int, default=3000, help="points (poincare) or periods (spectrum)")
    ap.add_argument("--rtol", type=float, default=1e-9)
    ap.add_argument("--chunk", type=int, default=4, help="points per Dask task")
    ap.add_argument("--scheduler", default=None, help="address of a running Dask scheduler")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster processes")
    ap.add_argument("--serial", action="store_true", help="no Dask: run in this process")
    ap.add_argument("--out", default="out/seed003")
    a = ap.parse_args(argv)
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    globals()[f"cmd_{a.command}"](a, out)


if __name__ == "__main__":
    main()
