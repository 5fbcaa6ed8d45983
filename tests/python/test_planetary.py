"""PlanetaryStage through fmpy, each result against a calculation written here:

* kinematics: with stiff, gapless meshes the set keeps Willis' equation
  `(w_s - w_c)/(w_r - w_c) = -z_r/z_s` (single planets), `+z_r/z_s` (double planets);
* static load sharing: equal sharing of equally spaced identical planets, and the unequal
  sharing that planet mesh errors give, against a linear statics calculation of the set;
* modal properties: the natural frequencies against Lin and Parker's purely rotational model
  (1999) built and solved here (scipy.linalg.eigh), with its structure: one planet mode of
  multiplicity N - 1 in which the central members do not move, rotational modes;
* mesh phasing: the mesh harmonics that reach the carrier torque are those of order l with
  l z_s/N an integer (Parker 2000), for in-phase and sequentially phased planets;
* static equilibrium start: started in equilibrium under a constant balanced load, every mesh
  stays at its static deflection.

Geometry (every test): normal module 3 mm, pressure angle 20 deg, spur gears: base radii
rb_j = m z_j cos(alpha)/2, planet centres at r_c = m (z_s + z_p)/2 (single planets).
Absolute angles in the statics: th = [sun, carrier, ring, planet 1 of each planet, planet 2
of each pair]; mesh deflections (relative to the carrier, q_j = th_j - th_c):
delta_sn = rb_s q_s + rb_1 q_1n, delta_pn = -rb_1 q_1n - rb_2 q_2n (double),
delta_rn = rb_r q_r - rb_p q_n (single) or rb_2 q_2n - rb_r q_r (double); spring deflection
x = delta - e_n (planet n's mesh error, on its sun and ring meshes), force F = k (x - b sgn F)
with the half gap b = backlash/2 on the loaded flank."""
import math
import os
import re

import numpy as np
import pytest
import scipy.linalg
from conftest import ROOT, Harness, simulate

PLANETARY = str(ROOT / "dist" / "PlanetaryStage.fmu")
MODULE = 3e-3
ALPHA = math.radians(20.0)
# Inertias and masses of the tests (not the FMU's defaults: the tests set what they use).
INERTIA = {"J_s": 4.1e-4, "J_r": 0.072, "J_c": 0.058, "J_p": 1.37e-3, "J_p2": 1.12e-3,
           "m_p": 1.3, "m_p2": 0.95}
HELD = ("sun", "carrier", "ring")
S, C, R = 0, 1, 2

# Sets used below: (z_s, z_p, z_r) single; (z_s, z_p1, z_p2, z_r) double. Each assembles:
# (z_s + z_r)/N (single) or (z_r - z_s)/N (double) an integer, and no two planets' tip circles
# (diameter m (z_p + 2)) overlap: 2 r_c sin(pi/N) > m (z_p + 2).
SINGLE = (21, 30, 81)   # N = 3: (21 + 81)/3 = 34; z_s/N = 7: planets in phase
SINGLE4 = (20, 30, 80)  # N = 4: 100/4 = 25; 2*0.075*sin(45 deg) = 0.106 > 0.096
SINGLE5 = (30, 20, 70)  # N = 5: 100/5 = 20; 2*0.075*sin(36 deg) = 0.088 > 0.066
DOUBLE = (30, 18, 18, 90)  # N = 3: (90 - 30)/3 = 20


@pytest.fixture(scope="module")
def planetary():
    if not os.path.exists(PLANETARY):
        pytest.fail("dist/PlanetaryStage.fmu missing: run scripts/build-fmus")
    return PLANETARY


def rb(z):
    return MODULE * z * math.cos(ALPHA) / 2


