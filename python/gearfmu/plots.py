"""matplotlib figures of the analysis results (PNG, Agg backend)."""
from __future__ import annotations

from typing import TYPE_CHECKING, Sequence

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from .fmu import PathLike  # noqa: E402

if TYPE_CHECKING:
    from .sweep import Point, Values

REGION_COLOURS = {0: "#2a9d8f", 1: "#e9c46a", 2: "#e76f51"}
REGION_NAMES = {0: "normal mesh (no separation)", 1: "separation (single-sided impacts)",
                2: "back-flank impacts (double-sided)"}


def region(p: "Point") -> int:
    """The mesh region of a sweep Point (the three regions of the combined-damping study,
    Dynamics of Machines 2009): 0 normal mesh, 1 tooth separation, 2 back-flank impacts."""
    if p.frac_back > 0 or p.stats["u"]["min"] < -1.0:
        return 2
    if p.frac_gap > 0 or p.stats["u"]["min"] < 1.0:
        return 1
    return 0


def bifurcation(points: Sequence["Point"], path: PathLike, title: str = "", xlabel: str = "omega") -> None:
    """Bifurcation diagram: the Poincaré section u of every point over its value, with the
    largest Lyapunov exponent below it when the points have one."""
    has_l = any(np.isfinite(p.lyapunov) for p in points)
    fig, axes = plt.subplots(2 if has_l else 1, 1, sharex=True, figsize=(8, 6 if has_l else 4),
                             squeeze=False, gridspec_kw={"height_ratios": [3, 1.3] if has_l else [1]})
    ax = axes[0][0]
    for p in points:
        ax.plot(np.full(len(p.u), p.value), p.u, ",k", alpha=0.6)
    ax.set_ylabel("u at the Poincaré section")
    ax.set_title(title)
    if has_l:
        bx = axes[1][0]
        x = [p.value for p in points]
        lam = [p.lyapunov for p in points]
        bx.plot(x, lam, "-", lw=0.8, color="C0")
        bx.axhline(0.0, color="k", lw=0.5)
        bx.set_ylabel("largest Lyapunov\nexponent (1/tau)")
    axes[-1][0].set_xlabel(xlabel)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def poincare(u: np.ndarray, udot: np.ndarray, path: PathLike, title: str = "",
             orbit: "tuple | None" = None) -> None:
    """Poincaré section (u, u') with the gap edges |u| = 1 and, if given, the orbit
    `(u, u')` of a densely sampled part of the run in grey."""
    fig, ax = plt.subplots(figsize=(6, 5))
    if orbit is not None:
        ax.plot(orbit[0], orbit[1], "-", color="0.8", lw=0.3)
    ax.plot(u, udot, ".", ms=1.5, color="C3")
    for x in (-1, 1):
        ax.axvline(x, color="k", lw=0.5, ls="--")
    ax.set_xlabel("u")
    ax.set_ylabel("u'")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def spectrum(f: np.ndarray, a: np.ndarray, omega: float, path: PathLike, title: str = "") -> None:
    """Amplitude spectrum (log scale) with the mesh harmonics k*omega and the natural frequency."""
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.semilogy(f, np.maximum(a, 1e-12), lw=0.7)
    for k in range(1, int(f[-1] / omega) + 1):
        ax.axvline(k * omega, color="C1", lw=0.5, ls=":")
    ax.axvline(1.0, color="C2", lw=0.8, ls="--", label="natural frequency (1)")
    ax.plot([], [], color="C1", ls=":", label="mesh harmonics k*omega")
    ax.set_xlim(0, min(f[-1], 4 * max(omega, 1.0)))
    ax.set_ylim(bottom=max(a.max() * 1e-6, 1e-12))
    ax.set_xlabel("frequency / omega_0")
    ax.set_ylabel("amplitude of u")
    ax.set_title(title)
    ax.legend(loc="upper right")
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def jumps(points: Sequence["Point"], key: str = "max", threshold: float = 0.1) -> list:
    """Indices i of a continuation sweep where u's `key` jumps between points i and i+1."""
    y = np.array([p.stats["u"][key] for p in points])
    return [i for i in range(len(y) - 1) if abs(y[i + 1] - y[i]) > threshold]


