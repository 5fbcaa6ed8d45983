"""gearfmu: nonlinear analysis of gear meshes with backlash on GearStage.fmu and PlanetaryStage.fmu.

    gearfmu bifurcation --case seed003 --omega 0.4:2.0:641 --out out/seed003
    gearfmu poincare    --case seed003 --omega-at 1.092 --out out/seed003
    gearfmu spectrum    --case seed003 --omega-at 1.092 --out out/seed003
    gearfmu resonance   --case seed004 --omega 0.6:1.2:61 --set mesh.k2=2000 --out out/seed004
    gearfmu resonance   --case seed004-planetary --damping f-gap --omega 0.6:1.2:31
    gearfmu regions     --case seed003 --omega 0.4:2.0:41 --vary f_sr:0:0.6:25 --out out/regions
    gearfmu variables   --filter mesh.k

Every analysis writes CSV next to its PNG in --out (default out/<case>). Cases: seed003 is
the dimensionless gear pair of Margielewicz, Gąska and Wojnar (2017, Sci. J. Silesian Univ.
Technol. Ser. Transport 97), Fig. 2; seed004 the rectangular-stiffness gear mesh of the
combined-damping study (Dynamics of Machines 2009); seed004-planetary the same mesh as the
sun - planet mesh of a double-planet planetary set on PlanetaryStage.fmu (carrier held, one
planet pair, stiff planet and ring meshes), with the study's combined damping variants
(--damping). `--set NAME=VALUE` (repeatable) sets any
FMU parameter or input by its modelDescription name on top of the case, e.g. the polynomial
damping terms mesh.k1..k3 (tooth material) and mesh.k1m..k3m (oil in the gap).

The FMU: --fmu PATH, else $GEARFMU_FMU, else dist/GearStage.fmu (PlanetaryStage.fmu for a
planetary case) of the repository the package runs from, else ./dist/. `--scheduler tcp://host:8786` runs a sweep on
an existing Dask cluster, `--workers N` on a LocalCluster of N processes, `--serial` here.
"""
from __future__ import annotations

import argparse
import csv
import os
import pathlib
import sys
import textwrap
import time
from dataclasses import replace
from typing import Any, Callable, Dict, List, Optional, Sequence

import numpy as np

from . import __version__, nondim
from .fmu import FmuNotFound, find_fmu, model_description
from .planetary import VARIANTS, PlanetaryTarget
from .params import SetError, parse_assignments
from .sweep import Case, Settings, grid, poincare, sweep, sweep_up_down
from .target import GearStageTarget


def _seed004_gear() -> nondim.Gear:
    """The combined-damping study's gear: m_red = 3.123e-3 kg (the default gear's inertias
    scaled), C_max = 4e5 N/mm, eps = 1.569, kappa = 0.5879, so the mean (median) stiffness
    C_s = C_max (kappa + (eps-1)(1-kappa))."""
    g = nondim.Gear()
    s = 3.123e-3 / g.m_red
    c_s = 4e8 * (0.5879 + 0.569 * (1 - 0.5879))
    return nondim.Gear(J_a=g.J_a * s, J_b=g.J_b * s, k_mean=c_s)


#: The named cases of --case.
CASES: Dict[str, Case] = {
    # Margielewicz, Gąska, Wojnar (2017), Fig. 2: h = 0.06, alpha = 0.065, f_sr = 0.044, f_e = 0.1.
    "seed003": Case(nondim.Dimensionless(h=0.06, alpha=0.065, f_sr=0.044, f_e=0.1, omega=1.092)),
    # The combined-damping study (Dynamics of Machines 2009): rectangular stiffness the only
    # excitation (no TE), linear damping D = 0.062 in contact and in the gap (k = k_m),
    # omega = nu_s = mesh frequency / sqrt(C_s/m_red). The static load is not given by the
    # paper: f_sr = 1 (static deflection = half the backlash). Its quadratic and cubic terms:
    # --set mesh.k2=... / mesh.k3=... / mesh.k2m=... / mesh.k3m=...
    "seed004": Case(nondim.Dimensionless(h=0.062, alpha=0.0, f_sr=1.0, f_e=0.0, omega=0.9),
                    gear=_seed004_gear(), stiffness=nondim.rectangular(1.569, 0.5879)),
    # The same mesh as the sun - planet 1 mesh of a double-planet set (PlanetaryStage), the
    # study's branch; combined damping (--damping, default e-gap: linear + quadratic in the gap).
    "seed004-planetary": Case(nondim.Dimensionless(h=0.062, alpha=0.0, f_sr=1.0, f_e=0.0, omega=0.9),
                              target=PlanetaryTarget()),
}