class Gears:
    """Tooth numbers, planets and held member of a set, with its start values."""

    def __init__(self, teeth, n, held="ring"):
        self.double = len(teeth) == 4
        if self.double:
            self.z_s, self.z_p, self.z_p2, self.z_r = teeth
        else:
            self.z_s, self.z_p, self.z_r = teeth
            self.z_p2 = self.z_p
        self.n, self.held = n, held
        self.i0 = (1 if self.double else -1) * self.z_r / self.z_s  # Willis ratio
        self.rb_s, self.rb_1, self.rb_2, self.rb_r = (rb(z) for z in (self.z_s, self.z_p, self.z_p2, self.z_r))
        self.dof = 3 + n * (2 if self.double else 1)  # absolute angles

    def values(self):
        v = {"N": self.n, "planetType": 2 if self.double else 1, "z_s": self.z_s, "z_p": self.z_p,
             "z_p2": self.z_p2, "z_r": self.z_r, "module": MODULE, "pressureAngle": ALPHA,
             **INERTIA}
        for m in HELD:
            v[f"{m}Fixed"] = m == self.held
        return v

    def rigid_speeds(self):
        """Speeds (sun, carrier, ring) of the rigid motion by Willis' equation
        w_s - w_c = i0 (w_r - w_c), the held member at rest."""
        i0 = self.i0
        if self.held == "ring":
            return np.array([1 - i0, 1.0, 0.0])
        if self.held == "sun":
            return np.array([0.0, 1.0, 1 - 1 / i0])
        return np.array([i0, 0.0, 1.0])  # carrier held

    def balanced(self, member, tau):
        """Flange torques (sun, carrier, ring): `tau` on `member`, the other free member's
        torque such that the rigid motion takes no power (tau . w = 0: static balance)."""
        w = self.rigid_speeds()
        a = HELD.index(member)
        b = next(j for j in range(3) if j != a and HELD[j] != self.held)
        t = np.zeros(3)
        t[a] = tau
        t[b] = -tau * w[a] / w[b]
        return t

    def meshes(self):
        """Every mesh as (kind, planet, incidence c on the absolute angles: delta = c . th)."""
        out = []
        n = self.n
        for p in range(n):
            p1, p2 = 3 + p, 3 + n + p
            c = np.zeros(self.dof)
            c[[S, p1]] += [self.rb_s, self.rb_1]
            c[C] -= self.rb_s + self.rb_1
            out.append(("sun", p, c))
            c = np.zeros(self.dof)
            if self.double:
                c[[p2, R]] += [self.rb_2, -self.rb_r]
                c[C] -= self.rb_2 - self.rb_r
            else:
                c[[R, p1]] += [self.rb_r, -self.rb_1]
                c[C] -= self.rb_r - self.rb_1
            out.append(("ring", p, c))
            if self.double:
                c = np.zeros(self.dof)
                c[[p1, p2]] -= [self.rb_1, self.rb_2]
                c[C] += self.rb_1 + self.rb_2
                out.append(("planet", p, c))
        return out


def quiet(k, backlash=None, d=None):
    """Start values of every mesh block: constant stiffness k[kind] (a number for all), no
    transmission error, the given backlash and damping by kind (FMU defaults where None)."""
    v = {}
    for kind in ("sun", "ring", "planet"):
        p = f"{kind}Mesh."
        v[p + "mesh.stiffnessModel"] = 1
        v[p + "mesh.k_mean"] = k[kind] if isinstance(k, dict) else k
        v[p + "te.amplitude[1]"] = 0.0
        if backlash is not None:
            v[p + "backlash"] = backlash[kind] if isinstance(backlash, dict) else backlash
        if d is not None:
            v[p + "mesh.d"] = d
    return v


def torques(t):
    return {"sun.tau": t[0], "carrier.tau": t[1], "ring.tau": t[2]}