def resonance(up: Sequence["Point"], down: Sequence["Point"], path: PathLike, title: str = "",
              xlabel: str = "omega", key: str = "max") -> None:
    """Up and down resonance curves of u's `key` ('max', 'min', 'rms' or 'pp' = max - min),
    each point coloured by its mesh region, jumps marked with arrows."""
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for pts, lab, c, m in ((up, "up", "C0", "^"), (down, "down", "C3", "v")):
        x = [p.value for p in pts]
        y = [p.stats["u"][key] - p.stats["u"]["min"] if key == "pp" else p.stats["u"][key] for p in pts]
        cols = [REGION_COLOURS[region(p)] for p in pts]
        ax.plot(x, y, "-", color=c, lw=0.8, label=f"sweep {lab}")
        ax.scatter(x, y, c=cols, marker=m, s=14, zorder=3)
        for i in jumps(pts, "max"):
            ax.annotate("", xy=(x[i + 1], y[i + 1]), xytext=(x[i], y[i]),
                        arrowprops=dict(arrowstyle="->", color=c, lw=1.2))
    for r, col in REGION_COLOURS.items():
        ax.scatter([], [], color=col, label=REGION_NAMES[r])
    ax.set_xlabel(xlabel)
    ax.set_ylabel("max u" if key == "max" else key)
    ax.set_title(title)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def resonance_band(up: Sequence["Point"], down: Sequence["Point"], path: PathLike, title: str = "",
                   xlabel: str = "omega", scales: "tuple | None" = None) -> None:
    """Up and down resonance curves of max u and min u (the paper's y_max, y_min: y = (u - 1) b),
    points coloured by mesh region, the flank edges u = 1 and u = -1 dashed, jumps of max u
    marked; `scales = (nu_max/nu_s, nu_min/nu_s)` adds the two further abscissa scales of the
    combined-damping study (the frequency per the C_max and per the C_min natural frequency)."""
    fig, ax = plt.subplots(figsize=(8, 5.2 if scales else 4.5))
    for pts, lab, c, m in ((up, "up", "C0", "^"), (down, "down", "C3", "v")):
        x = [p.value for p in pts]
        cols = [REGION_COLOURS[region(p)] for p in pts]
        for key, ls in (("max", "-"), ("min", "--")):
            y = [p.stats["u"][key] for p in pts]
            ax.plot(x, y, ls, color=c, lw=0.8, label=f"{key} u, sweep {lab}")
            ax.scatter(x, y, c=cols, marker=m, s=12, zorder=3)
        ymax = [p.stats["u"]["max"] for p in pts]
        for i in jumps(pts, "max"):
            ax.annotate("", xy=(x[i + 1], ymax[i + 1]), xytext=(x[i], ymax[i]),
                        arrowprops=dict(arrowstyle="->", color=c, lw=1.2))
    for e in (1.0, -1.0):
        ax.axhline(e, color="k", lw=0.5, ls=":")
    for r, col in REGION_COLOURS.items():
        ax.scatter([], [], color=col, label=REGION_NAMES[r])
    ax.set_xlabel(xlabel)
    ax.set_ylabel("u = x/b of the observed mesh")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=6.5, ncol=2)
    if scales:
        for k, (f, lab) in enumerate(zip(scales, ("nu_max (C_max)", "nu_min (C_min)"))):
            sx = ax.secondary_xaxis(-0.16 - 0.13 * k, functions=(lambda v, f=f: v * f, lambda v, f=f: v / f))
            sx.set_xlabel(lab, fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def region_map(xs: "Values", ys: "Values", classes: Sequence[Sequence[int]], path: PathLike,
               xlabel: str, ylabel: str, title: str = "") -> None:
    """Map of the mesh regions `classes[j][i]` (see `region`) over `xs` (columns) and `ys` (rows)."""
    from matplotlib.colors import ListedColormap

    fig, ax = plt.subplots(figsize=(7, 5))
    cmap = ListedColormap([REGION_COLOURS[i] for i in range(3)])
    ax.pcolormesh(xs, ys, np.asarray(classes), cmap=cmap, vmin=-0.5, vmax=2.5, shading="nearest")
    for r, col in REGION_COLOURS.items():
        ax.scatter([], [], color=col, marker="s", label=REGION_NAMES[r])
    ax.legend(fontsize=7, loc="upper right")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
