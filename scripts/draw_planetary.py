"""Draws modelDescription/PlanetaryStage.png, the picture of the PlanetaryStage FMU's set (its
documentation page, the book chapter and the README): the default set of
modelDescription/PlanetaryStage.xml (z_s, z_p, z_r, module, pressure angle, N equally spaced
single planets), sun, planets, ring and carrier arm to scale, the three flanges with the
positive sense of their angles and torques (counter-clockwise, the same for every member), and
the lines of action of the sun-planet and ring-planet meshes that carry a positive sun torque
with the ring held: tangent to the base circles r_bj = m z_j cos(alpha)/2, through the pitch
points, at the pressure angle alpha to the common tangent.

    .venv/bin/python scripts/draw_planetary.py [out.png]"""
import math
import pathlib
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, FancyArrowPatch, Polygon  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
XML = ROOT / "modelDescription" / "PlanetaryStage.xml"
OUT = ROOT / "modelDescription" / "PlanetaryStage.png"


def defaults():
    """The start values of the set's parameters in the model description."""
    root = ET.parse(XML).getroot()
    out = {}
    for sv in root.find("ModelVariables"):
        for el in sv:
            if "start" in el.attrib:
                out[sv.attrib["name"]] = el.attrib["start"]
    return out


def outline(z, m, internal=False, phase=0.0, n=40):
    """Tooth outline of a gear with z teeth of module m: pitch radius m z/2, addendum m,
    dedendum 1.25 m, straight flanks between tip and root (a sketch, not an involute). A tooth
    centred at angle `phase` (an internal gear: a tooth pointing inward there)."""
    r = m * z / 2
    tip, root = (r - m, r + 1.25 * m) if internal else (r + m, r - 1.25 * m)
    # One tooth pitch: tip land, flank, root land, flank (fractions of the pitch).
    s = np.array([-0.16, 0.16, 0.34, 0.66, 0.84])
    rad = np.array([tip, tip, root, root, tip])
    pts = []
    for k in range(z):
        for f, rr in zip(s, rad):
            a = phase + 2 * math.pi * (k + f) / z
            pts.append((rr * math.cos(a), rr * math.sin(a)))
    return np.array(pts)


def ccw_arrow(ax, c, r, a0, label, color, size=9):
    """A counter-clockwise arc arrow of radius r around c starting at angle a0 (deg)."""
    a1 = a0 + 50
    p0 = (c[0] + r * math.cos(math.radians(a0)), c[1] + r * math.sin(math.radians(a0)))
    p1 = (c[0] + r * math.cos(math.radians(a1)), c[1] + r * math.sin(math.radians(a1)))
    ax.add_patch(FancyArrowPatch(p0, p1, connectionstyle="arc3,rad=0.3", arrowstyle="-|>", mutation_scale=12,
                                 color=color, lw=1.4))
    am = math.radians(a0 + 25)
    ax.text(c[0] + 1.18 * r * math.cos(am), c[1] + 1.18 * r * math.sin(am), label, color=color, fontsize=size,
            ha="center", va="center")