def statics(g, tau, k, backlash, errors):
    """Static equilibrium of the set under the flange torques `tau` (sun, carrier, ring),
    solved here: potential V = sum k/2 (c.th - x0)^2, dV/dth = tau on the free angles,
    x0 = e_n + b sgn F (b = backlash/2; e_n on sun and ring meshes only). The held angle is 0;
    the set's mechanism (its rigid motion with the held member at rest) is removed by pinning
    one more central member (the torques are balanced, so its equation holds too: checked).
    The loaded flanks are those of the gapless solution (checked to stay). Returns
    {(kind, planet): (delta, force)}."""
    meshes = g.meshes()
    t = np.zeros(g.dof)
    t[:3] = tau
    held = HELD.index(g.held)
    pin = next(j for j in range(3) if j != held)
    free = [j for j in range(g.dof) if j not in (held, pin)]

    def solve(signs):
        kk = np.zeros((g.dof, g.dof))
        f = t.copy()
        x0s = []
        for (kind, p, c), sgn in zip(meshes, signs):
            x0 = (errors[p] if kind != "planet" else 0.0) + backlash[kind] / 2 * sgn
            kk += k[kind] * np.outer(c, c)
            f += k[kind] * c * x0
            x0s.append(x0)
        th = np.zeros(g.dof)
        th[free] = np.linalg.solve(kk[np.ix_(free, free)], f[free])
        residual = kk @ th - f
        # Balance: the pinned member's equation holds as well (up to rounding).
        assert abs(residual[pin]) <= 1e-9 * np.max(np.abs(f)), residual
        return {(kind, p): (c @ th, k[kind] * (c @ th - x0)) for (kind, p, c), x0 in zip(meshes, x0s)}

    gapless = solve([0.0] * len(meshes))
    signs = [math.copysign(1.0, gapless[(kind, p)][1]) for kind, p, _ in meshes]
    sol = solve(signs)
    for (kind, p, _), sgn in zip(meshes, signs):
        assert sol[(kind, p)][1] * sgn > 0, f"{kind} mesh of planet {p + 1} lifts off"
    return sol


def rel(a, b):
    return abs(a - b) / abs(b)


# ----------------------------------------------------------------------------------------------
# Kinematics


@pytest.mark.parametrize("teeth", [SINGLE, DOUBLE], ids=["single", "double"])
def test_willis_equation_with_stiff_meshes(planetary, teeth):
    """No member held, three flange torques (the set accelerates in both its rigid motions),
    stiff gapless meshes (1e10 N/m, no TE) with strong damping: once the start transient has
    died out, (w_s - w_c)/(w_r - w_c) = -z_r/z_s (single) or +z_r/z_s (double) to 1e-6."""
    g = Gears(teeth, 3, held=None)
    sv = {**g.values(), **quiet(1e10, backlash=0.0, d=1e5), **torques([4.0, -35.0, 30.0])}
    r = simulate(planetary, 0.2, 1e-3, sv, ["sun.w", "carrier.w", "ring.w"])
    late = r["time"] >= 0.05
    ws, wc, wr = (r[f"{m}.w"][late] for m in HELD)
    assert np.min(np.abs(wr - wc)) > 1.0  # the ratio is well defined: the set turns in its mechanism
    ratio = (ws - wc) / (wr - wc)
    err = np.max(np.abs(ratio / g.i0 - 1))
    print(f"Willis {'double' if g.double else 'single'}: i0 = {g.i0:+.6f}, max rel. error {err:.3e}")
    assert err < 1e-6


# ----------------------------------------------------------------------------------------------
# Static load sharing


K_KIND = {"sun": 4.2e8, "ring": 6.4e8, "planet": 5.1e8}
B_KIND = {"sun": 2e-4, "ring": 3e-4, "planet": 1.5e-4}


def equilibrium_outputs(planetary, g, sv, names, stop=1e-4):
    """The outputs at the start (t = 0) of a run started in equilibrium."""
    r = simulate(planetary, stop, stop, {**sv, "startInEquilibrium": True}, names)
    return {k: float(r[k][0]) for k in names}


@pytest.mark.parametrize("teeth,n", [(SINGLE, 3), (SINGLE4, 4), (SINGLE5, 5), (DOUBLE, 3)],
                         ids=["single-N3", "single-N4", "single-N5", "double-N3"])
def test_equally_spaced_identical_planets_share_equally(planetary, teeth, n):
    """Ring held, balanced torques (carrier = -(1 - i0) * sun), started in equilibrium with
    backlash on every mesh: every planet carries the same load, loadSharing = 1 to 1e-6."""
    g = Gears(teeth, n)
    sv = {**g.values(), **quiet(K_KIND, backlash=B_KIND), **torques(g.balanced("sun", 250.0))}
    names = [f"planet.loadSharing[{p + 1}]" for p in range(n)] + [f"sunMesh.force[{p + 1}]" for p in range(n)]
    out = equilibrium_outputs(planetary, g, sv, names)
    err = max(abs(out[f"planet.loadSharing[{p + 1}]"] - 1) for p in range(n))
    print(f"equal sharing {teeth} N={n}: max |factor - 1| = {err:.3e}")
    assert all(out[f"sunMesh.force[{p + 1}]"] > 0 for p in range(n))
    assert err < 1e-6