CASE_HELP = {
    "seed003": "Margielewicz, Gąska, Wojnar (2017), Fig. 2: cosine stiffness and transmission error, "
               "h=0.06, alpha=0.065, f_sr=0.044, f_e=0.1 (chaos near omega=1.092)",
    "seed004": "combined-damping study (Dynamics of Machines 2009): rectangular stiffness (contact ratio 1.569, "
               "k_min/k_max 0.5879), damping ratio 0.062 in contact and gap, f_sr=1",
    "seed004-planetary": "the same mesh as the sun - planet mesh of a double-planet set (PlanetaryStage.fmu, "
                         "carrier held, planet and ring meshes 1000x stiffer), combined damping (--damping)",
}

#: FMU variables the analysis itself sets per point and run on GearStage; --set refuses them
#: (a case's own: `case.target.controlled`).
CONTROLLED = GearStageTarget.controlled

#: Variables every analysis reads or sets on GearStage (a case's own: `case.target.required`).
REQUIRED = GearStageTarget.required


def _fmt(v: Any) -> str:
    return f"{v:g}" if isinstance(v, float) else str(v).lower() if isinstance(v, bool) else str(v)


def case_of(a: argparse.Namespace) -> Case:
    """The named case with the command line's overrides: --rtol, --h/--alpha/--f_sr/--f_e,
    --damping, --omega-at and the checked --set assignments (`a.overrides`)."""
    base = replace(CASES[a.case], rtol=a.rtol)
    if getattr(a, "damping", None) is not None:
        base = replace(base, target=replace(base.target, damping=a.damping))
    nd = base.nd
    for k in ("h", "alpha", "f_sr", "f_e"):
        v = getattr(a, k)
        if v is not None:
            nd = nd.replace(**{k: v})
    if getattr(a, "omega_at", None) is not None:
        nd = nd.replace(omega=a.omega_at)
    return replace(base, nd=nd).with_overrides(getattr(a, "overrides", ()))


def executor_of(a: argparse.Namespace) -> Any:
    """None (serial) for --serial, else a `DaskExecutor` (--scheduler or --workers)."""
    if a.serial:
        return None
    from .executor import DaskExecutor

    return DaskExecutor(scheduler=a.scheduler, n_workers=a.workers)


def title(case: Case) -> str:
    """Plot title: the dimensionless parameters and any --set assignments."""
    nd = case.nd
    t = f"h={nd.h:g}, alpha={nd.alpha:g}, f_sr={nd.f_sr:g}, f_e={nd.f_e:g}"
    what = case.target.describe(case)
    if what:
        t = f"{what}\n{t}"
    if case.overrides:
        t += "\n" + textwrap.fill(", ".join(f"{k}={_fmt(v)}" for k, v in case.overrides), 80)
    return t


def _progress(prefix: str = "[gearfmu]") -> Callable[[str], None]:
    from .executor import stderr_progress

    return stderr_progress(prefix)


