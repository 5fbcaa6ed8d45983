"""One branch of a double-planet planetary set on PlanetaryStage.fmu, in the dimensionless form
of the combined-damping study (Dynamics of Machines 2009; `nondim` for the gear pair).

The set: a sun of `z_s` teeth, one pair of planets (planet 1 `z_p` on the sun, planet 2 `z_p2`
on the ring), a ring of `z_r`, module `module`, pressure angle `pressure_angle` (spur), the
carrier held (`carrierFixed`), the sun driven by `sun.tau` and the ring loaded by `ring.tau`.
The observed mesh is the sun - planet 1 mesh (`sunMesh.x[1]`): the paper's branch, sun gear 2
with planet wheel 3-bar. Base radii `r_bj = m z_j cos(alpha)/2`; with the carrier held every
mesh deflection is a combination of the four rotations (sun, planet 1, planet 2, ring), so the
linearised set is the chain of line-of-action masses

    M_s = J_s/r_bs^2,  M_1 = J_p/r_bp^2,  M_2 = J_p2/r_bp2^2,  M_r = J_r/r_br^2

joined by the sun mesh (`C_s`), the planet mesh and the ring mesh (`stiff * C_s` each).

The sun mesh is the paper's: rectangular stiffness (`mesh.stiffnessModel = 3`) with `C_max`,
contact ratio `eps`, `C_min/C_max = kappa`, mean `C_s = C_max (kappa + (eps - 1)(1 - kappa))`,
backlash `backlash` (half gap `b`), the force free to pull (`noPulling = false`) and no TE: the
stiffness is the only excitation. The planet and ring meshes are linear springs (no backlash,
constant stiffness `stiff * C_s`) with damping ratio `d_other` of their own two-mass mode, so the
sun mesh is the only nonlinearity. In the limit `stiff -> oo` the planets and the ring move as
one body and the sun mesh is GearStage's gear pair of reduced mass

    1/m_red = r_bs^2/J_s + 1/(J_p/r_bp^2 + J_p2/r_bp2^2 + J_r/r_br^2).

The inertias are chosen so that this `m_red` is the paper's 3.123e-3 kg, the sun side and the
planet side equal (M_s = 2 m_red, M_1 = M_2 = m_red/2, M_r = m_red): our choice, the paper has
no geometry. `omega0 = Omega_s = sqrt(C_s/m_red)`, `nu_s = omega = mesh frequency/Omega_s`. At
`stiff = 1000` the set's sun-mesh mode is at 0.9996 Omega_s (the next mode at 38 Omega_s).

Excitation time-driven in every block (`<kind>Mesh.excitation = 2`): the mesh phase is
`z_a w_ref t` with the block's pinion `z_a` (sun: z_s; ring mesh: z_p2; planet mesh: z_p), so
one mesh frequency `nu Omega_s` is `w_ref = nu Omega_s/z_a` in each block; continuation tunes
all three at a section. Load `f_sr = F_s/(b C_s)`: `sun.tau = F_s r_bs`, `ring.tau = -F_s r_br`
(every mesh carries F_s, the held carrier reacts). The run starts in the static equilibrium
of these torques (`startInEquilibrium`).

Damping (`damping`): the linear coefficient `d1 = 2 h sqrt(C_s m_red)` (`h = nd.h`, the
paper's D = 0.062) and the paper's law `k1 v + 3/2 k2 v|v| + 2 k3 v^3` (GearStage's damping
model 1; material `k1..k3` in contact, oil `k1m..k3m` in the gap). The paper's nonlinear
coefficients need a length and a velocity scale it does not give; here the quadratic and
cubic terms equal the linear one at `v_ref = b Omega_s` (u' = 1): `k2 = 2/3 d1/v_ref`,
`k3 = d1/(2 v_ref^2)` (our choice). Variants (the paper's Tab. 1):

* `e-gap`   (e) with oil only (the paper's e-bullet): `k1m = d1`, `k2m = k2`;
* `f-gap`   (f) with oil only (f-bullet): `k1m = d1`, `k3m = k3`;
* `e-teeth` (e) with tooth material only (e-square): `k1 = d1`, `k2 = k2`;
* `e-both`  (e) in material and oil (e-cross): `k1 = k1m = d1`, `k2 = k2m = k2`;
* `linear`  linear D in contact and gap (`mesh.d = mesh.d_gap = d1`), GearStage's seed 004 case.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar, Dict, Tuple

import numpy as np

if TYPE_CHECKING:
    from .sweep import Case

#: Damping variants of the sun mesh: name -> description (rows: `PlanetaryTarget.damping_rows`).
VARIANTS: Dict[str, str] = {
    "e-gap": "linear + quadratic, oil in the gap only (e, bullet)",
    "f-gap": "linear + cubic, oil in the gap only (f, bullet)",
    "e-teeth": "linear + quadratic, tooth material only (e, square)",
    "e-both": "linear + quadratic, material and oil (e, cross)",
    "linear": "linear in contact and gap (the GearStage case)",
}

_MESH_FREQ_BLOCKS = ("sunMesh", "ringMesh", "planetMesh")


@dataclass(frozen=True)
class PlanetaryTarget:
    """The double-planet branch (see the module text); all lengths in m, stiffnesses N/m."""

    fmu_name: ClassVar[str] = "PlanetaryStage.fmu"
    model: ClassVar[str] = "PlanetaryStage"
    x: ClassVar[str] = "sunMesh.x[1]"
    xdot: ClassVar[str] = "sunMesh.xdot[1]"
    contact: ClassVar[str] = "sunMesh.contact[1]"
    impacts: ClassVar[str] = "sunMesh.impacts[1]"
    required: ClassVar[Tuple[str, ...]] = ("sunMesh.x[1]", "sunMesh.xdot[1]", "sunMesh.contact[1]",
                                           "sunMesh.impacts[1]", "sunMesh.w_ref", "ringMesh.w_ref",
                                           "planetMesh.w_ref", "carrierFixed")
    controlled: ClassVar[Dict[str, str]] = {
        f"{k}.w_ref": "the excitation frequency: use --omega / --omega-at" for k in _MESH_FREQ_BLOCKS}
    #: (u, u') at a section is not the state of the 4-DOF chain: no Lyapunov restart.
    lyapunov: ClassVar[bool] = False

    z_s: int = 30
    z_p: int = 18
    z_p2: int = 18
    z_r: int = 90
    module: float = 2e-3
    pressure_angle: float = math.radians(20.0)
    m_red: float = 3.123e-3
    c_max: float = 4e8
    eps: float = 1.569
    kappa: float = 0.5879
    backlash: float = 2e-4
    stiff: float = 1000.0
    d_other: float = 0.05
    damping: str = "e-gap"

    # ------------------------------------------------------------------ geometry and scales
    def rb(self, z: int) -> float:
        """Base radius [m] of a gear of z teeth: m z cos(alpha)/2."""
        return self.module * z * math.cos(self.pressure_angle) / 2.0

    @property
    def c_s(self) -> float:
        """Mean sun-mesh stiffness C_s = C_max (kappa + (eps - 1)(1 - kappa)) [N/m]."""
        return self.c_max * (self.kappa + (self.eps - 1.0) * (1.0 - self.kappa))

    @property
    def masses(self) -> Tuple[float, float, float, float]:
        """Line-of-action masses (M_s, M_1, M_2, M_r) [kg]: 2, 1/2, 1/2, 1 times m_red."""
        m = self.m_red
        return 2.0 * m, 0.5 * m, 0.5 * m, m

    @property
    def inertias(self) -> Dict[str, float]:
        """J_s, J_p, J_p2, J_r [kg m^2] of `masses`."""
        ms, m1, m2, mr = self.masses
        return {"J_s": ms * self.rb(self.z_s) ** 2, "J_p": m1 * self.rb(self.z_p) ** 2,
                "J_p2": m2 * self.rb(self.z_p2) ** 2, "J_r": mr * self.rb(self.z_r) ** 2}

    def chain(self) -> Tuple[np.ndarray, np.ndarray]:
        """(M, K) of the linearised chain on the line of action at mean stiffness: coordinates
        s_j = r_bj q_j (sun, planet 1, planet 2, ring), deflections s_s + s_1, -s_1 - s_2,
        s_2 - s_r."""
        M = np.diag(self.masses)
        k = (self.c_s, self.stiff * self.c_s, self.stiff * self.c_s)
        B = np.array([[1.0, 1.0, 0.0, 0.0], [0.0, -1.0, -1.0, 0.0], [0.0, 0.0, 1.0, -1.0]])
        return M, B.T @ np.diag(k) @ B

    def b_of(self) -> float:
        return 0.5 * self.backlash

    def omega_s(self) -> float:
        """Omega_s = sqrt(C_s/m_red) [rad/s]."""
        return math.sqrt(self.c_s / self.m_red)

    # ------------------------------------------------------------------ the target interface
    def b(self, case: "Case") -> float:
        """Half gap of the sun mesh [m]."""
        return self.b_of()

    def omega0(self, case: "Case") -> float:
        """Omega_s [rad/s]."""
        return self.omega_s()

    def period(self, case: "Case") -> float:
        """Mesh period 2 pi/(nu Omega_s) [s]."""
        return 2.0 * math.pi / (case.nd.omega * self.omega_s())

    def w_refs(self, nu: float) -> Tuple[Tuple[str, float], ...]:
        """Each block's w_ref for the mesh frequency nu Omega_s: (nu Omega_s)/z_a."""
        w = nu * self.omega_s()
        return (("sunMesh.w_ref", w / self.z_s), ("ringMesh.w_ref", w / self.z_p2),
                ("planetMesh.w_ref", w / self.z_p))

    def tune(self, case: "Case") -> Tuple[Tuple[str, float], ...]:
        """The three blocks' w_ref of case.nd.omega."""
        return self.w_refs(case.nd.omega)

    def describe(self, case: "Case") -> str:
        """Plot-title text: the damping variant and the stiffness of the other meshes."""
        return f"PlanetaryStage branch, damping {self.damping}, planet/ring meshes {self.stiff:g} C_s"

    def damping_rows(self, h: float) -> Dict[str, float]:
        """The sun mesh's damping rows of the variant, d1 = 2 h sqrt(C_s m_red)."""
        if self.damping not in VARIANTS:
            raise ValueError(f"damping must be one of {', '.join(VARIANTS)}, got {self.damping!r}")
        d1 = 2.0 * h * math.sqrt(self.c_s * self.m_red)
        v_ref = self.b_of() * self.omega_s()
        k2, k3 = 2.0 / 3.0 * d1 / v_ref, d1 / (2.0 * v_ref * v_ref)
        rows = {k: 0.0 for k in ("d", "d_gap", "k1", "k2", "k3", "k1m", "k2m", "k3m")}
        rows.update({
            "e-gap": {"k1m": d1, "k2m": k2},
            "f-gap": {"k1m": d1, "k3m": k3},
            "e-teeth": {"k1": d1, "k2": k2},
            "e-both": {"k1": d1, "k2": k2, "k1m": d1, "k2m": k2},
            "linear": {"d": d1, "d_gap": d1},
        }[self.damping])
        return {f"sunMesh.mesh.{k}": v for k, v in rows.items()}

    def start_values(self, case: "Case") -> Dict[str, Any]:
        """PlanetaryStage start values of the case (nd.h, nd.f_sr, nd.omega; alpha = f_e = 0)."""
        nd = case.nd
        if nd.alpha != 0.0 or nd.f_e != 0.0:
            raise ValueError("the planetary branch has the rectangular stiffness and no TE: alpha and f_e must be 0")
        if case.u0 is not None or case.udot0 != 0.0:
            raise ValueError("the planetary branch starts in the static equilibrium: u0 and udot0 cannot be set")
        cs, b = self.c_s, self.b_of()
        f_s = nd.f_sr * b * cs
        k_max = self.c_max
        p: Dict[str, Any] = {
            "N": 1, "planetType": 2, "z_s": self.z_s, "z_p": self.z_p, "z_p2": self.z_p2, "z_r": self.z_r,
            "module": self.module, "pressureAngle": self.pressure_angle, "helixAngle": 0.0,
            "sunFixed": False, "carrierFixed": True, "ringFixed": False,
            "startInEquilibrium": True, "w_start": 0.0, "w_startMember": 1,
            "rtol": case.rtol, "maxStep": 1e-4,
            "sun.tau": f_s * self.rb(self.z_s), "ring.tau": -f_s * self.rb(self.z_r), "carrier.tau": 0.0,
        }
        p.update(self.inertias)
        ms, m1, m2, mr = self.masses
        # Other meshes: two-mass mode of each (planet 1 - planet 2; planet 2 - ring).
        for blk, m_pair in (("planetMesh", m1 * m2 / (m1 + m2)), ("ringMesh", m2 * mr / (m2 + mr))):
            k = self.stiff * cs
            d = 2.0 * self.d_other * math.sqrt(k * m_pair)
            p.update({f"{blk}.backlash": 0.0, f"{blk}.mesh.stiffnessModel": 1, f"{blk}.mesh.k_mean": k,
                      f"{blk}.mesh.d": d, f"{blk}.mesh.d_gap": d, f"{blk}.mesh.noPulling": False,
                      f"{blk}.mesh.dampingModel": 1})
        p.update({"sunMesh.backlash": self.backlash, "sunMesh.mesh.stiffnessModel": 3,
                  "sunMesh.mesh.contactRatio": self.eps, "sunMesh.mesh.k_max": k_max,
                  "sunMesh.mesh.k_min": self.kappa * k_max, "sunMesh.mesh.k_mean": cs,
                  "sunMesh.mesh.noPulling": False, "sunMesh.mesh.dampingModel": 1})
        p.update(self.damping_rows(nd.h))
        for blk in _MESH_FREQ_BLOCKS:
            p[f"{blk}.excitation"] = 2
            p[f"{blk}.mesh.phase0"] = 0.0
            for j in range(1, 9):
                p[f"{blk}.te.amplitude[{j}]"] = 0.0
        p.update(self.tune(case))
        return p

    # ------------------------------------------------------------------ derived numbers
    def nu_scales(self) -> Tuple[float, float]:
        """(nu_max/nu_s, nu_min/nu_s) = (sqrt(C_s/C_max), sqrt(C_s/C_min)): the paper's two
        further abscissa scales (towards C_max and C_min)."""
        return math.sqrt(self.c_s / self.c_max), math.sqrt(self.c_s / (self.kappa * self.c_max))