@pytest.mark.parametrize(
    "teeth,errors,held,member",
    [(SINGLE4, [0.0, 1.5e-6, -1e-6, 0.5e-6], "ring", "sun"),
     (SINGLE, [0.0, -0.8e-6, 1.2e-6], "sun", "carrier"),
     (DOUBLE, [0.0, 1e-6, -0.6e-6], "ring", "sun")],
    ids=["single-N4-ring-held", "single-N3-sun-held", "double-N3-ring-held"])
def test_mesh_errors_share_the_load_as_the_statics_say(planetary, teeth, errors, held, member):
    """Planet mesh errors planet.meshError[n] (constant stiffness, no TE, backlash present:
    the equilibrium sits on the loaded flank, F = k (delta - e_n - b)): the load-sharing
    factors N F_sn / sum F_s and every mesh force equal the statics calculation to 1e-9."""
    g = Gears(teeth, len(errors), held=held)
    tau = g.balanced(member, 300.0)
    sv = {**g.values(), **quiet(K_KIND, backlash=B_KIND), **torques(tau)}
    for p, e in enumerate(errors):
        sv[f"planet.meshError[{p + 1}]"] = e
    kinds = ["sun", "ring"] + (["planet"] if g.double else [])
    names = [f"planet.loadSharing[{p + 1}]" for p in range(g.n)]
    names += [f"{kind}Mesh.force[{p + 1}]" for kind in kinds for p in range(g.n)]
    out = equilibrium_outputs(planetary, g, sv, names)
    ref = statics(g, tau, K_KIND, B_KIND, errors)
    f_sun = np.array([ref[("sun", p)][1] for p in range(g.n)])
    share = g.n * f_sun / f_sun.sum()
    assert np.ptp(share) > 0.05  # the errors do unbalance the planets
    err_share = max(rel(out[f"planet.loadSharing[{p + 1}]"], share[p]) for p in range(g.n))
    err_force = max(rel(out[f"{kind}Mesh.force[{p + 1}]"], ref[(kind, p)][1]) for kind in kinds for p in range(g.n))
    print(f"sharing {teeth} {held} held: factors {np.round(share, 6)}, rel. errors: factors {err_share:.3e}, forces {err_force:.3e}")
    assert err_share < 1e-9
    assert err_force < 1e-9


# ----------------------------------------------------------------------------------------------
# Modal properties


def lin_parker(g, k_sun, k_ring):
    """Lin and Parker's purely rotational model (1999), single planets, in absolute
    coordinates u_j = r_j theta_j [m] (base radii for sun, ring and planets, the planet-centre
    radius r_c for the carrier): delta_sn = u_s + u_n - u_c cos(alpha),
    delta_rn = u_r - u_n - u_c cos(alpha), r_c cos(alpha) = rb_s + rb_p; masses J/r^2, the
    carrier's with N m_p. The held member's coordinate removed. Returns (M, K, names)."""
    n = g.n
    r_c = MODULE * (g.z_s + g.z_p) / 2
    ca = math.cos(ALPHA)
    assert abs(r_c * ca - (g.rb_s + g.rb_1)) < 1e-15
    names = ["sun", "carrier", "ring"] + [f"planet {p + 1}" for p in range(n)]
    m = np.array([INERTIA["J_s"] / g.rb_s**2,
                  (INERTIA["J_c"] + n * INERTIA["m_p"] * r_c**2) / r_c**2,
                  INERTIA["J_r"] / g.rb_r**2] + [INERTIA["J_p"] / g.rb_1**2] * n)
    kk = np.zeros((3 + n, 3 + n))
    for p in range(n):
        for k, c in ((k_sun, {0: 1.0, 3 + p: 1.0, 1: -ca}), (k_ring, {2: 1.0, 3 + p: -1.0, 1: -ca})):
            v = np.zeros(3 + n)
            for i, x in c.items():
                v[i] = x
            kk += k * np.outer(v, v)
    keep = [i for i in range(3 + n) if i != HELD.index(g.held)]
    return np.diag(m[keep]), kk[np.ix_(keep, keep)], [names[i] for i in keep]