def cmd_bifurcation(a: argparse.Namespace, out: pathlib.Path) -> None:
    """Bifurcation diagram (Poincaré section u over the parameter) and largest Lyapunov exponent."""
    from . import plots

    case = case_of(a)
    lyap = a.lyapunov if a.lyapunov is not None else (200 if case.target.lyapunov else 0)
    st = Settings(transient=a.transient, samples=a.samples, per_period=1, lyapunov=lyap)
    param = a.param
    values = grid(a.values if a.values else a.omega)
    ex = executor_of(a)
    t0 = time.time()
    try:
        pts = sweep(case, param, values, st, executor=ex, fmu=a.fmu_path, progress=_progress(), chunk=a.chunk)
    finally:
        if ex:
            ex.close()
    dt = time.time() - t0
    name = "bifurcation" if param == "omega" else f"bifurcation_{param}"
    with open(out / f"{name}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow([param, "u", "udot", "lyapunov"])
        for p in pts:
            for u, ud in zip(p.u, p.udot):
                w.writerow([repr(p.value), repr(float(u)), repr(float(ud)), repr(p.lyapunov)])
    at = "" if param == "omega" else f"omega={case.nd.omega:g}, "
    plots.bifurcation(pts, out / f"{name}.png", title=f"dimensionless form: {at}{title(case)}", xlabel=param)
    print(f"[gearfmu] {len(pts)} points in {dt:.1f} s ({len(pts) / max(dt, 1e-9):.1f} points/s): "
          f"{out / (name + '.csv')}, {out / (name + '.png')}", file=sys.stderr)


def cmd_poincare(a: argparse.Namespace, out: pathlib.Path) -> None:
    """Poincaré section of one run at --omega-at, with a densely sampled orbit behind it."""
    from . import plots
    from .fmu import cached_slave
    from .sweep import sample

    case = case_of(a)
    u, ud = poincare(case, n=a.n, transient=a.transient, fmu=a.fmu_path)
    s = cached_slave(a.fmu_path)
    s.start(case.start_values())
    _, orbit = sample(s, case, Settings(transient=a.transient, samples=min(a.n, 200), per_period=64))
    name = f"poincare_{case.nd.omega:g}"
    np.savetxt(out / f"{name}.csv", np.column_stack([u, ud]), delimiter=",", header="u,udot", comments="")
    plots.poincare(u, ud, out / f"{name}.png", title=f"omega={case.nd.omega:g}, {title(case)}", orbit=orbit)
    print(f"[gearfmu] {len(u)} section points: {out / (name + '.csv')}, {out / (name + '.png')}", file=sys.stderr)


def cmd_spectrum(a: argparse.Namespace, out: pathlib.Path) -> None:
    """Amplitude spectrum of u at --omega-at over --n excitation periods."""
    from . import plots
    from .spectrum import amplitude

    case = case_of(a)
    f, amp = amplitude(case, periods=a.n, transient=a.transient, fmu=a.fmu_path)
    name = f"spectrum_{case.nd.omega:g}"
    np.savetxt(out / f"{name}.csv", np.column_stack([f, amp]), delimiter=",", header="frequency,amplitude", comments="")
    plots.spectrum(f, amp, case.nd.omega, out / f"{name}.png", title=f"omega={case.nd.omega:g}, {title(case)}")
    print(f"[gearfmu] spectrum: {out / (name + '.csv')}, {out / (name + '.png')}", file=sys.stderr)


def cmd_resonance(a: argparse.Namespace, out: pathlib.Path) -> None:
    """Up and down continuation in omega (the state carried over): resonance curves with jumps."""
    from . import plots

    case = case_of(a)
    st = Settings(transient=a.transient, samples=a.samples, per_period=32, report="[gearfmu]")
    w = grid(a.omega)
    ex = executor_of(a)
    t0 = time.time()
    try:
        up, down = sweep_up_down(case, w, st, executor=ex, fmu=a.fmu_path, progress=_progress("[gearfmu up+down]"))
    finally:
        if ex:
            ex.close()
    print(f"[gearfmu] 2 x {len(w)} points in {time.time() - t0:.1f} s", file=sys.stderr)
    with open(out / "resonance.csv", "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["direction", "omega", "u_max", "u_min", "u_rms", "frac_drive", "frac_gap", "frac_back",
                     "impacts", "region"])
        for d, pts in (("up", up), ("down", down)):
            for p in pts:
                s = p.stats["u"]
                wr.writerow([d, p.value, s["max"], s["min"], s["rms"], p.frac_drive, p.frac_gap, p.frac_back,
                             p.impacts, plots.region(p)])
    if hasattr(case.target, "nu_scales"):
        plots.resonance_band(up, down, out / "resonance.png", title=f"continuation up/down: {title(case)}",
                             xlabel="nu_s = omega", scales=case.target.nu_scales())
    else:
        plots.resonance(up, down, out / "resonance.png", title=f"continuation up/down: {title(case)}")
    for d, pts in (("up", up), ("down", down)):
        for i in plots.jumps(pts):
            print(f"[gearfmu] jump {d} between omega {pts[i].value:.4f} and {pts[i + 1].value:.4f}", file=sys.stderr)
    print(f"[gearfmu] resonance: {out / 'resonance.csv'}, {out / 'resonance.png'}", file=sys.stderr)