def draw(path):
    d = defaults()
    zs, zp, zr, n = int(d["z_s"]), int(d["z_p"]), int(d["z_r"]), int(d["N"])
    m = float(d["module"]) * 1e3  # mm
    alpha = float(d["pressureAngle"])
    rs, rp, rr = m * zs / 2, m * zp / 2, m * zr / 2
    rc = rs + rp
    rbs, rbp, rbr = (r * math.cos(alpha) for r in (rs, rp, rr))
    psi = [2 * math.pi * k / n for k in range(n)]

    fig, ax = plt.subplots(figsize=(9, 7.2))
    ax.set_aspect("equal")
    ax.axis("off")
    lim = rr + 2.6 * m + 14
    ax.set_xlim(-lim - 40, lim + 40)
    ax.set_ylim(-lim - 6, lim + 6)

    # Ring: internal teeth inside a rim (a tooth pointing inward at every planet, as the
    # assembly condition allows for the default set).
    ring = outline(zr, m, internal=True)
    rim = rr + 2.6 * m
    t = np.linspace(0, 2 * math.pi, 400)
    ax.add_patch(Polygon(np.vstack([np.c_[rim * np.cos(t), rim * np.sin(t)], ring[::-1], ring[-1:]]),
                         closed=True, fc="0.82", ec="none"))
    ax.add_patch(Polygon(ring, closed=True, fill=False, ec="0.35", lw=0.8))
    ax.add_patch(Circle((0, 0), rim, fill=False, ec="0.35", lw=0.8))
    # Sun: a tooth pointing at every planet (z_s psi_n / 2 pi whole for the default set).
    ax.add_patch(Polygon(outline(zs, m), closed=True, fc="#1f77b4", ec="#0d3d5e", lw=0.8, alpha=0.95))
    ax.add_patch(Circle((0, 0), 0.28 * rs, fc="white", ec="#0d3d5e", lw=0.8))
    # Planets: a gap toward the sun and toward the ring (z_p even), turned with the carrier.
    for k, a in enumerate(psi):
        c = (rc * math.cos(a), rc * math.sin(a))
        pl = outline(zp, m, phase=a + math.pi / zp)
        ax.add_patch(Polygon(pl + c, closed=True, fc="#ff7f0e", ec="#7a3d06", lw=0.8, alpha=0.9))
        ax.add_patch(Circle(c, 0.22 * rp, fc="white", ec="#7a3d06", lw=0.8))
        off = 0.55 * rp
        ax.text(c[0] + off * math.cos(a + 2.2), c[1] + off * math.sin(a + 2.2), f"planet {k + 1}", fontsize=8,
                ha="center", va="center", color="k", weight="bold")
    # Carrier: arms from the centre to the planet pins.
    for a in psi:
        ax.plot([0, rc * math.cos(a)], [0, rc * math.sin(a)], color="#2ca02c", lw=5, solid_capstyle="round", alpha=0.85)
        ax.plot(rc * math.cos(a), rc * math.sin(a), "o", color="#2ca02c", ms=7)
    ax.plot(0, 0, "o", color="#2ca02c", ms=9)

    # Lines of action for a positive (counter-clockwise) sun torque, ring held: sun-planet
    # from the sun's base circle at -alpha to the planet's at pi - alpha (from the planet
    # centre); ring-planet from the planet's base circle at alpha to the ring's at alpha
    # (angles in planet 1's frame, turned by psi_n).
    for k, a in enumerate(psi):
        rot = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
        ts = rbs * np.array([math.cos(-alpha), math.sin(-alpha)])
        tp = np.array([rc, 0]) + rbp * np.array([-math.cos(alpha), math.sin(alpha)])
        tp2 = np.array([rc, 0]) + rbp * np.array([math.cos(alpha), math.sin(alpha)])
        tr = rbr * np.array([math.cos(alpha), math.sin(alpha)])
        for (p0, p1), lab in (((ts, tp), "sun mesh"), ((tp2, tr), "ring mesh")):
            q0, q1 = rot @ p0, rot @ p1
            ax.plot([q0[0], q1[0]], [q0[1], q1[1]], color="#d62728", lw=2.4, zorder=5)
            ax.plot([q0[0], q1[0]], [q0[1], q1[1]], "o", color="#d62728", ms=3.5, zorder=5)
            if k == 0:
                qm = (q0 + q1) / 2
                ax.annotate(f"line of action,\n{lab} (F > 0)", xy=qm, xytext=(qm[0] + 38 + (25 if lab == 'ring mesh' else 0), qm[1] - 62),
                            fontsize=8, color="#d62728", ha="center",
                            arrowprops=dict(arrowstyle="-", color="#d62728", lw=0.7))
    # Base circles of planet 1's meshes (thin).
    for c, r in (((0, 0), rbs), ((rc, 0), rbp)):
        ax.add_patch(Circle(c, r, fill=False, ec="0.3", lw=0.5, ls=":"))

    # Flanges: the positive sense of angle and torque (counter-clockwise) for each member.
    ccw_arrow(ax, (0, 0), 0.62 * rs, 200, "", "#0d3d5e")
    ax.text(0, -0.05 * rs, "sun", ha="center", va="center", fontsize=9, weight="bold", color="#0d3d5e")
    ax.annotate("sun flange: sun.tau in,\nsun.phi, .w, .a out", xy=(-0.3 * rs, -0.25 * rs), xytext=(-lim - 30, -lim + 30),
                fontsize=9, color="#1f77b4", arrowprops=dict(arrowstyle="-", color="#1f77b4", lw=0.8))
    cm = rc * 0.5 * np.array([math.cos(psi[1]), math.sin(psi[1])])
    ax.annotate("carrier flange (arm): carrier.tau in,\ncarrier.phi, .w, .a out; planet pins at r_c",
                xy=cm, xytext=(-lim - 30, lim - 10), fontsize=9, color="#2ca02c",
                arrowprops=dict(arrowstyle="-", color="#2ca02c", lw=0.8))
    ax.annotate("ring flange: ring.tau in, ring.phi ... out;\nringFixed (default): held, ring.tau_support",
                xy=(rim * math.cos(-0.6), rim * math.sin(-0.6)), xytext=(lim - 90, -lim - 2), fontsize=9, color="0.25",
                arrowprops=dict(arrowstyle="-", color="0.35", lw=0.8))
    ccw_arrow(ax, (0, 0), rim + 5, 30, "+phi, +tau\n(every member)", "k", size=9)
    ax.text(rc * 0.62, 3, "r_c", fontsize=9, color="#1b5e1b", weight="bold")
    ax.set_title(f"PlanetaryStage (defaults): z_s = {zs}, z_p = {zp}, z_r = {zr}, N = {n}, module {m:g} mm, "
                 f"pressure angle {math.degrees(alpha):g} deg\nlines of action of a positive sun torque with the ring held; "
                 "angles and torques counter-clockwise positive", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


if __name__ == "__main__":
    print(draw(pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else OUT))