def log_modes(planetary, sv):
    """(frequency, type) of each mode from the FMU's initialization log (logEvents)."""
    h = Harness(planetary)
    s = h.slave("modes", logging=True)
    s.setDebugLogging(True, ["logEvents"])
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    h.set(s, sv)
    s.exitInitializationMode()
    s.terminate()
    s.freeInstance()
    text = next(m[2] for m in h.messages if "natural frequencies of the set" in m[2])
    return [(float(f), kind) for f, kind in re.findall(r"([0-9.eE+-]+) Hz \(([a-z ]+)\)", text)]


@pytest.mark.parametrize("teeth,n,held", [(SINGLE, 3, "ring"), (SINGLE4, 4, "ring"), (SINGLE, 3, "carrier")],
                         ids=["N3-ring-held", "N4-ring-held", "N3-carrier-held"])
def test_natural_frequencies_are_lin_and_parkers(planetary, teeth, n, held):
    """natural_frequency[i] (Fourier stiffness: mean k_mean, its k_cos[1] not in the mean)
    against the eigenvalues of Lin and Parker's rotational model built here, to 1e-9; the
    structure: the rigid motion (0 Hz), one planet mode of multiplicity N - 1 (equal to 1e-9)
    in which sun, carrier and ring do not move, the other modes rotational (central members
    moving); the log names the same types."""
    g = Gears(teeth, n, held=held)
    k_sun, k_ring = 4.6e8, 6.9e8
    sv = {**g.values(), "sunMesh.mesh.k_mean": k_sun, "ringMesh.mesh.k_mean": k_ring}
    names = [f"natural_frequency[{i + 1}]" for i in range(19)]
    r = simulate(planetary, 1e-4, 1e-4, sv, names)
    f_fmu = np.array([r[k][0] for k in names])
    m, kk, coords = lin_parker(g, k_sun, k_ring)
    lam, vec = scipy.linalg.eigh(kk, m)
    f_ref = np.sqrt(np.maximum(lam, 0.0)) / (2 * math.pi)
    dof = len(f_ref)
    assert dof == n + 2
    # The rigid motion, then the modes; nothing past the degrees of freedom.
    assert f_fmu[0] < 1e-6 * f_ref[-1] and f_ref[0] < 1e-6 * f_ref[-1]
    assert np.all(f_fmu[dof:] == 0.0)
    err = np.max(np.abs(f_fmu[1:dof] / f_ref[1:dof] - 1))
    print(f"modes {teeth} N={n} {held} held: reference {np.round(f_ref, 3)} Hz, max rel. error {err:.3e}")
    assert err < 1e-9
    # Structure (reference eigenvectors): central members at rest only in the planet mode.
    central = [i for i, c in enumerate(coords) if not c.startswith("planet")]
    planets = [i for i, c in enumerate(coords) if c.startswith("planet")]
    still = [np.max(np.abs(vec[central, i])) < 1e-9 * np.max(np.abs(vec[planets, i])) for i in range(dof)]
    planet_modes = [i for i in range(1, dof) if still[i]]
    assert len(planet_modes) == n - 1
    fp = f_ref[planet_modes]
    assert np.ptp(fp) <= 1e-9 * fp[0]  # one frequency of multiplicity N - 1
    assert np.ptp(f_fmu[planet_modes]) <= 1e-9 * fp[0]
    others = [i for i in range(1, dof) if i not in planet_modes]
    assert all(abs(f_ref[i] / fp[0] - 1) > 1e-6 for i in others)  # distinct from the planet mode
    for i in others:  # rotational: the central members move
        assert np.max(np.abs(vec[central, i])) > 1e-3 * np.max(np.abs(vec[:, i]))
    # Planet modes: the planets' motions sum to zero (Lin and Parker: sum of planet
    # deflections vanishes), the central members' equations then hold with them at rest.
    for i in planet_modes:
        assert abs(np.sum(vec[planets, i])) < 1e-9 * np.max(np.abs(vec[planets, i]))
    # The log's mode types.
    modes = log_modes(planetary, sv)
    assert len(modes) == dof
    kinds = [kind for _, kind in modes]
    assert kinds[0] == "rigid motion"
    for i in range(1, dof):
        assert abs(modes[i][0] - f_ref[i]) <= 1e-6 + 1e-9 * f_ref[i]
        assert kinds[i] == ("planet mode" if i in planet_modes else "rotational mode"), (i, modes)