def cmd_regions(a: argparse.Namespace, out: pathlib.Path) -> None:
    """Map of the mesh regions over omega and a second dimensionless parameter (--vary)."""
    from . import plots

    case = case_of(a)
    name, lo, hi, n = a.vary
    ys = np.linspace(lo, hi, n)
    xs = grid(a.omega)
    st = Settings(transient=a.transient, samples=a.samples, per_period=32)
    ex = executor_of(a)
    classes = []
    try:
        with open(out / "regions.csv", "w", newline="") as f:
            wr = csv.writer(f)
            wr.writerow(["omega", name, "frac_drive", "frac_gap", "frac_back", "impacts", "region"])
            for y in ys:
                pts = sweep(case.with_param(name, y), "omega", xs, st, executor=ex, fmu=a.fmu_path, chunk=a.chunk,
                            progress=_progress(f"[gearfmu {name}={y:g}]"))
                classes.append([plots.region(p) for p in pts])
                for p in pts:
                    wr.writerow([p.value, y, p.frac_drive, p.frac_gap, p.frac_back, p.impacts, plots.region(p)])
    finally:
        if ex:
            ex.close()
    plots.region_map(xs, ys, classes, out / "regions.png", "omega", name, title=f"mesh regions: {title(case)}")
    print(f"[gearfmu] regions: {out / 'regions.csv'}, {out / 'regions.png'}", file=sys.stderr)


def cmd_variables(a: argparse.Namespace, out: Optional[pathlib.Path]) -> None:
    """Lists the FMU's parameters and inputs (what --set takes): name, type, start, description."""
    md = model_description(a.fmu_path)
    for v in md.modelVariables:
        if v.causality not in ("parameter", "input") or v.variability == "constant":
            continue
        if a.filter and a.filter.lower() not in v.name.lower():
            continue
        rng = f" [{v.min}, {v.max}]" if v.min is not None or v.max is not None else ""
        print(f"{v.name}\t{v.type}\tstart={v.start}{rng}\t{v.description or ''}")


def _vary_arg(text: str) -> tuple:
    """argparse type of --vary name:a:b:n -> (name, a, b, n), name a dimensionless parameter."""
    try:
        name, lo, hi, n = text.split(":")
        if name not in ("h", "alpha", "f_sr", "f_e"):
            raise argparse.ArgumentTypeError(f"--vary varies h, alpha, f_sr or f_e, got {name!r}")
        return name, float(lo), float(hi), int(n)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--vary takes name:a:b:n (e.g. f_sr:0:0.6:13), got {text!r}") from None


def _grid_arg(text: str) -> str:
    """argparse type of a:b:n grids: checked here, parsed by `sweep.grid`."""
    try:
        grid(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"a grid is a:b:n (e.g. 0.4:2.0:641), got {text!r}") from None
    return text