# ----------------------------------------------------------------------------------------------
# Mesh phasing


F_MESH = 500.0  # mesh frequency [Hz]
PER_PERIOD = 32  # samples per mesh period (h = 62.5 us, exact in binary)
HARMONICS = 6
# Different stiffness variations of sun and ring meshes: with equal ones and an odd z_p (sun
# and ring mesh of a planet in phase) a planet's sun and ring mesh forces sum to k(t) times a
# constant, and only harmonic 1 would reach the carrier at all.
K_VAR = {"sun": (5e8, 4e7), "ring": (6e8, 2.5e7)}  # (k_mean, k_cos[1]) [N/m]


def carrier_spectrum(planetary, teeth, n, te, periods=25, settle=0.05):
    """Carrier held, sun at w_s (mesh frequency z_s w_s = 2 pi F_MESH), the ring loaded so
    that every mesh stays loaded; Fourier stiffness with one harmonic (k_cos[1]) and, with
    `te`, transmission error harmonics 1..6 of the mesh order on sun and ring meshes. The
    excitation is time-driven so that the mesh frequency is exact: sun meshes w_ref = w_s
    (per sun revolution relative to the carrier, z_a = z_s), ring meshes w_ref = w_s z_s/z_p
    (per planet revolution relative to the carrier, z_a = z_p: the planet turns at z_s/z_p of
    the sun's speed relative to the carrier, so z_p w_ref = z_s w_s, the same mesh
    frequency). Returns the spectrum amplitudes [N m] of carrier.tau_support over `periods`
    mesh periods after `settle` s (bin `l*periods` is mesh harmonic l) and the contact states."""
    g = Gears(teeth, n, held="carrier")
    w_s = 2 * math.pi * F_MESH / g.z_s
    sv = {**g.values(), **torques(g.balanced("sun", 600.0)), "startInEquilibrium": True,
          "w_start": w_s, "w_startMember": 1}
    rng = np.random.default_rng(5)
    for kind, z_a, w_ref in (("sun", g.z_s, w_s), ("ring", g.z_p, w_s * g.z_s / g.z_p)):
        p = f"{kind}Mesh."
        sv[p + "excitation"] = 2
        sv[p + "w_ref"] = w_ref
        sv[p + "mesh.stiffnessModel"] = 2
        sv[p + "mesh.k_mean"], sv[p + "mesh.k_cos[1]"] = K_VAR[kind]
        for j in range(1, HARMONICS + 1):
            sv[p + f"te.amplitude[{j}]"] = 3e-7 / j if te else 0.0
            sv[p + f"te.order[{j}]"] = float(j * z_a)
            sv[p + f"te.phase[{j}]"] = float(rng.uniform(0, 2 * math.pi))
    h = 1.0 / (F_MESH * PER_PERIOD)
    stop = settle + periods / F_MESH
    names = ["carrier.tau_support"] + [f"{k}Mesh.contact[{p + 1}]" for k in ("sun", "ring") for p in range(n)]
    r = simulate(planetary, stop, h, sv, names)
    i0 = int(round(settle / h))
    x = r["carrier.tau_support"][i0:i0 + periods * PER_PERIOD]
    assert len(x) == periods * PER_PERIOD
    spec = np.abs(np.fft.rfft(x)) * 2 / len(x)
    contact = np.array([r[k] for k in names[1:]])
    return spec, contact


@pytest.mark.parametrize("te", [False, True], ids=["stiffness", "stiffness+TE"])
@pytest.mark.parametrize("teeth,n", [(SINGLE, 3), ((22, 29, 80), 3), ((22, 30, 82), 4)],
                         ids=["in-phase-N3", "sequential-N3", "sequential-N4"])
def test_planet_phasing_cancels_the_predicted_mesh_harmonics(planetary, teeth, n, te):
    """Harmonic l of the mesh frequency reaches the carrier torque only if l z_s/N is an
    integer (Parker 2000; physics::planetary::harmonic_reach Rotational): z_s = 21, N = 3 (in
    phase) every harmonic; z_s = 22, N = 3 only l = 3, 6; z_s = 22, N = 4 only l = 2, 4, 6.
    Each present harmonic exceeds every cancelled one and the spectrum between the harmonics
    (the noise floor: transient rest, integration error) by more than 1e3. Excited by the
    mesh stiffness variation alone, and by it and the transmission error at mesh order (which
    is a function of the mesh position as the stiffness is, so it is phased alike)."""
    spec, contact = carrier_spectrum(planetary, teeth, n, te)
    periods = 25
    assert np.all(contact == 1)  # every mesh on its drive flank: the linear periodic regime
    z_s = teeth[0]
    # With the one stiffness harmonic alone, harmonic l arises at the order
    # (k_cos/k_mean)^(l - 1) ~ 0.08^(l - 1): l = 5, 6 fall to the solver's noise floor (about
    # 1e-11 of the mean carrier torque at rtol 1e-10), so that case is read up to l = 4.
    orders = range(1, (HARMONICS if te else 4) + 1)
    a = {l: spec[l * periods] for l in orders}
    present = [l for l in a if (l * z_s) % n == 0]
    cancelled = [l for l in a if (l * z_s) % n != 0]
    between = [spec[i] for i in range(1, (HARMONICS + 1) * periods) if i % periods]
    floor = max(between)
    print(f"carrier torque harmonics z_s={z_s} N={n} te={te}: "
          + ", ".join(f"{l}: {a[l]:.3e}" for l in a) + f" N m; between harmonics <= {floor:.3e}")
    lowest = min(a[l] for l in present)
    assert lowest > 1e3 * floor
    if cancelled:
        worst = max(a[l] for l in cancelled)
        print(f"  present/cancelled >= {lowest / worst:.3e}")
        assert lowest > 1e3 * worst


# ----------------------------------------------------------------------------------------------
# Static equilibrium start


@pytest.mark.parametrize("teeth,held,member", [(SINGLE, "ring", "sun"), (SINGLE, "sun", "carrier"),
                                               (DOUBLE, "ring", "sun"), (DOUBLE, "sun", "ring")],
                         ids=["single-ring-held", "single-sun-held", "double-ring-held", "double-sun-held"])
def test_started_in_equilibrium_the_set_stays_there(planetary, teeth, held, member):
    """Constant balanced load, constant stiffness, no TE, backlash and mesh errors present:
    started in equilibrium (the start deflections those of the statics calculation, to 1e-12
    of the spring compression F/k), every mesh deflection stays at the static deflection
    within 1e-9 (relative) for 0.05 s at the FMU's default solver tolerance."""
    errors = [0.0, 0.7e-6, -0.4e-6]
    g = Gears(teeth, 3, held=held)
    tau = g.balanced(member, 280.0)
    sv = {**g.values(), **quiet(K_KIND, backlash=B_KIND), **torques(tau), "startInEquilibrium": True}
    for p, e in enumerate(errors):
        sv[f"planet.meshError[{p + 1}]"] = e
    kinds = ["sun", "ring"] + (["planet"] if g.double else [])
    names = [f"{kind}Mesh.delta[{p + 1}]" for kind in kinds for p in range(g.n)]
    r = simulate(planetary, 0.05, 1e-3, sv, names)
    ref = statics(g, tau, K_KIND, B_KIND, errors)
    start, worst = 0.0, 0.0
    for kind in kinds:
        for p in range(g.n):
            d, f = ref[(kind, p)]
            y = r[f"{kind}Mesh.delta[{p + 1}]"]
            # The start: the static deflection, to 1e-12 of the spring's compression F/k.
            start = max(start, abs(y[0] - d) / abs(f / K_KIND[kind]))
            worst = max(worst, float(np.max(np.abs(y - d))) / abs(d))
    print(f"equilibrium {teeth} {held} held: start |delta(0) - delta_static|/|F/k| = {start:.3e}, "
          f"max |delta(t) - delta_static|/|delta_static| = {worst:.3e}")
    assert start < 1e-12
    assert worst < 1e-9