def build_parser() -> argparse.ArgumentParser:
    """The `gearfmu` argument parser: one subcommand per analysis, plus `variables`."""
    ap = argparse.ArgumentParser(prog="gearfmu", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--version", action="version", version=f"gearfmu {__version__}")

    fmu_opt = argparse.ArgumentParser(add_help=False)
    fmu_opt.add_argument("--fmu", default=None, metavar="PATH",
                         help="the case's FMU (GearStage.fmu; PlanetaryStage.fmu for a planetary case), or a "
                              "directory holding it (default: $GEARFMU_FMU, else the repository's dist/, "
                              "else ./dist/)")

    common = argparse.ArgumentParser(add_help=False, parents=[fmu_opt])
    g = common.add_argument_group("case")
    g.add_argument("--case", default="seed003", choices=sorted(CASES),
                   help="; ".join(f"{k}: {v}" for k, v in CASE_HELP.items()) + " (default: %(default)s)")
    for k, what in (("h", "damping ratio"), ("alpha", "stiffness modulation"), ("f_sr", "static load per half gap"),
                    ("f_e", "transmission-error amplitude per half gap")):
        g.add_argument(f"--{k}", type=float, default=None, help=f"{what} (overrides the case)")
    g.add_argument("--damping", default=None, choices=list(VARIANTS),
                   help="planetary case only: the combined damping variant of the sun mesh; "
                        + "; ".join(f"{k}: {v}" for k, v in VARIANTS.items()) + " (default: e-gap)")
    g.add_argument("--set", dest="sets", action="append", default=[], metavar="NAME=VALUE",
                   help="set any FMU parameter or input by its modelDescription name, after the case's "
                        "mapping, in every FMU instance of the run (Dask workers too); repeatable; the value "
                        "is parsed by the variable's type (Real, Integer, Boolean true/false, Enumeration). "
                        "E.g. --set mesh.k2=2000 --set mesh.k3m=1e3 (polynomial damping); "
                        "`gearfmu variables` lists the names")
    g.add_argument("--rtol", type=float, default=1e-9, help="FMU solver tolerance (default: %(default)g)")
    g.add_argument("--transient", type=int, default=400,
                   help="excitation periods before sampling (default: %(default)s)")
    g.add_argument("--out", default=None, help="output directory (default: out/<case>)")

    omega_grid = argparse.ArgumentParser(add_help=False)
    omega_grid.add_argument("--omega", type=_grid_arg, default="0.4:2.0:641",
                            help="frequency grid a:b:n, omega per omega_0 (default: %(default)s)")
    samples = argparse.ArgumentParser(add_help=False)
    samples.add_argument("--samples", type=int, default=100, help="sampled periods per point (default: %(default)s)")
    omega_at = argparse.ArgumentParser(add_help=False)
    omega_at.add_argument("--omega-at", type=float, default=None, help="single frequency omega (default: the case's)")
    n_opt = argparse.ArgumentParser(add_help=False)
    n_opt.add_argument("--n", type=int, default=3000, help="section points (poincare) or periods (spectrum) "
                                                           "(default: %(default)s)")
    chunk = argparse.ArgumentParser(add_help=False)
    chunk.add_argument("--chunk", type=int, default=4, help="points per Dask task (default: %(default)s)")
    execution = argparse.ArgumentParser(add_help=False)
    e = execution.add_argument_group("execution")
    e.add_argument("--scheduler", default=None, help="address of a running Dask scheduler (tcp://host:8786)")
    e.add_argument("--workers", type=int, default=2, help="processes of the local Dask cluster (default: %(default)s)")
    e.add_argument("--serial", action="store_true", help="no Dask: run in this process")

    sub = ap.add_subparsers(dest="command", metavar="COMMAND", required=True)

    def add(name: str, parents: List[argparse.ArgumentParser], help: str) -> argparse.ArgumentParser:
        p = sub.add_parser(name, parents=parents, help=help, description=help)
        p.set_defaults(parser=p)
        return p

    b = add("bifurcation", [common, omega_grid, omega_at, samples, chunk, execution],
            "bifurcation diagram (Poincaré section over a parameter) with the largest Lyapunov exponent: "
            "bifurcation[_PARAM].csv/png")
    b.add_argument("--param", default="omega", choices=["omega", "h", "alpha", "f_sr", "f_e"],
                   help="the swept parameter (default: %(default)s; others at --omega-at)")
    b.add_argument("--values", type=_grid_arg, default=None, help="grid a:b:n of --param (default: --omega)")
    b.add_argument("--lyapunov", type=int, default=None,
                   help="renormalisations per point, 0: none (default: 200; 0 on a planetary case, whose "
                        "section state is more than (u, u'))")
    add("poincare", [common, omega_at, n_opt], "Poincaré section of one run: poincare_OMEGA.csv/png")
    add("spectrum", [common, omega_at, n_opt], "amplitude spectrum of u: spectrum_OMEGA.csv/png")
    add("resonance", [common, omega_grid, samples, execution],
        "up and down continuation in omega, jumps and hysteresis: resonance.csv/png")
    r = add("regions", [common, omega_grid, samples, chunk, execution],
            "map of the mesh regions (normal, separation, back flank) over omega and --vary: regions.csv/png")
    r.add_argument("--vary", type=_vary_arg, default="f_sr:0:0.6:13",
                   help="second axis name:a:b:n, name one of h, alpha, f_sr, f_e (default: %(default)s)")
    v = add("variables", [fmu_opt], "list the FMU's parameters and inputs (the names --set takes)")
    v.add_argument("--filter", default="", help="only names containing this text")
    return ap


def _check_fmu(a: argparse.Namespace) -> None:
    """Finds the FMU (a.fmu_path) and, for analyses, checks it and the --set assignments
    (a.overrides); errors go through the subcommand's parser (exit status 2)."""
    target = CASES[a.case].target if a.command != "variables" else GearStageTarget()
    try:
        a.fmu_path = find_fmu(a.fmu, target.fmu_name)
    except FmuNotFound as err:
        a.parser.error(str(err))
    md = model_description(a.fmu_path)
    if a.command == "variables":
        return
    names = {v.name for v in md.modelVariables}
    missing = [n for n in target.required if n not in names]
    if missing:
        a.parser.error(f"{a.fmu_path} is not a {target.model} FMU (no variable {', '.join(missing)})")
    if a.damping is not None and not hasattr(target, "damping"):
        a.parser.error(f"--damping: case {a.case} has no damping variants (a planetary case has)")
    if a.command == "bifurcation" and not target.lyapunov and (a.lyapunov or 0) > 0:
        a.parser.error(f"--lyapunov: not available on {target.model} (the restart from (u, u') at a section "
                       "needs the whole state): use --lyapunov 0")
    try:
        a.overrides = parse_assignments(a.sets, md)
    except SetError as err:
        a.parser.error(f"--set: {err}")
    for k, _ in a.overrides:
        if k in target.controlled:
            a.parser.error(f"--set {k}: the analysis sets it ({target.controlled[k]})")
    if a.overrides:
        mapped = CASES[a.case].start_values()
        for k, v in a.overrides:
            note = (" (overrides the case's dimensionless mapping: the dimensionless parameters no longer "
                    "describe the run exactly)") if k in mapped else ""
            print(f"[gearfmu] --set {k}={_fmt(v)}{note}", file=sys.stderr)


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Entry point of the `gearfmu` command (and `python -m gearfmu`); returns the exit status."""
    ap = build_parser()
    a = ap.parse_args(argv)
    _check_fmu(a)
    out = None
    if a.command != "variables":
        out = pathlib.Path(a.out or f"out/{a.case}")
        out.mkdir(parents=True, exist_ok=True)
    try:
        globals()[f"cmd_{a.command}"](a, out)
    except BrokenPipeError:  # `gearfmu variables | head`
        sys.stdout = open(os.devnull, "w")
    return 0


if __name__ == "__main__":
    sys.exit(main())
